#include "visualservo/camera/camera.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "visualservo/core/checks.hpp"

namespace visualservo {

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
  const auto require_principal = [](double c, int size, const char* name, const char* side) {
    const double reach = kMaxPrincipalPointOffset * size;
    if (c < -reach || c > size + reach) {
      std::ostringstream os;
      os << "must lie within " << kMaxPrincipalPointOffset << " image " << side
         << "s of the image, in [" << -reach << ", " << size + reach << "], got " << c;
      fail_argument(name, os.str());
    }
  };
  require_principal(cx, width, "cx", "width");
  require_principal(cy, height, "cy", "height");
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
  const Eigen::Index n = distortion.size();
  if (n != 0 && n != 4 && n != 5 && n != 8 && n != 12 && n != 14) {
    fail_argument("distortion",
                  "expected 0, 4, 5, 8, 12 or 14 coefficients in OpenCV's order (k1, k2, p1, p2[, "
                  "k3[, k4, k5, k6[, s1, s2, s3, s4[, tau_x, tau_y]]]]), got " +
                      std::to_string(n));
  }
  require_finite(distortion, "distortion");
  if (n == 14 && (distortion(12) != 0.0 || distortion(13) != 0.0)) {
    fail_argument("distortion", "the tilted-sensor terms tau_x, tau_y must be 0 (not modelled)");
  }
  const Eigen::Index used = std::min<Eigen::Index>(n, 12);
  dist_.head(used) = distortion.head(used);
  distorted_ = (dist_.array() != 0.0).any();
}

Camera Camera::from_opencv(const Eigen::Matrix3d& K,
                           const Eigen::Ref<const Eigen::VectorXd>& distortion, int width,
                           int height) {
  const Camera pinhole = from_matrix(K, width, height);
  return Camera(pinhole.fx_, pinhole.fy_, pinhole.cx_, pinhole.cy_, pinhole.skew_, width, height,
                distortion);
}

Eigen::VectorXd Camera::distortion() const {
  Eigen::Index n = 5;
  if ((dist_.segment<3>(5).array() != 0.0).any()) n = 8;
  if ((dist_.tail<4>().array() != 0.0).any()) n = 12;
  return dist_.head(n);
}

Camera Camera::pinhole() const { return Camera(fx_, fy_, cx_, cy_, skew_, width_, height_); }

bool Camera::distort_normalized(double x, double y, double& xd, double& yd,
                                Eigen::Matrix2d* jacobian) const {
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
  require_finite(K, "K");
  if (K(1, 0) != 0.0 || K(2, 0) != 0.0 || K(2, 1) != 0.0 || K(2, 2) != 1.0) {
    fail_argument(
        "K", "must be upper triangular with K[2, 2] = 1 ([[fx, s, cx], [0, fy, cy], [0, 0, 1]])");
  }
  if (!(K(0, 0) > 0.0) || !(K(1, 1) > 0.0))
    fail_argument("K", "its focal lengths K[0, 0] and K[1, 1] must be > 0");
  try {
    return Camera(K(0, 0), K(1, 1), K(0, 2), K(1, 2), K(0, 1), width, height);
  } catch (const std::invalid_argument& error) {
    // Name the argument the caller wrote: K (its entries), or width / height.
    const std::string what = error.what();
    if (what.rfind("width", 0) == 0 || what.rfind("height", 0) == 0) throw;
    throw std::invalid_argument("K: " + what);
  }
}

void require_camera_matrix(const Eigen::Matrix3d& K, const char* name) {
  require_finite(K, name);
  try {
    // K alone has no image: checked as the largest image's, whose principal point may lie
    // anywhere a camera's can.
    Camera::from_matrix(K, Camera::kMaxImageSide, Camera::kMaxImageSide);
  } catch (const std::invalid_argument& error) {
    const std::string what = error.what();
    fail_argument(std::string(name), what.rfind("K: ", 0) == 0 ? what.substr(3) : what);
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
      if (!distort_normalized(x, y, xd, yd)) return false;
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
         << " <= 0: it is at or behind the camera and cannot be projected";
      fail_argument("points_c", os.str());
    }
  }
  if (pixels.rows() != points_c.rows())
    fail_argument("pixels", "must have as many rows as points_c");
  if (!project_rows(points_c, pixels)) {
    fail_argument("points_c", "a pixel overflows (a point too close to the plane Z = 0)");
  }
}

namespace {

[[noreturn]] void fail_undistortion(const std::string& name, Eigen::Index i) {
  fail_argument(name, "pixel " + std::to_string(i) +
                          " lies where the distortion model cannot be inverted (outside the "
                          "region the calibration covers)");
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
      if (!distort_normalized(x, y, xd, yd)) {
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
  return std::atan2(cx_, fx_) + std::atan2(width_ - cx_, fx_);
}

double Camera::vertical_fov() const {
  return std::atan2(cy_, fy_) + std::atan2(height_ - cy_, fy_);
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
  os << ")";
  return os.str();
}

}  // namespace visualservo
