#include "visualservo/geometry/pose.hpp"

#include "visualservo/core/checks.hpp"
#include "visualservo/geometry/rotation.hpp"

namespace visualservo {

Pose pose(const Eigen::Vector3d& translation, const Eigen::Vector3d& theta_u) {
  require_finite(translation, "translation");
  require_finite(theta_u, "thetau");
  Pose T = Pose::Identity();
  T.linear() = rotation(theta_u);
  T.translation() = translation;
  return T;
}

Pose inverse(const Pose& aTb) {
  // R^t in a 3 x 3 of its own, not read back from the 4 x 4 result just written (single
  // stores read back as pairs stalled on store forwarding: 5 % of a simulated iteration, perf;
  // The same products and sums.
  const Eigen::Matrix3d Rt = aTb.linear().transpose();
  Pose bTa;
  bTa.linear() = Rt;
  bTa.translation() = -(Rt * aTb.translation());
  bTa.makeAffine();
  return bTa;
}

Pose compose(const Pose& aTb, const Pose& bTc) { return aTb * bTc; }

Pose pose_from_matrix(const Eigen::Matrix4d& aTb, const std::string& name) {
  require_finite(aTb, name);
  const Eigen::RowVector4d last = aTb.row(3);
  if ((last - Eigen::RowVector4d(0.0, 0.0, 0.0, 1.0)).cwiseAbs().maxCoeff() > 1e-9) {
    fail_argument(name, "is not a homogeneous pose: its last row must be (0, 0, 0, 1)");
  }
  // The checked name is composed only on failure: its heap allocation was a fifth of the cost
  // of a pose argument from Python; is_rotation(R, 1e-6) accepts exactly what
  // require_rotation accepts once R is finite.
  const Eigen::Matrix3d R = aTb.topLeftCorner<3, 3>();
  if (!is_rotation(R, 1e-6)) require_rotation(R, name + " (rotation block)");
  Pose T = Pose::Identity();
  T.linear() = aTb.topLeftCorner<3, 3>();
  T.translation() = aTb.topRightCorner<3, 1>();
  return T;
}

Vector6d pose_vector(const Pose& aTb) {
  Vector6d s;
  s << aTb.translation(), thetau_unchecked(aTb.linear());
  return s;
}

}  // namespace visualservo
