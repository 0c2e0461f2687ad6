#pragma once
/// Common Eigen types of the library. Row-major point arrays match numpy's (n, 3) layout so
/// that Python arrays map without copies.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace visualservo {

/// n points, one per row, coordinates (X, Y, Z) in metres, in the frame the name says.
using Points3 = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
/// n image points, one per row, (u, v) in pixels or (x, y) normalized.
using Points2 = Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>;
/// Velocity screw (v, omega): translation first, m/s then rad/s.
using Twist = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;
/// A rigid pose aTb: x_a = aRb x_b + a_t_b.
using Pose = Eigen::Isometry3d;

}  // namespace visualservo
