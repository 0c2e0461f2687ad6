// Python bindings of cpp/include/visualservo/servo/*.hpp: Servo (one servo task for a real or
// simulated loop) and ServoOutput.

#include <pybind11/stl.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <sstream>

#include "bind_areas.hpp"
#include "casters.hpp"
#include "fast_function.hpp"
#include "integer_caster.hpp"
#include "option_fields.hpp"
#include "pickling.hpp"
#include "scheme_docs.hpp"
#include "task_features.hpp"
#include "visualservo/core/checks.hpp"
#include "visualservo/servo/servo.hpp"
#include "vs_doc.hpp"

namespace visualservo::bindings {
namespace {

Points2 as_points2(const py::handle& obj, const std::string& name) {
  return EigenArray<Points2>::from_python(obj, name);
}
Points3 as_points3(const py::handle& obj, const std::string& name) {
  return EigenArray<Points3>::from_python(obj, name);
}
Eigen::VectorXd as_depths(const py::handle& obj, const std::string& name) {
  return EigenArray<Eigen::VectorXd>::from_python(obj, name);
}

/// The measurement of update / set_desired_measurement: a positional `measurement` read
/// according to the scheme and the 3D source, or the keywords pixels, depths, right, points,
/// cTo.
GrayImage as_image(const py::handle& obj, const char* name) {
  return EigenArray<GrayImage>::from_python(obj, name);
}

/// Matched points' ids: a 1-D array_like of integers (k,).
Eigen::VectorXi ids_from_python(const py::handle& obj) {
  const py::array a = py::array::ensure(obj);
  if (!a || a.ndim() != 1) throw py::value_error("ids: expected a 1-D array of integers (k,)");
  if (a.size() == 0) throw py::value_error("ids: no ids (give at least the law's minimum)");
  if (!py::isinstance<py::array_t<std::int64_t>>(a) && a.dtype().kind() != 'i' &&
      a.dtype().kind() != 'u') {
    throw py::type_error("ids: must be integers, got dtype " + std::string(py::str(a.dtype())));
  }
  const auto v = py::array_t<std::int64_t, py::array::forcecast>::ensure(a);
  Eigen::VectorXi ids(v.size());
  for (Eigen::Index j = 0; j < ids.size(); ++j) {
    const std::int64_t id = v.at(j);
    if (id < 0 || id > std::numeric_limits<int>::max()) {
      throw py::value_error("ids: id " + std::to_string(id) + " is not a point's index");
    }
    ids(j) = static_cast<int>(id);
  }
  return ids;
}

Measurement measurement_from(const Servo& servo, const py::object& measurement,
                             const py::kwargs& kwargs) {
  static const std::set<std::string> known = {"pixels", "depths", "right", "points",
                                              "cTo",    "image",  "ids"};
  for (const auto& item : kwargs) {
    const std::string key = py::str(item.first);
    if (!known.count(key)) {
      fail_argument(key,
                    "unknown keyword; valid: measurement, pixels, depths, right, points, cTo, "
                    "image, ids, t");
    }
  }
  Measurement m;
  const Scheme scheme = servo.options().scheme;
  const bool estimated = servo.options().three_d == ThreeDSource::kEstimated;
  const bool rig = servo.uses_rig();
  if (!measurement.is_none()) {
    if (!kwargs.empty()) {
      fail_argument("measurement", "give the measurement positionally or by keywords, not both");
    }
    const bool pair =
        py::isinstance<py::tuple>(measurement) || py::isinstance<py::list>(measurement);
    if (scheme == Scheme::kPhotometric) {
      if (!pair || py::len(measurement) != 2)
        fail_argument("measurement", "scheme 'photometric' measures (image, cTo)");
      m.image = as_image(measurement[py::int_(0)], "image");
      m.cTo = pose_from_python(measurement[py::int_(1)], "cTo");
    } else if (estimated) {
      if (rig) {
        if (!pair || py::len(measurement) != 2)
          fail_argument("measurement", "with a stereo rig and three_d='estimated': (left, right)");
        m.pixels = as_points2(measurement[py::int_(0)], "left");
        m.right = as_points2(measurement[py::int_(1)], "right");
      } else {
        m.pixels = as_points2(measurement, "measurement");
      }
    } else if (is_pose_scheme(scheme)) {
      m.cTo = pose_from_python(measurement, "measurement");
    } else if (is_stereo(scheme)) {
      if (!pair || py::len(measurement) != 2)
        fail_argument("measurement", "scheme '" + std::string(scheme_name(scheme)) +
                                         "' measures (left, right) pixels");
      m.pixels = as_points2(measurement[py::int_(0)], "left");
      m.right = as_points2(measurement[py::int_(1)], "right");
    } else if (rig) {
      m.points = as_points3(measurement, "measurement");
    } else {
      if (!pair || py::len(measurement) != 2)
        fail_argument("measurement", "scheme '" + std::string(scheme_name(scheme)) +
                                         "' measures (pixels, depths)");
      if (PyTuple_CheckExact(measurement.ptr())) {  // no index objects
        m.pixels = as_points2(PyTuple_GET_ITEM(measurement.ptr(), 0), "pixels");
        m.depths = as_depths(PyTuple_GET_ITEM(measurement.ptr(), 1), "depths");
      } else {
        m.pixels = as_points2(measurement[py::int_(0)], "pixels");
        m.depths = as_depths(measurement[py::int_(1)], "depths");
      }
    }
    return m;
  }
  if (kwargs.empty()) fail_argument("measurement", "no measurement given");
  if (kwargs.contains("pixels")) m.pixels = as_points2(kwargs["pixels"], "pixels");
  if (kwargs.contains("right")) m.right = as_points2(kwargs["right"], "right");
  if (kwargs.contains("depths")) m.depths = as_depths(kwargs["depths"], "depths");
  if (kwargs.contains("points")) m.points = as_points3(kwargs["points"], "points");
  if (kwargs.contains("cTo")) m.cTo = pose_from_python(kwargs["cTo"], "cTo");
  if (kwargs.contains("image")) m.image = as_image(kwargs["image"], "image");
  if (kwargs.contains("ids")) m.ids = ids_from_python(kwargs["ids"]);
  if (scheme == Scheme::kPhotometric && (!kwargs.contains("image") || !kwargs.contains("cTo"))) {
    fail_argument("image", "scheme 'photometric' needs the image and the plane's pose cTo");
  }
  if (!estimated && is_pose_scheme(scheme) && !kwargs.contains("cTo")) {
    fail_argument("cTo", "scheme '" + std::string(scheme_name(scheme)) + "' needs the pose cTo");
  }
  if (!estimated && !is_pose_scheme(scheme) && !is_stereo(scheme) && !rig &&
      scheme != Scheme::kPhotometric && !servo.stacked()) {
    if (!kwargs.contains("depths") && m.ids.size() == 0) {
      fail_argument("depths", "this scheme needs depths");
    }
  }
  return m;
}

double time_from(py::handle t) {
  if (!t || t.is_none()) return std::numeric_limits<double>::quiet_NaN();
  if (PyFloat_CheckExact(t.ptr())) {  // the common case, without attribute look-ups
    const double value = PyFloat_AS_DOUBLE(t.ptr());
    require_finite(value, "t");
    return value;
  }
  if (py::isinstance<py::str>(t) || !py::hasattr(t, "__float__")) {
    throw py::type_error("t: must be a number of seconds or None");
  }
  double value = 0.0;
  try {
    value = py::cast<double>(t);
  } catch (const py::cast_error&) {
    throw py::type_error("t: must be a number of seconds or None");
  } catch (const py::error_already_set&) {
    throw py::type_error("t: must be a number of seconds or None");
  }
  require_finite(value, "t");
  return value;
}

/// The Python Servo: the C++ task with what the binding keeps per task for Servo.update
/// (the boundary was most of the cost of a Python loop's iteration: benchmarks/README.md).
/// - `input`: the measurement of the common call, update((pixels, depths)[, t]) or
///   update(pixels[, t]) with float64 arrays (any strides: `points[:, 2]` is a view), copied
///   into buffers sized at the first update (no allocation per update, no keyword parsing);
/// - two recycled ServoOutput objects: update returns a snapshot of the output in a pooled
///   object that nothing else refers to (no reference, no weak reference), else in a new one, so
///   an output the caller keeps is never changed by a later update (the README's
///   `out = servo.update(...)` keeps the previous one during the call: two suffice).
class BoundServo : public Servo {
 public:
  BoundServo(const ServoModel& model, const ServoOptions& options) : Servo(model, options) {
    init_reads();
  }
  BoundServo(const ServoModel& model, const ServoOptions& options, FeatureStack stack)
      : Servo(model, options, std::move(stack)) {
    init_reads();
  }
  void init_reads() {
    const ServoOptions& options = this->options();
    const Scheme scheme = options.scheme;
    const bool estimated = options.three_d == ThreeDSource::kEstimated;
    if (scheme == Scheme::kPhotometric || uses_rig()) {
      reads_ = Reads::kOther;
    } else if (estimated) {
      reads_ = Reads::kPixels;
    } else if (!is_pose_scheme(scheme) && !is_stereo(scheme)) {
      reads_ = Reads::kPixelsDepths;
    }
  }

  /// Fills `input` from a measurement given positionally in its common form (see the class
  /// comment); false (nothing read) for any other form, left to measurement_from.
  bool read_common(PyObject* measurement) {
    if (reads_ == Reads::kPixelsDepths) {
      if (!PyTuple_CheckExact(measurement) || PyTuple_GET_SIZE(measurement) != 2) return false;
      const auto* pixels = float64_array(PyTuple_GET_ITEM(measurement, 0));
      const auto* depths = float64_array(PyTuple_GET_ITEM(measurement, 1));
      if (!is_pixels(pixels) || depths == nullptr || depths->nd != 1 ||
          depths->dimensions[0] != pixels->dimensions[0]) {
        return false;
      }
      copy_pixels(pixels);
      input_.depths.resize(depths->dimensions[0]);
      for (Eigen::Index i = 0; i < input_.depths.size(); ++i) {
        input_.depths[i] = float64_at(depths, i);
      }
      return true;
    }
    if (reads_ == Reads::kPixels) {
      const auto* pixels = float64_array(measurement);
      if (!is_pixels(pixels)) return false;
      copy_pixels(pixels);
      return true;
    }
    return false;
  }
  const Measurement& input() const { return input_; }
  /// The members of a stack as given, (item, select, desired) tuples (None: a named scheme):
  /// what a pickled servo rebuilds its task from.
  py::object& members() { return members_; }

  /// The last output as a Python object (see the class comment).
  py::object output_object() {
    for (Pooled& p : pool_) {
      if (p.object && Py_REFCNT(p.object.ptr()) == 1 &&
          reinterpret_cast<py::detail::instance*>(p.object.ptr())->weakrefs == nullptr) {
        *p.value = output();  // the buffers keep their sizes: no allocation
        return p.object;
      }
    }
    Pooled& p = pool_[next_];
    next_ = (next_ + 1) % pool_.size();
    p.object = py::cast(ServoOutput(output()), py::return_value_policy::move);
    p.value = p.object.cast<ServoOutput*>();
    return p.object;
  }

 private:
  static bool is_pixels(const py::detail::PyArray_Proxy* a) {
    return a != nullptr && a->nd == 2 && a->dimensions[1] == 2;
  }
  /// The (n, 2) pixels, any strides (a column slice of a sensor's array).
  void copy_pixels(const py::detail::PyArray_Proxy* pixels) {
    input_.pixels.resize(pixels->dimensions[0], 2);
    for (Eigen::Index i = 0; i < input_.pixels.rows(); ++i) {
      input_.pixels(i, 0) = float64_at(pixels, i, 0);
      input_.pixels(i, 1) = float64_at(pixels, i, 1);
    }
  }

  enum class Reads { kOther, kPixelsDepths, kPixels };
  Reads reads_ = Reads::kOther;
  Measurement input_;
  py::object members_ = py::none();
  struct Pooled {
    py::object object;
    ServoOutput* value = nullptr;
  };
  std::array<Pooled, 2> pool_;
  std::size_t next_ = 0;
};

/// Servo.update(measurement=None, t=None, eJe=None, q=None, bTe=None, **kwargs) as a
/// METH_FASTCALL method: the arguments are read from the vectorcall array directly (pybind11's
/// dispatcher interned the name of every parameter not given, at each call: ~0.25 us), the
/// common measurement through BoundServo::read_common, any other through measurement_from.
PyObject* servo_update(PyObject* self, PyTypeObject* defining_class, PyObject* const* args,
                       size_t nargsf, PyObject* kwnames) {
  return python_entry([&]() -> PyObject* {
    BoundServo* servo = nullptr;
    if (Py_TYPE(self) == defining_class) {  // not a Python subclass: pybind11's simple layout
      servo = static_cast<BoundServo*>(
          reinterpret_cast<py::detail::instance*>(self)->get_value_and_holder().value_ptr());
    }
    if (servo == nullptr) servo = py::handle(self).cast<BoundServo*>();
    if (servo == nullptr) throw py::type_error("update: the Servo is not initialised");
    static constexpr const char* kNames[] = {"measurement", "t", "eJe", "q", "bTe"};
    constexpr Py_ssize_t kParameters = 5;
    const Py_ssize_t nargs = PyVectorcall_NARGS(nargsf);
    if (nargs > kParameters) {
      throw py::type_error("update() takes at most 5 positional arguments (" +
                           std::to_string(nargs) + " given)");
    }
    PyObject* given[kParameters] = {};
    std::copy_n(args, nargs, given);
    // The keywords beyond the five parameters; made only when there is one (an empty dict per
    // call cost the common path ~25 ns).
    std::optional<py::kwargs> extra;
    const Py_ssize_t nkw = kwnames == nullptr ? 0 : PyTuple_GET_SIZE(kwnames);
    for (Py_ssize_t k = 0; k < nkw; ++k) {
      PyObject* key = PyTuple_GET_ITEM(kwnames, k);
      Py_ssize_t i = 0;
      while (i < kParameters && PyUnicode_CompareWithASCIIString(key, kNames[i]) != 0) ++i;
      if (i == kParameters) {
        if (!extra) extra.emplace();
        (*extra)[key] = args[nargs + k];
      } else if (given[i] != nullptr) {
        throw py::type_error(std::string("update() got multiple values for argument '") +
                             kNames[i] + "'");
      } else {
        given[i] = args[nargs + k];
      }
    }
    const auto object = [&](Py_ssize_t i) {
      return given[i] ? py::reinterpret_borrow<py::object>(given[i]) : py::none();
    };
    if (given[0] != nullptr && given[2] == nullptr && given[3] == nullptr && given[4] == nullptr &&
        !extra && servo->read_common(given[0])) {
      servo->update(servo->input(), time_from(given[1]));
      return servo->output_object().release().ptr();
    }
    if (!extra) extra.emplace();
    const Measurement meas = measurement_from(*servo, object(0), *extra);
    const double time = time_from(given[1]);
    if (given[4] != nullptr && given[4] != Py_None) {
      servo->set_end_effector_pose(pose_from_python(given[4], "bTe"));
    }
    const py::object eJe = object(2), q = object(3);
    if (!eJe.is_none()) {
      const Eigen::MatrixXd Je =
          EigenArray<Eigen::Matrix<double, 6, Eigen::Dynamic>>::from_python(eJe, "eJe");
      const Eigen::VectorXd qv = q.is_none() ? Eigen::VectorXd() : as_depths(q, "q");
      servo->set_joint_state(Je, qv);
    } else if (!q.is_none()) {
      fail_argument("q", "joint positions need the robot Jacobian eJe");
    }
    servo->update(meas, time);
    return servo->output_object().release().ptr();
  });
}

// pickle of a Servo: its model, its options, the members of its stack as given and its
// ServoState, so that the copy gives the next output bit for bit.

py::object optional_object(bool has, const py::object& value) { return has ? value : py::none(); }

py::tuple measurement_payload(const Measurement& m) {
  return py::make_tuple(Eigen::MatrixXd(m.pixels), Eigen::MatrixXd(m.right),
                        Eigen::VectorXd(m.depths), Eigen::MatrixXd(m.points),
                        Eigen::Matrix4d(m.cTo.matrix()), Eigen::MatrixXd(m.image),
                        Eigen::VectorXi(m.ids));
}

Pose pose_payload(const py::handle& obj) {
  Pose p;
  p.matrix() = obj.cast<Eigen::Matrix4d>();
  return p;
}

Measurement measurement_of(const py::handle& obj) {
  const auto t = obj.cast<py::tuple>();
  if (py::len(t) != 7) throw py::value_error("not a measurement");
  Measurement m;
  m.pixels = t[0].cast<Eigen::MatrixXd>();
  m.right = t[1].cast<Eigen::MatrixXd>();
  m.depths = t[2].cast<Eigen::VectorXd>();
  m.points = t[3].cast<Eigen::MatrixXd>();
  m.cTo = pose_payload(t[4]);
  m.image = t[5].cast<Eigen::MatrixXd>();
  m.ids = t[6].cast<Eigen::VectorXi>();
  return m;
}

py::tuple model_payload(const ServoModel& m) {
  return py::make_tuple(
      optional_object(m.camera.has_value(), m.camera ? py::cast(*m.camera) : py::none()),
      optional_object(m.rig.has_value(), m.rig ? py::cast(*m.rig) : py::none()),
      Eigen::MatrixXd(m.target), Eigen::Matrix4d(m.eTc.matrix()), static_cast<int>(m.configuration),
      Eigen::Matrix4d(m.bTc.matrix()), m.joint_lower, m.joint_upper,
      optional_object(m.plane.has_value(), m.plane ? py::cast(*m.plane) : py::none()));
}

ServoModel model_of(const py::handle& obj) {
  const auto t = obj.cast<py::tuple>();
  if (py::len(t) != 9) throw py::value_error("not a servo model");
  ServoModel m;
  if (!t[0].is_none()) m.camera = t[0].cast<Camera>();
  if (!t[1].is_none()) m.rig = t[1].cast<StereoRig>();
  m.target = t[2].cast<Eigen::MatrixXd>();
  m.eTc = pose_payload(t[3]);
  const int configuration = t[4].cast<int>();
  if (configuration != 0 && configuration != 1) throw py::value_error("not a configuration");
  m.configuration = static_cast<Configuration>(configuration);
  m.bTc = pose_payload(t[5]);
  m.joint_lower = t[6].cast<Eigen::VectorXd>();
  m.joint_upper = t[7].cast<Eigen::VectorXd>();
  if (!t[8].is_none()) m.plane = t[8].cast<TexturedPlane>();
  return m;
}

py::tuple servo_state_payload(const ServoState& s) {
  py::tuple dof(6);
  for (int i = 0; i < 6; ++i) dof[i] = py::bool_(s.dof[i]);
  return py::make_tuple(
      s.has_desired, s.has_desired ? py::object(measurement_payload(s.desired)) : py::none(),
      py::cast(s.output), s.value, s.first_error_norm, s.started, s.t0, Eigen::VectorXd(s.twist0),
      Eigen::VectorXd(s.twist_e0), s.qdot0, s.joint_space, s.eJe, s.q, s.g, s.J, s.Jte,
      s.joint_rank, s.has_bTe, Eigen::MatrixXd(s.V_ce), Eigen::MatrixXd(s.V_ec_eth), dof);
}

Twist twist_of(const py::handle& obj) {
  const Eigen::VectorXd v = obj.cast<Eigen::VectorXd>();
  if (v.size() != 6) throw py::value_error("not a twist");
  return v;
}

Matrix6d matrix6_of(const py::handle& obj) {
  const Eigen::MatrixXd v = obj.cast<Eigen::MatrixXd>();
  if (v.rows() != 6 || v.cols() != 6) throw py::value_error("not a 6 x 6 matrix");
  return v;
}

ServoState servo_state_of(const py::handle& obj) {
  const auto t = obj.cast<py::tuple>();
  if (py::len(t) != 21) throw py::value_error("not a servo state");
  ServoState s;
  s.has_desired = t[0].cast<bool>();
  if (s.has_desired) s.desired = measurement_of(t[1]);
  s.output = t[2].cast<ServoOutput>();
  s.value = t[3].cast<Eigen::VectorXd>();
  s.first_error_norm = t[4].cast<double>();
  s.started = t[5].cast<bool>();
  s.t0 = t[6].cast<double>();
  s.twist0 = twist_of(t[7]);
  s.twist_e0 = twist_of(t[8]);
  s.qdot0 = t[9].cast<Eigen::VectorXd>();
  s.joint_space = t[10].cast<bool>();
  s.eJe = t[11].cast<Eigen::MatrixXd>();
  s.q = t[12].cast<Eigen::VectorXd>();
  s.g = t[13].cast<Eigen::VectorXd>();
  s.J = t[14].cast<Eigen::MatrixXd>();
  s.Jte = t[15].cast<Eigen::VectorXd>();
  s.joint_rank = t[16].cast<int>();
  s.has_bTe = t[17].cast<bool>();
  s.V_ce = matrix6_of(t[18]);
  s.V_ec_eth = matrix6_of(t[19]);
  const auto dof = t[20].cast<std::vector<bool>>();
  if (dof.size() != 6) throw py::value_error("not a DoF mask");
  std::copy(dof.begin(), dof.end(), s.dof.begin());
  return s;
}

py::tuple servo_pickle_state(BoundServo& s) {
  return versioned_state(py::make_tuple(model_payload(s.model()), fields_dict(s.options()),
                                        s.members(), servo_state_payload(s.state())));
}

std::unique_ptr<BoundServo> servo_from_pickle_state(const py::object& state) {
  const py::object p = state_payload(state, "Servo");
  try {
    if (!py::isinstance<py::tuple>(p) || py::len(p) != 4) throw py::value_error("not a servo");
    const ServoModel model = model_of(p[py::int_(0)]);
    // The options as their own pickle writes them (every field by name, checked); the raw
    // bytes that states of earlier releases hold are read as before.
    const py::object written = p[py::int_(1)];
    const ServoOptions options =
        py::isinstance<py::bytes>(written)
            ? from_raw_bytes<ServoOptions>(written, "Servo")
            : options_from_dict<ServoOptions>(written, "Servo", &validate_servo_options);
    const py::object members = p[py::int_(2)];
    std::unique_ptr<BoundServo> servo;
    if (members.is_none()) {
      servo = std::make_unique<BoundServo>(model, options);
    } else {
      if (!model.camera && !model.rig) throw py::value_error("a stack without a camera");
      const Camera& camera = model.camera ? *model.camera : model.rig->camera();
      FeatureStack stack;
      std::size_t k = 0;
      for (const auto item : members.cast<py::list>()) {
        const auto member = item.cast<py::tuple>();
        if (py::len(member) != 3) throw py::value_error("not a stack member");
        const std::string where = "features[" + std::to_string(k++) + "]";
        Eigen::VectorXd desired;
        if (!member[2].is_none()) desired = member[2].cast<Eigen::VectorXd>();
        stack.add(task_feature_from(member[0], camera, !model.camera, where),
                  selection_from(member[1], where), desired);
      }
      servo = std::make_unique<BoundServo>(model, options, std::move(stack));
    }
    servo->members() = members;
    servo->restore(servo_state_of(p[py::int_(3)]));
    return servo;
  } catch (const py::cast_error& e) {
    throw py::value_error(std::string("Servo: cannot unpickle this state: damaged (") + e.what() +
                          ")");
  } catch (const py::value_error& e) {
    throw py::value_error(std::string("Servo: cannot unpickle this state: ") + e.what());
  } catch (const std::invalid_argument& e) {
    throw py::value_error(std::string("Servo: cannot unpickle this state: ") + e.what());
  }
}

std::string output_repr(const ServoOutput& o) {
  std::ostringstream os;
  os << "ServoOutput(status='" << servo_status_name(o.status) << "', error_norm=" << o.error_norm
     << ", condition_number=" << o.condition_number << ")";
  return os.str();
}

/// The keywords of Servo that are its model (ServoModel), not its options.
const char* const kServoModelKeywords[] = {
    "camera", "rig", "target", "eTc", "configuration", "bTc", "plane", "dof", "joint_limits"};

const std::string kServoSections =
    std::string(R"doc(
Parameters
----------
scheme : str or list
    One of the names of the scheme registry (`schemes`):
)doc") +
    scheme_entries(false) + R"doc(
    Or a list of features, stacked into one task (e = (e_1, ...), L = (L_1; ...)): each a
    `TaskFeature` (`image_point_task_feature`, `target_line_task_feature`,
    `centroid_depth_task_feature`, ...), a feature family measured as pixels and depths
    (`ImagePointFeatures`, `PointsWithDepthFeatures`, `Points3DFeatures`, `PolarPointFeatures`,
    `PointMomentFeatures`: its camera must be `camera`), a `CentroidDepthFeature`, or a user's
    object with ``update(measurement) -> (s, L)`` (measurement: a dict of the sample's fields
    'pixels', 'depths', 'right', 'points', 'cTo', 'image'; s (m,), L (m, 6)) and optionally
    ``desired`` (m,) and ``name``. More with `add_feature`. A stack is measured as
    ``(pixels, depths)`` (or keywords) and runs every option below as a named scheme does.
camera : Camera, optional
    The camera model (monocular schemes). With lens distortion, give the pixels as the image
    shows them: they are undistorted by this model before POSIT and the features.
rig : StereoRig, optional
    The rig model (stereo schemes; points3d and the pose schemes use it when no camera is
    given: the controlled frame is then its cyclopean frame).
target : array_like (n, 3), optional
    Target model in the object frame, metres: needed by `set_desired_pose` and by
    ``three_d='estimated'`` (n >= 4).
eTc : array_like (4, 4), default identity
)doc" +
    vs_entry(doc::ServoModel::eTc) +
    R"doc(configuration : {'eye_in_hand', 'eye_to_hand'}, default 'eye_in_hand'
    Eye-in-hand: the camera rides on the end effector at `eTc`; eye-to-hand: the camera is
    fixed at `bTc` and observes a target carried by the end effector.
bTc : array_like (4, 4), optional
)doc" +
    vs_entry(doc::ServoModel::bTc) +
    R"doc(joint_limits : tuple (lower, upper) of (n,) arrays, optional
    Joint limits for joint-limit avoidance (m or rad).
plane : TexturedPlane, optional
    Scheme 'photometric': the textured plane (its frame is the object frame), from which
    `set_desired_pose` renders the desired image.
dof : sequence of 6 bool, optional
    The camera DoF the task controls (vx, vy, vz, wx, wy, wz). Cartesian law: the others get a
    zero twist and the law is on L's controlled columns; joint space (``eJe`` given): the task
    Jacobian is L S S^t cVe eJe, the uncontrolled DoF's rows of cVe eJe zeroed. Default all six.
)doc" +
    field_doc_entries<ServoOptions>() + R"doc(
Notes
-----
A measurement is given positionally, read according to the scheme: ``(pixels, depths)``
((n, 2) pixels, (n,) metres) for 'ibvs', 'ibvs_depth', 'points3d'; ``(left, right)`` for the
stereo schemes; the (n, 3) points for 'points3d' with a rig; the pose cTo ((4, 4), or an object
with ``.A`` such as spatialmath's SE3) for the pose schemes; with ``three_d='estimated'`` the
pixels alone (or ``(left, right)``); ``(image, cTo)`` for 'photometric' (the camera's
(height, width) intensities and the plane's pose, whose depth enters L; Gauss-Newton law
v = -lambda (L^t L)^-1 L^t e, Collewet and Marchand 2011). Or by keywords: ``pixels=``,
``depths=``, ``right=``, ``points=``, ``cTo=``, ``image=``.

Matched points ('ibvs', 'ibvs_depth', 'polar', 'points3d', 'stereo_ibvs',
'stereo_disparity'): ``update(pixels=..., ids=..., depths=...)`` with the (k, 2) pixels of the
desired points ``ids`` (k,) (distinct indices into the desired points, any k) and their depths
(k,), or no depths (the desired ones): only the matched rows of L and e enter the law. With a
stereo rig, points matched in both images: ``update(pixels=left, right=right, ids=...)``
((k, 2) each), or ``update(points=..., ids=...)`` ((k, 3), 'points3d' with a rig).

A numerical failure is the output's status ('singular', 'estimation_failed', 'non_finite',
'too_few_points'),
with a zero twist; the next good update recovers. Bad input raises ValueError naming the
argument.
)doc";

}  // namespace

JointLimitAvoidance joint_limit_avoidance_from(const py::handle& obj) {
  if (py::isinstance<JointLimitAvoidance>(obj)) return obj.cast<JointLimitAvoidance>();
  if (py::isinstance<py::bool_>(obj)) {
    JointLimitAvoidance a;
    a.enabled = obj.cast<bool>();
    return a;
  }
  throw py::type_error("joint_limit_avoidance: must be a bool or a JointLimitAvoidance");
}

void bind_schemes(py::module_& m) {
  py::class_<SchemeTraits>(m, "SchemeTraits", vs_doc(doc::SchemeTraits::doc, R"doc(
Attributes
----------
name : str
    The scheme's name, as `simulate` and `Servo` take it.
monocular, stereo, pose, interaction, needs_model, simulated : bool
    See above.
measurement : {'pixels_and_depths', 'stereo_pixels', 'pose', 'image_and_pose'}
summary : str
)doc"))
      .def_property_readonly("name", [](const SchemeTraits& t) { return std::string(t.name); })
      .def_readonly("monocular", &SchemeTraits::monocular)
      .def_readonly("stereo", &SchemeTraits::stereo)
      .def_readonly("pose", &SchemeTraits::pose)
      .def_readonly("interaction", &SchemeTraits::interaction)
      .def_readonly("needs_model", &SchemeTraits::needs_model)
      .def_readonly("simulated", &SchemeTraits::simulated)
      .def_property_readonly(
          "measurement",
          [](const SchemeTraits& t) { return std::string(measurement_kind_name(t.measurement)); })
      .def_property_readonly("summary",
                             [](const SchemeTraits& t) { return std::string(t.summary); })
      .def("__eq__",
           [](const SchemeTraits& a, const SchemeTraits& b) { return a.value == b.value; })
      .def("__hash__", [](const SchemeTraits& t) { return static_cast<int>(t.value); })
      .def(py::pickle(
          // A registry entry travels by name: unpickled, it is this library's entry.
          [](const SchemeTraits& t) { return versioned_state(py::str(t.name)); },
          [](const py::object& state) {
            return scheme_traits(
                scheme_from_name(state_payload(state, "SchemeTraits").cast<std::string>()));
          }))
      .def("__deepcopy__", [](const SchemeTraits& t, const py::object&) { return t; })
      .def("__copy__", [](const SchemeTraits& t) { return t; })
      .def("__repr__", [](const SchemeTraits& t) {
        auto b = [](bool v) { return v ? "True" : "False"; };
        std::ostringstream os;
        os << "SchemeTraits(name='" << t.name << "', monocular=" << b(t.monocular)
           << ", stereo=" << b(t.stereo) << ", pose=" << b(t.pose)
           << ", interaction=" << b(t.interaction) << ", needs_model=" << b(t.needs_model)
           << ", simulated=" << b(t.simulated) << ", measurement='"
           << measurement_kind_name(t.measurement) << "')";
        return os.str();
      });
  m.def(
      "schemes",
      []() {
        py::list out;
        for (const SchemeTraits& t : EnumNames<Scheme>::table) out.append(py::cast(t));
        return out;
      },
      R"doc(The scheme registry: every scheme's `SchemeTraits`, in a fixed order.

Every list of schemes in the package (the docstrings of `simulate` and `Servo`, the benchmark
suite, campaigns, the image loop) is read from it.

Returns
-------
list of SchemeTraits
    One entry per scheme name that `Servo` takes; those with ``simulated`` run in `simulate`.

Examples
--------
>>> import visualservo as vs
>>> [s.name for s in vs.schemes() if s.stereo and not s.monocular]
['stereo_ibvs', 'stereo_disparity']
)doc");
  m.def(
      "scheme", [](const std::string& scheme) { return scheme_traits(scheme_from_name(scheme)); },
      py::arg("scheme"), named_errors, R"doc(The registry entry of one scheme.

Parameters
----------
scheme : str
    A scheme name (see `schemes`).

Returns
-------
SchemeTraits

Raises
------
ValueError
    For an unknown name (the message lists the valid ones).
)doc");
}

void def_servo_options(py::module_& m) {
  py::class_<ServoOptions> options(m, "ServoOptions",
                                   vs_doc(doc::ServoOptions::doc, R"doc(
The options `Servo` takes as keywords, as one value (``Servo(...).options``); its field list,
``ServoOptions.fields()``, gives every keyword's name, default and doc.

Parameters
----------
scheme : str, default 'ibvs'
    A scheme name (see `schemes`).
)doc",
                                          field_doc_entries<ServoOptions>(), R"doc(
Raises
------
ValueError
    An unknown keyword or scheme, a value out of its range (the message names the field).
)doc"));
  def_options_class(options, "ServoOptions", &validate_servo_options);
}

void bind_servo(py::module_& m) {
  bind_schemes(m);
  bind_task_features(m);
  py::class_<JointLimitAvoidance>(m, "JointLimitAvoidance",
                                  vs_doc(doc::JointLimitAvoidance::doc, std::string(R"doc(
Parameters
----------
activation : float, default 0.1
)doc") + vs_entry(doc::JointLimitAvoidance::activation) + R"doc(gain : float, default 2.0
    kappa (1/s).
)doc"))
      .def(py::init([](double activation, double gain) {
             JointLimitAvoidance a;
             a.enabled = true;
             a.activation = activation;
             a.gain = gain;
             ServoOptions o;
             o.joint_limit_avoidance = a;
             validate_servo_options(o);
             return a;
           }),
           py::arg("activation") = 0.1, py::arg("gain") = 2.0)
      .def_readonly("enabled", &JointLimitAvoidance::enabled)
      .def_readonly("activation", &JointLimitAvoidance::activation,
                    doc::JointLimitAvoidance::activation)
      .def_readonly("gain", &JointLimitAvoidance::gain, doc::JointLimitAvoidance::gain)
      .def("__eq__",
           [](const JointLimitAvoidance& a, const py::object& other) -> py::object {
             if (!py::isinstance<JointLimitAvoidance>(other))
               return py::reinterpret_borrow<py::object>(Py_NotImplemented);
             const auto& b = other.cast<const JointLimitAvoidance&>();
             return py::bool_(a.enabled == b.enabled && a.activation == b.activation &&
                              a.gain == b.gain);
           })
      .def("__hash__",
           [](const JointLimitAvoidance& a) {
             return py::hash(py::make_tuple(a.enabled, a.activation, a.gain));
           })
      .def("__repr__", [](const JointLimitAvoidance& a) {
        std::ostringstream os;
        os << "JointLimitAvoidance(activation=" << a.activation << ", gain=" << a.gain
           << (a.enabled ? "" : ", enabled=False") << ")";
        return os.str();
      });

  py::class_<ServoOutput>(m, "ServoOutput", vs_doc(doc::ServoOutput::doc, R"doc(
Attributes
----------
status : str
    'ok', 'singular', 'estimation_failed' or 'non_finite' (twist zero unless 'ok').
twist : ndarray (6,)
    Twist (v, omega) of the controlled frame in that frame, m/s and rad/s.
twist_e : ndarray (6,)
error : ndarray (m,)
    e = s - s*.
error_norm : float
    ||e||.
interaction_matrix : ndarray (m, 6)
    L of the update (controlled-frame twist).
condition_number : float
    Condition number of L (see ControlOutput).
rank : int
    Numerical rank of L.
gain : float
    lambda(||e||) used, 1/s.
saturation_scale : float
control_status : str
    'ok', 'ill_conditioned' or 'singular' (ControlLaw).
time : float
    Time of the update, s (0 if none was given).
has_time : bool
    Whether the update was given a time.
weights : numpy.ndarray (m,) or None
    Row weights of the robust or matched-points law (0 on unmatched points' rows).
matched_points : int
    Points that entered the law (all n without ``ids``).
)doc"))
      .def_readonly("status", &ServoOutput::status)
      .def_readonly("twist", &ServoOutput::twist, doc::ServoOutput::twist)
      .def_readonly("twist_e", &ServoOutput::twist_e, doc::ServoOutput::twist_e)
      .def_readonly("error", &ServoOutput::error, doc::ServoOutput::error)
      .def_readonly("error_norm", &ServoOutput::error_norm, doc::ServoOutput::error_norm)
      .def_readonly("interaction_matrix", &ServoOutput::interaction_matrix)
      .def_readonly("condition_number", &ServoOutput::condition_number)
      .def_readonly("rank", &ServoOutput::rank)
      .def_readonly("gain", &ServoOutput::gain)
      .def_readonly("saturation_scale", &ServoOutput::saturation_scale)
      .def_readonly("control_status", &ServoOutput::control_status,
                    doc::ServoOutput::control_status)
      .def_readonly("time", &ServoOutput::time, doc::ServoOutput::time)
      .def_readonly("has_time", &ServoOutput::has_time)
      .def_property_readonly(
          "qdot",
          [](const ServoOutput& o) -> py::object {
            if (o.qdot.size() == 0) return py::none();
            return py::cast(Eigen::VectorXd(o.qdot));
          },
          doc::ServoOutput::qdot)
      .def_property_readonly(
          "qdot_secondary",
          [](const ServoOutput& o) -> py::object {
            if (o.qdot_secondary.size() == 0) return py::none();
            return py::cast(Eigen::VectorXd(o.qdot_secondary));
          },
          doc::ServoOutput::qdot_secondary)
      .def_readonly("norm_weight", &ServoOutput::norm_weight, doc::ServoOutput::norm_weight)
      .def_property_readonly(
          "weights",
          [](const ServoOutput& o) -> py::object {
            if (o.weights.size() == 0) return py::none();
            return py::cast(Eigen::VectorXd(o.weights));
          },
          doc::ServoOutput::weights)
      .def_readonly("matched_points", &ServoOutput::matched_points)
      .def("__repr__", &output_repr);
  // What a Python loop reads of every output, without pybind11's dispatcher.
  const py::object output_class = m.attr("ServoOutput");
  fast_readonly(output_class, "status", &ServoOutput::status);
  fast_readonly(output_class, "twist", &ServoOutput::twist);
  fast_readonly(output_class, "twist_e", &ServoOutput::twist_e);
  fast_readonly(output_class, "error", &ServoOutput::error);
  fast_readonly(output_class, "error_norm", &ServoOutput::error_norm);
  fast_readonly(output_class, "interaction_matrix", &ServoOutput::interaction_matrix);

  def_servo_options(m);
  py::class_<BoundServo> servo(m, "Servo", vs_doc(doc::Servo::doc, kServoSections));
  {
    // The signature is written from the field list (pybind11's own would show **kwargs).
    py::options signatures;
    signatures.disable_function_signatures();
    servo.def(
        py::init([](const py::object& scheme, const py::kwargs& kwargs) {
          static const std::set<std::string> known = [] {
            std::set<std::string> names = field_keywords<ServoOptions>();
            for (const char* k : kServoModelKeywords) names.insert(k);
            return names;
          }();
          for (const auto& item : kwargs) {
            const std::string key = py::str(item.first);
            if (!known.count(key)) {
              std::string valid;
              for (const char* k : kServoModelKeywords) valid += std::string(k) + ", ";
              for (const auto& name : field_keywords<ServoOptions>()) valid += name + ", ";
              fail_argument(
                  key, "unknown keyword argument; valid: " + valid.substr(0, valid.size() - 2));
            }
          }
          auto get = [&](const char* key) -> py::object {
            if (kwargs.contains(key) && !kwargs[key].is_none()) return kwargs[key];
            return py::none();
          };
          ServoModel model;
          ServoOptions o;
          const bool named = py::isinstance<py::str>(scheme);
          if (named) {
            o.scheme = scheme_from_name(scheme.cast<std::string>());
          } else if (!py::isinstance<py::list>(scheme) && !py::isinstance<py::tuple>(scheme)) {
            throw py::type_error("scheme: must be a scheme name or a list of features");
          }
          if (auto camera = get("camera"); !camera.is_none()) {
            if (!py::isinstance<Camera>(camera)) throw py::type_error("camera: must be a Camera");
            model.camera = camera.cast<Camera>();
          }
          if (auto rig = get("rig"); !rig.is_none()) {
            if (!py::isinstance<StereoRig>(rig)) throw py::type_error("rig: must be a StereoRig");
            model.rig = rig.cast<StereoRig>();
          }
          if (auto target = get("target"); !target.is_none()) {
            model.target = as_points3(target, "target");
          }
          if (auto plane = get("plane"); !plane.is_none()) {
            if (!py::isinstance<TexturedPlane>(plane)) {
              throw py::type_error("plane: must be a TexturedPlane");
            }
            model.plane = plane.cast<TexturedPlane>();
          }
          if (auto eTc = get("eTc"); !eTc.is_none()) model.eTc = pose_from_python(eTc, "eTc");
          if (auto configuration = get("configuration"); !configuration.is_none()) {
            field_from_python(configuration, "configuration", model.configuration);
          }
          if (auto bTc = get("bTc"); !bTc.is_none()) model.bTc = pose_from_python(bTc, "bTc");
          if (auto joint_limits = get("joint_limits"); !joint_limits.is_none()) {
            if (!py::isinstance<py::tuple>(joint_limits) || py::len(joint_limits) != 2) {
              throw py::type_error("joint_limits: must be a tuple (lower, upper)");
            }
            model.joint_lower = as_depths(joint_limits[py::int_(0)], "joint_limits[0]");
            model.joint_upper = as_depths(joint_limits[py::int_(1)], "joint_limits[1]");
          }
          fields_from_kwargs(kwargs, o);
          std::unique_ptr<BoundServo> made;
          if (named) {
            made = std::make_unique<BoundServo>(model, o);
          } else {
            if (py::len(scheme) == 0) {
              fail_argument("features", "a task needs at least one feature");
            }
            if (!model.camera && !model.rig) {
              fail_argument("camera", "a camera or a stereo rig is required");
            }
            const Camera& camera = model.camera ? *model.camera : model.rig->camera();
            made = std::make_unique<BoundServo>(model, o,
                                                feature_stack_from(scheme, camera, !model.camera));
            py::list members;
            for (const auto item : scheme) {
              members.append(py::make_tuple(item, py::none(), py::none()));
            }
            made->members() = members;
          }
          if (auto dof = get("dof"); !dof.is_none()) {
            const auto mask = dof.cast<std::vector<bool>>();
            if (mask.size() != 6) {
              fail_argument("dof", "must hold 6 booleans (vx, vy, vz, wx, wy, wz)");
            }
            std::array<bool, 6> a{};
            std::copy(mask.begin(), mask.end(), a.begin());
            made->set_controlled_dof(a);
          }
          return made;
        }),
        py::arg("scheme"),
        ComposedDoc{std::string("__init__(self: visualservo._core.Servo, scheme: str | list, *, "
                                "camera: visualservo._core.Camera | None = None, "
                                "rig: visualservo._core.StereoRig | None = None, "
                                "target: numpy.ndarray | None = None, "
                                "eTc: numpy.ndarray | None = None, "
                                "configuration: str = 'eye_in_hand', "
                                "bTc: numpy.ndarray | None = None, "
                                "joint_limits: tuple | None = None, "
                                "plane: visualservo._core.TexturedPlane | None = None, "
                                "dof: list[bool] | None = None, ") +
                    field_signature<ServoOptions>() + ") -> None\n\n" + doc::Servo::ctor});
  }
  servo
      .def(
          "add_feature",
          [](BoundServo& s, const py::object& feature, const py::object& select,
             const py::object& desired) {
            const std::string where = "feature";
            auto member = task_feature_from(feature, s.camera(), s.uses_rig(), where);
            const std::string name = member->name();
            Eigen::VectorXd d;
            if (!desired.is_none()) d = as_depths(desired, "desired");
            s.add_feature(std::move(member), selection_from(select, "select of '" + name + "'"), d);
            s.members().cast<py::list>().append(py::make_tuple(feature, select, desired));
          },
          py::arg("feature"), py::kw_only(), py::arg("select") = py::none(),
          py::arg("desired") = py::none(), vs_doc(doc::Servo::add_feature, R"doc(
Parameters
----------
feature : TaskFeature, feature family or object with ``update(measurement) -> (s, L)``
    As the items of the list `Servo` takes.
select : sequence of int or of bool, optional
    The components of the feature that enter the task (indices, or a mask); default all.
desired : array_like (m,), optional
    The feature's desired value (its whole dimension m); default measured at the goal.

Raises
------
ValueError
    A servo built from a scheme name, a selection that leaves no component, a desired value of
    the wrong size (at the next ``set_desired_*``), a feature of another camera.
)doc"))
      .def_property_readonly("options", &Servo::options, doc::Servo::options)
      .def_property_readonly("stacked", &Servo::stacked, doc::Servo::stacked)
      .def_property_readonly("controlled_dof",
                             [](const BoundServo& s) {
                               py::tuple t(6);
                               for (int i = 0; i < 6; ++i) t[i] = py::bool_(s.controlled_dof()[i]);
                               return t;
                             })
      .def_property_readonly(
          "feature_names",
          [](const BoundServo& s) {
            py::list names;
            const FeatureStack& st = s.feature_stack();
            for (std::size_t k = 0; k < st.size(); ++k) {
              names.append(st.member(k).name());
            }
            return names;
          },
          R"doc(
The names of the members of the task's stack, list of str: the given features, or those a named
scheme is built from (``Servo('ibvs_depth', ...)``: ``['scaled_image_points',
'point_depths']``; an atomic scheme such as 'ibvs' is one member of its own name).
)doc")
      .def("set_desired_pose", &Servo::set_desired_pose, py::arg("cdTo"), named_errors,
           vs_doc(doc::Servo::set_desired_pose, R"doc(
Parameters
----------
cdTo : array_like (4, 4)
    The desired pose of the object in the controlled frame (m).
)doc"))
      .def(
          "set_desired_measurement",
          [](BoundServo& s, const py::object& measurement, const py::kwargs& kwargs) {
            s.set_desired_measurement(measurement_from(s, measurement, kwargs));
          },
          py::arg("measurement") = py::none(), vs_doc(doc::Servo::set_desired_measurement, R"doc(
Parameters
----------
measurement : tuple, array_like or None
    The desired measurement, read as `update` reads one; None when it is given by keywords.
**kwargs
    The measurement by keywords, as for `update`.
)doc"))
      .def(
          "set_secondary_task",
          [](BoundServo& s, const py::object& g) {
            s.set_secondary_task(g.is_none() ? Eigen::VectorXd() : as_depths(g, "g"));
          },
          py::arg("g"), vs_doc(doc::Servo::set_secondary_task, R"doc(
Parameters
----------
g : array_like (n,) or None
    The secondary joint velocity (rad/s or m/s per joint), projected in the null space of the
    main task; None clears it.
)doc"))
      .def("restart", &Servo::restart, doc::Servo::restart)
      .def("projector", &Servo::projector, doc::Servo::projector)
      .def("clear_joint_state", &Servo::clear_joint_state, doc::Servo::clear_joint_state)
      .def_property_readonly("output", &Servo::output, doc::Servo::output)
      .def_property_readonly("status", &Servo::status)
      .def_property_readonly("has_desired", &Servo::has_desired)
      .def_property_readonly("value", &Servo::value, doc::Servo::value)
      .def_property_readonly("desired", &Servo::desired, doc::Servo::desired)
      .def_property_readonly("error", &Servo::error, doc::Servo::error)
      .def_property_readonly("interaction_matrix", &Servo::interaction_matrix,
                             doc::Servo::interaction_matrix)
      .def_property_readonly("feature_dimension", &Servo::feature_dimension,
                             doc::Servo::feature_dimension)
      .def_property_readonly("scheme",
                             [](const BoundServo& s) -> py::object {
                               if (s.stacked()) return py::none();
                               return py::str(scheme_name(s.options().scheme));
                             })
      .def_property_readonly(
          "three_d", [](const BoundServo& s) { return three_d_source_name(s.options().three_d); })
      .def_property_readonly("law", &Servo::law, py::return_value_policy::reference_internal,
                             doc::Servo::law)
      .def("__repr__", &Servo::repr)
      .def(py::pickle(&servo_pickle_state, &servo_from_pickle_state));

  // update: a METH_FASTCALL method (servo_update), with the docstring pybind11 would write.
  static const std::string update_doc =
      "update(self: visualservo._core.Servo, measurement: object = None, t: object = None, "
      "eJe: object = None, q: object = None, bTe: object = None, **kwargs) -> "
      "visualservo._core.ServoOutput\n\n" +
      vs_doc(doc::Servo::update, R"doc(
Parameters
----------
measurement : tuple, array_like or None
    The current measurement, read according to the scheme (see the class's Notes): e.g.
    ``(pixels, depths)``, ``(left, right)``, a pose cTo (4, 4), ``(image, cTo)``; None when it
    is given by keywords.
t : float, optional
    Time of the measurement (s); needed by the smooth start.
eJe : array_like (6, n), optional
    The robot Jacobian in the end-effector frame at this update: with it the output's ``qdot``
    is the joint-space law's (joint-space control).
q : array_like (n,), optional
    Joint positions (joint-limit avoidance).
bTe : array_like (4, 4), optional
    Pose of the end effector in the robot base (eye-to-hand: it gives cTe = bTc^-1 bTe).
**kwargs
    The measurement by keywords: ``pixels=``, ``depths=``, ``right=``, ``points=``, ``cTo=``,
    ``image=``, ``ids=``.

Returns
-------
ServoOutput
    A snapshot of the output (twist, error, L, condition number, status).
    Later updates never change an output the caller keeps; an output nothing
    refers to any more (no name, container or weak reference) is recycled.
)doc")
          .text;
  // Static storage, as CPython requires of a method's definition; written once, here.
  static PyMethodDef update_def = {
      "update", reinterpret_cast<PyCFunction>(reinterpret_cast<void (*)()>(&servo_update)),
      METH_METHOD | METH_FASTCALL | METH_KEYWORDS, update_doc.c_str()};
  const auto descriptor = py::reinterpret_steal<py::object>(
      PyDescr_NewMethod(reinterpret_cast<PyTypeObject*>(servo.ptr()), &update_def));
  if (!descriptor) throw py::error_already_set();
  servo.attr("update") = descriptor;
}

}  // namespace visualservo::bindings
