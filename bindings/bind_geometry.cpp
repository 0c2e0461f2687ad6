// Python bindings of cpp/include/visualservo/geometry/*.hpp.

#include "bind_areas.hpp"
#include "casters.hpp"
#include "fast_function.hpp"
#include "visualservo/geometry/exp_twist.hpp"
#include "visualservo/geometry/l_omega.hpp"
#include "visualservo/geometry/pose.hpp"
#include "visualservo/geometry/rotation.hpp"
#include "visualservo/geometry/sinc.hpp"
#include "visualservo/geometry/skew.hpp"
#include "visualservo/geometry/targets.hpp"
#include "visualservo/geometry/twist_transform.hpp"
#include "vs_doc.hpp"

namespace visualservo::bindings {
namespace {

// transform_points written straight into the numpy array it returns.
py::array_t<double> transform_points_to_python(const Pose& aTo,
                                               const Eigen::Ref<const Points3>& points_o) {
  auto [array, view] = new_points_array<Points3>(points_o.rows());
  transform_points(aTo, points_o, view);
  return std::move(array);
}

}  // namespace

void bind_geometry(py::module_& m) {
  m.def("skew", &skew, py::arg("a"), named_errors, vs_doc(doc::skew, R"doc(
Parameters
----------
a : array_like, shape (3,)

Returns
-------
numpy.ndarray, shape (3, 3)
)doc"));
  m.def("vee", &vee, py::arg("S"), named_errors, vs_doc(doc::vee, R"doc(
Parameters
----------
S : array_like, shape (3, 3)

Returns
-------
numpy.ndarray, shape (3,)
)doc"));
  m.def("rotation", &rotation, py::arg("thetau"), named_errors, vs_doc(doc::rotation, R"doc(
Parameters
----------
thetau : array_like, shape (3,)
    Rotation vector u * theta, radians.

Returns
-------
numpy.ndarray, shape (3, 3)
)doc"));
  m.def("thetau", &thetau, py::arg("R"), named_errors, vs_doc(doc::thetau, R"doc(
Parameters
----------
R : array_like, shape (3, 3)
    A rotation matrix (orthonormal, det = +1, within 1e-6).

Returns
-------
numpy.ndarray, shape (3,)
    u * theta, radians.

Raises
------
ValueError
    If R is not a rotation matrix or contains NaN/inf.
)doc"));
  m.def("is_rotation", &is_rotation, py::arg("R"), py::arg("tolerance") = 1e-6, named_errors,
        vs_doc(doc::is_rotation, R"doc(
Parameters
----------
R : array_like, shape (3, 3)
    The matrix to test.
tolerance : float, default 1e-6
    Largest entry of ``|R^t R - I|`` accepted (finite, >= 0).
)doc"));
  m.def("pose", &pose, py::arg("translation"), py::arg("thetau"), named_errors,
        vs_doc(doc::pose, R"doc(
Parameters
----------
translation : array_like, shape (3,)
    a_t_b, metres.
thetau : array_like, shape (3,)
    u * theta of aRb, radians.

Returns
-------
numpy.ndarray, shape (4, 4)
    aTb, with x_a = aRb x_b + a_t_b.
)doc"));
  // The one rigid-transform check of the Python modules (visualservo/_checks.pose): the pose
  // caster's, its errors naming `name` (the caller's argument).
  m.def(
      "_checked_pose",
      [](py::handle T, const std::string& name) {
        return pose_to_python(pose_from_python(T, name));
      },
      py::arg("T"), py::arg("name"),
      "T as a validated (4, 4) pose (the pose caster's check; errors name `name`).");
  m.def("inverse", &inverse, py::arg("T"), named_errors, vs_doc(doc::inverse, R"doc(
Parameters
----------
T : array_like, shape (4, 4)

Returns
-------
numpy.ndarray, shape (4, 4)
)doc"));
  m.def("compose", &compose, py::arg("aTb"), py::arg("bTc"), named_errors,
        vs_doc(doc::compose, R"doc(
Parameters
----------
aTb : array_like, shape (4, 4)
    Pose of frame b in frame a (metres).
bTc : array_like, shape (4, 4)
    Pose of frame c in frame b (metres).
)doc"));
  m.def("pose_vector", &pose_vector, py::arg("T"), named_errors, vs_doc(doc::pose_vector, R"doc(
Parameters
----------
T : array_like, shape (4, 4)
    A pose aTb (metres).
)doc"));
  m.def("exp_twist", &exp_twist, py::arg("twist"), py::arg("dt"), named_errors,
        vs_doc(doc::exp_twist, R"doc(
Parameters
----------
twist : array_like, shape (6,)
    (v, omega): m/s then rad/s, in the moving frame.
dt : float
    Seconds.

Returns
-------
numpy.ndarray, shape (4, 4)
    The displacement cTc' over dt.
)doc"));
  m.def("twist_transform", &twist_transform, py::arg("aTb"), named_errors,
        vs_doc(doc::twist_transform, R"doc(
Parameters
----------
aTb : array_like, shape (4, 4)

Returns
-------
numpy.ndarray, shape (6, 6)
)doc"));
  m.def("l_omega", &l_omega, py::arg("thetau"), named_errors, vs_doc(doc::l_omega, R"doc(
Parameters
----------
thetau : array_like, shape (3,)
    u * theta, radians.

Returns
-------
numpy.ndarray, shape (3, 3)
)doc"));
  m.def("l_omega_inverse", &l_omega_inverse, py::arg("thetau"), named_errors,
        vs_doc(doc::l_omega_inverse, R"doc(
Parameters
----------
thetau : array_like, shape (3,)

Returns
-------
numpy.ndarray, shape (3, 3)
)doc"));
  m.def("sinc", &sinc, py::arg("theta"), vs_doc(doc::sinc, R"doc(
Parameters
----------
theta : float
    Angle, rad.
)doc"));
  m.def("transform_points",
        py::overload_cast<const Pose&, const Eigen::Ref<const Points3>&>(&transform_points),
        py::arg("aTo"), py::arg("points_o"), named_errors, vs_doc(doc::transform_points, R"doc(
Parameters
----------
aTo : array_like, shape (4, 4)
points_o : array_like, shape (n, 3)
    Metres, in frame o.

Returns
-------
numpy.ndarray, shape (n, 3)
)doc"));

  // The per-iteration functions of a Python loop, without pybind11's dispatcher.
  fast_function(m, "inverse", &inverse);
  fast_function(m, "compose", &compose);
  fast_function(m, "exp_twist", &exp_twist);
  fast_function(m, "transform_points", &transform_points_to_python);

  py::module_ targets =
      m.def_submodule("targets", "Point models of targets, centred on their centroid.");
  targets.def("tetrahedron", &tetrahedron, py::arg("edge"), vs_doc(doc::tetrahedron, R"doc(
Parameters
----------
edge : float
    Edge length, metres (> 0).
)doc"));
  targets.def("square", &square, py::arg("side"), py::arg("center") = false,
              vs_doc(doc::square, R"doc(
Parameters
----------
side : float
    Side length, metres (> 0).
center : bool, default False
    Add the origin as a 5th point.
)doc"));
  targets.def("cube", &cube, py::arg("edge"), vs_doc(doc::cube, R"doc(
Parameters
----------
edge : float
    Edge length, metres (> 0).
)doc"));
}

}  // namespace visualservo::bindings
