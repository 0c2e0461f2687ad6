#pragma once
/// A named scheme as the stack of the smaller feature families it is made of (points with depth
/// = depth-scaled image points + depths; stereo disparity = scaled cyclopean points + inverse
/// disparities; PBVS = translation + theta-u; 2 1/2 D = the reference
/// point's image coordinates + its log-depth + theta-u; stereo IBVS = the left camera's image
/// points + the right camera's), and the members of those stacks. Each member computes its rows
/// with the arithmetic of the family it is taken from, and the stack keeps the family's row
/// order (members interleaved per point, FeatureStack::interleave) and its law (the closed-form
/// inverse of L, a StackLaw): the stacked task is bit for bit the family's.

#include <Eigen/Core>
#include <memory>
#include <optional>

#include "visualservo/camera/stereo_rig.hpp"
#include "visualservo/camera/textured_plane.hpp"
#include "visualservo/servo/feature_stack.hpp"

namespace visualservo {

/// The stack of a named scheme, the task that Servo(scheme) and simulate() run: the
/// decomposed stack of ibvs_depth, stereo_disparity, pbvs, pbvs_object, 2.5d and stereo_ibvs
/// (with their row order and closed-form inverse), and for every other scheme a stack of one
/// member, the scheme's feature (make_scheme_feature), forwarded at no cost. Those are atomic
/// (ibvs, polar, moments, lines, ellipses, partitioned, photometric, points3d: one family each)
/// or pose_fp, whose L = L_p pVc is one 6x6 product: its rows computed as two 3x6 products
/// differ from it in the last bit (docs/feature_stacks.md).
/// Arguments as make_scheme_feature.
std::unique_ptr<FeatureStack> make_scheme_stack(Scheme scheme, InteractionChoice interaction,
                                                const Camera& camera,
                                                const std::optional<StereoRig>& rig, bool uses_rig,
                                                const Points3& target,
                                                const std::optional<TexturedPlane>& plane);

/// The depth-scaled image points (u_i Z_i, v_i Z_i) of points with depth (rows 1 and 2 of each
/// point of eq. 4, L from eq. 5), from one camera's pixels and depths.
std::unique_ptr<TaskFeature> scaled_image_point_task_feature(const Camera& camera);

/// The depths Z_i of the points (row 3 of each point of eq. 4: L_i = (0, 0, -1, -Y_i, X_i, 0)),
/// from one camera's pixels and depths.
std::unique_ptr<TaskFeature> point_depth_task_feature(const Camera& camera);

/// Stereo disparity features (eq. 14), the first two rows of each point: the cyclopean image
/// point scaled by the inverse disparity, ((u_l + u_r) / d, (v_l + v_r) / d) with d = u_l - u_r,
/// L from eq. (15); from the rig's left and right pixels.
std::unique_ptr<TaskFeature> scaled_cyclopean_point_task_feature(const StereoRig& rig);

/// Stereo disparity features (eq. 14), the third row of each point: the inverse disparity 1 / d.
std::unique_ptr<TaskFeature> inverse_disparity_task_feature(const StereoRig& rig);

/// Classic PBVS, its translation: s = the translation of the current camera in the desired
/// camera frame, d_t_c (s* = 0), L = [dRc, 0], from the measured cTo (dTo: the desired one).
std::unique_ptr<TaskFeature> camera_translation_task_feature();

/// The rotation from the current to the desired camera as theta-u of dRc = dRo cRo^t (s* = 0),
/// L = [0, L_omega^t]: the rotation rows of classic PBVS (`two_and_half_d` false) and of 2 1/2 D
/// (true; the two families form dRc in different orders of operations).
std::unique_ptr<TaskFeature> camera_thetau_task_feature(bool two_and_half_d = false);

/// PBVS on the object pose, its translation: s = c_t_o (s* = d_t_o), L = [-I, [c_t_o]x].
std::unique_ptr<TaskFeature> object_translation_task_feature();

/// PBVS on the object pose, its rotation: s = theta-u of cRo (s* that of dRo), L = [0, -L_omega].
std::unique_ptr<TaskFeature> object_thetau_task_feature();

/// 2 1/2 D, the reference point's normalized image coordinates (x, y) (eq. 2 rows), the point
/// `reference_o` of the object frame (metres) seen at the measured cTo.
std::unique_ptr<TaskFeature> reference_point_task_feature(const Eigen::Vector3d& reference_o);

/// 2 1/2 D, the reference point's log-depth ln Z (L = (0, 0, -1, -y Z, x Z, 0) / Z).
std::unique_ptr<TaskFeature> reference_log_depth_task_feature(const Eigen::Vector3d& reference_o);

/// Stereo image points of one camera of the rig (`right` false: left), pixels (u, v) of each
/// point with L = L_pixel(u, v, Z) xVc (Z from the disparity), as StereoImagePointFeatures.
std::unique_ptr<TaskFeature> stereo_camera_point_task_feature(const StereoRig& rig, bool right,
                                                              InteractionChoice interaction);

}  // namespace visualservo
