#include "control_iteration.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <string>

#include "visualservo/control/control_law.hpp"
#include "visualservo/core/checks.hpp"
#include "visualservo/core/random.hpp"
#include "visualservo/features/ellipse_features.hpp"
#include "visualservo/features/image_point_features.hpp"
#include "visualservo/features/line_features.hpp"
#include "visualservo/features/partitioned_ibvs_features.hpp"
#include "visualservo/features/pbvs_camera_pose_features.hpp"
#include "visualservo/features/pbvs_object_pose_features.hpp"
#include "visualservo/features/point_moment_features.hpp"
#include "visualservo/features/points_3d_features.hpp"
#include "visualservo/features/points_with_depth_features.hpp"
#include "visualservo/features/polar_point_features.hpp"
#include "visualservo/features/pose_fp_features.hpp"
#include "visualservo/features/stereo_disparity_features.hpp"
#include "visualservo/features/stereo_image_point_features.hpp"
#include "visualservo/features/two_and_half_d_features.hpp"
#include "visualservo/geometry/circles.hpp"
#include "visualservo/geometry/lines.hpp"
#include "visualservo/geometry/pose.hpp"
#include "visualservo/geometry/targets.hpp"
#include "visualservo/servo/servo.hpp"

namespace visualservo::benchmarks {
ControlTask control_task(int n_points) {
  ControlTask task;
  Random random(12345);
  task.model.resize(n_points, 3);
  for (int i = 0; i < n_points; ++i) {
    task.model.row(i) << random.uniform_symmetric(0.1), random.uniform_symmetric(0.1),
        random.uniform_symmetric(0.05);
  }
  task.dTo = pose(Eigen::Vector3d(0.02, -0.01, 0.5), Eigen::Vector3d(0.1, -0.05, 0.2));
  task.cTo_a = pose(Eigen::Vector3d(0.05, 0.03, 0.7), Eigen::Vector3d(-0.2, 0.3, 0.6));
  task.cTo_b = pose(Eigen::Vector3d(0.051, 0.029, 0.701), Eigen::Vector3d(-0.2, 0.31, 0.6));
  return task;
}

double time_loop_us(int repeats, const std::function<double(int)>& step) {
  double sink = 0.0;
  for (int i = 0; i < 10; ++i) sink += step(i);
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < repeats; ++i) sink += step(i);
  const auto stop = std::chrono::steady_clock::now();
  if (sink == 1.2345e300) return 0.0;  // keeps the loop observable
  return std::chrono::duration<double, std::micro>(stop - start).count() / repeats;
}

double photometric_servo_us(int repeats);

double control_iteration_us(Scheme scheme, int n_points, int repeats,
                            InteractionChoice interaction) {
  if (n_points < 3) fail_argument("n_points", "must be >= 3");
  if (repeats < 1) fail_argument("repeats", "must be >= 1");
  // The photometric scheme measures an image, not points: its Servo on 160 x 120 images.
  if (scheme == Scheme::kPhotometric) return photometric_servo_us(std::max(1, repeats / 50));
  const Camera camera(800.0, 800.0, 320.0, 240.0, 0.0, 640, 480);
  const StereoRig rig(camera, 0.12);
  const ControlTask task = control_task(n_points);
  const Points3& model = task.model;
  const Pose &dTo = task.dTo, &cTo_a = task.cTo_a, &cTo_b = task.cTo_b;
  const Points3 pd = transform_points(dTo, model);
  const Points3 pa = transform_points(cTo_a, model), pb = transform_points(cTo_b, model);
  const Points2 pix_a = camera.project(pa), pix_b = camera.project(pb);
  const Eigen::VectorXd z_a = pa.col(2), z_b = pb.col(2);
  const auto lr_a = rig.project(pa), lr_b = rig.project(pb);
  ControlLaw law(AdaptiveGain(0.5));
  law.set_eTc(pose(Eigen::Vector3d(0.0, 0.0, 0.1), Eigen::Vector3d(0.0, 0.0, 0.3)));

  switch (scheme) {
    case Scheme::kIbvs: {
      ImagePointFeatures f(camera, interaction);
      f.set_desired_from_points(pd);
      return time_loop_us(repeats, [&](int i) {
        f.update(i % 2 ? pix_a : pix_b, i % 2 ? z_a : z_b);
        return law.compute(f.interaction_matrix(), f.error()).twist_e(0);
      });
    }
    case Scheme::kIbvsDepth: {
      PointsWithDepthFeatures f(camera);
      f.set_desired_from_points(pd);
      return time_loop_us(repeats, [&](int i) {
        f.update(i % 2 ? pix_a : pix_b, i % 2 ? z_a : z_b);
        return law.compute(f.interaction_matrix(), f.error()).twist_e(0);
      });
    }
    case Scheme::kPoints3d: {
      Points3DFeatures f(camera);
      f.set_desired_from_points(pd);
      return time_loop_us(repeats, [&](int i) {
        f.update(i % 2 ? pix_a : pix_b, i % 2 ? z_a : z_b);
        return law.compute(f.interaction_matrix(), f.error()).twist_e(0);
      });
    }
    case Scheme::kStereoIbvs: {
      StereoImagePointFeatures f(rig, interaction);
      f.set_desired_from_points(pd);
      return time_loop_us(repeats, [&](int i) {
        const auto& lr = i % 2 ? lr_a : lr_b;
        f.update(lr.first, lr.second);
        return law.compute(f.interaction_matrix(), f.error()).twist_e(0);
      });
    }
    case Scheme::kStereoDisparity: {
      StereoDisparityFeatures f(rig);
      f.set_desired_from_points(pd);
      return time_loop_us(repeats, [&](int i) {
        const auto& lr = i % 2 ? lr_a : lr_b;
        f.update(lr.first, lr.second);
        return law.compute(f.interaction_matrix(), f.error()).twist_e(0);
      });
    }
    case Scheme::kPoseFp: {
      PoseFpFeatures f(dTo);
      return time_loop_us(repeats, [&](int i) {
        f.update(i % 2 ? cTo_a : cTo_b);
        return law.compute_with_inverse(f.interaction_matrix_inverse(), f.error()).twist_e(0);
      });
    }
    case Scheme::kPbvs: {
      PbvsCameraPoseFeatures f(dTo);
      return time_loop_us(repeats, [&](int i) {
        f.update(i % 2 ? cTo_a : cTo_b);
        return law.compute_with_inverse(f.interaction_matrix_inverse(), f.error()).twist_e(0);
      });
    }
    case Scheme::kPbvsObject: {
      PbvsObjectPoseFeatures f(dTo);
      return time_loop_us(repeats, [&](int i) {
        f.update(i % 2 ? cTo_a : cTo_b);
        return law.compute_with_inverse(f.interaction_matrix_inverse(), f.error()).twist_e(0);
      });
    }
    case Scheme::kTwoAndHalfD: {
      TwoAndHalfDFeatures f(dTo);
      return time_loop_us(repeats, [&](int i) {
        f.update(i % 2 ? cTo_a : cTo_b);
        return law.compute_with_inverse(f.interaction_matrix_inverse(), f.error()).twist_e(0);
      });
    }
    case Scheme::kPolar: {
      PolarPointFeatures f(camera);
      f.set_desired_from_points(pd);
      return time_loop_us(repeats, [&](int i) {
        f.update(i % 2 ? pix_a : pix_b, i % 2 ? z_a : z_b);
        return law.compute(f.interaction_matrix(), f.error()).twist_e(0);
      });
    }
    case Scheme::kPartitioned: {
      PartitionedIbvsFeatures f(camera);
      f.set_desired_from_points(pd);
      return time_loop_us(repeats, [&](int i) {
        f.update(i % 2 ? pix_a : pix_b, i % 2 ? z_a : z_b);
        return law.compute_partitioned(f.control_matrix(), f.control_error()).twist_e(0);
      });
    }
    case Scheme::kMoments: {
      PointMomentFeatures f(camera);
      f.set_desired_from_points(pd);
      return time_loop_us(repeats, [&](int i) {
        f.update(i % 2 ? pix_a : pix_b, i % 2 ? z_a : z_b);
        return law.compute(f.interaction_matrix(), f.error()).twist_e(0);
      });
    }
    case Scheme::kLines: {
      Lines3 lines_o(n_points / 2, 6);
      for (Eigen::Index i = 0; i < lines_o.rows(); ++i) {
        lines_o.row(i) << model.row(2 * i), model.row(2 * i + 1);
      }
      Points2 rt_a, rt_b;
      Planes4 pl_a, pl_b;
      try_project_lines(transform_lines(cTo_a, lines_o), rt_a, pl_a);
      try_project_lines(transform_lines(cTo_b, lines_o), rt_b, pl_b);
      LineFeatures f(interaction);
      f.set_desired_from_lines(transform_lines(dTo, lines_o));
      return time_loop_us(repeats, [&](int i) {
        f.update(i % 2 ? rt_a : rt_b, i % 2 ? pl_a : pl_b);
        return law.compute(f.interaction_matrix(), f.error()).twist_e(0);
      });
    }
    case Scheme::kPhotometric:
      break;  // timed above
    case Scheme::kEllipses: {
      Circles3 circles_o(std::max(1, n_points / 4), 7);
      for (Eigen::Index i = 0; i < circles_o.rows(); ++i) {
        circles_o.row(i) << model(4 * i, 0), model(4 * i, 1), 0.0, 0.0, 0.0, 1.0, 0.05;
      }
      Ellipses e_a, e_b;
      InverseDepthPlanes p_a, p_b;
      try_project_circles(transform_circles(cTo_a, circles_o), e_a, p_a);
      try_project_circles(transform_circles(cTo_b, circles_o), e_b, p_b);
      EllipseFeatures f(interaction);
      f.set_desired_from_circles(transform_circles(dTo, circles_o));
      return time_loop_us(repeats, [&](int i) {
        f.update(i % 2 ? e_a : e_b, i % 2 ? p_a : p_b);
        return law.compute(f.interaction_matrix(), f.error()).twist_e(0);
      });
    }
  }
  fail_argument("scheme", "unknown scheme");
}

double photometric_servo_us(int repeats) {
  const Camera camera(200.0, 200.0, 79.5, 59.5, 0.0, 160, 120);
  GrayImage texture(300, 400);
  for (int i = 0; i < 300; ++i) {
    for (int j = 0; j < 400; ++j) {
      texture(i, j) = 0.5 + 0.2 * std::sin(0.11 * j + 0.3) * std::cos(0.07 * i) +
                      0.1 * std::sin(0.23 * (j + 0.6 * i));
    }
  }
  ServoModel model;
  model.camera = camera;
  model.plane = TexturedPlane(texture, 0.8, 0.6, 0.5);
  ServoOptions options;
  options.scheme = Scheme::kPhotometric;
  options.interaction = InteractionChoice::kDesired;
  Servo servo(model, options);
  servo.set_desired_pose(pose(Eigen::Vector3d(0.0, 0.0, 0.5), Eigen::Vector3d(0.05, -0.04, 0.1)));
  Measurement a, b;
  a.cTo = pose(Eigen::Vector3d(0.01, -0.01, 0.52), Eigen::Vector3d(0.06, -0.03, 0.12));
  b.cTo = pose(Eigen::Vector3d(0.011, -0.01, 0.52), Eigen::Vector3d(0.06, -0.03, 0.13));
  a.image = model.plane->render(camera, a.cTo);
  b.image = model.plane->render(camera, b.cTo);
  return time_loop_us(repeats, [&](int i) { return servo.update(i % 2 ? a : b).twist(0); });
}

}  // namespace visualservo::benchmarks
