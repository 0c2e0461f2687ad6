#pragma once
/// Point models of targets, in the object frame o, each centred on its centroid (metres).
/// For all three, M = sum [p_i]x^2 (eq. 19) is diagonal. Eq. (20) is exact only when, further,
/// sum p_i p_i^t = alpha I (eq. 52): true for the tetrahedron and the cube, not for the square
/// (sum p_i p_i^t = diag(c, c, 0)), see is_isotropic_target.

#include "visualservo/core/types.hpp"

namespace visualservo {

/// The 4 vertices of a regular tetrahedron with edge length `edge`: alternate corners of the
/// cube [-a, a]^3, a = edge / (2 sqrt 2): (a, a, a), (a, -a, -a), (-a, a, -a), (-a, -a, a).
Points3 tetrahedron(double edge);

/// The 4 corners of a square of side `side` in the plane z = 0, counter-clockwise from
/// (-side/2, -side/2, 0); with `center`, a 5th point at the origin (the paper's stereo target).
Points3 square(double side, bool center = false);

/// The 8 corners of a cube of edge length `edge`, (+-edge/2, +-edge/2, +-edge/2).
Points3 cube(double edge);

/// Points `points_o` (n, 3) in the object frame moved to frame a: p_a = aTo p_o.
Points3 transform_points(const Pose& aTo, const Eigen::Ref<const Points3>& points_o);

/// The same into a caller-owned array `points_a` of n rows (a numpy array's buffer, say): the
/// same check of `points_o` and the same arithmetic, no heap allocation. Throws
/// std::invalid_argument naming "points_a" if its number of rows is not n.
void transform_points(const Pose& aTo, const Eigen::Ref<const Points3>& points_o,
                      Eigen::Ref<Points3> points_a);

/// The same into a caller-owned array (resized only if its size differs; no heap allocation
/// otherwise), without validation: the per-iteration form, with the same arithmetic.
void transform_points_into(const Pose& aTo, const Eigen::Ref<const Points3>& points_o,
                           Points3& points_a);

}  // namespace visualservo
