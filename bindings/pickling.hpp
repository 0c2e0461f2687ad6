#pragma once
// pickle and copy of the bound value types: the state is (version, payload) with a version
// tag, so that a state written by another version of the library is refused with a clear
// ValueError instead of being read as something else; copy.copy and copy.deepcopy are the C++
// copy (every bound value type owns its data).

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>

#include <cstring>
#include <string>
#include <type_traits>

#include "visualservo/features/feature_base.hpp"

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

// The values whose state is the calls that made it (the feature families, ControlLaw,
// RobustWeights): their bound set_desired / update / compute methods keep their last successful
// call (its arguments copied) in the instance's __dict__, and a pickled state is the
// constructor's arguments and these calls, replayed on unpickling. Every such state is a
// function of them only, so the replay is exact, workspaces included.

namespace visualservo::bindings {

/// The instance a method runs on, with its Python object: as `C&` in the signature.
template <class C>
struct Self {
  py::object obj;
  C* ptr = nullptr;
};

/// Which of the replayed calls a method is: the desired value (resets the last update) or the
/// last update.
enum class CallSlot { kDesired = 0, kUpdate = 1 };

/// The key of the calls in an instance's __dict__.
inline constexpr const char* kCallsKey = "_calls";

/// The key of the calls, created once (interned, alive as long as the process).
inline PyObject* calls_key() {
  static PyObject* const key = PyUnicode_InternFromString(kCallsKey);
  return key;
}

/// The __dict__ of `self` (a type with py::dynamic_attr()).
inline py::dict instance_dict(const py::object& self) {
  PyObject* d = PyObject_GenericGetDict(self.ptr(), nullptr);
  if (!d) throw py::error_already_set();
  return py::reinterpret_steal<py::dict>(d);
}

/// Sets the calls (desired, update) of `self`.
inline void set_calls(const py::dict& d, const py::object& desired, const py::object& update) {
  if (PyDict_SetItem(d.ptr(), calls_key(), py::make_tuple(desired, update).ptr()) != 0) {
    throw py::error_already_set();
  }
}

/// The calls (desired, update) of `self`, each (name, args) or None: (None, None) before any.
inline py::tuple recorded_calls(const py::dict& d) {
  PyObject* calls = PyDict_GetItemWithError(d.ptr(), calls_key());
  if (!calls && PyErr_Occurred()) throw py::error_already_set();
  if (calls && PyTuple_Check(calls) && PyTuple_GET_SIZE(calls) == 2) {
    return py::reinterpret_borrow<py::tuple>(calls);
  }
  return py::make_tuple(py::none(), py::none());
}
inline py::tuple recorded_calls(const py::object& self) {
  return recorded_calls(instance_dict(self));
}

/// Keeps the call `name(*args)` in `slot` of `self`'s calls; a desired call forgets the update.
inline void record_call(const py::object& self, const py::str& name, CallSlot slot,
                        const py::tuple& args) {
  const py::dict d = instance_dict(self);
  const py::object call = py::make_tuple(name, args);
  if (slot == CallSlot::kDesired) {
    set_calls(d, call, py::none());
  } else {
    set_calls(d, recorded_calls(d)[0], call);
  }
}

/// Forgets the calls a failed call undid: a feature family without a desired value forgets both,
/// one without a value its update; other values keep theirs (their calls check before changing).
template <class C>
void forget_failed_call(const py::object& self, const C& obj) {
  if constexpr (std::is_base_of_v<FeatureBase, C>) {
    const py::dict d = instance_dict(self);
    if (!obj.has_desired()) {
      set_calls(d, py::none(), py::none());
    } else if (!obj.has_value()) {
      set_calls(d, recorded_calls(d)[0], py::none());
    }
  }
}

/// An argument as kept: a copy (Eigen arguments as owned arrays).
template <class A>
py::object kept_argument(const A& a) {
  using D = std::decay_t<A>;
  if constexpr (std::is_base_of_v<Eigen::EigenBase<D>, D>) {
    return py::cast(typename D::PlainObject(a));
  } else {
    return py::cast(a);
  }
}

/// The bound method `method` of `C` (or of a base of C) that keeps its last successful call in
/// `slot` under `name`: the same signature and result.
template <class C, class B, class R, class... A>
auto recorded(R (B::*method)(A...), const char* name, CallSlot slot) {
  static_assert(std::is_base_of_v<B, C>);
  return [method, name = py::str(name), slot](Self<C> self, A... a) -> R {
    C& obj = *self.ptr;
    try {
      if constexpr (std::is_void_v<R>) {
        (obj.*method)(a...);
        record_call(self.obj, name, slot, py::make_tuple(kept_argument(a)...));
      } else {
        decltype(auto) result = (obj.*method)(a...);
        record_call(self.obj, name, slot, py::make_tuple(kept_argument(a)...));
        return result;
      }
    } catch (...) {
      forget_failed_call(self.obj, obj);
      throw;
    }
  };
}

}  // namespace visualservo::bindings

namespace pybind11::detail {

// Loads as `C&` does (the signature shows C) and keeps the Python object.
template <class C>
struct type_caster<visualservo::bindings::Self<C>> {
  PYBIND11_TYPE_CASTER(visualservo::bindings::Self<C>, make_caster<C>::name);
  bool load(handle src, bool convert) {
    make_caster<C> inner;
    if (!inner.load(src, convert)) return false;
    value.ptr = &cast_op<C&>(inner);
    value.obj = reinterpret_borrow<object>(src);
    return true;
  }
  static handle cast(const visualservo::bindings::Self<C>& src, return_value_policy, handle) {
    return src.obj.inc_ref();
  }
};

}  // namespace pybind11::detail
