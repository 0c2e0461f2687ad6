// The per-iteration path of a servo loop (interaction matrix, pseudo-inverse or closed-form
// inverse, twist; the simulated loop itself) makes no heap allocation once the sizes are set,
// counted at the malloc level by the guard of limit_malloc.hpp (Eigen allocates with malloc, not
// operator new). The feature updates of every family are checked by the generic suite
// (test_feature_families.cpp).

#include <gtest/gtest.h>

#include <cctype>
#include <string>

#include "limit_malloc.hpp"
#include "visualservo/control/control_law.hpp"
#include "visualservo/control/pseudo_inverse.hpp"
#include "visualservo/features/image_point_features.hpp"
#include "visualservo/features/partitioned_ibvs_features.hpp"
#include "visualservo/features/photometric_features.hpp"
#include "visualservo/features/point_moment_features.hpp"
#include "visualservo/features/points_with_depth_features.hpp"
#include "visualservo/geometry/pose.hpp"
#include "visualservo/geometry/targets.hpp"
#include "visualservo/servo/servo.hpp"
#include "visualservo/simulation/photometric_simulation.hpp"
#include "visualservo/simulation/servo_simulation.hpp"

namespace vs = visualservo;
using vs::testing::allocations_of;

class AllocationFreeIteration : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!vs::testing::malloc_counting_supported()) GTEST_SKIP() << "no malloc counting here";
  }
};

namespace {

// n points on a spiral of radii 10 cm (x) and `ry` (y) over three depth levels, and the views of
// them from the desired pose and a current one (camera frame).
struct SpiralTask {
  vs::Points3 model, pd, pc;
  SpiralTask(int n, double ry) : model(n, 3) {
    for (int i = 0; i < n; ++i) {
      model.row(i) << 0.1 * std::cos(2.4 * i), ry * std::sin(2.4 * i), 0.02 * (i % 3);
    }
    pd = vs::transform_points(
        vs::pose(Eigen::Vector3d(0.02, -0.01, 0.5), Eigen::Vector3d(0.1, -0.05, 0.2)), model);
    pc = vs::transform_points(
        vs::pose(Eigen::Vector3d(0.05, 0.03, 0.7), Eigen::Vector3d(-0.2, 0.3, 0.6)), model);
  }
};

// The start and desired poses of the Servo and simulation checks.
const vs::Pose& start_cTo() {
  static const vs::Pose cTo =
      vs::pose(Eigen::Vector3d(0.02, -0.01, 0.55), Eigen::Vector3d(0.1, -0.15, 0.3));
  return cTo;
}
const vs::Pose& desired_cTo() {
  static const vs::Pose cdTo =
      vs::pose(Eigen::Vector3d(-0.03, 0.02, 0.45), Eigen::Vector3d(-0.05, 0.1, -0.1));
  return cdTo;
}

// What a Servo measures of `target` at start_cTo(): points, depths and pose (the pixels are the
// caller's camera's or rig's).
vs::Measurement start_measurement(const vs::Points3& target) {
  vs::Measurement m;
  m.points = vs::transform_points(start_cTo(), target);
  m.depths = m.points.col(2);
  m.cTo = start_cTo();
  return m;
}

}  // namespace

// The law on 4 and 20 points (the feature families, on their own models, are checked by the
// generic suite): the pseudo-inverse's compute and solve, and the exact SVD path of a singular L.
TEST_F(AllocationFreeIteration, TheLawAndThePseudoInverse) {
  const vs::Camera camera(800.0, 800.0, 320.0, 240.0, 0.0, 640, 480);
  for (int n_points : {4, 20}) {
    const SpiralTask task(n_points, 0.1);
    const vs::Points3 &pd = task.pd, &pc = task.pc;
    const vs::Points2 pix = camera.project(pc);
    const Eigen::VectorXd z = pc.col(2);
    vs::ControlLaw law(vs::AdaptiveGain(0.5));
    law.set_saturation(0.1, 0.2);
    law.set_eTc(vs::pose(Eigen::Vector3d(0.0, 0.0, 0.1), Eigen::Vector3d(0.0, 0.0, 0.3)));

    vs::ImagePointFeatures image(camera, vs::InteractionChoice::kMean);
    image.set_desired_from_points(pd);
    EXPECT_EQ(allocations_of([&](int) {
                image.update(pix, z);
                law.compute(image.interaction_matrix(), image.error());
              }),
              0)
        << n_points;

    // The partitioned law's fast path, alternating with compute on L.
    vs::PartitionedIbvsFeatures partitioned(camera);
    partitioned.set_desired_from_points(pd);
    EXPECT_EQ(allocations_of([&](int) {
                partitioned.update(pix, z);
                law.compute_partitioned(partitioned.control_matrix(), partitioned.control_error());
                law.compute(partitioned.interaction_matrix(), partitioned.error());
              }),
              0)
        << n_points;

    vs::PointsWithDepthFeatures depth(camera);
    depth.set_desired_from_points(pd);
    depth.update(pix, z);
    {
      vs::PseudoInverse pinv;
      vs::Vector6d x;
      const vs::InteractionMatrix Lc = depth.interaction_matrix();
      EXPECT_EQ(allocations_of([&](int) { pinv.compute(Lc, true); }), 0) << "compute";
      EXPECT_EQ(allocations_of([&](int) { pinv.solve(depth.error(), x); }), 0) << "solve";
    }
    // The exact SVD path (singular L) too.
    vs::InteractionMatrix singular = depth.interaction_matrix();
    singular.col(5) = singular.col(0);
    EXPECT_EQ(allocations_of([&](int) {
                EXPECT_EQ(law.compute(singular, depth.error()).status,
                          vs::ControlStatus::kSingular);
              }),
              0)
        << n_points;
  }
}

// The simulated loop itself (sensing with noise, 3D data from the truth or from POSIT,
// features, law, exact integration, history into reserved storage) of a monocular scheme and a
// free-flying camera. The paper's schemes also with 0.5 px quantization and with lens distortion
// (undistortion of the measured pixels by the controller's camera), a depth error (depth_scale)
// and a controller target model that differs from the true target.
class SchemeStep : public AllocationFreeIteration,
                   public ::testing::WithParamInterface<vs::Scheme> {};

TEST_P(SchemeStep, AllocatesNothing) {
  const vs::Scheme scheme = GetParam();
  const bool paper = scheme != vs::Scheme::kPolar && scheme != vs::Scheme::kPartitioned &&
                     scheme != vs::Scheme::kMoments && scheme != vs::Scheme::kLines &&
                     scheme != vs::Scheme::kEllipses;
  // Polar points, partitioned IBVS and moments on a planar-ish 4-point target without symmetry.
  vs::Points3 target = vs::tetrahedron(0.1);
  if (scheme == vs::Scheme::kPolar || scheme == vs::Scheme::kPartitioned ||
      scheme == vs::Scheme::kMoments) {
    target.resize(4, 3);
    target << -0.05, -0.03, 0.01, 0.07, -0.03, -0.01, 0.04, 0.04, 0.0, -0.02, 0.05, 0.0;
  }
  Eigen::VectorXd lens(5);
  lens << -0.3, 0.1, 1e-3, -1e-3, -0.02;
  for (int variant = 0; variant < (paper ? 4 : 2); ++variant) {
    const vs::ThreeDSource source =
        variant % 2 ? vs::ThreeDSource::kEstimated : vs::ThreeDSource::kTrue;
    const Eigen::VectorXd distortion = variant >= 2 ? lens : Eigen::VectorXd();
    vs::SimulationSetup setup;
    setup.target = target;
    // The moments on the square: the invariants for symmetric objects (alpha from c_40).
    if (scheme == vs::Scheme::kMoments && source == vs::ThreeDSource::kTrue) {
      setup.target = vs::square(0.1);
    }
    setup.cTo = start_cTo();
    setup.cdTo = desired_cTo();
    setup.camera = vs::Camera(500, 500, 320, 240, 0, 640, 480, distortion);
    vs::SimulationOptions options;
    options.servo.scheme = scheme;
    options.servo.three_d = source;
    options.sensor.noise = vs::NoiseKind::kGaussian;
    options.sensor.noise_u = options.sensor.noise_v = 0.2;
    if (paper) options.sensor.quantization = 0.5;
    options.max_time = 100.0;
    if (variant >= 2) {
      options.sensor.depth_scale = 1.2;
      setup.controller_target = vs::Points3(1.05 * setup.target);
    }
    vs::ServoSimulation simulation(setup, options);
    const long n = allocations_of([&](int) { simulation.step(); });
    EXPECT_EQ(simulation.status(), vs::SimulationStatus::kRunning) << vs::scheme_name(scheme);
    EXPECT_EQ(n, 0) << vs::scheme_name(scheme) << " " << vs::three_d_source_name(source)
                    << (variant >= 2 ? " distorted, depth and model errors" : "");
  }
}

INSTANTIATE_TEST_SUITE_P(
    MonocularSchemes, SchemeStep,
    ::testing::Values(vs::Scheme::kIbvs, vs::Scheme::kIbvsDepth, vs::Scheme::kPoints3d,
                      vs::Scheme::kPoseFp, vs::Scheme::kPbvs, vs::Scheme::kPbvsObject,
                      vs::Scheme::kTwoAndHalfD, vs::Scheme::kPolar, vs::Scheme::kPartitioned,
                      vs::Scheme::kMoments, vs::Scheme::kLines, vs::Scheme::kEllipses),
    [](const ::testing::TestParamInfo<vs::Scheme>& info) {
      std::string name = vs::scheme_name(info.param);  // "2.5d": letters, digits and _ only
      for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
      return name;
    });

// Servo::update of every scheme (3D data given, and POSIT from the pixels), the schemes
// decomposed into stacks of members too.
TEST_F(AllocationFreeIteration, ServoUpdate) {
  const vs::Camera camera(500, 500, 320, 240, 0, 640, 480);
  const vs::StereoRig rig(vs::Camera(300, 450, 100, 100, 0, 200, 200), 0.118);
  const vs::Points3 target = vs::tetrahedron(0.1);
  const vs::Pose& cdTo = desired_cTo();
  vs::Measurement m = start_measurement(target);
  for (vs::Scheme scheme :
       {vs::Scheme::kIbvs, vs::Scheme::kIbvsDepth, vs::Scheme::kPoints3d, vs::Scheme::kPoseFp,
        vs::Scheme::kPbvs, vs::Scheme::kPbvsObject, vs::Scheme::kTwoAndHalfD,
        vs::Scheme::kStereoIbvs, vs::Scheme::kStereoDisparity}) {
    for (vs::ThreeDSource source : {vs::ThreeDSource::kTrue, vs::ThreeDSource::kEstimated}) {
      const bool stereo = vs::is_stereo(scheme);
      if (stereo && source == vs::ThreeDSource::kEstimated) continue;  // rigid fit allocates
      vs::ServoModel model;
      if (stereo) {
        model.rig = rig;
        rig.try_project(m.points, m.pixels, m.right);
      } else {
        model.camera = camera;
        camera.try_project(m.points, m.pixels);
      }
      model.target = target;
      vs::ServoOptions options;
      options.scheme = scheme;
      options.three_d = source;
      options.max_linear_speed = 0.05;
      options.interaction = vs::InteractionChoice::kMean;
      vs::Servo servo(model, options);
      // The decomposed schemes run a stack of several members (make_scheme_stack).
      const bool one_family = scheme == vs::Scheme::kIbvs || scheme == vs::Scheme::kPoints3d ||
                              scheme == vs::Scheme::kPoseFp;
      EXPECT_EQ(servo.feature_stack().size() == 1, one_family) << vs::scheme_name(scheme);
      servo.set_desired_pose(cdTo);
      const long n = allocations_of(
          [&](int i) { EXPECT_EQ(servo.update(m, 0.04 * i).status, vs::ServoStatus::kOk); });
      EXPECT_EQ(n, 0) << vs::scheme_name(scheme) << " " << vs::three_d_source_name(source);
    }
  }
}

// Servo::update of a stack of built-in members (image points with a selection, a line, the
// centroid's depth, points with depth), Cartesian, with a DoF mask, and in joint space: no
// allocation, as a named scheme.
TEST_F(AllocationFreeIteration, ServoUpdateFeatureStack) {
  const vs::Camera camera(500, 500, 320, 240, 0, 640, 480);
  const vs::Points3 target = vs::tetrahedron(0.1);
  vs::Measurement m = start_measurement(target);
  camera.try_project(m.points, m.pixels);
  const Eigen::MatrixXd eJe = Eigen::MatrixXd::Identity(6, 6);
  const Eigen::VectorXd q;
  for (int variant = 0; variant < 3; ++variant) {
    vs::ServoModel model;
    model.camera = camera;
    model.target = target;
    vs::ServoOptions options;
    options.max_linear_speed = 0.05;
    vs::FeatureStack stack;
    stack.add(vs::image_point_task_feature(camera, vs::InteractionChoice::kMean), {0, 1, 2, 3, 6});
    stack.add(vs::target_line_task_feature(camera, 0, 1, vs::InteractionChoice::kCurrent, false));
    stack.add(vs::centroid_depth_task_feature(camera, false));
    stack.add(vs::points_with_depth_task_feature(camera));
    vs::Servo servo(model, options, std::move(stack));
    if (variant == 1) servo.set_controlled_dof({true, true, true, false, true, true});
    servo.set_desired_pose(desired_cTo());
    const long n = allocations_of([&](int i) {
      if (variant == 2) servo.set_joint_state(eJe, q);
      EXPECT_EQ(servo.update(m, 0.04 * i).status, vs::ServoStatus::kOk);
    });
    EXPECT_EQ(n, 0) << "variant " << variant;
  }
}

// Servo::update in joint space (7 joints, joint-limit avoidance, norm projector), eye-to-hand and
// with the smooth start.
TEST_F(AllocationFreeIteration, ServoUpdateJointSpaceEyeToHandSmoothStart) {
  const vs::Camera camera(500, 500, 320, 240, 0, 640, 480);
  const vs::Points3 target = vs::tetrahedron(0.1);
  const vs::Pose &cdTo = desired_cTo(), &cTo = start_cTo();
  vs::Measurement m = start_measurement(target);
  camera.try_project(m.points, m.pixels);
  Eigen::MatrixXd eJe = Eigen::MatrixXd::Identity(6, 7);
  eJe(0, 6) = 1.0;
  Eigen::VectorXd q = Eigen::VectorXd::Constant(7, 0.95);
  for (vs::Scheme scheme : {vs::Scheme::kIbvs, vs::Scheme::kPbvs}) {
    for (vs::Projector projector : {vs::Projector::kClassical, vs::Projector::kNorm}) {
      vs::ServoModel model;
      model.camera = camera;
      model.target = target;
      model.joint_lower = Eigen::VectorXd::Constant(7, -1.0);
      model.joint_upper = Eigen::VectorXd::Constant(7, 1.0);
      model.configuration = vs::Configuration::kEyeToHand;
      model.bTc = vs::pose(Eigen::Vector3d(0.1, 0.0, 1.0), Eigen::Vector3d(M_PI, 0.0, 0.0));
      vs::ServoOptions options;
      options.scheme = scheme;
      options.projector = projector;
      options.smooth_start = 1.5;
      options.joint_limit_avoidance.enabled = true;
      vs::Servo servo(model, options);
      servo.set_desired_pose(cdTo);
      const vs::Pose bTe = model.bTc * cTo;
      const long n = allocations_of([&](int i) {
        servo.set_end_effector_pose(bTe);
        servo.set_joint_state(eJe, q);
        EXPECT_EQ(servo.update(m, 0.04 * i).status, vs::ServoStatus::kOk);
      });
      EXPECT_EQ(n, 0) << vs::scheme_name(scheme) << " " << vs::projector_name(projector);
    }
  }
}

// The moments per orientation and invariants (the generic suite checks the default ones):
// update, the law, the update from the target plane and from the points.
TEST_F(AllocationFreeIteration, MomentUpdateWithPlane) {
  const vs::Camera camera(800.0, 800.0, 320.0, 240.0, 0.0, 640, 480);
  for (int n_points : {4, 20}) {
    const SpiralTask task(n_points, 0.07);
    const vs::Points2 pix = camera.project(task.pc);
    const Eigen::VectorXd z = task.pc.col(2);
    vs::ControlLaw law(vs::AdaptiveGain(0.5));
    // Every orientation with both invariants (the symmetric objects' S, the full-turn alpha).
    for (auto orientation :
         {vs::MomentOrientation::kSecondOrder, vs::MomentOrientation::kThirdOrder,
          vs::MomentOrientation::kFourthOrder}) {
      for (auto invariants :
           {vs::MomentInvariants::kAsymmetric, vs::MomentInvariants::kSymmetric}) {
        vs::PointMomentFeatures moments(camera, orientation, invariants);
        moments.set_desired_from_points(task.pd);
        const Eigen::Vector3d plane(0.1, -0.2, 1.0 / 0.7);
        EXPECT_EQ(allocations_of([&](int) {
                    moments.update(pix, z);
                    law.compute(moments.interaction_matrix(), moments.error());
                    moments.update_with_plane(pix, plane);
                  }),
                  0)
            << n_points;
        EXPECT_EQ(allocations_of([&](int) { moments.update_from_points(task.pc); }), 0);
      }
    }
  }
}

// Photometric features (L and H = L^t L per interaction choice; not in the generic suite: their
// measurement is an image) and the photometric servo's step.
TEST_F(AllocationFreeIteration, Photometric) {
  const vs::Camera camera(100.0, 100.0, 39.5, 29.5, 0.0, 80, 60);
  vs::GrayImage texture(64, 64);
  for (int i = 0; i < 64; ++i)
    for (int j = 0; j < 64; ++j) texture(i, j) = std::sin(0.3 * i) * std::cos(0.2 * j);
  const vs::TexturedPlane plane(texture, 1.0, 1.0);
  const vs::Pose pd = vs::pose(Eigen::Vector3d(0.0, 0.0, 0.5), Eigen::Vector3d(0.0, 0.0, 0.1));
  const vs::Pose pc = vs::pose(Eigen::Vector3d(0.01, 0.0, 0.52), Eigen::Vector3d(0.0, 0.02, 0.1));
  vs::GrayImage image;
  plane.render_into(camera, pc, image);
  for (auto choice : {vs::InteractionChoice::kDesired, vs::InteractionChoice::kCurrent,
                      vs::InteractionChoice::kMean}) {
    vs::PhotometricFeatures f(camera, 2, choice);
    f.set_desired(plane.render(camera, pd), vs::TexturedPlane::inverse_depth_plane(pd));
    EXPECT_EQ(allocations_of([&](int) {
                plane.render_into(camera, pc, image);
                f.update(image, vs::TexturedPlane::inverse_depth_plane(pc));
              }),
              0)
        << static_cast<int>(choice);
  }
  vs::PhotometricOptions o;
  o.record_history = false;
  o.max_iterations = 1000;
  o.tolerance_translation = 1e-12;
  o.tolerance_rotation = 1e-12;
  vs::PhotometricServo servo(camera, plane, pc, pd, o);
  EXPECT_EQ(allocations_of([&](int) { servo.step(); }), 0);
}
