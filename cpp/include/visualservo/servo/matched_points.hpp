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

/// The point schemes, measured per point: kIbvs, kIbvsDepth, kPolar, kPoints3d (monocular, or
/// with a stereo rig on the rig's 3D points), kStereoIbvs and kStereoDisparity (a point matched
/// in both images: its left and right pixels).
bool scheme_takes_matched_points(Scheme scheme, bool uses_rig);

/// Where each point of a point scheme sits in L and e, and what a measurement of it holds.
struct MatchedLayout {
  /// The rows of point i of L and e: rows[row_start[i], row_start[i + 1]) (n + 1 and m
  /// entries). A map rather than a stride, so that a scheme may place a point's rows anywhere.
  std::vector<Eigen::Index> row_start, rows;
  /// The fields of a measurement of matched points: pixels (k, 2) (left image for a rig),
  /// right (k, 2), points (k, 3) in the controlled frame.
  bool pixels = true, right = false, points = false;
  /// The fewest points the scheme's features take.
  Eigen::Index min_points = 0;
};

/// The layout of `scheme` on n points whose stacked L has m rows (a multiple of n for the
/// schemes of scheme_takes_matched_points; the others' layout is never used).
MatchedLayout matched_layout(Scheme scheme, bool uses_rig, Eigen::Index n, Eigen::Index m);

/// Servo's workspace for matched points (Measurement::ids).
///
/// expand(m) returns the measurement of all n desired points: the matched ones with their
/// measured pixels (right pixels, points, and depths if given), the others at their desired
/// state; the mask active_rows() is 1 on the matched points' rows of e and L, 0 elsewhere. With
/// the mask as the row weights of ControlLaw::compute_weighted the twist is that of the matched
/// rows alone. No heap allocation once sized.
class Servo::MatchedPoints {
 public:
  /// The desired measurement (the n points' pixels, right pixels, points and depths, as the
  /// task got them) and the rows of each point in L and e.
  void set_desired(const Measurement& desired, MatchedLayout layout);
  /// Checks the ids of `m` (k,) and the sizes of its fields: the pixels (k, 2) if `pixels`, the
  /// right pixels (k, 2) if `right`, the points (k, 3) if `points`, the depths (k,) or none.
  /// Throws std::invalid_argument naming "ids" (out of range, repeated, more than n) or the
  /// field of the wrong size.
  void check(const Measurement& m, bool pixels, bool right, bool points);
  /// The full measurement of `m` (checked as the layout's fields need).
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
  /// The fewest points for an update: `option` if > 0, else enough rows for rank 6 and at
  /// least the scheme's features' minimum.
  Eigen::Index min_points(int option) const;
  Eigen::Index points() const { return n_; }

 private:
  Measurement desired_, full_;
  MatchedLayout layout_;
  Eigen::VectorXd active_, all_;
  std::vector<char> seen_;
  InteractionMatrix masked_L_;
  Eigen::VectorXd masked_e_;
  bool in_use_ = false;
  Eigen::Index n_ = 0;
  Eigen::Index per_point_ = 0;  // rows per point when they are consecutive, else 0
};

}  // namespace visualservo
