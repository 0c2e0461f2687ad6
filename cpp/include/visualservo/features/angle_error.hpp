#pragma once
/// Angular feature errors: differences of angles taken on the branch nearest zero.

#include <cmath>

namespace visualservo {

/// The angle a wrapped into (-period / 2, period / 2] (period 2 pi for directed angles, pi for
/// axis orientations such as the moment orientation alpha). No validation (hot path).
inline double wrap_angle_period(double a, double period = 2.0 * M_PI) {
  const double half = 0.5 * period;
  if (a > -half && a <= half) return a;  // the usual case, exact
  double r = std::remainder(a, period);  // in [-half, half]
  if (r <= -half) r += period;
  return r;
}

}  // namespace visualservo
