#pragma once
// Integer arguments whose errors name the argument and its bounds.
//
// pybind11's own caster of `int`, `std::uint64_t`, ... refuses a Python integer outside the C++
// type's range, or a float, by not matching the overload: the caller gets a generic "incompatible
// function arguments" TypeError that names neither the argument nor the bound. A parameter of
// type `Integer<T, Min, Max>` instead takes any Python integer (int, numpy integer, anything with
// `__index__`; not a bool) and raises
//   ValueError "width: must be <= 32768, got 2147483648"  outside [Min, Max],
//   TypeError  "width: must be an integer, got float"     for a value of another type.
// Bind with `named_errors` so that the argument's name is known (casters.hpp). Read the value
// with `.value` (or the implicit conversion to T).

#include <pybind11/pybind11.h>

#include <limits>
#include <string>
#include <type_traits>

#include "casters.hpp"

namespace visualservo::bindings {

template <typename T, auto Min = std::numeric_limits<T>::min(),
          auto Max = std::numeric_limits<T>::max()>
struct Integer {
  static_assert(std::is_integral_v<T>, "Integer holds an integral type");
  T value{};
  operator T() const { return value; }
};

}  // namespace visualservo::bindings

namespace pybind11::detail {

template <typename T, auto Min, auto Max>
struct type_caster<visualservo::bindings::Integer<T, Min, Max>> {
  using Value = visualservo::bindings::Integer<T, Min, Max>;
  PYBIND11_TYPE_CASTER(Value, io_name("typing.SupportsIndex", "int"));

  bool load(handle src, bool /*convert*/) {
    if (!src) return false;
    const auto name = [&] { return visualservo::bindings::ArgumentNames::claim(src); };
    const auto type_name = [&] { return std::string(Py_TYPE(src.ptr())->tp_name); };
    if (PyBool_Check(src.ptr()) || !PyIndex_Check(src.ptr())) {
      throw type_error(name() + ": must be an integer, got " + type_name());
    }
    auto index = reinterpret_steal<object>(PyNumber_Index(src.ptr()));
    if (!index) {
      PyErr_Clear();  // numpy.bool_ has __index__ but refuses it
      throw type_error(name() + ": must be an integer, got " + type_name());
    }
    const int_ low(Min), high(Max);
    if (index < low) {
      throw value_error(name() + ": must be >= " + std::string(str(low)) + ", got " +
                        std::string(str(index)));
    }
    if (index > high) {
      throw value_error(name() + ": must be <= " + std::string(str(high)) + ", got " +
                        std::string(str(index)));
    }
    value.value = index.cast<T>();
    return true;
  }

  static handle cast(const Value& src, return_value_policy /*policy*/, handle /*parent*/) {
    return int_(src.value).release();
  }
};

}  // namespace pybind11::detail
