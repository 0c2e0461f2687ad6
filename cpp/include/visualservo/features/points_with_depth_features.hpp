#pragma once
/// Pixels combined with depth, s_i = (u_i Z_i, v_i Z_i, Z_i) = K p_i, eq. (4), with the
/// interaction matrix of eqs. (5)/(6).

#include <string>

#include "visualservo/camera/camera.hpp"
#include "visualservo/features/pixel_depth_point_features.hpp"

namespace visualservo {

/// Pixels and depth, s_i = (u Z, v Z, Z) = K p_i, eq. (4); L of eqs. (5)/(6).
///
/// s = (u_1 Z_1, v_1 Z_1, Z_1, ...) (pixel-metres and metres); L_i = [-K, K [K^-1 s_i]x],
/// eq. (6). At least 3 points.
/// Pixels here are undistorted pixels (Camera::undistort of what the image shows): the
/// features keep only the camera's pinhole part (Camera::pinhole), docs/conventions.md.
class PointsWithDepthFeatures : public PixelDepthPointFeatures<PointsWithDepthFeatures> {
 public:
  explicit PointsWithDepthFeatures(const Camera& camera);

  std::string repr() const;

 private:
  friend class PixelDepthPointFeatures<PointsWithDepthFeatures>;
  // s_i = (u_i Z_i, v_i Z_i, Z_i) of each pixel and depth, eq. (4).
  void fill(const Eigen::Ref<const Points2>& pixels,
            const Eigen::Ref<const Eigen::VectorXd>& depths, Eigen::VectorXd& s) const;
};

}  // namespace visualservo
