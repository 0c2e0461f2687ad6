// pickle, copy.copy and copy.deepcopy of the bound value types (bindings/pickling.hpp): each
// type's state with a version tag, read back exactly.

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bind_areas.hpp"
#include "casters.hpp"
#include "pickling.hpp"
#include "visualservo/camera/camera.hpp"
#include "visualservo/camera/pixel_noise.hpp"
#include "visualservo/camera/stereo_rig.hpp"
#include "visualservo/control/adaptive_gain.hpp"
#include "visualservo/servo/scheme.hpp"
#include "visualservo/servo/servo.hpp"

namespace visualservo::bindings {
namespace {

template <class T>
py::class_<T> bound(py::module_& m, const char* name) {
  return py::reinterpret_borrow<py::class_<T>>(m.attr(name));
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
}

}  // namespace visualservo::bindings
