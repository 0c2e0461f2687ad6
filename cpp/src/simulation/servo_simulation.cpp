#include "visualservo/simulation/servo_simulation.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "visualservo/core/all_finite.hpp"
#include "visualservo/core/checks.hpp"
#include "visualservo/geometry/exp_twist.hpp"
#include "visualservo/geometry/pose.hpp"
#include "visualservo/geometry/rotation.hpp"
#include "visualservo/geometry/targets.hpp"
#include "visualservo/geometry/twist_transform.hpp"
#include "visualservo/robots/free_flying.hpp"

namespace visualservo {

namespace {

// Relative to the poses' translations: a straight distance at or below this is round-off.
constexpr double kRoundOffDistance = 1e-12;

int period_in_steps(double rate, double dt, const char* name) {
  if (rate == 0.0) return 1;
  const double steps = 1.0 / (rate * dt);
  const double whole = std::round(steps);
  if (whole < 1.0 || std::abs(steps - whole) > 1e-6 * steps) {
    fail_argument(name, "must make 1 / (rate dt) a whole number of control steps >= 1 (dt = " +
                            std::to_string(dt) + " s gives " + std::to_string(steps) + ")");
  }
  return static_cast<int>(whole);
}

// Camera pose error of cTo against cdTo: translation (m) and rotation angle (rad) of c*Tc.
std::pair<double, double> pose_error(const Pose& cTo, const Pose& cdTo) {
  const Pose dTc = cdTo * inverse(cTo);
  return {dTc.translation().norm(), thetau_unchecked(dTc.linear()).norm()};
}

// The squared distance of p to the segment [a, b] (its square root is the distance: norm() is
// sqrt(squaredNorm())).
double squared_distance_to_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                   const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).squaredNorm();
}

// The history grows by whole rows, each appended with one range insert into the reserved
// storage (a copy), not value by value.
void append_values(std::vector<double>& out, const double* values, std::size_t count) {
  out.insert(out.end(), values, values + count);
}

void append_pose(std::vector<double>& out, const Pose& T) {
  const double* m = T.matrix().data();  // column-major; the history is row-major
  double row_major[16];
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) row_major[4 * r + c] = m[r + 4 * c];
  append_values(out, row_major, 16);
}

// Points (n, 2) or (1, 6), row-major and contiguous: their values in order.
template <class Matrix>
void append_rows(std::vector<double>& out, const Matrix& m) {
  static_assert(Matrix::IsRowMajor || Matrix::ColsAtCompileTime == 1);
  append_values(out, m.data(), static_cast<std::size_t>(m.size()));
}

}  // namespace

namespace {
bool uses_rig(const SimulationSetup& s, const SimulationOptions& o) {
  return is_stereo(o.servo.scheme) || !s.camera;
}

// The controller's models: its camera (when a camera is simulated) and rig, the target, eTc.
ServoModel controller_model(const SimulationSetup& s, const SimulationOptions& o) {
  ServoModel m;
  m.configuration = o.configuration;
  if (o.configuration == Configuration::kEyeToHand) {
    // The fixed camera in the world (base) frame, where it sees the target at cTo.
    const Pose wTe = s.robot ? s.robot->bTe() : s.cTo * inverse(s.eTo);
    m.bTc = wTe * s.eTo * inverse(s.cTo);
  }
  if (s.camera) m.camera = s.controller_camera ? *s.controller_camera : *s.camera;
  if (s.rig) m.rig = s.controller_rig ? *s.controller_rig : *s.rig;
  m.target = s.controller_target ? *s.controller_target : s.target;
  m.eTc = s.controller_eTc ? *s.controller_eTc : s.eTc;
  if (s.robot) {
    m.joint_lower = s.robot->lower_limits();
    m.joint_upper = s.robot->upper_limits();
  }
  return m;
}

// Validates before the members that need a valid setup are built.
const SimulationSetup& validated(const SimulationSetup& s, const SimulationOptions& o) {
  validate_options(o);
  validate_setup(s, o);
  return s;
}
}  // namespace

void validate_setup(const SimulationSetup& s, const SimulationOptions& o) {
  if (o.servo.scheme == Scheme::kPhotometric) {
    fail_argument("scheme",
                  "'photometric' measures images of a textured plane: run it with "
                  "simulate_photometric, or drive Servo('photometric') with rendered "
                  "images (simulate senses points)");
  }
  require_finite(s.target, "target");
  const Eigen::Index minimum =
      (is_pose_scheme(o.servo.scheme) || o.servo.three_d == ThreeDSource::kEstimated) ? 4 : 3;
  if (s.target.rows() < minimum) {
    fail_argument("target", "scheme '" + std::string(scheme_name(o.servo.scheme)) +
                                "' needs at least " + std::to_string(minimum) + " points, got " +
                                std::to_string(s.target.rows()));
  }
  if (is_stereo(o.servo.scheme) && !s.rig) {
    fail_argument("rig", "scheme '" + std::string(scheme_name(o.servo.scheme)) +
                             "' needs a stereo rig (rig=StereoRig(...))");
  }
  if (is_monocular_image_scheme(o.servo.scheme) && !s.camera) {
    fail_argument("camera", "scheme '" + std::string(scheme_name(o.servo.scheme)) +
                                "' is monocular: it needs camera=Camera(...)");
  }
  if (!s.camera && !s.rig) fail_argument("camera", "a camera or a stereo rig is required");
  if (s.controller_rig && !s.rig) fail_argument("controller_rig", "given without a rig");
  require_finite(s.cTo.matrix(), "cTo");
  require_finite(s.cdTo.matrix(), "cdTo");
  require_rotation(s.cTo.linear(), "cTo");
  require_rotation(s.cdTo.linear(), "cdTo");
  require_finite(s.eTc.matrix(), "eTc");
  require_rotation(s.eTc.linear(), "eTc");
  require_finite(s.eTo.matrix(), "eTo");
  require_rotation(s.eTo.linear(), "eTo");
  if (o.servo.joint_limit_avoidance.enabled && !s.robot) {
    fail_argument("joint_limit_avoidance", "needs a robot (its joint limits)");
  }
  if (s.controller_eTc) require_rotation(s.controller_eTc->linear(), "controller_eTc");
  if (s.controller_target) {
    require_finite(*s.controller_target, "controller_target");
    if (s.controller_target->rows() != s.target.rows()) {
      fail_argument("controller_target",
                    "must have as many points as target (" + std::to_string(s.target.rows()) + ")");
    }
  }
  const Points3 initial = transform_points(s.cTo, s.target);
  const Points3 desired = transform_points(s.cdTo, s.target);
  require_target_in_front(initial, "cTo");
  require_target_in_front(desired, "cdTo");
  const bool rig = uses_rig(s, o);
  const Camera& camera = rig ? s.rig->camera() : *s.camera;
  Points2 left, right;
  bool visible;
  if (rig) {
    s.rig->try_project(desired, left, right);
    visible = camera.all_in_view(left) && camera.all_in_view(right);
  } else {
    camera.try_project(desired, left);
    visible = camera.all_in_view(left);
  }
  if (!visible) {
    fail_argument("cdTo",
                  "the target is not entirely in the image at the desired pose, so the "
                  "desired features cannot be measured");
  }
  if (o.record_history) {
    // The history of a run that never converges: every sample, up to max_time / dt + 2.
    const double n = static_cast<double>(s.target.rows());
    const double m = is_pose_scheme(o.servo.scheme)          ? 6.0
                     : o.servo.scheme == Scheme::kIbvs       ? 2.0 * n
                     : o.servo.scheme == Scheme::kStereoIbvs ? 4.0 * n
                                                             : 3.0 * n;
    const double per_sample = 8.0 * (1.0 + 16.0 + 16.0 + 2.0 * n * (rig ? 2.0 : 1.0) + 2.0 * m +
                                     6.0 + 1.0 + (s.robot ? 22.0 : 0.0));
    const double samples = std::ceil(o.max_time / o.dt) + 2.0;
    const double bytes = per_sample * samples;
    if (bytes > kMaxHistoryBytes) {
      std::ostringstream os;
      os << "recording the history of up to " << samples << " samples (max_time / dt) could take "
         << bytes / 1e9 << " GB, more than the " << kMaxHistoryBytes / 1e9
         << " GB allowed: lower max_time or set record_history=False";
      fail_argument("max_time", os.str());
    }
  }
}

ServoSimulation::ServoSimulation(const SimulationSetup& setup, const SimulationOptions& options)
    : setup_(validated(setup, options)),
      options_(options),
      servo_(controller_model(setup, options), options.servo),
      noise_(options.sensor.noise, options.sensor.noise_u, options.sensor.noise_v, options.seed) {
  const bool rig = uses_rig(setup_, options_);
  period_2d_ = period_in_steps(options_.sensor.rate_2d, options_.dt, "rate_2d");
  const double rate_3d = options_.sensor.rate_3d > 0.0   ? options_.sensor.rate_3d
                         : options_.sensor.rate_2d > 0.0 ? options_.sensor.rate_2d
                                                         : 0.0;
  period_3d_ = period_in_steps(rate_3d, options_.dt, "rate_3d");
  if (period_3d_ % period_2d_ != 0) {
    fail_argument("rate_3d", "must divide the 2D rate (3D data comes from the images)");
  }
  max_steps_ = static_cast<long>(std::ceil(options_.max_time / options_.dt - 1e-9));

  eye_to_hand_ = options_.configuration == Configuration::kEyeToHand;
  joint_space_ = options_.joint_space || options_.servo.joint_limit_avoidance.enabled;
  eVc_ = twist_transform(servo_.model().eTc);
  if (setup_.robot) robot_ = setup_.robot->clone();
  cTo_ = setup_.cTo;
  if (!eye_to_hand_) {
    // The world: the object frame for a free-flying camera, the robot base otherwise.
    if (robot_) {
      const Pose wTc0 = robot_->bTe() * setup_.eTc;
      wTo_ = wTc0 * setup_.cTo;
    } else {
      wTo_ = Pose::Identity();
    }
    wTc_ = wTo_ * inverse(cTo_);
    moving_start_ = wTc_;
    moving_goal_ = wTo_ * inverse(setup_.cdTo);
  } else {
    // The target moves with the end effector; the camera stays where it sees it at cTo.
    wTe_ = robot_ ? robot_->bTe() : setup_.cTo * inverse(setup_.eTo);
    wTo_ = wTe_ * setup_.eTo;
    wTc_ = wTo_ * inverse(cTo_);
    moving_start_ = wTo_;
    moving_goal_ = wTc_ * setup_.cdTo;
  }
  reference_distance_ = std::max(setup_.cTo.translation().norm(), setup_.cdTo.translation().norm());

  // Desired features from the desired pose, measured without noise (teaching by showing).
  Measurement desired;
  points_c_ = transform_points(setup_.cdTo, setup_.target);
  if (rig) {
    setup_.rig->try_project(points_c_, desired.pixels, desired.right);
  } else {
    setup_.camera->try_project(points_c_, desired.pixels);
  }
  const Pose true_cTo = cTo_;
  cTo_ = setup_.cdTo;  // measure_3d reads the true pose and points of the current state
  if (!measure_3d(desired)) {
    fail_argument("cdTo", "the pose estimate at the desired pose failed");
  }
  cTo_ = true_cTo;
  servo_.set_desired_measurement_with_3d(desired);
  goal_pixels_ = desired.pixels;

  // History storage, reserved once.
  const int n = static_cast<int>(setup_.target.rows());
  result_.scheme = options_.servo.scheme;
  result_.points = n;
  result_.stereo = rig;
  result_.has_robot = robot_ != nullptr;
  result_.feature_dimension = static_cast<int>(servo_.feature_dimension());
  if (options_.record_history) {
    // Reserved for up to 4096 samples, then grown as the run goes (validate_setup refused a
    // worst case above kMaxHistoryBytes).
    const std::size_t N = std::min<std::size_t>(static_cast<std::size_t>(max_steps_) + 2, 4096);
    const std::size_t m = static_cast<std::size_t>(std::max(result_.feature_dimension, 1));
    result_.t.reserve(N);
    result_.cTo.reserve(16 * N);
    result_.wTc.reserve(16 * N);
    if (robot_) result_.wTe.reserve(16 * N), result_.q.reserve(6 * N);
    result_.pixels.reserve(2 * n * N);
    if (rig) result_.pixels_right.reserve(2 * n * N);
    result_.features.reserve(m * N);
    result_.error.reserve(m * N);
    result_.velocity.reserve(6 * N);
    result_.condition.reserve(N);
  }
  const Camera& true_camera = rig ? setup_.rig->camera() : *setup_.camera;
  result_.image_width = true_camera.width();
  result_.image_height = true_camera.height();
  if (robot_) {
    result_.metrics.min_joint_limit_distance = robot_->joint_limit_distance();
    result_.joint_lower.assign(robot_->lower_limits().data(), robot_->lower_limits().data() + 6);
    result_.joint_upper.assign(robot_->upper_limits().data(), robot_->upper_limits().data() + 6);
  }
  // A start and goal that differ by the round-off of composing the poses (a rotation about a
  // fixed centre, computed through wTo and cdTo) are the same place: the straight distance is
  // 0 and the path ratio does not apply, instead of a path divided by 1e-17 m.
  const double straight = (moving_goal_.translation() - moving_start_.translation()).norm();
  const double pose_scale =
      std::max({moving_start_.translation().norm(), moving_goal_.translation().norm(),
                setup_.cTo.translation().norm(), setup_.cdTo.translation().norm()});
  result_.metrics.straight_distance = straight > kRoundOffDistance * pose_scale ? straight : 0.0;
}

ServoSimulation::~ServoSimulation() = default;

bool ServoSimulation::measure_3d(Measurement& m) {
  if (options_.servo.three_d == ThreeDSource::kTrue) {
    m.points = points_c_;
    m.depths = points_c_.col(2);
    m.cTo = cTo_;
  } else if (!servo_.estimate_3d(m)) {  // the estimate of a real loop, from the noisy pixels
    return false;
  }
  const double scale = options_.sensor.depth_scale;
  if (scale != 1.0) {  // a biased depth sensor (in place: no allocation per step)
    m.points *= scale;
    m.depths *= scale;
    m.cTo.translation() *= scale;
  }
  return true;
}

bool ServoSimulation::sense() {
  transform_points_into(cTo_, setup_.target, points_c_);
  const Camera& camera = result_.stereo ? setup_.rig->camera() : *setup_.camera;
  bool projected;
  double border = 0.0;
  if (result_.stereo) {
    projected = setup_.rig->try_project(points_c_, true_pixels_, true_right_);
    if (projected) {
      border = std::min(camera.border_distance(true_pixels_), camera.border_distance(true_right_));
    }
  } else {
    projected = camera.try_project(points_c_, true_pixels_);
    if (projected) border = camera.border_distance(true_pixels_);
  }
  SimulationMetrics& metrics = result_.metrics;
  if (projected) {
    // Over the samples with every point in front (docs/conventions.md, "Missing measurements").
    metrics.min_border_distance =
        metrics.min_border_distance ? std::min(*metrics.min_border_distance, border) : border;
    if (step_index_ == 0) start_pixels_ = true_pixels_;
    // The largest distance is the square root of the largest square (sqrt is monotonic and
    // correctly rounded): one square root per step instead of one per point, same value.
    double largest2 = 0.0;
    for (Eigen::Index i = 0; i < true_pixels_.rows(); ++i) {
      largest2 = std::max(largest2, squared_distance_to_segment(true_pixels_.row(i).transpose(),
                                                                start_pixels_.row(i).transpose(),
                                                                goal_pixels_.row(i).transpose()));
    }
    metrics.max_pixel_excursion = std::max(metrics.max_pixel_excursion, std::sqrt(largest2));
  }
  if (!projected || border < 0.0) {
    in_view_ = false;
    return false;
  }

  if (step_index_ % period_2d_ == 0) {
    // The previous sample is kept for a delayed sensor only (copying the whole measurement
    // every step was ~3 % of a 4-point IBVS iteration, for nothing without delay).
    if (options_.sensor.delay && step_index_ > 0) previous_ = current_;
    current_.pixels = true_pixels_;
    noise_.apply_in_place(current_.pixels);
    if (options_.sensor.quantization > 0.0) {
      quantize_in_place(current_.pixels, options_.sensor.quantization);
    }
    if (result_.stereo) {
      current_.right = true_right_;
      noise_.apply_in_place(current_.right);
      if (options_.sensor.quantization > 0.0) {
        quantize_in_place(current_.right, options_.sensor.quantization);
      }
    }
    if (!all_finite(current_.pixels) || !all_finite(current_.right)) {
      // Noise or quantization overflowed (e.g. an enormous amplitude): the sensor failed.
      pending_ = SimulationStatus::kDiverged;
      current_.pixels = true_pixels_;
      current_.right = true_right_;
      used_ = &current_;
      return true;
    }
    if (step_index_ % period_3d_ == 0 && !measure_3d(current_)) return false;
    used_ = (options_.sensor.delay && step_index_ > 0) ? &previous_ : &current_;
  }
  return true;
}

void ServoSimulation::record(const Twist& twist) {
  if (!options_.record_history) {
    ++result_.samples;
    return;
  }
  result_.t.push_back(time_);
  append_pose(result_.cTo, cTo_);
  append_pose(result_.wTc, wTc_);
  if (robot_) {
    append_pose(result_.wTe, eye_to_hand_ ? wTe_ : wTc_ * inverse(setup_.eTc));
    append_values(result_.q, robot_->q().data(), static_cast<std::size_t>(robot_->q().size()));
  }
  append_rows(result_.pixels, used_->pixels.rows() ? used_->pixels : true_pixels_);
  if (result_.stereo)
    append_rows(result_.pixels_right, used_->right.rows() ? used_->right : true_right_);
  // Zero before the first update computed features (a run that ends at step 0).
  const bool has_value = servo_.has_value();
  const Eigen::VectorXd& s = servo_.value();
  const Eigen::VectorXd& e = servo_.error();
  const Eigen::Index m = result_.feature_dimension;
  const std::size_t count = static_cast<std::size_t>(m);
  if (has_value && s.size() == m) {
    append_values(result_.features, s.data(), count);
  } else {
    result_.features.insert(result_.features.end(), count, 0.0);
  }
  if (has_value && e.size() == m) {
    append_values(result_.error, e.data(), count);
  } else {
    result_.error.insert(result_.error.end(), count, 0.0);
  }
  append_values(result_.velocity, twist.data(), 6);
  result_.condition.push_back(servo_.law().last().condition_number);
  ++result_.samples;
}

void ServoSimulation::apply(const Twist& twist) {
  const Eigen::Vector3d position_before = moving_position();
  const ServoOutput& out = servo_.output();
  const Pose wTc_before = wTc_, wTo_before = wTo_, wTe_before = wTe_;
  if (!robot_) {
    if (eye_to_hand_) {
      wTe_ = wTe_ * exp_twist(out.twist_e, options_.dt);
      wTo_ = wTe_ * setup_.eTo;
    } else {
      wTc_ = wTc_ * exp_twist(twist, options_.dt);
    }
  } else {
    const JointVelocities jv = robot_->joint_velocities(out.twist_e);
    if (!jv.qdot.allFinite()) {  // an enormous twist overflowed the inversion
      pending_ = SimulationStatus::kDiverged;
      return;
    }
    if (options_.robot_singular_threshold > 0.0 &&
        jv.min_singular_value < options_.robot_singular_threshold) {
      pending_ = SimulationStatus::kRobotSingular;
      return;
    }
    const StepResult stepped =
        robot_->step(servo_.joint_space() ? JointVector(out.qdot) : jv.qdot, options_.dt);
    if (eye_to_hand_) {
      wTe_ = robot_->bTe();
      wTo_ = wTe_ * setup_.eTo;
    } else {
      wTc_ = robot_->bTe() * setup_.eTc;
    }
    std::optional<double>& closest = result_.metrics.min_joint_limit_distance;
    if (const std::optional<double> d = robot_->joint_limit_distance()) {
      closest = closest ? std::min(*closest, *d) : *d;
    }
    if (stepped.limit_reached) pending_ = SimulationStatus::kJointLimit;
  }
  const Pose cTo = inverse(wTc_) * wTo_;
  const double moved = (moving_position() - position_before).norm();
  if (!all_finite(cTo.matrix()) || !std::isfinite(moved) ||
      !std::isfinite(result_.metrics.path_length + moved)) {
    // The step overflowed (an enormous twist): keep the last finite state and end the run.
    wTc_ = wTc_before;
    wTo_ = wTo_before;
    wTe_ = wTe_before;
    pending_ = SimulationStatus::kDiverged;
    return;
  }
  cTo_ = cTo;
  result_.metrics.path_length += moved;
}

Eigen::Vector3d ServoSimulation::moving_position() const {
  return eye_to_hand_ ? wTo_.translation() : wTc_.translation();
}

void ServoSimulation::finish(SimulationStatus status) {
  result_.status = status;
  SimulationMetrics& metrics = result_.metrics;
  const auto [translation_error, rotation_error] = pose_error(cTo_, setup_.cdTo);
  metrics.final_translation_error = translation_error;
  metrics.final_rotation_error = rotation_error;
  if (status == SimulationStatus::kConverged) metrics.time_to_converge = time_;
  if (metrics.straight_distance > 0.0) {
    metrics.path_ratio = metrics.path_length / metrics.straight_distance;
  } else {
    // Does not apply: a path to where the camera already was has no ratio (docs/conventions.md).
    metrics.path_ratio = metrics.path_length > 0.0 ? std::nullopt : std::optional<double>(1.0);
  }
}

ServoSimulation::Claim::Claim(ServoSimulation& simulation) : simulation_(simulation) {
  const std::thread::id self = std::this_thread::get_id();
  std::thread::id free;
  if (simulation_.owner_.compare_exchange_strong(free, self, std::memory_order_acq_rel)) {
    owner_ = true;
  } else if (free != self) {
    throw std::logic_error(
        "ServoSimulation: step() or run() is already running on another thread; one "
        "ServoSimulation is stepped by one thread at a time (make one per thread)");
  }
}

ServoSimulation::Claim::~Claim() {
  if (owner_) simulation_.owner_.store(std::thread::id(), std::memory_order_release);
}

SimulationStatus ServoSimulation::step() {
  const Claim claim(*this);
  return advance();
}

SimulationStatus ServoSimulation::advance() {
  if (result_.status != SimulationStatus::kRunning) return result_.status;
  const Twist zero = Twist::Zero();
  if (!sense()) {
    record(zero);
    const bool estimated = options_.servo.three_d == ThreeDSource::kEstimated;
    finish(in_view_ && estimated ? SimulationStatus::kEstimationFailed
                                 : SimulationStatus::kLeftFieldOfView);
    return result_.status;
  }
  // Convergence: the rotation error (an arccos / atan2) only once the translation is within
  // its tolerance; the same values as pose_error.
  // The rotation of c*Tc (a 3 x 3 product) only then too: the translation part of
  // cdTo * inverse(cTo) on its own is the same expression as in Eigen's product of poses.
  const Pose cTo_inverse = inverse(cTo_);
  const Eigen::Vector3d dtc =
      setup_.cdTo.linear() * cTo_inverse.translation() + setup_.cdTo.translation();
  if (dtc.norm() < options_.tolerance_translation &&
      thetau_unchecked((setup_.cdTo * cTo_inverse).linear()).norm() < options_.tolerance_rotation) {
    record(zero);
    finish(SimulationStatus::kConverged);
    return result_.status;
  }
  if (pending_ != SimulationStatus::kRunning) {
    record(zero);
    finish(pending_);
    return result_.status;
  }
  if (step_index_ >= max_steps_) {
    record(zero);
    finish(SimulationStatus::kMaxTime);
    return result_.status;
  }
  const ServoOutput* out = nullptr;
  try {
    if (joint_space_) {
      if (robot_) {
        servo_.set_joint_state(robot_->jacobian(), robot_->q());
      } else {
        servo_.set_joint_state(eVc_, Eigen::VectorXd());
      }
    }
    if (eye_to_hand_) servo_.set_end_effector_pose(wTe_);
    out = &servo_.update_with_3d(*used_, time_);
  } catch (const std::invalid_argument&) {
    out = nullptr;
  }
  if (out == nullptr) {
    record(zero);
    finish(options_.servo.three_d == ThreeDSource::kEstimated ? SimulationStatus::kEstimationFailed
                                                              : SimulationStatus::kDiverged);
    return result_.status;
  }
  if (out->status == ServoStatus::kSingular) {
    record(zero);
    finish(SimulationStatus::kSingular);
    return result_.status;
  }
  if (out->status != ServoStatus::kOk) {
    record(zero);
    finish(SimulationStatus::kDiverged);
    return result_.status;
  }
  twist_ = out->twist;
  record(twist_);
  apply(twist_);
  ++step_index_;
  ++result_.iterations;
  time_ = options_.dt * static_cast<double>(step_index_);
  if (!(cTo_.translation().norm() <= options_.divergence_factor * reference_distance_)) {
    pending_ = SimulationStatus::kDiverged;
  }
  return result_.status;
}

const SimulationResult& ServoSimulation::run() {
  const Claim claim(*this);
  while (advance() == SimulationStatus::kRunning) {
  }
  return result_;
}

SimulationResult simulate(const SimulationSetup& setup, const SimulationOptions& options) {
  ServoSimulation simulation(setup, options);
  simulation.run();
  // Moved, not copied: a copy of a 500-sample history (~250 kB, 13 allocations) was a sixth
  // of a 500-iteration run with history.
  return simulation.take_result();
}

// The batch's shared state: task slots filled in order by add(), published through `ready`;
// workers claim indices from `next` (in index order) and wait for their task to be added.
struct SimulationBatch::State {
  std::size_t count = 0;
  std::vector<SimulationSetup> setups;
  std::vector<SimulationOptions> options;
  std::vector<SimulationResult> results;
  std::size_t added = 0;  // by the adding thread only
  std::atomic<std::size_t> ready{0};
  std::atomic<std::size_t> next{0};
  // The lowest failed task index (count: none): tasks above it no longer start, tasks below it
  // still do (a worker may claim one just before another fails), so the error rethrown is the
  // first in task order.
  std::atomic<std::size_t> lowest_failure{0};
  std::atomic<bool> stopped{false};  // dropped before finish()
  bool closed = false;               // under mutex: no task will be added any more
  std::mutex mutex;
  std::condition_variable task_added;
  std::exception_ptr failure;
  std::size_t failure_index = 0;
  std::vector<std::thread> pool;
  bool finished = false;

  // True once task i is added; false if the batch was closed before it was.
  bool wait_for(std::size_t i) {
    if (ready.load(std::memory_order_acquire) > i) return true;
    std::unique_lock<std::mutex> lock(mutex);
    task_added.wait(lock, [&] { return ready.load(std::memory_order_acquire) > i || closed; });
    return ready.load(std::memory_order_acquire) > i;
  }

  void work() {
    for (std::size_t i = next++; i < count; i = next++) {
      if (!wait_for(i) || stopped.load(std::memory_order_relaxed) ||
          i > lowest_failure.load(std::memory_order_relaxed)) {
        return;
      }
      try {
        ServoSimulation simulation(setups[i], options[i]);
        simulation.run();
        results[i] = simulation.take_result();
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (i < failure_index) {
          failure_index = i;
          failure = std::current_exception();
          lowest_failure.store(i, std::memory_order_relaxed);
        }
      }
    }
  }

  void close_and_join() {
    {
      std::lock_guard<std::mutex> lock(mutex);
      closed = true;
    }
    task_added.notify_all();
    for (auto& thread : pool) thread.join();
    pool.clear();
  }
};

SimulationBatch::SimulationBatch(std::size_t count, int threads) : state_(new State) {
  if (threads < 0) fail_argument("threads", "must be >= 0");
  if (threads > kMaxSimulationThreads) {
    fail_argument("threads", "must be <= " + std::to_string(kMaxSimulationThreads) + ", got " +
                                 std::to_string(threads));
  }
  State& b = *state_;
  b.count = count;
  b.failure_index = count;
  b.lowest_failure.store(count);
  b.setups.resize(count);
  b.options.resize(count);
  b.results.resize(count);
  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t workers =
      std::min<std::size_t>(count, threads == 0 ? hardware : static_cast<unsigned>(threads));
  // workers - 1 pool threads: the calling thread is the last worker once it has added every
  // task (finish), so that no more threads are runnable than `threads`, also while the tasks
  // are added (three runnable threads on two cores cost the runs context switches).
  if (workers > 1) {
    b.pool.reserve(workers - 1);
    try {
      for (std::size_t k = 0; k + 1 < workers; ++k) b.pool.emplace_back([&b] { b.work(); });
    } catch (...) {  // a thread could not be started: stop those that were, then report it
      b.stopped.store(true, std::memory_order_relaxed);
      b.close_and_join();
      throw;
    }
  }
}

SimulationBatch::~SimulationBatch() {
  if (!state_->finished) {
    state_->stopped.store(true, std::memory_order_relaxed);
    state_->close_and_join();
  }
}

void SimulationBatch::add(SimulationSetup setup, const SimulationOptions& options) {
  State& b = *state_;
  if (b.finished || b.added >= b.count) {
    fail_argument("add", "the batch already holds its " + std::to_string(b.count) + " tasks");
  }
  b.setups[b.added] = std::move(setup);
  b.options[b.added] = options;
  ++b.added;
  {
    std::lock_guard<std::mutex> lock(b.mutex);  // a worker may be about to wait for this task
    b.ready.store(b.added, std::memory_order_release);
  }
  b.task_added.notify_all();
}

std::vector<SimulationResult> SimulationBatch::finish() {
  State& b = *state_;
  if (b.finished) fail_argument("finish", "was already called");
  if (b.added < b.count) {
    fail_argument("finish", "only " + std::to_string(b.added) + " of the " +
                                std::to_string(b.count) + " tasks were added");
  }
  b.finished = true;
  b.work();  // the calling thread runs the tasks not yet taken (one thread: all, in order)
  if (!b.pool.empty()) b.close_and_join();
  if (b.failure) std::rethrow_exception(b.failure);
  return std::move(b.results);
}

std::vector<SimulationResult> simulate_many(const std::vector<SimulationSetup>& setups,
                                            const std::vector<SimulationOptions>& options,
                                            int threads) {
  if (options.size() != setups.size() && options.size() != 1) {
    fail_argument("options", "must have one element or as many as the setups (" +
                                 std::to_string(setups.size()) + "), got " +
                                 std::to_string(options.size()));
  }
  // Each task is validated by its own run (ServoSimulation's constructor), on the worker
  // threads: validating every task first on the calling thread made a serial part of ~2 us per
  // task (transform, projection and history-size checks). A failure stops
  // the workers from taking new tasks; tasks are taken in index order, so every task before the
  // failed one has started, and the exception of the lowest failed index is rethrown, the one
  // a validation in order would have raised. The copies into the batch are made while the
  // first tasks run.
  SimulationBatch batch(setups.size(), threads);
  for (std::size_t i = 0; i < setups.size(); ++i) {
    batch.add(setups[i], options.size() == 1 ? options[0] : options[i]);
  }
  return batch.finish();
}

}  // namespace visualservo
