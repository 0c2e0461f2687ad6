#include "visualservo/features/two_and_half_d_features.hpp"

#include <cmath>
#include <sstream>

#include "visualservo/core/checks.hpp"
#include "visualservo/geometry/l_omega.hpp"
#include "visualservo/geometry/rotation.hpp"

namespace visualservo {

TwoAndHalfDFeatures::TwoAndHalfDFeatures(const Pose& dTo, const Eigen::Vector3d& reference_o)
    : PoseFeatureBase(dTo), reference_o_(reference_o) {
  require_finite(reference_o, "reference_o");
  const Eigen::Vector3d p = dTo_ * reference_o_;
  if (!(p.z() > 0.0)) {
    fail_argument("reference_o", "the reference point is at or behind the desired camera");
  }
  desired_depth_ = p.z();
  s_star_ << p.x() / p.z(), p.y() / p.z(), std::log(p.z()), 0.0, 0.0, 0.0;
}

void TwoAndHalfDFeatures::update(const Pose& cTo) {
  require_pose(cTo, "cTo");
  const Eigen::Vector3d p = cTo * reference_o_;
  if (!(p.z() > 0.0)) fail_argument("cTo", "the reference point is at or behind the camera");
  const Eigen::Matrix3d dRc = dTo_.linear() * cTo.linear().transpose();
  try {
    update_from_ratio(p.x() / p.z(), p.y() / p.z(), p.z() / desired_depth_, dRc);
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(std::string("cTo: ") + error.what());
  }
}

void TwoAndHalfDFeatures::update_from_ratio(double x, double y, double depth_ratio,
                                            const Eigen::Matrix3d& dRc) {
  require_finite(x, "x");
  require_finite(y, "y");
  require_positive(depth_ratio, "depth_ratio");
  require_finite(dRc, "dRc");
  require_rotation(dRc, "dRc");
  depth_ = depth_ratio * desired_depth_;
  const double Z = depth_;
  const Eigen::Vector3d w = thetau_unchecked(dRc);
  s_ << x, y, std::log(Z), w;
  Eigen::Matrix3d A, A_inverse, B;
  A << -1.0, 0.0, x, 0.0, -1.0, y, 0.0, 0.0, -1.0;
  A_inverse << -1.0, 0.0, -x, 0.0, -1.0, -y, 0.0, 0.0, -1.0;
  B << x * y, -(1.0 + x * x), y, 1.0 + y * y, -x * y, -x, -y, x, 0.0;
  const Eigen::Matrix3d L_w = l_omega(w).transpose();
  const Eigen::Matrix3d L_w_inverse = l_omega_inverse(w).transpose();
  L_.setZero();
  L_.topLeftCorner<3, 3>() = A / Z;
  L_.topRightCorner<3, 3>() = B;
  L_.bottomRightCorner<3, 3>() = L_w;
  L_inverse_.setZero();
  L_inverse_.topLeftCorner<3, 3>() = Z * A_inverse;
  L_inverse_.topRightCorner<3, 3>().noalias() = -Z * A_inverse * B * L_w_inverse;
  L_inverse_.bottomRightCorner<3, 3>() = L_w_inverse;
  finish_pose_update(true, "x, y, depth_ratio");
}

std::string TwoAndHalfDFeatures::repr() const {
  std::ostringstream os;
  os << "TwoAndHalfDFeatures(reference_o=(" << reference_o_.x() << ", " << reference_o_.y() << ", "
     << reference_o_.z() << ") m, Z*=" << desired_depth_ << " m)";
  return os.str();
}

}  // namespace visualservo
