// The features of each named scheme (the adapters from a Measurement to a feature family's
// update) and the built-in members of a task stack: servo/task_feature.hpp.

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "visualservo/core/all_finite.hpp"
#include "visualservo/core/checks.hpp"
#include "visualservo/features/centroid_depth_feature.hpp"
#include "visualservo/features/degenerate_feature.hpp"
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
#include "visualservo/geometry/circles.hpp"
#include "visualservo/geometry/lines.hpp"
#include "visualservo/servo/task_feature.hpp"

namespace visualservo {

namespace {

template <class Features>
using PixelDepthTask = PixelDepthMember<Features>;

// 3D points triangulated by a stereo rig.
class StereoPointsTask final : public TaskFeature {
 public:
  explicit StereoPointsTask(const Camera& camera) : f_(camera) {}
  std::string name() const override { return "points3d"; }
  void set_desired(const Measurement& d) override { f_.set_desired_from_points(d.points); }
  void update(const Measurement& m) override { f_.update_from_points(m.points); }
  const FeatureBase* features() const override { return &f_; }

 private:
  Points3DFeatures f_;
};

// Features measured from left and right pixels.
template <class Features>
class StereoPixelTask final : public TaskFeature {
 public:
  template <class... Args>
  explicit StereoPixelTask(const char* name, Args&&... args)
      : name_(name), f_(std::forward<Args>(args)...) {}
  std::string name() const override { return name_; }
  void set_desired(const Measurement& d) override { f_.set_desired(d.pixels, d.right); }
  void update(const Measurement& m) override { f_.update(m.pixels, m.right); }
  const FeatureBase* features() const override { return &f_; }

 private:
  const char* name_;
  Features f_;
};

// Pose features with their closed-form inverse interaction matrix, eq. (72).
template <class Features>
class PoseTask final : public TaskFeature {
 public:
  explicit PoseTask(const char* name) : name_(name) {}
  std::string name() const override { return name_; }
  void set_desired(const Measurement& d) override { f_.emplace(d.cTo); }
  void update(const Measurement& m) override { f_->update(m.cTo); }
  const FeatureBase* features() const override { return f_ ? &*f_ : nullptr; }
  const Matrix6d* interaction_matrix_inverse() const override {
    return &f_->interaction_matrix_inverse();
  }

 private:
  const char* name_;
  std::optional<Features> f_;
};

// 2 1/2 D: the reference point is the centroid of the target model (the origin without one).
class TwoAndHalfDTask final : public TaskFeature {
 public:
  explicit TwoAndHalfDTask(const Eigen::Vector3d& reference_o) : reference_o_(reference_o) {}
  std::string name() const override { return "2.5d"; }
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

// Partitioned IBVS, its law on control_matrix() / control_error().
class PartitionedTask final : public TaskFeature {
 public:
  explicit PartitionedTask(const Camera& camera) : f_(camera) {}
  std::string name() const override { return "partitioned"; }
  void set_desired(const Measurement& d) override { f_.set_desired(d.pixels, d.depths); }
  void update(const Measurement& m) override { f_.update(m.pixels, m.depths); }
  const FeatureBase* features() const override { return &f_; }
  const InteractionMatrix* control_matrix() const override { return &f_.control_matrix(); }
  const Eigen::VectorXd* control_error() const override { return &f_.control_error(); }
  bool partitioned_law() const override { return true; }

 private:
  PartitionedIbvsFeatures f_;
};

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
class LineTask final : public TaskFeature {
 public:
  LineTask(const Camera& camera, InteractionChoice choice, bool uses_rig)
      : camera_(camera), uses_rig_(uses_rig), f_(choice) {}
  std::string name() const override { return "lines"; }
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
    require_finite(m.pixels, "pixels");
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
class EllipseTask final : public TaskFeature {
 public:
  EllipseTask(const Camera& camera, InteractionChoice choice, bool uses_rig)
      : camera_(camera), uses_rig_(uses_rig), f_(choice) {}
  std::string name() const override { return "ellipses"; }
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
    require_finite(m.pixels, "pixels");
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

// Photometric servoing (Collewet and Marchand 2011): s = the image, L from its gradient and the
// plane's depth (from the measured cTo). The law v = -lambda H^-1 L^t e (H = L^t L, their eq. 18
// with mu = 0) through the control-matrix mechanism: A = U with U^t U = H (Cholesky) and
// b = U^-t L^t e, so that A^+ b = H^-1 L^t e exactly and A's condition number is that of L.
class PhotometricTask final : public TaskFeature {
 public:
  PhotometricTask(const Camera& camera, InteractionChoice choice,
                  const std::optional<TexturedPlane>& plane)
      : camera_(camera), plane_(plane), f_(camera, 2, choice) {}
  std::string name() const override { return "photometric"; }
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

// The image line through target points i and j (one LineFeatures line).
class TargetLineTask final : public TaskFeature {
 public:
  TargetLineTask(const Camera& camera, Eigen::Index i, Eigen::Index j, InteractionChoice choice,
                 bool uses_rig)
      : camera_(camera), i_(i), j_(j), uses_rig_(uses_rig), f_(choice), line_(1, 6) {}
  std::string name() const override {
    return "line(" + std::to_string(i_) + ", " + std::to_string(j_) + ")";
  }
  void set_desired(const Measurement& d) override {
    points(d);
    f_.set_desired_from_lines(line_);
  }
  void update(const Measurement& m) override {
    points(m);
    if (!try_project_lines(line_, rt_, planes_)) {
      fail_degenerate("pixels, depths",
                      "the target's line passes through the optical centre: its image is a "
                      "point, not a line");
    }
    f_.update(rt_, planes_);
  }
  const FeatureBase* features() const override { return &f_; }

 private:
  void points(const Measurement& m) {
    const Eigen::Index n = uses_rig_ ? m.points.rows() : m.pixels.rows();
    if (i_ >= n || j_ >= n) {
      fail_argument(name().c_str(),
                    ("needs target points " + std::to_string(i_) + " and " + std::to_string(j_) +
                     "; the measurement has " + std::to_string(n))
                        .c_str());
    }
    require_finite(m.pixels, "pixels");
    if (!uses_rig_) {
      if (m.depths.size() != m.pixels.rows()) {
        fail_argument("depths", "must have one depth per pixel");
      }
      require_positive_depths(m.depths, "depths");
    }
    measured_points(m, camera_, uses_rig_, p_);
    line_.row(0) << p_.row(i_), p_.row(j_);
  }
  Camera camera_;
  Eigen::Index i_, j_;
  bool uses_rig_;
  LineFeatures f_;
  Points3 p_;
  Lines3 line_;
  Points2 rt_;
  Planes4 planes_;
};

// The log-depth of the centroid of the measured points.
class CentroidDepthTask final : public TaskFeature {
 public:
  CentroidDepthTask(const Camera& camera, bool uses_rig) : camera_(camera), uses_rig_(uses_rig) {}
  std::string name() const override { return "centroid_depth"; }
  void set_desired(const Measurement& d) override {
    points(d);
    f_.set_desired_from_points(p_);
  }
  void update(const Measurement& m) override {
    points(m);
    f_.update_from_points(p_);
  }
  const FeatureBase* features() const override { return &f_; }

 private:
  void points(const Measurement& m) {
    if (!uses_rig_) {
      require_finite(m.pixels, "pixels");
      if (m.depths.size() != m.pixels.rows()) {
        fail_argument("depths", "must have one depth per pixel");
      }
      require_positive_depths(m.depths, "depths");
    }
    measured_points(m, camera_, uses_rig_, p_);
  }
  Camera camera_;
  bool uses_rig_;
  CentroidDepthFeature f_;
  Points3 p_;
};

}  // namespace

std::unique_ptr<TaskFeature> make_scheme_feature(Scheme scheme, InteractionChoice interaction,
                                                 const Camera& camera,
                                                 const std::optional<StereoRig>& rig, bool uses_rig,
                                                 const Points3& target,
                                                 const std::optional<TexturedPlane>& plane) {
  switch (scheme) {
    case Scheme::kIbvs:
      return std::make_unique<PixelDepthTask<ImagePointFeatures>>("ibvs", camera, interaction);
    case Scheme::kIbvsDepth:
      return std::make_unique<PixelDepthTask<PointsWithDepthFeatures>>("ibvs_depth", camera);
    case Scheme::kPoints3d:
      if (uses_rig) return std::make_unique<StereoPointsTask>(camera);
      return std::make_unique<PixelDepthTask<Points3DFeatures>>("points3d", camera);
    case Scheme::kStereoIbvs:
      return std::make_unique<StereoPixelTask<StereoImagePointFeatures>>("stereo_ibvs", *rig,
                                                                         interaction);
    case Scheme::kStereoDisparity:
      return std::make_unique<StereoPixelTask<StereoDisparityFeatures>>("stereo_disparity", *rig);
    case Scheme::kPoseFp:
      return std::make_unique<PoseTask<PoseFpFeatures>>("pose_fp");
    case Scheme::kPbvs:
      return std::make_unique<PoseTask<PbvsCameraPoseFeatures>>("pbvs");
    case Scheme::kPbvsObject:
      return std::make_unique<PoseTask<PbvsObjectPoseFeatures>>("pbvs_object");
    case Scheme::kTwoAndHalfD:
      return std::make_unique<TwoAndHalfDTask>(
          target.rows() > 0 ? Eigen::Vector3d(target.colwise().mean().transpose())
                            : Eigen::Vector3d::Zero());
    case Scheme::kPolar:
      return std::make_unique<PixelDepthTask<PolarPointFeatures>>("polar", camera, interaction);
    case Scheme::kPartitioned:
      return std::make_unique<PartitionedTask>(camera);
    case Scheme::kMoments:
      return std::make_unique<PixelDepthTask<PointMomentFeatures>>("moments", camera);
    case Scheme::kLines:
      return std::make_unique<LineTask>(camera, interaction, uses_rig);
    case Scheme::kEllipses:
      return std::make_unique<EllipseTask>(camera, interaction, uses_rig);
    case Scheme::kPhotometric:
      return std::make_unique<PhotometricTask>(camera, interaction, plane);
  }
  return nullptr;
}

std::unique_ptr<TaskFeature> image_point_task_feature(const Camera& camera,
                                                      InteractionChoice interaction) {
  return std::make_unique<PixelDepthTask<ImagePointFeatures>>("image_points", camera, interaction);
}

std::unique_ptr<TaskFeature> points_with_depth_task_feature(const Camera& camera) {
  return std::make_unique<PixelDepthTask<PointsWithDepthFeatures>>("points_with_depth", camera);
}

std::unique_ptr<TaskFeature> points_3d_task_feature(const Camera& camera) {
  return std::make_unique<PixelDepthTask<Points3DFeatures>>("points_3d", camera);
}

std::unique_ptr<TaskFeature> target_line_task_feature(const Camera& camera, Eigen::Index i,
                                                      Eigen::Index j, InteractionChoice interaction,
                                                      bool uses_rig) {
  if (i < 0 || j < 0 || i == j) {
    fail_argument("points", "a line needs two different target point indices >= 0, got " +
                                std::to_string(i) + " and " + std::to_string(j));
  }
  return std::make_unique<TargetLineTask>(camera, i, j, interaction, uses_rig);
}

std::unique_ptr<TaskFeature> centroid_depth_task_feature(const Camera& camera, bool uses_rig) {
  return std::make_unique<CentroidDepthTask>(camera, uses_rig);
}

}  // namespace visualservo
