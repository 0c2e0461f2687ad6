// Python bindings of cpp/include/visualservo/robots/*.hpp.

#include <pybind11/stl.h>

#include <sstream>

#include "bind_areas.hpp"
#include "casters.hpp"
#include "integer_caster.hpp"
#include "visualservo/core/checks.hpp"
#include "visualservo/robots/cartesian_gantry.hpp"
#include "visualservo/robots/eye_in_hand.hpp"
#include "visualservo/robots/free_flying.hpp"
#include "visualservo/robots/pa10_arm.hpp"
#include "visualservo/robots/robot.hpp"
#include "vs_doc.hpp"

namespace visualservo::bindings {
namespace {

using OptionalJoints = std::optional<JointVector>;

/// `defaults` with every limit given (not None) replaced.
JointLimits limits_from(const JointLimits& defaults, const OptionalJoints& lower,
                        const OptionalJoints& upper, const OptionalJoints& velocity) {
  JointLimits limits = defaults;
  if (lower) limits.lower = *lower;
  if (upper) limits.upper = *upper;
  if (velocity) limits.velocity = *velocity;
  return limits;
}

DampingOptions damping(double singular_threshold, double max_damping) {
  DampingOptions options;
  options.singular_threshold = singular_threshold;
  options.max_damping = max_damping;
  validate_damping_options(options);
  return options;
}

py::array_t<bool> clamped_array(const StepResult& r) {
  py::array_t<bool> out(6);
  for (int i = 0; i < 6; ++i) out.mutable_data()[i] = r.clamped(i);
  return out;
}

std::string vector_text(const JointVector& v) {
  std::ostringstream os;
  os << "[";
  for (int i = 0; i < 6; ++i) os << (i ? ", " : "") << v(i);
  os << "]";
  return os.str();
}

constexpr const char* kDampingDoc = R"doc(
singular_threshold : float, default 0.05
    Smallest singular value of J below which damping applies and the configuration is
    reported singular (>= 0; units of J, which mix m and rad).
max_damping : float, default 0.05
    Damping lambda at a zero singular value (>= 0); lambda^2 = (1 - (s_min / threshold)^2)
    max_damping^2 below the threshold. With max_damping >= singular_threshold / sqrt(2) (as
    with the defaults) ``|qdot| <= |twist| / singular_threshold``.)doc";

void def_joint_limits(py::module_& m) {
  py::class_<JointLimits>(m, "JointLimits", vs_doc(doc::JointLimits::doc, R"doc(
Parameters
----------
lower, upper : array_like, shape (6,)
    Joint position limits (m or rad), lower < upper; may be infinite, never NaN.
velocity : array_like, shape (6,)
    Joint speed limits (m/s or rad/s), > 0; may be inf.
)doc"))
      .def(py::init(
               [](const JointVector& lower, const JointVector& upper, const JointVector& velocity) {
                 JointLimits limits{lower, upper, velocity};
                 renaming({{"lower_limits", "lower"},
                           {"upper_limits", "upper"},
                           {"velocity_limits", "velocity"}},
                          [&] {
                            validate_joint_limits(limits);
                            return 0;
                          });
                 return limits;
               }),
           py::arg("lower"), py::arg("upper"), py::arg("velocity"), named_errors)
      .def_static("unlimited", &JointLimits::unlimited, doc::JointLimits::unlimited)
      .def_readonly("lower", &JointLimits::lower, doc::JointLimits::lower)
      .def_readonly("upper", &JointLimits::upper, doc::JointLimits::upper)
      .def_readonly("velocity", &JointLimits::velocity, doc::JointLimits::velocity)
      .def("__repr__", [](const JointLimits& l) {
        return "JointLimits(lower=" + vector_text(l.lower) + ", upper=" + vector_text(l.upper) +
               ", velocity=" + vector_text(l.velocity) + ")";
      });
}

void def_joint_velocities(py::module_& m) {
  py::class_<JointVelocities>(m, "JointVelocities", vs_doc(doc::JointVelocities::doc, R"doc(
Attributes
----------
qdot : numpy.ndarray, shape (6,)
achieved_twist : numpy.ndarray, shape (6,)
    J qdot, the end-effector twist actually produced (frame e, translation first).
manipulability : float
min_singular_value, condition_number : float
damping : float
singular : bool
    min_singular_value < singular_threshold.
velocity_scale : float
    Uniform factor in (0, 1] applied to keep every joint under its speed limit.
velocity_limited : bool
)doc"))
      .def_readonly("qdot", &JointVelocities::qdot, doc::JointVelocities::qdot)
      .def_readonly("achieved_twist", &JointVelocities::achieved_twist,
                    doc::JointVelocities::achieved_twist)
      .def_readonly("manipulability", &JointVelocities::manipulability,
                    doc::JointVelocities::manipulability)
      .def_readonly("min_singular_value", &JointVelocities::min_singular_value,
                    doc::JointVelocities::min_singular_value)
      .def_readonly("condition_number", &JointVelocities::condition_number,
                    doc::JointVelocities::condition_number)
      .def_readonly("damping", &JointVelocities::damping, doc::JointVelocities::damping)
      .def_readonly("singular", &JointVelocities::singular, doc::JointVelocities::singular)
      .def_readonly("velocity_scale", &JointVelocities::velocity_scale,
                    doc::JointVelocities::velocity_scale)
      .def_readonly("velocity_limited", &JointVelocities::velocity_limited,
                    doc::JointVelocities::velocity_limited)
      .def("__repr__", [](const JointVelocities& r) {
        std::ostringstream os;
        os << "JointVelocities(qdot=" << vector_text(r.qdot)
           << ", singular=" << (r.singular ? "True" : "False")
           << ", min_singular_value=" << r.min_singular_value << ", damping=" << r.damping
           << ", velocity_scale=" << r.velocity_scale << ")";
        return os.str();
      });
}

void def_step_result(py::module_& m) {
  py::class_<StepResult>(m, "StepResult", vs_doc(doc::StepResult::doc, R"doc(
Attributes
----------
limit_reached : bool
    A joint would have passed a position limit and was clamped to it.
joint : int
clamped : numpy.ndarray of bool, shape (6,)
velocity_scale : float
)doc"))
      .def_readonly("limit_reached", &StepResult::limit_reached, doc::StepResult::limit_reached)
      .def_readonly("joint", &StepResult::joint, doc::StepResult::joint)
      .def_property_readonly("clamped", &clamped_array, doc::StepResult::clamped)
      .def_readonly("velocity_scale", &StepResult::velocity_scale, doc::StepResult::velocity_scale)
      .def("__repr__", [](const StepResult& r) {
        std::ostringstream os;
        os << "StepResult(limit_reached=" << (r.limit_reached ? "True" : "False")
           << ", joint=" << r.joint << ", velocity_scale=" << r.velocity_scale << ")";
        return os.str();
      });
}

void def_inverse_kinematics_result(py::module_& m) {
  py::class_<InverseKinematicsResult>(m, "InverseKinematicsResult",
                                      vs_doc(doc::InverseKinematicsResult::doc, R"doc(
Attributes
----------
q : numpy.ndarray, shape (6,)
converged : bool
iterations : int
position_error : float
    Remaining translation error, metres.
rotation_error : float
    Remaining rotation error, radians.
)doc"))
      .def_readonly("q", &InverseKinematicsResult::q, doc::InverseKinematicsResult::q)
      .def_readonly("converged", &InverseKinematicsResult::converged,
                    doc::InverseKinematicsResult::converged)
      .def_readonly("iterations", &InverseKinematicsResult::iterations,
                    doc::InverseKinematicsResult::iterations)
      .def_readonly("position_error", &InverseKinematicsResult::position_error,
                    doc::InverseKinematicsResult::position_error)
      .def_readonly("rotation_error", &InverseKinematicsResult::rotation_error,
                    doc::InverseKinematicsResult::rotation_error)
      .def("__repr__", [](const InverseKinematicsResult& r) {
        std::ostringstream os;
        os << "InverseKinematicsResult(q=" << vector_text(r.q)
           << ", converged=" << (r.converged ? "True" : "False") << ", iterations=" << r.iterations
           << ", position_error=" << r.position_error << ", rotation_error=" << r.rotation_error
           << ")";
        return os.str();
      });
}

void def_robot(py::module_& m) {
  py::class_<Robot>(m, "Robot", doc::Robot::doc)
      .def_property_readonly("name", &Robot::name, doc::Robot::name)
      .def_property_readonly("dof", &Robot::dof, doc::Robot::dof)
      .def_property("q", &Robot::q, setter(&Robot::set_q, "q"), doc::Robot::q)
      .def_property_readonly("limits", &Robot::limits, py::return_value_policy::copy,
                             doc::Robot::limits)
      .def_property_readonly("lower_limits", &Robot::lower_limits)
      .def_property_readonly("upper_limits", &Robot::upper_limits)
      .def_property_readonly("velocity_limits", &Robot::velocity_limits)
      .def("set_joint_limits", &Robot::set_joint_limits, py::arg("lower_limits"),
           py::arg("upper_limits"), named_errors, vs_doc(doc::Robot::set_joint_limits, R"doc(
Parameters
----------
lower_limits, upper_limits : array_like, shape (dof,)
    Joint position limits, rad (revolute) or m (prismatic); -inf / +inf for none.
)doc"))
      .def("set_velocity_limits", &Robot::set_velocity_limits, py::arg("velocity_limits"),
           named_errors, vs_doc(doc::Robot::set_velocity_limits, R"doc(
Parameters
----------
velocity_limits : array_like, shape (dof,)
    Largest joint speeds, rad/s (revolute) or m/s (prismatic).
)doc"))
      .def("within_limits", &Robot::within_limits, py::arg("q"), named_errors,
           vs_doc(doc::Robot::within_limits, R"doc(
Parameters
----------
q : array_like, shape (dof,)
    Joint positions, rad (revolute) or m (prismatic).
)doc"))
      .def_property_readonly("bTe", &Robot::bTe, doc::Robot::bTe)
      .def("forward_kinematics", &Robot::forward_kinematics, py::arg("q"), named_errors,
           vs_doc(doc::Robot::forward_kinematics, R"doc(
Parameters
----------
q : array_like, shape (6,)

Returns
-------
numpy.ndarray, shape (4, 4)
)doc"))
      .def(
          "jacobian",
          [](const Robot& r, const OptionalJoints& q) { return q ? r.jacobian(*q) : r.jacobian(); },
          py::arg("q") = py::none(), named_errors, vs_doc(doc::Robot::jacobian, R"doc(
Parameters
----------
q : array_like, shape (6,), optional
    Joint positions; the current ones if omitted.

Returns
-------
numpy.ndarray, shape (6, 6)
    e_v = J @ qdot, the twist of e expressed in e, translation first.
)doc"))
      .def(
          "joint_velocities",
          [](const Robot& r, const Twist& e_twist, double threshold, double max_damping) {
            return r.joint_velocities(e_twist, damping(threshold, max_damping));
          },
          py::arg("e_twist"), py::kw_only(), py::arg("singular_threshold") = 0.05,
          py::arg("max_damping") = 0.05, named_errors,
          vs_doc(doc::Robot::joint_velocities, R"doc(
Parameters
----------
e_twist : array_like, shape (6,)
    (v, omega) of frame e in e, m/s and rad/s.)doc",
                 kDampingDoc, R"doc(

Returns
-------
JointVelocities
)doc"))
      .def("velocity_scale", &Robot::velocity_scale, py::arg("qdot"), named_errors,
           vs_doc(doc::Robot::velocity_scale, R"doc(
Parameters
----------
qdot : array_like, shape (dof,)
    Joint velocities, rad/s (revolute) or m/s (prismatic).
)doc"))
      .def("step", &Robot::step, py::arg("qdot"), py::arg("dt"), named_errors,
           vs_doc(doc::Robot::step, R"doc(
Parameters
----------
qdot : array_like, shape (6,)
    Joint velocities, m/s or rad/s.
dt : float
    Seconds, > 0.

Returns
-------
StepResult
)doc"))
      .def(
          "joint_limit_distance",
          [](const Robot& r, const OptionalJoints& q) {
            return q ? r.joint_limit_distance(*q) : r.joint_limit_distance();
          },
          py::arg("q") = py::none(), named_errors, vs_doc(doc::Robot::joint_limit_distance, R"doc(
Parameters
----------
q : array_like, shape (dof,), optional
    Joint positions, rad (revolute) or m (prismatic); None: the robot's current q.
)doc"))
      .def(
          "solve_inverse_kinematics",
          [](const Robot& r, const Pose& bTe, const OptionalJoints& q_start, double tolerance,
             Integer<int> max_iterations) {
            return r.solve_inverse_kinematics(bTe, q_start.value_or(r.q()), tolerance,
                                              max_iterations);
          },
          py::arg("bTe"), py::arg("q_start") = py::none(), py::kw_only(),
          py::arg("tolerance") = 1e-10, py::arg("max_iterations") = 100, named_errors,
          vs_doc(doc::Robot::solve_inverse_kinematics, R"doc(
Parameters
----------
bTe : array_like, shape (4, 4)
    Target end-effector pose in the base frame.
q_start : array_like, shape (6,), optional
    Starting joint positions (the current q by default); selects the solution branch.
tolerance : float, default 1e-10
    On the translation (m) and rotation (rad) errors, > 0.
max_iterations : int, default 100

Returns
-------
InverseKinematicsResult
    Does not change the robot's state: assign ``robot.q = result.q`` to move it.
)doc"))
      .def("clone", &Robot::clone, doc::Robot::clone)
      .def("__copy__", &Robot::clone)
      .def(
          "__deepcopy__", [](const Robot& r, const py::object&) { return r.clone(); },
          py::arg("memo"))
      .def("__repr__", &Robot::repr);
}

void def_free_flying_camera(py::module_& m) {
  py::class_<FreeFlyingCamera, Robot>(m, "FreeFlyingCamera",
                                      vs_doc(doc::FreeFlyingCamera::doc, R"doc(
Parameters
----------
bTe : array_like, shape (4, 4), optional
    Initial pose (identity by default).
velocity_limits : array_like, shape (6,), keyword-only, optional
    Per twist component (m/s, rad/s), > 0; unlimited by default.
)doc"))
      .def(py::init([](const std::optional<Pose>& bTe, const OptionalJoints& velocity_limits) {
             return FreeFlyingCamera(bTe.value_or(Pose::Identity()),
                                     velocity_limits.value_or(JointLimits::unlimited().velocity));
           }),
           py::arg("bTe") = py::none(), py::kw_only(), py::arg("velocity_limits") = py::none(),
           named_errors, doc::FreeFlyingCamera::ctor)
      .def_property("bTe", &FreeFlyingCamera::bTe, setter(&FreeFlyingCamera::set_bTe, "bTe"),
                    doc::FreeFlyingCamera::bTe);
}

void def_cartesian_gantry(py::module_& m) {
  py::class_<CartesianGantry, Robot>(m, "CartesianGantry", vs_doc(doc::CartesianGantry::doc, R"doc(
Parameters
----------
q : array_like, shape (6,), optional
    Initial joint positions (home = 0 by default), within the limits.
lower_limits, upper_limits, velocity_limits : array_like, shape (6,), keyword-only, optional
    Replace the defaults (m, rad, m/s, rad/s).
)doc"))
      .def(py::init([](const OptionalJoints& q, const OptionalJoints& lower,
                       const OptionalJoints& upper, const OptionalJoints& velocity) {
             return CartesianGantry(
                 limits_from(CartesianGantry::default_limits(), lower, upper, velocity),
                 q.value_or(CartesianGantry::home()));
           }),
           py::arg("q") = py::none(), py::kw_only(), py::arg("lower_limits") = py::none(),
           py::arg("upper_limits") = py::none(), py::arg("velocity_limits") = py::none(),
           named_errors, doc::CartesianGantry::ctor)
      .def_static("default_limits", &CartesianGantry::default_limits,
                  doc::CartesianGantry::default_limits)
      .def_static("home", &CartesianGantry::home, doc::CartesianGantry::home)
      .def("inverse_kinematics", &CartesianGantry::inverse_kinematics, py::arg("bTe"), named_errors,
           vs_doc(doc::CartesianGantry::inverse_kinematics, R"doc(
Parameters
----------
bTe : array_like, shape (4, 4)
    Pose of the end effector in the base frame (metres).
)doc"));
}

void def_pa10_arm(py::module_& m) {
  py::class_<Pa10Arm, Robot>(m, "Pa10Arm", vs_doc(doc::Pa10Arm::doc, R"doc(
Parameters
----------
q : array_like, shape (6,), optional
    Initial joint positions (home by default), within the limits.
lower_limits, upper_limits, velocity_limits : array_like, shape (6,), keyword-only, optional
    Replace the defaults (rad, rad/s).
)doc"))
      .def(py::init([](const OptionalJoints& q, const OptionalJoints& lower,
                       const OptionalJoints& upper, const OptionalJoints& velocity) {
             return Pa10Arm(limits_from(Pa10Arm::default_limits(), lower, upper, velocity),
                            q.value_or(Pa10Arm::home()));
           }),
           py::arg("q") = py::none(), py::kw_only(), py::arg("lower_limits") = py::none(),
           py::arg("upper_limits") = py::none(), py::arg("velocity_limits") = py::none(),
           named_errors, doc::Pa10Arm::ctor)
      .def_static("default_limits", &Pa10Arm::default_limits, doc::Pa10Arm::default_limits)
      .def_static("home", &Pa10Arm::home, doc::Pa10Arm::home)
      .def_static(
          "dh_table",
          []() {
            Eigen::Matrix<double, 6, 4> table;
            for (int i = 0; i < 6; ++i) {
              const DhParameters& p = Pa10Arm::dh_table()[i];
              table.row(i) << p.d, p.a, p.alpha, p.theta_offset;
            }
            return table;
          },
          vs_doc(doc::Pa10Arm::dh_table, R"doc(
Returns
-------
numpy.ndarray, shape (6, 4)
    Standard DH parameters, columns d (m), a (m), alpha (rad), theta offset (rad).
)doc"))
      .def_property_readonly_static("d1", [](const py::object&) { return Pa10Arm::kD1; })
      .def_property_readonly_static("a2", [](const py::object&) { return Pa10Arm::kA2; })
      .def_property_readonly_static("d4", [](const py::object&) { return Pa10Arm::kD4; })
      .def_property_readonly_static("d6", [](const py::object&) { return Pa10Arm::kD6; });
}

void def_eye_in_hand(py::module_& m) {
  py::class_<EyeInHand>(m, "EyeInHand", vs_doc(doc::EyeInHand::doc, std::string(R"doc(
Parameters
----------
eTc : array_like, shape (4, 4), optional
)doc") + vs_entry(doc::ControlLaw::set_eTc) + R"doc()doc"))
      .def(py::init([](const std::optional<Pose>& eTc) {
             return EyeInHand(eTc.value_or(Pose::Identity()));
           }),
           py::arg("eTc") = py::none(), named_errors, doc::EyeInHand::ctor)
      .def_property_readonly("eTc", &EyeInHand::eTc, doc::EyeInHand::eTc)
      .def_property_readonly("eVc", &EyeInHand::eVc, doc::EyeInHand::eVc)
      .def_property_readonly("cVe", &EyeInHand::cVe, doc::EyeInHand::cVe)
      .def(
          "bTc",
          [](const EyeInHand& e, const py::object& robot) {
            if (py::isinstance<Robot>(robot)) return e.bTc(robot.cast<const Robot&>());
            return e.bTc(pose_from_python(robot, "robot"));
          },
          py::arg("robot"), vs_doc(doc::EyeInHand::bTc, R"doc(
Parameters
----------
robot : Robot or array_like, shape (4, 4)
    The robot (its current bTe(q) is used), or an end-effector pose bTe in the base frame.
)doc"))
      .def("end_effector_twist", &EyeInHand::end_effector_twist, py::arg("c_twist"), named_errors,
           vs_doc(doc::EyeInHand::end_effector_twist, R"doc(
Parameters
----------
c_twist : array_like, shape (6,)
    Camera twist (v, omega) in the camera frame c, m/s and rad/s.
)doc"))
      .def("camera_twist", &EyeInHand::camera_twist, py::arg("e_twist"), named_errors,
           vs_doc(doc::EyeInHand::camera_twist, R"doc(
Parameters
----------
e_twist : array_like, shape (6,)
    End-effector twist (v, omega) in the end-effector frame e, m/s and rad/s.
)doc"))
      .def("camera_jacobian", &EyeInHand::camera_jacobian, py::arg("robot"),
           vs_doc(doc::EyeInHand::camera_jacobian, R"doc(
Parameters
----------
robot : Robot
    The robot carrying the camera, at its current q.
)doc"))
      .def(
          "joint_velocities",
          [](const EyeInHand& e, const Robot& robot, const Twist& c_twist, double threshold,
             double max_damping) {
            return e.joint_velocities(robot, c_twist, damping(threshold, max_damping));
          },
          py::arg("robot"), py::arg("c_twist"), py::kw_only(), py::arg("singular_threshold") = 0.05,
          py::arg("max_damping") = 0.05, named_errors,
          vs_doc(doc::EyeInHand::joint_velocities, R"doc(
Parameters
----------
robot : Robot
c_twist : array_like, shape (6,)
    (v, omega) of the camera in its own frame, m/s and rad/s.)doc",
                 kDampingDoc, R"doc(

Returns
-------
JointVelocities
    achieved_twist is the end-effector twist; camera_twist(achieved_twist) is the camera's.
)doc"))
      .def("__repr__", &EyeInHand::repr);
}

}  // namespace

void bind_robots(py::module_& m) {
  def_joint_limits(m);
  def_joint_velocities(m);
  def_step_result(m);
  def_inverse_kinematics_result(m);
  def_robot(m);
  def_free_flying_camera(m);
  def_cartesian_gantry(m);
  def_pa10_arm(m);
  def_eye_in_hand(m);
}

}  // namespace visualservo::bindings
