#pragma once
/// Image points in pixels, the classic IBVS feature, eq. (2).

#include <string>

#include "visualservo/camera/camera.hpp"
#include "visualservo/features/choice_feature_base.hpp"

namespace visualservo {

/// Image points in pixels, eq. (2): the classic IBVS feature.
///
/// s = (u_1, v_1, ..., u_n, v_n) in pixels; L stacks the 2x6 blocks of eq. (2), evaluated at
/// the current pixels and depth estimates, at the desired ones (L*, constant), or as the mean
/// (L + L*) / 2, as chosen. At least 3 points.
///
/// Per iteration: update(pixels, depths) then error() and interaction_matrix(); no heap
/// allocation once the number of points is fixed by set_desired.
/// Pixels here are undistorted pixels (Camera::undistort of what the image shows): the
/// features keep only the camera's pinhole part (Camera::pinhole), docs/conventions.md.
class ImagePointFeatures : public ChoiceFeatureBase {
 public:
  explicit ImagePointFeatures(const Camera& camera,
                              InteractionChoice choice = InteractionChoice::kCurrent);

  /// Desired pixels (n, 2) and depths Z* (n,) (metres, > 0) of the points in the desired view.
  void set_desired(const Eigen::Ref<const Points2>& pixels,
                   const Eigen::Ref<const Eigen::VectorXd>& depths);
  /// Desired features of points (n, 3) given in the desired camera frame.
  void set_desired_from_points(const Eigen::Ref<const Points3>& points_d);

  /// Measured pixels (n, 2) and depth estimates Z (n,) (metres, > 0, used by L only).
  void update(const Eigen::Ref<const Points2>& pixels,
              const Eigen::Ref<const Eigen::VectorXd>& depths);
  /// Ground truth: the features of points (n, 3) in the current camera frame.
  void update_from_points(const Eigen::Ref<const Points3>& points_c);

  /// The pinhole part of the camera the features were made with (Camera::pinhole): the
  /// features are of undistorted pixels, as a Servo measures them.
  const Camera& camera() const { return camera_; }
  /// Number of points of the desired features.
  Eigen::Index point_count() const { return dimension() / 2; }
  std::string repr() const;

 private:
  void fill_interaction(const Eigen::Ref<const Eigen::VectorXd>& s,
                        const Eigen::Ref<const Eigen::VectorXd>& depths,
                        InteractionMatrix& L) const;

  Camera camera_;
  Points2 pixels_ws_;
  Eigen::VectorXd depths_ws_;
};

}  // namespace visualservo
