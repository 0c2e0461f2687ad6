// Photometric servoing as a scheme of the servo task object: Servo with
// Scheme::kPhotometric, the measurement being the camera image (and the plane's pose for its
// depth), against simulate_photometric on the same task (Collewet and Marchand 2011).

#include <gtest/gtest.h>

#include "limit_malloc.hpp"
#include "photometric_test_support.hpp"
#include "visualservo/geometry/exp_twist.hpp"
#include "visualservo/geometry/pose.hpp"
#include "visualservo/servo/servo.hpp"
#include "visualservo/simulation/photometric_simulation.hpp"

namespace vs = visualservo;

namespace {

const vs::Pose kDesired =
    vs::pose(Eigen::Vector3d(0.0, 0.0, 0.5), Eigen::Vector3d(0.05, -0.04, 0.1));

// The camera displaced from the desired one by (1, -1, 2) cm and 2 degrees about its axis.
vs::Pose start_pose() {
  const vs::Pose cdTc = vs::pose(Eigen::Vector3d(0.01, -0.01, 0.02), Eigen::Vector3d(0, 0, 0.035));
  return cdTc.inverse(Eigen::Isometry) * kDesired;
}

vs::Servo photometric_servo(const vs::TexturedPlane& plane, vs::InteractionChoice choice,
                            double gain) {
  vs::ServoModel model;
  model.camera = vs::testing::photometric_camera();
  model.plane = plane;
  vs::ServoOptions options;
  options.scheme = vs::Scheme::kPhotometric;
  options.interaction = choice;
  options.gain = vs::AdaptiveGain(gain);
  return vs::Servo(model, options);
}

}  // namespace

// Collewet and Marchand 2011, eq. (18) with mu = 0: the Servo-driven loop (render, update,
// integrate the twist) is simulate_photometric's loop, and converges with sub-pixel accuracy.
TEST(PhotometricServoScheme, ConvergesSubPixelAndMatchesSimulatePhotometric) {
  const vs::Camera& camera = vs::testing::photometric_camera();
  const vs::TexturedPlane plane = vs::testing::smooth_plane();
  for (const auto choice : {vs::InteractionChoice::kDesired, vs::InteractionChoice::kCurrent}) {
    vs::PhotometricOptions o;
    o.interaction = choice;
    o.record_history = false;
    const vs::PhotometricResult r =
        vs::simulate_photometric(camera, plane, start_pose(), kDesired, o);
    ASSERT_EQ(r.status, vs::SimulationStatus::kConverged);
    EXPECT_LT(r.corner_error_px, 0.1);
    vs::Servo servo = photometric_servo(plane, choice, o.gain);
    servo.set_desired_pose(kDesired);
    vs::Pose cTo = start_pose();
    vs::Measurement m;
    for (int k = 0; k < r.iterations; ++k) {
      m.image = plane.render(camera, cTo);
      m.cTo = cTo;
      const vs::ServoOutput& out = servo.update(m);
      ASSERT_EQ(out.status, vs::ServoStatus::kOk) << k;
      cTo = vs::exp_twist(out.twist, o.dt).inverse(Eigen::Isometry) * cTo;
    }
    EXPECT_LT((cTo.matrix() - r.cTo.matrix()).cwiseAbs().maxCoeff(), 1e-9);
    // Sub-pixel: the texture's corners within 0.1 px of the desired view.
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector3d p(((i & 1) ? 0.4 : -0.4), ((i & 2) ? 0.3 : -0.3), 0.0);
      const Eigen::Vector3d a = cTo * p, b = kDesired * p;
      const Eigen::Vector3d pa = camera.K() * (a / a.z()), pb = camera.K() * (b / b.z());
      EXPECT_LT((pa - pb).head<2>().norm(), 0.1);
    }
  }
}

// The desired image can be shown instead of rendered (no plane in the model); the update then
// equals the one from the rendered desired image, and allocates nothing once sized.
TEST(PhotometricServoScheme, DesiredImageShownAndNoAllocationPerUpdate) {
  const vs::Camera& camera = vs::testing::photometric_camera();
  const vs::TexturedPlane plane = vs::testing::smooth_plane();
  vs::ServoModel model;
  model.camera = camera;
  vs::ServoOptions options;
  options.scheme = vs::Scheme::kPhotometric;
  vs::Servo shown(model, options);
  EXPECT_THROW(shown.set_desired_pose(kDesired), std::invalid_argument);  // no plane to render
  vs::Measurement d;
  d.image = plane.render(camera, kDesired);
  d.cTo = kDesired;
  shown.set_desired_measurement(d);
  vs::Servo rendered = photometric_servo(plane, options.interaction, 0.5);
  rendered.set_desired_pose(kDesired);
  vs::Measurement m;
  m.cTo = start_pose();
  m.image = plane.render(camera, m.cTo);
  const vs::Twist a = shown.update(m).twist, b = rendered.update(m).twist;
  EXPECT_TRUE(a.isApprox(b, 1e-14)) << a.transpose() << " / " << b.transpose();
  EXPECT_GT(a.norm(), 0.0);
  EXPECT_EQ(vs::testing::allocations_of([&](int) { shown.update(m); }), 0);
  // The scheme needs the true pose (the plane's depth) and a camera.
  options.three_d = vs::ThreeDSource::kEstimated;
  EXPECT_THROW(vs::Servo(model, options), std::invalid_argument);
}
