#include "visualservo/simulation/simulation_options.hpp"

#include "visualservo/core/checks.hpp"

namespace visualservo {

void validate_options(const SimulationOptions& o) {
  validate_servo_options(o.servo);
  visit_own_fields(o, [](const FieldInfo& field, const auto& value) { check_field(field, value); });
  if (o.max_time / o.dt > 1e7) fail_argument("max_time", "max_time / dt exceeds 1e7 steps");
}

}  // namespace visualservo
