#pragma once
/// 3D point coordinates in the camera frame, s_i = p_i, with the interaction matrix of eq. (16).

#include <string>

#include "visualservo/camera/camera.hpp"
#include "visualservo/features/pixel_depth_point_features.hpp"

namespace visualservo {

/// 3D points in the camera frame, s_i = p_i; L_i = [-I, [p_i]x], eq. (16).
///
/// s = (p_1, ..., p_n) in metres, camera frame; L_i = [-I, [p_i]x], eq. (16). At least 3
/// points. The points come from a reconstruction (stereo triangulation, pose estimation:
/// update_from_points) or from pixels and depth estimates (update).
/// Pixels here are undistorted pixels (Camera::undistort of what the image shows): the
/// features keep only the camera's pinhole part (Camera::pinhole), docs/conventions.md.
class Points3DFeatures : public PixelDepthPointFeatures<Points3DFeatures> {
 public:
  /// `camera` is used only to back-project pixels in update / set_desired.
  explicit Points3DFeatures(const Camera& camera);

  std::string repr() const;

 private:
  friend class PixelDepthPointFeatures<Points3DFeatures>;
  // s_i = Z_i K^-1 (u_i, v_i, 1) of each pixel and depth.
  void fill(const Eigen::Ref<const Points2>& pixels,
            const Eigen::Ref<const Eigen::VectorXd>& depths, Eigen::VectorXd& s) const;
  Eigen::Matrix3d K_inverse_;
};

}  // namespace visualservo
