#include "visualservo/geometry/targets.hpp"

#include <cmath>

#include "visualservo/core/checks.hpp"

namespace visualservo {

Points3 tetrahedron(double edge) {
  require_positive(edge, "edge");
  const double a = edge / (2.0 * std::sqrt(2.0));
  Points3 p(4, 3);
  p << a, a, a, a, -a, -a, -a, a, -a, -a, -a, a;
  return p;
}

Points3 square(double side, bool center) {
  require_positive(side, "side");
  const double h = 0.5 * side;
  Points3 p(center ? 5 : 4, 3);
  p.topRows(4) << -h, -h, 0.0, h, -h, 0.0, h, h, 0.0, -h, h, 0.0;
  if (center) p.row(4).setZero();
  return p;
}

Points3 cube(double edge) {
  require_positive(edge, "edge");
  const double h = 0.5 * edge;
  Points3 p(8, 3);
  for (int i = 0; i < 8; ++i) {
    p.row(i) << ((i & 1) ? h : -h), ((i & 2) ? h : -h), ((i & 4) ? h : -h);
  }
  return p;
}

namespace {

// p_a = R p_o + t written out with the sums of Eigen 3.4's small product points_o R^t then
// += t, so the same bits: x and y as one packet, ((R(j,0) x + R(j,1) y) + R(j,2) z), z by its
// unrolled reduction, R(2,0) x + (R(2,1) y + R(2,2) z); without the product's dynamic-size
// set-up. `points_a` has the rows of `points_o`.
template <typename Out>
void transform_rows(const Pose& aTo, const Eigen::Ref<const Points3>& points_o, Out& points_a) {
  const Eigen::Matrix3d R = aTo.linear();
  const Eigen::Vector3d t = aTo.translation();
  for (Eigen::Index i = 0; i < points_o.rows(); ++i) {
    const double x = points_o(i, 0), y = points_o(i, 1), z = points_o(i, 2);
    points_a(i, 0) = ((R(0, 0) * x + R(0, 1) * y) + R(0, 2) * z) + t(0);
    points_a(i, 1) = ((R(1, 0) * x + R(1, 1) * y) + R(1, 2) * z) + t(1);
    points_a(i, 2) = (R(2, 0) * x + (R(2, 1) * y + R(2, 2) * z)) + t(2);
  }
}

}  // namespace

Points3 transform_points(const Pose& aTo, const Eigen::Ref<const Points3>& points_o) {
  Points3 p(points_o.rows(), 3);
  transform_points(aTo, points_o, p);
  return p;
}

void transform_points(const Pose& aTo, const Eigen::Ref<const Points3>& points_o,
                      Eigen::Ref<Points3> points_a) {
  require_finite(points_o, "points_o");
  if (points_a.rows() != points_o.rows()) {
    fail_argument("points_a", "must have as many rows as points_o");
  }
  transform_rows(aTo, points_o, points_a);
}

void transform_points_into(const Pose& aTo, const Eigen::Ref<const Points3>& points_o,
                           Points3& points_a) {
  if (points_a.rows() != points_o.rows()) points_a.resize(points_o.rows(), 3);
  transform_rows(aTo, points_o, points_a);
}

}  // namespace visualservo
