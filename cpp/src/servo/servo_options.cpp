#include "visualservo/servo/servo_options.hpp"

#include <cmath>

#include "visualservo/core/checks.hpp"
#include "visualservo/geometry/rotation.hpp"

namespace visualservo {
const char* configuration_name(Configuration configuration) { return enum_name(configuration); }

Configuration configuration_from_name(const std::string& name) {
  return enum_from_name<Configuration>(name);
}

const char* projector_name(Projector projector) { return enum_name(projector); }

Projector projector_from_name(const std::string& name) { return enum_from_name<Projector>(name); }

const char* three_d_source_name(ThreeDSource source) { return enum_name(source); }

ThreeDSource three_d_source_from_name(const std::string& name) {
  return enum_from_name<ThreeDSource>(name);
}

void validate_servo_options(const ServoOptions& o) {
  validate_fields(o);
  const JointLimitAvoidance& a = o.joint_limit_avoidance;
  if (!(a.activation > 0.0 && a.activation < 0.5)) {
    fail_argument("joint_limit_avoidance.activation", "must be in (0, 0.5)");
  }
  require_positive(a.gain, "joint_limit_avoidance.gain");
}

bool servo_uses_rig(const ServoModel& model, const ServoOptions& options) {
  return is_stereo(options.scheme) || !model.camera;
}

void validate_servo_model(const ServoModel& m, const ServoOptions& o) {
  if (!m.camera && !m.rig) fail_argument("camera", "a camera or a stereo rig is required");
  if (is_stereo(o.scheme) && !m.rig) {
    fail_argument("rig", "scheme '" + std::string(scheme_name(o.scheme)) +
                             "' needs a stereo rig (rig=StereoRig(...))");
  }
  if (is_monocular_image_scheme(o.scheme) && !m.camera) {
    fail_argument("camera", "scheme '" + std::string(scheme_name(o.scheme)) +
                                "' is monocular: it needs camera=Camera(...)");
  }
  if (o.scheme == Scheme::kPhotometric) {
    if (!m.camera) fail_argument("camera", "scheme 'photometric' needs camera=Camera(...)");
    if (o.three_d != ThreeDSource::kTrue) {
      fail_argument("three_d",
                    "scheme 'photometric' takes the plane's depth from the measured "
                    "pose cTo: use three_d='true'");
    }
  }
  require_finite(m.target, "target");
  if (o.three_d == ThreeDSource::kEstimated && m.target.rows() < 4) {
    fail_argument("target", "three_d='estimated' needs a target model of at least 4 points, got " +
                                std::to_string(m.target.rows()));
  }
  require_finite(m.eTc.matrix(), "eTc");
  require_rotation(m.eTc.linear(), "eTc");
  require_finite(m.bTc.matrix(), "bTc");
  require_rotation(m.bTc.linear(), "bTc");
  if (m.joint_lower.size() != m.joint_upper.size()) {
    fail_argument("joint_upper", "must have as many joints as joint_lower (" +
                                     std::to_string(m.joint_lower.size()) + "), got " +
                                     std::to_string(m.joint_upper.size()));
  }
  for (Eigen::Index i = 0; i < m.joint_lower.size(); ++i) {
    if (std::isnan(m.joint_lower(i)) || std::isnan(m.joint_upper(i)) ||
        !(m.joint_lower(i) < m.joint_upper(i))) {
      fail_argument("joint_lower", "joint " + std::to_string(i) +
                                       ": the limits must be ordered, lower < upper (no NaN)");
    }
  }
  if (o.joint_limit_avoidance.enabled && m.joint_lower.size() == 0) {
    fail_argument("joint_limit_avoidance", "needs the joint limits (joint_lower, joint_upper)");
  }
}

}  // namespace visualservo
