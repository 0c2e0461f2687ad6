#include "visualservo/servo/servo.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "visualservo/core/all_finite.hpp"
#include "visualservo/core/checks.hpp"
#include "visualservo/estimation/posit.hpp"
#include "visualservo/estimation/rigid_pose.hpp"
#include "visualservo/features/ellipse_features.hpp"
#include "visualservo/features/image_point_features.hpp"
#include "visualservo/features/line_features.hpp"
#include "visualservo/features/pbvs_camera_pose_features.hpp"
#include "visualservo/features/pbvs_object_pose_features.hpp"
#include "visualservo/features/points_3d_features.hpp"
#include "visualservo/features/points_with_depth_features.hpp"
#include "visualservo/features/pose_fp_features.hpp"
#include "visualservo/features/stereo_disparity_features.hpp"
#include "visualservo/features/stereo_image_point_features.hpp"
#include "visualservo/features/two_and_half_d_features.hpp"
// The polar, partitioned and moment families.
#include "visualservo/features/degenerate_feature.hpp"
#include "visualservo/features/partitioned_ibvs_features.hpp"
#include "visualservo/features/photometric_features.hpp"
#include "visualservo/features/point_moment_features.hpp"
#include "visualservo/features/polar_point_features.hpp"
#include "visualservo/geometry/circles.hpp"
#include "visualservo/geometry/lines.hpp"
#include "visualservo/geometry/pose.hpp"
#include "visualservo/geometry/rotation.hpp"
#include "visualservo/geometry/targets.hpp"
#include "visualservo/geometry/twist_transform.hpp"
#include "visualservo/servo/matched_points.hpp"
#include "visualservo/servo/scheme_stack.hpp"
#include "visualservo/servo/task_feature.hpp"

namespace visualservo {

namespace {

const Camera& controlled_camera(const ServoModel& model, const ServoOptions& options) {
  validate_servo_options(options);
  validate_servo_model(model, options);
  return servo_uses_rig(model, options) ? model.rig->camera() : *model.camera;
}

// to = from, as one run of values when the sizes already agree (every update after the first):
// Eigen's assignment of dynamic-size objects with its alignment steps cost ~260 instructions
// for an 8 x 6 L (callgrind).
template <class Matrix>
void copy_same_size(const Matrix& from, Matrix& to) {
  if (to.rows() == from.rows() && to.cols() == from.cols()) {
    std::copy_n(from.data(), from.size(), to.data());
  } else {
    to = from;
  }
}

const Eigen::VectorXd& empty_vector() {
  static const Eigen::VectorXd empty;
  return empty;
}

}  // namespace

/// The 3D-data estimator of ThreeDSource::kEstimated with a monocular camera: POSIT.
class Servo::Estimator {
 public:
  // A coplanar model is always refined: on pixels with detection noise (0.1 px) the unrefined
  // coplanar POSIT stops at a spurious fixed point on most fronto-parallel views, which would
  // end a servo that a refined pose (both candidates refined, the better kept) carries on.
  Estimator(const Points3& target, bool refine) : posit(target) {
    options.refine = refine || posit.kind() == ModelKind::kCoplanar;
  }
  Posit posit;
  PositOptions options;
};

Servo::Servo(const ServoModel& model, const ServoOptions& options)
    : model_(model),
      options_(options),
      camera_(controlled_camera(model, options)),
      law_(options.gain, options.singular_threshold, options.condition_limit) {
  uses_rig_ = servo_uses_rig(model_, options_);
  task_ = make_scheme_stack(options_.scheme, options_.interaction, camera_, model_.rig, uses_rig_,
                            model_.target, model_.plane);
  if (options_.three_d == ThreeDSource::kEstimated && !uses_rig_) {
    estimator_ = std::make_unique<Estimator>(model_.target, options_.refine_pose);
  }
  finish_construction();
}

namespace {
// The scheme a feature stack is validated as: one that runs with a camera or a rig and has
// no checks of its own.
ServoOptions stack_options(const ServoOptions& options) {
  ServoOptions o = options;
  o.scheme = Scheme::kPoints3d;
  return o;
}
}  // namespace

Servo::Servo(const ServoModel& model, const ServoOptions& options, FeatureStack features)
    : model_(model),
      options_(stack_options(options)),
      camera_(controlled_camera(model, options_)),
      law_(options.gain, options.singular_threshold, options.condition_limit) {
  if (features.size() == 0) fail_argument("features", "a task needs at least one feature");
  uses_rig_ = !model_.camera;
  stacked_ = true;
  task_ = std::make_unique<FeatureStack>(std::move(features));
  if (options_.three_d == ThreeDSource::kEstimated && !uses_rig_) {
    estimator_ = std::make_unique<Estimator>(model_.target, options_.refine_pose);
  }
  finish_construction();
}

// What both constructors set once the task is built: the law's saturation, eTc and robust
// weights, the matched points' workspace and the twist transforms.
void Servo::finish_construction() {
  law_.set_saturation(options_.max_linear_speed, options_.max_angular_speed);
  law_.set_eTc(model_.eTc);
  law_.set_robust(
      RobustWeights(options_.robust, options_.robust_tuning, options_.robust_min_scale));
  matched_ = std::make_unique<MatchedPoints>();
  V_ce_ = twist_transform(inverse(model_.eTc));
  V_ec_eth_ = Matrix6d::Identity();
}

void Servo::add_feature(std::unique_ptr<TaskFeature> feature, std::vector<Eigen::Index> select,
                        Eigen::VectorXd desired) {
  if (!stacked_) {
    fail_argument("feature", "this servo runs a named scheme: build it from a list of features");
  }
  task_->add(std::move(feature), std::move(select), std::move(desired));
  size_output();
  first_error_norm_ = -1.0;
  started_ = false;
}

void Servo::set_controlled_dof(const std::array<bool, 6>& dof) {
  int count = 0;
  for (bool b : dof) count += b ? 1 : 0;
  if (count == 0) fail_argument("dof", "the task must control at least one camera DoF");
  dof_ = dof;
  all_dof_ = count == 6;
}

void Servo::masked_law(const FeatureBase& f, double t) {
  // v_k = -lambda (L S)^+ e on the controlled columns; the others zero.
  const InteractionMatrix& L = f.interaction_matrix();
  const Eigen::VectorXd& e = f.error();
  Eigen::Index k = 0;
  for (bool b : dof_) k += b ? 1 : 0;
  if (J_dof_.rows() != L.rows() || J_dof_.cols() != k) J_dof_.resize(L.rows(), k);
  for (Eigen::Index c = 0, j = 0; c < 6; ++c) {
    if (dof_[c]) J_dof_.col(j++) = L.col(c);
  }
  const double error_norm = e.norm();
  output_.error_norm = error_norm;
  svd_dof_.compute(J_dof_, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& sigma = svd_dof_.singularValues();
  const Eigen::Index n = sigma.size();
  const Eigen::Index full = std::min<Eigen::Index>(n, k);
  int rank = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (sigma(i) > options_.singular_threshold * sigma(0) && sigma(i) > 0.0) ++rank;
  }
  const double condition =
      sigma(full - 1) > 0.0 ? sigma(0) / sigma(full - 1) : std::numeric_limits<double>::infinity();
  const double lambda = options_.gain.value(error_norm);
  output_.gain = lambda;
  output_.rank = rank;
  output_.condition_number = condition;
  output_.control_status = rank < full                            ? ControlStatus::kSingular
                           : condition > options_.condition_limit ? ControlStatus::kIllConditioned
                                                                  : ControlStatus::kOk;
  if (rank < full || condition > options_.condition_limit) {
    fail(ServoStatus::kSingular, t);
    return;
  }
  u_dof_.noalias() = svd_dof_.matrixU().transpose() * e;
  for (Eigen::Index i = 0; i < n; ++i) u_dof_(i) = i < rank ? u_dof_(i) / sigma(i) : 0.0;
  Twist twist = Twist::Zero();
  {
    Eigen::Index j = 0;
    for (Eigen::Index c = 0; c < 6; ++c) {
      if (dof_[c]) twist(c) = -lambda * svd_dof_.matrixV().row(j++).dot(u_dof_);
    }
  }
  double scale = 1.0;
  const double vn = twist.head<3>().norm(), wn = twist.tail<3>().norm();
  if (vn > options_.max_linear_speed) scale = std::min(scale, options_.max_linear_speed / vn);
  if (wn > options_.max_angular_speed) scale = std::min(scale, options_.max_angular_speed / wn);
  twist *= scale;
  output_.saturation_scale = scale;
  if (!twist.allFinite()) {
    fail(ServoStatus::kNonFinite, t);
    return;
  }
  output_.status = ServoStatus::kOk;
  output_.twist = twist;
  if (model_.configuration == Configuration::kEyeToHand) {
    output_.twist_e.noalias() = -V_ec_eth_ * twist;
  } else {
    output_.twist_e.noalias() = twist_transform(model_.eTc) * twist;
  }
}

Servo::~Servo() = default;
Servo::Servo(Servo&&) noexcept = default;
Servo& Servo::operator=(Servo&&) noexcept = default;

bool Servo::estimate_3d(Measurement& m) {
  if (model_.target.rows() < 4) {
    fail_argument("target", "3D estimation needs a target model of at least 4 points");
  }
  try {
    if (!uses_rig_) {
      if (!estimator_) {
        estimator_ = std::make_unique<Estimator>(model_.target, options_.refine_pose);
      }
      const Points2* pixels = &m.pixels;
      if (camera_.has_distortion()) {  // POSIT on undistorted pixels
        if (undistorted_.pixels.rows() != m.pixels.rows())
          undistorted_.pixels.resize(m.pixels.rows(), 2);
        if (!camera_.try_undistort(m.pixels, undistorted_.pixels)) return false;
        pixels = &undistorted_.pixels;
      }
      const PoseEstimate estimate =
          estimator_->posit.estimate(*pixels, camera_, estimator_->options);
      if (estimate.status != PoseStatus::kConverged &&
          estimate.status != PoseStatus::kMaxIterations) {
        return false;
      }
      m.cTo = estimate.cTo;
      transform_points_into(m.cTo, model_.target, m.points);
    } else {
      m.points = model_.rig->triangulate(m.pixels, m.right);
      m.cTo = fit_rigid_pose(model_.target, m.points);
    }
  } catch (const std::invalid_argument&) {
    return false;  // e.g. a non-positive disparity or a degenerate image
  }
  m.depths = m.points.col(2);
  return m.depths.minCoeff() > 0.0;
}

void Servo::set_desired_pose(const Pose& cdTo) {
  require_finite(cdTo.matrix(), "cdTo");
  require_rotation(cdTo.linear(), "cdTo");
  if (!stacked_ && options_.scheme == Scheme::kPhotometric) {  // the desired image rendered
    Measurement d;
    d.cTo = cdTo;
    set_desired_measurement_with_3d(d);
    return;
  }
  if (model_.target.rows() < 3) {
    fail_argument("target", "set_desired_pose needs the target model (at least 3 points)");
  }
  Measurement d;
  d.cTo = cdTo;
  d.points = transform_points(cdTo, model_.target);
  for (Eigen::Index i = 0; i < d.points.rows(); ++i) {
    if (!(d.points(i, 2) > 0.0)) {
      fail_argument("cdTo", "target point " + std::to_string(i) +
                                " is at or behind the camera (Z <= 0) at this pose");
    }
  }
  d.depths = d.points.col(2);
  if (uses_rig_) {
    model_.rig->try_project(d.points, d.pixels, d.right);
  } else {
    camera_.try_project(d.points, d.pixels);
  }
  set_desired_measurement_with_3d(d);
}

void Servo::set_desired_measurement(const Measurement& desired) {
  if (options_.three_d == ThreeDSource::kTrue) {
    set_desired_measurement_with_3d(desired);
    return;
  }
  Measurement d = desired;
  if (!estimate_3d(d)) {
    fail_argument("measurement", "the 3D estimate from the desired pixels failed");
  }
  set_desired_measurement_with_3d(d);
}

void Servo::set_desired_measurement_with_3d(const Measurement& desired) {
  const Measurement* d = undistorted(desired);
  if (d == nullptr) {
    fail_argument("measurement", "the model camera cannot undistort the desired pixels");
  }
  task_->set_desired(*d);
  const bool rig_points = uses_rig_ && options_.scheme == Scheme::kPoints3d;
  const Eigen::Index n = rig_points ? d->points.rows() : d->pixels.rows();
  matched_->set_desired(*d, matched_layout(options_.scheme, uses_rig_, n, feature_dimension()));
  if (&desired != &desired_) desired_ = desired;
  restored_.resize(0);
  const Eigen::VectorXd qdot = output_.qdot, qdot_secondary = output_.qdot_secondary;
  size_output();
  output_.qdot = qdot;
  output_.qdot_secondary = qdot_secondary;
  first_error_norm_ = -1.0;
  started_ = false;
}

const Measurement* Servo::undistorted(const Measurement& m) {
  if (uses_rig_ || !camera_.has_distortion() || m.pixels.rows() == 0) return &m;
  if (&m != &undistorted_) undistorted_ = m;  // same sizes after the first: no allocation
  if (!camera_.try_undistort(m.pixels, undistorted_.pixels)) return nullptr;
  return &undistorted_;
}

void Servo::size_output() {
  const Eigen::Index m = feature_dimension();
  output_ = ServoOutput();
  output_.error = Eigen::VectorXd::Zero(m);
  output_.interaction_matrix = InteractionMatrix::Zero(m, 6);
  zero_ = Eigen::VectorXd::Zero(m);
}

// The law on the matched points estimated into work_.points (triangulated, or from POSIT's
// pose): their depths must be positive, and what the features refuse is the estimate's fault
// (the ids and pixels were checked before), so both end the update kEstimationFailed.
const ServoOutput& Servo::update_on_estimated_points(double t) {
  work_.depths = work_.points.col(2);
  if (!(work_.depths.minCoeff() > 0.0)) {
    fail(ServoStatus::kEstimationFailed, t);
    return output_;
  }
  try {
    return update_with_3d(work_, t);
  } catch (const std::invalid_argument&) {
    fail(ServoStatus::kEstimationFailed, t);
    return output_;
  }
}

const ServoOutput& Servo::update(const Measurement& m, double t) {
  if (options_.three_d == ThreeDSource::kTrue) return update_with_3d(m, t);
  if (!has_desired()) fail_argument("update", "set the desired state (set_desired_*) first");
  if (m.ids.size() != 0) {
    // The pose from the matched points alone (POSIT on the model points of their ids), then the
    // law on their rows with the depths of that pose. A new estimator per update: the subset
    // changes from frame to frame (this path allocates, unlike three_d='true').
    if (stacked_ || !scheme_takes_matched_points(options_.scheme, uses_rig_)) {
      fail_argument("ids",
                    "matched points need a point scheme (ibvs, ibvs_depth, polar, points3d, "
                    "stereo_ibvs, stereo_disparity)");
    }
    if (!all_dof_) fail_argument("ids", "matched points do not combine with a DoF mask");
    if (uses_rig_) {
      // A rig: the matched points triangulated one by one (each from its left and right
      // pixels), then the law on their rows.
      matched_->check(m, true, true, false);  // bad ids, pixels or right pixels throw
      work_.ids = m.ids;
      work_.pixels = m.pixels;
      work_.right = m.right;
      try {
        work_.points = model_.rig->triangulate(m.pixels, m.right);
      } catch (const std::invalid_argument&) {
        fail(ServoStatus::kEstimationFailed, t);  // e.g. a non-positive disparity
        return output_;
      }
      return update_on_estimated_points(t);
    }
    matched_->expand(m);  // checks the ids, pixels and depths first: bad input throws
    const Eigen::Index k = m.ids.size();
    if (k < std::max<Eigen::Index>(4, matched_->min_points(options_.min_points))) {
      output_.matched_points = static_cast<int>(k);
      fail(ServoStatus::kTooFewPoints, t);  // POSIT needs 4 points
      return output_;
    }
    Points3 subset(k, 3);
    for (Eigen::Index j = 0; j < k; ++j) subset.row(j) = model_.target.row(m.ids(j));
    work_.pixels = m.pixels;
    work_.ids = m.ids;
    try {
      Estimator estimator(subset, options_.refine_pose);
      const Points2* pixels = &m.pixels;
      Points2 undistorted_pixels;
      if (camera_.has_distortion()) {
        if (!camera_.try_undistort(m.pixels, undistorted_pixels)) {
          fail(ServoStatus::kEstimationFailed, t);
          return output_;
        }
        pixels = &undistorted_pixels;
      }
      const PoseEstimate estimate = estimator.posit.estimate(*pixels, camera_, estimator.options);
      if (estimate.status != PoseStatus::kConverged &&
          estimate.status != PoseStatus::kMaxIterations) {
        fail(ServoStatus::kEstimationFailed, t);
        return output_;
      }
      work_.cTo = estimate.cTo;
      transform_points_into(work_.cTo, subset, work_.points);
    } catch (const std::invalid_argument&) {
      fail(ServoStatus::kEstimationFailed, t);  // e.g. a degenerate subset
      return output_;
    }
    return update_on_estimated_points(t);
  }
  work_.ids.resize(0);
  work_.pixels = m.pixels;
  if (uses_rig_) work_.right = m.right;
  if (!estimate_3d(work_)) {
    fail(ServoStatus::kEstimationFailed, t);
    return output_;
  }
  try {
    return update_with_3d(work_, t);
  } catch (const std::invalid_argument&) {
    // The pixels passed the estimator: what the features refuse is its output.
    fail(ServoStatus::kEstimationFailed, t);
    return output_;
  }
}

void Servo::fail(ServoStatus status, double t) {
  output_.status = status;
  output_.has_time = std::isfinite(t);
  output_.time = output_.has_time ? t : 0.0;
  output_.twist.setZero();
  output_.twist_e.setZero();
  output_.qdot.setZero();
  output_.qdot_secondary.setZero();
}

void Servo::set_joint_state(const Eigen::Ref<const Eigen::MatrixXd>& eJe,
                            const Eigen::Ref<const Eigen::VectorXd>& q) {
  if (eJe.rows() != 6 || eJe.cols() < 1) {
    fail_argument("eJe", "must be 6 x n (n >= 1 joints), got " + std::to_string(eJe.rows()) +
                             " x " + std::to_string(eJe.cols()));
  }
  require_finite(eJe, "eJe");
  const Eigen::Index n = eJe.cols();
  if (q.size() != 0 && q.size() != n) {
    fail_argument("q", "must have one position per joint (" + std::to_string(n) + "), got " +
                           std::to_string(q.size()));
  }
  require_finite(q, "q");
  if (options_.joint_limit_avoidance.enabled) {
    if (q.size() != n) fail_argument("q", "joint-limit avoidance needs the joint positions");
    if (model_.joint_lower.size() != n) {
      fail_argument("eJe", "has " + std::to_string(n) + " joints but the joint limits have " +
                               std::to_string(model_.joint_lower.size()));
    }
  }
  if (eJe_.cols() != n) {
    output_.qdot = Eigen::VectorXd::Zero(n);
    output_.qdot_secondary = Eigen::VectorXd::Zero(n);
    qdot0_ = Eigen::VectorXd::Zero(n);
    g_total_ = Eigen::VectorXd::Zero(n);
    Jte_ = Eigen::VectorXd::Zero(n);
  }
  eJe_ = eJe;
  q_ = q;
  joint_space_ = true;
}

void Servo::clear_joint_state() {
  joint_space_ = false;
  eJe_.resize(6, 0);
  output_.qdot.resize(0);
  output_.qdot_secondary.resize(0);
}

void Servo::set_secondary_task(const Eigen::Ref<const Eigen::VectorXd>& g) {
  require_finite(g, "g");
  g_ = g;
}

void Servo::set_end_effector_pose(const Pose& bTe) {
  require_finite(bTe.matrix(), "bTe");
  require_rotation(bTe.linear(), "bTe");
  if (model_.configuration != Configuration::kEyeToHand) {
    fail_argument("bTe", "only an eye-to-hand servo needs the end-effector pose");
  }
  const Pose cTe = inverse(model_.bTc) * bTe;
  V_ce_ = -twist_transform(cTe);              // s_dot = -L cVe v_e
  V_ec_eth_ = twist_transform(inverse(cTe));  // eVc
  has_bTe_ = true;
}

void Servo::restart() { started_ = false; }

ServoState Servo::state() const {
  ServoState s;
  s.has_desired = has_desired();
  if (s.has_desired) s.desired = desired_;
  s.output = output_;
  if (has_value()) s.value = value();
  s.first_error_norm = first_error_norm_;
  s.started = started_;
  s.t0 = t0_;
  s.twist0 = twist0_;
  s.twist_e0 = twist_e0_;
  s.qdot0 = qdot0_;
  s.joint_space = joint_space_;
  s.eJe = eJe_;
  s.q = q_;
  s.g = g_;
  s.J = J_;
  s.Jte = Jte_;
  s.joint_rank = joint_rank_;
  s.has_bTe = has_bTe_;
  s.V_ce = V_ce_;
  s.V_ec_eth = V_ec_eth_;
  s.dof = dof_;
  return s;
}

void Servo::restore(const ServoState& s) {
  if (s.joint_space && (s.eJe.rows() != 6 || s.eJe.cols() < 1 || s.qdot0.size() > s.eJe.cols() ||
                        s.J.cols() != (s.J.size() == 0 ? 0 : s.eJe.cols()) ||
                        s.Jte.size() > s.eJe.cols() || s.joint_rank < 0)) {
    fail_argument("state", "its joint-space arrays have inconsistent sizes");
  }
  if (!std::isfinite(s.t0) || !all_finite(s.V_ce) || !all_finite(s.V_ec_eth)) {
    fail_argument("state", "holds non-finite values");
  }
  if (s.has_desired) {
    set_desired_measurement_with_3d(s.desired);
    const Eigen::Index m = feature_dimension();
    if (s.output.error.size() != m || s.output.interaction_matrix.rows() != m ||
        (s.value.size() != 0 && s.value.size() != m)) {
      fail_argument("state", "its feature dimension differs from this servo's task (" +
                                 std::to_string(m) + ")");
    }
  }
  set_controlled_dof(s.dof);
  if (s.joint_space) {
    set_joint_state(s.eJe, s.q);
  } else {
    joint_space_ = false;
    eJe_ = s.eJe;
    q_ = s.q;
  }
  set_secondary_task(s.g);
  J_ = s.J;
  Jte_ = s.Jte;
  joint_rank_ = s.joint_rank;
  if (J_.size() != 0) svd_.compute(J_, Eigen::ComputeThinU | Eigen::ComputeThinV);
  has_bTe_ = s.has_bTe;
  V_ce_ = s.V_ce;
  V_ec_eth_ = s.V_ec_eth;
  output_ = s.output;
  restored_ = s.value;
  first_error_norm_ = s.first_error_norm;
  started_ = s.started;
  t0_ = s.t0;
  twist0_ = s.twist0;
  twist_e0_ = s.twist_e0;
  qdot0_ = s.qdot0;
}

namespace {
// 0 below 1/2, 1 above 1, a C1 cubic in between.
double hand_over(double x) {
  if (x >= 1.0) return 1.0;
  if (x <= 0.5) return 0.0;
  const double u = 2.0 * (x - 0.5);
  return u * u * (3.0 - 2.0 * u);
}
}  // namespace

void Servo::joint_law(const FeatureBase& f) {
  // The law's matrix and vector: the task's A and b where it has them (the partitioned law; the
  // photometric law's 6-row form of L^t L), as the Cartesian law takes them, else L and e.
  // Matched points: the rows of the unmatched ones zero (J's SVD is that of the matched rows).
  const InteractionMatrix* A = task_->control_matrix();
  const bool matched = !A && matched_->in_use();
  const Eigen::VectorXd& e = A         ? *task_->control_error()
                             : matched ? matched_->masked_error(f)
                                       : f.error();
  const Eigen::Index n = eJe_.cols();
  cJ_.noalias() = V_ce_ * eJe_;
  // A DoF mask: J = L S S^t cVe eJe, the rows of the uncontrolled camera DoF zeroed.
  const Eigen::MatrixXd* cJ_task = &cJ_;
  Eigen::Index controlled = 6;
  if (!all_dof_) {
    copy_same_size(cJ_, cJ_dof_);
    for (Eigen::Index c = 0; c < 6; ++c) {
      if (!dof_[c]) {
        cJ_dof_.row(c).setZero();
        --controlled;
      }
    }
    cJ_task = &cJ_dof_;
  }
  J_.noalias() = (A         ? *A
                  : matched ? matched_->masked_matrix(f)
                            : f.interaction_matrix()) *
                 *cJ_task;
  const double error_norm = e.norm();
  output_.error_norm = error_norm;
  if (!J_.allFinite()) {
    fail(ServoStatus::kNonFinite,
         output_.has_time ? output_.time : std::numeric_limits<double>::quiet_NaN());
    return;
  }
  svd_.compute(J_, Eigen::ComputeThinU | Eigen::ComputeThinV);
  if (svd_.info() != Eigen::Success) {
    // Finite J whose SVD still failed: its outputs are undefined.
    fail(ServoStatus::kNonFinite,
         output_.has_time ? output_.time : std::numeric_limits<double>::quiet_NaN());
    return;
  }
  const Eigen::VectorXd& sigma = svd_.singularValues();
  const Eigen::Index k = sigma.size();
  const Eigen::Index full = std::min<Eigen::Index>(k, controlled);
  int rank = 0;
  for (Eigen::Index i = 0; i < k; ++i) {
    if (sigma(i) > options_.singular_threshold * sigma(0) && sigma(i) > 0.0) ++rank;
  }
  joint_rank_ = rank;
  const double condition =
      sigma(full - 1) > 0.0 ? sigma(0) / sigma(full - 1) : std::numeric_limits<double>::infinity();
  const double lambda = options_.gain.value(error_norm);
  output_.gain = lambda;
  output_.rank = rank;
  output_.condition_number = condition;
  output_.saturation_scale = 1.0;
  output_.control_status = rank < full                            ? ControlStatus::kSingular
                           : condition > options_.condition_limit ? ControlStatus::kIllConditioned
                                                                  : ControlStatus::kOk;
  if (rank < full) {
    fail(ServoStatus::kSingular,
         output_.has_time ? output_.time : std::numeric_limits<double>::quiet_NaN());
    return;
  }
  // Main task: qdot = -lambda J^+ e (truncated SVD).
  ue_.noalias() = svd_.matrixU().transpose() * e;
  for (Eigen::Index i = 0; i < k; ++i) ue_(i) = i < rank ? ue_(i) / sigma(i) : 0.0;
  output_.qdot.noalias() = svd_.matrixV() * ue_;
  output_.qdot *= -lambda;
  // Secondary tasks: the user's g and the joint-limit gradient, g = -kappa grad h.
  bool secondary = false;
  if (g_.size() == n) {
    g_total_ = g_;
    secondary = true;
  } else if (g_.size() != 0) {
    fail_argument("g", "the secondary task has " + std::to_string(g_.size()) +
                           " joints but eJe has " + std::to_string(n));
  } else {
    g_total_.setZero();
  }
  const JointLimitAvoidance& jla = options_.joint_limit_avoidance;
  if (jla.enabled) {
    for (Eigen::Index i = 0; i < n; ++i) {
      const double range = model_.joint_upper(i) - model_.joint_lower(i);
      if (!std::isfinite(range)) continue;  // an unlimited joint
      const double low = model_.joint_lower(i) + jla.activation * range;
      const double high = model_.joint_upper(i) - jla.activation * range;
      if (q_(i) > high) g_total_(i) -= jla.gain * (q_(i) - high);
      if (q_(i) < low) g_total_(i) -= jla.gain * (q_(i) - low);
    }
    secondary = true;
  }
  if (secondary) {
    // Classical projector: P g = g - V_r V_r^t g.
    w_.noalias() = svd_.matrixV().transpose() * g_total_;
    for (Eigen::Index i = rank; i < k; ++i) w_(i) = 0.0;
    output_.qdot_secondary = g_total_;
    output_.qdot_secondary.noalias() -= svd_.matrixV() * w_;
  } else {
    output_.qdot_secondary.setZero();
  }
  output_.norm_weight = 0.0;
  if (options_.projector == Projector::kNorm && error_norm > 0.0) {
    Jte_.noalias() = J_.transpose() * e;
    const double d = Jte_.squaredNorm();
    const double weight =
        hand_over(error_norm / (options_.norm_switch * std::max(first_error_norm_, error_norm)));
    if (d > 0.0 && weight > 0.0) {
      output_.norm_weight = weight;
      // Main task on ||e||: qdot_n = -lambda ||e||^2 J^t e / ||J^t e||^2; P_n g.
      output_.qdot *= (1.0 - weight);
      output_.qdot.noalias() -= (weight * lambda * error_norm * error_norm / d) * Jte_;
      if (secondary) {
        output_.qdot_secondary *= (1.0 - weight);
        output_.qdot_secondary.noalias() += weight * g_total_;
        output_.qdot_secondary.noalias() -= (weight * Jte_.dot(g_total_) / d) * Jte_;
      }
    }
  }
  output_.qdot += output_.qdot_secondary;
  output_.twist_e.noalias() = eJe_ * output_.qdot;
  output_.twist.noalias() = cJ_ * output_.qdot;
  if (!output_.qdot.allFinite() || !output_.twist.allFinite()) {
    fail(ServoStatus::kNonFinite,
         output_.has_time ? output_.time : std::numeric_limits<double>::quiet_NaN());
    return;
  }
  output_.status = ServoStatus::kOk;
}

Eigen::MatrixXd Servo::projector() const {
  const Eigen::Index n = eJe_.cols();
  if (!joint_space_ || n == 0) fail_argument("projector", "no joint-space update yet");
  const Eigen::MatrixXd V = svd_.matrixV().leftCols(joint_rank_);
  Eigen::MatrixXd P = Eigen::MatrixXd::Identity(n, n) - V * V.transpose();
  if (output_.norm_weight > 0.0) {
    const double d = Jte_.squaredNorm();
    const Eigen::MatrixXd Pn = Eigen::MatrixXd::Identity(n, n) - Jte_ * Jte_.transpose() / d;
    P = (1.0 - output_.norm_weight) * P + output_.norm_weight * Pn;
  }
  return P;
}

const ServoOutput& Servo::update_with_3d(const Measurement& measured, double t) {
  if (!has_desired()) fail_argument("update", "set the desired state (set_desired_*) first");
  const bool smooth = options_.smooth_start > 0.0;
  if (smooth && !std::isfinite(t)) {
    fail_argument("t", "the smooth start needs the time of each update");
  }
  if (model_.configuration == Configuration::kEyeToHand && !has_bTe_) {
    fail_argument("bTe", "eye-to-hand: give the end-effector pose (set_end_effector_pose) first");
  }
  const Measurement* undistorted_measurement = undistorted(measured);
  if (undistorted_measurement == nullptr) {
    fail(ServoStatus::kEstimationFailed, t);  // a pixel outside the lens model
    return output_;
  }
  // Matched points: the full measurement, the unmatched rows masked out of the law.
  const bool matched = measured.ids.size() != 0;
  if (matched) {
    if (stacked_ || !scheme_takes_matched_points(options_.scheme, uses_rig_)) {
      fail_argument("ids",
                    "matched points need a point scheme (ibvs, ibvs_depth, polar, points3d, "
                    "stereo_ibvs, stereo_disparity)");
    }
    matched_->expand(*undistorted_measurement);  // checks the ids first: bad input throws
    output_.matched_points = static_cast<int>(measured.ids.size());
    matched_->set_in_use(true);
    if (measured.ids.size() < matched_->min_points(options_.min_points)) {
      fail(ServoStatus::kTooFewPoints, t);
      return output_;
    }
  } else {
    output_.matched_points = static_cast<int>(matched_->points());
    matched_->set_in_use(false);
  }
  const Measurement& m = matched ? matched_->expanded() : *undistorted_measurement;
  try {
    task_->update(m);
  } catch (const DegenerateFeature& degenerate) {
    // The features are undefined at this configuration (not bad input, which still raises):
    // during a run a status, never NaN nor an exception. An overflow (values near 1e300, depths
    // near 0) is non_finite, every other degenerate case a singular task.
    const bool overflow = dynamic_cast<const FeatureOverflow*>(&degenerate) != nullptr;
    restored_.resize(0);  // the features are left without a value: so is the servo
    fail(overflow ? ServoStatus::kNonFinite : ServoStatus::kSingular, t);
    return output_;
  }
  const FeatureBase& f = *task_->features();
  output_.has_time = std::isfinite(t);
  output_.time = output_.has_time ? t : 0.0;
  const Matrix6d* L_inverse_check = task_->interaction_matrix_inverse();
  if (!all_finite(f.error()) || !all_finite(f.interaction_matrix()) ||
      (L_inverse_check && !all_finite(*L_inverse_check))) {
    fail(ServoStatus::kNonFinite, t);  // e.g. measurements near 1e300 overflow L
    return output_;
  }
  copy_same_size(f.error(), output_.error);
  copy_same_size(f.interaction_matrix(), output_.interaction_matrix);
  if (first_error_norm_ < 0.0) first_error_norm_ = f.error().norm();
  if (joint_space_) {
    if (matched && !all_dof_) fail_argument("ids", "matched points do not combine with a DoF mask");
    joint_law(f);
    if (matched) copy_same_size(matched_->active_rows(), output_.weights);
  } else if (!all_dof_) {
    if (matched) fail_argument("ids", "matched points do not combine with a DoF mask");
    masked_law(f, t);
  } else {
    const Matrix6d* L_inverse = task_->interaction_matrix_inverse();
    const InteractionMatrix* A = task_->control_matrix();  // the partitioned law
    const ControlOutput& out = L_inverse ? law_.compute_with_inverse(*L_inverse, f.error())
                               : A && task_->partitioned_law()
                                   ? law_.compute_partitioned(*A, *task_->control_error())
                               : A ? law_.compute(*A, *task_->control_error())
                                   : matched_->law(law_, f, matched, options_.robust);
    if (!L_inverse && !A && (matched || options_.robust != RobustKind::kNone)) {
      copy_same_size(law_.weights(), output_.weights);
    }
    output_.error_norm = out.error_norm;
    output_.gain = out.gain;
    output_.condition_number = out.condition_number;
    output_.rank = out.rank;
    output_.saturation_scale = out.saturation_scale;
    output_.control_status = out.status;
    if (out.status == ControlStatus::kSingular) {
      fail(ServoStatus::kSingular, t);
    } else if (out.status == ControlStatus::kOverflow || !out.twist.allFinite() ||
               !out.twist_e.allFinite()) {
      fail(ServoStatus::kNonFinite, t);
    } else {
      output_.status = ServoStatus::kOk;
      output_.twist = out.twist;
      if (model_.configuration == Configuration::kEyeToHand) {
        output_.twist_e.noalias() = -V_ec_eth_ * out.twist;  // v_e = -eVc v
      } else {
        output_.twist_e = out.twist_e;
      }
    }
  }
  if (smooth && output_.status == ServoStatus::kOk) {
    // Mansard and Chaumette 2007: subtract the decaying first output, so it starts at zero.
    if (!started_) {
      started_ = true;
      t0_ = t;
      twist0_ = output_.twist;
      twist_e0_ = output_.twist_e;
      if (joint_space_) qdot0_ = output_.qdot;
    }
    const double decay = std::exp(-options_.smooth_start * (t - t0_));
    output_.twist -= decay * twist0_;
    output_.twist_e -= decay * twist_e0_;
    if (joint_space_ && qdot0_.size() == output_.qdot.size()) {
      output_.qdot -= decay * qdot0_;
    }
  }
  return output_;
}

bool Servo::has_desired() const {
  const FeatureBase* f = task_->features();
  return f != nullptr && f->has_desired();
}

bool Servo::has_value() const {
  const FeatureBase* f = task_->features();
  return (f != nullptr && f->has_value()) || restored_.size() != 0;
}

const Eigen::VectorXd& Servo::value() const {
  const FeatureBase* f = task_->features();
  return f && f->has_value() ? f->value() : restored_.size() != 0 ? restored_ : zero_;
}

const Eigen::VectorXd& Servo::desired() const {
  const FeatureBase* f = task_->features();
  return f ? f->desired() : empty_vector();
}

const Eigen::VectorXd& Servo::error() const { return output_.error; }

const InteractionMatrix& Servo::interaction_matrix() const { return output_.interaction_matrix; }

Eigen::Index Servo::feature_dimension() const {
  const FeatureBase* f = task_->features();
  return f ? f->dimension() : 0;
}

std::string Servo::repr() const {
  std::ostringstream os;
  if (stacked_) {
    os << "Servo(features='" << task_->name() << "'";
  } else {
    os << "Servo(scheme='" << scheme_name(options_.scheme) << "'";
  }
  os << ", gain=" << law_.gain().repr() << ", three_d='" << three_d_source_name(options_.three_d)
     << "', features=" << feature_dimension() << ", status='" << servo_status_name(status())
     << "')";
  return os.str();
}

}  // namespace visualservo
