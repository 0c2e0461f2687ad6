// Python bindings of cpp/include/visualservo/simulation/*.hpp: simulate, simulate_many,
// ServoSimulation (step by step) and SimulationResult (numpy views of the history).

#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <sstream>
#include <string>

#include "bind_areas.hpp"
#include "casters.hpp"
#include "integer_caster.hpp"
#include "option_fields.hpp"
#include "scheme_docs.hpp"
#include "visualservo/core/checks.hpp"
#include "visualservo/simulation/photometric_simulation.hpp"
#include "visualservo/simulation/servo_simulation.hpp"
#include "vs_doc.hpp"

namespace visualservo::bindings {

namespace {

/// The keywords of simulate that are no option: the world of the run (SimulationSetup) and
/// the sensor's pixel noise. Their Python annotation and numpydoc entry.
struct SetupKeyword {
  const char* name;
  const char* annotation;
  std::string entry;
};

const std::vector<SetupKeyword>& setup_keywords() {
  static const std::vector<SetupKeyword> keywords = {
      {"camera", "visualservo._core.Camera | None", R"doc(camera : Camera, optional
    The true monocular camera (required by the monocular image schemes).
)doc"},
      {"rig", "visualservo._core.StereoRig | None", R"doc(rig : StereoRig, optional
    The true stereo rig (required by the stereo schemes; 'points3d' and the pose schemes use it
    when no camera is given).
)doc"},
      {"robot", "visualservo._core.Robot | None",
       R"doc(robot : FreeFlyingCamera, CartesianGantry or Pa10Arm, optional
    Robot carrying the camera, in its initial configuration (copied). Default: a free-flying
    camera moved exactly by the twist, the world frame being the object frame.
)doc"},
      {"eTc", "numpy.ndarray | None",
       std::string("eTc : array_like (4, 4), optional\n") + vs_entry(doc::ServoModel::eTc) +
           "    Default: identity.\n"},
      {"eTo", "numpy.ndarray | None",
       std::string("eTo : array_like (4, 4), optional\n") + vs_entry(doc::SimulationSetup::eTo) +
           "    Default: identity.\n"},
      {"noise", "visualservo._core.PixelNoise | None", R"doc(noise : PixelNoise, optional
    Pixel noise of the sensor (its kind, amplitudes and seed; `seed` overrides its seed).
)doc"},
      {"controller_camera", "visualservo._core.Camera | None",
       R"doc(controller_camera : Camera, optional
    The camera model the controller uses (calibration error); default: the true one.
)doc"},
      {"controller_rig", "visualservo._core.StereoRig | None",
       R"doc(controller_rig : StereoRig, optional
    The rig model the controller uses (calibration error); default: the true one.
)doc"},
      {"controller_eTc", "numpy.ndarray | None", R"doc(controller_eTc : array_like (4, 4), optional
    The hand-eye pose the controller uses (calibration error); default: the true one.
)doc"},
      {"controller_target", "numpy.ndarray | None",
       R"doc(controller_target : array_like (n, 3), optional
    The target model the controller uses (model error; same n as `target`), where a model is
    used: the 3D estimates of three_d='estimated' (POSIT, the rig's rigid fit).
)doc"},
  };
  return keywords;
}

std::string keyword_list() {
  std::string out;
  for (const auto& k : setup_keywords()) out += (out.empty() ? "" : ", ") + std::string(k.name);
  const SimulationOptions defaults;
  visit_fields(defaults, [&](const FieldInfo& f, const auto&) {
    if (f.keyword) out += ", " + std::string(f.name);
  });
  return out;
}

/// "camera: ... = None, ..., gain: ... = 0.5, ...": the keywords of simulate in a signature.
/// `record_history` false: simulate_many's default.
std::string simulate_keyword_signature(bool record_history = true) {
  std::string out;
  for (const auto& k : setup_keywords()) {
    out += std::string(k.name) + ": " + k.annotation + " = None, ";
  }
  SimulationOptions defaults;
  defaults.record_history = record_history;
  return out + field_signature(defaults);
}

struct Task {
  SimulationSetup setup;
  SimulationOptions options;
};

/// True if `obj` reads as one pose rather than a sequence of poses: a 2-D array, an object with
/// `.A` that is not an array (spatialmath's SE3), or a sequence whose first row is a sequence of
/// numbers ([[1, 0, 0, 0], ...]).
bool single_pose(const py::handle& obj) {
  if (py::isinstance<py::array>(obj)) return py::reinterpret_borrow<py::array>(obj).ndim() == 2;
  if (py::hasattr(obj, "A")) return !py::hasattr(obj, "__len__") || py::len(obj) == 1;
  if (py::isinstance<py::str>(obj) || !py::isinstance<py::sequence>(obj) || py::len(obj) == 0) {
    return false;
  }
  const py::object row = py::reinterpret_borrow<py::sequence>(obj)[0];
  if (py::isinstance<py::str>(row) || !py::isinstance<py::sequence>(row) || py::len(row) == 0) {
    return false;
  }
  const py::object first = py::reinterpret_borrow<py::sequence>(row)[0];
  return PyNumber_Check(first.ptr()) && !py::isinstance<py::sequence>(first) &&
         !py::isinstance<py::array>(first);
}

/// The bound C++ object of type T of the keyword `key`; TypeError naming it otherwise.
template <typename T>
const T& object_from(const py::handle& obj, const std::string& key, const char* expected) {
  if (!py::isinstance<T>(obj)) fail_type(key, expected, obj);
  return obj.cast<const T&>();
}

/// Builds a task from the positional arguments and the keywords of simulate().
/// `validate` false leaves the validation of the setup and options to the caller (simulate_many
/// validates each task on its worker thread).
Task make_task(const py::handle& scheme, const py::handle& target, const py::handle& cTo,
               const py::handle& cdTo, const py::dict& kwargs, const std::string& cTo_name,
               const std::string& cdTo_name, bool validate = true) {
  static const std::set<std::string> known = [] {
    std::set<std::string> names = field_keywords<SimulationOptions>();
    for (const auto& k : setup_keywords()) names.insert(k.name);
    return names;
  }();
  for (const auto& item : kwargs) {
    const std::string key = py::str(item.first);
    if (!known.count(key)) {
      fail_argument(key, "unknown keyword argument; valid: " + keyword_list());
    }
  }
  auto get = [&](const char* key) -> py::object {
    if (kwargs.contains(key) && !kwargs[key].is_none()) return kwargs[key];
    return py::none();
  };
  Task task;
  SimulationOptions& o = task.options;
  SimulationSetup& s = task.setup;
  o.servo.scheme = scheme_from_name(text_from(scheme, "scheme"));
  s.target = EigenArray<Points3>::from_python(target, "target");
  s.cTo = pose_from_python(cTo, cTo_name);
  s.cdTo = pose_from_python(cdTo, cdTo_name);
  if (auto v = get("camera"); !v.is_none()) s.camera = object_from<Camera>(v, "camera", "a Camera");
  if (auto v = get("rig"); !v.is_none()) s.rig = object_from<StereoRig>(v, "rig", "a StereoRig");
  if (auto v = get("controller_camera"); !v.is_none()) {
    s.controller_camera = object_from<Camera>(v, "controller_camera", "a Camera");
  }
  if (auto v = get("controller_rig"); !v.is_none()) {
    s.controller_rig = object_from<StereoRig>(v, "controller_rig", "a StereoRig");
  }
  if (auto v = get("eTc"); !v.is_none()) s.eTc = pose_from_python(v, "eTc");
  if (auto v = get("controller_eTc"); !v.is_none()) {
    s.controller_eTc = pose_from_python(v, "controller_eTc");
  }
  if (auto v = get("controller_target"); !v.is_none()) {
    s.controller_target = EigenArray<Points3>::from_python(v, "controller_target");
  }
  if (auto v = get("robot"); !v.is_none()) {
    const Robot& robot =
        object_from<Robot>(v, "robot", "a FreeFlyingCamera, CartesianGantry or Pa10Arm");
    s.robot = std::shared_ptr<const Robot>(robot.clone());
  }
  if (auto v = get("eTo"); !v.is_none()) s.eTo = pose_from_python(v, "eTo");
  if (auto v = get("noise"); !v.is_none()) {
    const auto& noise = object_from<PixelNoise>(v, "noise", "a PixelNoise");
    o.sensor.noise = noise.kind();
    o.sensor.noise_u = noise.amplitude_u();
    o.sensor.noise_v = noise.amplitude_v();
    o.seed = noise.seed();
  }
  fields_from_kwargs(kwargs, o);
  if (validate) {
    validate_options(o);
    validate_setup(s, o);
  }
  return task;
}

/// A read-only numpy view of `data` with `shape`, kept alive by `owner`.
py::object view(const py::object& owner, const std::vector<double>& data,
                std::vector<py::ssize_t> shape) {
  py::ssize_t size = 1;
  for (auto n : shape) size *= n;
  if (static_cast<py::ssize_t>(data.size()) != size) return py::none();
  py::array a(py::dtype::of<double>(), shape, data.data(), owner);
  a.attr("setflags")(py::arg("write") = false);
  return std::move(a);
}

// The simulation, refused while another thread steps it: its history may be reallocated under
// the reader (a ServoSimulation is not shared by threads that run it).
const ServoSimulation& idle(const ServoSimulation& s) {
  if (s.claimed_elsewhere()) {
    throw std::runtime_error(
        "ServoSimulation: run() is running on another thread; read the simulation once it "
        "returns (one ServoSimulation is used by one thread at a time)");
  }
  return s;
}

py::dict metrics_dict(const SimulationMetrics& m) {
  py::dict d;
  d["path_length"] = m.path_length;
  d["straight_distance"] = m.straight_distance;
  d["path_ratio"] = m.path_ratio;
  d["max_pixel_excursion"] = m.max_pixel_excursion;
  d["min_border_distance"] = m.min_border_distance;
  d["min_joint_limit_distance"] = m.min_joint_limit_distance;
  d["time_to_converge"] = m.time_to_converge;
  d["final_translation_error"] = m.final_translation_error;
  d["final_rotation_error"] = m.final_rotation_error;
  return d;
}

/// The numpydoc entries of the keywords of simulate: the setup's, then the field list's.
std::string simulate_keyword_entries(bool record_history = true) {
  std::string out;
  for (const auto& k : setup_keywords()) out += k.entry;
  SimulationOptions defaults;
  defaults.record_history = record_history;
  return out + field_doc_entries(defaults);
}

const std::string kSimulateSections = std::string(R"doc(
Parameters
----------
scheme : str
    A scheme of the registry (`schemes`) with ``simulated``:
)doc") + scheme_entries(true) + R"doc(target : array_like, shape (n, 3)
)doc" + vs_entry(doc::SimulationSetup::target) +
                                      R"doc(cTo, cdTo : array_like, shape (4, 4)
    Initial and desired poses of the object in the controlled frame (camera, or the rig's
    cyclopean frame for stereo).
)doc" + simulate_keyword_entries() + R"doc(
Returns
-------
SimulationResult

Raises
------
ValueError
    Unknown scheme or keyword, a stereo scheme without a rig, wrong pose shapes, dt <= 0, a
    non-positive gain, a target not visible at the desired pose...
)doc";

/// The first line of a docstring whose signature is written from the field lists (pybind11's
/// own would show **kwargs): "name(args) -> returns".
std::string signature_line(const std::string& name, const std::string& args,
                           const std::string& returns) {
  return name + "(" + args + ") -> " + returns + "\n\n";
}

const char* kPositional =
    "scheme: str, target: numpy.ndarray, cTo: numpy.ndarray, cdTo: numpy.ndarray";

}  // namespace

// Photometric servoing.
namespace {

template <int N>
py::array_t<double> vectors_to_array(const std::vector<Eigen::Matrix<double, N, 1>>& v) {
  py::array_t<double> out({static_cast<py::ssize_t>(v.size()), static_cast<py::ssize_t>(N)});
  double* d = out.mutable_data();
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int j = 0; j < N; ++j) d[i * N + j] = v[i](j);
  return out;
}

void bind_photometric_simulation(py::module_& m) {
  py::class_<PhotometricResult>(m, "PhotometricResult", doc::PhotometricResult::doc)
      .def_property_readonly(
          "status", [](const PhotometricResult& r) { return status_name(r.status); },
          doc::PhotometricResult::status)
      .def_property_readonly(
          "converged",
          [](const PhotometricResult& r) { return r.status == SimulationStatus::kConverged; })
      .def_readonly("iterations", &PhotometricResult::iterations)
      .def_readonly("translation_error", &PhotometricResult::translation_error,
                    doc::PhotometricResult::translation_error)
      .def_readonly("rotation_error", &PhotometricResult::rotation_error)
      .def_readonly("corner_error_px", &PhotometricResult::corner_error_px)
      .def_readonly("cost", &PhotometricResult::cost, doc::PhotometricResult::cost)
      .def_readonly("cTo", &PhotometricResult::cTo)
      .def_property_readonly(
          "cost_history",
          [](const PhotometricResult& r) {
            py::array_t<double> out(static_cast<py::ssize_t>(r.cost_history.size()));
            std::copy(r.cost_history.begin(), r.cost_history.end(), out.mutable_data());
            return out;
          },
          doc::PhotometricResult::cost_history)
      .def_property_readonly(
          "twists", [](const PhotometricResult& r) { return vectors_to_array<6>(r.twists); })
      .def_property_readonly(
          "positions", [](const PhotometricResult& r) { return vectors_to_array<3>(r.positions); })
      .def("__repr__", [](const PhotometricResult& r) {
        std::ostringstream os;
        os << "PhotometricResult(status='" << status_name(r.status)
           << "', iterations=" << r.iterations << ", translation_error=" << r.translation_error
           << ", rotation_error=" << r.rotation_error << ", corner_error_px=" << r.corner_error_px
           << ")";
        return os.str();
      });

  m.def(
      "simulate_photometric",
      [](const Camera& camera, const TexturedPlane& plane, const Pose& cTo, const Pose& cdTo,
         double gain, double dt, double mu, const std::string& interaction, Integer<int> border,
         Integer<int> max_iterations, double tolerance_translation, double tolerance_rotation,
         double min_coverage, double divergence_factor, bool record_history) {
        PhotometricOptions o;
        o.gain = gain;
        o.dt = dt;
        o.mu = mu;
        o.interaction = interaction_choice_from_name(interaction);
        o.border = border;
        o.max_iterations = max_iterations;
        o.tolerance_translation = tolerance_translation;
        o.tolerance_rotation = tolerance_rotation;
        o.min_coverage = min_coverage;
        o.divergence_factor = divergence_factor;
        o.record_history = record_history;
        py::gil_scoped_release release;
        return simulate_photometric(camera, plane, cTo, cdTo, o);
      },
      py::arg("camera"), py::arg("plane"), py::arg("cTo"), py::arg("cdTo"), py::kw_only(),
      py::arg("gain") = 10.0, py::arg("dt") = 0.04, py::arg("mu") = 0.0,
      py::arg("interaction") = "desired", py::arg("border") = 2, py::arg("max_iterations") = 300,
      py::arg("tolerance_translation") = 1e-4, py::arg("tolerance_rotation") = 0.01 * M_PI / 180.0,
      py::arg("min_coverage") = 0.5, py::arg("divergence_factor") = 10.0,
      py::arg("record_history") = true, named_errors, vs_doc(doc::simulate_photometric, R"doc(
Parameters
----------
camera : Camera
plane : TexturedPlane
cTo, cdTo : array_like, shape (4, 4)
    Initial and desired poses of the plane's frame in the camera frame.
gain : float, default 10
    lambda (1/s).
dt : float, default 0.04
    Control period (s).
mu : float, default 0
    Levenberg-Marquardt damping (>= 0).
interaction : {'desired', 'current', 'mean'}, default 'desired'
border : int, default 2
max_iterations : int, default 300
tolerance_translation, tolerance_rotation : float
    Convergence on the true camera pose error (m, rad).
min_coverage : float, default 0.5
    The run ends 'left_field_of_view' when fewer pixels see the plane.
divergence_factor : float, default 10
record_history : bool, default True

Returns
-------
PhotometricResult

Raises
------
ValueError
    Bad poses or options, or a desired view without texture (constant image).
)doc"));
}

}  // namespace

void def_simulation_result(py::module_& m) {
  m.def(
      "simulation_statuses",
      [] {
        py::list names;
        for (int k = static_cast<int>(SimulationStatus::kConverged);
             k <= static_cast<int>(SimulationStatus::kTrackingLost); ++k) {
          names.append(status_name(static_cast<SimulationStatus>(k)));
        }
        return names;
      },
      "The names of the statuses a run ends with ('converged', ..., 'tracking_lost').");
  py::class_<SimulationResult, std::shared_ptr<SimulationResult>>(
      m, "SimulationResult", vs_doc(doc::SimulationResult::doc, R"doc(
Notes
-----
History arrays are read-only numpy views (no copies) over the N samples, each taken before the
twist of its step is applied: ``t`` (N,), ``cTo``/``wTc``/``wTe`` (N, 4, 4), ``pixels`` and
``pixels_right`` (N, n, 2), ``features``/``error`` (N, m), ``velocity`` (N, 6), ``q`` (N, 6),
``condition`` (N,). ``wTe`` and ``q`` are None without a robot, ``pixels_right`` without a rig.
)doc"))
      .def_readonly("scheme", &SimulationResult::scheme)
      .def_readonly("status", &SimulationResult::status)
      .def_property_readonly("converged", &SimulationResult::converged)
      .def_readonly("iterations", &SimulationResult::iterations, doc::SimulationResult::iterations)
      .def_readonly("samples", &SimulationResult::samples)
      .def_property_readonly("n_points", [](const SimulationResult& r) { return r.points; })
      .def_readonly("stereo", &SimulationResult::stereo)
      .def_property_readonly(
          "image_size",
          [](const SimulationResult& r) { return py::make_tuple(r.image_width, r.image_height); },
          "(width, height) of the true camera's images, pixels.")
      .def_property_readonly(
          "joint_limits",
          [](const SimulationResult& r) -> py::object {
            if (!r.has_robot) return py::none();
            return py::make_tuple(py::cast(r.joint_lower), py::cast(r.joint_upper));
          },
          "(lower, upper) joint limits of the robot (6 each), or None.")
      .def_property_readonly("t",
                             [](py::object self) {
                               const auto& r = self.cast<const SimulationResult&>();
                               return view(self, r.t, {r.samples});
                             })
      .def_property_readonly("cTo",
                             [](py::object self) {
                               const auto& r = self.cast<const SimulationResult&>();
                               return view(self, r.cTo, {r.samples, 4, 4});
                             })
      .def_property_readonly("wTc",
                             [](py::object self) {
                               const auto& r = self.cast<const SimulationResult&>();
                               return view(self, r.wTc, {r.samples, 4, 4});
                             })
      .def_property_readonly("wTe",
                             [](py::object self) {
                               const auto& r = self.cast<const SimulationResult&>();
                               return r.has_robot ? view(self, r.wTe, {r.samples, 4, 4})
                                                  : py::none();
                             })
      .def_property_readonly("pixels",
                             [](py::object self) {
                               const auto& r = self.cast<const SimulationResult&>();
                               return view(self, r.pixels, {r.samples, r.points, 2});
                             })
      .def_property_readonly(
          "pixels_right",
          [](py::object self) {
            const auto& r = self.cast<const SimulationResult&>();
            return r.stereo ? view(self, r.pixels_right, {r.samples, r.points, 2}) : py::none();
          })
      .def_property_readonly("features",
                             [](py::object self) {
                               const auto& r = self.cast<const SimulationResult&>();
                               return view(self, r.features, {r.samples, r.feature_dimension});
                             })
      .def_property_readonly("error",
                             [](py::object self) {
                               const auto& r = self.cast<const SimulationResult&>();
                               return view(self, r.error, {r.samples, r.feature_dimension});
                             })
      .def_property_readonly("velocity",
                             [](py::object self) {
                               const auto& r = self.cast<const SimulationResult&>();
                               return view(self, r.velocity, {r.samples, 6});
                             })
      .def_property_readonly("q",
                             [](py::object self) {
                               const auto& r = self.cast<const SimulationResult&>();
                               return r.has_robot ? view(self, r.q, {r.samples, 6}) : py::none();
                             })
      .def_property_readonly("condition",
                             [](py::object self) {
                               const auto& r = self.cast<const SimulationResult&>();
                               return view(self, r.condition, {r.samples});
                             })
      .def_property_readonly(
          "metrics", [](const SimulationResult& r) { return metrics_dict(r.metrics); },
          doc::SimulationResult::metrics)
      .def("__getattr__",
           [](const SimulationResult& r, const std::string& name) -> py::object {
             py::dict d = metrics_dict(r.metrics);
             if (d.contains(name)) return d[name.c_str()];
             throw py::attribute_error("SimulationResult has no attribute '" + name + "'");
           })
      .def("__repr__", [](const SimulationResult& r) {
        return "SimulationResult(scheme='" + std::string(scheme_name(r.scheme)) + "', status='" +
               status_name(r.status) + "', iterations=" + std::to_string(r.iterations) +
               ", samples=" + std::to_string(r.samples) + ")";
      });
}

// simulate, simulate_many and ServoSimulation write their signatures from the field lists
// (pybind11's own would show **kwargs).
void def_simulate(py::module_& m) {
  py::options signatures;
  signatures.disable_function_signatures();
  m.def(
      "simulate",
      [](const py::object& scheme, const py::object& target, const py::object& cTo,
         const py::object& cdTo, const py::kwargs& kwargs) {
        Task task = make_task(scheme, target, cTo, cdTo, kwargs, "cTo", "cdTo");
        auto result = std::make_shared<SimulationResult>();
        {
          py::gil_scoped_release release;
          *result = simulate(task.setup, task.options);
        }
        return result;
      },
      py::arg("scheme"), py::arg("target"), py::arg("cTo"), py::arg("cdTo"),
      ComposedDoc{signature_line("simulate",
                                 std::string(kPositional) + ", *, " + simulate_keyword_signature(),
                                 "visualservo._core.SimulationResult") +
                  vs_doc(doc::simulate, kSimulateSections).text});

  m.def(
      "simulate_many",
      [](const py::object& scheme, const py::object& target, const py::object& cTo,
         const py::object& cdTo, const py::object& seeds, const py::object& threads,
         const py::object& overrides, const py::kwargs& kwargs) {
        auto sequence = [](const py::object& obj, const char* key) {
          if (py::isinstance<py::str>(obj) || py::isinstance<py::bytes>(obj) ||
              !py::isinstance<py::sequence>(obj)) {
            fail_type(key, "a sequence of poses (4, 4)", obj);
          }
          return py::reinterpret_borrow<py::sequence>(obj);
        };
        const py::sequence cTo_list = sequence(cTo, "cTo");
        // A single pose (a (4, 4) array or nested list, or an object with `.A`) is the goal of
        // every task, as a list of one pose is.
        const bool cdTo_single = single_pose(cdTo);
        const py::sequence cdTo_list =
            cdTo_single ? py::sequence(py::make_tuple(cdTo)) : sequence(cdTo, "cdTo");
        const std::string cdTo0_name = cdTo_single ? "cdTo" : "cdTo[0]";
        const std::size_t count = py::len(cTo_list);
        if (py::len(cdTo_list) != count && py::len(cdTo_list) != 1) {
          fail_argument("cdTo", "must hold one pose or as many as cTo (" + std::to_string(count) +
                                    "): a (4, 4) pose or a sequence of 1 or " +
                                    std::to_string(count) + " poses, got " +
                                    std::to_string(py::len(cdTo_list)) + " poses");
        }
        std::vector<std::uint64_t> seed_values;
        if (!seeds.is_none()) {
          if (py::isinstance<py::str>(seeds) || !py::isinstance<py::sequence>(seeds)) {
            fail_type("seeds", "a sequence of integers >= 0", seeds);
          }
          for (const auto& seed : py::reinterpret_borrow<py::sequence>(seeds)) {
            seed_values.push_back(
                count_from(seed, "seeds[" + std::to_string(seed_values.size()) + "]"));
          }
          if (seed_values.size() != count) {
            fail_argument("seeds",
                          "must hold as many seeds as cTo (" + std::to_string(count) + ")");
          }
        }
        const auto thread_count = count_from(threads, "threads");
        if (thread_count > static_cast<std::uint64_t>(kMaxSimulationThreads)) {
          fail_argument("threads", "must be <= " + std::to_string(kMaxSimulationThreads) +
                                       " (0: one per core), got " + std::to_string(thread_count));
        }
        std::vector<py::dict> override_dicts;
        if (!overrides.is_none()) {
          if (py::isinstance<py::str>(overrides) || !py::isinstance<py::sequence>(overrides)) {
            fail_type("overrides", "a sequence of dict, one per task", overrides);
          }
          for (const auto& item : py::reinterpret_borrow<py::sequence>(overrides)) {
            if (!py::isinstance<py::dict>(item)) {
              fail_type("overrides", "a sequence of dict of simulate keywords",
                        py::reinterpret_borrow<py::object>(item));
            }
            override_dicts.push_back(py::reinterpret_borrow<py::dict>(item));
          }
          if (override_dicts.size() != count) {
            fail_argument("overrides",
                          "must hold as many dicts as cTo (" + std::to_string(count) + ")");
          }
        }
        // The tasks are converted here, the GIL held, and added to the batch one by one while
        // its worker threads already run those added before: the conversion (~3,000
        // instructions per task) is no longer a serial part ahead of the runs. A conversion error
        // stops the batch (a run in progress finishes first).
        const auto workers = static_cast<int>(thread_count);
        SimulationBatch batch(count, workers);
        if (override_dicts.empty() && count > 0) {
          // The keywords are the same for every task: read them once, then per task only the
          // poses and the seed (reading every keyword of every task on the calling thread, the
          // GIL held, was a serial part of ~7 us per task). The tasks are
          // validated by the batch on its threads.
          auto local = py::reinterpret_steal<py::dict>(PyDict_Copy(kwargs.ptr()));
          if (!kwargs.contains("record_history") || kwargs["record_history"].is_none()) {
            local["record_history"] = false;
          }
          const bool one_goal = py::len(cdTo_list) == 1;
          const Task base =
              make_task(scheme, target, cTo_list[0], cdTo_list[0], local, "cTo[0]", cdTo0_name,
                        /*validate=*/false);
          SimulationOptions task_options = base.options;
          for (std::size_t i = 0; i < count; ++i) {
            SimulationSetup s = base.setup;
            if (i > 0) {
              s.cTo = pose_from_python(cTo_list[i], "cTo[" + std::to_string(i) + "]");
              if (!one_goal) {
                s.cdTo = pose_from_python(cdTo_list[i], "cdTo[" + std::to_string(i) + "]");
              }
            }
            if (!seed_values.empty()) task_options.seed = seed_values[i];
            batch.add(std::move(s), task_options);
          }
        }
        for (std::size_t i = 0; i < count && !(override_dicts.empty()); ++i) {
          // A copy per task: the keywords of one task never leak into the next.
          auto local = py::reinterpret_steal<py::dict>(PyDict_Copy(kwargs.ptr()));
          if (!seed_values.empty()) local["seed"] = seed_values[i];
          if (!override_dicts.empty()) {
            for (const auto& item : override_dicts[i]) local[item.first] = item.second;
          }
          if (!kwargs.contains("record_history") || kwargs["record_history"].is_none()) {
            local["record_history"] = false;
          }
          const std::size_t j = py::len(cdTo_list) == 1 ? 0 : i;
          Task task = make_task(scheme, target, cTo_list[i], cdTo_list[j], local,
                                "cTo[" + std::to_string(i) + "]",
                                cdTo_single ? "cdTo" : "cdTo[" + std::to_string(j) + "]",
                                /*validate=*/false);
          batch.add(std::move(task.setup), task.options);
        }
        std::vector<SimulationResult> results;
        {
          py::gil_scoped_release release;
          results = batch.finish();
        }
        py::dict out;
        py::list statuses;
        py::array_t<bool> converged(count);
        py::array_t<int> iterations(count);
        const char* names[] = {"path_length", "straight_distance", "max_pixel_excursion",
                               "final_translation_error", "final_rotation_error"};
        // Metrics that may not apply: a finite fill (0) and has_<name>, True where it applies
        // (docs/conventions.md, "Missing measurements and metrics that do not apply").
        const char* optional_names[] = {"path_ratio", "min_border_distance",
                                        "min_joint_limit_distance", "time_to_converge"};
        std::vector<py::array_t<double>> columns, optional_columns;
        std::vector<py::array_t<bool>> applies;
        for (std::size_t k = 0; k < std::size(names); ++k) columns.emplace_back(count);
        for (std::size_t k = 0; k < std::size(optional_names); ++k) {
          optional_columns.emplace_back(count);
          applies.emplace_back(count);
        }
        for (std::size_t i = 0; i < count; ++i) {
          const SimulationResult& r = results[i];
          statuses.append(status_name(r.status));
          converged.mutable_at(i) = r.converged();
          iterations.mutable_at(i) = r.iterations;
          const SimulationMetrics& mt = r.metrics;
          const double values[] = {mt.path_length, mt.straight_distance, mt.max_pixel_excursion,
                                   mt.final_translation_error, mt.final_rotation_error};
          const std::optional<double>* optional_values[] = {&mt.path_ratio, &mt.min_border_distance,
                                                            &mt.min_joint_limit_distance,
                                                            &mt.time_to_converge};
          for (std::size_t k = 0; k < std::size(names); ++k) columns[k].mutable_at(i) = values[k];
          for (std::size_t k = 0; k < std::size(optional_names); ++k) {
            optional_columns[k].mutable_at(i) = optional_values[k]->value_or(0.0);
            applies[k].mutable_at(i) = optional_values[k]->has_value();
          }
        }
        out["status"] = statuses;
        out["converged"] = converged;
        out["iterations"] = iterations;
        for (std::size_t k = 0; k < std::size(names); ++k) out[names[k]] = columns[k];
        for (std::size_t k = 0; k < std::size(optional_names); ++k) {
          out[optional_names[k]] = optional_columns[k];
          out[("has_" + std::string(optional_names[k])).c_str()] = applies[k];
        }
        return out;
      },
      py::arg("scheme"), py::arg("target"), py::arg("cTo"), py::arg("cdTo"),
      py::arg("seeds") = py::none(), py::arg("threads") = 0, py::arg("overrides") = py::none(),
      ComposedDoc{signature_line("simulate_many",
                                 std::string(kPositional) +
                                     ", seeds: list[int] | None = None, threads: int = 0, "
                                     "overrides: list[dict] | None = None, *, " +
                                     simulate_keyword_signature(/*record_history=*/false),
                                 "dict") +
                  vs_doc(doc::simulate_many, R"doc(
Parameters
----------
scheme, target : as in `simulate`
cTo : sequence of array_like (4, 4)
    Initial poses, one per task.
cdTo : array_like (4, 4), or sequence of array_like (4, 4)
    Desired poses: one per task, or a single one for all (a (4, 4) pose, or a sequence of
    one).
seeds : sequence of int, optional
    Noise seed per task (default: the `seed` keyword for all).
threads : int, default 0
    Worker threads (0: one per core; at most 4096, and never more than the tasks). Results do
    not depend on it.
overrides : sequence of dict, optional
    One dict per task of `simulate` keywords that replace the call's keywords (and `seeds`)
    for that task only, e.g. a controller_camera or controller_eTc per task.
)doc" + simulate_keyword_entries(/*record_history=*/false) +
                                                 R"doc(
The keywords are those of `simulate`, but record_history defaults to False here.

Returns
-------
dict
    'status' (list of str), 'converged' (bool (N,)), 'iterations' (int (N,)) and every metric
    of SimulationResult.metrics as a float array (N,). A metric that may not apply
    (path_ratio, min_border_distance, min_joint_limit_distance, time_to_converge) is 0.0 where
    it does not apply and comes with ``has_<metric>`` (bool (N,)), True where it does: never
    NaN or inf (docs/conventions.md, "Missing measurements and metrics that do not apply").
)doc")
                      .text});
}

void def_servo_simulation(py::module_& m) {
  py::class_<ServoSimulation> simulation(m, "ServoSimulation",
                                         vs_doc(doc::ServoSimulation::doc, R"doc(
Parameters
----------
scheme, target, cTo, cdTo
    The arguments of `simulate`; its keywords too (see ``__init__``).

Notes
-----
``step()`` runs one control step and returns the status ('running' while it goes on);
``run()`` runs to the end. ``result`` is the SimulationResult so far.
)doc"));
  {
    py::options signatures;
    signatures.disable_function_signatures();
    simulation.def(
        py::init([](const py::object& scheme, const py::object& target, const py::object& cTo,
                    const py::object& cdTo, const py::kwargs& kwargs) {
          Task task = make_task(scheme, target, cTo, cdTo, kwargs, "cTo", "cdTo");
          return std::make_unique<ServoSimulation>(task.setup, task.options);
        }),
        py::arg("scheme"), py::arg("target"), py::arg("cTo"), py::arg("cdTo"),
        ComposedDoc{signature_line("__init__",
                                   "self: visualservo._core.ServoSimulation, " +
                                       std::string(kPositional) + ", *, " +
                                       simulate_keyword_signature(),
                                   "None") +
                    vs_doc(doc::ServoSimulation::ctor, kSimulateSections).text});
  }
  simulation.def("step", &ServoSimulation::step, doc::ServoSimulation::step)
      .def_property_readonly(
          "options", [](const ServoSimulation& s) { return idle(s).options(); },
          doc::ServoSimulation::options)
      .def(
          "run",
          [](ServoSimulation& s) {
            {
              // Claimed while the GIL is held: no reader can start between the release and
              // the first step.
              const ServoSimulation::Claim claim(s);
              py::gil_scoped_release release;
              s.run();
            }
            return std::make_shared<SimulationResult>(s.result());
          },
          doc::ServoSimulation::run)
      .def_property_readonly("status", [](const ServoSimulation& s) { return idle(s).status(); })
      .def_property_readonly(
          "time", [](const ServoSimulation& s) { return idle(s).time(); },
          doc::ServoSimulation::time)
      .def_property_readonly(
          "cTo", [](const ServoSimulation& s) { return idle(s).cTo(); }, doc::ServoSimulation::cTo)
      .def_property_readonly("wTc", [](const ServoSimulation& s) { return idle(s).wTc(); })
      .def_property_readonly(
          "twist", [](const ServoSimulation& s) { return idle(s).twist(); },
          doc::ServoSimulation::twist)
      .def_property_readonly(
          "pixels", [](const ServoSimulation& s) { return Points2(idle(s).measurement().pixels); })
      .def_property_readonly(
          "result",
          [](const ServoSimulation& s) {
            return std::make_shared<SimulationResult>(idle(s).result());
          },
          doc::ServoSimulation::result)
      .def("__repr__", [](const ServoSimulation& s) {
        if (s.claimed_elsewhere()) return std::string("ServoSimulation(running on another thread)");
        return "ServoSimulation(scheme='" + std::string(scheme_name(s.options().servo.scheme)) +
               "', status='" + status_name(s.status()) + "', time=" + std::to_string(s.time()) +
               ")";
      });
}

void def_simulation_options(py::module_& m) {
  py::class_<SimulationOptions> options(m, "SimulationOptions",
                                        vs_doc(doc::SimulationOptions::doc, R"doc(
The options `simulate` takes as keywords, as one value (``ServoSimulation(...).options``): the
fields of `ServoOptions`, then the simulation's own; its field list,
``SimulationOptions.fields()``, gives every keyword's name, default and doc.

Parameters
----------
scheme : str, default 'ibvs'
    A scheme name (see `schemes`).
)doc",
                                               field_doc_entries<SimulationOptions>(), R"doc(
Raises
------
ValueError
    An unknown keyword or scheme, a value out of its range (the message names the field).
)doc"));
  def_options_class(options, "SimulationOptions", &validate_options);
}

void bind_simulation(py::module_& m) {
  def_simulation_options(m);
  def_simulation_result(m);
  def_simulate(m);
  def_servo_simulation(m);
  bind_photometric_simulation(m);
}

}  // namespace visualservo::bindings
