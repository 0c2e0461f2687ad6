#pragma once
/// Image points in polar coordinates about the principal point: for each point the radius
/// rho = sqrt(x^2 + y^2) and the angle theta = atan2(y, x) of its normalized coordinates
/// (x, y) = (X / Z, Y / Z) (Iwatsuki and Okiyama 2005, cylindrical coordinates; Corke,
/// Spindler and Chaumette 2009, "Combining Cartesian and polar coordinates in IBVS", eq. 4).
///
/// A rotation of the camera about its optical axis moves only the theta's, each at -omega_z:
/// the 180-degree rotation about the optical axis that drives classic IBVS backwards (Chaumette
/// 1998) is then a pure rotation (tests/cpp/test_polar_point_features.cpp).

#include <Eigen/Core>
#include <string>

#include "visualservo/camera/camera.hpp"
#include "visualservo/features/choice_feature_base.hpp"
#include "visualservo/features/degenerate_feature.hpp"

namespace visualservo {

/// The 2x6 interaction matrix of (rho, theta) for the normalized point at radius rho (> 0),
/// angle theta and depth Z (metres), from x_dot and y_dot of eq. (2) with
/// rho_dot = c x_dot + s y_dot and theta_dot = (c y_dot - s x_dot) / rho, c = cos theta,
/// s = sin theta (Corke, Spindler and Chaumette 2009, eq. 6):
///   [[-c/Z, -s/Z, rho/Z, (1 + rho^2) s, -(1 + rho^2) c, 0],
///    [s/(rho Z), -c/(rho Z), 0, c/rho, s/rho, -1]].
///
/// C++: no validation (hot path); the Python binding validates its arguments.
Eigen::Matrix<double, 2, 6> polar_point_interaction(double rho, double theta, double Z);

/// Image points in polar coordinates about the principal point.
///
/// s = (rho_1, theta_1, ..., rho_n, theta_n), radii in normalized units, angles in radians in
/// (-pi, pi]. The angular errors are differences of angles: each theta_i - theta_i* is taken on
/// the branch within pi of the circular mean of all of them, so that a rotation of the whole
/// image (also one of 180 degrees, where the nearest branch is ambiguous) gives one consistent
/// error for every point. L stacks polar_point_interaction at the current points and depth
/// estimates, at the desired ones (constant L*), or the mean (L + L*) / 2. At least 3 points.
///
/// A point at the principal point (rho < minimum_radius(), normalized units) has no angle:
/// set_desired and update then throw DegenerateFeature (a std::invalid_argument) naming the
/// pixels; a Servo task reports it as the status "singular", never NaN. No heap allocation per
/// update once the number of points is set by set_desired.
class PolarPointFeatures : public ChoiceFeatureBase {
 public:
  explicit PolarPointFeatures(const Camera& camera,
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
  Eigen::Index point_count() const { return dimension() / 2; }
  /// Radius (normalized units) below which a point counts as at the principal point.
  static constexpr double minimum_radius() { return 1e-9; }
  std::string repr() const;

 private:
  // (rho, theta) of the pixels into s (cos and sin of theta into cos_sin_, 1 / rho into
  // inverse_rho_); throws naming `name` for a point at the principal point.
  void polar_of(const Eigen::Ref<const Points2>& pixels, Eigen::VectorXd& s, const char* name);
  void fill_interaction(const Eigen::VectorXd& s, const Eigen::Ref<const Eigen::VectorXd>& depths,
                        InteractionMatrix& L) const;

  Camera camera_;
  double inverse_fx_, inverse_fy_;  // normalized coordinates by products
  Points2 cos_sin_, cos_sin_star_;
  Eigen::VectorXd inverse_rho_;
  Points2 pixels_ws_;
  Eigen::VectorXd depths_ws_;
};

}  // namespace visualservo
