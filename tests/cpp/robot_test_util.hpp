#pragma once
// Helpers shared by the robot tests: the SE(3) logarithm and a finite-difference Jacobian
// computed from forward kinematics only, and random configurations within the joint limits.

#include <Eigen/LU>

#include "visualservo/core/random.hpp"
#include "visualservo/geometry/pose.hpp"
#include "visualservo/geometry/rotation.hpp"
#include "visualservo/geometry/skew.hpp"
#include "visualservo/robots/robot.hpp"

namespace robot_test {

namespace vs = visualservo;

// The twist xi with exp_twist(xi, 1) = T: rotation vector phi = thetau(R), translation
// rho = V(phi)^-1 t with V the left Jacobian of SO(3).
inline vs::Twist se3_log(const vs::Pose& T) {
  const Eigen::Vector3d phi = vs::thetau(T.linear());
  const double theta = phi.norm();
  const Eigen::Matrix3d W = vs::skew(phi);
  Eigen::Matrix3d V = Eigen::Matrix3d::Identity();
  if (theta > 1e-8) {
    V += (1.0 - std::cos(theta)) / (theta * theta) * W +
         (theta - std::sin(theta)) / (theta * theta * theta) * W * W;
  } else {
    V += 0.5 * W + W * W / 6.0;
  }
  vs::Twist xi;
  xi << V.inverse() * T.translation(), phi;
  return xi;
}

// Column i: central difference of log(bTe(q)^-1 bTe(q +- h e_i)) / (2 h): the end-effector
// twist in frame e per unit joint velocity, from forward kinematics alone.
inline vs::Matrix6d finite_difference_jacobian(const vs::Robot& robot, const vs::JointVector& q,
                                               double h = 1e-6) {
  const vs::Pose eTb = vs::inverse(robot.forward_kinematics(q));
  vs::Matrix6d J;
  for (int i = 0; i < 6; ++i) {
    vs::JointVector plus = q, minus = q;
    plus(i) += h;
    minus(i) -= h;
    J.col(i) = (se3_log(eTb * robot.forward_kinematics(plus)) -
                se3_log(eTb * robot.forward_kinematics(minus))) /
               (2.0 * h);
  }
  return J;
}

// A configuration drawn uniformly inside the limits, `margin` (fraction of each range) away
// from them.
inline vs::JointVector random_q(const vs::Robot& robot, vs::Random& rng, double margin = 0.02) {
  vs::JointVector q;
  for (int i = 0; i < 6; ++i) {
    const double lo = robot.lower_limits()(i), hi = robot.upper_limits()(i);
    const double range = hi - lo;
    q(i) = lo + range * (margin + (1.0 - 2.0 * margin) * rng.uniform());
  }
  return q;
}

inline double max_abs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

}  // namespace robot_test
