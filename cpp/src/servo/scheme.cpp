#include "visualservo/servo/scheme.hpp"

#include "visualservo/core/checks.hpp"

namespace visualservo {

namespace {

constexpr bool same_text(const char* a, const char* b) {
  while (*a != '\0' && *a == *b) {
    ++a;
    ++b;
  }
  return *a == *b;
}

// The registry lists every scheme once, in the enumeration's order (scheme_traits indexes it).
constexpr bool registry_in_order() {
  int i = 0;
  for (const auto& entry : EnumNames<Scheme>::table) {
    if (static_cast<int>(entry.value) != i++) return false;
  }
  return i == static_cast<int>(Scheme::kPhotometric) + 1;
}
static_assert(registry_in_order(), "the scheme registry must list every scheme in enum order");

constexpr bool names_unique() {
  const auto& t = EnumNames<Scheme>::table;
  for (const auto& a : t) {
    int count = 0;
    for (const auto& b : t) count += same_text(a.name, b.name) ? 1 : 0;
    if (count != 1) return false;
  }
  return true;
}
static_assert(names_unique(), "two schemes of the registry share a name");

}  // namespace

const SchemeTraits& scheme_traits(Scheme scheme) {
  return EnumNames<Scheme>::table[static_cast<int>(scheme)];
}

const char* measurement_kind_name(MeasurementKind kind) { return enum_name(kind); }

const char* scheme_name(Scheme scheme) { return enum_name(scheme); }

const char* scheme_names() {
  static const std::string names = enum_name_list<Scheme>();
  return names.c_str();
}

Scheme scheme_from_name(const std::string& name) { return enum_from_name<Scheme>(name); }

bool is_stereo(Scheme scheme) {
  const SchemeTraits& t = scheme_traits(scheme);
  return t.stereo && !t.monocular;
}

bool is_monocular_image_scheme(Scheme scheme) {
  const SchemeTraits& t = scheme_traits(scheme);
  return t.monocular && !t.stereo && t.measurement == MeasurementKind::kPixelsAndDepths;
}

bool is_pose_scheme(Scheme scheme) { return scheme_traits(scheme).pose; }

}  // namespace visualservo
