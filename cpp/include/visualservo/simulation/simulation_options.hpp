#pragma once
/// Everything that parametrises one simulated servo run, apart from the world it runs in.

#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "visualservo/camera/pixel_noise.hpp"
#include "visualservo/control/adaptive_gain.hpp"
#include "visualservo/control/conditioning.hpp"
#include "visualservo/core/option_fields.hpp"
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
  /// Depth error: the 3D data the controller gets (depths, 3D points, the translation of the
  /// pose; true or estimated) is scaled by this factor (> 0), at the desired pose as at the
  /// current one (a biased depth sensor); 1: none.
  double depth_scale = 1.0;
};

/// The field list of SensorOptions (core/option_fields.hpp).
template <typename Options, typename Visitor>
std::enable_if_t<std::is_same_v<std::remove_const_t<Options>, SensorOptions>> visit_fields(
    Options& o, Visitor&& visit) {
  using C = FieldCheck;
  visit(FieldInfo{"noise_kind", "Kind of the pixel noise.", C::kNone, false}, o.noise);
  visit(FieldInfo{"noise_u", "Pixel noise on u (pixels).", C::kNonNegative, false}, o.noise_u);
  visit(FieldInfo{"noise_v", "Pixel noise on v (pixels).", C::kNonNegative, false}, o.noise_v);
  visit(FieldInfo{"quantization", "Pixel quantization step (pixels, >= 0); 0: none.",
                  C::kNonNegative},
        o.quantization);
  visit(FieldInfo{"rate_2d", "Rate of the image measurements (Hz, >= 0); 0: every control step.",
                  C::kNonNegative},
        o.rate_2d);
  visit(FieldInfo{"rate_3d",
                  "Rate of the 3D data (Hz, >= 0; a divisor of the 2D rate); 0: the 2D rate.",
                  C::kNonNegative},
        o.rate_3d);
  visit(FieldInfo{"delay", "One sample of measurement delay."}, o.delay);
  visit(FieldInfo{"depth_scale",
                  "Depth error: the 3D data given to the controller (true or estimated) is "
                  "scaled by this factor (> 0), at the desired pose too; 1: none.",
                  C::kPositive},
        o.depth_scale);
}

/// Options of one run: the servo's options (they live once, in `servo`) beside the
/// simulation's own. Every field has a documented default.
///
/// C++: each field's documentation is its entry in visit_own_fields below, the one list that
/// gives the Python keywords, their defaults and docs.
struct SimulationOptions {
  ServoOptions servo;
  double dt = 0.04;
  double max_time = 60.0;
  double tolerance_translation = 1e-4;
  double tolerance_rotation = 0.01 * M_PI / 180.0;
  double divergence_factor = 10.0;
  double robot_singular_threshold = 1e-3;
  SensorOptions sensor;
  bool joint_space = false;
  Configuration configuration = Configuration::kEyeInHand;
  std::uint64_t seed = 0;
  bool record_history = true;
};

/// The simulation's own fields of SimulationOptions (all but `servo`), sensor included.
template <typename Options, typename Visitor>
std::enable_if_t<std::is_same_v<std::remove_const_t<Options>, SimulationOptions>> visit_own_fields(
    Options& o, Visitor&& visit) {
  using C = FieldCheck;
  visit(FieldInfo{"dt",
                  "Control period (s, > 0): the twist is held over dt, the pose moved by the "
                  "exact SE(3) exponential (docs/conventions.md).",
                  C::kPositive},
        o.dt);
  visit(FieldInfo{"max_time", "Time limit (s, > 0).", C::kPositive}, o.max_time);
  visit(FieldInfo{"tolerance_translation",
                  "Convergence tolerance on the true translation error of cTo against cdTo "
                  "(m, > 0).",
                  C::kPositive},
        o.tolerance_translation);
  visit(FieldInfo{"tolerance_rotation",
                  "Convergence tolerance on the true rotation error of cTo against cdTo "
                  "(rad, > 0).",
                  C::kPositive},
        o.tolerance_rotation);
  visit(FieldInfo{"divergence_factor",
                  "The run diverges when the target is farther than this (> 1) times the larger "
                  "of its initial and desired distances.",
                  C::kFiniteAboveOne},
        o.divergence_factor);
  visit(FieldInfo{"robot_singular_threshold",
                  "Smallest robot-Jacobian singular value below which the run ends "
                  "'robot_singular' (>= 0); 0 disables the check.",
                  C::kNonNegative},
        o.robot_singular_threshold);
  visit_fields(o.sensor, visit);
  visit(FieldInfo{"joint_space",
                  "Joint-space control qdot = -lambda (L cVe eJe)^+ e with the robot's "
                  "Jacobian (of a free-flying camera: the camera twist itself); implied by "
                  "joint_limit_avoidance."},
        o.joint_space);
  visit(FieldInfo{"configuration",
                  "'eye_in_hand' (the robot carries the camera) or 'eye_to_hand' (it carries "
                  "the target at eTo, the camera is fixed)."},
        o.configuration);
  visit(FieldInfo{"seed", "Seed of the pixel noise."}, o.seed);
  visit(FieldInfo{"record_history",
                  "Keep the per-sample history (off for batch runs that need only the metrics)."},
        o.record_history);
}

/// The field list of SimulationOptions (core/option_fields.hpp): the servo's fields, then the
/// simulation's own (visit_own_fields).
template <typename Options, typename Visitor>
std::enable_if_t<std::is_same_v<std::remove_const_t<Options>, SimulationOptions>> visit_fields(
    Options& o, Visitor&& visit) {
  visit_fields(o.servo, visit);
  visit_own_fields(o, visit);
}

/// Throws std::invalid_argument, naming the field, for non-finite or out-of-range options.
void validate_options(const SimulationOptions& options);

}  // namespace visualservo
