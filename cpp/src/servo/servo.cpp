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
// features-a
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

namespace visualservo {

/// The features of one scheme, fed from a Measurement (the fields of measurement.hpp).
class Servo::Task {
 public:
  virtual ~Task() = default;
  virtual void set_desired(const Measurement& d) = 0;
  virtual void update(const Measurement& m) = 0;
  /// The feature family (valid once set_desired was called).
  virtual const FeatureBase* features() const = 0;
  /// The closed-form inverse of L (pose schemes), else nullptr.
  virtual const Matrix6d* interaction_matrix_inverse() const { return nullptr; }
  /// A scheme whose law is v = -lambda A^+ b with a task matrix A and vector b other than L
  /// and e (the partitioned law): A, else nullptr (then the law uses L and e).
  virtual const InteractionMatrix* control_matrix() const { return nullptr; }
  virtual const Eigen::VectorXd* control_error() const { return nullptr; }
  /// True if A is of the partitioned law's block form (ControlLaw::compute_partitioned).
  virtual bool partitioned_law() const { return false; }
};

namespace {

// Features measured from pixels and depths (image points, points with depth, 3D points).
template <class Features>
class PixelDepthTask final : public Servo::Task {
 public:
  template <class... Args>
  explicit PixelDepthTask(Args&&... args) : f_(std::forward<Args>(args)...) {}
  void set_desired(const Measurement& d) override { f_.set_desired(d.pixels, d.depths); }
  void update(const Measurement& m) override { f_.update(m.pixels, m.depths); }
  const FeatureBase* features() const override { return &f_; }

 private:
  Features f_;
};

// 3D points triangulated by a stereo rig.
class StereoPointsTask final : public Servo::Task {
 public:
  explicit StereoPointsTask(const Camera& camera) : f_(camera) {}
  void set_desired(const Measurement& d) override { f_.set_desired_from_points(d.points); }
  void update(const Measurement& m) override { f_.update_from_points(m.points); }
  const FeatureBase* features() const override { return &f_; }

 private:
  Points3DFeatures f_;
};

// Features measured from left and right pixels.
template <class Features>
class StereoPixelTask final : public Servo::Task {
 public:
  template <class... Args>
  explicit StereoPixelTask(Args&&... args) : f_(std::forward<Args>(args)...) {}
  void set_desired(const Measurement& d) override { f_.set_desired(d.pixels, d.right); }
  void update(const Measurement& m) override { f_.update(m.pixels, m.right); }
  const FeatureBase* features() const override { return &f_; }

 private:
  Features f_;
};

// Pose features with their closed-form inverse interaction matrix, eq. (72).
template <class Features>
class PoseTask final : public Servo::Task {
 public:
  void set_desired(const Measurement& d) override { f_.emplace(d.cTo); }
  void update(const Measurement& m) override { f_->update(m.cTo); }
  const FeatureBase* features() const override { return f_ ? &*f_ : nullptr; }
  const Matrix6d* interaction_matrix_inverse() const override {
    return &f_->interaction_matrix_inverse();
  }

 private:
  std::optional<Features> f_;
};

// 2 1/2 D: the reference point is the centroid of the target model (the origin without one).
class TwoAndHalfDTask final : public Servo::Task {
 public:
  explicit TwoAndHalfDTask(const Eigen::Vector3d& reference_o) : reference_o_(reference_o) {}
  void set_desired(const Measurement& d) override { f_.emplace(d.cTo, reference_o_); }
  void update(const Measurement& m) override { f_->update(m.cTo); }
  const FeatureBase* features() const override { return f_ ? &*f_ : nullptr; }
  const Matrix6d* interaction_matrix_inverse() const override {
    return &f_->interaction_matrix_inverse();
  }

 private:
  Eigen::Vector3d reference_o_;
  std::optional<TwoAndHalfDFeatures> f_;
};

// features-a: partitioned IBVS, its law on control_matrix() / control_error().
class PartitionedTask final : public Servo::Task {
 public:
  explicit PartitionedTask(const Camera& camera) : f_(camera) {}
  void set_desired(const Measurement& d) override { f_.set_desired(d.pixels, d.depths); }
  void update(const Measurement& m) override { f_.update(m.pixels, m.depths); }
  const FeatureBase* features() const override { return &f_; }
  const InteractionMatrix* control_matrix() const override { return &f_.control_matrix(); }
  const Eigen::VectorXd* control_error() const override { return &f_.control_error(); }
  bool partitioned_law() const override { return true; }

 private:
  PartitionedIbvsFeatures f_;
};

// --- features-b (issue 11): lines and ellipses of the target points ---

// The 3D points of a measurement in the controlled frame: back-projected from the measured
// pixels and depths (monocular), or the measured points (rig). No allocation once sized.
void measured_points(const Measurement& m, const Camera& camera, bool uses_rig, Points3& out) {
  if (uses_rig) {
    out = m.points;
    return;
  }
  if (out.rows() != m.pixels.rows()) out.resize(m.pixels.rows(), 3);
  for (Eigen::Index i = 0; i < m.pixels.rows(); ++i) {
    const double y = (m.pixels(i, 1) - camera.cy()) / camera.fy();
    const double x = (m.pixels(i, 0) - camera.cx() - camera.skew() * y) / camera.fx();
    const double Z = m.depths(i);
    out.row(i) << x * Z, y * Z, Z;
  }
}

// Image lines of the target polygon's edges (point i to point i + 1, closed).
class LineTask final : public Servo::Task {
 public:
  LineTask(const Camera& camera, InteractionChoice choice, bool uses_rig)
      : camera_(camera), uses_rig_(uses_rig), f_(choice) {}
  void set_desired(const Measurement& d) override {
    points(d);
    f_.set_desired_from_lines(lines_);
  }
  void update(const Measurement& m) override {
    points(m);
    if (m.depths.size() != lines_.rows() && !uses_rig_) {
      fail_argument("depths", "must have one depth per target point");
    }
    if (!try_project_lines(lines_, rt_, planes_)) {
      fail_degenerate("pixels, depths",
                      "an edge of the target passes through the optical centre: its image is a "
                      "point, not a line");
    }
    f_.update(rt_, planes_);
  }
  const FeatureBase* features() const override { return &f_; }

 private:
  void points(const Measurement& m) {
    require_all_finite(m.pixels, "pixels");
    if (!uses_rig_) require_positive_depths(m.depths, "depths");
    if (!uses_rig_ && m.depths.size() != m.pixels.rows()) {
      fail_argument("depths", "must have one depth per pixel");
    }
    measured_points(m, camera_, uses_rig_, p_);
    const Eigen::Index n = p_.rows();
    if (lines_.rows() != n) lines_.resize(n, 6);
    for (Eigen::Index i = 0; i < n; ++i) {
      lines_.row(i) << p_.row(i), p_.row((i + 1) % n);
    }
  }
  Camera camera_;
  bool uses_rig_;
  LineFeatures f_;
  Points3 p_;
  Lines3 lines_;
  Points2 rt_;
  Planes4 planes_;
};

// Image ellipses of the circles through the point triples (0, 1, 2) and (1, 2, 3).
class EllipseTask final : public Servo::Task {
 public:
  EllipseTask(const Camera& camera, InteractionChoice choice, bool uses_rig)
      : camera_(camera), uses_rig_(uses_rig), f_(choice) {}
  void set_desired(const Measurement& d) override {
    if (!circles(d)) fail_argument("measurement", "three consecutive target points are collinear");
    f_.set_desired_from_circles(circles_);
  }
  void update(const Measurement& m) override {
    if (!circles(m)) {
      fail_degenerate("pixels", "three consecutive target points are collinear: no circle");
    }
    if (!try_project_circles(circles_, ellipses_, planes_)) {
      fail_degenerate("pixels, depths", "a circle of the target is seen edge-on");
    }
    f_.update(ellipses_, planes_);  // nearly edge-on: DegenerateFeature too
  }
  const FeatureBase* features() const override { return &f_; }

 private:
  bool circles(const Measurement& m) {
    require_all_finite(m.pixels, "pixels");
    if (!uses_rig_) require_positive_depths(m.depths, "depths");
    if (!uses_rig_ && m.depths.size() != m.pixels.rows()) {
      fail_argument("depths", "must have one depth per pixel");
    }
    measured_points(m, camera_, uses_rig_, p_);
    const Eigen::Index k = std::min<Eigen::Index>(2, p_.rows() - 2);
    if (k < 1) fail_argument("pixels", "the ellipses scheme needs at least 3 points");
    if (circles_.rows() != k) circles_.resize(k, 7);
    for (Eigen::Index i = 0; i < k; ++i) {
      Eigen::Matrix<double, 1, 7> c;
      if (!try_circumcircle(p_.row(i).transpose(), p_.row(i + 1).transpose(),
                            p_.row(i + 2).transpose(), c)) {
        return false;
      }
      circles_.row(i) = c;
    }
    return true;
  }
  Camera camera_;
  bool uses_rig_;
  EllipseFeatures f_;
  Points3 p_;
  Circles3 circles_;
  Ellipses ellipses_;
  InverseDepthPlanes planes_;
};

// --- end features-b ---

// Photometric servoing (Collewet and Marchand 2011): s = the image, L from its gradient and the
// plane's depth (from the measured cTo). The law v = -lambda H^-1 L^t e (H = L^t L, their eq. 18
// with mu = 0) through the control-matrix mechanism: A = U with U^t U = H (Cholesky) and
// b = U^-t L^t e, so that A^+ b = H^-1 L^t e exactly and A's condition number is that of L.
class PhotometricTask final : public Servo::Task {
 public:
  PhotometricTask(const Camera& camera, InteractionChoice choice,
                  const std::optional<TexturedPlane>& plane)
      : camera_(camera), plane_(plane), f_(camera, 2, choice) {}
  void set_desired(const Measurement& d) override {
    if (d.image.size() == 0) {
      if (!plane_) {
        fail_argument("plane",
                      "set_desired_pose of the photometric scheme renders the desired "
                      "image: give the textured plane (or show the desired image)");
      }
      f_.set_desired(plane_->render(camera_, d.cTo), TexturedPlane::inverse_depth_plane(d.cTo));
    } else {
      f_.set_desired(d.image, plane_of(d.cTo, "cTo"));
    }
    A_.setZero(6, 6);
    b_.setZero(6);
  }
  void update(const Measurement& m) override {
    f_.update(m.image, plane_of(m.cTo, "cTo"));
    llt_.compute(f_.normal_matrix());
    if (llt_.info() != Eigen::Success) {
      fail_degenerate("image", "the photometric normal matrix L^t L is singular");
    }
    A_ = llt_.matrixU();
    Vector6d b = f_.projected_error();
    llt_.matrixU().transpose().solveInPlace(b);
    b_ = b;
  }
  const FeatureBase* features() const override { return &f_; }
  const InteractionMatrix* control_matrix() const override { return &A_; }
  const Eigen::VectorXd* control_error() const override { return &b_; }

 private:
  // (A, B, C) with 1/Z = A x + B y + C of the plane z_o = 0 at the pose cTo; the optical centre
  // must not lie in it.
  static Eigen::Vector3d plane_of(const Pose& cTo, const char* name) {
    require_finite(cTo.matrix(), name);
    const Eigen::Vector3d n = cTo.linear().col(2);
    const double d = n.dot(cTo.translation());
    if (!(std::abs(d) > 1e-12)) fail_degenerate(name, "the optical centre lies in the plane");
    return n / d;
  }
  Camera camera_;
  std::optional<TexturedPlane> plane_;
  PhotometricFeatures f_;
  Eigen::LLT<Matrix6d> llt_;
  InteractionMatrix A_;
  Eigen::VectorXd b_;
};

std::unique_ptr<Servo::Task> make_task(Scheme scheme, InteractionChoice interaction,
                                       const Camera& camera, const std::optional<StereoRig>& rig,
                                       bool uses_rig, const Points3& target,
                                       const std::optional<TexturedPlane>& plane) {
  switch (scheme) {
    case Scheme::kIbvs:
      return std::make_unique<PixelDepthTask<ImagePointFeatures>>(camera, interaction);
    case Scheme::kIbvsDepth:
      return std::make_unique<PixelDepthTask<PointsWithDepthFeatures>>(camera);
    case Scheme::kPoints3d:
      if (uses_rig) return std::make_unique<StereoPointsTask>(camera);
      return std::make_unique<PixelDepthTask<Points3DFeatures>>(camera);
    case Scheme::kStereoIbvs:
      return std::make_unique<StereoPixelTask<StereoImagePointFeatures>>(*rig, interaction);
    case Scheme::kStereoDisparity:
      return std::make_unique<StereoPixelTask<StereoDisparityFeatures>>(*rig);
    case Scheme::kPoseFp:
      return std::make_unique<PoseTask<PoseFpFeatures>>();
    case Scheme::kPbvs:
      return std::make_unique<PoseTask<PbvsCameraPoseFeatures>>();
    case Scheme::kPbvsObject:
      return std::make_unique<PoseTask<PbvsObjectPoseFeatures>>();
    case Scheme::kTwoAndHalfD:
      return std::make_unique<TwoAndHalfDTask>(
          target.rows() > 0 ? Eigen::Vector3d(target.colwise().mean().transpose())
                            : Eigen::Vector3d::Zero());
    // features-a (issue 11, items 1-3)
    case Scheme::kPolar:
      return std::make_unique<PixelDepthTask<PolarPointFeatures>>(camera, interaction);
    case Scheme::kPartitioned:
      return std::make_unique<PartitionedTask>(camera);
    case Scheme::kMoments:
      return std::make_unique<PixelDepthTask<PointMomentFeatures>>(camera);
    // --- features-b ---
    case Scheme::kLines:
      return std::make_unique<LineTask>(camera, interaction, uses_rig);
    case Scheme::kEllipses:
      return std::make_unique<EllipseTask>(camera, interaction, uses_rig);
      // --- end features-b ---
    case Scheme::kPhotometric:
      return std::make_unique<PhotometricTask>(camera, interaction, plane);
  }
  return nullptr;
}

const Camera& controlled_camera(const ServoModel& model, const ServoOptions& options) {
  validate_servo_options(options);
  validate_servo_model(model, options);
  return servo_uses_rig(model, options) ? model.rig->camera() : *model.camera;
}

// to = from, as one run of values when the sizes already agree (every update after the first):
// Eigen's assignment of dynamic-size objects with its alignment steps cost ~260 instructions
// for an 8 x 6 L (callgrind; speed-core, issue 14).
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
  explicit Estimator(const Points3& target) : posit(target) {}
  Posit posit;
  PositOptions options;
};

Servo::Servo(const ServoModel& model, const ServoOptions& options)
    : model_(model),
      options_(options),
      camera_(controlled_camera(model, options)),
      law_(options.gain, options.singular_threshold, options.condition_limit) {
  uses_rig_ = servo_uses_rig(model_, options_);
  task_ = make_task(options_.scheme, options_.interaction, camera_, model_.rig, uses_rig_,
                    model_.target, model_.plane);
  if (options_.three_d == ThreeDSource::kEstimated && !uses_rig_) {
    estimator_ = std::make_unique<Estimator>(model_.target);
    estimator_->options.refine = options_.refine_pose;
  }
  law_.set_saturation(options_.max_linear_speed, options_.max_angular_speed);
  law_.set_eTc(model_.eTc);
  law_.set_robust(
      RobustWeights(options_.robust, options_.robust_tuning, options_.robust_min_scale));
  matched_ = std::make_unique<MatchedPoints>();
  V_ce_ = twist_transform(inverse(model_.eTc));
  V_ec_eth_ = Matrix6d::Identity();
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
        estimator_ = std::make_unique<Estimator>(model_.target);
        estimator_->options.refine = options_.refine_pose;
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
  if (options_.scheme == Scheme::kPhotometric) {  // the desired image rendered of the plane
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
  matched_->set_desired(*d, feature_dimension());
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

const ServoOutput& Servo::update(const Measurement& m, double t) {
  if (options_.three_d == ThreeDSource::kTrue) return update_with_3d(m, t);
  if (!has_desired()) fail_argument("update", "set the desired state (set_desired_*) first");
  if (m.ids.size() != 0) {
    fail_argument("ids", "matched points take their depths as given or desired: three_d='true'");
  }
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
  require_all_finite(eJe, "eJe");
  const Eigen::Index n = eJe.cols();
  if (q.size() != 0 && q.size() != n) {
    fail_argument("q", "must have one position per joint (" + std::to_string(n) + "), got " +
                           std::to_string(q.size()));
  }
  require_all_finite(q, "q");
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
  require_all_finite(g, "g");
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
  const InteractionMatrix* A = task_->control_matrix();
  const Eigen::VectorXd& e = A ? *task_->control_error() : f.error();
  const Eigen::Index n = eJe_.cols();
  cJ_.noalias() = V_ce_ * eJe_;
  J_.noalias() = (A ? *A : f.interaction_matrix()) * cJ_;
  const double error_norm = e.norm();
  output_.error_norm = error_norm;
  if (!J_.allFinite()) {
    fail(ServoStatus::kNonFinite,
         output_.has_time ? output_.time : std::numeric_limits<double>::quiet_NaN());
    return;
  }
  svd_.compute(J_, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& sigma = svd_.singularValues();
  const Eigen::Index k = sigma.size();
  const Eigen::Index full = std::min<Eigen::Index>(k, 6);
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
  if (rank < full || condition > options_.condition_limit) {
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
    if (!scheme_takes_matched_points(options_.scheme, uses_rig_) || joint_space_) {
      fail_argument("ids",
                    "matched points need a monocular point scheme (ibvs, ibvs_depth, "
                    "polar, points3d) and the Cartesian law");
    }
    matched_->expand(*undistorted_measurement);  // checks the ids first: bad input throws
    output_.matched_points = static_cast<int>(measured.ids.size());
    if (measured.ids.size() < matched_->min_points(options_.min_points)) {
      fail(ServoStatus::kTooFewPoints, t);
      return output_;
    }
  } else {
    output_.matched_points = static_cast<int>(matched_->points());
  }
  const Measurement& m = matched ? matched_->expanded() : *undistorted_measurement;
  try {
    task_->update(m);
  } catch (const DegenerateFeature& degenerate) {
    // The features are undefined at this configuration (not bad input, which still raises):
    // during a run a status, never NaN nor an exception. An overflow (values near 1e300, depths
    // near 0) is non_finite, every other degenerate case a singular task.
    const bool overflow = dynamic_cast<const FeatureOverflow*>(&degenerate) != nullptr;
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
    joint_law(f);
  } else {
    const Matrix6d* L_inverse = task_->interaction_matrix_inverse();
    const InteractionMatrix* A = task_->control_matrix();  // features-a: the partitioned law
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
    if (out.status == ControlStatus::kSingular || out.condition_number > options_.condition_limit) {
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
  return f != nullptr && f->has_value();
}

const Eigen::VectorXd& Servo::value() const {
  const FeatureBase* f = task_->features();
  return f && f->has_value() ? f->value() : zero_;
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
  os << "Servo(scheme='" << scheme_name(options_.scheme) << "', gain=" << law_.gain().repr()
     << ", three_d='" << three_d_source_name(options_.three_d)
     << "', features=" << feature_dimension() << ", status='" << servo_status_name(status())
     << "')";
  return os.str();
}

}  // namespace visualservo
