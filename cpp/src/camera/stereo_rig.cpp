#include "visualservo/camera/stereo_rig.hpp"

#include <sstream>

#include "visualservo/core/checks.hpp"

namespace visualservo {
void require_stereo_pairs(const Eigen::Ref<const Points2>& left,
                          const Eigen::Ref<const Points2>& right) {
  if (left.rows() != right.rows()) {
    fail_argument("right", "has " + std::to_string(right.rows()) + " points but left has " +
                               std::to_string(left.rows()));
  }
  require_finite(left, "left");
  require_finite(right, "right");
  for (Eigen::Index i = 0; i < left.rows(); ++i) {
    const double d = left(i, 0) - right(i, 0);
    if (!(d > 0.0)) {
      std::ostringstream os;
      os << "point " << i << " has disparity u_l - u_r = " << d
         << " <= 0: it is not in front of the rig";
      fail_argument("left, right", os.str());
    }
  }
}

StereoRig::StereoRig(const Camera& camera, double baseline) : camera_(camera), baseline_(baseline) {
  require_positive(baseline, "baseline");
  if (camera.has_distortion()) {
    fail_argument("camera",
                  "a rectified rig's images are undistorted: give its camera without "
                  "distortion (camera.pinhole())");
  }
  if (!disparity_matrix().allFinite()) {
    fail_argument("baseline", "is too small: the disparity matrix of eq. (14) overflows");
  }
}

Pose StereoRig::cTl() const {
  Pose T = Pose::Identity();
  T.translation() = Eigen::Vector3d(-0.5 * baseline_, 0.0, 0.0);
  return T;
}

Pose StereoRig::cTr() const {
  Pose T = Pose::Identity();
  T.translation() = Eigen::Vector3d(0.5 * baseline_, 0.0, 0.0);
  return T;
}

bool StereoRig::try_project(const Eigen::Ref<const Points3>& points_c, Points2& left,
                            Points2& right) const {
  const Eigen::Index n = points_c.rows();
  if (left.rows() != n) left.resize(n, 2);
  if (right.rows() != n) right.resize(n, 2);
  const double half = 0.5 * baseline_;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double X = points_c(i, 0), Y = points_c(i, 1), Z = points_c(i, 2);
    if (!(Z > 0.0) || !std::isfinite(X) || !std::isfinite(Y) || !std::isfinite(Z)) return false;
    const double y = Y / Z;
    const double common = camera_.skew() * y + camera_.cx();
    const double v = camera_.fy() * y + camera_.cy();
    left(i, 0) = camera_.fx() * (X + half) / Z + common;
    right(i, 0) = camera_.fx() * (X - half) / Z + common;
    left(i, 1) = v;
    right(i, 1) = v;
    if (!std::isfinite(left(i, 0)) || !std::isfinite(right(i, 0)) || !std::isfinite(v)) {
      return false;  // a pixel overflows (a point too close to the plane Z = 0)
    }
  }
  return true;
}

std::pair<Points2, Points2> StereoRig::project(const Eigen::Ref<const Points3>& points_c) const {
  camera_.project(points_c);  // validates finiteness and Z > 0 with a clear message
  std::pair<Points2, Points2> lr;
  if (!try_project(points_c, lr.first, lr.second)) {
    fail_argument("points_c", "a pixel overflows (a point too close to the plane Z = 0)");
  }
  return lr;
}

Points3 StereoRig::triangulate(const Eigen::Ref<const Points2>& left,
                               const Eigen::Ref<const Points2>& right) const {
  require_stereo_pairs(left, right);
  Points3 p(left.rows(), 3);
  for (Eigen::Index i = 0; i < left.rows(); ++i) {
    const double Z = camera_.fx() * baseline_ / (left(i, 0) - right(i, 0));
    const double y = (0.5 * (left(i, 1) + right(i, 1)) - camera_.cy()) / camera_.fy();
    const double x =
        (0.5 * (left(i, 0) + right(i, 0)) - camera_.cx() - camera_.skew() * y) / camera_.fx();
    p.row(i) << x * Z, y * Z, Z;
  }
  require_finite_result(p, "left, right", "the triangulated points overflow (disparity too small)");
  return p;
}

Eigen::Matrix3d StereoRig::disparity_matrix() const {
  const Eigen::Vector3d scale(2.0, 2.0, 1.0);
  return scale.asDiagonal() * camera_.K() / (baseline_ * camera_.fx());
}

Points3 StereoRig::disparity_features(const Eigen::Ref<const Points2>& left,
                                      const Eigen::Ref<const Points2>& right) const {
  require_stereo_pairs(left, right);
  Points3 s(left.rows(), 3);
  for (Eigen::Index i = 0; i < left.rows(); ++i) {
    const double inv_d = 1.0 / (left(i, 0) - right(i, 0));
    s.row(i) << (left(i, 0) + right(i, 0)) * inv_d, (left(i, 1) + right(i, 1)) * inv_d, inv_d;
  }
  require_finite_result(s, "left, right", "the features overflow (disparity too small)");
  return s;
}

std::string StereoRig::repr() const {
  std::ostringstream os;
  os << "StereoRig(camera=" << camera_.repr() << ", baseline=" << baseline_ << ")";
  return os.str();
}

}  // namespace visualservo
