#pragma once
/// The bound on a lens distortion coefficient that Camera accepts.

namespace visualservo {

/// Largest magnitude of a distortion coefficient: 1e6, for each of OpenCV's k1, k2, p1, p2, k3,
/// k4, k5, k6, s1, s2, s3, s4 and the fisheye k1..k4. Calibrated lenses stay within a few
/// thousand, even with the rational model; far beyond it the polynomials overflow over the image
/// (k1 = 1e300 gives infinite pixels). Camera's constructors throw std::invalid_argument naming
/// "distortion" and the coefficient ("k1 (coefficient 0) must be in [-1e+06, 1e+06]") otherwise.
inline constexpr double kMaxDistortionCoefficient = 1e6;

}  // namespace visualservo
