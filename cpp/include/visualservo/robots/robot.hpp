#pragma once
/// The abstract 6-DOF robot of the simulation: joint state and limits, forward kinematics bTe(q),
/// the end-effector Jacobian, the damped least-squares inversion of a twist into joint
/// velocities, velocity-limit scaling and the integration of the joint state.
///
/// Conventions (docs/conventions.md): frames b (robot base) and e (end-effector); SI units (m for
/// prismatic joints, rad for revolute ones); a twist (v, omega) is translation first and is the
/// twist of frame e expressed in e, so that for a joint velocity qdot held over a short dt
///   bTe(q + qdot dt) ~= bTe(q) * exp_twist(J(q) qdot, dt).
/// All per-iteration methods (forward_kinematics, bTe, jacobian, joint_velocities,
/// velocity_scale, step, joint_limit_distance) use fixed-size matrices only: no heap allocation.

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>

#include "visualservo/core/types.hpp"

namespace visualservo {

/// A joint-space vector of a 6-DOF robot: joint positions (m or rad), velocities (m/s or
/// rad/s) or limits, one entry per joint in the robot's joint order.
using JointVector = Vector6d;

/// Joint position and velocity limits of a robot. A bound may be infinite (an unlimited joint)
/// but never NaN.
struct JointLimits {
  /// Lower joint positions (m or rad); lower < upper for every joint.
  JointVector lower;
  /// Upper joint positions (m or rad).
  JointVector upper;
  /// Largest joint speeds |qdot_i| (m/s or rad/s), > 0 (may be +inf).
  JointVector velocity;

  /// No joint limit and no velocity limit: every bound infinite.
  static JointLimits unlimited();
};

/// Throws std::invalid_argument naming the offending bound unless every lower < upper (no NaN)
/// and every velocity limit > 0 (no NaN).
void validate_joint_limits(const JointLimits& limits);

/// Parameters of the damped least-squares inverse of the Jacobian (units of the Jacobian's
/// singular values: they mix m and rad, so thresholds are in those units).
struct DampingOptions {
  /// Singular value below which damping is applied and the configuration reported as singular
  /// (>= 0; 0 disables damping, singular values of exactly 0 are then truncated).
  double singular_threshold = 0.05;
  /// Damping factor lambda applied when the smallest singular value reaches 0 (>= 0). The damping
  /// grows continuously as lambda^2 = (1 - (s_min / singular_threshold)^2) max_damping^2 for
  /// s_min < singular_threshold (0 above). Every inverted singular value gain s / (s^2 + lambda^2)
  /// then stays bounded: by 1 / singular_threshold when max_damping >= singular_threshold /
  /// sqrt(2) (as with the defaults: |qdot| <= 20 |twist|), else by
  /// 1 / (2 max_damping sqrt(1 - max_damping^2 / singular_threshold^2)).
  double max_damping = 0.05;
};

/// Throws std::invalid_argument unless both options are finite and >= 0.
void validate_damping_options(const DampingOptions& options);

/// Joint velocities realising a twist.
///
/// The joint velocities that realise a desired end-effector twist, with the diagnostics of the
/// inversion. Fixed size: returned by value without heap allocation.
struct JointVelocities {
  /// Joint velocities (m/s or rad/s) after damping and uniform velocity-limit scaling.
  JointVector qdot = JointVector::Zero();
  /// The twist J qdot actually produced (frame e, translation first, m/s and rad/s); equals the
  /// requested twist away from singularities when no velocity limit is active.
  Twist achieved_twist = Twist::Zero();
  /// Manipulability |det J| = product of the singular values of J.
  double manipulability = 0.0;
  /// Smallest singular value of J.
  double min_singular_value = 0.0;
  /// Condition number s_max / s_min of J (+inf if s_min = 0).
  double condition_number = 0.0;
  /// Damping factor lambda used (0 away from singularities).
  double damping = 0.0;
  /// True if min_singular_value < DampingOptions::singular_threshold (damping active).
  bool singular = false;
  /// Uniform factor in (0, 1] applied to the whole joint velocity vector so that every
  /// |qdot_i| <= velocity limit i; the direction of qdot is kept.
  double velocity_scale = 1.0;
  /// True if velocity_scale < 1.
  bool velocity_limited = false;
};

/// The outcome of Robot::step.
struct StepResult {
  /// True if a joint would have passed one of its position limits and was clamped to it.
  bool limit_reached = false;
  /// Index (0-based) of the first clamped joint, -1 if none.
  int joint = -1;
  /// Per joint: clamped to a limit during this step.
  Eigen::Array<bool, 6, 1> clamped = Eigen::Array<bool, 6, 1>::Constant(false);
  /// Uniform velocity-limit scaling applied to qdot before integrating (see JointVelocities).
  double velocity_scale = 1.0;
};

/// The outcome of Robot::solve_inverse_kinematics.
struct InverseKinematicsResult {
  /// The joint positions found (within the joint limits).
  JointVector q = JointVector::Zero();
  /// True if both errors fell below the tolerance.
  bool converged = false;
  /// Newton iterations used.
  int iterations = 0;
  /// Remaining translation error |t| of bTe(q)^-1 bTe_target, metres.
  double position_error = 0.0;
  /// Remaining rotation error theta of bTe(q)^-1 bTe_target, radians.
  double rotation_error = 0.0;
};

/// Abstract 6-DOF robot. Concrete models: FreeFlyingCamera, CartesianGantry, Pa10Arm.
///
/// Frames b (base) and e (end-effector); joint values in m (prismatic) or rad (revolute). The
/// Jacobian maps joint velocities to the twist (v, omega) of frame e expressed in e, translation
/// first, so that bTe(q + qdot dt) ~= bTe(q) exp_twist(J qdot, dt).
class Robot {
 public:
  /// Number of degrees of freedom of every robot of the library.
  static constexpr int kDof = 6;

  virtual ~Robot() = default;

  /// An independent copy of the robot (same model, limits and state), e.g. one per simulation
  /// run or thread.
  virtual std::unique_ptr<Robot> clone() const = 0;

  /// The model's name, e.g. "Pa10Arm".
  virtual std::string name() const = 0;
  /// A readable summary (name, joint positions, limits).
  virtual std::string repr() const;

  /// Number of joints, 6.
  int dof() const { return kDof; }

  /// Current joint positions (m or rad).
  const JointVector& q() const { return q_; }
  /// Sets the joint positions. Throws std::invalid_argument if q is not finite or outside the
  /// joint limits.
  virtual void set_q(const JointVector& q);

  /// Joint position and velocity limits.
  const JointLimits& limits() const { return limits_; }
  const JointVector& lower_limits() const { return limits_.lower; }
  const JointVector& upper_limits() const { return limits_.upper; }
  const JointVector& velocity_limits() const { return limits_.velocity; }
  /// Replaces the joint position limits. Throws std::invalid_argument if a lower limit is not
  /// below its upper limit, a bound is NaN, or the current q lies outside the new limits.
  virtual void set_joint_limits(const JointVector& lower, const JointVector& upper);
  /// Replaces the joint velocity limits (each > 0, may be +inf).
  void set_velocity_limits(const JointVector& velocity);
  /// True if lower <= q <= upper for every joint. Throws std::invalid_argument naming "q" for
  /// NaN or inf.
  bool within_limits(const JointVector& q) const;

  /// Forward kinematics bTe(q): pose of the end-effector (flange) frame in the base frame.
  /// Throws std::invalid_argument if q is not finite.
  virtual Pose forward_kinematics(const JointVector& q) const = 0;
  /// bTe at the current joint positions.
  virtual Pose bTe() const { return forward_kinematics(q_); }

  /// Geometric Jacobian eJ(q) (6 x 6): the twist of frame e expressed in frame e (translation
  /// first) produced by the joint velocities, e_v = J qdot. Throws std::invalid_argument if q is
  /// not finite.
  virtual Matrix6d jacobian(const JointVector& q) const = 0;
  /// eJ at the current joint positions.
  Matrix6d jacobian() const { return jacobian(q_); }

  /// Joint velocities realising the end-effector twist `e_twist` (frame e, m/s and rad/s) at the
  /// current q: damped least-squares inverse of J (see DampingOptions), then uniform scaling to
  /// the velocity limits. Throws std::invalid_argument for a non-finite twist, bad options, or a
  /// twist so large (near 1e300) that the joint velocities overflow.
  virtual JointVelocities joint_velocities(const Twist& e_twist,
                                           const DampingOptions& options = DampingOptions()) const;

  /// Farthest target of solve_inverse_kinematics (m): a thousand km is beyond any arm or gantry,
  /// and at 1e300 the position error overflows to inf.
  static constexpr double kMaxTargetDistance = 1e6;

  /// Numerical inverse kinematics: joint positions q with bTe(q) = `bTe_target`, by damped
  /// Newton iterations from `q_start` (each step q += J^+ log(bTe(q)^-1 bTe_target), at most
  /// 0.5 (m or rad) per joint, clamped to the joint limits), until the translation and rotation
  /// errors are below `tolerance` (m, rad) or `max_iterations` is reached. Which of several
  /// solutions is found depends on q_start. Throws std::invalid_argument for a non-rigid target,
  /// a target farther than 1e6 m from the base (naming "bTe"), a non-finite
  /// q_start, tolerance <= 0 or max_iterations < 1.
  virtual InverseKinematicsResult solve_inverse_kinematics(const Pose& bTe_target,
                                                           const JointVector& q_start,
                                                           double tolerance = 1e-10,
                                                           int max_iterations = 100) const;

  /// The uniform factor s in (0, 1] such that s |qdot_i| <= velocity limit i for every joint
  /// (1 if qdot already respects the limits). Throws std::invalid_argument naming "qdot" for
  /// NaN or inf.
  double velocity_scale(const JointVector& qdot) const;

  /// Holds `qdot` (m/s or rad/s) for `dt` seconds (> 0): qdot is first scaled uniformly to the
  /// velocity limits, then q <- q + qdot dt, each joint clamped to its position limits. Reports
  /// which joint reached a limit. Throws std::invalid_argument for non-finite qdot or dt <= 0.
  StepResult step(const JointVector& qdot, double dt);

  /// Distance of q to the nearest joint position limit, normalised by the joint's range:
  /// min_i min(q_i - lower_i, upper_i - q_i) / (upper_i - lower_i), in [0, 0.5] inside the
  /// limits (negative outside). Joints with an infinite range are ignored; empty (None in
  /// Python) if no joint has a finite range, e.g. FreeFlyingCamera (docs/conventions.md,
  /// "Missing measurements and metrics that do not apply").
  std::optional<double> joint_limit_distance(const JointVector& q) const;
  /// The same at the current q.
  std::optional<double> joint_limit_distance() const { return joint_limit_distance(q_); }

 protected:
  /// Validates and stores limits and the initial q (within the limits).
  Robot(const JointLimits& limits, const JointVector& q);

  /// Integrates an already scaled, finite qdot over dt > 0 and fills the clamping fields of
  /// `result`. The default adds qdot dt to q and clamps to the limits.
  virtual void integrate(const JointVector& qdot, double dt, StepResult& result);

  /// Throws std::invalid_argument naming `name` if q is not finite.
  static void require_finite_q(const JointVector& q, const char* name);

  /// The damped least-squares inversion of a given Jacobian (shared by the models).
  JointVelocities damped_inverse(const Matrix6d& J, const Twist& e_twist,
                                 const DampingOptions& options,
                                 bool scale_to_velocity_limits = true) const;

  JointVector q_;
  JointLimits limits_;
};

}  // namespace visualservo
