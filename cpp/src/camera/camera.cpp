#include "visualservo/camera/camera.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "visualservo/camera/distortion_bound.hpp"
#include "visualservo/core/checks.hpp"

namespace visualservo {

namespace {

[[noreturn]] void fail_undistortion_at(const std::string& name, Eigen::Index i) {
  fail_argument(name, "pixel " + std::to_string(i) +
                          " lies where the distortion model cannot be inverted (outside the "
                          "region the calibration covers, or beyond the lens model's field)");
}

/// Refuses a coefficient of magnitude above kMaxDistortionCoefficient, naming it.
void require_bounded_coefficients(const Eigen::Ref<const Eigen::VectorXd>& distortion,
                                  const char* const* names) {
  for (Eigen::Index i = 0; i < distortion.size(); ++i) {
    if (std::abs(distortion(i)) > kMaxDistortionCoefficient) {
      std::ostringstream os;
      os << names[i] << " (coefficient " << i << ") must be in [-" << kMaxDistortionCoefficient
         << ", " << kMaxDistortionCoefficient << "], got " << distortion(i);
      fail_argument("distortion", os.str());
    }
  }
}

}  // namespace

Camera::Camera(double fx, double fy, double cx, double cy, double skew, int width, int height)
    : fx_(fx), fy_(fy), cx_(cx), cy_(cy), skew_(skew), width_(width), height_(height) {
  require_positive(fx, "fx");
  require_positive(fy, "fy");
  require_finite(cx, "cx");
  require_finite(cy, "cy");
  require_finite(skew, "skew");
  if (width <= 0) fail_argument("width", "must be > 0, got " + std::to_string(width));
  if (height <= 0) fail_argument("height", "must be > 0, got " + std::to_string(height));
  if (width > kMaxImageSide) {
    fail_argument("width", "must be <= " + std::to_string(kMaxImageSide) + " pixels, got " +
                               std::to_string(width));
  }
  if (height > kMaxImageSide) {
    fail_argument("height", "must be <= " + std::to_string(kMaxImageSide) + " pixels, got " +
                                std::to_string(height));
  }
  require_principal_point(cx, width, "cx", "width");
  require_principal_point(cy, height, "cy", "height");
  // Focal lengths so small (denormal) or so large that K^-1 overflows cannot be inverted.
  if (!std::isfinite(1.0 / fx)) fail_argument("fx", "is too small: 1 / fx overflows");
  if (!std::isfinite(1.0 / fy)) fail_argument("fy", "is too small: 1 / fy overflows");
  if (!K_inverse().allFinite()) {
    fail_argument("fx, fy", "K^-1 overflows (fx * fy or the principal point too large or small)");
  }
}

Camera::Camera(double fx, double fy, double cx, double cy, double skew, int width, int height,
               const Eigen::Ref<const Eigen::VectorXd>& distortion)
    : Camera(fx, fy, cx, cy, skew, width, height) {
  set_distortion(distortion);
}

void Camera::set_distortion(const Eigen::Ref<const Eigen::VectorXd>& distortion) {
  const Eigen::Index n = distortion.size();
  if (n != 0 && n != 4 && n != 5 && n != 8 && n != 12 && n != 14) {
    fail_argument("distortion",
                  "expected 0, 4, 5, 8, 12 or 14 coefficients in OpenCV's order (k1, k2, p1, p2[, "
                  "k3[, k4, k5, k6[, s1, s2, s3, s4[, tau_x, tau_y]]]]), got " +
                      std::to_string(n));
  }
  require_finite(distortion, "distortion");
  static constexpr const char* kNames[] = {"k1", "k2", "p1", "p2", "k3", "k4",    "k5",
                                           "k6", "s1", "s2", "s3", "s4", "tau_x", "tau_y"};
  require_bounded_coefficients(distortion, kNames);
  if (n == 14 && (distortion(12) != 0.0 || distortion(13) != 0.0)) {
    fail_argument("distortion", "the tilted-sensor terms tau_x, tau_y must be 0 (not modelled)");
  }
  const Eigen::Index used = std::min<Eigen::Index>(n, 12);
  dist_.head(used) = distortion.head(used);
  distorted_ = (dist_.array() != 0.0).any();
}

Camera::Camera(double fx, double fy, double cx, double cy, double skew, int width, int height,
               const Eigen::Ref<const Eigen::VectorXd>& distortion, LensModel model)
    : Camera(fx, fy, cx, cy, skew, width, height) {
  if (model == LensModel::kPinhole) {
    set_distortion(distortion);
    return;
  }
  if (model != LensModel::kFisheye) fail_argument("model", "unknown lens model");
  if (distortion.size() != 4) {
    fail_argument("distortion", "a fisheye camera takes 4 coefficients (k1, k2, k3, k4), got " +
                                    std::to_string(distortion.size()));
  }
  require_finite(distortion, "distortion");
  static constexpr const char* kNames[] = {"k1", "k2", "k3", "k4"};
  require_bounded_coefficients(distortion, kNames);
  set_up_fisheye(distortion);
}

const char* lens_model_name(LensModel model) { return enum_name(model); }

double Camera::fisheye_theta_d(double theta, double* derivative) const {
  const Eigen::Vector4d& k = fisheye_k_;
  const double t = theta * theta;
  if (derivative) {
    *derivative = 1.0 + t * (3.0 * k(0) + t * (5.0 * k(1) + t * (7.0 * k(2) + t * 9.0 * k(3))));
  }
  return theta * (1.0 + t * (k(0) + t * (k(1) + t * (k(2) + t * k(3)))));
}

void Camera::set_up_fisheye(const Eigen::Ref<const Eigen::VectorXd>& k) {
  model_ = LensModel::kFisheye;
  fisheye_k_ = k;
  distorted_ = true;
  // The first angle in (0, pi/2] where d theta_d / d theta reaches 0: a dense scan, then
  // bisection on the sign change. The derivative is 1 at theta = 0.
  constexpr double half_pi = 1.5707963267948966;
  constexpr int samples = 4096;
  max_angle_ = half_pi;
  double previous = 0.0;
  for (int i = 1; i <= samples; ++i) {
    const double theta = half_pi * i / samples;
    double slope;
    fisheye_theta_d(theta, &slope);
    if (!(slope > 0.0)) {
      double lo = previous, hi = theta;
      for (int it = 0; it < 80; ++it) {
        const double mid = 0.5 * (lo + hi);
        fisheye_theta_d(mid, &slope);
        (slope > 0.0 ? lo : hi) = mid;
      }
      max_angle_ = lo;
      break;
    }
    previous = theta;
  }
  max_theta_d_ = fisheye_theta_d(max_angle_);
  // The image corners' distorted radius: the model must still grow there, unless the corners
  // look beyond 90 deg (a lens whose field exceeds the model's; those pixels have no ray).
  double corner_radius = 0.0;
  for (const double u : {0.0, static_cast<double>(width_)}) {
    for (const double v : {0.0, static_cast<double>(height_)}) {
      const double yd = (v - cy_) / fy_;
      const double xd = (u - cx_ - skew_ * yd) / fx_;
      corner_radius = std::max(corner_radius, std::hypot(xd, yd));
    }
  }
  if (max_angle_ < half_pi && corner_radius > max_theta_d_) {
    std::ostringstream os;
    os << "the fisheye model is not monotonic in the image: theta_d(theta) = theta (1 + k1 "
          "theta^2 + ... + k4 theta^8) stops growing at theta = "
       << max_angle_ * 180.0 / 3.141592653589793 << " deg (theta_d = " << max_theta_d_
       << "), before the image corners (theta_d up to " << corner_radius << ")";
    fail_argument("distortion", os.str());
  }
}

bool Camera::fisheye_distort(double x, double y, double& xd, double& yd, Eigen::Matrix2d* J) const {
  const double r2 = x * x + y * y;
  const double r = std::sqrt(r2);
  if (!std::isfinite(r)) return false;
  const double theta = std::atan(r);
  if (theta > max_angle_) return false;
  double slope;
  const double theta_d = fisheye_theta_d(theta, &slope);
  // Below r = 1e-8 the scale theta_d / r is 1 to rounding (cv::fisheye's threshold).
  const bool tiny = !(r > 1e-8);
  const double scale = tiny ? 1.0 : theta_d / r;
  xd = scale * x;
  yd = scale * y;
  if (J) {
    // (xd, yd) = s(r) (x, y): J = s I + (s'(r) / r) (x, y)^t (x, y), with
    // s'(r) = (theta_d'(theta) / (1 + r^2) - s) / r; its limit at r = 0 is 2 (k1 - 1/3).
    const double g = tiny ? 2.0 * (fisheye_k_(0) - 1.0 / 3.0) : (slope / (1.0 + r2) - scale) / r2;
    (*J)(0, 0) = scale + g * x * x;
    (*J)(0, 1) = g * x * y;
    (*J)(1, 0) = g * x * y;
    (*J)(1, 1) = scale + g * y * y;
    if (!J->allFinite()) return false;
  }
  return std::isfinite(xd) && std::isfinite(yd);
}

bool Camera::fisheye_project(double X, double Y, double Z, double& xd, double& yd) const {
  const double x = X / Z, y = Y / Z;
  if (std::isfinite(x * x + y * y)) return fisheye_distort(x, y, xd, yd, nullptr);
  // X / Z overflows (Z tiny): the angle from the point itself, finite up to 90 deg.
  const double rho = std::hypot(X, Y);
  const double theta = std::atan2(rho, Z);
  if (!(theta <= max_angle_)) return false;
  const double theta_d = fisheye_theta_d(theta);
  xd = theta_d * (X / rho);
  yd = theta_d * (Y / rho);
  return std::isfinite(xd) && std::isfinite(yd);
}

bool Camera::fisheye_undistort(double xd, double yd, double& x, double& y) const {
  if (!std::isfinite(xd) || !std::isfinite(yd)) return false;
  const double rd = std::hypot(xd, yd);
  if (!(rd <= max_theta_d_)) return false;  // beyond the largest angle the model reaches
  if (!(rd > 1e-8)) {
    x = xd;
    y = yd;
    return true;
  }
  // Newton's method on theta_d(theta) = rd from theta = rd (cv::fisheye's start), kept inside
  // the bracket [lo, hi] of the increasing theta_d by bisection when a step leaves it.
  double lo = 0.0, hi = max_angle_, theta = std::min(rd, max_angle_);
  bool converged = false;
  for (int it = 0; it < 100; ++it) {
    double slope;
    const double f = fisheye_theta_d(theta, &slope) - rd;
    if (f == 0.0) {
      converged = true;
      break;
    }
    (f > 0.0 ? hi : lo) = theta;
    double next = theta - f / slope;
    if (!(slope > 0.0) || !(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const double step = std::abs(next - theta);
    theta = next;
    if (step <= 4e-16 * theta) {
      converged = true;
      break;
    }
  }
  if (!converged) return false;
  const double scale = std::tan(theta) / rd;
  x = xd * scale;
  y = yd * scale;
  return std::isfinite(x) && std::isfinite(y);
}

bool Camera::distortion_jacobian_at(double x, double y, Eigen::Matrix2d& J) const {
  if (!distorted_) {
    J.setIdentity();
    return true;
  }
  double xd, yd;
  return distort_normalized(x, y, xd, yd, &J) && J.allFinite();
}

Eigen::Matrix<double, Eigen::Dynamic, 4, Eigen::RowMajor> Camera::distortion_jacobian(
    const Eigen::Ref<const Points2>& normalized) const {
  require_finite(normalized, "normalized");
  Eigen::Matrix<double, Eigen::Dynamic, 4, Eigen::RowMajor> out(normalized.rows(), 4);
  for (Eigen::Index i = 0; i < normalized.rows(); ++i) {
    Eigen::Matrix2d J;
    if (!distortion_jacobian_at(normalized(i, 0), normalized(i, 1), J)) {
      fail_argument("normalized",
                    "point " + std::to_string(i) + " lies where the distortion model is undefined");
    }
    out.row(i) << J(0, 0), J(0, 1), J(1, 0), J(1, 1);
  }
  return out;
}

Eigen::Matrix<double, Eigen::Dynamic, 4, Eigen::RowMajor> Camera::normalize_jacobian(
    const Eigen::Ref<const Points2>& pixels) const {
  const Points2 xy = normalize(pixels);
  Eigen::Matrix2d K_inv;  // d(xd, yd)/d(u, v)
  K_inv << 1.0 / fx_, -skew_ / (fx_ * fy_), 0.0, 1.0 / fy_;
  Eigen::Matrix<double, Eigen::Dynamic, 4, Eigen::RowMajor> out(pixels.rows(), 4);
  for (Eigen::Index i = 0; i < pixels.rows(); ++i) {
    Eigen::Matrix2d J;
    const double det = distortion_jacobian_at(xy(i, 0), xy(i, 1), J) ? J.determinant() : 0.0;
    if (!(det > 0.0) || !std::isfinite(det)) fail_undistortion_at("pixels", i);
    const Eigen::Matrix2d D = J.inverse() * K_inv;
    out.row(i) << D(0, 0), D(0, 1), D(1, 0), D(1, 1);
  }
  return out;
}

Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor> Camera::project_jacobian(
    const Eigen::Ref<const Points3>& points_c) const {
  Points2 pixels(points_c.rows(), 2);
  project(points_c, pixels);      // the same checks and errors
  Eigen::Matrix<double, 2, 2> F;  // d(u, v)/d(xd, yd)
  F << fx_, skew_, 0.0, fy_;
  Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor> out(points_c.rows(), 6);
  for (Eigen::Index i = 0; i < points_c.rows(); ++i) {
    const double X = points_c(i, 0), Y = points_c(i, 1), Z = points_c(i, 2);
    const double x = X / Z, y = Y / Z;
    Eigen::Matrix<double, 2, 3> P;  // d(x, y)/d(X, Y, Z)
    P << 1.0 / Z, 0.0, -x / Z, 0.0, 1.0 / Z, -y / Z;
    Eigen::Matrix2d J;
    if (!distortion_jacobian_at(x, y, J)) {
      fail_argument("points_c",
                    "point " + std::to_string(i) + " lies where the distortion model is undefined");
    }
    const Eigen::Matrix<double, 2, 3> D = F * J * P;
    if (!D.allFinite()) {
      fail_argument("points_c", "point " + std::to_string(i) +
                                    ": the Jacobian overflows (a point too close to Z = 0)");
    }
    out.row(i) << D(0, 0), D(0, 1), D(0, 2), D(1, 0), D(1, 1), D(1, 2);
  }
  return out;
}

Camera Camera::from_opencv(const Eigen::Matrix3d& K,
                           const Eigen::Ref<const Eigen::VectorXd>& distortion, int width,
                           int height, LensModel model) {
  const Camera pinhole = from_matrix(K, width, height);
  return Camera(pinhole.fx_, pinhole.fy_, pinhole.cx_, pinhole.cy_, pinhole.skew_, width, height,
                distortion, model);
}

Eigen::VectorXd Camera::distortion() const {
  if (model_ == LensModel::kFisheye) return fisheye_k_;
  Eigen::Index n = 5;
  if ((dist_.segment<3>(5).array() != 0.0).any()) n = 8;
  if ((dist_.tail<4>().array() != 0.0).any()) n = 12;
  return dist_.head(n);
}

Camera Camera::pinhole() const { return Camera(fx_, fy_, cx_, cy_, skew_, width_, height_); }

bool Camera::distort_normalized(double x, double y, double& xd, double& yd,
                                Eigen::Matrix2d* jacobian) const {
  if (model_ == LensModel::kFisheye) return fisheye_distort(x, y, xd, yd, jacobian);
  const Distortion& k = dist_;
  const double r2 = x * x + y * y;
  const double num = 1.0 + r2 * (k(0) + r2 * (k(1) + r2 * k(4)));
  const double den = 1.0 + r2 * (k(5) + r2 * (k(6) + r2 * k(7)));
  if (!(den > 0.0)) return false;
  const double radial = num / den;
  const double xy = x * y;
  xd = x * radial + 2.0 * k(2) * xy + k(3) * (r2 + 2.0 * x * x) + r2 * (k(8) + r2 * k(9));
  yd = y * radial + k(2) * (r2 + 2.0 * y * y) + 2.0 * k(3) * xy + r2 * (k(10) + r2 * k(11));
  if (jacobian) {
    const double dnum = k(0) + r2 * (2.0 * k(1) + 3.0 * r2 * k(4));
    const double dden = k(5) + r2 * (2.0 * k(6) + 3.0 * r2 * k(7));
    const double dradial = (dnum * den - num * dden) / (den * den);  // d radial / d r^2
    const double prism_x = k(8) + 2.0 * r2 * k(9), prism_y = k(10) + 2.0 * r2 * k(11);
    Eigen::Matrix2d& J = *jacobian;
    J(0, 0) = radial + 2.0 * x * x * dradial + 2.0 * k(2) * y + 6.0 * k(3) * x + 2.0 * x * prism_x;
    J(0, 1) = 2.0 * x * y * dradial + 2.0 * k(2) * x + 2.0 * k(3) * y + 2.0 * y * prism_x;
    J(1, 0) = 2.0 * x * y * dradial + 2.0 * k(2) * x + 2.0 * k(3) * y + 2.0 * x * prism_y;
    J(1, 1) = radial + 2.0 * y * y * dradial + 6.0 * k(2) * y + 2.0 * k(3) * x + 2.0 * y * prism_y;
  }
  return std::isfinite(xd) && std::isfinite(yd);
}

bool Camera::undistort_normalized(double xd, double yd, double& x, double& y) const {
  if (!distorted_) {
    x = xd;
    y = yd;
    return true;
  }
  if (model_ == LensModel::kFisheye) return fisheye_undistort(xd, yd, x, y);
  if (!std::isfinite(xd) || !std::isfinite(yd)) return false;
  // Newton's method on D(x, y) = (xd, yd), from cv::undistortPoints' start x = xd, y = yd, with
  // the step halved while the residual grows (a damped step keeps it inside the model's domain).
  const double tolerance = 1e-15 * (1.0 + std::abs(xd) + std::abs(yd));
  x = xd;
  y = yd;
  double fx, fy;
  Eigen::Matrix2d J;
  if (!distort_normalized(x, y, fx, fy, &J)) return false;
  double rx = fx - xd, ry = fy - yd;
  double residual = std::hypot(rx, ry);
  // A solution on a fold of the model (where it turns back, J not orientation-preserving) is
  // not the preimage of a pixel the camera sees.
  const auto unfolded = [&J]() { return J(0, 0) * J(1, 1) - J(0, 1) * J(1, 0) > 0.0; };
  for (int step = 0; step < 50; ++step) {
    if (residual <= tolerance) return unfolded();
    const double det = J(0, 0) * J(1, 1) - J(0, 1) * J(1, 0);
    if (!(std::abs(det) > 0.0) || !std::isfinite(det)) return false;
    const double dx = -(J(1, 1) * rx - J(0, 1) * ry) / det;
    const double dy = -(-J(1, 0) * rx + J(0, 0) * ry) / det;
    double scale = 1.0;
    bool improved = false;
    for (int halving = 0; halving < 30; ++halving, scale *= 0.5) {
      const double nx = x + scale * dx, ny = y + scale * dy;
      double gx, gy;
      Eigen::Matrix2d Jn;
      if (!distort_normalized(nx, ny, gx, gy, &Jn)) continue;
      const double nr = std::hypot(gx - xd, gy - yd);
      if (nr < residual) {
        x = nx;
        y = ny;
        rx = gx - xd;
        ry = gy - yd;
        residual = nr;
        J = Jn;
        improved = true;
        break;
      }
    }
    if (!improved) return residual <= 64.0 * tolerance && unfolded();  // floating-point floor
  }
  return residual <= tolerance && unfolded();
}

Camera Camera::from_matrix(const Eigen::Matrix3d& K, int width, int height) {
  require_camera_matrix(K, "K");
  try {
    return Camera(K(0, 0), K(1, 1), K(0, 2), K(1, 2), K(0, 1), width, height);
  } catch (const std::invalid_argument& error) {
    // Name the argument the caller wrote: K (its entries), or width / height.
    const std::string what = error.what();
    if (what.rfind("width", 0) == 0 || what.rfind("height", 0) == 0) throw;
    throw std::invalid_argument("K: " + what);
  }
}

Eigen::Matrix3d Camera::K() const {
  Eigen::Matrix3d K;
  K << fx_, skew_, cx_, 0.0, fy_, cy_, 0.0, 0.0, 1.0;
  return K;
}

Eigen::Matrix3d Camera::K_inverse() const {
  Eigen::Matrix3d Ki;
  Ki << 1.0 / fx_, -skew_ / (fx_ * fy_), (skew_ * cy_ - cx_ * fy_) / (fx_ * fy_), 0.0, 1.0 / fy_,
      -cy_ / fy_, 0.0, 0.0, 1.0;
  return Ki;
}

template <typename Pixels>
bool Camera::project_rows(const Eigen::Ref<const Points3>& points_c, Pixels& pixels) const {
  for (Eigen::Index i = 0; i < points_c.rows(); ++i) {
    const double X = points_c(i, 0), Y = points_c(i, 1), Z = points_c(i, 2);
    if (!(Z > 0.0) || !std::isfinite(X) || !std::isfinite(Y) || !std::isfinite(Z)) return false;
    double x = X / Z, y = Y / Z;
    if (distorted_) {
      double xd, yd;
      if (model_ == LensModel::kFisheye ? !fisheye_project(X, Y, Z, xd, yd)
                                        : !distort_normalized(x, y, xd, yd))
        return false;
      x = xd;
      y = yd;
    }
    pixels(i, 0) = fx_ * x + skew_ * y + cx_;
    pixels(i, 1) = fy_ * y + cy_;
    // A point so close to the plane Z = 0 (or so far off axis) that its pixel overflows.
    if (!std::isfinite(pixels(i, 0)) || !std::isfinite(pixels(i, 1))) return false;
  }
  return true;
}

bool Camera::try_project(const Eigen::Ref<const Points3>& points_c, Points2& pixels) const {
  if (pixels.rows() != points_c.rows()) pixels.resize(points_c.rows(), 2);
  return project_rows(points_c, pixels);
}

Points2 Camera::project(const Eigen::Ref<const Points3>& points_c) const {
  Points2 pixels(points_c.rows(), 2);
  project(points_c, pixels);
  return pixels;
}

void Camera::project(const Eigen::Ref<const Points3>& points_c, Eigen::Ref<Points2> pixels) const {
  require_finite(points_c, "points_c");
  for (Eigen::Index i = 0; i < points_c.rows(); ++i) {
    if (!(points_c(i, 2) > 0.0)) {
      std::ostringstream os;
      os << "point " << i << " has Z = " << points_c(i, 2)
         << " <= 0: it is at or behind the camera (at or beyond 90 deg off the optical axis) and "
            "cannot be projected";
      fail_argument("points_c", os.str());
    }
  }
  if (pixels.rows() != points_c.rows())
    fail_argument("pixels", "must have as many rows as points_c");
  if (!project_rows(points_c, pixels)) {
    if (model_ == LensModel::kFisheye) {
      std::ostringstream os;
      os << "a point lies beyond the fisheye model's field: more than "
         << max_angle_ * 180.0 / 3.141592653589793
         << " deg off the optical axis, where theta_d stops growing";
      fail_argument("points_c", os.str());
    }
    fail_argument("points_c", "a pixel overflows (a point too close to the plane Z = 0)");
  }
}

namespace {

[[noreturn]] void fail_undistortion(const std::string& name, Eigen::Index i) {
  fail_undistortion_at(name, i);
}

[[noreturn]] void fail_distortion(const std::string& name, Eigen::Index i) {
  fail_argument(name, "point " + std::to_string(i) +
                          " lies where the rational distortion model is undefined (denominator "
                          "<= 0)");
}

}  // namespace

Points2 Camera::normalize(const Eigen::Ref<const Points2>& pixels) const {
  require_finite(pixels, "pixels");
  Points2 xy(pixels.rows(), 2);
  for (Eigen::Index i = 0; i < pixels.rows(); ++i) {
    const double y = (pixels(i, 1) - cy_) / fy_;
    const double x = (pixels(i, 0) - cx_ - skew_ * y) / fx_;
    if (!undistort_normalized(x, y, xy(i, 0), xy(i, 1))) fail_undistortion("pixels", i);
  }
  require_finite_result(xy, "pixels", "too large: the normalized coordinates overflow");
  return xy;
}

Points2 Camera::denormalize(const Eigen::Ref<const Points2>& normalized) const {
  require_finite(normalized, "normalized");
  Points2 uv(normalized.rows(), 2);
  for (Eigen::Index i = 0; i < normalized.rows(); ++i) {
    double x = normalized(i, 0), y = normalized(i, 1);
    if (distorted_) {
      double xd, yd;
      if (!distort_normalized(x, y, xd, yd)) fail_distortion("normalized", i);
      x = xd;
      y = yd;
    }
    uv(i, 0) = fx_ * x + skew_ * y + cx_;
    uv(i, 1) = fy_ * y + cy_;
  }
  require_finite_result(uv, "normalized", "too large: the pixels overflow");
  return uv;
}

bool Camera::try_undistort(const Eigen::Ref<const Points2>& pixels, Eigen::Ref<Points2> out) const {
  if (out.rows() != pixels.rows()) return false;
  for (Eigen::Index i = 0; i < pixels.rows(); ++i) {
    const double u = pixels(i, 0), v = pixels(i, 1);
    if (!std::isfinite(u) || !std::isfinite(v)) return false;
    if (!distorted_) {
      out(i, 0) = u;
      out(i, 1) = v;
      continue;
    }
    const double yd = (v - cy_) / fy_;
    const double xd = (u - cx_ - skew_ * yd) / fx_;
    double x, y;
    if (!undistort_normalized(xd, yd, x, y)) return false;
    out(i, 0) = fx_ * x + skew_ * y + cx_;
    out(i, 1) = fy_ * y + cy_;
  }
  return true;
}

Points2 Camera::undistort(const Eigen::Ref<const Points2>& pixels) const {
  require_finite(pixels, "pixels");
  Points2 out(pixels.rows(), 2);
  if (!try_undistort(pixels, out)) {
    for (Eigen::Index i = 0; i < pixels.rows(); ++i) {
      double x, y;
      const double yd = (pixels(i, 1) - cy_) / fy_;
      if (!undistort_normalized((pixels(i, 0) - cx_ - skew_ * yd) / fx_, yd, x, y)) {
        fail_undistortion("pixels", i);
      }
    }
  }
  return out;
}

Points2 Camera::distort(const Eigen::Ref<const Points2>& undistorted) const {
  require_finite(undistorted, "undistorted");
  Points2 out(undistorted.rows(), 2);
  for (Eigen::Index i = 0; i < undistorted.rows(); ++i) {
    const double y = (undistorted(i, 1) - cy_) / fy_;
    const double x = (undistorted(i, 0) - cx_ - skew_ * y) / fx_;
    double xd = x, yd = y;
    if (distorted_ && !distort_normalized(x, y, xd, yd)) fail_distortion("undistorted", i);
    out(i, 0) = fx_ * xd + skew_ * yd + cx_;
    out(i, 1) = fy_ * yd + cy_;
  }
  return out;
}

Eigen::Array<bool, Eigen::Dynamic, 1> Camera::in_view(const Eigen::Ref<const Points2>& pixels,
                                                      double margin) const {
  require_finite(margin, "margin");
  Eigen::Array<bool, Eigen::Dynamic, 1> inside(pixels.rows());
  for (Eigen::Index i = 0; i < pixels.rows(); ++i) {
    const double u = pixels(i, 0), v = pixels(i, 1);
    inside(i) = u >= margin && u <= width_ - margin && v >= margin && v <= height_ - margin;
  }
  return inside;
}

bool Camera::all_in_view(const Eigen::Ref<const Points2>& pixels, double margin) const {
  return in_view(pixels, margin).all();
}

double Camera::border_distance(const Eigen::Ref<const Points2>& pixels) const {
  // A NaN pixel has no distance (whichever coordinate holds it): refused, as is inf.
  require_finite(pixels, "pixels");
  if (pixels.rows() == 0) fail_argument("pixels", "no pixels: no border distance");
  double closest = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < pixels.rows(); ++i) {
    const double u = pixels(i, 0), v = pixels(i, 1);
    const double d = std::min(std::min(u, width_ - u), std::min(v, height_ - v));
    closest = std::min(closest, d);
  }
  return closest;
}

Eigen::Array<bool, Eigen::Dynamic, 1> Camera::sees(const Eigen::Ref<const Points3>& points_c,
                                                   double margin) const {
  require_finite(margin, "margin");
  Eigen::Array<bool, Eigen::Dynamic, 1> visible(points_c.rows());
  for (Eigen::Index i = 0; i < points_c.rows(); ++i) {
    const double Z = points_c(i, 2);
    if (!(Z > 0.0) || !points_c.row(i).allFinite()) {
      visible(i) = false;
      continue;
    }
    double x = points_c(i, 0) / Z, y = points_c(i, 1) / Z;
    if (distorted_) {
      double xd, yd;
      if (model_ == LensModel::kFisheye
              ? !fisheye_project(points_c(i, 0), points_c(i, 1), Z, xd, yd)
              : !distort_normalized(x, y, xd, yd)) {
        visible(i) = false;
        continue;
      }
      x = xd;
      y = yd;
    }
    const double u = fx_ * x + skew_ * y + cx_, v = fy_ * y + cy_;
    visible(i) = u >= margin && u <= width_ - margin && v >= margin && v <= height_ - margin;
  }
  return visible;
}

double Camera::horizontal_fov() const {
  if (model_ == LensModel::kFisheye)
    return fisheye_angle(cx_ / fx_) + fisheye_angle((width_ - cx_) / fx_);
  return std::atan2(cx_, fx_) + std::atan2(width_ - cx_, fx_);
}

double Camera::vertical_fov() const {
  if (model_ == LensModel::kFisheye)
    return fisheye_angle(cy_ / fy_) + fisheye_angle((height_ - cy_) / fy_);
  return std::atan2(cy_, fy_) + std::atan2(height_ - cy_, fy_);
}

double Camera::fisheye_angle(double radius) const {
  radius = std::abs(radius);
  if (!(radius < max_theta_d_)) return max_angle_;
  double x, y;
  if (!fisheye_undistort(radius, 0.0, x, y)) return max_angle_;
  return std::atan(x);
}

std::string Camera::repr() const {
  std::ostringstream os;
  os << "Camera(fx=" << fx_ << ", fy=" << fy_ << ", cx=" << cx_ << ", cy=" << cy_
     << ", skew=" << skew_ << ", width=" << width_ << ", height=" << height_;
  if (distorted_) {
    const Eigen::VectorXd d = distortion();
    os << ", distortion=[";
    for (Eigen::Index i = 0; i < d.size(); ++i) os << (i ? ", " : "") << d(i);
    os << "]";
  }
  if (model_ == LensModel::kFisheye) os << ", model='fisheye'";
  os << ")";
  return os.str();
}

}  // namespace visualservo
