#pragma once
/// Least-squares rigid transform between two point sets (Horn 1987; Kabsch; Umeyama 1991).

#include "visualservo/core/types.hpp"

namespace visualservo {

/// The pose cTo minimising sum_i |cTo P_i - p_i|^2 for model points P_i (n, 3) in the object
/// frame and measured points p_i (n, 3) in the camera frame (metres): centroids, SVD of the
/// cross-covariance, and the det correction that makes the result a rotation (never a
/// reflection). Throws std::invalid_argument for fewer than 3 points, mismatched counts,
/// non-finite values, or a collinear or coincident model.
Pose fit_rigid_pose(const Eigen::Ref<const Points3>& model_points_o,
                    const Eigen::Ref<const Points3>& measured_points_c);

/// sqrt((1/n) sum_i |cTo P_i - p_i|^2), metres: the residual of a rigid fit.
double rigid_fit_rms(const Eigen::Ref<const Points3>& model_points_o,
                     const Eigen::Ref<const Points3>& measured_points_c, const Pose& cTo);

}  // namespace visualservo
