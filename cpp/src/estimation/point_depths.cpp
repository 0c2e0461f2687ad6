#include "visualservo/estimation/point_depths.hpp"

#include "visualservo/core/checks.hpp"

namespace visualservo {

Eigen::VectorXd point_depths(const Eigen::Ref<const Points3>& object_points, const Pose& cTo) {
  require_finite(object_points, "object_points");
  require_finite(cTo.matrix(), "cTo");
  // Z_i = (third row of cRo) . P_i + c_t_o(z).
  const Eigen::Vector3d r3 = cTo.linear().row(2).transpose();
  return (object_points * r3).array() + cTo.translation().z();
}

}  // namespace visualservo
