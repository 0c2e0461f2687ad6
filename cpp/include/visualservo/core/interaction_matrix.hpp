#pragma once
/// The stacked interaction matrix, shared by the feature families (which compute it) and the
/// control law (which inverts it): a type of the core, so that the control law depends on
/// matrices, not on features.

#include <Eigen/Core>

namespace visualservo {

/// A stacked interaction matrix: one row per feature coordinate, 6 columns (v, omega).
using InteractionMatrix = Eigen::Matrix<double, Eigen::Dynamic, 6>;

}  // namespace visualservo
