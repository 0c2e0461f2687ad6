// Lens distortion in the closed loop (servo_simulation.hpp): the controller undistorts what
// the image shows with its camera model, so a right model changes nothing and a wrong one acts
// as a calibration error.

#include <gtest/gtest.h>

#include "visualservo/geometry/pose.hpp"
#include "visualservo/geometry/targets.hpp"
#include "visualservo/simulation/servo_simulation.hpp"

namespace vs = visualservo;

namespace {

vs::SimulationSetup setup_with(const vs::Camera& camera) {
  vs::SimulationSetup s;
  s.target = vs::tetrahedron(0.1);
  s.cTo = vs::pose(Eigen::Vector3d(0.02, -0.01, 0.55), Eigen::Vector3d(0.1, -0.15, 0.3));
  s.cdTo = vs::pose(Eigen::Vector3d(-0.03, 0.02, 0.45), Eigen::Vector3d(-0.05, 0.1, -0.1));
  s.camera = camera;
  return s;
}

vs::Camera barrel_camera() {
  Eigen::VectorXd d(5);
  d << -0.3, 0.1, 1e-3, -1e-3, -0.02;
  return vs::Camera(500, 500, 320, 240, 0, 640, 480, d);
}

}  // namespace

TEST(ServoSimulationDistortion, RightModelGivesThePinholeRun) {
  for (vs::Scheme scheme : {vs::Scheme::kIbvs, vs::Scheme::kPoints3d, vs::Scheme::kPbvs}) {
    vs::SimulationOptions o;
    o.servo.scheme = scheme;
    o.servo.three_d = vs::ThreeDSource::kEstimated;
    const vs::SimulationResult pinhole = vs::simulate(setup_with(barrel_camera().pinhole()), o);
    const vs::SimulationResult distorted = vs::simulate(setup_with(barrel_camera()), o);
    ASSERT_EQ(pinhole.status, vs::SimulationStatus::kConverged) << vs::scheme_name(scheme);
    EXPECT_EQ(distorted.status, pinhole.status) << vs::scheme_name(scheme);
    EXPECT_EQ(distorted.samples, pinhole.samples) << vs::scheme_name(scheme);
    double largest = 0.0;
    for (std::size_t i = 0; i < pinhole.velocity.size(); ++i) {
      largest = std::max(largest, std::abs(pinhole.velocity[i] - distorted.velocity[i]));
    }
    EXPECT_LT(largest, 1e-9) << vs::scheme_name(scheme);
    // The history keeps the pixels as the image shows them: the distorted projection.
    vs::Points3 p0 = vs::transform_points(setup_with(barrel_camera()).cTo, vs::tetrahedron(0.1));
    const vs::Points2 image = barrel_camera().project(p0);
    double shift = 0.0;
    for (Eigen::Index i = 0; i < image.rows(); ++i) {
      EXPECT_NEAR(distorted.pixels[2 * i], image(i, 0), 1e-12);
      EXPECT_NEAR(distorted.pixels[2 * i + 1], image(i, 1), 1e-12);
      shift = std::max(shift, std::abs(distorted.pixels[2 * i] - pinhole.pixels[2 * i]));
    }
    EXPECT_GT(shift, 0.3);  // the lens moves the points (by 0.45 px here, near the centre)
  }
}

TEST(ServoSimulationDistortion, IgnoredDistortionIsACalibrationError) {
  vs::SimulationSetup s = setup_with(barrel_camera());
  s.controller_camera = barrel_camera().pinhole();  // the controller ignores the lens
  vs::SimulationOptions o;
  o.servo.scheme = vs::Scheme::kPbvs;
  o.servo.three_d = vs::ThreeDSource::kEstimated;
  const vs::SimulationResult wrong = vs::simulate(s, o);
  const vs::SimulationResult right = vs::simulate(setup_with(barrel_camera()), o);
  // Teaching by showing: the desired pose is measured through the same wrong model, so the run
  // still ends at the true goal, but the path differs (PBVS moves on a biased pose estimate).
  EXPECT_EQ(wrong.status, vs::SimulationStatus::kConverged);
  EXPECT_LT(wrong.metrics.final_translation_error, 1e-4);
  double largest = 0.0;
  for (std::size_t i = 0; i < 6; ++i) {
    largest = std::max(largest, std::abs(wrong.velocity[i] - right.velocity[i]));
  }
  EXPECT_GT(largest, 1e-3);
}
