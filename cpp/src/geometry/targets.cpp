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

Points3 transform_points(const Pose& aTo, const Eigen::Ref<const Points3>& points_o) {
  require_finite(points_o, "points_o");
  Points3 p(points_o.rows(), 3);
  transform_points_into(aTo, points_o, p);
  return p;
}

void transform_points_into(const Pose& aTo, const Eigen::Ref<const Points3>& points_o,
                           Points3& points_a) {
  if (points_a.rows() != points_o.rows()) points_a.resize(points_o.rows(), 3);
  // Two statements: a product inside a sum would be evaluated into a heap temporary.
  points_a.noalias() = points_o * aTo.linear().transpose();
  points_a.rowwise() += aTo.translation().transpose();
}

}  // namespace visualservo
