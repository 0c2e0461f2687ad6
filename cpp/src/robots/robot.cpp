#include "visualservo/robots/robot.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <sstream>

#include "visualservo/core/checks.hpp"
#include "visualservo/geometry/l_omega.hpp"
#include "visualservo/geometry/pose.hpp"
#include "visualservo/geometry/rotation.hpp"

namespace visualservo {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void write_vector(std::ostream& os, const JointVector& v) {
  os << "[";
  for (int i = 0; i < v.size(); ++i) os << (i ? ", " : "") << v(i);
  os << "]";
}

}  // namespace

JointLimits JointLimits::unlimited() {
  return JointLimits{JointVector::Constant(-kInf), JointVector::Constant(kInf),
                     JointVector::Constant(kInf)};
}

void validate_joint_limits(const JointLimits& limits) {
  for (int i = 0; i < Robot::kDof; ++i) {
    const double lo = limits.lower(i);
    const double hi = limits.upper(i);
    const double v = limits.velocity(i);
    if (std::isnan(lo)) fail_argument("lower_limits", "joint " + std::to_string(i) + " is NaN");
    if (std::isnan(hi)) fail_argument("upper_limits", "joint " + std::to_string(i) + " is NaN");
    if (!(lo < hi)) {
      std::ostringstream os;
      os << "joint " << i << ": lower limit " << lo << " must be < upper limit " << hi;
      fail_argument("lower_limits, upper_limits", os.str());
    }
    if (std::isnan(v) || !(v > 0.0)) {
      std::ostringstream os;
      os << "joint " << i << ": must be > 0, got " << v;
      fail_argument("velocity_limits", os.str());
    }
  }
}

void validate_damping_options(const DampingOptions& options) {
  // Checked before naming the argument: building the name string would allocate on every call.
  const auto ok = [](double x) { return std::isfinite(x) && x >= 0.0; };
  if (!ok(options.singular_threshold)) {
    require_non_negative(options.singular_threshold, "singular_threshold");
  }
  if (!ok(options.max_damping)) require_non_negative(options.max_damping, "max_damping");
}

Robot::Robot(const JointLimits& limits, const JointVector& q) : q_(q), limits_(limits) {
  validate_joint_limits(limits_);
  require_finite_q(q, "q");
  if (!within_limits(q)) {
    std::ostringstream os;
    os << "initial configuration ";
    write_vector(os, q);
    os << " is outside the joint limits";
    fail_argument("q", os.str());
  }
}

std::string Robot::repr() const {
  std::ostringstream os;
  os << name() << "(q=";
  write_vector(os, q_);
  os << ", lower_limits=";
  write_vector(os, limits_.lower);
  os << ", upper_limits=";
  write_vector(os, limits_.upper);
  os << ", velocity_limits=";
  write_vector(os, limits_.velocity);
  os << ")";
  return os.str();
}

void Robot::require_finite_q(const JointVector& q, const char* name) { require_finite(q, name); }

void Robot::set_q(const JointVector& q) {
  require_finite_q(q, "q");
  for (int i = 0; i < kDof; ++i) {
    if (q(i) < limits_.lower(i) || q(i) > limits_.upper(i)) {
      std::ostringstream os;
      os << "joint " << i << " = " << q(i) << " is outside its limits [" << limits_.lower(i) << ", "
         << limits_.upper(i) << "]";
      fail_argument("q", os.str());
    }
  }
  q_ = q;
}

void Robot::set_joint_limits(const JointVector& lower, const JointVector& upper) {
  JointLimits next{lower, upper, limits_.velocity};
  validate_joint_limits(next);
  for (int i = 0; i < kDof; ++i) {
    if (q_(i) < lower(i) || q_(i) > upper(i)) {
      std::ostringstream os;
      os << "the current joint " << i << " = " << q_(i) << " is outside the new limits ["
         << lower(i) << ", " << upper(i) << "]; set q first";
      fail_argument("lower_limits, upper_limits", os.str());
    }
  }
  limits_ = next;
}

void Robot::set_velocity_limits(const JointVector& velocity) {
  JointLimits next{limits_.lower, limits_.upper, velocity};
  validate_joint_limits(next);
  limits_ = next;
}

bool Robot::within_limits(const JointVector& q) const {
  require_finite_q(q, "q");
  return (q.array() >= limits_.lower.array()).all() && (q.array() <= limits_.upper.array()).all();
}

JointVelocities Robot::damped_inverse(const Matrix6d& J, const Twist& e_twist,
                                      const DampingOptions& options,
                                      bool scale_to_velocity_limits) const {
  validate_damping_options(options);
  require_finite(e_twist, "e_twist");
  JointVelocities out;
  // J^t J = V diag(s^2) V^t (fixed-size symmetric eigensolver, about twice as fast as a 6 x 6
  // Jacobi SVD). Then qdot = (J^t J + lambda^2 I)^-1 J^t v = V diag(1 / (s^2 + lambda^2)) V^t J^t
  // v, which is V diag(s / (s^2 + lambda^2)) U^t v. Singular values are accurate to about 1e-8 *
  // s_max, far below any useful singular_threshold.
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eigen(J.transpose() * J);
  if (eigen.info() != Eigen::Success) {
    // J^t J overflowed (a Jacobian beyond 1e154): the decomposition's outputs are undefined.
    fail_argument("J", "is too large: J^t J cannot be decomposed");
  }
  const Vector6d s2 = eigen.eigenvalues().cwiseMax(0.0);  // s_i^2, increasing
  Vector6d s = s2.cwiseSqrt();
  const double s_max = s(kDof - 1);
  // |det J| (LU) is the product of the singular values, accurate even when J is nearly
  // singular; it refines the smallest singular value, whose square root of an eigenvalue of
  // J^t J only has about 8 correct digits relative to s_max.
  out.manipulability = std::abs(J.determinant());
  const double others = s.tail<kDof - 1>().prod();
  if (s(0) < 1e-4 * s_max && others > 0.0) s(0) = std::min(out.manipulability / others, s(1));
  const double s_min = s(0);
  out.min_singular_value = s_min;
  out.condition_number = s_min > 0.0 ? s_max / s_min : kInf;
  double lambda2 = 0.0;
  const double eps = options.singular_threshold;
  if (s_min < eps) {
    const double r = s_min / eps;
    lambda2 = (1.0 - r * r) * options.max_damping * options.max_damping;
    out.singular = true;
  }
  out.damping = std::sqrt(lambda2);
  const Matrix6d& V = eigen.eigenvectors();
  Vector6d projected = V.transpose() * (J.transpose() * e_twist);
  for (int i = 0; i < kDof; ++i) {
    const double denominator = s2(i) + lambda2;
    projected(i) = denominator > 0.0 ? projected(i) / denominator : 0.0;
  }
  out.qdot = V * projected;
  if (!out.qdot.allFinite()) {
    fail_argument("e_twist", "is too large: the joint velocities overflow");
  }
  out.velocity_scale = scale_to_velocity_limits ? velocity_scale(out.qdot) : 1.0;
  if (out.velocity_scale < 1.0) {
    out.qdot *= out.velocity_scale;
    out.velocity_limited = true;
  }
  out.achieved_twist = J * out.qdot;
  if (!out.achieved_twist.allFinite()) {
    fail_argument("e_twist", "is too large: the achieved twist overflows");
  }
  return out;
}

JointVelocities Robot::joint_velocities(const Twist& e_twist, const DampingOptions& options) const {
  return damped_inverse(jacobian(q_), e_twist, options);
}

InverseKinematicsResult Robot::solve_inverse_kinematics(const Pose& bTe_target,
                                                        const JointVector& q_start,
                                                        double tolerance,
                                                        int max_iterations) const {
  require_finite(bTe_target.matrix(), "bTe");
  require_rotation(bTe_target.linear(), "bTe (rotation block)");
  if (!(bTe_target.translation().stableNorm() <= kMaxTargetDistance)) {
    std::ostringstream os;
    os << "the target lies " << bTe_target.translation().stableNorm()
       << " m from the base; at most " << kMaxTargetDistance << " m (beyond any robot's reach)";
    fail_argument("bTe", os.str());
  }
  require_finite_q(q_start, "q_start");
  require_positive(tolerance, "tolerance");
  if (max_iterations < 1) fail_argument("max_iterations", "must be >= 1");
  DampingOptions options;
  options.singular_threshold = 1e-3;
  options.max_damping = 1e-2;
  InverseKinematicsResult result;
  result.q = q_start.cwiseMax(limits_.lower).cwiseMin(limits_.upper);
  for (int iteration = 0;; ++iteration) {
    // The error twist: log of the remaining displacement, rho = L_omega(phi) t (the inverse of
    // the SO(3) left Jacobian is L_omega of eq. (76) with w = u theta).
    const Pose error = inverse(forward_kinematics(result.q)) * bTe_target;
    const Eigen::Vector3d phi = thetau_unchecked(error.linear());
    result.position_error = error.translation().norm();
    result.rotation_error = phi.norm();
    result.iterations = iteration;
    if (result.position_error < tolerance && result.rotation_error < tolerance) {
      result.converged = true;
      break;
    }
    if (iteration == max_iterations) break;
    Twist xi;
    xi << l_omega(phi) * error.translation(), phi;
    JointVector dq = damped_inverse(jacobian(result.q), xi, options, false).qdot;
    const double largest = dq.cwiseAbs().maxCoeff();
    if (largest > 0.5) dq *= 0.5 / largest;
    result.q = (result.q + dq).cwiseMax(limits_.lower).cwiseMin(limits_.upper);
  }
  return result;
}

double Robot::velocity_scale(const JointVector& qdot) const {
  // NaN has no speed and an infinite speed no finite scale: both refused.
  require_finite_q(qdot, "qdot");
  double scale = 1.0;
  for (int i = 0; i < kDof; ++i) {
    const double speed = std::abs(qdot(i));
    // A relative margin keeps an already scaled vector unscaled (the scaling is idempotent).
    if (speed > limits_.velocity(i) * (1.0 + 1e-12)) {
      scale = std::min(scale, limits_.velocity(i) / speed);
    }
  }
  return scale;
}

StepResult Robot::step(const JointVector& qdot, double dt) {
  require_finite_q(qdot, "qdot");
  if (!(std::isfinite(dt) && dt > 0.0)) require_positive(dt, "dt");
  StepResult result;
  result.velocity_scale = velocity_scale(qdot);
  integrate(result.velocity_scale * qdot, dt, result);
  return result;
}

void Robot::integrate(const JointVector& qdot, double dt, StepResult& result) {
  for (int i = 0; i < kDof; ++i) {
    double next = q_(i) + qdot(i) * dt;
    if (next < limits_.lower(i)) {
      next = limits_.lower(i);
      result.clamped(i) = true;
    } else if (next > limits_.upper(i)) {
      next = limits_.upper(i);
      result.clamped(i) = true;
    }
    if (result.clamped(i) && result.joint < 0) result.joint = i;
    q_(i) = next;
  }
  result.limit_reached = result.joint >= 0;
}

std::optional<double> Robot::joint_limit_distance(const JointVector& q) const {
  require_finite_q(q, "q");
  std::optional<double> distance;
  for (int i = 0; i < kDof; ++i) {
    const double range = limits_.upper(i) - limits_.lower(i);
    if (!std::isfinite(range)) continue;
    const double d = std::min(q(i) - limits_.lower(i), limits_.upper(i) - q(i)) / range;
    distance = distance ? std::min(*distance, d) : d;
  }
  return distance;
}

}  // namespace visualservo
