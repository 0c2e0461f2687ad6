#pragma once
// Shared helpers of the feature, control and servo tests: random poses in front of the camera,
// the central finite-difference check of an interaction matrix, a spiral target and the
// message of a refused argument.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

#include "visualservo/core/random.hpp"
#include "visualservo/core/types.hpp"
#include "visualservo/geometry/exp_twist.hpp"
#include "visualservo/geometry/pose.hpp"

namespace visualservo::testing {

/// n points (object frame, metres) on a spiral, at three depth levels.
inline Points3 spiral(int n) {
  Points3 model(n, 3);
  for (int i = 0; i < n; ++i) {
    model.row(i) << 0.1 * std::cos(2.4 * i), 0.08 * std::sin(2.4 * i), 0.02 * (i % 3);
  }
  return model;
}

/// The message of the std::invalid_argument that `f` throws ("" if it throws none).
inline std::string invalid_argument_message(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

inline Eigen::Vector3d random_vector(Random& r, double half_width) {
  return Eigen::Vector3d(r.uniform_symmetric(half_width), r.uniform_symmetric(half_width),
                         r.uniform_symmetric(half_width));
}

/// An object pose 0.5-0.9 m in front of the camera with a rotation of at most `max_angle`.
inline Pose random_cTo(Random& r, double max_angle = 1.5) {
  Eigen::Vector3d axis = random_vector(r, 1.0);
  while (axis.norm() < 1e-3) axis = random_vector(r, 1.0);
  const double angle = max_angle * r.uniform();
  return pose(Eigen::Vector3d(r.uniform_symmetric(0.08), r.uniform_symmetric(0.08),
                              0.5 + 0.4 * r.uniform()),
              axis.normalized() * angle);
}

inline Twist random_twist(Random& r) {
  Twist xi;
  for (int i = 0; i < 6; ++i) xi(i) = r.uniform_symmetric(1.0);
  return xi;
}

/// The camera moved by exp(h xi): cTo' = exp_twist(xi, h)^-1 cTo.
inline Pose moved(const Pose& cTo, const Twist& xi, double h) {
  return exp_twist(xi, h).inverse(Eigen::Isometry) * cTo;
}

/// Max over coordinates of |FD - L xi| / (1 + |L xi|_inf), FD = (s(+h) - s(-h)) / 2h.
inline double fd_mismatch(const std::function<Eigen::VectorXd(const Pose&)>& s_of,
                          const Eigen::MatrixXd& L, const Pose& cTo, const Twist& xi,
                          double h = 1e-5) {
  const Eigen::VectorXd fd = (s_of(moved(cTo, xi, h)) - s_of(moved(cTo, xi, -h))) / (2.0 * h);
  const Eigen::VectorXd Lxi = L * xi;
  return (fd - Lxi).cwiseAbs().maxCoeff() / (1.0 + Lxi.cwiseAbs().maxCoeff());
}

}  // namespace visualservo::testing
