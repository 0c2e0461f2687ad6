#pragma once
/// The defaults of the one conditioning rule shared by ControlLaw, Servo and simulate.
///
/// The rule: singular values of L (of J in joint space) at or below singular_threshold *
/// sigma_max are dropped; a dropped one makes the status singular (the law loses a direction:
/// Servo and simulate stop). A full-rank L whose condition number sigma_max / sigma_min exceeds
/// condition_limit is ill_conditioned: the twist is commanded, and the status (ControlOutput,
/// ServoOutput::control_status) says that it is large because L is nearly singular.

namespace visualservo {

/// Relative singular-value threshold of the pseudo-inverse (condition numbers above its
/// inverse, 1e6, are singular).
inline constexpr double kDefaultSingularThreshold = 1e-6;

/// Condition number above which a full-rank L is ill_conditioned. Below 1 / threshold, so the
/// status is reachable. 1e4: every converged run of the benchmark tasks with the image-point
/// schemes stays below about 3e3 (the mean-interaction IBVS of the 180-degree roll reaches 2e4
/// while its L is nearly singular), and the twist of an IBVS law grows with the condition
/// number (about 60 times its normal size at 3.3e5, just before the rank drops).
inline constexpr double kDefaultConditionLimit = 1e4;

}  // namespace visualservo
