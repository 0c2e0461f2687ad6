#pragma once
/// Everything that parametrises one simulated servo run, apart from the world it runs in.

#include <cmath>
#include <cstdint>
#include <limits>

#include "visualservo/camera/pixel_noise.hpp"
#include "visualservo/control/adaptive_gain.hpp"
#include "visualservo/control/conditioning.hpp"
#include "visualservo/features/feature_base.hpp"
#include "visualservo/servo/scheme.hpp"
#include "visualservo/servo/servo_options.hpp"

namespace visualservo {

/// How the simulated sensor measures.
struct SensorOptions {
  /// Pixel noise on u and v (pixels): half-width for uniform noise, sigma for Gaussian noise.
  NoiseKind noise = NoiseKind::kNone;
  double noise_u = 0.0;
  double noise_v = 0.0;
  /// Pixel quantization step (pixels); 0 means none, 1 integer pixels.
  double quantization = 0.0;
  /// Rate of the image measurements (Hz); 0 means every control step (1 / dt).
  double rate_2d = 0.0;
  /// Rate of the 3D data (Hz), e.g. 12.5 Hz for POSIT in the paper; 0 means the 2D rate.
  double rate_3d = 0.0;
  /// Use the measurement of the previous sample (one sample of delay).
  bool delay = false;
  /// Source of the 3D data (servo/servo_options.hpp): kTrue is the simulator's ground truth,
  /// kEstimated the Servo's estimate from the noisy pixels.
  ThreeDSource three_d = ThreeDSource::kTrue;
  /// Refine POSIT poses by Levenberg-Marquardt (monocular kEstimated only). A coplanar target
  /// model is refined whatever this says (its unrefined POSIT fails on noisy pixels).
  bool refine_pose = false;
  /// Depth error: the 3D data the controller gets (depths, 3D points, the translation of the
  /// pose; true or estimated) is scaled by this factor (> 0), at the desired pose as at the
  /// current one (a biased depth sensor); 1: none.
  double depth_scale = 1.0;
};

/// Options of one run. Every field has a documented default.
struct SimulationOptions {
  Scheme scheme = Scheme::kIbvs;
  /// Where image-point interaction matrices are evaluated (kIbvs and kStereoIbvs).
  InteractionChoice interaction = InteractionChoice::kCurrent;
  /// lambda (1/s), constant or adaptive.
  AdaptiveGain gain = AdaptiveGain(0.5);
  /// Control period (s), > 0: the twist is held over dt (docs/conventions.md).
  double dt = 0.04;
  /// Time limit (s), > 0.
  double max_time = 60.0;
  /// Convergence: true translation error (m) and rotation error (rad) of cTo against cdTo.
  double tolerance_translation = 1e-4;
  double tolerance_rotation = 0.01 * M_PI / 180.0;
  /// Twist saturation (m/s, rad/s); +inf: none.
  double max_linear_speed = std::numeric_limits<double>::infinity();
  double max_angular_speed = std::numeric_limits<double>::infinity();
  /// The run has diverged when the camera-target distance exceeds this factor times the larger
  /// of its initial and desired values (> 1).
  double divergence_factor = 10.0;
  /// Relative singular-value threshold of the pseudo-inverse (a dropped singular value ends the
  /// run kSingular) and the condition number above which an interaction matrix is
  /// ill-conditioned (the run goes on; the recorded condition says so), as in Servo
  /// (control/conditioning.hpp).
  double singular_threshold = kDefaultSingularThreshold;
  double condition_limit = kDefaultConditionLimit;
  /// End the run with kRobotSingular when the robot Jacobian's smallest singular value falls
  /// below this (units of the Jacobian's singular values); 0 disables the check.
  double robot_singular_threshold = 1e-3;
  SensorOptions sensor;
  /// Joint-space control (Servo::set_joint_state): qdot = -lambda (L cVe eJe)^+ e, with eJe of
  /// the robot (of a free-flying camera: the camera twist itself); implied by
  /// joint_limit_avoidance.
  bool joint_space = false;
  /// Projector of the secondary tasks and its hand-over (ServoOptions).
  Projector projector = Projector::kClassical;
  double norm_switch = 0.1;
  /// Joint-limit avoidance with the robot's limits (ServoOptions; needs a robot).
  JointLimitAvoidance joint_limit_avoidance;
  /// Smooth start mu (1/s; 0: off), ServoOptions::smooth_start.
  double smooth_start = 0.0;
  /// Eye-in-hand (the robot carries the camera) or eye-to-hand (it carries the target at
  /// SimulationSetup::eTo, the camera is fixed).
  Configuration configuration = Configuration::kEyeInHand;
  /// Seed of the pixel noise.
  std::uint64_t seed = 0;
  /// Keep the per-sample history (off for batch runs that need only the metrics).
  bool record_history = true;
};

/// Throws std::invalid_argument, naming the field, for non-finite or out-of-range options.
void validate_options(const SimulationOptions& options);

}  // namespace visualservo
