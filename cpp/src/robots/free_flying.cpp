#include "visualservo/robots/free_flying.hpp"

#include <cmath>
#include <sstream>

#include "visualservo/core/checks.hpp"
#include "visualservo/geometry/exp_twist.hpp"
#include "visualservo/geometry/pose.hpp"
#include "visualservo/geometry/rotation.hpp"

namespace visualservo {
namespace {

const Pose& validated_bTe(const Pose& bTe) {
  require_finite(bTe.matrix(), "bTe");
  require_rotation(bTe.linear(), "bTe (rotation block)");
  return bTe;
}

JointLimits free_flying_limits(const JointVector& velocity_limits) {
  JointLimits limits = JointLimits::unlimited();
  limits.velocity = velocity_limits;
  return limits;
}

}  // namespace

FreeFlyingCamera::FreeFlyingCamera(const Pose& bTe, const JointVector& velocity_limits)
    : Robot(free_flying_limits(velocity_limits), pose_vector(validated_bTe(bTe))), bTe_(bTe) {}

std::string FreeFlyingCamera::repr() const {
  std::ostringstream os;
  const Vector6d s = pose_vector(bTe_);
  os << "FreeFlyingCamera(t=[" << s(0) << ", " << s(1) << ", " << s(2) << "], thetau=[" << s(3)
     << ", " << s(4) << ", " << s(5) << "], velocity_limits=[";
  for (int i = 0; i < kDof; ++i) os << (i ? ", " : "") << limits_.velocity(i);
  os << "])";
  return os.str();
}

void FreeFlyingCamera::set_bTe(const Pose& bTe) {
  bTe_ = validated_bTe(bTe);
  q_ = pose_vector(bTe_);
}

void FreeFlyingCamera::set_q(const JointVector& q) {
  require_finite_q(q, "q");
  bTe_ = forward_kinematics(q);
  q_ = pose_vector(bTe_);
}

void FreeFlyingCamera::set_joint_limits(const JointVector&, const JointVector&) {
  fail_argument("lower_limits", "a FreeFlyingCamera has no joint limits");
}

Pose FreeFlyingCamera::forward_kinematics(const JointVector& q) const {
  require_finite_q(q, "q");
  // Finite components near the largest double can still make a rotation angle beyond it.
  if (!std::isfinite(q.tail<3>().stableNorm())) {
    fail_argument("q", "the rotation vector q[3:6] has a norm beyond the largest double");
  }
  return pose(q.head<3>(), q.tail<3>());
}

Matrix6d FreeFlyingCamera::jacobian(const JointVector& q) const {
  require_finite_q(q, "q");
  return Matrix6d::Identity();
}

JointVelocities FreeFlyingCamera::joint_velocities(const Twist& e_twist,
                                                   const DampingOptions& options) const {
  validate_damping_options(options);
  require_finite(e_twist, "e_twist");
  JointVelocities out;
  out.manipulability = 1.0;
  out.min_singular_value = 1.0;
  out.condition_number = 1.0;
  // The same damping law as Robot::damped_inverse with every singular value equal to 1.
  double gain = 1.0;
  if (1.0 < options.singular_threshold) {
    const double r = 1.0 / options.singular_threshold;
    const double lambda2 = (1.0 - r * r) * options.max_damping * options.max_damping;
    out.singular = true;
    out.damping = std::sqrt(lambda2);
    gain = 1.0 / (1.0 + lambda2);
  }
  const JointVector qdot = gain * e_twist;
  out.velocity_scale = velocity_scale(qdot);
  out.velocity_limited = out.velocity_scale < 1.0;
  out.qdot = out.velocity_scale * qdot;
  out.achieved_twist = out.qdot;
  return out;
}

InverseKinematicsResult FreeFlyingCamera::solve_inverse_kinematics(const Pose& bTe_target,
                                                                   const JointVector& q_start,
                                                                   double tolerance,
                                                                   int max_iterations) const {
  validated_bTe(bTe_target);
  require_finite_q(q_start, "q_start");
  require_positive(tolerance, "tolerance");
  if (max_iterations < 1) fail_argument("max_iterations", "must be >= 1");
  InverseKinematicsResult result;
  result.q = pose_vector(bTe_target);
  result.converged = true;
  return result;
}

void FreeFlyingCamera::integrate(const JointVector& qdot, double dt, StepResult& result) {
  bTe_ = bTe_ * exp_twist(qdot, dt);
  q_ = pose_vector(bTe_);
  result.limit_reached = false;
  result.joint = -1;
}

}  // namespace visualservo
