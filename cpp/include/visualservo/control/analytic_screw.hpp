#pragma once
/// The paper's closed-form velocity screws and the centroid velocity, eqs. (10), (11), (20)
/// and (31)-(32). The object frame's origin is taken as the centroid of the points (the
/// library's targets are centred), so p = c_t_o, p* = d_t_o.

#include <Eigen/Core>

#include "visualservo/core/types.hpp"

namespace visualservo {

/// Eq. (10): v ~ -lambda ((p* - p) + [p]x R u theta, R u theta), u theta of R^t R*, with
/// R = cRo, R* = dRo, p = c_t_o, p* = d_t_o: the screw of -lambda L^+ e for points with depth
/// or 3D points when theta is small. Camera twist (m/s, rad/s), gain lambda in 1/s.
Twist small_rotation_screw(const Pose& cTo, const Pose& dTo, double gain);

/// Eq. (20): v = -lambda ((p* - p) + [p]x R u sin(theta), R u sin(theta)): exact, for any
/// rotation, for 3D-point features of a target with isotropic moments (is_isotropic_target:
/// tetrahedron, cube).
Twist exact_screw(const Pose& cTo, const Pose& dTo, double gain);

/// The velocity (m/s, camera frame) of the centroid of points (n, 3) given in the camera
/// frame, under the camera twist: the mean of p_i_dot = -v + [p_i]x omega.
Eigen::Vector3d centroid_velocity(const Eigen::Ref<const Points3>& points_c, const Twist& twist);

/// Eq. (11): lambda (p* - p) for the centroids p, p* of points_c and points_d (n, 3 each):
/// equal to centroid_velocity under -lambda L^+ e for points with depth or 3D points.
Eigen::Vector3d predicted_centroid_velocity(const Eigen::Ref<const Points3>& points_c,
                                            const Eigen::Ref<const Points3>& points_d, double gain);

/// Eqs. (31)-(32): the camera twist of the pose-in-F_p law,
/// v = -lambda (-c_p_o + d_p_o - [c_p_o]x dRo u theta, -dRo u theta), u theta of dRo^t cRo.
/// Equals -lambda L^-1 e of PoseFpFeatures.
Twist pose_fp_screw(const Pose& cTo, const Pose& dTo, double gain);

}  // namespace visualservo
