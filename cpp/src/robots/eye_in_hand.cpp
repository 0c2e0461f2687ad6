#include "visualservo/robots/eye_in_hand.hpp"

#include <sstream>

#include "visualservo/core/checks.hpp"
#include "visualservo/geometry/pose.hpp"
#include "visualservo/geometry/rotation.hpp"
#include "visualservo/geometry/twist_transform.hpp"

namespace visualservo {
namespace {

const Pose& validated(const Pose& eTc) {
  require_finite(eTc.matrix(), "eTc");
  require_rotation(eTc.linear(), "eTc (rotation block)");
  return eTc;
}

}  // namespace

EyeInHand::EyeInHand(const Pose& eTc)
    : eTc_(validated(eTc)), eVc_(twist_transform(eTc)), cVe_(twist_transform(inverse(eTc))) {}

Pose EyeInHand::bTc(const Robot& robot) const { return robot.bTe() * eTc_; }

Twist EyeInHand::end_effector_twist(const Twist& c_twist) const {
  require_finite(c_twist, "c_twist");
  return eVc_ * c_twist;
}

Twist EyeInHand::camera_twist(const Twist& e_twist) const {
  require_finite(e_twist, "e_twist");
  return cVe_ * e_twist;
}

Matrix6d EyeInHand::camera_jacobian(const Robot& robot) const { return cVe_ * robot.jacobian(); }

JointVelocities EyeInHand::joint_velocities(const Robot& robot, const Twist& c_twist,
                                            const DampingOptions& options) const {
  return robot.joint_velocities(end_effector_twist(c_twist), options);
}

std::string EyeInHand::repr() const {
  std::ostringstream os;
  const Vector6d s = pose_vector(eTc_);
  os << "EyeInHand(eTc: t=[" << s(0) << ", " << s(1) << ", " << s(2) << "], thetau=[" << s(3)
     << ", " << s(4) << ", " << s(5) << "])";
  return os.str();
}

}  // namespace visualservo
