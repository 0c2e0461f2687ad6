// 2 1/2 D visual servoing (Malis, Chaumette and Boudet 1999): the interaction matrix against
// central finite differences, its closed-form inverse, and the analytic properties of the
// closed loop (exponential decay of every error component, straight image path of the
// reference point, fixed rotation axis) with their discrete-time tolerances.

#include <gtest/gtest.h>

#include <cmath>

#include "visualservo/features/two_and_half_d_features.hpp"
#include "visualservo/geometry/exp_twist.hpp"
#include "visualservo/geometry/pose.hpp"
#include "visualservo/geometry/targets.hpp"
#include "visualservo/simulation/servo_simulation.hpp"

namespace vs = visualservo;

namespace {
const vs::Pose kDesired =
    vs::pose(Eigen::Vector3d(0.04, 0.01, 0.53), Eigen::Vector3d(0.3, -0.2, 0.4));
const vs::Pose kCurrent =
    vs::pose(Eigen::Vector3d(-0.05, 0.03, 0.7), Eigen::Vector3d(-0.4, 0.5, 1.2));
const Eigen::Vector3d kReference(0.01, -0.02, 0.03);

Eigen::VectorXd features_at(const vs::Pose& cTo) {
  vs::TwoAndHalfDFeatures f(kDesired, kReference);
  f.update(cTo);
  return f.value();
}
}  // namespace

// s_dot = L v: L against central differences of s along each twist component (the camera moves
// by exp(h v): cTo <- exp(h v)^-1 cTo).
TEST(TwoAndHalfDFeatures, InteractionMatrixMatchesCentralDifferences) {
  vs::TwoAndHalfDFeatures f(kDesired, kReference);
  f.update(kCurrent);
  const double h = 1e-6;
  for (int j = 0; j < 6; ++j) {
    vs::Twist v = vs::Twist::Zero();
    v(j) = 1.0;
    const Eigen::VectorXd plus = features_at(vs::inverse(vs::exp_twist(v, h)) * kCurrent);
    const Eigen::VectorXd minus = features_at(vs::inverse(vs::exp_twist(v, -h)) * kCurrent);
    const Eigen::VectorXd derivative = (plus - minus) / (2.0 * h);
    EXPECT_LT((derivative - f.interaction_matrix().col(j)).norm(), 1e-7) << j;
  }
  // The closed-form inverse.
  EXPECT_LT(
      (f.interaction_matrix() * f.interaction_matrix_inverse() - vs::Matrix6d::Identity()).norm(),
      1e-12);
  // s* and e: e = (x - x*, y - y*, log(Z / Z*), u theta of c*Rc).
  const Eigen::Vector3d p = kCurrent * kReference, pd = kDesired * kReference;
  EXPECT_NEAR(f.error()(2), std::log(p.z() / pd.z()), 1e-15);
  EXPECT_NEAR(f.error()(0), p.x() / p.z() - pd.x() / pd.z(), 1e-15);
  // From the homography's terms (x, y, rho, c*Rc): the same features.
  vs::TwoAndHalfDFeatures g(kDesired, kReference);
  g.update_from_ratio(p.x() / p.z(), p.y() / p.z(), p.z() / pd.z(),
                      kDesired.linear() * kCurrent.linear().transpose());
  EXPECT_LT((g.value() - f.value()).norm(), 1e-12);
  EXPECT_LT((g.interaction_matrix_inverse() - f.interaction_matrix_inverse()).norm(), 1e-10);
  EXPECT_THROW(g.update_from_ratio(0.0, 0.0, -1.0, Eigen::Matrix3d::Identity()),
               std::invalid_argument);
  EXPECT_THROW(vs::TwoAndHalfDFeatures(kDesired, Eigen::Vector3d(0.0, 0.0, -1.0)),
               std::invalid_argument);
}

// Under v = -lambda L^-1 e, e(t) = e(0) exp(-lambda t). With the twist held over dt and the exact
// SE(3) step, per step e_k+1 = e_k (1 - lambda dt) + O(dt^2): at lambda = 0.5, dt = 0.001 over
// 6 s (Table 1 task) every component stays within 5e-4 of e(0) exp(-lambda t) relative to
// ||e(0)|| (measured 8e-5); the reference point within 5e-5 (normalized units, 0.025 px at 500 px;
// measured 7e-6) of the straight image line; the rotation axis within 1e-6 rad of the first one
// (measured 2e-8).
TEST(TwoAndHalfDFeatures, ClosedLoopDecaysExponentiallyOnAStraightLineAboutAFixedAxis) {
  vs::SimulationSetup setup;
  setup.target = vs::tetrahedron(0.1);
  setup.camera = vs::Camera(500, 500, 320, 240, 0, 640, 480);
  setup.cTo = vs::inverse(vs::pose(Eigen::Vector3d(0, 0, -0.5), Eigen::Vector3d::Zero()));
  setup.cdTo = vs::inverse(vs::pose(Eigen::Vector3d(-0.225, 0.249, -0.408),
                                    Eigen::Vector3d(7.0, 37.0, -70.0) * M_PI / 180.0));
  vs::SimulationOptions options;
  options.servo.scheme = vs::Scheme::kTwoAndHalfD;
  options.dt = 0.001;
  options.max_time = 6.0;
  const vs::SimulationResult r = vs::simulate(setup, options);
  ASSERT_EQ(r.status, vs::SimulationStatus::kMaxTime);
  const int m = r.feature_dimension;
  ASSERT_EQ(m, 6);
  Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor>> e(r.error.data(),
                                                                                r.samples, 6);
  const Eigen::Matrix<double, 1, 6> e0 = e.row(0);
  const Eigen::Vector3d axis0 = e0.tail<3>().transpose().normalized();
  const Eigen::Vector2d line = e0.head<2>().transpose().normalized();
  double worst_decay = 0.0, worst_line = 0.0, worst_axis = 0.0;
  for (int k = 0; k < r.samples; ++k) {
    const double t = r.t[k];
    worst_decay = std::max(worst_decay, (e.row(k) - e0 * std::exp(-0.5 * t)).norm());
    const Eigen::Vector2d xy = e.row(k).head<2>().transpose();
    worst_line = std::max(worst_line, std::abs(line.x() * xy.y() - line.y() * xy.x()));
    const Eigen::Vector3d w = e.row(k).tail<3>().transpose();
    worst_axis = std::max(worst_axis, std::acos(std::min(1.0, w.normalized().dot(axis0))));
  }
  EXPECT_LT(worst_decay, 5e-4 * e0.norm());
  EXPECT_LT(worst_line, 5e-5);
  EXPECT_LT(worst_axis, 1e-6);
}
