#pragma once
/// The common state of every visual feature family: value s, desired value s*, error
/// e = s - s* (eq. 25) and the stacked interaction matrix L with s_dot = L v (eq. 1).
///
/// Per-iteration use (e.g. in a simulation loop), with no heap allocation once the sizes are
/// set (the first update after set_desired sizes the workspaces; later updates reuse them):
///
///     ImagePointFeatures f(camera);           // once
///     f.set_desired(pixels_star, depths_star);// once
///     ControlLaw law(AdaptiveGain(0.5));      // once
///     loop:
///       f.update(pixels, depths);             // s, e and L
///       const ControlOutput& out = law.compute(f.interaction_matrix(), f.error());
///       // out.twist: camera twist (v, omega), out.status: ok / ill_conditioned / singular
///
/// L always relates s_dot to the twist (v, omega) of the controlled camera expressed in the
/// camera frame (for a stereo rig: the cyclopean frame), translation first (docs/conventions.md).
///
/// Before the first update (has_value() false) value(), error() and interaction_matrix() are
/// zeros of the right size (dimension(), dimension() x 6), never uninitialised memory, so that
/// repeated runs are bit-identical whatever the heap held. An update whose result is not finite
/// (inputs near 1e300, depths so small that 1 / Z overflows) throws std::invalid_argument naming
/// its inputs and leaves the features without a value (has_value() false, zeros): never NaN or
/// inf in s, e or L.

#include <Eigen/Core>
#include <stdexcept>
#include <string>
#include <utility>

#include "visualservo/camera/camera.hpp"
#include "visualservo/core/checks.hpp"
#include "visualservo/core/enum_names.hpp"
#include "visualservo/core/interaction_matrix.hpp"
#include "visualservo/core/types.hpp"
#include "visualservo/features/degenerate_feature.hpp"

namespace visualservo {

/// Thrown when an update's features, error or interaction matrix overflow although its inputs
/// are finite: the degenerate case of every family whose value is not representable, so a
/// DegenerateFeature (a std::invalid_argument: ValueError in Python). Servo turns it into the
/// status non_finite (every other DegenerateFeature into singular).
class FeatureOverflow : public DegenerateFeature {
 public:
  using DegenerateFeature::DegenerateFeature;
};

/// Where an image-point interaction matrix is evaluated (Chaumette 1998): at the current
/// features and depths, at the desired ones (constant L*), or the mean (L + L*) / 2.
enum class InteractionChoice { kCurrent, kDesired, kMean };

template <>
struct EnumNames<InteractionChoice> {
  static constexpr const char* noun = "choice";
  static constexpr const char* argument = "interaction";
  static constexpr EnumName<InteractionChoice> table[] = {
      {InteractionChoice::kCurrent, "current"},
      {InteractionChoice::kDesired, "desired"},
      {InteractionChoice::kMean, "mean"},
  };
};

/// Common state of every feature family.
///
/// Base of the feature families: owns s, s*, e and L and their accessors. Not polymorphic:
/// each family adds its own update(...) taking what its sensor measures.
///
/// After update(...): value() s, desired() s*, error() e = s - s* (eq. 25), and the stacked
/// interaction_matrix() L (dimension x 6) with s_dot = L v for the camera twist v = (v, omega) in
/// the camera frame (m/s, rad/s).
class FeatureBase {
 public:
  /// Number of feature coordinates (rows of L); 0 until the desired value is set.
  Eigen::Index dimension() const { return s_star_.size(); }
  /// True once the desired value s* is set.
  bool has_desired() const { return has_desired_; }
  /// True once update(...) has computed s, e and L.
  bool has_value() const { return has_value_; }
  /// Current feature vector s (dimension()).
  const Eigen::VectorXd& value() const { return s_; }
  /// Desired feature vector s*.
  const Eigen::VectorXd& desired() const { return s_star_; }
  /// Error e = s - s*, eq. (25).
  const Eigen::VectorXd& error() const { return e_; }
  /// Interaction matrix L (dimension() x 6) of the last update, camera-frame twist.
  const InteractionMatrix& interaction_matrix() const { return L_; }

 protected:
  FeatureBase() = default;
  /// Throws std::invalid_argument naming `function` unless set_desired was called.
  void require_desired(const char* function) const;
  /// After s* (and, if the family has one, L*: `extra_finite` says whether it is finite) was
  /// computed from `inputs`: checks that it is finite (else throws std::invalid_argument naming
  /// `inputs` and leaves no desired value), sizes s, e (dimension()) and L (dimension() x 6) as
  /// zeros, marks the desired value set and the value unset.
  void finish_desired(bool extra_finite, const char* inputs);
  /// e = s - s*; checks that s, e and L are finite (else clears the value and throws
  /// std::invalid_argument naming `inputs`), marks the value as set. No heap allocation.
  void finish_update(const char* inputs);
  /// One update from the family's own computation: runs `body()`, which writes s (and L),
  /// clearing the value if it throws; then finish_update(inputs). No heap allocation.
  template <typename Body>
  void update_value(const char* inputs, Body&& body) {
    clearing_value_on_error(std::forward<Body>(body));
    finish_update(inputs);
  }
  /// Zeros in s, e and L, has_value() false.
  void clear_value();
  /// set_desired_from_points(points_d) of a family measured as pixels and depths (image, polar,
  /// partitioned and moment point features): checks points_d (at least 3 points, finite,
  /// Z > 0), projects them with `camera` and runs `set_desired(pixels, depths)` with their
  /// pixels and depths Z. Every error names "points_d", a pixel that overflows (a point too
  /// close to the plane Z = 0) too.
  template <typename SetDesired>
  static void set_desired_from_projection(const Camera& camera,
                                          const Eigen::Ref<const Points3>& points_d,
                                          SetDesired&& set_desired);
  /// update_from_points(points_c) of the same families: checks points_c (set_desired first,
  /// `expected` points, finite, Z > 0), projects them with `camera` into the workspaces
  /// `pixels` (n, 2) and `depths` (n,) (sized by set_desired: no heap allocation) and runs
  /// `update()`, the family's update of the workspaces. Every error names "points_c". A pixel
  /// that overflows throws std::invalid_argument, the value kept, or cleared with
  /// `clear_on_overflow`.
  template <typename Update>
  void update_from_projection(const Camera& camera, const Eigen::Ref<const Points3>& points_c,
                              Eigen::Index expected, Points2& pixels, Eigen::VectorXd& depths,
                              bool clear_on_overflow, Update&& update);
  /// Runs `body()`, the computation of s and L of an update; if it throws (a degenerate
  /// configuration found midway), clears the value first, so that no half-written s or L (nor
  /// the previous value) is left behind. No cost unless it throws.
  template <typename Body>
  void clearing_value_on_error(Body&& body) {
    try {
      body();
    } catch (...) {
      clear_value();
      throw;
    }
  }

  Eigen::VectorXd s_, s_star_, e_;
  InteractionMatrix L_;
  bool has_desired_ = false;
  bool has_value_ = false;
};

/// Name of an InteractionChoice: "current", "desired", "mean".
const char* interaction_choice_name(InteractionChoice choice);
/// The InteractionChoice of a name; throws std::invalid_argument for an unknown name.
InteractionChoice interaction_choice_from_name(const std::string& name);

/// Runs `body()`; an error it throws is thrown again with "<name>: " before its message and its
/// type kept (DegenerateFeature, FeatureOverflow, or std::invalid_argument). The forms that take
/// another argument than the measurement (update_from_points(points_c), ...) call the
/// measurement form through it, so that their errors name what the caller wrote
/// (docs/conventions.md, "Bad input").
template <typename Body>
void naming_errors(const char* name, Body&& body) {
  try {
    body();
  } catch (const FeatureOverflow& error) {  // first: a FeatureOverflow is a DegenerateFeature
    throw FeatureOverflow(std::string(name) + ": " + error.what());
  } catch (const DegenerateFeature& error) {
    throw DegenerateFeature(std::string(name) + ": " + error.what());
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(std::string(name) + ": " + error.what());
  }
}

template <typename SetDesired>
void FeatureBase::set_desired_from_projection(const Camera& camera,
                                              const Eigen::Ref<const Points3>& points_d,
                                              SetDesired&& set_desired) {
  require_point_count(points_d.rows(), 3, "points_d");
  require_points_in_front(points_d, "points_d");
  Points2 pixels;
  if (!camera.try_project(points_d, pixels)) fail_pixel_overflow("points_d");
  naming_errors("points_d", [&] { set_desired(pixels, points_d.col(2)); });
}

template <typename Update>
void FeatureBase::update_from_projection(const Camera& camera,
                                         const Eigen::Ref<const Points3>& points_c,
                                         Eigen::Index expected, Points2& pixels,
                                         Eigen::VectorXd& depths, bool clear_on_overflow,
                                         Update&& update) {
  require_desired("update_from_points");
  require_same_count(points_c.rows(), expected, "points_c");
  require_points_in_front(points_c, "points_c");
  if (!camera.try_project(points_c, pixels)) {  // the rows after the failing one are stale
    if (clear_on_overflow) clear_value();
    fail_pixel_overflow("points_c");
  }
  depths = points_c.col(2);
  naming_errors("points_c", std::forward<Update>(update));
}

}  // namespace visualservo
