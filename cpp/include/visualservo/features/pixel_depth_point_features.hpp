#pragma once
/// Linear point features measured as pixels and depth estimates: the common part of
/// PointsWithDepthFeatures (s_i = K p_i, eq. 4) and Points3DFeatures (s_i = p_i, eq. 16).

#include "visualservo/camera/camera.hpp"
#include "visualservo/features/linear_point_features.hpp"

namespace visualservo {

/// Base of the linear point features measured as pixels (n, 2) and depths (n,):
/// PointsWithDepthFeatures (A = K, eq. 4) and Points3DFeatures (A = I, eq. 16).
///
/// set_desired and update check the measurement, write s* or s with the family's
/// `Derived::fill(pixels, depths, s)` (s_i = A p_i of p_i = Z_i K^-1 (u_i, v_i, 1)) and finish
/// as LinearPointFeatures does (L_i = [-A, A [A^-1 s_i]x]). No heap allocation per update.
template <typename Derived>
class PixelDepthPointFeatures : public LinearPointFeatures {
 public:
  /// Desired pixels (n, 2) and depths Z* (n,) (metres, > 0).
  void set_desired(const Eigen::Ref<const Points2>& pixels,
                   const Eigen::Ref<const Eigen::VectorXd>& depths) {
    require_pixels_and_depths(pixels, depths);
    s_star_.resize(3 * pixels.rows());
    derived().fill(pixels, depths, s_star_);
    finish_desired(true, "pixels, depths");
  }
  /// Measured pixels (n, 2) and depth estimates Z (n,) (metres, > 0) of the points
  /// p_i = Z_i K^-1 (u_i, v_i, 1): s_i = A p_i (PointsWithDepthFeatures: (u_i Z_i, v_i Z_i, Z_i),
  /// eq. 4; Points3DFeatures: p_i, eq. 16).
  void update(const Eigen::Ref<const Points2>& pixels,
              const Eigen::Ref<const Eigen::VectorXd>& depths) {
    require_desired("update");
    require_pixels_and_depths(pixels, depths, point_count());
    derived().fill(pixels, depths, s_);
    finish_linear_update("pixels, depths");
  }

  /// The pinhole part of the camera the features were made with (Camera::pinhole).
  const Camera& camera() const { return camera_; }

 protected:
  PixelDepthPointFeatures(const Eigen::Matrix3d& A, const Camera& camera)
      : LinearPointFeatures(A), camera_(camera.pinhole()) {}

  Camera camera_;

 private:
  const Derived& derived() const { return static_cast<const Derived&>(*this); }
};

}  // namespace visualservo
