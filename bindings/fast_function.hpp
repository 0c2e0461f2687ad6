#pragma once
// Small functions of the per-iteration path of a Python loop (exp_twist, compose, inverse,
// transform_points, Camera.project) without pybind11's dispatcher: bind them with
// m.def as usual (py::arg names, named_errors, docstring), then
//
//   fast_function(m, "compose", &compose);                        // a module function
//   fast_method(m.attr("Camera"), "project", &project_to_python);  // a method
//
// replaces the bound object by a METH_FASTCALL function that reads the arguments by position or
// by the same names, converts them with the same casters (casters.hpp: the same conversions and
// the same errors naming each argument), calls the C++ function and converts its result the same
// way. The function may instead be the binding's own form with the same parameters, returning
// the numpy array it wrote the result into (transform_points, Camera.project: no Eigen
// temporary, no copy). The docstring (pybind11's signature line first, so the stubs do not change)
// is the bound one. What it saves per call: pybind11's function_call record (argument and
// conversion-flag vectors), its loader life support and overload bookkeeping, ~850 of the ~2,750
// instructions of a compose call (callgrind).

#include <Python.h>

#include <cstddef>
#include <memory>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "casters.hpp"

namespace visualservo::bindings {

/// Runs `body()` (which returns a new reference) for a CPython entry point: a Python error
/// already set, or any C++ exception translated by pybind11's registered translators, becomes
/// the pending Python exception and nullptr, as CPython expects.
template <typename Body>
PyObject* python_entry(Body&& body) noexcept {
  try {
    return body();
  } catch (py::error_already_set& e) {
    e.restore();
    return nullptr;
  } catch (...) {
    py::detail::try_translate_exceptions();
    return nullptr;
  }
}

namespace fast_detail {

/// What a fast function keeps: its CPython definition and docstring, its parameter names (self
/// first for a method), and the call.
struct Record {
  virtual ~Record() = default;
  /// Calls the function on its arguments, in the order of the parameters.
  virtual PyObject* call(PyObject* const* ordered) = 0;
  PyMethodDef def{};
  std::string name, doc;
  std::vector<std::string> parameters;
};

template <typename Arg>
using Caster = py::detail::make_caster<Arg>;

/// TypeError of an argument no caster accepts (pybind11's casters of numbers, classes), naming
/// the function and the argument.
[[noreturn]] inline void incompatible(const std::string& function, const std::string& parameter,
                                      PyObject* value) {
  throw py::type_error(function + "(): incompatible function arguments: " + parameter +
                       " cannot be a " +
                       std::string(py::str(py::type::handle_of(value).attr("__name__"))));
}

template <typename Result, typename Call, typename... Args, std::size_t... I>
PyObject* convert_and_call(const Call& f, const Record& r, PyObject* const* ordered,
                           std::index_sequence<I...>) {
  std::tuple<Caster<Args>...> casters;
  (void)((std::get<I>(casters).load(ordered[I], true) ||
          (incompatible(r.name, r.parameters[I], ordered[I]), false)) &&
         ...);
  Result result = f(py::detail::cast_op<Args>(std::get<I>(casters))...);
  return Caster<Result>::cast(std::move(result), py::return_value_policy::move, py::handle()).ptr();
}

/// A free function or a member function (self first) with its C++ pointer.
template <typename Result, typename Call, typename... Args>
struct Typed final : Record {
  explicit Typed(Call f) : f_(std::move(f)) {}
  PyObject* call(PyObject* const* ordered) override {
    return convert_and_call<Result, Call, Args...>(f_, *this, ordered,
                                                   std::index_sequence_for<Args...>{});
  }
  Call f_;
};

/// The METH_FASTCALL | METH_KEYWORDS entry: `capsule` holds the Record.
inline PyObject* dispatch(PyObject* capsule, PyObject* const* args, Py_ssize_t nargs,
                          PyObject* kwnames) {
  Record& r = *static_cast<Record*>(PyCapsule_GetPointer(capsule, nullptr));
  const std::size_t n = r.parameters.size();
  return python_entry([&]() -> PyObject* {
    // Arguments in the order of the parameters (small functions: a few of them).
    PyObject* ordered[8] = {};
    if (static_cast<std::size_t>(nargs) > n) {
      throw py::type_error(r.name + "() takes " + std::to_string(n) + " arguments (" +
                           std::to_string(nargs) + " given)");
    }
    for (Py_ssize_t i = 0; i < nargs; ++i) ordered[i] = args[i];
    const Py_ssize_t nkw = kwnames == nullptr ? 0 : PyTuple_GET_SIZE(kwnames);
    for (Py_ssize_t k = 0; k < nkw; ++k) {
      PyObject* key = PyTuple_GET_ITEM(kwnames, k);
      std::size_t i = 0;
      while (i < n && PyUnicode_CompareWithASCIIString(key, r.parameters[i].c_str()) != 0) ++i;
      if (i == n) {
        throw py::type_error(r.name + "() got an unexpected keyword argument '" +
                             std::string(py::str(key)) + "'");
      }
      if (ordered[i] != nullptr) {
        throw py::type_error(r.name + "() got multiple values for argument '" + r.parameters[i] +
                             "'");
      }
      ordered[i] = args[nargs + k];
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (ordered[i] == nullptr) {
        throw py::type_error(r.name + "() missing required argument '" + r.parameters[i] + "'");
      }
    }
    // The casters name a failing argument from this record (ArgumentNames, casters.hpp).
    struct Names {
      Names(PyObject* const* objects, const Record& r) {
        ArgumentNames::record(objects, r.parameters);
      }
      ~Names() { ArgumentNames::clear(); }
    } names(ordered, r);
    return r.call(ordered);
  });
}

inline void destroy(PyObject* capsule) {
  delete static_cast<Record*>(PyCapsule_GetPointer(capsule, nullptr));
}

/// The function object of `record`, whose docstring is that of `bound` (pybind11's).
inline py::object make(std::unique_ptr<Record> record, const py::handle& bound,
                       std::vector<std::string> parameters, const py::handle& module_name,
                       const char* name = nullptr) {
  record->name = name != nullptr ? std::string(name) : std::string(py::str(bound.attr("__name__")));
  record->doc = py::str(bound.attr("__doc__"));
  record->parameters = std::move(parameters);
  if (record->parameters.size() > 8) throw std::logic_error("fast_function: too many parameters");
  record->def.ml_name = record->name.c_str();
  record->def.ml_meth = reinterpret_cast<PyCFunction>(reinterpret_cast<void (*)()>(&dispatch));
  record->def.ml_flags = METH_FASTCALL | METH_KEYWORDS;
  record->def.ml_doc = record->doc.c_str();
  PyMethodDef* def = &record->def;
  auto capsule = py::reinterpret_steal<py::object>(
      PyCapsule_New(record.get(), nullptr, &fast_detail::destroy));
  if (!capsule) throw py::error_already_set();
  record.release();  // owned by the capsule
  auto function =
      py::reinterpret_steal<py::object>(PyCFunction_NewEx(def, capsule.ptr(), module_name.ptr()));
  if (!function) throw py::error_already_set();
  return function;
}

/// The parameter names of a pybind11 function (its record's py::arg names; "self" first for a
/// method).
inline std::vector<std::string> parameter_names(const py::handle& bound) {
  py::handle function = bound;
  if (PyInstanceMethod_Check(bound.ptr())) function = PyInstanceMethod_GET_FUNCTION(bound.ptr());
  if (PyMethod_Check(bound.ptr())) function = PyMethod_GET_FUNCTION(bound.ptr());
  if (!PyCFunction_Check(function.ptr())) throw std::logic_error("fast_function: not bound");
  auto* record =
      py::detail::function_record_ptr_from_PyObject(PyCFunction_GET_SELF(function.ptr()));
  if (record == nullptr || record->next != nullptr) {
    throw std::logic_error("fast_function: not a pybind11 function with one overload");
  }
  std::vector<std::string> names;
  for (const auto& a : record->args) names.emplace_back(a.name ? a.name : "");
  return names;
}

}  // namespace fast_detail

/// Rebinds the module function `name` (bound by m.def with py::arg names) as a fast function
/// calling `f` (see the file comment): the bound C++ function itself, or the binding's own form
/// of it with the same parameters (one that writes its result straight into the numpy array it
/// returns, say; the docstring and parameter names stay those of the bound function).
template <typename Result, typename... Args>
void fast_function(py::module_& m, const char* name, Result (*f)(Args...)) {
  const py::object bound = m.attr(name);
  auto record = std::make_unique<fast_detail::Typed<Result, Result (*)(Args...), Args...>>(f);
  std::vector<std::string> names = fast_detail::parameter_names(bound);
  if (names.size() != sizeof...(Args)) throw std::logic_error("fast_function: parameters");
  m.attr(name) = fast_detail::make(std::move(record), bound, std::move(names), m.attr("__name__"));
}

namespace fast_detail {

/// Rebinds the method `name` of `cls` as the fast method of `record`, calling a function of
/// (self, args...) with `arguments` arguments after self.
inline void rebind_method(const py::object& cls, const char* name, std::unique_ptr<Record> record,
                          std::size_t arguments) {
  const py::object bound = cls.attr(name);
  std::vector<std::string> names = parameter_names(cls.attr("__dict__")[name]);
  if (names.size() != arguments + 1) throw std::logic_error("fast_method: parameters");
  const py::object function =
      make(std::move(record), bound, std::move(names), cls.attr("__module__"));
  cls.attr(name) = py::reinterpret_steal<py::object>(PyInstanceMethod_New(function.ptr()));
}

}  // namespace fast_detail

/// Rebinds the method `name` of `cls` (bound by .def with py::arg names) as a fast method
/// calling `f` on self (see the file comment).
template <typename Class, typename Result, typename... Args>
void fast_method(const py::object& cls, const char* name, Result (Class::*f)(Args...) const) {
  auto call = [f](const Class& self, Args... args) -> Result {
    return (self.*f)(std::forward<Args>(args)...);
  };
  fast_detail::rebind_method(
      cls, name,
      std::make_unique<fast_detail::Typed<Result, decltype(call), const Class&, Args...>>(
          std::move(call)),
      sizeof...(Args));
}

/// The same with the binding's own form `f(self, args...)` of the method (one that writes its
/// result straight into the numpy array it returns, say); the docstring and parameter names
/// stay those of the bound method.
template <typename Class, typename Result, typename... Args>
void fast_method(const py::object& cls, const char* name, Result (*f)(const Class&, Args...)) {
  fast_detail::rebind_method(
      cls, name,
      std::make_unique<
          fast_detail::Typed<Result, Result (*)(const Class&, Args...), const Class&, Args...>>(f),
      sizeof...(Args));
}

/// Rebinds the read-only property `name` of `cls` (def_readonly of `member`) with a fast getter:
/// same docstrings, same conversion of the value (a new array for an array member).
template <typename Class, typename Member>
void fast_readonly(const py::object& cls, const char* name, Member Class::*member) {
  const py::object property = cls.attr("__dict__")[name];
  const py::object fget = property.attr("fget");
  auto get = [member](const Class& self) -> const Member& { return self.*member; };
  auto record =
      std::make_unique<fast_detail::Typed<const Member&, decltype(get), const Class&>>(get);
  if (!fast_detail::parameter_names(fget).empty()) {
    throw std::logic_error("fast_readonly: not a pybind11 getter");  // its record names no self
  }
  std::vector<std::string> names = {"self"};
  const py::object function =
      fast_detail::make(std::move(record), fget, std::move(names), cls.attr("__module__"), name);
  cls.attr(name) =
      py::module_::import("builtins")
          .attr("property")(function, py::none(), py::none(), property.attr("__doc__"));
}

}  // namespace visualservo::bindings
