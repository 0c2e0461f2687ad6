#pragma once
// The Python side of the options' field lists (visualservo/core/option_fields.hpp): each
// field's keyword is read, its default shown and its doc written from the one visit_fields of
// its struct, so that simulate, simulate_many, ServoSimulation, Servo, their signatures, their
// docstrings and the reprs agree by construction.

#include <pybind11/pybind11.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>

#include "pickling.hpp"
#include "visualservo/control/adaptive_gain.hpp"
#include "visualservo/core/checks.hpp"
#include "visualservo/core/enum_names.hpp"
#include "visualservo/core/option_fields.hpp"
#include "visualservo/servo/servo_options.hpp"
#include "vs_doc.hpp"

namespace visualservo::bindings {

namespace py = pybind11;

/// joint_limit_avoidance= of simulate and Servo: a bool or a JointLimitAvoidance (bind_servo.cpp).
JointLimitAvoidance joint_limit_avoidance_from(const py::handle& obj);

inline std::string type_name(const py::handle& obj) {
  return py::str(py::type::handle_of(obj).attr("__name__"));
}

/// TypeError naming the keyword `key`: `obj` is not `expected`.
[[noreturn]] inline void fail_type(const std::string& key, const std::string& expected,
                                   const py::handle& obj) {
  throw py::type_error(key + ": must be " + expected + ", got " + type_name(obj));
}

/// The number of the keyword `key` (an int, a float or anything with __float__ but str, bytes
/// and bool's look-alikes); TypeError naming `key` otherwise.
inline double number_from(const py::handle& obj, const std::string& key) {
  if (py::isinstance<py::str>(obj) || py::isinstance<py::bytes>(obj) ||
      !(py::isinstance<py::float_>(obj) || py::isinstance<py::int_>(obj) ||
        py::hasattr(obj, "__float__"))) {
    fail_type(key, "a number", obj);
  }
  try {
    return obj.cast<double>();
  } catch (const py::cast_error&) {
    fail_type(key, "a number", obj);
  }
}

/// A flag: True/False (or a numpy bool); TypeError naming `key` otherwise.
inline bool flag_from(const py::handle& obj, const std::string& key) {
  if (!py::isinstance<py::bool_>(obj) &&
      !py::isinstance(obj, py::module_::import("numpy").attr("bool_"))) {
    fail_type(key, "True or False", obj);
  }
  return obj.cast<bool>();
}

/// A non-negative integer (a Python or numpy int, not a bool); TypeError or ValueError naming
/// `key` otherwise.
inline std::uint64_t count_from(const py::handle& obj, const std::string& key,
                                std::uint64_t limit = std::numeric_limits<std::uint64_t>::max()) {
  if (py::isinstance<py::bool_>(obj) || !py::hasattr(obj, "__index__")) {
    fail_type(key, "an integer >= 0", obj);
  }
  const py::int_ value = py::reinterpret_steal<py::int_>(PyNumber_Index(obj.ptr()));
  if (!value) throw py::error_already_set();
  if (value < py::int_(0)) {
    fail_argument(key, "must be an integer >= 0, got " + std::string(py::str(value)));
  }
  if (limit == std::numeric_limits<std::uint64_t>::max() && value > py::int_(limit)) {
    fail_argument(key, "must be < 2**64, got " + std::string(py::str(value)));
  }
  // Compared as Python integers, so that any size is refused with the bound and the value.
  if (value > py::int_(limit)) {
    fail_argument(key,
                  "must be <= " + std::to_string(limit) + ", got " + std::string(py::str(value)));
  }
  return value.cast<std::uint64_t>();
}

inline std::string text_from(const py::handle& obj, const std::string& key) {
  if (!py::isinstance<py::str>(obj)) fail_type(key, "a str", obj);
  return obj.cast<std::string>();
}

/// gain=: a float, a tuple (gain_at_zero, gain_at_infinity, slope_at_zero) or an AdaptiveGain.
inline AdaptiveGain gain_from(const py::handle& obj, const std::string& key = "gain") {
  if (py::isinstance<AdaptiveGain>(obj)) return obj.cast<AdaptiveGain>();
  if (py::isinstance<py::tuple>(obj) || py::isinstance<py::list>(obj)) {
    const auto values = py::reinterpret_borrow<py::sequence>(obj);
    if (values.size() != 3) {
      fail_argument(key, "an adaptive gain is (gain_at_zero, gain_at_infinity, slope_at_zero)");
    }
    return AdaptiveGain(number_from(values[0], key + "[0]"), number_from(values[1], key + "[1]"),
                        number_from(values[2], key + "[2]"));
  }
  if (py::isinstance<py::str>(obj) || !py::hasattr(obj, "__float__")) {
    fail_type(key,
              "a float, a tuple (gain_at_zero, gain_at_infinity, slope_at_zero) or an "
              "AdaptiveGain",
              obj);
  }
  const double lambda = number_from(obj, key);
  if (!(lambda > 0.0) || !std::isfinite(lambda)) fail_argument(key, "must be a finite value > 0");
  return AdaptiveGain(lambda);
}

// One field's value from Python, by the field's C++ type.
inline void field_from_python(const py::handle& obj, const char* key, double& out) {
  out = number_from(obj, key);
}
inline void field_from_python(const py::handle& obj, const char* key, bool& out) {
  out = flag_from(obj, key);
}
inline void field_from_python(const py::handle& obj, const char* key, int& out) {
  out = static_cast<int>(count_from(obj, key, std::numeric_limits<int>::max()));
}
inline void field_from_python(const py::handle& obj, const char* key, std::uint64_t& out) {
  out = count_from(obj, key);
}
inline void field_from_python(const py::handle& obj, const char* key, AdaptiveGain& out) {
  out = gain_from(obj, key);
}
inline void field_from_python(const py::handle& obj, const char*, JointLimitAvoidance& out) {
  out = joint_limit_avoidance_from(obj);
}
template <typename E, std::enable_if_t<std::is_enum_v<E>, int> = 0>
void field_from_python(const py::handle& obj, const char* key, E& out) {
  out = enum_from_name<E>(text_from(obj, key), key);
}

// One field's value as Python shows it (its default in signatures, its value in reprs).
inline py::object field_to_python(double v) { return py::float_(v); }
inline py::object field_to_python(bool v) { return py::bool_(v); }
inline py::object field_to_python(int v) { return py::int_(v); }
inline py::object field_to_python(std::uint64_t v) { return py::int_(v); }
inline py::object field_to_python(const AdaptiveGain& g) {
  if (g.is_constant()) return py::float_(g.gain_at_zero());
  return py::cast(g);
}
inline py::object field_to_python(const JointLimitAvoidance& a) {
  const JointLimitAvoidance off;
  if (!a.enabled && a.activation == off.activation && a.gain == off.gain) return py::bool_(false);
  return py::cast(a);
}
template <typename E, std::enable_if_t<std::is_enum_v<E>, int> = 0>
py::object field_to_python(E v) {
  return py::str(enum_name(v));
}

// One field's Python type, for its docstring entry and its annotation in the signature.
inline std::string field_doc_type(double) { return "float"; }
inline std::string field_doc_type(bool) { return "bool"; }
inline std::string field_doc_type(int) { return "int"; }
inline std::string field_doc_type(std::uint64_t) { return "int"; }
inline std::string field_doc_type(const AdaptiveGain&) { return "float, tuple or AdaptiveGain"; }
inline std::string field_doc_type(const JointLimitAvoidance&) {
  return "bool or JointLimitAvoidance";
}
template <typename E, std::enable_if_t<std::is_enum_v<E>, int> = 0>
std::string field_doc_type(E) {
  std::string out;
  for (const auto& entry : EnumNames<E>::table) {
    out += (out.empty() ? "{'" : ", '") + std::string(entry.name) + "'";
  }
  return out + "}";
}
inline std::string field_annotation(double) { return "float"; }
inline std::string field_annotation(bool) { return "bool"; }
inline std::string field_annotation(int) { return "int"; }
inline std::string field_annotation(std::uint64_t) { return "int"; }
inline std::string field_annotation(const AdaptiveGain&) {
  return "float | tuple[float, float, float] | visualservo._core.AdaptiveGain";
}
inline std::string field_annotation(const JointLimitAvoidance&) {
  return "bool | visualservo._core.JointLimitAvoidance";
}
template <typename E, std::enable_if_t<std::is_enum_v<E>, int> = 0>
std::string field_annotation(E) {
  return "str";
}

/// Python's text of a value in a signature (inf as Python spells it, math.inf).
inline std::string python_literal(const py::object& value) {
  if (py::isinstance<py::float_>(value) && std::isinf(value.cast<double>())) {
    return value.cast<double>() > 0 ? "math.inf" : "-math.inf";
  }
  return py::repr(value);
}

/// The keyword names of the fields of `Options`.
template <typename Options>
std::set<std::string> field_keywords() {
  std::set<std::string> out;
  const Options defaults{};
  visit_fields(defaults, [&](const FieldInfo& f, const auto&) {
    if (f.keyword) out.insert(f.name);
  });
  return out;
}

/// Sets the keyword fields of `options` from `kwargs` (a missing or None keyword keeps the
/// field's value); keywords that are no field are left to the caller.
template <typename Options>
void fields_from_kwargs(const py::dict& kwargs, Options& options) {
  visit_fields(options, [&](const FieldInfo& f, auto& value) {
    if (!f.keyword) return;
    const py::str key(f.name);
    if (!kwargs.contains(key)) return;
    const py::object obj = kwargs[key];
    if (obj.is_none()) return;
    field_from_python(obj, f.name, value);
  });
}

/// [(name, default, doc)] of the keyword fields of `Options`, in their order.
template <typename Options>
py::list field_table() {
  py::list out;
  const Options defaults{};
  visit_fields(defaults, [&](const FieldInfo& f, const auto& value) {
    if (f.keyword) out.append(py::make_tuple(f.name, field_to_python(value), f.doc));
  });
  return out;
}

/// Wraps `text` at 96 columns with a 4-space indent (numpydoc's parameter description).
inline std::string indented(const std::string& text) {
  std::istringstream words(text);
  std::string word, line, out;
  while (words >> word) {
    if (!line.empty() && line.size() + 1 + word.size() > 92) {
      out += "    " + line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  if (!line.empty()) out += "    " + line + "\n";
  return out;
}

/// numpydoc entries "name : type, default value" + the doc, one per keyword field.
template <typename Options>
std::string field_doc_entries(const Options& defaults = Options{}) {
  std::string out;
  visit_fields(defaults, [&](const FieldInfo& f, const auto& value) {
    if (!f.keyword) return;
    const py::object shown = field_to_python(value);  // a str quoted, as a caller writes it
    out += std::string(f.name) + " : " + field_doc_type(value) + ", default " +
           std::string(py::isinstance<py::str>(shown) ? py::repr(shown) : py::str(shown)) + "\n" +
           indented(f.doc);
  });
  return out;
}

/// "name: type = default" of each keyword field, comma separated (a signature's keywords).
template <typename Options>
std::string field_signature(const Options& defaults = Options{}) {
  std::string out;
  visit_fields(defaults, [&](const FieldInfo& f, const auto& value) {
    if (!f.keyword) return;
    out += (out.empty() ? "" : ", ") + std::string(f.name) + ": " + field_annotation(value) +
           " = " + python_literal(field_to_python(value));
  });
  return out;
}

/// The repr of `value` as a Python expression that evaluates to it: a non-finite float as
/// float('inf') / -float('inf') / float('nan') (the repr of a float prints a bare inf).
inline std::string evaluable_repr(const py::object& value) {
  if (py::isinstance<py::float_>(value)) {
    const double v = value.cast<double>();
    if (std::isnan(v)) return "float('nan')";
    if (std::isinf(v)) return v > 0 ? "float('inf')" : "-float('inf')";
  }
  return py::repr(value);
}

// One field's value in a repr, as its keyword takes it (eval of the repr gives it back).
inline std::string field_repr(const AdaptiveGain& g) {
  if (g.is_constant()) return evaluable_repr(py::float_(g.gain_at_zero()));
  return "(" + evaluable_repr(py::float_(g.gain_at_zero())) + ", " +
         evaluable_repr(py::float_(g.gain_at_infinity())) + ", " +
         evaluable_repr(py::float_(g.slope_at_zero())) + ")";
}
inline std::string field_repr(const JointLimitAvoidance& a) {
  const py::object shown = field_to_python(a);
  if (py::isinstance<py::bool_>(shown)) return py::repr(shown);
  return "JointLimitAvoidance(activation=" + evaluable_repr(py::float_(a.activation)) +
         ", gain=" + evaluable_repr(py::float_(a.gain)) + ")";
}
template <typename V>
std::string field_repr(const V& value) {
  return evaluable_repr(field_to_python(value));
}

/// "Name(a=1, b='x', ...)": every keyword field of `options`, an expression that evaluates to
/// them in the package's namespace.
template <typename Options>
std::string fields_repr(const char* name, const Options& options) {
  std::string out = std::string(name) + "(";
  bool first = true;
  visit_fields(options, [&](const FieldInfo& f, const auto& value) {
    if (!f.keyword) return;
    out += (first ? "" : ", ") + std::string(f.name) + "=" + field_repr(value);
    first = false;
  });
  return out + ")";
}

/// The scheme and keyword fields of `options`, as a dict (the payload of its pickled state).
template <typename Options>
py::dict fields_dict(const Options& options) {
  py::dict out;
  visit_fields(options, [&](const FieldInfo& f, const auto& value) {
    if (f.keyword || std::string(f.name) == "scheme") out[f.name] = field_to_python(value);
  });
  return out;
}

/// The options of the scheme `scheme` (a str) and the keywords of `kwargs`; ValueError naming an
/// unknown keyword, the checks of each field.
template <typename Options>
Options options_from_python(const py::handle& scheme, const py::dict& kwargs,
                            void (*validate)(const Options&)) {
  static const std::set<std::string> known = field_keywords<Options>();
  for (const auto& item : kwargs) {
    const std::string key = py::str(item.first);
    if (!known.count(key)) {
      std::string valid;
      for (const auto& name : known) valid += (valid.empty() ? "" : ", ") + name;
      fail_argument(key, "unknown keyword argument; valid: " + valid);
    }
  }
  Options o;
  visit_fields(o, [&](const FieldInfo& f, auto& value) {
    if (std::string(f.name) == "scheme") field_from_python(scheme, "scheme", value);
  });
  fields_from_kwargs(kwargs, o);
  validate(o);
  return o;
}

/// The options of a fields_dict `payload` (the payload of their pickled state): every field
/// checked as a keyword is; ValueError naming `name` for a payload that is not a dict.
template <typename Options>
Options options_from_dict(const py::object& payload, const char* name,
                          void (*validate)(const Options&)) {
  if (!py::isinstance<py::dict>(payload)) {
    throw py::value_error(std::string(name) + ": cannot unpickle this state: no dict payload");
  }
  const auto d = py::reinterpret_borrow<py::dict>(payload);
  py::dict keywords;
  py::object scheme = py::str("ibvs");
  for (const auto& item : d) {
    if (py::str(item.first).cast<std::string>() == "scheme") {
      scheme = py::reinterpret_borrow<py::object>(item.second);
    } else {
      keywords[item.first] = item.second;
    }
  }
  return options_from_python<Options>(scheme, keywords, validate);
}

/// Binds an options struct as a read-only Python value: built from keywords (its signature
/// written from the field list), one property per field, fields() (the field list), a repr of
/// every field, pickling and copies.
template <typename Options>
void def_options_class(py::class_<Options>& c, const char* name, void (*validate)(const Options&)) {
  {
    py::options signatures;
    signatures.disable_function_signatures();
    c.def(py::init([validate](const py::object& scheme, const py::kwargs& kwargs) {
            return options_from_python<Options>(scheme, kwargs, validate);
          }),
          py::arg("scheme") = "ibvs",
          ComposedDoc{std::string("__init__(self: visualservo._core.") + name +
                      ", scheme: str = 'ibvs', *, " + field_signature<Options>() +
                      ") -> None\n\nValidates the options (ValueError naming the field).\n"});
  }
  c.def_static("fields", &field_table<Options>, R"doc(The field list: one entry per keyword.

Returns
-------
list of tuple (str, object, str)
    (name, default, doc) of each keyword, in the order of the signatures.
)doc");
  const Options defaults{};
  visit_fields(defaults, [&](const FieldInfo& f, const auto&) {
    if (!f.keyword && std::string(f.name) != "scheme") return;
    const std::string field = f.name;
    c.def_property_readonly(
        f.name,
        [field](const Options& o) {
          py::object out;
          visit_fields(o, [&](const FieldInfo& g, const auto& value) {
            if (field == g.name) out = field_to_python(value);
          });
          return out;
        },
        f.doc);
  });
  c.def("__eq__", [](const Options& a, const py::object& other) -> py::object {
    if (!py::isinstance<Options>(other)) {
      return py::reinterpret_borrow<py::object>(Py_NotImplemented);
    }
    return py::bool_(fields_dict(a).equal(fields_dict(other.cast<const Options&>())));
  });
  c.attr("__hash__") = py::none();
  c.def("__repr__", [name](const Options& o) {
    std::string text = fields_repr(name, o);
    std::string scheme;
    visit_fields(o, [&](const FieldInfo& f, const auto& value) {
      if (std::string(f.name) == "scheme") scheme = py::repr(field_to_python(value));
    });
    return text.insert(std::string(name).size() + 1, "scheme=" + scheme + ", ");
  });
  c.def(py::pickle([](const Options& o) { return versioned_state(fields_dict(o)); },
                   [name, validate](const py::object& state) {
                     return options_from_dict<Options>(state_payload(state, name), name, validate);
                   }));
  def_copy(c);
}

}  // namespace visualservo::bindings
