// Python bindings of cpp/include/visualservo/estimation/*.hpp.

#include <pybind11/stl.h>

#include <sstream>
#include <string>

#include "bind_areas.hpp"
#include "casters.hpp"
#include "integer_caster.hpp"
#include "visualservo/core/checks.hpp"
#include "visualservo/estimation/point_depths.hpp"
#include "visualservo/estimation/pose_estimate.hpp"
#include "visualservo/estimation/posit.hpp"
#include "visualservo/estimation/refine_pose.hpp"
#include "visualservo/estimation/reprojection_error.hpp"
#include "visualservo/estimation/rigid_pose.hpp"
#include "visualservo/estimation/rvec_tvec.hpp"
#include "visualservo/estimation/stereo_pose.hpp"
#include "visualservo/geometry/rotation.hpp"
#include "vs_doc.hpp"

namespace visualservo::bindings {
namespace {

/// A 3-vector from an array of any shape with 3 elements ((3,), (3, 1), (1, 3)), as OpenCV
/// returns rvec and tvec with shape (3, 1).
Eigen::Vector3d as_any_vector3(const py::handle& obj) {
  const std::string name = ArgumentNames::claim(obj);
  const auto a = real_array(obj, name);
  if (a.size() != 3 || a.ndim() > 2) {
    throw py::value_error(name + ": expected 3 elements, shape (3,) or (3, 1), got shape " +
                          shape_text(a));
  }
  return Eigen::Map<const Eigen::Vector3d>(a.data());
}

PositOptions make_options(int max_iterations, double tolerance, bool refine,
                          int refine_max_iterations, double refine_tolerance) {
  PositOptions o;
  o.max_iterations = max_iterations;
  o.tolerance = tolerance;
  o.refine = refine;
  o.refine_options.max_iterations = refine_max_iterations;
  o.refine_options.tolerance = refine_tolerance;
  return o;
}

const Camera& as_camera(const py::object& obj) {
  if (!py::isinstance<Camera>(obj)) {
    throw py::type_error("camera: must be a Camera, got " +
                         std::string(py::str(py::type::handle_of(obj).attr("__name__"))));
  }
  return obj.cast<const Camera&>();
}

const std::string kPositDefaultsDoc =
    std::string(R"doc(
max_iterations : int, default 100
)doc") +
    vs_entry(doc::PositOptions::max_iterations) + R"doc(tolerance : float, default 1e-6
)doc" +
    vs_entry(doc::PositOptions::tolerance) +
    R"doc(    Noise-free data then give the exact perspective pose to about this accuracy.
refine : bool, default False
)doc" +
    vs_entry(doc::PositOptions::refine) + R"doc(refine_max_iterations : int, default 20
refine_tolerance : float, default 1e-8
    Step size ``|omega| + |v| / mean depth`` below which the refinement stops.
)doc";

void def_pose_candidate(py::module_& m) {
  py::class_<PoseCandidate>(m, "PoseCandidate", doc::PoseCandidate::doc)
      .def_readonly("cTo", &PoseCandidate::cTo, doc::PoseCandidate::cTo)
      .def_readonly("reprojection_rms", &PoseCandidate::reprojection_rms,
                    doc::PoseCandidate::reprojection_rms)
      .def("__repr__", [](const PoseCandidate& c) {
        const Eigen::Vector3d t = c.cTo.translation();
        const Eigen::Vector3d tu = thetau_unchecked(c.cTo.linear());
        std::ostringstream os;
        os << "PoseCandidate(t=[" << t.x() << ", " << t.y() << ", " << t.z() << "], thetau=["
           << tu.x() << ", " << tu.y() << ", " << tu.z()
           << "], reprojection_rms=" << c.reprojection_rms << ")";
        return os.str();
      });
}

void def_pose_estimate(py::module_& m) {
  py::class_<PoseEstimate>(m, "PoseEstimate", vs_doc(doc::PoseEstimate::doc, R"doc(
Attributes
----------
cTo : numpy.ndarray, shape (4, 4)
iterations : int
    POSIT iterations (refine_pose: Levenberg-Marquardt iterations).
refinement_iterations : int
reprojection_rms : float
    ``sqrt(mean_i |projected_i - measured_i|^2)``, pixels; always finite: 1e300 when cTo puts a
    point at or behind the camera (status 'behind_camera') or there is no pose ('degenerate').
status : str
    'converged', 'max_iterations', 'behind_camera', 'degenerate', 'diverged' or
    'spurious_fixed_point' (see Posit).
converged : bool
    status == 'converged'.
coplanar : bool
    True if coplanar POSIT produced the pose.
candidates : list of PoseCandidate
    Best first; coplanar POSIT gives up to two (both branches, in front of the camera).
)doc"))
      .def_readonly("cTo", &PoseEstimate::cTo, doc::PoseEstimate::cTo)
      .def_readonly("iterations", &PoseEstimate::iterations, doc::PoseEstimate::iterations)
      .def_readonly("refinement_iterations", &PoseEstimate::refinement_iterations,
                    doc::PoseEstimate::refinement_iterations)
      .def_readonly("reprojection_rms", &PoseEstimate::reprojection_rms,
                    doc::PoseEstimate::reprojection_rms)
      .def_readonly("status", &PoseEstimate::status)
      .def_property_readonly("converged", &PoseEstimate::converged)
      .def_readonly("coplanar", &PoseEstimate::coplanar, doc::PoseEstimate::coplanar)
      .def_property_readonly(
          "candidates",
          [](const PoseEstimate& e) {
            py::list out;
            for (int c = 0; c < e.candidate_count; ++c) {
              out.append(py::cast(e.candidates[c]));
            }
            return out;
          },
          doc::PoseEstimate::candidates)
      .def("__repr__", &PoseEstimate::repr);
}

void def_posit(py::module_& m) {
  py::class_<Posit>(m, "Posit", vs_doc(doc::Posit::doc, R"doc(
Parameters
----------
object_points : array_like, shape (n, 3)
    Model points in the object frame, metres, n >= 4, not collinear.
method : {'auto', 'non_coplanar', 'coplanar'}, default 'auto'
    'auto' picks coplanar POSIT when the thinnest principal extent of the model is at most
    planarity_tolerance times its largest.
planarity_tolerance : float, default 1e-3

Raises
------
ValueError
    Fewer than 4 points, NaN/inf, collinear model, coplanar model with 'non_coplanar',
    non-coplanar model with 'coplanar'.
)doc"))
      .def(py::init<const Eigen::Ref<const Points3>&, PositMethod, double>(),
           py::arg("object_points"), py::arg("method") = PositMethod::kAuto,
           py::arg("planarity_tolerance") = 1e-3, named_errors, doc::Posit::ctor)
      .def(
          "estimate",
          [](const Posit& solver, const Eigen::Ref<const Points2>& image_points,
             const py::object& camera, Integer<int> max_iterations, double tolerance, bool refine,
             Integer<int> refine_max_iterations, double refine_tolerance) {
            return solver.estimate(image_points, as_camera(camera),
                                   make_options(max_iterations, tolerance, refine,
                                                refine_max_iterations, refine_tolerance));
          },
          py::arg("image_points"), py::arg("camera"), py::kw_only(),
          py::arg("max_iterations") = 100, py::arg("tolerance") = 1e-6, py::arg("refine") = false,
          py::arg("refine_max_iterations") = 20, py::arg("refine_tolerance") = 1e-8, named_errors,
          vs_doc(doc::Posit::estimate, R"doc(
Parameters
----------
image_points : array_like, shape (n, 2)
    Pixels (u, v) of the model points, in the model's order.
camera : Camera)doc",
                 kPositDefaultsDoc, R"doc(
Returns
-------
PoseEstimate

Raises
------
ValueError
    Wrong shape or count, NaN/inf, bad options. Other failures are a status.
)doc"))
      .def_property_readonly("kind", &Posit::kind, doc::Posit::kind)
      .def_property_readonly("size", &Posit::size, doc::Posit::size)
      .def_property_readonly("object_points", &Posit::object_points, doc::Posit::object_points)
      .def_property_readonly("extents", &Posit::extents, doc::Posit::extents)
      .def("__repr__", &Posit::repr);
}

void def_stereo_pose_estimate(py::module_& m) {
  py::class_<StereoPoseEstimate>(m, "StereoPoseEstimate",
                                 vs_doc(doc::StereoPoseEstimate::doc, R"doc(
Attributes
----------
cTo : numpy.ndarray, shape (4, 4)
points_c : numpy.ndarray, shape (n, 3)
    Triangulated points, cyclopean frame, metres.
residual_rms : float
reprojection_rms : float
    RMS reprojection error over both images, pixels; 1e300 (status 'behind_camera') when cTo
    puts a point at or behind a camera.
status : str
refinement_iterations : int
)doc"))
      .def_readonly("cTo", &StereoPoseEstimate::cTo, doc::StereoPoseEstimate::cTo)
      .def_readonly("points_c", &StereoPoseEstimate::points_c, doc::StereoPoseEstimate::points_c)
      .def_readonly("residual_rms", &StereoPoseEstimate::residual_rms,
                    doc::StereoPoseEstimate::residual_rms)
      .def_readonly("reprojection_rms", &StereoPoseEstimate::reprojection_rms,
                    doc::StereoPoseEstimate::reprojection_rms)
      .def_readonly("status", &StereoPoseEstimate::status, doc::StereoPoseEstimate::status)
      .def_readonly("refinement_iterations", &StereoPoseEstimate::refinement_iterations,
                    doc::StereoPoseEstimate::refinement_iterations)
      .def("__repr__", &StereoPoseEstimate::repr);
}

}  // namespace

void bind_estimation(py::module_& m) {
  def_pose_candidate(m);
  def_pose_estimate(m);
  def_posit(m);

  m.def(
      "posit",
      [](const Eigen::Ref<const Points3>& object_points,
         const Eigen::Ref<const Points2>& image_points, const py::object& camera,
         Integer<int> max_iterations, double tolerance, bool refine, PositMethod method,
         Integer<int> refine_max_iterations, double refine_tolerance) {
        return posit(object_points, image_points, as_camera(camera),
                     make_options(max_iterations, tolerance, refine, refine_max_iterations,
                                  refine_tolerance),
                     method);
      },
      py::arg("object_points"), py::arg("image_points"), py::arg("camera"), py::kw_only(),
      py::arg("max_iterations") = 100, py::arg("tolerance") = 1e-6, py::arg("refine") = false,
      py::arg("method") = PositMethod::kAuto, py::arg("refine_max_iterations") = 20,
      py::arg("refine_tolerance") = 1e-8, named_errors,
      vs_doc(doc::posit, R"doc(
Parameters
----------
object_points : array_like, shape (n, 3)
    Model points in the object frame, metres, n >= 4.
image_points : array_like, shape (n, 2)
    Their pixels (u, v).
camera : Camera)doc",
             kPositDefaultsDoc, R"doc(method : {'auto', 'non_coplanar', 'coplanar'}, default 'auto'
    With 'auto', coplanar models (thinnest extent <= 1e-3 of the largest) go to coplanar POSIT.

Returns
-------
PoseEstimate

Raises
------
ValueError
    Fewer than 4 points, mismatched counts, NaN/inf, collinear model, coplanar model with
    method='non_coplanar', bad options.
)doc"));

  m.def(
      "refine_pose",
      [](const Eigen::Ref<const Points3>& object_points,
         const Eigen::Ref<const Points2>& image_points, const py::object& camera,
         const Pose& cTo_initial, Integer<int> max_iterations, double tolerance) {
        RefineOptions o;
        o.max_iterations = max_iterations;
        o.tolerance = tolerance;
        return refine_pose(object_points, image_points, as_camera(camera), cTo_initial, o);
      },
      py::arg("object_points"), py::arg("image_points"), py::arg("camera"), py::arg("cTo_initial"),
      py::kw_only(), py::arg("max_iterations") = 20, py::arg("tolerance") = 1e-8, named_errors,
      vs_doc(doc::refine_pose, R"doc(
Parameters
----------
object_points : array_like, shape (n, 3)
    Object frame, metres, n >= 3.
image_points : array_like, shape (n, 2)
    Pixels.
camera : Camera
cTo_initial : array_like, shape (4, 4)
    Starting pose; all points must be in front of the camera.
max_iterations : int, default 20
tolerance : float, default 1e-8
    Stop when ``|omega| (rad) + |v| / mean depth`` of a step is below this.

Returns
-------
PoseEstimate
    status 'converged', 'max_iterations' or 'behind_camera' (cTo_initial returned).
)doc"));

  m.def(
      "reprojection_rms",
      [](const Eigen::Ref<const Points3>& object_points,
         const Eigen::Ref<const Points2>& image_points, const py::object& camera, const Pose& cTo) {
        return reprojection_rms(object_points, image_points, as_camera(camera), cTo);
      },
      py::arg("object_points"), py::arg("image_points"), py::arg("camera"), py::arg("cTo"),
      named_errors, vs_doc(doc::reprojection_rms, R"doc(
Parameters
----------
object_points : array_like, shape (n, 3)
    Model points P_i in the object frame, metres.
image_points : array_like, shape (n, 2)
    Measured pixels m_i (u, v).
camera : Camera
    The camera pi(K, .) projects with.
cTo : array_like, shape (4, 4)
    Pose of the object frame o in the camera frame c (metres).
)doc"));

  m.def("pose_to_rvec_tvec", &pose_to_rvec_tvec, py::arg("cTo"), named_errors,
        vs_doc(doc::pose_to_rvec_tvec, R"doc(
Parameters
----------
cTo : array_like, shape (4, 4)
    Pose of the object frame o in the camera frame c (metres).

Returns
-------
rvec : numpy.ndarray, shape (3,)
    Rodrigues axis-angle u * theta of cRo, radians, theta in [0, pi].
tvec : numpy.ndarray, shape (3,)
    c_t_o, metres.
)doc"));
  m.def(
      "pose_from_rvec_tvec",
      [](const py::object& rvec, const py::object& tvec) {
        const Eigen::Vector3d r = as_any_vector3(rvec);
        return pose_from_rvec_tvec(r, as_any_vector3(tvec));
      },
      py::arg("rvec"), py::arg("tvec"), named_errors, vs_doc(doc::pose_from_rvec_tvec, R"doc(
Parameters
----------
rvec : array_like, shape (3,) or (3, 1)
    Rodrigues axis-angle u theta of cRo, rad (as cv2.solvePnP returns it).
tvec : array_like, shape (3,) or (3, 1)
    c_t_o, metres.
)doc"));

  m.def("fit_rigid_pose", &fit_rigid_pose, py::arg("model_points_o"), py::arg("measured_points_c"),
        named_errors, vs_doc(doc::fit_rigid_pose, R"doc(
Parameters
----------
model_points_o : array_like, shape (n, 3)
    Model in the object frame, metres, n >= 3, not collinear.
measured_points_c : array_like, shape (n, 3)
    The same points measured in the camera frame.

Returns
-------
numpy.ndarray, shape (4, 4)
    cTo, a proper rigid transform (never a reflection).
)doc"));

  def_stereo_pose_estimate(m);

  m.def(
      "stereo_pose",
      [](const Eigen::Ref<const Points3>& model_points_o, const Eigen::Ref<const Points2>& left,
         const Eigen::Ref<const Points2>& right, const StereoRig& rig, bool refine,
         Integer<int> max_iterations, double tolerance) {
        RefineOptions o;
        o.max_iterations = max_iterations;
        o.tolerance = tolerance;
        return stereo_pose(model_points_o, left, right, rig, refine, o);
      },
      py::arg("model_points_o"), py::arg("left"), py::arg("right"), py::arg("rig"), py::kw_only(),
      py::arg("refine") = false, py::arg("max_iterations") = 20, py::arg("tolerance") = 1e-8,
      named_errors, vs_doc(doc::stereo_pose, R"doc(
Parameters
----------
model_points_o : array_like, shape (n, 3)
    Object frame, metres, n >= 3, not collinear.
left, right : array_like, shape (n, 2)
    Pixels in the left and right images (disparity u_l - u_r > 0).
rig : StereoRig
refine : bool, default False
max_iterations : int, default 20
tolerance : float, default 1e-8
    Of the refinement.

Returns
-------
StereoPoseEstimate
)doc"));

  m.def("point_depths", &point_depths, py::arg("object_points"), py::arg("cTo"), named_errors,
        vs_doc(doc::point_depths, R"doc(
Parameters
----------
object_points : array_like, shape (n, 3)
    Object frame, metres.
cTo : array_like, shape (4, 4)

Returns
-------
numpy.ndarray, shape (n,)
)doc"));
}

}  // namespace visualservo::bindings
