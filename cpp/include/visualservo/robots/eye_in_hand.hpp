#pragma once
/// An eye-in-hand camera: a camera frame c rigidly mounted on a robot's end-effector frame e by
/// eTc, with the conversions of poses and twists between the two.

#include <string>

#include "visualservo/core/types.hpp"
#include "visualservo/robots/robot.hpp"

namespace visualservo {

/// A camera mounted on the end-effector at eTc (x_e = eRc x_c + e_t_c). The twist transform
/// eVc = twist_transform(eTc) is computed once: for the same rigid motion, the end-effector
/// twist is e_v = eVc c_v (both translation first, each expressed in its own frame).
class EyeInHand {
 public:
  /// Throws std::invalid_argument unless eTc is finite with a rotation block.
  explicit EyeInHand(const Pose& eTc = Pose::Identity());

  /// The mounting pose eTc.
  const Pose& eTc() const { return eTc_; }
  /// eVc = [[eRc, [e_t_c]x eRc], [0, eRc]] (6 x 6).
  const Matrix6d& eVc() const { return eVc_; }
  /// cVe = eVc^-1.
  const Matrix6d& cVe() const { return cVe_; }

  /// bTc = bTe(q) * eTc: the camera pose in the robot base frame at the robot's current q.
  Pose bTc(const Robot& robot) const;
  /// bTc for a given end-effector pose bTe.
  Pose bTc(const Pose& bTe) const { return bTe * eTc_; }

  /// The end-effector twist e_v = eVc c_v producing the camera twist `c_twist` (camera frame,
  /// m/s and rad/s). Throws std::invalid_argument for a non-finite twist.
  Twist end_effector_twist(const Twist& c_twist) const;
  /// The camera twist c_v = cVe e_v of an end-effector twist.
  Twist camera_twist(const Twist& e_twist) const;

  /// The camera Jacobian cJ(q) = cVe eJ(q): c_v = cJ qdot, at the robot's current q.
  Matrix6d camera_jacobian(const Robot& robot) const;

  /// Joint velocities realising the camera twist `c_twist` on `robot` at its current q: the
  /// twist is moved to the end-effector (eVc) and inverted by Robot::joint_velocities (damped
  /// near singularities, scaled to the velocity limits). achieved_twist of the result is the
  /// end-effector twist; the camera twist actually produced is camera_twist(achieved_twist).
  JointVelocities joint_velocities(const Robot& robot, const Twist& c_twist,
                                   const DampingOptions& options = DampingOptions()) const;

  std::string repr() const;

 private:
  Pose eTc_;
  Matrix6d eVc_;
  Matrix6d cVe_;
};

}  // namespace visualservo
