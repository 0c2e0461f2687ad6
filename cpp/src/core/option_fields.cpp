#include "visualservo/core/option_fields.hpp"

#include <cmath>

#include "visualservo/core/checks.hpp"

namespace visualservo {

void check_field(const FieldInfo& field, double value) {
  const char* name = field.name;
  switch (field.check) {
    case FieldCheck::kNone:
      return;
    case FieldCheck::kPositive:
      require_positive(value, name);
      return;
    case FieldCheck::kNonNegative:
      require_non_negative(value, name);
      return;
    case FieldCheck::kPositiveOrInfinite:
      if (!(value > 0.0)) fail_argument(name, "must be > 0 (inf: none)");
      return;
    case FieldCheck::kAboveOne:
      if (!(value > 1.0)) fail_argument(name, "must be > 1");
      return;
    case FieldCheck::kFiniteAboveOne:
      require_finite(value, name);
      if (!(value > 1.0)) fail_argument(name, "must be > 1");
      return;
    case FieldCheck::kFraction:
      if (!(value >= 0.0 && value < 1.0)) fail_argument(name, "must be in [0, 1)");
      return;
    case FieldCheck::kUnitInterval:
      if (!(value > 0.0 && value <= 1.0)) fail_argument(name, "must be in (0, 1]");
      return;
  }
}

void check_field(const FieldInfo& field, int value) {
  if (field.check == FieldCheck::kNonNegative && value < 0)
    fail_argument(field.name, "must be >= 0");
  if (field.check == FieldCheck::kPositive && value <= 0) fail_argument(field.name, "must be > 0");
}

}  // namespace visualservo
