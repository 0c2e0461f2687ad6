#pragma once
/// Matched points: a measurement of a varying subset of the desired points (their ids), made
/// into the full measurement of the task and the mask of its rows, so that the law stacks only
/// the matched rows of L and e.

#include <Eigen/Core>
#include <vector>

#include "visualservo/control/control_law.hpp"
#include "visualservo/features/feature_base.hpp"
#include "visualservo/servo/measurement.hpp"
#include "visualservo/servo/servo.hpp"

namespace visualservo {

/// The point schemes measured per point (rows of L and e grouped by point, in the points'
/// order): kIbvs, kIbvsDepth, kPolar, and kPoints3d with a monocular camera.
bool scheme_takes_matched_points(Scheme scheme, bool uses_rig);

/// Servo's workspace for matched points (Measurement::ids).
///
/// expand(m) returns the measurement of all n desired points: the matched ones with their
/// measured pixels (and depths, if given), the others at their desired pixels and depths; the
/// mask active_rows() is 1 on the matched points' rows of e and L, 0 elsewhere. With the mask
/// as the row weights of ControlLaw::compute_weighted the twist is that of the matched rows
/// alone. No heap allocation once sized.
class Servo::MatchedPoints {
 public:
  /// The desired measurement (pixels and depths of the n points, as the task got them) and the
  /// task's dimension m (a multiple of n).
  void set_desired(const Measurement& desired, Eigen::Index feature_dimension);
  /// The full measurement of `m` (ids (k,), pixels (k, 2), depths (k,) or empty). Throws
  /// std::invalid_argument naming "ids" (out of range, repeated, more than n) or "pixels" /
  /// "depths" (sizes other than k).
  const Measurement& expand(const Measurement& m);
  /// The full measurement of the last expand.
  const Measurement& expanded() const { return full_; }
  /// 1 on the rows of matched points, 0 elsewhere (m,), after expand.
  const Eigen::VectorXd& active_rows() const { return active_; }
  /// Every row active (m,): the mask of a measurement of all points.
  const Eigen::VectorXd& all_rows() const { return all_; }
  /// The law on the stacked L and e of `f`: the plain law (ControlLaw::compute), or with
  /// matched points (the mask active_rows()) or an M-estimator, ControlLaw::compute_weighted.
  const ControlOutput& law(ControlLaw& law, const FeatureBase& f, bool matched,
                           RobustKind robust) const;
  /// Whether the last update measured matched points (expand ran and no full measurement
  /// came since): the joint-space law then takes masked_matrix and masked_error.
  bool in_use() const { return in_use_; }
  void set_in_use(bool in_use) { in_use_ = in_use; }
  /// diag(active_rows()) L and diag(active_rows()) e of `f` (after expand): the unmatched rows
  /// zero, so that J = L cVe eJe and its SVD are those of the matched rows alone.
  const InteractionMatrix& masked_matrix(const FeatureBase& f);
  const Eigen::VectorXd& masked_error(const FeatureBase& f);
  /// The fewest points for an update: `option` if > 0, else enough rows for rank 6.
  Eigen::Index min_points(int option) const;
  Eigen::Index points() const { return desired_.pixels.rows(); }

 private:
  Measurement desired_, full_;
  Eigen::VectorXd active_, all_;
  std::vector<char> seen_;
  InteractionMatrix masked_L_;
  Eigen::VectorXd masked_e_;
  bool in_use_ = false;
  Eigen::Index rows_per_point_ = 0;
};

}  // namespace visualservo
