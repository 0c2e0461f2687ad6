#pragma once
/// Input validation at the library boundary. Every check throws std::invalid_argument with a
/// message that names the argument and says what is wrong.

#include <Eigen/Core>
#include <cmath>
#include <stdexcept>
#include <string>

#include "visualservo/core/types.hpp"

namespace visualservo {

/// Throws std::invalid_argument("<name>: <what>").
[[noreturn]] void fail_argument(const std::string& name, const std::string& what);

/// Throws std::invalid_argument("<name>: <what>"); the per-iteration form (the strings are
/// built only here, when it throws).
[[noreturn]] void fail_argument(const char* name, const char* what);

/// Requires every coefficient of `m` to be finite (no NaN, no inf).
template <typename Derived>
void require_finite(const Eigen::DenseBase<Derived>& m, const std::string& name) {
  if (!m.allFinite()) fail_argument(name, "contains NaN or inf");
}

/// The same, building no string unless it throws (safe on the per-iteration path).
template <typename Derived>
void require_finite(const Eigen::DenseBase<Derived>& m, const char* name) {
  if (!m.allFinite()) fail_argument(name, "contains NaN or inf");
}

/// Requires a computed result to be finite: throws std::invalid_argument naming the inputs
/// `name` ("<name>: <what>", e.g. "the result overflows") otherwise. For results that overflow
/// although every input is finite (values near 1e300, or divisions by denormals). Builds no
/// string unless it throws.
template <typename Derived>
void require_finite_result(const Eigen::DenseBase<Derived>& m, const char* name, const char* what) {
  if (!m.allFinite()) fail_argument(name, what);
}

/// Largest coordinate magnitude the pose estimators accept (metres or pixels): their sums of
/// squares overflow near 1e154, so larger inputs are refused rather than giving an infinite
/// reprojection error.
inline constexpr double kCoordinateBound = 1e100;

/// Requires every coefficient of `m` to be finite and at most kCoordinateBound in magnitude.
template <typename Derived>
void require_bounded_coordinates(const Eigen::DenseBase<Derived>& m, const char* name) {
  if (!m.allFinite()) fail_argument(name, "contains NaN or inf");
  if (m.size() > 0 && !(m.derived().array().abs().maxCoeff() <= kCoordinateBound)) {
    fail_argument(name, "has coordinates above 1e100 in magnitude: the projection would overflow");
  }
}

/// Requires a finite scalar.
void require_finite(double value, const std::string& name);
void require_finite(double value, const char* name);

/// Requires a finite value > 0.
void require_positive(double value, const std::string& name);

/// Requires a finite value >= 0.
void require_non_negative(double value, const std::string& name);

/// True if every coefficient of `m` is finite: the answer of Eigen's allFinite(), computed as
/// sum(m * 0) == 0 (a product of 0 with inf or NaN is NaN, with a finite value +-0), which Eigen
/// vectorises where allFinite() tests one coefficient at a time (perf on visualservo_bench: the
/// allFinite() tests of L, s and e were about a fifth of a 4-point IBVS iteration). No
/// allocation; true for an empty matrix.
template <typename Derived>
bool all_finite(const Eigen::DenseBase<Derived>& m) {
  return (m.derived().array() * 0.0).sum() == 0.0;
}

/// Throws std::invalid_argument("<name>: contains NaN or inf").
[[noreturn]] void fail_not_finite(const char* name);

/// Throws std::invalid_argument naming `name` if `count` < `minimum` points.
void require_point_count(Eigen::Index count, Eigen::Index minimum, const char* name);

/// Throws std::invalid_argument naming `name` if `count` differs from `expected` (the number
/// of points of the desired features).
void require_same_count(Eigen::Index count, Eigen::Index expected, const char* name);

/// Throws std::invalid_argument naming `name` unless every depth is finite and > 0.
void require_positive_depths(const Eigen::Ref<const Eigen::VectorXd>& depths, const char* name);

/// Throws std::invalid_argument naming `name` unless every point is finite with Z > 0.
void require_points_in_front(const Eigen::Ref<const Points3>& points, const char* name);

/// Throws std::invalid_argument naming `name` unless every point of a target seen from a pose
/// (finite coordinates, checked before) has Z > 0: its message says the pose puts a target
/// point at or behind the camera.
void require_target_in_front(const Points3& points, const char* name);

/// The checks of a measurement of points as pixels (n, 2) and depths (n,) (metres): `expected`
/// points (with expected < 0, a desired value: at least 3, as many depths as pixels), finite
/// pixels, finite depths > 0; throws std::invalid_argument naming "pixels" or "depths".
inline void require_pixels_and_depths(const Eigen::Ref<const Points2>& pixels,
                                      const Eigen::Ref<const Eigen::VectorXd>& depths,
                                      Eigen::Index expected = -1) {
  if (expected < 0) {
    require_point_count(pixels.rows(), 3, "pixels");
    require_same_count(depths.size(), pixels.rows(), "depths");
  } else {
    require_same_count(pixels.rows(), expected, "pixels");
    require_same_count(depths.size(), expected, "depths");
  }
  require_finite(pixels, "pixels");
  require_positive_depths(depths, "depths");
}

/// Throws std::invalid_argument naming `name`: a pixel of its points overflows (a point too close
/// to the plane Z = 0).
[[noreturn]] void fail_pixel_overflow(const char* name);

/// Largest image side (pixels) a camera takes: the value of Camera::kMaxImageSide, here so that
/// an intrinsic matrix is checked without a camera.
inline constexpr int kMaxCameraImageSide = 32768;

/// How far outside its image a camera's principal point may lie, in image sizes: the value of
/// Camera::kMaxPrincipalPointOffset.
inline constexpr double kMaxCameraPrincipalPointOffset = 10.0;

/// Throws std::invalid_argument("<name>: must lie within ...") unless the principal point
/// coordinate `c` (pixels) lies within kMaxCameraPrincipalPointOffset image sizes of an image
/// `size` pixels long: -10 size <= c <= 11 size. `side` names the size ("width" or "height").
void require_principal_point(double c, int size, const std::string& name, const char* side);

/// Throws std::invalid_argument naming `name` unless K is a valid intrinsic matrix
/// [[fx, skew, cx], [0, fy, cy], [0, 0, 1]]: finite, upper triangular with K[2, 2] = 1, fx, fy
/// > 0, its principal point within reach of the largest image (require_principal_point with
/// kMaxCameraImageSide), 1 / fx, 1 / fy and K^-1 finite. What Camera::from_matrix accepts for
/// some image size.
void require_camera_matrix(const Eigen::Matrix3d& K, const char* name);

}  // namespace visualservo
