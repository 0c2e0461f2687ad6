#pragma once
// pickle and copy of the bound value types: the state is (version, payload) with a version
// tag, so that a state written by another version of the library is refused with a clear
// ValueError instead of being read as something else; copy.copy and copy.deepcopy are the C++
// copy (every bound value type owns its data).

#include <pybind11/pybind11.h>

#include <cstring>
#include <string>
#include <type_traits>

namespace visualservo::bindings {

namespace py = pybind11;

/// The version of every pickled state; bump it when a payload changes.
inline constexpr int kPickleVersion = 1;

/// (kPickleVersion, payload).
inline py::tuple versioned_state(const py::object& payload) {
  return py::make_tuple(kPickleVersion, payload);
}

/// The payload of a state written by versioned_state; ValueError naming `type` for any other
/// state (another version, not a (version, payload) pair).
inline py::object state_payload(const py::object& state, const char* type) {
  if (!py::isinstance<py::tuple>(state) || py::len(state) != 2 ||
      !py::isinstance<py::int_>(state[py::int_(0)])) {
    throw py::value_error(std::string(type) +
                          ": cannot unpickle this state: not a visualservo state");
  }
  const int version = state[py::int_(0)].cast<int>();
  if (version != kPickleVersion) {
    throw py::value_error(std::string(type) + ": cannot unpickle a state of version " +
                          std::to_string(version) + " (this visualservo reads version " +
                          std::to_string(kPickleVersion) + ")");
  }
  return state[py::int_(1)];
}

/// The bytes of a trivially copyable value (its exact state, a generator's included).
template <class T>
py::bytes raw_bytes(const T& value) {
  static_assert(std::is_trivially_copyable_v<T>);
  return py::bytes(reinterpret_cast<const char*>(&value), sizeof(T));
}

/// The value whose raw_bytes are `payload`; ValueError naming `type` for a wrong size.
template <class T>
T from_raw_bytes(const py::object& payload, const char* type) {
  static_assert(std::is_trivially_copyable_v<T>);
  if (!py::isinstance<py::bytes>(payload)) {
    throw py::value_error(std::string(type) + ": cannot unpickle this state: no bytes payload");
  }
  const std::string bytes = payload.cast<std::string>();
  if (bytes.size() != sizeof(T)) {
    throw py::value_error(
        std::string(type) + ": cannot unpickle this state: " + std::to_string(bytes.size()) +
        " bytes, expected " + std::to_string(sizeof(T)) + " (another build of visualservo?)");
  }
  typename std::aligned_storage<sizeof(T), alignof(T)>::type storage;
  std::memcpy(&storage, bytes.data(), sizeof(T));
  return *reinterpret_cast<const T*>(&storage);
}

/// __copy__ and __deepcopy__ as the C++ copy.
template <class T, class... Options>
void def_copy(py::class_<T, Options...>& c) {
  c.def("__copy__", [](const T& self) { return T(self); });
  c.def("__deepcopy__", [](const T& self, const py::object&) { return T(self); }, py::arg("memo"));
}

}  // namespace visualservo::bindings
