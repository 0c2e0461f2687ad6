#pragma once
/// The field list of an options struct: one visitor per struct (visit_fields, next to the
/// struct) calls `visit(FieldInfo, member)` once per field, in a fixed order. That one list
/// drives the validation (validate_fields), the Python keywords with their defaults and docs,
/// the repr and the campaign keys, so that a field is spelled once.

#include <cstdint>

namespace visualservo {

/// The rule a numeric field's value obeys.
enum class FieldCheck {
  kNone,
  kPositive,            ///< finite, > 0
  kNonNegative,         ///< finite, >= 0
  kPositiveOrInfinite,  ///< > 0; +inf means none
  kAboveOne,            ///< > 1 (+inf allowed)
  kFiniteAboveOne,      ///< finite, > 1
  kFraction,            ///< in [0, 1)
  kUnitInterval,        ///< in (0, 1]
};

/// One entry of a field list.
struct FieldInfo {
  /// The field's name: its Python keyword and the name its errors give.
  const char* name;
  /// One line saying what the field is, with its unit.
  const char* doc;
  FieldCheck check = FieldCheck::kNone;
  /// False for a field that is not a Python keyword of its own (the scheme, a positional
  /// argument; the pixel noise's kind and amplitudes, given together as a PixelNoise).
  bool keyword = true;
};

/// Throws std::invalid_argument naming the field when `value` breaks its check.
void check_field(const FieldInfo& field, double value);
void check_field(const FieldInfo& field, int value);
/// Fields of other types (flags, enumerations, gains...) are valid by construction.
template <typename T>
void check_field(const FieldInfo&, const T&) {}

/// Checks every field of `options` against its FieldInfo (visit_fields of its type).
template <typename Options>
void validate_fields(const Options& options) {
  visit_fields(options,
               [](const FieldInfo& field, const auto& value) { check_field(field, value); });
}

}  // namespace visualservo
