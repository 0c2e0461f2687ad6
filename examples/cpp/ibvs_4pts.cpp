// A first servo loop in C++: image-based visual servoing (IBVS) on the four corners of a 20 cm
// square, with a simulated free-flying camera. Each iteration projects the target into the
// current camera (pixels and depths, as a sensor would give them), asks the Servo for the twist
// v = -lambda L^+ e, and moves the camera by it for one control period. Prints the error as it
// falls; exits 0 when the camera has reached the desired pose.
#include <cmath>
#include <cstdio>
#include <visualservo/camera/camera.hpp>
#include <visualservo/geometry/exp_twist.hpp>
#include <visualservo/geometry/pose.hpp>
#include <visualservo/geometry/targets.hpp>
#include <visualservo/servo/servo.hpp>

int main() {
  using namespace visualservo;
  const Camera camera(500.0, 500.0, 320.0, 240.0, 0.0, 640, 480);  // a_u, a_v, u0, v0 (px)
  const Points3 oP = square(0.2);  // the corners of the target in the object frame o (m)

  // Desired: the square 0.75 m ahead, facing the camera. Start: off to the side, farther,
  // rotated by 50 degrees about the optical axis and tilted.
  const Pose cdTo = pose(Eigen::Vector3d(0.0, 0.0, 0.75), Eigen::Vector3d::Zero());
  const double deg = M_PI / 180.0;
  const Pose cTo =
      pose(Eigen::Vector3d(0.15, -0.1, 1.0), Eigen::Vector3d(10.0 * deg, -10.0 * deg, 50.0 * deg));

  ServoModel model;
  model.camera = camera;
  model.target = oP;
  ServoOptions options;
  options.scheme = Scheme::kIbvs;
  options.gain = AdaptiveGain(0.5);  // lambda = 0.5 / s
  Servo servo(model, options);
  servo.set_desired_pose(cdTo);

  const double dt = 0.04;   // control period (s)
  Pose wTc = inverse(cTo);  // the world frame is the object frame: wTc = oTc
  Measurement m;
  double error_px = INFINITY;
  int k = 0;
  for (; k < 1000; ++k) {
    const Pose cTo_k = inverse(wTc);  // the object in the current camera
    m.points = transform_points(cTo_k, oP);
    m.pixels = camera.project(m.points);
    m.depths = m.points.col(2);
    const ServoOutput& out = servo.update(m);
    if (out.status != ServoStatus::kOk) {
      std::printf("stopped at iteration %d: %s\n", k, servo_status_name(out.status));
      return 1;
    }
    error_px = (m.pixels - camera.project(transform_points(cdTo, oP))).cwiseAbs().maxCoeff();
    if (k % 50 == 0) std::printf("iteration %3d: largest pixel error %8.4f px\n", k, error_px);
    if (error_px < 1e-3) break;
    wTc = compose(wTc, exp_twist(out.twist, dt));  // the camera moves by the twist for dt
  }
  const Pose cdTc = compose(cdTo, wTc);
  std::printf(
      "converged in %d iterations (%.2f s): pixel error %.1e px, camera %.1e m from the "
      "desired pose\n",
      k, k * dt, error_px, cdTc.translation().norm());
  return (error_px < 1e-3 && cdTc.translation().norm() < 1e-4) ? 0 : 1;
}
