#include "visualservo/estimation/rvec_tvec.hpp"

#include "visualservo/core/checks.hpp"
#include "visualservo/geometry/rotation.hpp"

namespace visualservo {

std::pair<Eigen::Vector3d, Eigen::Vector3d> pose_to_rvec_tvec(const Pose& cTo) {
  require_finite(cTo.matrix(), "cTo");
  return {thetau(cTo.linear()), cTo.translation()};
}

Pose pose_from_rvec_tvec(const Eigen::Vector3d& rvec, const Eigen::Vector3d& tvec) {
  require_finite(rvec, "rvec");
  require_finite(tvec, "tvec");
  Pose cTo = Pose::Identity();
  cTo.linear() = rotation(rvec);
  cTo.translation() = tvec;
  return cTo;
}

}  // namespace visualservo
