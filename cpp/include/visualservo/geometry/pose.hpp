#pragma once
/// Homogeneous rigid poses aTb (x_a = aRb x_b + a_t_b), built, validated, composed, inverted.

#include <Eigen/Core>
#include <string>

#include "visualservo/core/types.hpp"

namespace visualservo {

/// The pose with translation `translation` (metres) and rotation R(`theta_u`) (radians).
Pose pose(const Eigen::Vector3d& translation, const Eigen::Vector3d& theta_u);

/// aTb^-1 = bTa.
Pose inverse(const Pose& aTb);

/// aTc = aTb * bTc.
Pose compose(const Pose& aTb, const Pose& bTc);

/// A validated pose from a 4x4 homogeneous matrix: finite, last row (0, 0, 0, 1) and a rotation
/// block (see require_rotation). Throws std::invalid_argument naming `name` otherwise.
Pose pose_from_matrix(const Eigen::Matrix4d& aTb, const std::string& name);

/// The pose (t, u theta) as a 6-vector, translation first, for errors and reports.
Vector6d pose_vector(const Pose& aTb);

}  // namespace visualservo
