#pragma once
/// The status of one Servo::update.

#include <string>

#include "visualservo/core/enum_names.hpp"

namespace visualservo {

/// kOk: the twist (and joint velocities) of the control law. kSingular: the interaction (or
/// task) matrix is singular or its condition number exceeds ServoOptions::condition_limit, or
/// the features are undefined at the measured configuration (DegenerateFeature: a point at the
/// principal point for polar points, collinear points for the partitioned polygon, isotropic
/// moments for the moment orientation).
/// kEstimationFailed: the 3D part could not be estimated from the pixels (ThreeDSource::
/// kEstimated: POSIT failed, a point came out behind the camera, a non-positive disparity).
/// kNonFinite: the law produced a non-finite value (overflow, e.g. an enormous gain).
/// kTooFewPoints: a measurement of matched points (Measurement::ids) has fewer points than the
/// law needs (ServoOptions::min_points).
/// On every status but kOk the commanded twist and joint velocities are zero (stop the robot);
/// the next good update recovers.
enum class ServoStatus { kOk, kSingular, kEstimationFailed, kNonFinite, kTooFewPoints };

template <>
struct EnumNames<ServoStatus> {
  static constexpr const char* noun = "status";
  static constexpr const char* argument = "status";
  static constexpr EnumName<ServoStatus> table[] = {
      {ServoStatus::kOk, "ok"},
      {ServoStatus::kSingular, "singular"},
      {ServoStatus::kEstimationFailed, "estimation_failed"},
      {ServoStatus::kNonFinite, "non_finite"},
      {ServoStatus::kTooFewPoints, "too_few_points"},
  };
};

/// "ok", "singular", "estimation_failed", "non_finite", "too_few_points".
const char* servo_status_name(ServoStatus status);

}  // namespace visualservo
