#pragma once
/// What a Servo knows of the world (its models) and how it controls (its options).

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>

#include "visualservo/camera/camera.hpp"
#include "visualservo/camera/stereo_rig.hpp"
#include "visualservo/camera/textured_plane.hpp"
#include "visualservo/control/adaptive_gain.hpp"
#include "visualservo/control/conditioning.hpp"
#include "visualservo/control/robust_weights.hpp"
#include "visualservo/core/enum_names.hpp"
#include "visualservo/core/option_fields.hpp"
#include "visualservo/core/types.hpp"
#include "visualservo/features/feature_base.hpp"
#include "visualservo/servo/scheme.hpp"

namespace visualservo {

/// Where the 3D data of a scheme (depths, 3D points, the object pose) comes from.
/// kTrue: given with each measurement (ground truth in simulation, a depth sensor...).
/// kEstimated: from the pixels, as on a real robot: POSIT (with the model's camera) for a
/// monocular camera, triangulation and a rigid fit (with the model's rig) for a stereo rig.
enum class ThreeDSource { kTrue, kEstimated };

template <>
struct EnumNames<ThreeDSource> {
  static constexpr const char* noun = "source";
  static constexpr const char* argument = "three_d";
  static constexpr EnumName<ThreeDSource> table[] = {
      {ThreeDSource::kTrue, "true"},
      {ThreeDSource::kEstimated, "estimated"},
  };
};

/// "true", "estimated".
const char* three_d_source_name(ThreeDSource source);
/// The ThreeDSource of a name; throws std::invalid_argument naming "three_d" otherwise.
ThreeDSource three_d_source_from_name(const std::string& name);

/// Where the camera is. kEyeInHand: on the end effector at eTc (the controlled frame moves
/// with the robot). kEyeToHand: fixed at bTc in the robot base (world) frame, observing a
/// target carried by the end effector; the features then move as s_dot = -L cVe v_e, with
/// cVe = twist_transform(cTe) of the current cTe = bTc^-1 bTe.
enum class Configuration { kEyeInHand, kEyeToHand };

template <>
struct EnumNames<Configuration> {
  static constexpr const char* noun = "configuration";
  static constexpr const char* argument = "configuration";
  static constexpr EnumName<Configuration> table[] = {
      {Configuration::kEyeInHand, "eye_in_hand"},
      {Configuration::kEyeToHand, "eye_to_hand"},
  };
};

/// "eye_in_hand", "eye_to_hand".
const char* configuration_name(Configuration configuration);
/// The Configuration of a name; throws std::invalid_argument naming "configuration" otherwise.
Configuration configuration_from_name(const std::string& name);

/// The projector of the secondary tasks in joint-space control. kClassical: P = I - J^+ J of
/// the task Jacobian J = L cVe eJe (Siciliano; Samson, Le Borgne and Espiau 1991): zero when the
/// task uses every joint (6 independent features on a 6-joint arm). kNorm: the large projection
/// operator of Marey and Chaumette 2010 for the norm of the error, P = I - J^t e e^t J /
/// ||J^t e||^2 (rank n - 1: free DOFs even on a 6-joint arm), with the main task
/// qdot = -lambda ||e||^2 J^t e / ||J^t e||^2 (||e|| decays as exp(-lambda t)); it hands over
/// smoothly to the classical law and projector when ||e|| falls from norm_switch to
/// norm_switch / 2 times its value at the first update.
enum class Projector { kClassical, kNorm };

template <>
struct EnumNames<Projector> {
  static constexpr const char* noun = "projector";
  static constexpr const char* argument = "projector";
  static constexpr EnumName<Projector> table[] = {
      {Projector::kClassical, "classical"},
      {Projector::kNorm, "norm"},
  };
};

/// "classical", "norm".
const char* projector_name(Projector projector);
/// The Projector of a name; throws std::invalid_argument naming "projector" otherwise.
Projector projector_from_name(const std::string& name);

/// Joint-limit avoidance as a secondary task (Chaumette and Marchand 2001, "A redundancy-based
/// iterative approach for avoiding joint limits: application to visual servoing", the
/// gradient-projection form): with the range dq_i = upper_i - lower_i and the activation
/// thresholds l_i = lower_i + activation dq_i, u_i = upper_i - activation dq_i, the cost
/// h(q) = 1/2 sum_i (q_i - u_i)^2 [q_i > u_i] + (q_i - l_i)^2 [q_i < l_i] is zero in the middle
/// of the range and grows near the limits; the secondary joint velocity g = -gain grad h is
/// projected in the null space of the main task (Projector) and added to it. With the classical
/// projector it acts only where the task leaves free joints (never with 6 independent features
/// on 6 joints); with Projector::kNorm (Marey and Chaumette 2010) it has n - 1 free directions.
struct JointLimitAvoidance {
  bool enabled = false;
  /// Fraction rho of each joint's range, at each end, where the cost is active, (0, 0.5).
  double activation = 0.1;
  /// kappa (1/s) of g = -kappa grad h, > 0.
  double gain = 2.0;
};

/// The models the controller believes in (they may differ from the true ones: calibration
/// error). The controlled frame c is the camera frame, or the rig's cyclopean frame when the
/// scheme is a stereo one or no camera is given.
struct ServoModel {
  /// The monocular camera (monocular schemes; with a rig, points3d and the pose schemes use the
  /// rig unless a camera is given).
  std::optional<Camera> camera;
  /// The stereo rig (stereo schemes).
  std::optional<StereoRig> rig;
  /// Target points (n, 3) in the object frame, metres: needed by set_desired_pose and by
  /// ThreeDSource::kEstimated (n >= 4); may be empty otherwise.
  Points3 target;
  /// Pose of the controlled frame in the end-effector frame (eye-in-hand).
  Pose eTc = Pose::Identity();
  /// Eye-in-hand or eye-to-hand.
  Configuration configuration = Configuration::kEyeInHand;
  /// Pose of the fixed camera (controlled frame) in the robot base frame (eye-to-hand).
  Pose bTc = Pose::Identity();
  /// Joint position limits (n each, lower < upper; m or rad) for joint-limit avoidance.
  Eigen::VectorXd joint_lower, joint_upper;
  /// The textured plane of the photometric scheme (its frame is the object frame o): with it,
  /// set_desired_pose renders the desired image; without it, show the desired image
  /// (set_desired_measurement).
  std::optional<TexturedPlane> plane;
};

/// How the Servo controls. Every field has a documented default.
///
/// C++: each field's documentation is its entry in visit_fields below, the one list that gives
/// the Python keywords, their defaults and docs.
struct ServoOptions {
  Scheme scheme = Scheme::kIbvs;
  InteractionChoice interaction = InteractionChoice::kCurrent;
  AdaptiveGain gain = AdaptiveGain(0.5);
  double singular_threshold = kDefaultSingularThreshold;
  double condition_limit = kDefaultConditionLimit;
  double max_linear_speed = std::numeric_limits<double>::infinity();
  double max_angular_speed = std::numeric_limits<double>::infinity();
  ThreeDSource three_d = ThreeDSource::kTrue;
  bool refine_pose = false;
  double smooth_start = 0.0;
  Projector projector = Projector::kClassical;
  double norm_switch = 0.1;
  JointLimitAvoidance joint_limit_avoidance;
  RobustKind robust = RobustKind::kNone;
  double robust_tuning = 0.0;
  double robust_min_scale = 1e-6;
  int min_points = 0;
};

/// The field list of ServoOptions (core/option_fields.hpp), in the order of the Python
/// keywords; `Options` is ServoOptions or const ServoOptions.
template <typename Options, typename Visitor>
std::enable_if_t<std::is_same_v<std::remove_const_t<Options>, ServoOptions>> visit_fields(
    Options& o, Visitor&& visit) {
  using C = FieldCheck;
  visit(FieldInfo{"scheme", "The scheme (a name of the registry).", C::kNone, false}, o.scheme);
  visit(FieldInfo{"gain",
                  "lambda (1/s), or (gain_at_zero, gain_at_infinity, slope_at_zero) for an "
                  "adaptive gain in ||e||."},
        o.gain);
  visit(FieldInfo{"interaction",
                  "Where image-point interaction matrices are evaluated ('ibvs', 'stereo_ibvs')."},
        o.interaction);
  visit(FieldInfo{"three_d",
                  "Source of the 3D data (depths, 3D points, pose): given with each measurement, "
                  "or estimated from the pixels (POSIT, or the rig's triangulation)."},
        o.three_d);
  visit(FieldInfo{"refine_pose",
                  "Refine POSIT poses by Levenberg-Marquardt (a coplanar target is always "
                  "refined)."},
        o.refine_pose);
  visit(FieldInfo{"singular_threshold",
                  "Relative singular-value threshold of the pseudo-inverse, in [0, 1): a "
                  "singular value dropped below it makes the status 'singular'.",
                  C::kFraction},
        o.singular_threshold);
  visit(FieldInfo{"condition_limit",
                  "Condition number of L above which an update is ill-conditioned (> 1): the "
                  "twist is still commanded, the output's control_status is 'ill_conditioned' "
                  "(the twist is large because L is nearly singular).",
                  C::kAboveOne},
        o.condition_limit);
  visit(FieldInfo{"max_linear_speed", "Twist saturation (m/s, > 0; inf: none), direction kept.",
                  C::kPositiveOrInfinite},
        o.max_linear_speed);
  visit(FieldInfo{"max_angular_speed", "Twist saturation (rad/s, > 0; inf: none), direction kept.",
                  C::kPositiveOrInfinite},
        o.max_angular_speed);
  visit(FieldInfo{"smooth_start",
                  "mu (1/s, >= 0; 0: off) of the smooth start (continuous sequencing, Mansard and "
                  "Chaumette 2007): v(t) = -lambda L^+ e + exp(-mu (t - t0)) lambda L^+(t0) "
                  "e(t0), t0 the first update; the first twist is zero and the velocity rises "
                  "with the time constant 1/mu to the plain law. Needs the time of each update.",
                  C::kNonNegative},
        o.smooth_start);
  visit(FieldInfo{"projector",
                  "Projector of the secondary tasks in joint-space control (see "
                  "JointLimitAvoidance)."},
        o.projector);
  visit(FieldInfo{"norm_switch",
                  "Projector 'norm': fraction of the first ||e|| where the hand-over to the "
                  "classical law starts (it ends at half of it), (0, 1].",
                  C::kUnitInterval},
        o.norm_switch);
  visit(FieldInfo{"joint_limit_avoidance",
                  "Joint-limit avoidance as a secondary task (True, or a JointLimitAvoidance; "
                  "joint-space control with joint limits)."},
        o.joint_limit_avoidance);
  visit(FieldInfo{"robust",
                  "M-estimator of the robust law v = -lambda (W L)^+ W e: 'none' (the plain "
                  "law), 'huber' or 'tukey', with weights (scale: the median absolute deviation) "
                  "of the residuals of the fit e ~ L x, iterated; for the laws on a stacked L and "
                  "e (the point schemes), not the closed-form inverse of the pose schemes."},
        o.robust);
  visit(FieldInfo{"robust_tuning",
                  "Tuning constant of the M-estimator (>= 0; 0: its default, 1.345 Huber, "
                  "4.6851 Tukey).",
                  C::kNonNegative},
        o.robust_tuning);
  visit(FieldInfo{"robust_min_scale", "Floor of the robust scale, in the units of e (>= 0).",
                  C::kNonNegative},
        o.robust_min_scale);
  visit(FieldInfo{"min_points",
                  "With matched points (ids): the fewest an update needs (0: the fewest that "
                  "give a full-rank L).",
                  C::kNonNegative},
        o.min_points);
}

/// Throws std::invalid_argument, naming the field, for out-of-range options.
void validate_servo_options(const ServoOptions& options);

/// True if the servo of `options` measures with the model's rig: stereo schemes, or no camera.
bool servo_uses_rig(const ServoModel& model, const ServoOptions& options);

/// Throws std::invalid_argument, naming the field, if the model cannot serve the scheme: no
/// camera or rig, a stereo scheme without a rig, a non-finite target, fewer than 4 target points
/// for ThreeDSource::kEstimated, a non-rigid eTc.
void validate_servo_model(const ServoModel& model, const ServoOptions& options);

}  // namespace visualservo
