// pickle, copy.copy and copy.deepcopy of the bound value types (bindings/pickling.hpp): each
// type's state with a version tag, read back exactly.

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <vector>

#include "bind_areas.hpp"
#include "casters.hpp"
#include "pickling.hpp"
#include "visualservo/camera/camera.hpp"
#include "visualservo/camera/pixel_noise.hpp"
#include "visualservo/camera/stereo_rig.hpp"
#include "visualservo/camera/textured_plane.hpp"
#include "visualservo/control/adaptive_gain.hpp"
#include "visualservo/control/control_law.hpp"
#include "visualservo/control/robust_weights.hpp"
#include "visualservo/core/enum_names.hpp"
#include "visualservo/estimation/pose_estimate.hpp"
#include "visualservo/estimation/posit.hpp"
#include "visualservo/estimation/stereo_pose.hpp"
#include "visualservo/features/centroid_depth_feature.hpp"
#include "visualservo/features/ellipse_features.hpp"
#include "visualservo/features/image_point_features.hpp"
#include "visualservo/features/line_features.hpp"
#include "visualservo/features/partitioned_ibvs_features.hpp"
#include "visualservo/features/pbvs_camera_pose_features.hpp"
#include "visualservo/features/pbvs_object_pose_features.hpp"
#include "visualservo/features/photometric_features.hpp"
#include "visualservo/features/point_moment_features.hpp"
#include "visualservo/features/points_3d_features.hpp"
#include "visualservo/features/points_with_depth_features.hpp"
#include "visualservo/features/polar_point_features.hpp"
#include "visualservo/features/pose_fp_features.hpp"
#include "visualservo/features/stereo_disparity_features.hpp"
#include "visualservo/features/stereo_image_point_features.hpp"
#include "visualservo/features/two_and_half_d_features.hpp"
#include "visualservo/robots/cartesian_gantry.hpp"
#include "visualservo/robots/eye_in_hand.hpp"
#include "visualservo/robots/free_flying.hpp"
#include "visualservo/robots/pa10_arm.hpp"
#include "visualservo/robots/robot.hpp"
#include "visualservo/servo/scheme.hpp"
#include "visualservo/servo/servo.hpp"
#include "visualservo/simulation/photometric_simulation.hpp"
#include "visualservo/simulation/simulation_result.hpp"
#include "visualservo/simulation/simulation_status.hpp"

namespace visualservo::bindings {
namespace {

template <class T, class... Options>
py::class_<T, Options...> bound(py::module_& m, const char* name) {
  return py::reinterpret_borrow<py::class_<T, Options...>>(m.attr(name));
}

/// The tuple of `payload` with `size` items; ValueError naming `type` otherwise.
py::tuple payload_tuple(const py::object& payload, std::size_t size, const char* type) {
  if (!py::isinstance<py::tuple>(payload) || py::len(payload) != size) {
    throw py::value_error(std::string(type) + ": cannot unpickle this state: not a " + type);
  }
  return payload.cast<py::tuple>();
}

/// Reads a payload's items; a wrong type or value in them is a ValueError naming `type`.
template <class F>
auto reading(const char* type, F&& f) {
  try {
    return f();
  } catch (const py::cast_error& e) {
    throw py::value_error(std::string(type) + ": cannot unpickle this state: damaged (" + e.what() +
                          ")");
  } catch (const std::invalid_argument& e) {
    throw py::value_error(std::string(type) + ": cannot unpickle this state: " + e.what());
  } catch (const py::builtin_exception& e) {  // a str caster's TypeError or ValueError
    throw py::value_error(std::string(type) + ": cannot unpickle this state: damaged (" + e.what() +
                          ")");
  }
}

/// The enum value `obj` (an int) of a name table's; cast_error for any other.
template <class E>
E enum_of(const py::handle& obj) {
  const E value = static_cast<E>(obj.cast<int>());
  if (std::string(enum_name(value)) == "unknown") throw py::cast_error("an unknown enum value");
  return value;
}

Pose pose_of(const py::handle& obj) {
  Pose p;
  p.matrix() = obj.cast<Eigen::Matrix4d>();
  return p;
}

Eigen::Matrix4d matrix_of(const Pose& p) { return p.matrix(); }

py::bytes doubles_bytes(const std::vector<double>& v) {
  return py::bytes(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
}

std::vector<double> doubles_of(const py::handle& obj) {
  if (!py::isinstance<py::bytes>(obj)) throw py::cast_error("not a bytes history");
  const std::string b = obj.cast<std::string>();
  if (b.size() % sizeof(double) != 0) throw py::cast_error("a history of partial doubles");
  std::vector<double> v(b.size() / sizeof(double));
  std::memcpy(v.data(), b.data(), b.size());
  return v;
}

py::tuple limits_payload(const Robot& r) {
  return py::make_tuple(Eigen::VectorXd(r.q()), Eigen::VectorXd(r.lower_limits()),
                        Eigen::VectorXd(r.upper_limits()), Eigen::VectorXd(r.velocity_limits()));
}

JointLimits limits_of(const py::tuple& t) {
  JointLimits l;
  l.lower = t[1].cast<JointVector>();
  l.upper = t[2].cast<JointVector>();
  l.velocity = t[3].cast<JointVector>();
  return l;
}

/// pickle of an arm (CartesianGantry, Pa10Arm): its joint positions and limits.
template <class Arm, class Base>
void def_arm_pickle(py::module_& m, const char* name) {
  auto c = bound<Arm, Base>(m, name);
  c.def(py::pickle([](const Arm& r) { return versioned_state(limits_payload(r)); },
                   [name](const py::object& state) {
                     const py::tuple t = payload_tuple(state_payload(state, name), 4, name);
                     return reading(name,
                                    [&] { return Arm(limits_of(t), t[0].cast<JointVector>()); });
                   }));
}

py::tuple camera_payload(const Camera& c) {
  return py::make_tuple(c.fx(), c.fy(), c.cx(), c.cy(), c.skew(), c.width(), c.height(),
                        Eigen::VectorXd(c.distortion()));
}

Camera camera_of(const py::object& payload, const char* type) {
  if (!py::isinstance<py::tuple>(payload) || py::len(payload) != 8) {
    throw py::value_error(std::string(type) + ": cannot unpickle this state: not a camera");
  }
  const auto t = payload.cast<py::tuple>();
  return Camera(t[0].cast<double>(), t[1].cast<double>(), t[2].cast<double>(), t[3].cast<double>(),
                t[4].cast<double>(), t[5].cast<int>(), t[6].cast<int>(),
                t[7].cast<Eigen::VectorXd>());
}

// --- Values replayed from their calls (pickling.hpp): the constructor's arguments (read from
// the value's properties), settings made after construction, the desired call and the last
// update, rebuilt by _replay.

struct ReplaySpec {
  std::vector<const char*> ctor;  // the properties that are the constructor's arguments
  // Settings made after construction (ControlLaw's saturation, eTc, M-estimator): read, applied.
  std::function<py::tuple(const py::object&)> settings;
  std::function<void(const py::object&, const py::tuple&)> apply;
};

std::map<std::string, ReplaySpec>& replay_specs() {
  static std::map<std::string, ReplaySpec> specs;
  return specs;
}

[[noreturn]] void refuse(const std::string& type, const std::string& why) {
  throw py::value_error(type + ": cannot unpickle this state: " + why);
}

/// Replays `call` ((name, args) or None) on `obj`: only a method of its own whose name starts
/// with `prefix` (set_desired..., update..., compute...).
void replay_call(const py::object& obj, const py::handle& call, const std::string& type,
                 const char* const* prefixes) {
  if (call.is_none()) return;
  if (!py::isinstance<py::tuple>(call) || py::len(call) != 2 ||
      !py::isinstance<py::str>(call[py::int_(0)]) ||
      !py::isinstance<py::tuple>(call[py::int_(1)])) {
    refuse(type, "not a recorded call");
  }
  const std::string name = call[py::int_(0)].cast<std::string>();
  bool allowed = false;
  for (const char* const* p = prefixes; *p; ++p) allowed |= name.rfind(*p, 0) == 0;
  if (!allowed || !py::hasattr(py::type::handle_of(obj), name.c_str())) {
    refuse(type, "no method '" + name + "' to replay");
  }
  obj.attr(name.c_str())(*call[py::int_(1)]);
}

/// The value of `name` (of the Python subclass `cls` of it, if not None) that `state` holds.
py::object rebuild_replayed(const std::string& name, const py::object& state,
                            const py::object& cls) {
  const auto it = replay_specs().find(name);
  if (it == replay_specs().end()) refuse(name, "not a value visualservo rebuilds");
  const ReplaySpec& spec = it->second;
  const py::tuple p = payload_tuple(state_payload(state, name.c_str()), 4, name.c_str());
  try {
    if (!py::isinstance<py::tuple>(p[0]) || py::len(p[0]) != spec.ctor.size()) {
      refuse(name, "not its constructor's arguments");
    }
    const py::object base = py::module_::import("visualservo._core").attr(name.c_str());
    py::object obj;
    if (cls.is_none()) {
      obj = base(*p[0]);
    } else {
      if (!py::isinstance<py::type>(cls) ||
          !PyType_IsSubtype(reinterpret_cast<PyTypeObject*>(cls.ptr()),
                            reinterpret_cast<PyTypeObject*>(base.ptr()))) {
        refuse(name, "not a class derived from " + name);
      }
      obj = cls.attr("__new__")(cls);
      base.attr("__init__")(obj, *p[0]);
    }
    if (spec.apply) {
      if (!py::isinstance<py::tuple>(p[1])) refuse(name, "not its settings");
      spec.apply(obj, p[1].cast<py::tuple>());
    }
    static const char* const desired[] = {"set_desired", nullptr};
    static const char* const update[] = {"update", "compute", nullptr};
    replay_call(obj, p[2], name, desired);
    replay_call(obj, p[3], name, update);
    return obj;
  } catch (const py::error_already_set& e) {
    refuse(name, std::string("damaged (") + e.what() + ")");
  } catch (const py::cast_error& e) {
    refuse(name, std::string("damaged (") + e.what() + ")");
  }
}

/// pickle (by replay), copy.copy and copy.deepcopy (the C++ copy, with its calls) of `T`.
template <class T, class... Options>
void def_replayed(py::module_& m, const char* name, ReplaySpec spec) {
  replay_specs()[name] = spec;
  auto c = bound<T, Options...>(m, name);
  // The state of `self`; a Python subclass adds its class and its own __dict__ entries.
  const auto state_of = [name](const py::object& self) {
    const ReplaySpec& spec = replay_specs().at(name);
    py::tuple ctor(spec.ctor.size());
    for (std::size_t i = 0; i < spec.ctor.size(); ++i) ctor[i] = self.attr(spec.ctor[i]);
    const py::tuple calls = recorded_calls(self);
    const py::object settings = spec.settings ? py::object(spec.settings(self)) : py::none();
    return versioned_state(py::make_tuple(ctor, settings, calls[0], calls[1]));
  };
  const auto own_dict = [](const py::object& self) {
    py::dict out = instance_dict(self).attr("copy")();
    if (out.contains(kCallsKey)) out.attr("pop")(kCallsKey);
    return out;
  };
  c.def("__reduce__", [name, state_of, own_dict](const py::object& self) -> py::tuple {
    const py::object rebuild = py::module_::import("visualservo._core").attr("_replay");
    if (py::type::handle_of(self).is(py::type::of<T>())) {
      return py::make_tuple(rebuild, py::make_tuple(name, state_of(self)));
    }
    return py::make_tuple(rebuild, py::make_tuple(name, state_of(self), py::type::handle_of(self)),
                          own_dict(self));
  });
  // The C++ copy with its calls; a Python subclass's copy is rebuilt (its class kept), its own
  // __dict__ entries deep-copied.
  const auto copy = [name, state_of, own_dict](const py::object& self, const py::object& memo) {
    if (!py::type::handle_of(self).is(py::type::of<T>())) {
      py::object out = rebuild_replayed(
          name, state_of(self), py::reinterpret_borrow<py::object>(py::type::handle_of(self)));
      const py::object entries =
          memo.is_none() ? py::object(own_dict(self))
                         : py::module_::import("copy").attr("deepcopy")(own_dict(self), memo);
      instance_dict(out).attr("update")(entries);
      return out;
    }
    py::object out = py::cast(T(self.cast<const T&>()));
    const py::tuple calls = recorded_calls(self);
    set_calls(instance_dict(out), calls[0], calls[1]);
    return out;
  };
  c.def("__copy__", [copy](const py::object& self) { return copy(self, py::none()); });
  c.def("__deepcopy__", copy, py::arg("memo"));
}

// --- Result structs: their fields in order, each as Python shows it.

struct FieldWriter {
  py::list out;
  template <class V>
  void operator()(const V& v) {
    if constexpr (std::is_same_v<V, Pose>) {
      out.append(py::cast(matrix_of(v)));
    } else if constexpr (std::is_same_v<V, Eigen::Array<bool, 6, 1>>) {
      py::tuple t(6);
      for (int i = 0; i < 6; ++i) t[i] = py::bool_(v(i));
      out.append(t);
    } else {
      out.append(py::cast(v));
    }
  }
};

struct FieldReader {
  py::tuple in;
  std::size_t i = 0;
  template <class V>
  void operator()(V& v) {
    const py::handle item = in[i++];
    if constexpr (std::is_same_v<V, Pose>) {
      v = pose_of(item);
    } else if constexpr (std::is_same_v<V, Eigen::Array<bool, 6, 1>>) {
      const auto b = item.cast<std::vector<bool>>();
      if (b.size() != 6) throw std::invalid_argument("not 6 joints");
      for (int k = 0; k < 6; ++k) v(k) = b[k];
    } else if constexpr (std::is_same_v<V, double>) {
      if (!py::isinstance<py::float_>(item) && !py::isinstance<py::int_>(item)) {
        throw py::cast_error("not a float");
      }
      v = item.cast<double>();
    } else if constexpr (std::is_same_v<V, bool>) {
      if (!py::isinstance<py::bool_>(item)) throw py::cast_error("not a bool");
      v = item.cast<bool>();
    } else {
      v = item.cast<V>();
    }
  }
};

struct FieldCounter {
  std::size_t n = 0;
  template <class V>
  void operator()(const V&) {
    ++n;
  }
};

template <class V, class S>
void struct_fields(V& v, S& o, ControlOutput*) {
  v(o.twist), v(o.twist_e), v(o.status), v(o.condition_number), v(o.used_svd), v(o.rank), v(o.gain),
      v(o.error_norm), v(o.saturation_scale);
}
template <class V, class S>
void struct_fields(V& v, S& o, PoseCandidate*) {
  v(o.cTo), v(o.reprojection_rms);
}
template <class V, class S>
void struct_fields(V& v, S& o, PoseEstimate*) {
  v(o.cTo), v(o.iterations), v(o.refinement_iterations), v(o.reprojection_rms), v(o.status),
      v(o.coplanar), v(o.candidates[0].cTo), v(o.candidates[0].reprojection_rms),
      v(o.candidates[1].cTo), v(o.candidates[1].reprojection_rms), v(o.candidate_count);
}
template <class V, class S>
void struct_fields(V& v, S& o, StereoPoseEstimate*) {
  v(o.cTo), v(o.points_c), v(o.residual_rms), v(o.reprojection_rms), v(o.status),
      v(o.refinement_iterations);
}
template <class V, class S>
void struct_fields(V& v, S& o, PhotometricResult*) {
  v(o.status), v(o.iterations), v(o.translation_error), v(o.rotation_error), v(o.corner_error_px),
      v(o.cost), v(o.cTo), v(o.cost_history), v(o.twists), v(o.positions);
}
template <class V, class S>
void struct_fields(V& v, S& o, InverseKinematicsResult*) {
  v(o.q), v(o.converged), v(o.iterations), v(o.position_error), v(o.rotation_error);
}
template <class V, class S>
void struct_fields(V& v, S& o, JointVelocities*) {
  v(o.qdot), v(o.achieved_twist), v(o.manipulability), v(o.min_singular_value),
      v(o.condition_number), v(o.damping), v(o.singular), v(o.velocity_scale),
      v(o.velocity_limited);
}
template <class V, class S>
void struct_fields(V& v, S& o, JointLimits*) {
  v(o.lower), v(o.upper), v(o.velocity);
}
template <class V, class S>
void struct_fields(V& v, S& o, StepResult*) {
  v(o.limit_reached), v(o.joint), v(o.clamped), v(o.velocity_scale);
}

/// The checks a read struct passes beyond its fields' types (its counts in range).
void check_struct(const PoseEstimate& e) {
  if (e.candidate_count < 0 || e.candidate_count > 2) {
    throw std::invalid_argument("a candidate count out of [0, 2]");
  }
}
void check_struct(const StepResult& s) {
  if (s.joint < -1 || s.joint > 5) throw std::invalid_argument("a joint index out of [-1, 5]");
}
void check_struct(const JointLimits& l) { validate_joint_limits(l); }
template <class S>
void check_struct(const S&) {}

/// pickle (its fields), copy.copy and copy.deepcopy of the result struct `S`.
template <class S, class... Options>
void def_struct_pickle(py::module_& m, const char* name) {
  auto c = bound<S, Options...>(m, name);
  c.def(py::pickle(
      [](const S& o) {
        FieldWriter w;
        struct_fields(w, o, static_cast<S*>(nullptr));
        return versioned_state(py::tuple(w.out));
      },
      [name](const py::object& state) {
        FieldCounter n;
        const S defaults{};
        struct_fields(n, defaults, static_cast<S*>(nullptr));
        const py::tuple t = payload_tuple(state_payload(state, name), n.n, name);
        try {
          S o{};
          FieldReader r{t};
          struct_fields(r, o, static_cast<S*>(nullptr));
          check_struct(o);
          return o;
        } catch (const py::error_already_set& e) {
          refuse(name, std::string("damaged (") + e.what() + ")");
        } catch (const std::exception& e) {
          refuse(name, std::string("damaged (") + e.what() + ")");
        }
      }));
  def_copy(c);
}
}  // namespace

void bind_pickling(py::module_& m) {
  {
    auto c = bound<Camera>(m, "Camera");
    c.def(py::pickle([](const Camera& cam) { return versioned_state(camera_payload(cam)); },
                     [](const py::object& state) {
                       return camera_of(state_payload(state, "Camera"), "Camera");
                     }));
    def_copy(c);
  }
  {
    auto c = bound<StereoRig>(m, "StereoRig");
    c.def(py::pickle(
        [](const StereoRig& rig) {
          return versioned_state(py::make_tuple(camera_payload(rig.camera()), rig.baseline()));
        },
        [](const py::object& state) {
          const py::object p = state_payload(state, "StereoRig");
          if (!py::isinstance<py::tuple>(p) || py::len(p) != 2) {
            throw py::value_error("StereoRig: cannot unpickle this state: not a rig");
          }
          return StereoRig(camera_of(p[py::int_(0)], "StereoRig"), p[py::int_(1)].cast<double>());
        }));
    def_copy(c);
  }
  {
    // The generator's state too: the copy draws the same noise as the original from now on.
    auto c = bound<PixelNoise>(m, "PixelNoise");
    c.def(py::pickle([](const PixelNoise& n) { return versioned_state(raw_bytes(n)); },
                     [](const py::object& state) {
                       return from_raw_bytes<PixelNoise>(state_payload(state, "PixelNoise"),
                                                         "PixelNoise");
                     }));
    def_copy(c);
  }
  {
    auto c = bound<AdaptiveGain>(m, "AdaptiveGain");
    c.def(py::pickle([](const AdaptiveGain& g) { return versioned_state(raw_bytes(g)); },
                     [](const py::object& state) {
                       return from_raw_bytes<AdaptiveGain>(state_payload(state, "AdaptiveGain"),
                                                           "AdaptiveGain");
                     }));
    def_copy(c);
  }
  {
    auto c = bound<JointLimitAvoidance>(m, "JointLimitAvoidance");
    c.def(py::pickle([](const JointLimitAvoidance& a) { return versioned_state(raw_bytes(a)); },
                     [](const py::object& state) {
                       return from_raw_bytes<JointLimitAvoidance>(
                           state_payload(state, "JointLimitAvoidance"), "JointLimitAvoidance");
                     }));
    def_copy(c);
  }
  {
    auto c = bound<ServoOutput>(m, "ServoOutput");
    c.def(py::pickle(
        [](const ServoOutput& o) {
          py::tuple arrays = py::make_tuple(Eigen::VectorXd(o.twist), Eigen::VectorXd(o.twist_e),
                                            o.error, Eigen::MatrixXd(o.interaction_matrix), o.qdot,
                                            o.qdot_secondary, o.weights);
          py::tuple scalars =
              py::make_tuple(static_cast<int>(o.status), o.error_norm, o.gain, o.condition_number,
                             o.rank, o.saturation_scale, static_cast<int>(o.control_status),
                             o.norm_weight, o.time, o.has_time, o.matched_points);
          return versioned_state(py::make_tuple(arrays, scalars));
        },
        [](const py::object& state) {
          const py::object p = state_payload(state, "ServoOutput");
          if (!py::isinstance<py::tuple>(p) || py::len(p) != 2) {
            throw py::value_error("ServoOutput: cannot unpickle this state: not an output");
          }
          const auto a = p[py::int_(0)].cast<py::tuple>();
          const auto s = p[py::int_(1)].cast<py::tuple>();
          if (py::len(a) != 7 || py::len(s) != 11) {
            throw py::value_error("ServoOutput: cannot unpickle this state: not an output");
          }
          ServoOutput o;
          const Eigen::VectorXd twist = a[0].cast<Eigen::VectorXd>();
          const Eigen::VectorXd twist_e = a[1].cast<Eigen::VectorXd>();
          const Eigen::MatrixXd L = a[3].cast<Eigen::MatrixXd>();
          if (twist.size() != 6 || twist_e.size() != 6 || L.cols() != 6) {
            throw py::value_error("ServoOutput: cannot unpickle this state: wrong shapes");
          }
          o.twist = twist;
          o.twist_e = twist_e;
          o.error = a[2].cast<Eigen::VectorXd>();
          o.interaction_matrix = L;
          o.qdot = a[4].cast<Eigen::VectorXd>();
          o.qdot_secondary = a[5].cast<Eigen::VectorXd>();
          o.status = static_cast<ServoStatus>(s[0].cast<int>());
          o.error_norm = s[1].cast<double>();
          o.gain = s[2].cast<double>();
          o.condition_number = s[3].cast<double>();
          o.rank = s[4].cast<int>();
          o.saturation_scale = s[5].cast<double>();
          o.control_status = static_cast<ControlStatus>(s[6].cast<int>());
          o.norm_weight = s[7].cast<double>();
          o.time = s[8].cast<double>();
          o.has_time = s[9].cast<bool>();
          o.weights = a[6].cast<Eigen::VectorXd>();
          o.matched_points = s[10].cast<int>();
          return o;
        }));
    def_copy(c);
  }
  {
    auto c = bound<TexturedPlane>(m, "TexturedPlane");
    c.def(py::pickle(
        [](const TexturedPlane& p) {
          return versioned_state(
              py::make_tuple(Eigen::MatrixXd(p.texture()), p.width(), p.height(), p.background()));
        },
        [](const py::object& state) {
          const py::tuple t =
              payload_tuple(state_payload(state, "TexturedPlane"), 4, "TexturedPlane");
          return reading("TexturedPlane", [&] {
            return TexturedPlane(GrayImage(t[0].cast<Eigen::MatrixXd>()), t[1].cast<double>(),
                                 t[2].cast<double>(), t[3].cast<double>());
          });
        }));
    def_copy(c);
  }
  {
    auto c = bound<CentroidDepthFeature>(m, "CentroidDepthFeature");
    c.def(py::pickle(
        [](const CentroidDepthFeature& f) {
          const bool value = f.has_value();
          return versioned_state(py::make_tuple(
              f.has_desired() ? f.desired() : Eigen::VectorXd(),
              value ? f.value() : Eigen::VectorXd(), value ? f.error() : Eigen::VectorXd(),
              value ? Eigen::MatrixXd(f.interaction_matrix()) : Eigen::MatrixXd(0, 6)));
        },
        [](const py::object& state) {
          const char* type = "CentroidDepthFeature";
          const py::tuple t = payload_tuple(state_payload(state, type), 4, type);
          return reading(type, [&] {
            CentroidDepthFeature f;
            f.restore(t[0].cast<Eigen::VectorXd>(), t[1].cast<Eigen::VectorXd>(),
                      t[2].cast<Eigen::VectorXd>(), t[3].cast<Eigen::MatrixXd>());
            return f;
          });
        }));
    def_copy(c);
  }
  // The feature families, ControlLaw and RobustWeights: replayed from their calls.
  const ReplaySpec camera_spec{{"camera"}, nullptr, nullptr};
  const ReplaySpec camera_choice_spec{{"camera", "interaction"}, nullptr, nullptr};
  const ReplaySpec choice_spec{{"interaction"}, nullptr, nullptr};
  const ReplaySpec pose_spec{{"dTo"}, nullptr, nullptr};
  def_replayed<ImagePointFeatures, FeatureBase>(m, "ImagePointFeatures", camera_choice_spec);
  def_replayed<PolarPointFeatures, FeatureBase>(m, "PolarPointFeatures", camera_choice_spec);
  def_replayed<PointsWithDepthFeatures, LinearPointFeatures>(m, "PointsWithDepthFeatures",
                                                             camera_spec);
  def_replayed<Points3DFeatures, LinearPointFeatures>(m, "Points3DFeatures", camera_spec);
  def_replayed<PartitionedIbvsFeatures, FeatureBase>(m, "PartitionedIbvsFeatures", camera_spec);
  def_replayed<PointMomentFeatures, FeatureBase>(
      m, "PointMomentFeatures",
      ReplaySpec{{"camera", "orientation", "invariants"}, nullptr, nullptr});
  def_replayed<LineFeatures, FeatureBase>(m, "LineFeatures", choice_spec);
  def_replayed<EllipseFeatures, FeatureBase>(m, "EllipseFeatures", choice_spec);
  def_replayed<PbvsCameraPoseFeatures, PoseFeatureBase>(m, "PbvsCameraPoseFeatures", pose_spec);
  def_replayed<PbvsObjectPoseFeatures, PoseFeatureBase>(m, "PbvsObjectPoseFeatures", pose_spec);
  def_replayed<PoseFpFeatures, PoseFeatureBase>(m, "PoseFpFeatures", pose_spec);
  def_replayed<TwoAndHalfDFeatures, PoseFeatureBase>(
      m, "TwoAndHalfDFeatures", ReplaySpec{{"dTo", "reference_o"}, nullptr, nullptr});
  def_replayed<StereoDisparityFeatures, LinearPointFeatures>(m, "StereoDisparityFeatures",
                                                             ReplaySpec{{"rig"}, nullptr, nullptr});
  def_replayed<StereoImagePointFeatures, FeatureBase>(
      m, "StereoImagePointFeatures", ReplaySpec{{"rig", "interaction"}, nullptr, nullptr});
  def_replayed<PhotometricFeatures, FeatureBase>(
      m, "PhotometricFeatures", ReplaySpec{{"camera", "border", "interaction"}, nullptr, nullptr});
  def_replayed<RobustWeights>(m, "RobustWeights",
                              ReplaySpec{{"kind", "tuning", "min_scale"}, nullptr, nullptr});
  def_replayed<ControlLaw>(
      m, "ControlLaw",
      ReplaySpec{
          {"gain", "singular_threshold", "condition_limit"},
          [](const py::object& law) {
            const py::object robust = law.attr("robust");
            return py::make_tuple(law.attr("max_linear_speed"), law.attr("max_angular_speed"),
                                  law.attr("eTc"), robust.attr("kind"), robust.attr("tuning"),
                                  robust.attr("min_scale"));
          },
          [](const py::object& law, const py::tuple& t) {
            if (py::len(t) != 6) refuse("ControlLaw", "not its settings");
            law.attr("set_saturation")(t[0], t[1]);
            law.attr("eTc") = t[2];
            law.attr("robust") =
                py::module_::import("visualservo._core").attr("RobustWeights")(t[3], t[4], t[5]);
          }});
  m.def("_replay", &rebuild_replayed, py::arg("name"), py::arg("state"),
        py::arg("cls") = py::none(),
        "Rebuilds a pickled value from its constructor's arguments and recorded calls.");
  {
    // A solver is its model points and its model kind (the planarity tolerance only chose it).
    auto c = bound<Posit>(m, "Posit");
    c.def(py::pickle(
        [](const Posit& p) {
          return versioned_state(py::make_tuple(Points3(p.object_points()), p.kind()));
        },
        [](const py::object& state) {
          const py::tuple t = payload_tuple(state_payload(state, "Posit"), 2, "Posit");
          return reading("Posit", [&] {
            const Points3 points = t[0].cast<Points3>();
            const ModelKind kind = t[1].cast<ModelKind>();
            Posit p = kind == ModelKind::kNonCoplanar ? Posit(points, PositMethod::kNonCoplanar)
                      : kind == ModelKind::kCoplanar
                          ? Posit(points, PositMethod::kCoplanar, std::nextafter(1.0, 0.0))
                          : Posit(points, PositMethod::kAuto, 0.0);
            if (p.kind() != kind) throw std::invalid_argument("a model of another kind");
            return p;
          });
        }));
    def_copy(c);
  }
  def_struct_pickle<ControlOutput>(m, "ControlOutput");
  def_struct_pickle<PoseCandidate>(m, "PoseCandidate");
  def_struct_pickle<PoseEstimate>(m, "PoseEstimate");
  def_struct_pickle<StereoPoseEstimate>(m, "StereoPoseEstimate");
  def_struct_pickle<PhotometricResult>(m, "PhotometricResult");
  def_struct_pickle<InverseKinematicsResult>(m, "InverseKinematicsResult");
  def_struct_pickle<JointVelocities>(m, "JointVelocities");
  def_struct_pickle<JointLimits>(m, "JointLimits");
  def_struct_pickle<StepResult>(m, "StepResult");
  def_arm_pickle<CartesianGantry, Robot>(m, "CartesianGantry");
  def_arm_pickle<Pa10Arm, Robot>(m, "Pa10Arm");
  {
    auto c = bound<FreeFlyingCamera, Robot>(m, "FreeFlyingCamera");
    c.def(py::pickle(
        [](const FreeFlyingCamera& r) {
          return versioned_state(
              py::make_tuple(matrix_of(r.bTe()), Eigen::VectorXd(r.velocity_limits())));
        },
        [](const py::object& state) {
          const char* type = "FreeFlyingCamera";
          const py::tuple t = payload_tuple(state_payload(state, type), 2, type);
          return reading(type,
                         [&] { return FreeFlyingCamera(pose_of(t[0]), t[1].cast<JointVector>()); });
        }));
  }
  {
    auto c = bound<EyeInHand>(m, "EyeInHand");
    c.def(
        py::pickle([](const EyeInHand& e) { return versioned_state(py::cast(matrix_of(e.eTc()))); },
                   [](const py::object& state) {
                     const py::object p = state_payload(state, "EyeInHand");
                     return reading("EyeInHand", [&] { return EyeInHand(pose_of(p)); });
                   }));
    def_copy(c);
  }
  {
    auto c = bound<SimulationResult, std::shared_ptr<SimulationResult>>(m, "SimulationResult");
    c.def(py::pickle(
        [](const SimulationResult& r) {
          const SimulationMetrics& k = r.metrics;
          py::tuple scalars =
              py::make_tuple(static_cast<int>(r.scheme), static_cast<int>(r.status), r.iterations,
                             r.samples, r.points, r.feature_dimension, r.stereo, r.has_robot,
                             r.image_width, r.image_height, r.joint_lower, r.joint_upper);
          py::tuple metrics = py::make_tuple(k.path_length, k.straight_distance, k.path_ratio,
                                             k.max_pixel_excursion, k.min_border_distance,
                                             k.min_joint_limit_distance, k.time_to_converge,
                                             k.final_translation_error, k.final_rotation_error);
          py::tuple history = py::make_tuple(
              doubles_bytes(r.t), doubles_bytes(r.cTo), doubles_bytes(r.wTc), doubles_bytes(r.wTe),
              doubles_bytes(r.pixels), doubles_bytes(r.pixels_right), doubles_bytes(r.features),
              doubles_bytes(r.error), doubles_bytes(r.velocity), doubles_bytes(r.q),
              doubles_bytes(r.condition));
          return versioned_state(py::make_tuple(scalars, metrics, history));
        },
        [](const py::object& state) {
          const char* type = "SimulationResult";
          const py::tuple p = payload_tuple(state_payload(state, type), 3, type);
          return reading(type, [&] {
            const py::tuple s = payload_tuple(p[0], 12, type);
            const py::tuple k = payload_tuple(p[1], 9, type);
            const py::tuple h = payload_tuple(p[2], 11, type);
            auto r = std::make_shared<SimulationResult>();
            r->scheme = enum_of<Scheme>(s[0]);
            r->status = enum_of<SimulationStatus>(s[1]);
            r->iterations = s[2].cast<int>();
            r->samples = s[3].cast<int>();
            r->points = s[4].cast<int>();
            r->feature_dimension = s[5].cast<int>();
            r->stereo = s[6].cast<bool>();
            r->has_robot = s[7].cast<bool>();
            r->image_width = s[8].cast<int>();
            r->image_height = s[9].cast<int>();
            r->joint_lower = s[10].cast<std::vector<double>>();
            r->joint_upper = s[11].cast<std::vector<double>>();
            SimulationMetrics& mt = r->metrics;
            mt.path_length = k[0].cast<double>();
            mt.straight_distance = k[1].cast<double>();
            mt.path_ratio = k[2].cast<std::optional<double>>();
            mt.max_pixel_excursion = k[3].cast<double>();
            mt.min_border_distance = k[4].cast<std::optional<double>>();
            mt.min_joint_limit_distance = k[5].cast<std::optional<double>>();
            mt.time_to_converge = k[6].cast<std::optional<double>>();
            mt.final_translation_error = k[7].cast<double>();
            mt.final_rotation_error = k[8].cast<double>();
            std::vector<double>* fields[] = {
                &r->t,        &r->cTo,   &r->wTc,      &r->wTe, &r->pixels,   &r->pixels_right,
                &r->features, &r->error, &r->velocity, &r->q,   &r->condition};
            for (std::size_t i = 0; i < 11; ++i) *fields[i] = doubles_of(h[i]);
            const std::size_t n = static_cast<std::size_t>(r->samples);
            const std::size_t m = static_cast<std::size_t>(r->feature_dimension);
            if (r->samples < 0 || r->t.size() != n || r->cTo.size() != 16 * n ||
                r->velocity.size() != 6 * n || r->error.size() != m * n ||
                r->features.size() != m * n || r->condition.size() != n) {
              throw std::invalid_argument("its histories disagree with its sample count");
            }
            return r;
          });
        }));
  }
}

}  // namespace visualservo::bindings
