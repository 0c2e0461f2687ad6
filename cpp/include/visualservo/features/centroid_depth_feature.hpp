#pragma once
/// The log-depth of the centroid of a set of points: one feature coordinate that, stacked with
/// image points or lines, controls the distance to the target.

#include "visualservo/features/feature_base.hpp"

namespace visualservo {

/// s = ln Z_g for the centroid P_g = (X_g, Y_g, Z_g) of points (n, 3) in the camera frame
/// (metres). The centroid moves as a point of the object, P_g_dot = -v + [P_g]x omega, so
///
///     L = (0, 0, -1, -Y_g, X_g, 0) / Z_g
///
/// (the depth row of eq. 4 divided by Z_g). No heap allocation per update once sized.
class CentroidDepthFeature : public FeatureBase {
 public:
  CentroidDepthFeature();
  /// s* from the points (n >= 1, finite, centroid Z_g > 0) in the desired camera frame.
  void set_desired_from_points(const Eigen::Ref<const Points3>& points_d);
  /// s and L from the points (n, 3) in the current camera frame (finite, Z_g > 0).
  void update_from_points(const Eigen::Ref<const Points3>& points_c);
  /// Takes the state of another CentroidDepthFeature, its desired(), value(), error() and
  /// interaction_matrix() (empty s*: no desired value; empty s: no value), as pickle does.
  /// std::invalid_argument naming "state" for wrong sizes or non-finite values.
  void restore(const Eigen::VectorXd& s_star, const Eigen::VectorXd& s, const Eigen::VectorXd& e,
               const InteractionMatrix& L);
};

}  // namespace visualservo
