#pragma once
/// A servo task: one object per task that turns sensor measurements into the twist of the
/// controlled frame (and the end effector), with a status. The same code path as simulate().

#include <Eigen/Core>
#include <Eigen/SVD>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "visualservo/control/control_law.hpp"
#include "visualservo/servo/feature_stack.hpp"
#include "visualservo/servo/measurement.hpp"
#include "visualservo/servo/servo_options.hpp"
#include "visualservo/servo/servo_status.hpp"

namespace visualservo {

/// What one Servo::update returns. Arrays are sized once the desired features are set; no
/// heap allocation per update.
struct ServoOutput {
  ServoStatus status = ServoStatus::kOk;
  /// Twist (v, omega) of the controlled frame in that frame (m/s, rad/s), after saturation;
  /// zero unless status is kOk.
  Twist twist = Twist::Zero();
  /// The same motion as the end-effector twist, twist_transform(eTc) * twist.
  Twist twist_e = Twist::Zero();
  /// Error e = s - s* (m,) and interaction matrix L (m, 6) of the update.
  Eigen::VectorXd error;
  InteractionMatrix interaction_matrix;
  /// ||e|| (||b|| for the laws on A and b), the gain lambda(||e||) used (1/s), the condition
  /// number of L (see ControlOutput), its numerical rank and the saturation factor in (0, 1].
  double error_norm = 0.0;
  double gain = 0.0;
  double condition_number = 0.0;
  int rank = 0;
  double saturation_scale = 1.0;
  /// Numerical state of the inversion of L (ControlLaw; of J in joint space).
  ControlStatus control_status = ControlStatus::kOk;
  /// Joint velocities (n,) when a robot Jacobian was given (set_joint_state), else empty:
  /// qdot = -lambda (L cVe eJe)^+ e + P g (A and b of the partitioned and photometric laws in
  /// place of L and e), and the secondary part P g alone.
  Eigen::VectorXd qdot;
  /// The projected secondary part P g of qdot (n,), else None.
  Eigen::VectorXd qdot_secondary;
  /// Weight in [0, 1] of the norm law and projector (Projector::kNorm; 0 otherwise).
  double norm_weight = 0.0;
  /// Row weights w (m,) of the robust or matched-points law (ControlLaw::compute_weighted: 0
  /// for the rows of unmatched points), else empty; the number of matched points (n without
  /// Measurement::ids).
  Eigen::VectorXd weights;
  int matched_points = 0;
  /// Time (s) of the update; 0 when none was given (has_time false): never NaN.
  double time = 0.0;
  bool has_time = false;
};

/// What a running Servo carries from one update to the next, beyond the model, options and
/// task it was built from (Servo::state, Servo::restore): a servo rebuilt from those and
/// restored from its state gives the next output bit for bit as the original would. The
/// features are functions of the desired measurement and of the current one, so the state
/// holds the desired measurement (replayed into the task) and the last update's s, not the
/// features themselves.
struct ServoState {
  /// False: no desired state (then `desired` is unused).
  bool has_desired = false;
  /// The measurement the desired state was last set from, its 3D part included.
  Measurement desired;
  /// The output of the last update, and s of that update (empty: no update since the desired
  /// state was set).
  ServoOutput output;
  Eigen::VectorXd value;
  /// ||e|| of the first update (-1: none yet; the norm projector's reference).
  double first_error_norm = -1.0;
  /// Smooth start: started, its start time (s) and first outputs.
  bool started = false;
  double t0 = 0.0;
  Twist twist0 = Twist::Zero(), twist_e0 = Twist::Zero();
  Eigen::VectorXd qdot0;
  /// Joint space: on, the robot Jacobian eJe (6, n), q (n,), the secondary task g (n,), and
  /// the last joint-space task matrix J (m, n) and J^t e (n,) (projector()).
  bool joint_space = false;
  Eigen::MatrixXd eJe;
  Eigen::VectorXd q, g;
  Eigen::MatrixXd J;
  Eigen::VectorXd Jte;
  int joint_rank = 0;
  /// Eye-to-hand: the end-effector pose was given, and its twist transforms cVe and eVc.
  bool has_bTe = false;
  Matrix6d V_ce = Matrix6d::Identity(), V_ec_eth = Matrix6d::Identity();
  /// The controlled camera DoF.
  std::array<bool, 6> dof = {true, true, true, true, true, true};
};

/// One visual servo task (ViSP users: a vpServo). Built once from the scheme and the models
/// the controller knows; the desired state is set from a desired pose (set_desired_pose) or
/// taught by showing (set_desired_measurement); then per sample update(measurement, t).
///
/// The control law is v = -lambda L^+ e, eq. (44) (v = -lambda L^-1 e with the closed-form
/// inverse of the pose schemes, eq. 72; v = -lambda A^+ b with the law's own A and b for
/// partitioned IBVS, ControlLaw::compute_partitioned, and for photometric servoing, its 6-row
/// form of L^t L), saturated, and moved to the end effector through eTc (ControlLaw). Eye-to-hand
/// (Configuration::kEyeToHand, set_end_effector_pose every sample), s_dot = -L cVe v_e, so the
/// end-effector twist is twist_e = -eVc v with v the law's twist (the camera's motion relative to
/// the target). Joint space (set_joint_state every sample, ViSP's EYEINHAND_L_cVe_eJe): qdot =
/// -lambda J^+ e with J = L cVe eJe (m x n, any number n of joints; -L cVe eJe eye-to-hand; A and b
/// in place of L and e where the scheme's law has them, so that the camera twist of n >= 6
/// independent joints is the Cartesian law's), plus the secondary tasks (set_secondary_task,
/// joint-limit avoidance) projected by the Projector; twist and twist_e are then those the joint
/// velocities produce. The twist saturation applies to the Cartesian law only. With
/// ThreeDSource::kEstimated the 3D part of each measurement (depths, 3D points, pose) is estimated
/// from its pixels, by POSIT or by the rig, exactly as in simulate(). A numerical failure is a
/// status of the output (never an exception, never NaN); bad input (wrong shapes or counts, NaN,
/// non-positive depths, update before a desired state) throws std::invalid_argument naming the
/// argument.
///
/// Pixels are given as the image shows them: with a model camera that has lens distortion
/// (Camera::has_distortion) Servo undistorts them (Camera::try_undistort) before POSIT and the
/// features, which work on undistorted pixels; without distortion they are used as given.
///
/// Per update there is no heap allocation once the first update has sized the workspaces
/// (ThreeDSource::kTrue or POSIT; the stereo rigid fit allocates small temporaries).
class Servo {
 public:
  /// Validates the model and options (std::invalid_argument naming the field).
  Servo(const ServoModel& model, const ServoOptions& options);
  /// A task built from a stack of features instead of options.scheme (which it ignores): the
  /// same law, gains, saturation, joint space, secondary tasks, joint-limit avoidance, smooth
  /// start, eye-to-hand, 3D estimation and statuses as a named scheme. A stack of one member
  /// without selection or given desired value runs that member's own law (a named scheme's
  /// feature: its closed-form inverse, its partitioned law). std::invalid_argument for an empty
  /// stack.
  Servo(const ServoModel& model, const ServoOptions& options, FeatureStack features);
  ~Servo();
  Servo(Servo&&) noexcept;
  Servo& operator=(Servo&&) noexcept;
  Servo(const Servo&) = delete;
  Servo& operator=(const Servo&) = delete;

  /// s* from the desired pose cdTo of the object in the desired controlled frame, measured
  /// through the models (the target model is required; every point must be in front of the
  /// camera).
  void set_desired_pose(const Pose& cdTo);
  /// s* taught by showing: the measurement at the goal (its 3D part estimated from the pixels
  /// with ThreeDSource::kEstimated; std::invalid_argument naming "measurement" if that fails).
  void set_desired_measurement(const Measurement& desired);
  /// s* from a measurement whose 3D part is used as given, whatever the ThreeDSource.
  void set_desired_measurement_with_3d(const Measurement& desired);

  /// Fills the 3D part (points, depths, cTo) of `m` from its pixels, by POSIT (model camera)
  /// or the rig (triangulation and rigid fit). False if the estimate failed or put a point at
  /// or behind the camera. Requires the target model (n >= 4).
  bool estimate_3d(Measurement& m);

  /// One control sample at time t (s; NaN: none). With ThreeDSource::kEstimated the 3D part of
  /// `m` is estimated from its pixels first (a failure is the status kEstimationFailed).
  const ServoOutput& update(const Measurement& m,
                            double t = std::numeric_limits<double>::quiet_NaN());
  /// One control sample whose 3D part is used as given (simulate() uses it to hold the 3D data
  /// between samples of a slower 3D rate).
  const ServoOutput& update_with_3d(const Measurement& m,
                                    double t = std::numeric_limits<double>::quiet_NaN());

  /// Joint-space control from now on: the robot Jacobian eJe (6 x n, frame e, translation
  /// first) and the joint positions q (n,; needed by joint-limit avoidance, else may be empty)
  /// of the coming update. Call at every sample.
  void set_joint_state(const Eigen::Ref<const Eigen::MatrixXd>& eJe,
                       const Eigen::Ref<const Eigen::VectorXd>& q);
  /// Back to the Cartesian law (no joint velocities).
  void clear_joint_state();
  bool joint_space() const { return joint_space_; }
  /// A secondary joint velocity g (n,) projected in the null space of the task and added at
  /// every update (empty: none).
  void set_secondary_task(const Eigen::Ref<const Eigen::VectorXd>& g);
  /// Eye-to-hand: the current end-effector pose bTe in the robot base frame (every sample).
  void set_end_effector_pose(const Pose& bTe);
  /// The camera DoF the task controls (ViSP's setCameraDoF): mask (v_x, v_y, v_z, omega_x,
  /// omega_y, omega_z). Cartesian law: the others get a zero twist, and the law is
  /// v_k = -lambda (L S)^+ e on the columns S of the controlled ones. Joint space: the task
  /// Jacobian is J = L S S^t cVe eJe (the uncontrolled camera DoF leave the task; the joints
  /// may still move the camera along them) and qdot = -lambda J^+ e, full rank meaning as many
  /// independent rows as controlled DoF (or joints, if fewer). std::invalid_argument naming
  /// "dof" for a mask with no DoF.
  void set_controlled_dof(const std::array<bool, 6>& dof);
  const std::array<bool, 6>& controlled_dof() const { return dof_; }
  /// Appends a member to the stack (stacked() only; FeatureStack::add): the desired state is
  /// cleared, set it again (set_desired_*).
  void add_feature(std::unique_ptr<TaskFeature> feature, std::vector<Eigen::Index> select = {},
                   Eigen::VectorXd desired = Eigen::VectorXd());
  /// True for a task built from a stack of features (no scheme).
  bool stacked() const { return stacked_; }
  /// The task's feature stack: the given one, or the named scheme's (make_scheme_stack: e.g.
  /// ibvs_depth = scaled_image_points + point_depths).
  const FeatureStack& feature_stack() const { return *task_; }
  /// The state of this servo now (see ServoState; allocates).
  ServoState state() const;
  /// Takes `state` (from state() of a servo built from the same model, options and task):
  /// replays its desired measurement into the task, then sets the rest.
  /// std::invalid_argument naming "state" for arrays of inconsistent sizes.
  void restore(const ServoState& state);
  /// Restart the smooth start at the next update (e.g. after a stop).
  void restart();
  /// The projector P of the last joint-space update (n x n; allocates).
  Eigen::MatrixXd projector() const;

  bool has_desired() const;
  /// True once an update has computed s, e and L (false again after set_desired_*).
  bool has_value() const;
  /// s, s* and e of the last update (zero before), dimension m.
  const Eigen::VectorXd& value() const;
  /// s* (m,).
  const Eigen::VectorXd& desired() const;
  /// e = s - s* of the last update (m,).
  const Eigen::VectorXd& error() const;
  /// L of the last update (m, 6).
  const InteractionMatrix& interaction_matrix() const;
  /// Number of feature coordinates m (0 before a desired state).
  Eigen::Index feature_dimension() const;

  /// The output of the last update.
  const ServoOutput& output() const { return output_; }
  ServoStatus status() const { return output_.status; }
  /// The control law (gain, saturation, eTc, the last raw output).
  const ControlLaw& law() const { return law_; }
  const ServoModel& model() const { return model_; }
  /// The options the servo was built with.
  const ServoOptions& options() const { return options_; }
  /// True if the controlled frame is the rig's cyclopean frame.
  bool uses_rig() const { return uses_rig_; }
  /// The camera of the controlled frame (the model camera, or the rig's camera).
  const Camera& camera() const { return camera_; }
  std::string repr() const;

  class MatchedPoints;

 private:
  const ServoOutput& update_on_estimated_points(double t);
  void finish_construction();
  void masked_law(const FeatureBase& f, double t);
  void size_output();
  /// `m` itself without lens distortion; otherwise a copy (workspace undistorted_) whose pixels
  /// are undistorted by the model camera (nullptr if that fails): the features and POSIT work
  /// on undistorted pixels (docs/conventions.md).
  const Measurement* undistorted(const Measurement& m);
  void joint_law(const FeatureBase& f);
  void fail(ServoStatus status, double t);

  ServoModel model_;
  ServoOptions options_;
  bool uses_rig_ = false;
  Camera camera_;
  ControlLaw law_;
  std::unique_ptr<FeatureStack> task_;  // the scheme's stack (make_scheme_stack) or the given one
  bool stacked_ = false;
  std::array<bool, 6> dof_ = {true, true, true, true, true, true};
  bool all_dof_ = true;
  Eigen::MatrixXd J_dof_;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd_dof_;
  Eigen::VectorXd u_dof_;
  class Estimator;
  std::unique_ptr<Estimator> estimator_;
  Measurement work_;
  Measurement undistorted_;
  std::unique_ptr<MatchedPoints> matched_;  // the full measurement of matched points
  ServoOutput output_;
  Eigen::VectorXd zero_;  // s before the first update
  // Joint space.
  bool joint_space_ = false;
  Matrix6d V_ce_;  // cVe (signed -cVe eye-to-hand)
  Eigen::MatrixXd eJe_, cJ_, J_;
  Eigen::VectorXd q_, g_, g_total_, ue_, w_, Jte_;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd_;
  int joint_rank_ = 0;
  double first_error_norm_ = -1.0;
  // Eye-to-hand.
  bool has_bTe_ = false;
  Matrix6d V_ec_eth_;  // eVc of the current cTe (eye-to-hand)
  // Smooth start.
  bool started_ = false;
  double t0_ = 0.0;
  Twist twist0_ = Twist::Zero(), twist_e0_ = Twist::Zero();
  Eigen::VectorXd qdot0_;
  // Cold data, last (the hot members above keep their places).
  Eigen::MatrixXd cJ_dof_;    // cVe eJe with the uncontrolled DoF's rows zeroed
  Measurement desired_;       // what set_desired_measurement_with_3d last received
  Eigen::VectorXd restored_;  // s of a restored state, until the features have one
};

}  // namespace visualservo
