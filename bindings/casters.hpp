#pragma once
// pybind11 type casters of the domain types that cross the Python boundary, float64 in and out:
//
//   Pose (Eigen::Isometry3d)        (4, 4), or any object whose `.A` is a (4, 4) array (the
//                                   convention of spatialmath's SE3; no dependency on it); the
//                                   rotation block is validated (pose_from_matrix)
//   Eigen::Matrix3d                 (3, 3) (rotations, K), or an object with a (3, 3) `.A`
//   Eigen::Vector3d                 (3,)
//   Twist / Vector6d / JointVector  (6,)
//   Matrix6d                        (6, 6)
//   Points3, Eigen::Ref<const Points3>                (n, 3)
//   Points2, Eigen::Ref<const Points2>                (n, 2)
//   InteractionMatrix, Eigen::Ref<const ...>          (m, 6)
//   Eigen::VectorXd, Eigen::Ref<const Eigen::VectorXd> (n,)
//
// Any real numeric input numpy accepts (lists, tuples, int/bool/float arrays) converts; complex,
// string and object arrays are refused with TypeError, wrong shapes with ValueError. Every
// message starts with the argument's name as the caller's signature spells it, which the caster
// learns from the `named_errors` attribute on the binding (see bindings/README.md): bind with
// `m.def("f", &f, py::arg("a"), named_errors, doc)` and write each name once.
//
// How the name is found: pybind11 (>= 3.1) runs an attribute's precall hook before it loads the
// arguments; `named_errors`' hook records, for the current thread, the argument objects of the
// call and their names (pointers into the function record, which lives as long as the module);
// a caster looks up the object it converts there. The record is scratch space for error
// messages only (it never changes a result) and is cleared after the call.

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "visualservo/core/enum_names.hpp"
#include "visualservo/core/types.hpp"
#include "visualservo/features/feature_base.hpp"
#include "visualservo/geometry/pose.hpp"

static_assert(PYBIND11_VERSION_HEX >= 0x03010000,
              "visualservo's casters need pybind11 >= 3.1 (precall hooks run before the "
              "arguments are loaded)");

namespace visualservo::bindings {

namespace py = pybind11;

/// The argument objects and names of the bound call whose arguments are being converted.
class ArgumentNames {
  struct State {
    std::vector<std::pair<PyObject*, const char*>> entries;
    std::size_t cursor = 0;
  };
  static State& state() {
    thread_local State s;
    return s;
  }

 public:
  /// Records the arguments of `call` (the precall hook of `named_errors`).
  static void record(const py::detail::function_call& call) {
    State& s = state();
    s.entries.clear();
    s.cursor = 0;
    const auto& names = call.func.args;
    for (std::size_t i = 0; i < call.args.size(); ++i) {
      s.entries.emplace_back(call.args[i].ptr(), i < names.size() ? names[i].name : nullptr);
    }
  }
  /// Records `names.size()` argument objects and their names (bindings/fast_function.hpp).
  static void record(PyObject* const* objects, const std::vector<std::string>& names) {
    State& s = state();
    s.entries.clear();
    s.cursor = 0;
    for (std::size_t i = 0; i < names.size(); ++i)
      s.entries.emplace_back(objects[i], names[i].c_str());
  }
  static void clear() {
    state().entries.clear();
    state().cursor = 0;
  }
  /// The name of the argument `src` of the current call ("argument" if it was not recorded);
  /// arguments are claimed in order (from the last one claimed, then from the first), so that one
  /// object passed twice gets each of its names.
  static std::string claim(py::handle src) {
    State& s = state();
    for (std::size_t pass = 0; pass < 2; ++pass) {
      for (std::size_t i = pass == 0 ? s.cursor : 0; i < s.entries.size(); ++i) {
        if (s.entries[i].first == src.ptr()) {
          s.cursor = i + 1;
          return s.entries[i].second ? s.entries[i].second : "argument " + std::to_string(i);
        }
      }
    }
    return "argument";
  }

  /// Keeps the current record across Python code run while converting (a `.A` property or an
  /// `__array__` method may call bound functions, which record their own arguments).
  class Preserve {
   public:
    Preserve() : saved_(state()) {}
    ~Preserve() { state() = std::move(saved_); }
    Preserve(const Preserve&) = delete;
    Preserve& operator=(const Preserve&) = delete;

   private:
    State saved_;
  };
};

/// Attribute of a binding whose conversion errors name its arguments (see the file comment).
struct NamedErrors {};
inline constexpr NamedErrors named_errors{};

/// `src` itself if it is an aligned numpy array of native float64 (any strides), else nullptr:
/// read in place with no call into numpy (its dtype equivalence test and the descriptor of
/// float64 were ~20 ns of each converted argument).
inline const py::detail::PyArray_Proxy* float64_array(py::handle src) {
  if (!py::detail::npy_api::get().PyArray_Check_(src.ptr())) return nullptr;
  const auto* a = py::detail::array_proxy(src.ptr());
  const auto* d = py::detail::array_descriptor_proxy(a->descr);
#if PY_LITTLE_ENDIAN
  constexpr char kNative = '<';
#else
  constexpr char kNative = '>';
#endif
  const bool native = d->byteorder == '=' || d->byteorder == kNative;
  if (d->type_num != py::detail::npy_api::NPY_DOUBLE_ || !native ||
      !(a->flags & py::detail::npy_api::NPY_ARRAY_ALIGNED_)) {
    return nullptr;
  }
  return a;
}

/// float64_array(src) if it is also C-contiguous, else nullptr.
inline const py::detail::PyArray_Proxy* float64_c_array(py::handle src) {
  const auto* a = float64_array(src);
  return a != nullptr && (a->flags & py::detail::npy_api::NPY_ARRAY_C_CONTIGUOUS_) ? a : nullptr;
}

/// Element (i, j) of a float64_array (j = 0 for a vector).
inline double float64_at(const py::detail::PyArray_Proxy* a, py::ssize_t i, py::ssize_t j = 0) {
  const py::ssize_t offset = i * a->strides[0] + (a->nd > 1 ? j * a->strides[1] : 0);
  return *reinterpret_cast<const double*>(a->data + offset);
}

/// A new C-contiguous float64 array of shape `dims` (1 or 2 of them), made by numpy's
/// PyArray_NewFromDescr directly: pybind11's array constructor (shape and stride vectors,
/// a dtype object) was ~40% of the cost of a small result.
inline py::array_t<double> new_float64_array(int ndim, const Py_intptr_t* dims) {
  const auto& api = py::detail::npy_api::get();
  PyObject* descr = api.PyArray_DescrFromType_(py::detail::npy_api::NPY_DOUBLE_);
  if (descr == nullptr) throw py::error_already_set();
  PyObject* out = api.PyArray_NewFromDescr_(api.PyArray_Type_, descr, ndim, dims, nullptr, nullptr,
                                            0, nullptr);  // steals descr
  if (out == nullptr) throw py::error_already_set();
  return py::reinterpret_steal<py::array_t<double>>(out);
}

/// A new C-contiguous float64 array of `rows` rows of `Points` (Points3, Points2) and an Eigen
/// map of its buffer: a binding that writes its result there returns the array without an
/// Eigen temporary or a copy.
template <typename Points>
std::pair<py::array_t<double>, Eigen::Map<Points>> new_points_array(Eigen::Index rows) {
  constexpr Eigen::Index kCols = Points::ColsAtCompileTime;
  const Py_intptr_t dims[2] = {rows, kCols};
  py::array_t<double> out = new_float64_array(2, dims);
  double* data = reinterpret_cast<double*>(py::detail::array_proxy(out.ptr())->data);
  return {std::move(out), Eigen::Map<Points>(data, rows, kCols)};
}

/// Real numbers of `src` as a C-contiguous float64 array. TypeError naming `name` for complex,
/// string or object data; ValueError for ragged sequences.
inline py::array_t<double, py::array::c_style> real_array(py::handle src, const std::string& name) {
  // The common case, a C-contiguous float64 array, is borrowed as it is: numpy's general
  // conversion (PyArray_FromAny: dtype discovery, casting checks) was 0.3 of the 1.4 us of a
  // 4-point Posit.estimate call from Python.
  if (float64_c_array(src) != nullptr || py::array_t<double, py::array::c_style>::check_(src)) {
    return py::reinterpret_borrow<py::array_t<double, py::array::c_style>>(src);
  }
  py::array a;
  if (py::isinstance<py::array>(src)) {
    a = py::reinterpret_borrow<py::array>(src);
  } else {
    ArgumentNames::Preserve keep;
    try {
      a = py::module_::import("numpy").attr("asarray")(src);
    } catch (py::error_already_set& e) {
      if (e.matches(PyExc_ValueError)) {
        throw py::value_error(name + ": not a rectangular array of numbers (" +
                              std::string(py::str(e.value())) + ")");
      }
      throw py::type_error(name + ": must be an array of real numbers, got " +
                           std::string(py::str(py::type::handle_of(src).attr("__name__"))));
    }
  }
  const char kind = a.dtype().kind();
  if (kind == 'c') {
    throw py::type_error(name + ": complex values are not accepted (dtype " +
                         std::string(py::str(a.dtype())) + "); pass the real part explicitly");
  }
  if (kind != 'f' && kind != 'i' && kind != 'u' && kind != 'b') {
    throw py::type_error(name + ": must be an array of real numbers, got " +
                         (py::isinstance<py::array>(src)
                              ? "an array of dtype " + std::string(py::str(a.dtype()))
                              : std::string(py::str(py::type::handle_of(src).attr("__name__")))));
  }
  return py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
}

inline std::string shape_text(const py::array& a) {
  std::string out = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) {
    out += (i ? ", " : "") + std::to_string(a.shape(i));
  }
  return out + (a.ndim() == 1 ? ",)" : ")");
}

/// The shape (Rows, Cols) of an Eigen type as numpy spells it: (r, c), (n, c) or (n,) for
/// vectors (Cols == 1).
template <int Rows, int Cols>
std::string shape_spec() {
  const std::string r = Rows == Eigen::Dynamic ? "n" : std::to_string(Rows);
  if (Cols == 1) return "(" + r + ",)";
  return "(" + r + ", " + (Cols == Eigen::Dynamic ? "m" : std::to_string(Cols)) + ")";
}

/// `src` as a float64 array of the shape of Rows x Cols (a vector (n,) if Cols == 1); ValueError
/// naming `name` otherwise.
template <int Rows, int Cols>
py::array_t<double, py::array::c_style> shaped_array(py::handle src, const std::string& name) {
  auto a = real_array(src, name);
  const bool ok = Cols == 1 ? (a.ndim() == 1 && (Rows == Eigen::Dynamic || a.shape(0) == Rows))
                            : (a.ndim() == 2 && (Rows == Eigen::Dynamic || a.shape(0) == Rows) &&
                               (Cols == Eigen::Dynamic || a.shape(1) == Cols));
  if (!ok) {
    throw py::value_error(name + ": expected shape " + shape_spec<Rows, Cols>() + ", got " +
                          shape_text(a));
  }
  return a;
}

/// `src`, or its `.A` if it is not an array but has one (spatialmath's SE3, SO3).
inline py::object array_or_A(py::handle src) {
  if (!py::isinstance<py::array>(src) && py::hasattr(src, "A")) {
    ArgumentNames::Preserve keep;
    return src.attr("A");
  }
  return py::reinterpret_borrow<py::object>(src);
}

/// Conversion of a plain Eigen matrix type `Plain` (float64, any storage order).
template <typename Plain, bool AcceptsA = false>
struct EigenArray {
  static constexpr int kRows = Plain::RowsAtCompileTime;
  static constexpr int kCols = Plain::ColsAtCompileTime;
  /// A read-only row-major view of numpy data (a column vector for Cols == 1).
  using RowMap = Eigen::Map<
      const Eigen::Matrix<double, kRows, kCols, kCols == 1 ? Eigen::ColMajor : Eigen::RowMajor>>;

  /// `src` as a checked array (see shaped_array), kept alive by the returned object.
  static py::array_t<double, py::array::c_style> array(py::handle src, const std::string& name) {
    if constexpr (AcceptsA) {
      return shaped_array<kRows, kCols>(array_or_A(src), name);
    } else {
      return shaped_array<kRows, kCols>(src, name);
    }
  }
  static RowMap map(const py::array_t<double, py::array::c_style>& a) {
    return RowMap(a.data(), a.shape(0), kCols == 1 ? 1 : a.shape(1));
  }
  static Plain from_python(py::handle src, const std::string& name) {
    return Plain(map(array(src, name)));
  }
  template <typename Derived>
  static py::array_t<double> to_python(const Eigen::MatrixBase<Derived>& m) {
    if constexpr (kCols == 1) {
      const Py_intptr_t dims[1] = {m.size()};
      py::array_t<double> out = new_float64_array(1, dims);
      Eigen::Map<Eigen::VectorXd>(out.mutable_data(), m.size()) = m;
      return out;
    } else {
      const Py_intptr_t dims[2] = {m.rows(), m.cols()};
      py::array_t<double> out = new_float64_array(2, dims);
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          out.mutable_data(), m.rows(), m.cols()) = m;
      return out;
    }
  }
};

/// A pose from `src` ((4, 4) or `.A`), validated, named `name` in errors.
inline Pose pose_from_python(py::handle src, const std::string& name) {
  return pose_from_matrix(EigenArray<Eigen::Matrix4d, true>::from_python(src, name), name);
}
inline py::array_t<double> pose_to_python(const Pose& T) {
  return EigenArray<Eigen::Matrix4d>::to_python(T.matrix());
}

/// Value caster of a plain Eigen type: converts on load, copies into a new array on cast.
template <typename Plain, bool AcceptsA = false>
struct PlainCaster {
  PYBIND11_TYPE_CASTER(Plain, py::detail::io_name("numpy.typing.ArrayLike",
                                                  "numpy.typing.NDArray[numpy.float64]"));
  bool load(py::handle src, bool /*convert*/) {
    value = EigenArray<Plain, AcceptsA>::from_python(src, ArgumentNames::claim(src));
    return true;
  }
  static py::handle cast(const Plain& src, py::return_value_policy, py::handle) {
    return EigenArray<Plain>::to_python(src).release();
  }
};

/// Caster of Eigen::Ref<const Plain>: a view of the numpy data when the layouts agree (row-major
/// points, vectors), else Eigen's own copy; the array is kept alive for the call.
template <typename Plain>
struct RefCaster {
  using Ref = Eigen::Ref<const Plain>;
  static constexpr auto name =
      py::detail::io_name("numpy.typing.ArrayLike", "numpy.typing.NDArray[numpy.float64]");
  bool load(py::handle src, bool /*convert*/) {
    array_ = EigenArray<Plain>::array(src, ArgumentNames::claim(src));
    ref_.emplace(EigenArray<Plain>::map(array_));
    return true;
  }
  static py::handle cast(const Ref& src, py::return_value_policy, py::handle) {
    return EigenArray<Plain>::to_python(src).release();
  }
  operator Ref*() { return &*ref_; }
  operator Ref&() { return *ref_; }
  template <typename T>
  using cast_op_type = py::detail::cast_op_type<T>;

 private:
  py::array_t<double, py::array::c_style> array_;
  std::optional<Ref> ref_;
};

/// A property setter `f` (member function or callable) whose conversion errors name `name`;
/// use as ``.def_property("q", &Robot::q, setter(&Robot::set_q, "q"))``.
template <typename F>
py::cpp_function setter(F&& f, const char* name) {
  return py::cpp_function(std::forward<F>(f), py::is_setter(), py::arg("self"), py::arg(name),
                          named_errors);
}

/// Calls `f`; a std::invalid_argument it throws about a C++ argument (the first of a pair of
/// `names`) is rethrown about the Python argument (the second), the name the caller wrote, where
/// the two must differ (C++ `lambda`, Python `lambda_`).
template <typename F>
auto renaming(std::initializer_list<std::pair<const char*, const char*>> names, F&& f) {
  try {
    return f();
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    for (const auto& [cpp_name, python_name] : names) {
      const std::string prefix = std::string(cpp_name) + ":";
      if (what.rfind(prefix, 0) == 0) {
        throw std::invalid_argument(python_name + what.substr(prefix.size() - 1));
      }
    }
    throw;
  }
}

}  // namespace visualservo::bindings

namespace pybind11::detail {

template <>
struct process_attribute<visualservo::bindings::NamedErrors>
    : process_attribute_default<visualservo::bindings::NamedErrors> {
  static void precall(function_call& call) { visualservo::bindings::ArgumentNames::record(call); }
  static void postcall(function_call&, handle) { visualservo::bindings::ArgumentNames::clear(); }
};

template <>
struct type_caster<visualservo::Pose> {
  PYBIND11_TYPE_CASTER(visualservo::Pose,
                       io_name("numpy.typing.ArrayLike", "numpy.typing.NDArray[numpy.float64]"));
  bool load(handle src, bool /*convert*/) {
    value = visualservo::bindings::pose_from_python(
        src, visualservo::bindings::ArgumentNames::claim(src));
    return true;
  }
  static handle cast(const visualservo::Pose& src, return_value_policy, handle) {
    return visualservo::bindings::pose_to_python(src).release();
  }
};

#define VISUALSERVO_PLAIN_CASTER(TYPE, ACCEPTS_A) \
  template <>                                     \
  struct type_caster<TYPE> : visualservo::bindings::PlainCaster<TYPE, ACCEPTS_A> {}
#define VISUALSERVO_REF_CASTER(TYPE) \
  template <>                        \
  struct type_caster<Eigen::Ref<const TYPE>> : visualservo::bindings::RefCaster<TYPE> {}

VISUALSERVO_PLAIN_CASTER(Eigen::Vector3d, false);
VISUALSERVO_PLAIN_CASTER(Eigen::Matrix3d, true);
VISUALSERVO_PLAIN_CASTER(visualservo::Vector6d, false);
VISUALSERVO_PLAIN_CASTER(visualservo::Matrix6d, false);
VISUALSERVO_PLAIN_CASTER(Eigen::VectorXd, false);
VISUALSERVO_PLAIN_CASTER(visualservo::Points3, false);
VISUALSERVO_PLAIN_CASTER(visualservo::Points2, false);
VISUALSERVO_PLAIN_CASTER(visualservo::InteractionMatrix, false);
VISUALSERVO_REF_CASTER(visualservo::Points3);
VISUALSERVO_REF_CASTER(visualservo::Points2);
VISUALSERVO_REF_CASTER(visualservo::InteractionMatrix);
VISUALSERVO_REF_CASTER(Eigen::VectorXd);

/// Enumerations with a name table (visualservo/core/enum_names.hpp) cross as their names: str in
/// (TypeError for another type, ValueError naming the argument for an unknown name), str out.
template <typename E, typename = void>
struct has_enum_names : std::false_type {};
template <typename E>
struct has_enum_names<E, void_t<decltype(visualservo::EnumNames<E>::table)>> : std::true_type {};

// Not pybind11's own enum caster (py::enum_, py::native_enum) for these.
template <typename E>
struct type_caster_enum_type_enabled<E, enable_if_t<has_enum_names<E>::value>> : std::false_type {};

template <typename E>
struct type_caster<E, enable_if_t<std::is_enum<E>::value && has_enum_names<E>::value>> {
  PYBIND11_TYPE_CASTER(E, const_name("str"));
  bool load(handle src, bool /*convert*/) {
    const std::string name = visualservo::bindings::ArgumentNames::claim(src);
    if (!isinstance<str>(src)) {
      throw type_error(name + ": must be a str, got " +
                       std::string(pybind11::str(type::handle_of(src).attr("__name__"))));
    }
    value = visualservo::enum_from_name<E>(src.cast<std::string>(), name);
    return true;
  }
  static handle cast(E src, return_value_policy, handle) {
    return pybind11::str(visualservo::enum_name(src)).release();
  }
};

#undef VISUALSERVO_PLAIN_CASTER
#undef VISUALSERVO_REF_CASTER

}  // namespace pybind11::detail
