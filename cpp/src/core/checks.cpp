#include "visualservo/core/checks.hpp"

#include <sstream>

namespace visualservo {

void fail_argument(const std::string& name, const std::string& what) {
  throw std::invalid_argument(name + ": " + what);
}

void fail_argument(const char* name, const char* what) {
  throw std::invalid_argument(std::string(name) + ": " + what);
}

void require_finite(double value, const char* name) {
  if (!std::isfinite(value))
    fail_argument(std::string(name), "must be finite, got " + std::to_string(value));
}

void require_finite(double value, const std::string& name) {
  if (!std::isfinite(value)) fail_argument(name, "must be finite, got " + std::to_string(value));
}

void require_positive(double value, const std::string& name) {
  require_finite(value, name);
  if (!(value > 0.0)) {
    std::ostringstream os;
    os << "must be > 0, got " << value;
    fail_argument(name, os.str());
  }
}

void require_non_negative(double value, const std::string& name) {
  require_finite(value, name);
  if (value < 0.0) {
    std::ostringstream os;
    os << "must be >= 0, got " << value;
    fail_argument(name, os.str());
  }
}

void require_point_count(Eigen::Index count, Eigen::Index minimum, const char* name) {
  if (count < minimum) {
    std::ostringstream os;
    os << "has " << count << " points; this feature needs at least " << minimum;
    fail_argument(name, os.str());
  }
}

void require_same_count(Eigen::Index count, Eigen::Index expected, const char* name) {
  if (count != expected) {
    std::ostringstream os;
    os << "has " << count << " points but the desired features have " << expected;
    fail_argument(name, os.str());
  }
}

void require_positive_depths(const Eigen::Ref<const Eigen::VectorXd>& depths, const char* name) {
  for (Eigen::Index i = 0; i < depths.size(); ++i) {
    if (!std::isfinite(depths(i))) fail_not_finite(name);
    if (!(depths(i) > 0.0)) {
      std::ostringstream os;
      os << "depth " << i << " is " << depths(i)
         << " <= 0: the point is not in front of the camera";
      fail_argument(name, os.str());
    }
  }
}

void require_points_in_front(const Eigen::Ref<const Points3>& points, const char* name) {
  if (!points.allFinite()) fail_not_finite(name);
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    if (!(points(i, 2) > 0.0)) {
      std::ostringstream os;
      os << "point " << i << " has Z = " << points(i, 2) << " <= 0: it is at or behind the camera";
      fail_argument(name, os.str());
    }
  }
}

void fail_not_finite(const char* name) { fail_argument(name, "contains NaN or inf"); }

void fail_pixel_overflow(const char* name) {
  fail_argument(name, "a pixel overflows (a point too close to the plane Z = 0)");
}

void require_target_in_front(const Points3& points, const char* name) {
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    if (!(points(i, 2) > 0.0)) {
      fail_argument(name, "target point " + std::to_string(i) +
                              " is at or behind the camera (Z <= 0) at this pose");
    }
  }
}

void require_principal_point(double c, int size, const std::string& name, const char* side) {
  const double reach = kMaxCameraPrincipalPointOffset * size;
  if (c < -reach || c > size + reach) {
    std::ostringstream os;
    os << "must lie within " << kMaxCameraPrincipalPointOffset << " image " << side
       << "s of the image, in [" << -reach << ", " << size + reach << "], got " << c;
    fail_argument(name, os.str());
  }
}

void require_camera_matrix(const Eigen::Matrix3d& K, const char* name) {
  require_finite(K, name);
  if (K(1, 0) != 0.0 || K(2, 0) != 0.0 || K(2, 1) != 0.0 || K(2, 2) != 1.0) {
    fail_argument(
        name, "must be upper triangular with K[2, 2] = 1 ([[fx, s, cx], [0, fy, cy], [0, 0, 1]])");
  }
  const double fx = K(0, 0), fy = K(1, 1), cx = K(0, 2), cy = K(1, 2), skew = K(0, 1);
  if (!(fx > 0.0) || !(fy > 0.0))
    fail_argument(name, "its focal lengths K[0, 0] and K[1, 1] must be > 0");
  // K alone has no image: its principal point may lie anywhere a camera's can, that is within
  // reach of the largest image.
  const std::string prefix = std::string(name) + ": ";
  require_principal_point(cx, kMaxCameraImageSide, prefix + "cx", "width");
  require_principal_point(cy, kMaxCameraImageSide, prefix + "cy", "height");
  // Focal lengths so small (denormal) or so large that K^-1 overflows cannot be inverted. The
  // entries of K^-1 besides 1 / fx and 1 / fy: -skew / (fx fy) and the principal point's.
  if (!std::isfinite(1.0 / fx)) fail_argument(prefix + "fx", "is too small: 1 / fx overflows");
  if (!std::isfinite(1.0 / fy)) fail_argument(prefix + "fy", "is too small: 1 / fy overflows");
  const double fxfy = fx * fy;
  if (!std::isfinite(-skew / fxfy) || !std::isfinite((skew * cy - cx * fy) / fxfy) ||
      !std::isfinite(-cy / fy)) {
    fail_argument(prefix + "fx, fy",
                  "K^-1 overflows (fx * fy or the principal point too large or small)");
  }
}

}  // namespace visualservo
