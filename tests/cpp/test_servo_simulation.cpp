#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "visualservo/geometry/pose.hpp"
#include "visualservo/geometry/targets.hpp"
#include "visualservo/robots/cartesian_gantry.hpp"
#include "visualservo/simulation/servo_simulation.hpp"

namespace vs = visualservo;

namespace {

vs::SimulationSetup monocular_setup() {
  vs::SimulationSetup s;
  s.target = vs::tetrahedron(0.1);
  s.cTo = vs::pose(Eigen::Vector3d(0.02, -0.01, 0.55), Eigen::Vector3d(0.1, -0.15, 0.3));
  s.cdTo = vs::pose(Eigen::Vector3d(-0.03, 0.02, 0.45), Eigen::Vector3d(-0.05, 0.1, -0.1));
  s.camera = vs::Camera(500, 500, 320, 240, 0, 640, 480);
  return s;
}

vs::SimulationSetup stereo_setup() {
  vs::SimulationSetup s;
  s.target = vs::square(0.11, true);
  s.cTo = vs::pose(Eigen::Vector3d(0.0, 0.0, 0.6), Eigen::Vector3d::Zero());
  s.cdTo = vs::pose(Eigen::Vector3d(0.01, -0.01, 0.5), Eigen::Vector3d(0.15, -0.1, 0.3));
  s.rig = vs::StereoRig(vs::Camera(300, 450, 100, 100, 0, 200, 200), 0.118);
  return s;
}

}  // namespace

TEST(ServoSimulation, EverySchemeConvergesFromAModerateDisplacement) {
  for (vs::Scheme scheme :
       {vs::Scheme::kIbvs, vs::Scheme::kIbvsDepth, vs::Scheme::kPoints3d, vs::Scheme::kPoseFp,
        vs::Scheme::kPbvs, vs::Scheme::kPbvsObject, vs::Scheme::kTwoAndHalfD,
        vs::Scheme::kStereoIbvs, vs::Scheme::kStereoDisparity}) {
    vs::SimulationOptions o;
    o.servo.scheme = scheme;
    const vs::SimulationSetup s = vs::is_stereo(scheme) ? stereo_setup() : monocular_setup();
    o.dt = vs::is_stereo(scheme) ? 1.0 / 30.0 : 0.04;
    const vs::SimulationResult r = vs::simulate(s, o);
    EXPECT_EQ(r.status, vs::SimulationStatus::kConverged) << vs::scheme_name(scheme);
    EXPECT_LT(r.metrics.final_translation_error, 1e-4);
    EXPECT_EQ(r.samples, r.iterations + 1);
    EXPECT_EQ(r.t.size(), static_cast<std::size_t>(r.samples));
    EXPECT_EQ(r.cTo.size(), 16u * r.samples);
    EXPECT_EQ(r.error.size(), static_cast<std::size_t>(r.feature_dimension) * r.samples);
    ASSERT_TRUE(r.metrics.path_ratio.has_value());
    EXPECT_TRUE(std::isfinite(*r.metrics.path_ratio));
    EXPECT_NEAR(r.metrics.time_to_converge.value(), r.t.back(), 1e-12);
    EXPECT_GE(r.metrics.min_border_distance.value(), 0.0);
    EXPECT_FALSE(r.metrics.min_joint_limit_distance.has_value());  // no robot
    // Stopped within the tolerance of the goal: at most that short of the straight line.
    EXPECT_GE(r.metrics.path_length, r.metrics.straight_distance - 2e-4);
  }
}

TEST(ServoSimulation, SteppingEqualsRunning) {
  vs::SimulationOptions o;
  o.servo.scheme = vs::Scheme::kIbvs;
  o.sensor.noise = vs::NoiseKind::kUniform;
  o.sensor.noise_u = o.sensor.noise_v = 0.5;
  o.max_time = 4.0;
  vs::ServoSimulation stepped(monocular_setup(), o);
  while (stepped.step() == vs::SimulationStatus::kRunning) {
  }
  const vs::SimulationResult whole = vs::simulate(monocular_setup(), o);
  EXPECT_EQ(stepped.result().status, whole.status);
  EXPECT_EQ(stepped.result().cTo, whole.cTo);
  EXPECT_EQ(stepped.result().velocity, whole.velocity);
}

TEST(ServoSimulation, SimulateManyDoesNotDependOnThreads) {
  std::vector<vs::SimulationSetup> setups;
  std::vector<vs::SimulationOptions> options;
  for (int i = 0; i < 6; ++i) {
    vs::SimulationSetup s = monocular_setup();
    s.cTo = vs::pose(Eigen::Vector3d(0.01 * i, -0.005 * i, 0.5 + 0.01 * i),
                     Eigen::Vector3d(0.05 * i, -0.03, 0.02 * i));
    setups.push_back(s);
    vs::SimulationOptions o;
    o.sensor.noise = vs::NoiseKind::kGaussian;
    o.sensor.noise_u = o.sensor.noise_v = 0.3;
    o.seed = 100 + i;
    o.max_time = 5.0;
    options.push_back(o);
  }
  const auto one = vs::simulate_many(setups, options, 1);
  const auto two = vs::simulate_many(setups, options, 2);
  ASSERT_EQ(one.size(), setups.size());
  for (std::size_t i = 0; i < setups.size(); ++i) {
    const vs::SimulationResult alone = vs::simulate(setups[i], options[i]);
    EXPECT_EQ(one[i].cTo, alone.cTo);
    EXPECT_EQ(two[i].cTo, alone.cTo);
    EXPECT_EQ(two[i].metrics.path_length, alone.metrics.path_length);
  }
  std::vector<vs::SimulationOptions> wrong(2);
  EXPECT_THROW(vs::simulate_many(setups, wrong, 1), std::invalid_argument);
}

// SimulationBatch (tasks added while the first ones run) gives simulate's result for each task
// whatever the threads, rethrows the error of the lowest failed task, and stops cleanly when
// it is dropped before finish() (a conversion error in the Python binding).
TEST(ServoSimulation, BatchEqualsSimulateAndKeepsTheLowestFailure) {
  std::vector<vs::SimulationSetup> setups;
  vs::SimulationOptions o;
  o.sensor.noise = vs::NoiseKind::kUniform;
  o.sensor.noise_u = o.sensor.noise_v = 0.4;
  o.max_time = 3.0;
  for (int i = 0; i < 7; ++i) {
    vs::SimulationSetup s = monocular_setup();
    s.cTo = vs::pose(Eigen::Vector3d(0.01 * i, 0.004 * i, 0.52 + 0.01 * i),
                     Eigen::Vector3d(0.02 * i, 0.04, -0.03 * i));
    setups.push_back(s);
  }
  for (int threads : {1, 2, 3, 0}) {
    vs::SimulationBatch batch(setups.size(), threads);
    for (std::size_t i = 0; i < setups.size(); ++i) {
      vs::SimulationOptions task = o;
      task.seed = 7 + i;
      batch.add(setups[i], task);
    }
    const std::vector<vs::SimulationResult> results = batch.finish();
    ASSERT_EQ(results.size(), setups.size());
    for (std::size_t i = 0; i < setups.size(); ++i) {
      vs::SimulationOptions task = o;
      task.seed = 7 + i;
      const vs::SimulationResult alone = vs::simulate(setups[i], task);
      EXPECT_EQ(results[i].status, alone.status) << threads << " threads, task " << i;
      EXPECT_EQ(results[i].cTo, alone.cTo) << threads << " threads, task " << i;
      EXPECT_EQ(results[i].pixels, alone.pixels) << threads << " threads, task " << i;
      EXPECT_EQ(results[i].metrics.max_pixel_excursion, alone.metrics.max_pixel_excursion);
    }
  }
  // Tasks 2 (too few points: "target") and 5 (the goal behind the camera: "cdTo") are bad: the
  // error of task 2 is the one rethrown, whatever the threads.
  std::vector<vs::SimulationSetup> bad = setups;
  bad[2].target = bad[2].target.topRows(2).eval();
  bad[5].cdTo = vs::pose(Eigen::Vector3d(0.0, 0.0, -0.5), Eigen::Vector3d::Zero());
  for (int threads : {1, 2, 3}) {
    vs::SimulationBatch batch(bad.size(), threads);
    for (const vs::SimulationSetup& s : bad) batch.add(s, o);
    try {
      batch.finish();
      ADD_FAILURE() << "no exception with " << threads << " threads";
    } catch (const std::invalid_argument& error) {
      EXPECT_EQ(std::string(error.what()).rfind("target", 0), 0u) << error.what();
    }
    EXPECT_THROW(vs::simulate_many(bad, {o}, threads), std::invalid_argument);
  }
  {
    vs::SimulationBatch batch(4, 2);
    batch.add(setups[0], o);
    batch.add(setups[1], o);
    EXPECT_THROW(batch.finish(), std::invalid_argument);  // only 2 of the 4 tasks added
  }  // dropped: its workers stop (they wait for tasks 2 and 3 that never come)
  {
    vs::SimulationBatch batch(1, 2);
    batch.add(setups[0], o);
    EXPECT_THROW(batch.add(setups[1], o), std::invalid_argument);
    EXPECT_EQ(batch.finish().size(), 1u);
  }
  EXPECT_THROW(vs::SimulationBatch(3, -1), std::invalid_argument);
}

TEST(ServoSimulation, ShortGantryTravelEndsAtAJointLimit) {
  vs::SimulationSetup s = monocular_setup();
  vs::JointLimits limits = vs::CartesianGantry::default_limits();
  for (int j = 0; j < 3; ++j) {
    limits.lower(j) = -0.01;
    limits.upper(j) = 0.01;
  }
  s.robot = std::make_shared<vs::CartesianGantry>(limits, vs::JointVector::Zero());
  vs::SimulationOptions o;
  o.servo.scheme = vs::Scheme::kIbvs;
  const vs::SimulationResult r = vs::simulate(s, o);
  EXPECT_EQ(r.status, vs::SimulationStatus::kJointLimit);
  EXPECT_TRUE(r.has_robot);
  EXPECT_EQ(r.q.size(), 6u * r.samples);
  EXPECT_LE(r.metrics.min_joint_limit_distance.value(), 1e-12);
  EXPECT_FALSE(r.metrics.time_to_converge.has_value());
}

// docs/conventions.md, "Missing measurements and metrics that do not apply": empty, never inf.
TEST(ServoSimulation, MetricsThatDoNotApplyAreEmpty) {
  vs::SimulationOptions o;
  o.servo.scheme = vs::Scheme::kIbvs;
  vs::SimulationSetup s = monocular_setup();
  // A rotation about the optical axis: the camera centre stays, IBVS moves it on the way.
  s.cTo = vs::pose(Eigen::Vector3d(0.0, 0.0, 0.5), Eigen::Vector3d::Zero());
  s.cdTo = vs::pose(Eigen::Vector3d(0.0, 0.0, 0.5), Eigen::Vector3d(0.0, 0.0, 1.2));
  const vs::SimulationResult turn = vs::simulate(s, o);
  EXPECT_EQ(turn.metrics.straight_distance, 0.0);
  EXPECT_GT(turn.metrics.path_length, 0.0);
  EXPECT_FALSE(turn.metrics.path_ratio.has_value());
  // Already at the goal: converged at once, the path ratio of a path of length 0 is 1.
  s.cTo = s.cdTo;
  const vs::SimulationResult still = vs::simulate(s, o);
  EXPECT_EQ(still.status, vs::SimulationStatus::kConverged);
  EXPECT_EQ(still.metrics.path_ratio.value(), 1.0);
  EXPECT_EQ(still.metrics.time_to_converge.value(), 0.0);
  // Not converged in time: no time to converge; the border distance applies (every sample).
  s = monocular_setup();
  o.max_time = 0.2;
  const vs::SimulationResult short_run = vs::simulate(s, o);
  EXPECT_EQ(short_run.status, vs::SimulationStatus::kMaxTime);
  EXPECT_FALSE(short_run.metrics.time_to_converge.has_value());
  EXPECT_GT(short_run.metrics.min_border_distance.value(), 0.0);
}

TEST(ServoSimulation, RejectsBadSetups) {
  vs::SimulationOptions o;
  o.servo.scheme = vs::Scheme::kStereoIbvs;
  EXPECT_THROW(vs::ServoSimulation(monocular_setup(), o), std::invalid_argument);
  o.servo.scheme = vs::Scheme::kIbvs;
  o.dt = -1.0;
  EXPECT_THROW(vs::ServoSimulation(monocular_setup(), o), std::invalid_argument);
  o.dt = 0.04;
  vs::SimulationSetup behind = monocular_setup();
  behind.cTo.translation().z() = -0.5;
  EXPECT_THROW(vs::ServoSimulation(behind, o), std::invalid_argument);
  EXPECT_THROW(vs::scheme_from_name("ibvs2"), std::invalid_argument);
}
