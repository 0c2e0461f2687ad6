// Python bindings of cpp/include/visualservo/control/*.hpp.

#include <pybind11/stl.h>

#include <sstream>

#include "bind_areas.hpp"
#include "casters.hpp"
#include "pickling.hpp"
#include "visualservo/control/adaptive_gain.hpp"
#include "visualservo/control/analytic_pseudo_inverse.hpp"
#include "visualservo/control/analytic_screw.hpp"
#include "visualservo/control/control_law.hpp"
#include "visualservo/control/predicted_trajectory.hpp"
#include "visualservo/control/pseudo_inverse.hpp"
#include "visualservo/core/checks.hpp"
#include "vs_doc.hpp"

namespace visualservo::bindings {
namespace {

py::array_t<double> matrices_to_array(const std::vector<Eigen::Matrix3d>& Rs) {
  py::array_t<double> out({static_cast<py::ssize_t>(Rs.size()), py::ssize_t(3), py::ssize_t(3)});
  double* d = out.mutable_data();
  for (std::size_t k = 0; k < Rs.size(); ++k)
    Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d + 9 * k) = Rs[k];
  return out;
}

py::array_t<double> poses_to_array(const std::vector<Pose>& Ts) {
  py::array_t<double> out({static_cast<py::ssize_t>(Ts.size()), py::ssize_t(4), py::ssize_t(4)});
  double* d = out.mutable_data();
  for (std::size_t k = 0; k < Ts.size(); ++k)
    Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(d + 16 * k) = Ts[k].matrix();
  return out;
}

py::array_t<double> points_to_array(const std::vector<Points3>& Ps, Eigen::Index n) {
  py::array_t<double> out(
      {static_cast<py::ssize_t>(Ps.size()), static_cast<py::ssize_t>(n), py::ssize_t(3)});
  double* d = out.mutable_data();
  for (std::size_t k = 0; k < Ps.size(); ++k)
    Eigen::Map<Points3>(d + 3 * n * static_cast<Eigen::Index>(k), n, 3) = Ps[k];
  return out;
}

std::string output_repr(const ControlOutput& o) {
  std::ostringstream os;
  os << "ControlOutput(status='" << control_status_name(o.status) << "', twist=[" << o.twist(0);
  for (int i = 1; i < 6; ++i) os << ", " << o.twist(i);
  os << "], condition_number=" << o.condition_number << ", rank=" << o.rank << ", gain=" << o.gain
     << ", saturation_scale=" << o.saturation_scale << ")";
  return os.str();
}

const std::string kTrajectoryArgs = std::string(R"doc(

Parameters
----------
cTo0 : array_like, shape (4, 4)
    Initial pose of the object in the camera frame.
dTo : array_like, shape (4, 4)
)doc") + vs_entry(doc::PoseFeatureBase::dTo) +
                                    R"doc(gain : float
    Constant lambda, 1/s (> 0).
times : array_like, shape (N,)
    Seconds, >= 0.
)doc";

// The parameters of the predicted object and image points.
const std::string kPredictedPointsArgs = std::string(R"doc(
Parameters
----------
cTo0 : array_like, shape (4, 4)
    Pose of the object frame o in the camera frame at t = 0 (metres).
dTo : array_like, shape (4, 4)
)doc") + vs_entry(doc::PoseFeatureBase::dTo) +
                                         R"doc(points_o : array_like, shape (n, 3)
    Model points in the object frame, metres.
gain : float
    Constant lambda, 1/s (> 0).
times : array_like, shape (N,)
    Times t, seconds (finite, >= 0).
)doc";

void def_adaptive_gain(py::module_& m) {
  py::class_<AdaptiveGain>(m, "AdaptiveGain", doc::AdaptiveGain::doc)
      .def(py::init([](double lambda_) {
             return renaming({{"lambda", "lambda_"}}, [&] { return AdaptiveGain(lambda_); });
           }),
           py::arg("lambda_") = 0.5, vs_doc(doc::AdaptiveGain::ctor, R"doc(
Parameters
----------
lambda_ : float, default 0.5
    The constant gain, 1/s (> 0); ``lambda`` is a Python keyword, hence the underscore.
)doc"))
      .def_static(
          "adaptive",
          [](double g0, double ginf, double slope) { return AdaptiveGain(g0, ginf, slope); },
          py::arg("gain_at_zero"), py::arg("gain_at_infinity"), py::arg("slope_at_zero"),
          vs_doc(doc::AdaptiveGain::ctor_2, R"doc(
Parameters
----------
gain_at_zero : float
    l0 = lambda(0), 1/s.
gain_at_infinity : float
    l_inf, the limit of lambda(x) for a large error norm x, 1/s.
slope_at_zero : float
    l0', minus the slope of lambda at x = 0, 1/s per unit of ``||e||``.
)doc"))
      .def("__call__", &AdaptiveGain::value, py::arg("error_norm"), doc::AdaptiveGain::value)
      .def_property_readonly("is_constant", &AdaptiveGain::is_constant)
      .def_property_readonly("gain_at_zero", &AdaptiveGain::gain_at_zero)
      .def_property_readonly("gain_at_infinity", &AdaptiveGain::gain_at_infinity)
      .def_property_readonly("slope_at_zero", &AdaptiveGain::slope_at_zero)
      .def("__eq__",
           [](const AdaptiveGain& a, const py::object& other) -> py::object {
             if (!py::isinstance<AdaptiveGain>(other)) {
               return py::reinterpret_borrow<py::object>(Py_NotImplemented);
             }
             const auto& b = other.cast<const AdaptiveGain&>();
             return py::bool_(a.gain_at_zero() == b.gain_at_zero() &&
                              a.gain_at_infinity() == b.gain_at_infinity() &&
                              a.slope_at_zero() == b.slope_at_zero());
           })
      .def("__hash__",
           [](const AdaptiveGain& g) {
             return py::hash(
                 py::make_tuple(g.gain_at_zero(), g.gain_at_infinity(), g.slope_at_zero()));
           })
      .def("__repr__", &AdaptiveGain::repr);
}

void def_control_output(py::module_& m) {
  py::class_<ControlOutput>(m, "ControlOutput", vs_doc(doc::ControlOutput::doc, R"doc(
Attributes
----------
twist : numpy.ndarray, shape (6,)
twist_e : numpy.ndarray, shape (6,)
status : {'ok', 'ill_conditioned', 'singular'}
condition_number : float
    sigma_max / sigma_min of L (inf when singular).
rank : int
gain : float
error_norm : float
saturation_scale : float
)doc"))
      .def_readonly("twist", &ControlOutput::twist, doc::ControlOutput::twist)
      .def_readonly("twist_e", &ControlOutput::twist_e, doc::ControlOutput::twist_e)
      .def_readonly("status", &ControlOutput::status)
      .def_readonly("condition_number", &ControlOutput::condition_number,
                    doc::ControlOutput::condition_number)
      .def_readonly("rank", &ControlOutput::rank, doc::ControlOutput::rank)
      .def_readonly("used_svd", &ControlOutput::used_svd, doc::ControlOutput::used_svd)
      .def_readonly("gain", &ControlOutput::gain, doc::ControlOutput::gain)
      .def_readonly("error_norm", &ControlOutput::error_norm, doc::ControlOutput::error_norm)
      .def_readonly("saturation_scale", &ControlOutput::saturation_scale,
                    doc::ControlOutput::saturation_scale)
      .def("__repr__", &output_repr);
}

void def_robust_weights(py::module_& m) {
  py::class_<RobustWeights>(m, "RobustWeights", py::dynamic_attr(),
                            vs_doc(doc::RobustWeights::doc, R"doc(
Parameters
----------
kind : {'none', 'huber', 'tukey'}, default 'none'
tuning : float, default 0
    c > 0 of the M-estimator (0: 1.345 for Huber, 4.6851 for Tukey), in units of the scale.
min_scale : float, default 1e-6
    Floor of the scale sigma, in the residuals' units.
)doc"))
      .def(py::init<RobustKind, double, double>(), py::arg("kind") = RobustKind::kNone,
           py::arg("tuning") = 0.0, py::arg("min_scale") = 1e-6, named_errors,
           doc::RobustWeights::ctor)
      .def(
          "compute",
          [](Self<RobustWeights> self, const Eigen::Ref<const Eigen::VectorXd>& residuals,
             const py::object& active) {
            RobustWeights& r = *self.ptr;
            const Eigen::VectorXd kept = residuals;
            if (active.is_none()) {
              Eigen::VectorXd w = r.compute(residuals);
              record_call(self.obj, "compute", CallSlot::kUpdate, py::make_tuple(kept, py::none()));
              return w;
            }
            const Eigen::VectorXd mask = py::cast<Eigen::VectorXd>(active);
            Eigen::VectorXd w = r.compute(residuals, mask);
            record_call(self.obj, "compute", CallSlot::kUpdate, py::make_tuple(kept, mask));
            return w;
          },
          py::arg("residuals"), py::arg("active") = py::none(), named_errors,
          vs_doc(doc::RobustWeights::compute, R"doc(
Parameters
----------
residuals : array_like, shape (m,)
active : array_like, shape (m,), optional
    Rows taken into account (non-zero); the others weigh 0. Default all.

Returns
-------
numpy.ndarray, shape (m,)
    The weights in [0, 1].
)doc"))
      .def_property_readonly("kind", &RobustWeights::kind)
      .def_property_readonly("tuning", &RobustWeights::tuning)
      .def_property_readonly("min_scale", &RobustWeights::min_scale)
      .def_property_readonly("scale", &RobustWeights::scale, doc::RobustWeights::scale)
      .def_property_readonly("median", &RobustWeights::median)
      .def("__repr__", &RobustWeights::repr);
}

void def_control_law(py::module_& m) {
  py::class_<ControlLaw>(m, "ControlLaw", py::dynamic_attr(), vs_doc(doc::ControlLaw::doc, R"doc(
Parameters
----------
gain : AdaptiveGain or float, default 0.5
singular_threshold : float, default 1e-6
    Singular values <= singular_threshold * sigma_max are treated as zero.
condition_limit : float, default 1e4
    Condition number above which the status is 'ill_conditioned' (full rank, the twist
    computed, but large because L is nearly singular). The same defaults as Servo and
    simulate.
)doc"))
      .def(py::init<const AdaptiveGain&, double, double>(),
           py::arg_v("gain", AdaptiveGain(0.5), "AdaptiveGain(0.5)"),
           py::arg("singular_threshold") = kDefaultSingularThreshold,
           py::arg("condition_limit") = kDefaultConditionLimit, doc::ControlLaw::ctor)
      .def(py::init([](double gain, double threshold, double limit) {
             return ControlLaw(renaming({{"lambda", "gain"}}, [&] { return AdaptiveGain(gain); }),
                               threshold, limit);
           }),
           py::arg("gain"), py::arg("singular_threshold") = kDefaultSingularThreshold,
           py::arg("condition_limit") = kDefaultConditionLimit, doc::ControlLaw::ctor)
      .def("compute", recorded<ControlLaw>(&ControlLaw::compute, "compute", CallSlot::kUpdate),
           py::arg("L"), py::arg("e"), named_errors, vs_doc(doc::ControlLaw::compute, R"doc(
Parameters
----------
L : array_like, shape (m, 6)
e : array_like, shape (m,)

Returns
-------
ControlOutput

Raises
------
ValueError
    Mismatched sizes or NaN/inf.
)doc"))
      .def("compute_partitioned",
           recorded<ControlLaw>(&ControlLaw::compute_partitioned, "compute_partitioned",
                                CallSlot::kUpdate),
           py::arg("L"), py::arg("e"), named_errors,
           vs_doc(doc::ControlLaw::compute_partitioned, R"doc(
Parameters
----------
L : array_like, shape (m + 2, 6)
    The partitioned law's A, ``PartitionedIbvsFeatures.control_matrix`` (any matrix is
    accepted: one not of that form takes the path of ``compute``).
e : array_like, shape (m + 2,)
    Its b, ``PartitionedIbvsFeatures.control_error``.

Returns
-------
ControlOutput

Raises
------
ValueError
    Mismatched sizes or NaN/inf.
)doc"))
      .def(
          "compute_weighted",
          [](Self<ControlLaw> self, const Eigen::Ref<const InteractionMatrix>& L,
             const Eigen::Ref<const Eigen::VectorXd>& e, const py::object& active) {
            ControlLaw& law = *self.ptr;
            const bool all = active.is_none();
            const Eigen::VectorXd mask = all ? Eigen::VectorXd(Eigen::VectorXd::Ones(e.size()))
                                             : Eigen::VectorXd(py::cast<Eigen::VectorXd>(active));
            ControlOutput out = law.compute_weighted(L, e, mask);
            record_call(self.obj, "compute_weighted", CallSlot::kUpdate,
                        py::make_tuple(InteractionMatrix(L), Eigen::VectorXd(e),
                                       all ? py::object(py::none()) : py::cast(mask)));
            return out;
          },
          py::arg("L"), py::arg("e"), py::arg("active") = py::none(), named_errors,
          vs_doc(doc::ControlLaw::compute_weighted, R"doc(
Parameters
----------
L : array_like, shape (m, 6)
e : array_like, shape (m,)
active : array_like, shape (m,), optional
    Rows that enter the law (non-zero); default all.

Returns
-------
ControlOutput
)doc"))
      .def_property("robust", &ControlLaw::robust, &ControlLaw::set_robust,
                    "The M-estimator (RobustWeights) of compute_weighted.")
      .def_property_readonly(
          "weights", [](const ControlLaw& law) { return Eigen::VectorXd(law.weights()); },
          doc::ControlLaw::weights)
      .def("compute_with_inverse",
           recorded<ControlLaw>(&ControlLaw::compute_with_inverse, "compute_with_inverse",
                                CallSlot::kUpdate),
           py::arg("L_inverse"), py::arg("e"), named_errors,
           vs_doc(doc::ControlLaw::compute_with_inverse, R"doc(
Parameters
----------
L_inverse : array_like, shape (6, 6)
    The inverse of the interaction matrix, in closed form.
e : array_like, shape (6,)
    The task error s - s*.
)doc"))
      .def("set_saturation", &ControlLaw::set_saturation, py::arg("max_linear_speed"),
           py::arg("max_angular_speed"), vs_doc(doc::ControlLaw::set_saturation, R"doc(
Parameters
----------
max_linear_speed : float
    Largest norm of the translational velocity v, m/s (> 0, inf: no limit); beyond it the
    whole twist is scaled down, its direction kept.
max_angular_speed : float
    Largest norm of the angular velocity omega, rad/s (> 0, inf: no limit).
)doc"))
      .def_property("eTc", &ControlLaw::eTc, setter(&ControlLaw::set_eTc, "eTc"),
                    doc::ControlLaw::eTc)
      .def_property("gain", &ControlLaw::gain, &ControlLaw::set_gain)
      .def_property_readonly("max_linear_speed", &ControlLaw::max_linear_speed)
      .def_property_readonly("max_angular_speed", &ControlLaw::max_angular_speed)
      .def_property_readonly("singular_threshold", &ControlLaw::singular_threshold)
      .def_property_readonly("condition_limit", &ControlLaw::condition_limit)
      .def_property_readonly(
          "singular_values",
          [](const ControlLaw& law) { return Vector6d(law.pseudo_inverse().singular_values()); },
          "Singular values (6,) of L in the last compute().")
      .def("__repr__", &ControlLaw::repr);
}

}  // namespace

void bind_control(py::module_& m) {
  def_adaptive_gain(m);
  def_control_output(m);
  def_robust_weights(m);  // before ControlLaw, whose `robust` property returns one
  def_control_law(m);

  m.def("pseudo_inverse", &pseudo_inverse, py::arg("L"), py::arg("relative_threshold") = 1e-6,
        named_errors, vs_doc(doc::pseudo_inverse, R"doc(
Parameters
----------
L : array_like, shape (m, 6)
    The matrix to invert (an interaction matrix, m <= 6).
relative_threshold : float, default 1e-6
    Singular values at most this fraction of the largest count as zero; in [0, 1).
)doc"));

  m.def("target_moment_matrix", &target_moment_matrix, py::arg("points_o"), named_errors,
        vs_doc(doc::target_moment_matrix, R"doc(
Parameters
----------
points_o : array_like, shape (n, 3)
    Model points in the object frame, metres, n >= 3.
)doc"));
  m.def("depth_moment_matrix", &depth_moment_matrix, py::arg("points_o"), py::arg("cRo"),
        py::arg("K"), named_errors, vs_doc(doc::depth_moment_matrix, R"doc(
Parameters
----------
points_o : array_like, shape (n, 3)
    Model points in the object frame, metres, n >= 3.
cRo : array_like, shape (3, 3)
    Rotation of the object frame o in the camera frame c.
K : array_like, shape (3, 3)
    Intrinsic matrix A, pixels.
)doc"));
  m.def("is_isotropic_target", &is_isotropic_target, py::arg("points_o"),
        py::arg("tolerance") = 1e-9, named_errors, vs_doc(doc::is_isotropic_target, R"doc(
Parameters
----------
points_o : array_like, shape (n, 3)
    Model points in the object frame, metres.
tolerance : float, default 1e-9
    Relative tolerance on sum_i b_i b_i^t - alpha I, as a fraction of alpha.
)doc"));
  m.def("points_with_depth_pseudo_inverse", &points_with_depth_pseudo_inverse, py::arg("K"),
        py::arg("cTo"), py::arg("points_o"), named_errors,
        vs_doc(doc::points_with_depth_pseudo_inverse, R"doc(
Parameters
----------
K : array_like, shape (3, 3)
    Intrinsic matrix A, pixels.
cTo : array_like, shape (4, 4)
    Pose of the object frame o in the camera frame c (metres).
points_o : array_like, shape (n, 3)
    Model points in the object frame, metres.
)doc"));
  m.def("points_3d_pseudo_inverse", &points_3d_pseudo_inverse, py::arg("cTo"), py::arg("points_o"),
        named_errors, vs_doc(doc::points_3d_pseudo_inverse, R"doc(
Parameters
----------
cTo : array_like, shape (4, 4)
    Pose of the object frame o in the camera frame c (metres).
points_o : array_like, shape (n, 3)
    Model points in the object frame, metres.
)doc"));

  m.def("small_rotation_screw", &small_rotation_screw, py::arg("cTo"), py::arg("dTo"),
        py::arg("gain"), named_errors,
        vs_doc(doc::small_rotation_screw, R"doc(
Parameters
----------
cTo : array_like, shape (4, 4)
    Current pose of the object frame o in the camera frame c (metres).
dTo : array_like, shape (4, 4)
)doc",
               vs_entry(doc::PoseFeatureBase::dTo), R"doc(gain : float
    lambda, 1/s.
)doc"));
  m.def("exact_screw", &exact_screw, py::arg("cTo"), py::arg("dTo"), py::arg("gain"), named_errors,
        vs_doc(doc::exact_screw, R"doc(
Parameters
----------
cTo : array_like, shape (4, 4)
    Current pose of the object frame o in the camera frame c (metres).
dTo : array_like, shape (4, 4)
)doc",
               vs_entry(doc::PoseFeatureBase::dTo), R"doc(gain : float
    lambda, 1/s.
)doc"));
  m.def("centroid_velocity", &centroid_velocity, py::arg("points_c"), py::arg("twist"),
        named_errors, vs_doc(doc::centroid_velocity, R"doc(
Parameters
----------
points_c : array_like, shape (n, 3)
    Points in the camera frame, metres.
twist : array_like, shape (6,)
    Camera twist (v, omega) in the camera frame, m/s and rad/s.
)doc"));
  m.def("predicted_centroid_velocity", &predicted_centroid_velocity, py::arg("points_c"),
        py::arg("points_d"), py::arg("gain"), named_errors,
        vs_doc(doc::predicted_centroid_velocity, R"doc(
Parameters
----------
points_c : array_like, shape (n, 3)
    Current points in the camera frame, metres.
points_d : array_like, shape (n, 3)
    The same points at the desired pose, camera frame, metres.
gain : float
    lambda, 1/s.
)doc"));
  m.def("pose_fp_screw", &pose_fp_screw, py::arg("cTo"), py::arg("dTo"), py::arg("gain"),
        named_errors,
        vs_doc(doc::pose_fp_screw, R"doc(
Parameters
----------
cTo : array_like, shape (4, 4)
    Current pose of the object frame o in the camera frame c (metres).
dTo : array_like, shape (4, 4)
)doc",
               vs_entry(doc::PoseFeatureBase::dTo), R"doc(gain : float
    lambda, 1/s.
)doc"));

  m.def("predict_object_position", &predict_object_position, py::arg("cTo0"), py::arg("dTo"),
        py::arg("gain"), py::arg("times"), named_errors,
        vs_doc(doc::predict_object_position, kTrajectoryArgs));
  m.def(
      "predict_object_orientation",
      [](const Pose& cTo0, const Pose& dTo, double gain,
         const Eigen::Ref<const Eigen::VectorXd>& times) {
        return matrices_to_array(predict_object_orientation(cTo0, dTo, gain, times));
      },
      py::arg("cTo0"), py::arg("dTo"), py::arg("gain"), py::arg("times"), named_errors,
      vs_doc(doc::predict_object_orientation, kTrajectoryArgs));
  m.def(
      "predict_object_points",
      [](const Pose& cTo0, const Pose& dTo, const Eigen::Ref<const Points3>& points_o, double gain,
         const Eigen::Ref<const Eigen::VectorXd>& times) {
        return points_to_array(predict_object_points(cTo0, dTo, points_o, gain, times),
                               points_o.rows());
      },
      py::arg("cTo0"), py::arg("dTo"), py::arg("points_o"), py::arg("gain"), py::arg("times"),
      named_errors, vs_doc(doc::predict_object_points, kPredictedPointsArgs));
  m.def(
      "predict_image_points",
      [](const Pose& cTo0, const Pose& dTo, const Eigen::Ref<const Points3>& points_o, double gain,
         const Eigen::Ref<const Eigen::VectorXd>& times) {
        return points_to_array(predict_image_points(cTo0, dTo, points_o, gain, times),
                               points_o.rows());
      },
      py::arg("cTo0"), py::arg("dTo"), py::arg("points_o"), py::arg("gain"), py::arg("times"),
      named_errors, vs_doc(doc::predict_image_points, kPredictedPointsArgs));
  m.def(
      "predict_camera_pose",
      [](const Pose& wTo, const Pose& cTo0, const Pose& dTo, double gain,
         const Eigen::Ref<const Eigen::VectorXd>& times) {
        return poses_to_array(predict_camera_pose(wTo, cTo0, dTo, gain, times));
      },
      py::arg("wTo"), py::arg("cTo0"), py::arg("dTo"), py::arg("gain"), py::arg("times"),
      named_errors,
      vs_doc(doc::predict_camera_pose, R"doc(
Parameters
----------
wTo : array_like, shape (4, 4)
    Pose of the object frame o in the world frame w (metres).
cTo0 : array_like, shape (4, 4)
    Pose of the object frame o in the camera frame at t = 0 (metres).
dTo : array_like, shape (4, 4)
)doc",
             vs_entry(doc::PoseFeatureBase::dTo), R"doc(gain : float
    Constant lambda, 1/s (> 0).
times : array_like, shape (N,)
    Times t, seconds (finite, >= 0).
)doc"));
}

}  // namespace visualservo::bindings
