// The schemes 'polar', 'partitioned' and 'moments' in simulate, through
// Servo: the 180-degree rotation about the optical axis, a planar target, and a degenerate
// configuration during a run (the status kSingular, never NaN).

#include <gtest/gtest.h>

#include <cmath>

#include "visualservo/features/degenerate_feature.hpp"
#include "visualservo/geometry/pose.hpp"
#include "visualservo/geometry/targets.hpp"
#include "visualservo/servo/servo.hpp"
#include "visualservo/simulation/servo_simulation.hpp"

namespace vs = visualservo;

namespace {
vs::SimulationSetup half_turn() {
  vs::SimulationSetup setup;
  setup.target = vs::square(0.2);
  setup.cTo = vs::pose(Eigen::Vector3d(0.0, 0.0, 0.6), Eigen::Vector3d(0.0, 0.0, M_PI));
  setup.cdTo = vs::pose(Eigen::Vector3d(0.0, 0.0, 0.6), Eigen::Vector3d::Zero());
  setup.camera = vs::Camera(800.0, 800.0, 320.0, 240.0, 0.0, 640, 480);
  return setup;
}
}  // namespace

TEST(DecoupledSchemes, HalfTurnConvergesWithoutRetreatWhereIbvsDiverges) {
  for (vs::Scheme scheme : {vs::Scheme::kPolar, vs::Scheme::kPartitioned, vs::Scheme::kIbvs}) {
    vs::SimulationOptions options;
    options.servo.scheme = scheme;
    options.max_time = 40.0;
    const vs::SimulationResult r = vs::simulate(half_turn(), options);
    double retreat = 0.0;
    for (std::size_t k = 0; k < static_cast<std::size_t>(r.samples); ++k)
      retreat = std::max(retreat, r.cTo[16 * k + 11] - 0.6);
    if (scheme == vs::Scheme::kIbvs) {
      EXPECT_NE(r.status, vs::SimulationStatus::kConverged);
      EXPECT_GT(retreat, 1.0);
    } else {
      EXPECT_EQ(r.status, vs::SimulationStatus::kConverged) << vs::scheme_name(scheme);
      EXPECT_LT(retreat, scheme == vs::Scheme::kPolar ? 1e-9 : 5e-4) << vs::scheme_name(scheme);
    }
  }
}

TEST(DecoupledSchemes, MomentsConvergeOnAPlanarTarget) {
  vs::SimulationSetup setup;
  setup.target.resize(4, 3);
  setup.target << -0.06, -0.038, 0.0, 0.06, -0.038, 0.0, 0.03, 0.032, 0.0, -0.03, 0.042, 0.0;
  setup.cTo = vs::pose(Eigen::Vector3d(0.03, -0.02, 0.7), Eigen::Vector3d(0.1, -0.08, 0.5));
  setup.cdTo = vs::pose(Eigen::Vector3d(0.0, 0.0, 0.6), Eigen::Vector3d::Zero());
  setup.camera = vs::Camera(800.0, 780.0, 320.0, 240.0, 2.0, 640, 480);
  vs::SimulationOptions options;
  options.servo.scheme = vs::Scheme::kMoments;
  const vs::SimulationResult r = vs::simulate(setup, options);
  EXPECT_EQ(r.status, vs::SimulationStatus::kConverged);
  EXPECT_EQ(r.feature_dimension, 6);
}

// A point on the optical axis has no polar angle: at the desired pose a clear error, during a
// run the status kSingular with a zero twist (Servo) and the end of the run (simulate).
TEST(DecoupledSchemes, DegenerateFeaturesAreTheStatusSingularInARun) {
  vs::SimulationSetup setup;
  setup.target = vs::square(0.1, true);
  setup.cTo = vs::pose(Eigen::Vector3d(0.0, 0.0, 0.5), Eigen::Vector3d(0.0, 0.0, 0.3));
  setup.cdTo = vs::pose(Eigen::Vector3d(0.02, 0.01, 0.5), Eigen::Vector3d::Zero());
  setup.camera = vs::Camera(800.0, 800.0, 320.0, 240.0, 0.0, 640, 480);
  vs::SimulationOptions options;
  options.servo.scheme = vs::Scheme::kPolar;
  const vs::SimulationResult r = vs::simulate(setup, options);
  EXPECT_EQ(r.status, vs::SimulationStatus::kSingular);
  EXPECT_EQ(r.iterations, 0);
  for (double v : r.velocity) EXPECT_TRUE(std::isfinite(v));

  vs::ServoModel model;
  model.camera = setup.camera;
  model.target = setup.target;
  vs::ServoOptions servo_options;
  servo_options.scheme = vs::Scheme::kPolar;
  vs::Servo servo(model, servo_options);
  servo.set_desired_pose(setup.cdTo);
  vs::Measurement m;
  m.points = vs::transform_points(setup.cTo, setup.target);
  m.depths = m.points.col(2);
  m.pixels = setup.camera->project(m.points);
  const vs::ServoOutput& out = servo.update(m);
  EXPECT_EQ(out.status, vs::ServoStatus::kSingular);
  EXPECT_TRUE(out.twist.isZero(0.0));
  EXPECT_THROW(servo.set_desired_pose(setup.cTo), vs::DegenerateFeature);
}
