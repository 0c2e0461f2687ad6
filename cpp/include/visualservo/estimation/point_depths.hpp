#pragma once
/// Depth of each model point from an estimated pose, for the pixel-and-depth features (eq. 4-5).

#include "visualservo/core/types.hpp"

namespace visualservo {

/// Z_i, the third coordinate of cTo P_i, for points P_i (n, 3) in the object frame (metres).
/// Throws std::invalid_argument for non-finite points.
Eigen::VectorXd point_depths(const Eigen::Ref<const Points3>& object_points, const Pose& cTo);

}  // namespace visualservo
