#pragma once
/// One member of a servo task's stack of features (ViSP users: what vpServo::addFeature takes):
/// it reads what it needs of a Measurement and gives its value s, desired value s*, error
/// e = s - s* and interaction matrix L (a FeatureBase). Servo stacks several into one task
/// (FeatureStack); a named scheme is the stack of its families' members (make_scheme_stack).

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "visualservo/camera/stereo_rig.hpp"
#include "visualservo/camera/textured_plane.hpp"
#include "visualservo/features/feature_base.hpp"
#include "visualservo/servo/measurement.hpp"
#include "visualservo/servo/scheme.hpp"

namespace visualservo {

/// A feature family fed from a Measurement. Built-in members keep their family's
/// allocation-free update; a member may offer its law's own matrices (the closed-form inverse
/// of the pose features, the partitioned law's A and b), which Servo uses when the member is
/// the whole task.
class TaskFeature {
 public:
  virtual ~TaskFeature() = default;
  /// The member's name in error messages ("image_points", "centroid_depth", a user's class).
  virtual std::string name() const = 0;
  /// s* from a measurement at the goal.
  virtual void set_desired(const Measurement& desired) = 0;
  /// s, e and L from a measurement (no heap allocation for the built-in members once sized).
  virtual void update(const Measurement& measurement) = 0;
  /// The feature state (valid once set_desired was called; nullptr before for some members).
  virtual const FeatureBase* features() const = 0;
  /// The closed-form inverse of L (pose schemes), else nullptr.
  virtual const Matrix6d* interaction_matrix_inverse() const { return nullptr; }
  /// A law v = -lambda A^+ b on a task matrix A and vector b other than L and e (the
  /// partitioned and photometric laws): A and b, else nullptr (then the law uses L and e).
  virtual const InteractionMatrix* control_matrix() const { return nullptr; }
  virtual const Eigen::VectorXd* control_error() const { return nullptr; }
  /// True if A is of the partitioned law's block form (ControlLaw::compute_partitioned).
  virtual bool partitioned_law() const { return false; }
};

/// A member of a family measured as one camera's pixels (n, 2) and depths (n,) (image,
/// polar, moment points, points with depth, 3D points): the family's update(pixels, depths)
/// and set_desired(pixels, depths) on the measurement's fields. Built from the family's
/// constructor arguments, or from a copy of a family object (its camera and options).
template <class Features>
class PixelDepthMember final : public TaskFeature {
 public:
  template <class... Args>
  explicit PixelDepthMember(const char* name, Args&&... args)
      : name_(name), f_(std::forward<Args>(args)...) {}
  std::string name() const override { return name_; }
  void set_desired(const Measurement& d) override { f_.set_desired(d.pixels, d.depths); }
  void update(const Measurement& m) override { f_.update(m.pixels, m.depths); }
  const FeatureBase* features() const override { return &f_; }
  const Features& family() const { return f_; }

 private:
  const char* name_;
  Features f_;
};

/// The features of a named scheme as one member, the whole family (make_scheme_stack runs it as
/// a stack of one, or builds the scheme from smaller members). `uses_rig`: the controlled frame is
/// the rig's cyclopean frame (points3d, lines and ellipses then read the measured 3D points);
/// `target`: the model (2.5d's reference point is its centroid); `plane`: photometric's textured
/// plane (may be empty).
std::unique_ptr<TaskFeature> make_scheme_feature(Scheme scheme, InteractionChoice interaction,
                                                 const Camera& camera,
                                                 const std::optional<StereoRig>& rig, bool uses_rig,
                                                 const Points3& target,
                                                 const std::optional<TexturedPlane>& plane);

/// Image points (eq. 2) of one camera, from the measured pixels and depths.
std::unique_ptr<TaskFeature> image_point_task_feature(const Camera& camera,
                                                      InteractionChoice interaction);

/// Points with depth (eq. 4) of one camera, from the measured pixels and depths.
std::unique_ptr<TaskFeature> points_with_depth_task_feature(const Camera& camera);

/// 3D points (eq. 16) back-projected from one camera's pixels and depths.
std::unique_ptr<TaskFeature> points_3d_task_feature(const Camera& camera);

/// The image line (rho, theta) through target points i and j (LineFeatures), from the measured
/// pixels and depths (the points with a rig).
std::unique_ptr<TaskFeature> target_line_task_feature(const Camera& camera, Eigen::Index i,
                                                      Eigen::Index j, InteractionChoice interaction,
                                                      bool uses_rig);

/// s = ln Z_g, the log-depth of the centroid P_g of the measured points (back-projected from
/// pixels and depths, or the rig's points): L = (0, 0, -1, -Y_g, X_g, 0) / Z_g (P_g moves as a
/// point of the object, p_dot = -v + [p]x omega).
std::unique_ptr<TaskFeature> centroid_depth_task_feature(const Camera& camera, bool uses_rig);

}  // namespace visualservo
