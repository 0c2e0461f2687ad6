#pragma once
/// A pinhole camera (intrinsics K, the paper's A of eq. 3, and image size) with OpenCV's lens
/// distortion model (radial k1, k2, k3, tangential p1, p2, rational k4, k5, k6, thin prism
/// s1-s4), or OpenCV's fisheye model (equidistant, Kannala-Brandt, k1..k4), so that pixels
/// measured by a calibrated camera can be fed to the controllers.

#include <Eigen/Core>
#include <string>

#include "visualservo/core/checks.hpp"
#include "visualservo/core/enum_names.hpp"
#include "visualservo/core/types.hpp"

namespace visualservo {

/// The lens model. kPinhole: OpenCV's standard model (cv::projectPoints), the pinhole with
/// optional radial, tangential, rational and thin-prism distortion. kFisheye: OpenCV's fisheye
/// model (cv::fisheye::projectPoints; ROS camera_info "equidistant"): with theta the angle of the
/// ray off the optical axis, the image radius is
/// theta_d = theta (1 + k1 theta^2 + k2 theta^4 + k3 theta^6 + k4 theta^8).
enum class LensModel { kPinhole, kFisheye };

template <>
struct EnumNames<LensModel> {
  static constexpr const char* noun = "lens model";
  static constexpr const char* argument = "model";
  static constexpr EnumName<LensModel> table[] = {
      {LensModel::kPinhole, "pinhole"},
      {LensModel::kFisheye, "fisheye"},
  };
};

/// Pinhole camera with OpenCV's lens distortion model.
///
/// Pixels (u right, v down) from normalized coordinates x = X/Z, y = Y/Z (docs/conventions.md):
/// with r^2 = x^2 + y^2 and OpenCV's model (cv::projectPoints),
///   radial = (1 + k1 r^2 + k2 r^4 + k3 r^6) / (1 + k4 r^2 + k5 r^4 + k6 r^6),
///   xd = x radial + 2 p1 x y + p2 (r^2 + 2 x^2) + s1 r^2 + s2 r^4,
///   yd = y radial + p1 (r^2 + 2 y^2) + 2 p2 x y + s3 r^2 + s4 r^4,
///   u = fx xd + skew yd + cx, v = fy yd + cy.
/// Without distortion (all coefficients zero) xd = x, yd = y: the paper's pinhole, eq. (3).
/// The image covers 0 <= u <= width, 0 <= v <= height.
///
/// With LensModel::kFisheye (OpenCV's cv::fisheye), for a point (X, Y, Z), Z > 0:
///   r = sqrt(x^2 + y^2), theta = atan(r) (the angle off the optical axis, below 90 deg),
///   theta_d = theta (1 + k1 theta^2 + k2 theta^4 + k3 theta^6 + k4 theta^8),
///   xd = (theta_d / r) x, yd = (theta_d / r) y, and u, v as above (OpenCV's alpha = skew / fx).
/// The model must grow with theta inside the image (the constructor refuses coefficients whose
/// theta_d turns back before it reaches the image corners); a ray beyond the angle where it
/// turns back (at most 90 deg) projects nowhere: try_project is false, project throws.
///
/// The controllers work on undistorted coordinates: `normalize` and `undistort` invert the
/// distortion (by Newton iteration from cv::undistortPoints' start), and the features and pose
/// estimators use the camera's `pinhole()` part on undistorted pixels. With the right model the
/// distortion then changes nothing; with a wrong one it acts as a calibration error.
class Camera {
 public:
  /// Distortion coefficients in OpenCV's order: k1, k2, p1, p2, k3, k4, k5, k6, s1, s2, s3, s4.
  using Distortion = Eigen::Matrix<double, 12, 1>;

  /// Largest image side (pixels): 32768, beyond the widest sensors, so that width * height
  /// (at most 2^30) indexes an image with an int.
  static constexpr int kMaxImageSide = kMaxCameraImageSide;
  /// How far outside the image the principal point may lie, in image sizes: -10 width <= cx <=
  /// 11 width and -10 height <= cy <= 11 height (a cropped image moves it out of the image,
  /// never by ten image sizes).
  static constexpr double kMaxPrincipalPointOffset = kMaxCameraPrincipalPointOffset;

  /// fx = a_u, fy = a_v, skew = a_uv (pixels); cx = u0, cy = v0 (pixels); width, height (pixels).
  /// Throws std::invalid_argument for non-positive focal lengths, an image side outside
  /// [1, 32768], non-finite values, a principal point more than 10 image sizes outside the image
  /// (cx outside [-10 width, 11 width], cy likewise), or intrinsics whose K^-1 overflows.
  Camera(double fx, double fy, double cx, double cy, double skew, int width, int height);

  /// The same with distortion coefficients in OpenCV's order and count: 0 (none), 4 (k1, k2, p1,
  /// p2), 5 (+ k3), 8 (+ k4, k5, k6), 12 (+ s1..s4) or 14 (+ tau_x, tau_y, which must be 0: the
  /// tilted sensor is not modelled). Throws std::invalid_argument naming "distortion" otherwise.
  Camera(double fx, double fy, double cx, double cy, double skew, int width, int height,
         const Eigen::Ref<const Eigen::VectorXd>& distortion);

  /// The same with a lens model: for kPinhole as above; for kFisheye exactly 4 coefficients
  /// (k1, k2, k3, k4) of cv::fisheye. Throws std::invalid_argument naming "distortion" for
  /// another count, non-finite coefficients, or fisheye coefficients with which theta_d is not
  /// increasing over the angles that the image covers (the model would fold inside the image).
  Camera(double fx, double fy, double cx, double cy, double skew, int width, int height,
         const Eigen::Ref<const Eigen::VectorXd>& distortion, LensModel model);

  /// From an OpenCV-style camera matrix [[fx, skew, cx], [0, fy, cy], [0, 0, 1]]; errors in K
  /// name "K".
  static Camera from_matrix(const Eigen::Matrix3d& K, int width, int height);

  /// From OpenCV's calibration: camera matrix K, distortion coefficients (as above) and size.
  static Camera from_opencv(const Eigen::Matrix3d& K,
                            const Eigen::Ref<const Eigen::VectorXd>& distortion, int width,
                            int height, LensModel model = LensModel::kPinhole);

  double fx() const { return fx_; }
  double fy() const { return fy_; }
  double cx() const { return cx_; }
  double cy() const { return cy_; }
  double skew() const { return skew_; }
  int width() const { return width_; }
  int height() const { return height_; }

  /// Distortion coefficients in OpenCV's order, as many as the model uses: 5 (k1, k2, p1, p2, k3)
  /// unless k4-k6 are non-zero (8) or s1-s4 are (12). Zeros for a pinhole camera. For a fisheye
  /// camera its 4 coefficients k1..k4.
  Eigen::VectorXd distortion() const;
  /// All 12 coefficients (k1, k2, p1, p2, k3, k4, k5, k6, s1, s2, s3, s4) of the pinhole model
  /// (zeros for a fisheye camera).
  const Distortion& distortion_coefficients() const { return dist_; }
  /// True if any distortion coefficient is non-zero, and always for a fisheye camera (its image
  /// radius is theta_d, not tan theta, even with k = 0).
  bool has_distortion() const { return distorted_; }
  /// The lens model.
  LensModel model() const { return model_; }
  /// The largest angle off the optical axis (radians, at most pi/2) up to which the fisheye
  /// model's theta_d grows: rays beyond it project nowhere. pi/2 for the pinhole model.
  double max_angle() const { return max_angle_; }
  /// The same intrinsics and size without distortion: the model of undistorted pixels.
  Camera pinhole() const;

  /// The intrinsic matrix K = A of eq. (3).
  Eigen::Matrix3d K() const;
  /// K^-1 in closed form.
  Eigen::Matrix3d K_inverse() const;

  /// Pixels (n, 2) of points (n, 3) given in the camera frame (metres). Throws
  /// std::invalid_argument if a point is not finite or has Z <= 0 (at or behind the camera), or
  /// if its pixel overflows.
  Points2 project(const Eigen::Ref<const Points3>& points_c) const;

  /// The same into a caller-owned array `pixels` of n rows (a numpy array's buffer, say): the
  /// same checks, errors and arithmetic, no heap allocation. Throws std::invalid_argument naming
  /// "pixels" if its number of rows is not n.
  void project(const Eigen::Ref<const Points3>& points_c, Eigen::Ref<Points2> pixels) const;

  /// The same into a caller-owned array (resized only if its size differs), without throwing:
  /// returns false, leaving `pixels` unspecified, if a point is not finite, has Z <= 0 or a
  /// pixel that overflows.
  bool try_project(const Eigen::Ref<const Points3>& points_c, Points2& pixels) const;

  /// Undistorted normalized coordinates (x, y) (n, 2) of pixels (n, 2): K^-1, then the inverse
  /// of the distortion (as cv::undistortPoints without R and P). Throws std::invalid_argument
  /// naming "pixels" if a pixel is not finite or lies where the distortion cannot be inverted.
  Points2 normalize(const Eigen::Ref<const Points2>& pixels) const;

  /// Pixels (n, 2) of undistorted normalized coordinates (n, 2): distortion, then K. The
  /// inverse of normalize.
  Points2 denormalize(const Eigen::Ref<const Points2>& normalized) const;

  /// Undistorted pixels (n, 2): K applied to normalize(pixels), the pixels a distortion-free
  /// camera with the same K would see (cv::undistortPoints with P = K). The identity without
  /// distortion.
  Points2 undistort(const Eigen::Ref<const Points2>& pixels) const;

  /// Distorted pixels (n, 2) of undistorted pixels (n, 2): the inverse of undistort.
  Points2 distort(const Eigen::Ref<const Points2>& undistorted) const;

  /// undistort into a caller-owned array of the same size (may be `pixels` itself), without
  /// throwing or allocating: false if a pixel is not finite or the inversion does not converge.
  bool try_undistort(const Eigen::Ref<const Points2>& pixels, Eigen::Ref<Points2> out) const;

  /// Distorted normalized coordinates (xd, yd) of undistorted ones (x, y), and the Jacobian
  /// d(xd, yd)/d(x, y) if `jacobian` is not null. False if the rational denominator is <= 0.
  bool distort_normalized(double x, double y, double& xd, double& yd,
                          Eigen::Matrix2d* jacobian = nullptr) const;

  /// Undistorted normalized coordinates of distorted ones: Newton's method on the distortion
  /// map, started at OpenCV's fixed-point iterate; converged when the residual is below 1e-15.
  /// False (x, y unspecified) if it does not converge within 50 steps.
  bool undistort_normalized(double xd, double yd, double& x, double& y) const;

  /// d(xd, yd)/d(x, y) per point (n, 4), rows (dxd/dx, dxd/dy, dyd/dx, dyd/dy), of undistorted
  /// normalized coordinates (n, 2): the Jacobian of the distortion. Throws std::invalid_argument
  /// naming "normalized" where the model is undefined.
  Eigen::Matrix<double, Eigen::Dynamic, 4, Eigen::RowMajor> distortion_jacobian(
      const Eigen::Ref<const Points2>& normalized) const;

  /// d(x, y)/d(u, v) per pixel (n, 4), rows (dx/du, dx/dv, dy/du, dy/dv): the Jacobian of
  /// normalize. Throws std::invalid_argument naming "pixels" as normalize does.
  Eigen::Matrix<double, Eigen::Dynamic, 4, Eigen::RowMajor> normalize_jacobian(
      const Eigen::Ref<const Points2>& pixels) const;

  /// d(u, v)/d(X, Y, Z) per point (n, 6), rows (du/dX, du/dY, du/dZ, dv/dX, dv/dY, dv/dZ): the
  /// Jacobian of project. Throws std::invalid_argument naming "points_c" as project does.
  Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor> project_jacobian(
      const Eigen::Ref<const Points3>& points_c) const;

  /// Per point: margin <= u <= width - margin and margin <= v <= height - margin (false for a
  /// NaN or inf pixel). Throws std::invalid_argument for a non-finite margin.
  Eigen::Array<bool, Eigen::Dynamic, 1> in_view(const Eigen::Ref<const Points2>& pixels,
                                                double margin = 0.0) const;

  /// True if every pixel is in view (with `margin`).
  bool all_in_view(const Eigen::Ref<const Points2>& pixels, double margin = 0.0) const;

  /// Smallest signed distance (pixels) of any of the pixels to the image border: positive
  /// inside, negative outside. Throws std::invalid_argument naming "pixels" for no pixels (no
  /// distance: never +inf, docs/conventions.md) or a NaN or inf coordinate.
  double border_distance(const Eigen::Ref<const Points2>& pixels) const;

  /// Per point in the camera frame: in front of the camera (Z > 0) and projecting into the image
  /// (false for a non-finite point). Throws std::invalid_argument for a non-finite margin.
  Eigen::Array<bool, Eigen::Dynamic, 1> sees(const Eigen::Ref<const Points3>& points_c,
                                             double margin = 0.0) const;

  /// Full horizontal and vertical fields of view (radians), for zero skew (a fisheye camera's
  /// through its model, each half at most max_angle()).
  double horizontal_fov() const;
  /// Full vertical field of view, radians.
  double vertical_fov() const;

  std::string repr() const;

 private:
  // try_project's loop into `pixels` (n rows): a plain Points2 or a view of one.
  template <typename Pixels>
  bool project_rows(const Eigen::Ref<const Points3>& points_c, Pixels& pixels) const;

  // The fisheye model: pixels' distorted normalized coordinates of a point (X, Y, Z), Z > 0, from
  // its angle off axis (finite even where X / Z overflows); false beyond max_angle_.
  bool fisheye_project(double X, double Y, double Z, double& xd, double& yd) const;
  // theta_d(theta) and its derivative.
  double fisheye_theta_d(double theta, double* derivative = nullptr) const;
  // The fisheye distortion of normalized (x, y), optionally with its Jacobian.
  bool fisheye_distort(double x, double y, double& xd, double& yd, Eigen::Matrix2d* J) const;
  bool fisheye_undistort(double xd, double yd, double& x, double& y) const;
  // The angle off axis (radians) of a distorted normalized radius (max_angle_ beyond it).
  double fisheye_angle(double radius) const;
  // The pinhole model's coefficients (checked as the constructor documents).
  void set_distortion(const Eigen::Ref<const Eigen::VectorXd>& distortion);
  // max_angle_ from the coefficients, and the check that the model grows over the image.
  void set_up_fisheye(const Eigen::Ref<const Eigen::VectorXd>& k);
  // The Jacobian of the distortion at (x, y) (the identity without it); false where undefined.
  bool distortion_jacobian_at(double x, double y, Eigen::Matrix2d& J) const;

  double fx_, fy_, cx_, cy_, skew_;
  int width_, height_;
  Distortion dist_ = Distortion::Zero();
  bool distorted_ = false;
  LensModel model_ = LensModel::kPinhole;
  Eigen::Vector4d fisheye_k_ = Eigen::Vector4d::Zero();
  double max_angle_ = 1.5707963267948966;
  double max_theta_d_ = 1.5707963267948966;  // theta_d(max_angle_)
};

/// "pinhole", "fisheye".
const char* lens_model_name(LensModel model);

}  // namespace visualservo
