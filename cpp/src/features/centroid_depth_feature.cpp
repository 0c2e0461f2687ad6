#include "visualservo/features/centroid_depth_feature.hpp"

#include <cmath>

#include "visualservo/core/all_finite.hpp"
#include "visualservo/core/checks.hpp"

namespace visualservo {

namespace {

Eigen::Vector3d centroid(const Eigen::Ref<const Points3>& points, const char* name) {
  if (points.rows() < 1) fail_argument(name, "needs at least one point");
  require_finite(points, name);
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  for (Eigen::Index i = 0; i < points.rows(); ++i) g += points.row(i).transpose();
  g /= static_cast<double>(points.rows());
  if (!(g.z() > 0.0)) fail_argument(name, "the centroid must be in front of the camera (Z > 0)");
  return g;
}

}  // namespace

CentroidDepthFeature::CentroidDepthFeature() = default;

void CentroidDepthFeature::set_desired_from_points(const Eigen::Ref<const Points3>& points_d) {
  const Eigen::Vector3d g = centroid(points_d, "points_d");
  s_star_.resize(1);
  s_star_(0) = std::log(g.z());
  finish_desired(true, "points_d");
}

void CentroidDepthFeature::update_from_points(const Eigen::Ref<const Points3>& points_c) {
  require_desired("update_from_points");
  const Eigen::Vector3d g = centroid(points_c, "points_c");
  update_value("points_c", [&] {
    s_(0) = std::log(g.z());
    L_.row(0) << 0.0, 0.0, -1.0 / g.z(), -g.y() / g.z(), g.x() / g.z(), 0.0;
  });
}

void CentroidDepthFeature::restore(const Eigen::VectorXd& s_star, const Eigen::VectorXd& s,
                                   const Eigen::VectorXd& e, const InteractionMatrix& L) {
  const bool desired = s_star.size() == 1, value = s.size() == 1;
  if ((s_star.size() != 0 && !desired) || (s.size() != 0 && (!value || !desired)) ||
      e.size() != s.size() || L.rows() != s.size() || (value && L.cols() != 6)) {
    fail_argument("state", "not the state of a centroid depth feature");
  }
  if (!all_finite(s_star) || !all_finite(s) || !all_finite(e) || !all_finite(L)) {
    fail_argument("state", "holds non-finite values");
  }
  *this = CentroidDepthFeature();
  if (!desired) return;
  s_star_ = s_star;
  finish_desired(true, "state");
  if (!value) return;
  s_ = s;
  e_ = e;
  L_ = L;
  has_value_ = true;
}

}  // namespace visualservo
