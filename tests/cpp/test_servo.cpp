// Servo: the public servo task. The same code path as simulate (a hand-written loop on Servo
// reproduces simulate bit for bit for every scheme), the law against an independent
// pseudo-inverse, teaching by showing, estimated 3D data, statuses and bad input.

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <stdexcept>

#include "visualservo/geometry/exp_twist.hpp"
#include "visualservo/geometry/pose.hpp"
#include "visualservo/geometry/targets.hpp"
#include "visualservo/robots/cartesian_gantry.hpp"
#include "visualservo/servo/servo.hpp"
#include "visualservo/simulation/servo_simulation.hpp"

namespace vs = visualservo;

namespace {

const vs::Camera kCamera(500, 500, 320, 240, 0, 640, 480);
const vs::StereoRig kRig(vs::Camera(300, 450, 100, 100, 0, 200, 200), 0.118);

vs::Pose start_pose(bool stereo) {
  return stereo ? vs::pose(Eigen::Vector3d(0.0, 0.0, 0.6), Eigen::Vector3d::Zero())
                : vs::pose(Eigen::Vector3d(0.02, -0.01, 0.55), Eigen::Vector3d(0.1, -0.15, 0.3));
}
vs::Pose goal_pose(bool stereo) {
  return stereo ? vs::pose(Eigen::Vector3d(0.01, -0.01, 0.5), Eigen::Vector3d(0.15, -0.1, 0.3))
                : vs::pose(Eigen::Vector3d(-0.03, 0.02, 0.45), Eigen::Vector3d(-0.05, 0.1, -0.1));
}
vs::Points3 target_of(bool stereo) {
  return stereo ? vs::square(0.11, true) : vs::tetrahedron(0.1);
}

// What a perfect sensor measures at cTo: pixels, right pixels, depths, points, pose.
vs::Measurement measure(const vs::Pose& cTo, const vs::Points3& target, bool stereo) {
  vs::Measurement m;
  m.points = vs::transform_points(cTo, target);
  m.depths = m.points.col(2);
  m.cTo = cTo;
  if (stereo) {
    kRig.try_project(m.points, m.pixels, m.right);
  } else {
    kCamera.try_project(m.points, m.pixels);
  }
  return m;
}

const vs::Scheme kSchemes[] = {vs::Scheme::kIbvs,       vs::Scheme::kIbvsDepth,
                               vs::Scheme::kPoints3d,   vs::Scheme::kPoseFp,
                               vs::Scheme::kPbvs,       vs::Scheme::kPbvsObject,
                               vs::Scheme::kStereoIbvs, vs::Scheme::kStereoDisparity,
                               vs::Scheme::kTwoAndHalfD};

}  // namespace

// The loop of a real robot, written by hand on Servo with a free-flying camera, makes exactly
// the run of simulate (same twists, same poses, bit for bit), for every scheme.
TEST(Servo, AHandWrittenLoopReproducesSimulateBitForBit) {
  for (vs::Scheme scheme : kSchemes) {
    const bool stereo = vs::is_stereo(scheme);
    const vs::Points3 target = target_of(stereo);
    const double dt = stereo ? 1.0 / 30.0 : 0.04;
    const int steps = 60;
    vs::ServoModel model;
    if (stereo) {
      model.rig = kRig;
    } else {
      model.camera = kCamera;
    }
    model.target = target;
    vs::ServoOptions options;
    options.scheme = scheme;
    vs::Servo servo(model, options);
    servo.set_desired_pose(goal_pose(stereo));

    vs::SimulationSetup setup;
    setup.target = target;
    setup.cTo = start_pose(stereo);
    setup.cdTo = goal_pose(stereo);
    if (stereo) {
      setup.rig = kRig;
    } else {
      setup.camera = kCamera;
    }
    vs::SimulationOptions sim;
    sim.servo.scheme = scheme;
    sim.dt = dt;
    sim.max_time = steps * dt;
    sim.tolerance_translation = sim.tolerance_rotation = 1e-300;
    const vs::SimulationResult r = vs::simulate(setup, sim);
    ASSERT_EQ(r.status, vs::SimulationStatus::kMaxTime) << vs::scheme_name(scheme);
    ASSERT_EQ(r.iterations, steps);

    vs::Pose wTc = vs::inverse(start_pose(stereo));  // world = object frame
    for (int k = 0; k < steps; ++k) {
      const vs::Pose cTo = k == 0 ? start_pose(stereo) : vs::inverse(wTc);
      const vs::ServoOutput& out = servo.update(measure(cTo, target, stereo), k * dt);
      ASSERT_EQ(out.status, vs::ServoStatus::kOk);
      for (int i = 0; i < 6; ++i) {
        ASSERT_EQ(out.twist(i), r.velocity[6 * k + i]) << vs::scheme_name(scheme) << " " << k;
      }
      for (Eigen::Index i = 0; i < out.error.size(); ++i) {
        ASSERT_EQ(out.error(i), r.error[out.error.size() * k + i]);
      }
      wTc = wTc * vs::exp_twist(out.twist, dt);
    }
  }
}

// v = -lambda L^+ e against a pseudo-inverse from Eigen's SVD, and the output's L and e
// against the feature family's own.
TEST(Servo, TwistIsMinusLambdaPseudoInverseTimesErrorEq44) {
  vs::ServoModel model;
  model.camera = kCamera;
  model.target = vs::tetrahedron(0.1);
  model.eTc = vs::pose(Eigen::Vector3d(0.0, 0.05, 0.1), Eigen::Vector3d(0.0, 0.0, 0.4));
  vs::ServoOptions options;
  options.gain = vs::AdaptiveGain(0.7);
  vs::Servo servo(model, options);
  servo.set_desired_pose(goal_pose(false));
  const vs::ServoOutput& out = servo.update(measure(start_pose(false), model.target, false));
  const Eigen::MatrixXd L = out.interaction_matrix;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(L, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd expected = -0.7 * svd.solve(out.error);
  EXPECT_LT((out.twist - expected).norm(), 1e-10 * expected.norm());
  EXPECT_NEAR(out.error_norm, out.error.norm(), 1e-15);
  EXPECT_EQ(out.gain, 0.7);
  // twist_e is the same rigid motion seen from the end effector: eVc v.
  const vs::Pose& eTc = model.eTc;
  Eigen::Matrix<double, 6, 6> V = Eigen::Matrix<double, 6, 6>::Zero();
  const Eigen::Matrix3d R = eTc.linear();
  const Eigen::Vector3d t = eTc.translation();
  Eigen::Matrix3d tx;
  tx << 0, -t.z(), t.y(), t.z(), 0, -t.x(), -t.y(), t.x(), 0;
  V.topLeftCorner<3, 3>() = R;
  V.topRightCorner<3, 3>() = tx * R;
  V.bottomRightCorner<3, 3>() = R;
  EXPECT_LT((out.twist_e - V * out.twist).norm(), 1e-14);
  // The desired state from the pose equals the one taught by showing the goal.
  vs::Servo shown(model, options);
  shown.set_desired_measurement(measure(goal_pose(false), model.target, false));
  EXPECT_EQ(shown.desired(), servo.desired());
  EXPECT_EQ(shown.update(measure(start_pose(false), model.target, false)).twist, out.twist);
}

// three_d = estimated: from exact pixels alone, POSIT (monocular) or the rig (stereo) give the
// twist of the true 3D data to the estimators' accuracy.
TEST(Servo, EstimatedThreeDFromPixelsAloneMatchesTheTrueData) {
  for (vs::Scheme scheme :
       {vs::Scheme::kIbvsDepth, vs::Scheme::kPoints3d, vs::Scheme::kPoseFp, vs::Scheme::kPbvs}) {
    for (bool stereo : {false, true}) {
      vs::ServoModel model;
      if (stereo) {
        model.rig = kRig;
      } else {
        model.camera = kCamera;
      }
      if (stereo && (scheme == vs::Scheme::kIbvsDepth)) continue;
      model.target = target_of(stereo);
      vs::ServoOptions options;
      options.scheme = scheme;
      vs::Servo truth(model, options);
      options.three_d = vs::ThreeDSource::kEstimated;
      vs::Servo estimated(model, options);
      truth.set_desired_pose(goal_pose(stereo));
      vs::Measurement goal = measure(goal_pose(stereo), model.target, stereo);
      goal.points.resize(0, 3);
      goal.depths.resize(0);
      goal.cTo = vs::Pose::Identity();  // only pixels: the estimator must fill the 3D part
      estimated.set_desired_measurement(goal);
      vs::Measurement now = measure(start_pose(stereo), model.target, stereo);
      const vs::Twist expected = truth.update(now).twist;
      now.points.resize(0, 3);
      now.depths.resize(0);
      now.cTo = vs::Pose::Identity();
      const vs::ServoOutput& out = estimated.update(now);
      ASSERT_EQ(out.status, vs::ServoStatus::kOk) << vs::scheme_name(scheme);
      EXPECT_LT((out.twist - expected).norm(), 1e-6 * expected.norm())
          << vs::scheme_name(scheme) << (stereo ? " stereo" : "");
    }
  }
}

// A numerical failure is a status with a zero twist, and the next good update recovers.
TEST(Servo, SingularAndFailedEstimatesAreStatusesAndTheServoRecovers) {
  vs::ServoModel model;
  model.camera = kCamera;
  vs::ServoOptions options;
  options.scheme = vs::Scheme::kIbvs;
  vs::Servo servo(model, options);
  vs::Measurement goal = measure(goal_pose(false), vs::tetrahedron(0.1), false);
  servo.set_desired_measurement(goal);
  // All four points on one pixel: L has rank 2.
  vs::Measurement bad = goal;
  for (Eigen::Index i = 0; i < bad.pixels.rows(); ++i) bad.pixels.row(i) = goal.pixels.row(0);
  EXPECT_EQ(servo.update(bad).status, vs::ServoStatus::kSingular);
  EXPECT_EQ(servo.output().twist, vs::Twist::Zero());
  const vs::Measurement now = measure(start_pose(false), vs::tetrahedron(0.1), false);
  EXPECT_EQ(servo.update(now).status, vs::ServoStatus::kOk);
  EXPECT_GT(servo.output().twist.norm(), 0.0);

  model.target = vs::tetrahedron(0.1);
  options.scheme = vs::Scheme::kPbvs;
  options.three_d = vs::ThreeDSource::kEstimated;
  vs::Servo pbvs(model, options);
  pbvs.set_desired_measurement(goal);
  EXPECT_EQ(pbvs.update(bad).status, vs::ServoStatus::kEstimationFailed);
  EXPECT_EQ(pbvs.output().twist, vs::Twist::Zero());
  EXPECT_EQ(pbvs.update(now).status, vs::ServoStatus::kOk);
}

TEST(Servo, RejectsBadModelsAndMeasurements) {
  vs::ServoModel none;
  EXPECT_THROW(vs::Servo(none, vs::ServoOptions()), std::invalid_argument);
  vs::ServoModel mono;
  mono.camera = kCamera;
  vs::ServoOptions stereo;
  stereo.scheme = vs::Scheme::kStereoIbvs;
  EXPECT_THROW(vs::Servo(mono, stereo), std::invalid_argument);
  vs::ServoOptions estimated;
  estimated.three_d = vs::ThreeDSource::kEstimated;
  EXPECT_THROW(vs::Servo(mono, estimated), std::invalid_argument);  // no target model
  vs::ServoOptions bad_limit;
  bad_limit.condition_limit = 0.5;
  EXPECT_THROW(vs::Servo(mono, bad_limit), std::invalid_argument);

  vs::Servo servo(mono, vs::ServoOptions());
  const vs::Measurement now = measure(start_pose(false), vs::tetrahedron(0.1), false);
  EXPECT_THROW(servo.update(now), std::invalid_argument);  // no desired state
  EXPECT_THROW(servo.set_desired_pose(goal_pose(false)), std::invalid_argument);  // no target
  servo.set_desired_measurement(measure(goal_pose(false), vs::tetrahedron(0.1), false));
  vs::Measurement fewer = now;
  fewer.pixels.conservativeResize(3, 2);
  fewer.depths.conservativeResize(3);
  EXPECT_THROW(servo.update(fewer), std::invalid_argument);
  vs::Measurement negative = now;
  negative.depths(1) = -0.5;
  EXPECT_THROW(servo.update(negative), std::invalid_argument);
  vs::Measurement nan = now;
  nan.pixels(0, 0) = std::nan("");
  EXPECT_THROW(servo.update(nan), std::invalid_argument);
  EXPECT_EQ(servo.update(now).status, vs::ServoStatus::kOk);
}

// A run that stops at step 0 records zeros, not uninitialized features, so that two
// identical runs are identical.
TEST(Servo, ARunEndingAtStepZeroRecordsZerosAndRepeats) {
  vs::SimulationSetup setup;
  setup.target = vs::tetrahedron(0.1);
  setup.camera = kCamera;
  setup.cTo = vs::pose(Eigen::Vector3d(0.3, 0.0, 0.5), Eigen::Vector3d::Zero());  // out of view
  setup.cdTo = goal_pose(false);
  const vs::SimulationResult a = vs::simulate(setup, vs::SimulationOptions());
  const vs::SimulationResult b = vs::simulate(setup, vs::SimulationOptions());
  ASSERT_EQ(a.status, vs::SimulationStatus::kLeftFieldOfView);
  ASSERT_EQ(a.samples, 1);
  EXPECT_EQ(a.error, b.error);
  EXPECT_EQ(a.features, b.features);
  for (double v : a.error) EXPECT_EQ(v, 0.0);
  for (double v : a.features) EXPECT_EQ(v, 0.0);
}

// Mansard and Chaumette 2007: v(t) = -lambda L^+ e + exp(-mu (t - t0)) lambda L^+(t0) e(t0).
// The first twist is zero and every later one is the plain law minus the decaying first one.
TEST(Servo, SmoothStartFirstTwistIsZeroThenTheDecayingCorrection) {
  vs::ServoModel model;
  model.camera = kCamera;
  model.target = vs::tetrahedron(0.1);
  vs::ServoOptions plain_options;
  vs::ServoOptions smooth_options;
  smooth_options.smooth_start = 2.0;
  vs::Servo plain(model, plain_options), smooth(model, smooth_options);
  plain.set_desired_pose(goal_pose(false));
  smooth.set_desired_pose(goal_pose(false));
  const vs::Measurement m0 = measure(start_pose(false), model.target, false);
  const vs::Twist v0 = plain.update(m0, 1.0).twist;
  EXPECT_LT(smooth.update(m0, 1.0).twist.norm(), 1e-12);
  EXPECT_LT(smooth.output().twist_e.norm(), 1e-12);
  const vs::Pose later = vs::pose(Eigen::Vector3d(0.0, 0.0, 0.5), Eigen::Vector3d(0.05, -0.1, 0.2));
  const vs::Measurement m1 = measure(later, model.target, false);
  for (double t : {1.04, 1.5, 4.0}) {
    const vs::Twist expected = plain.update(m1, t).twist - std::exp(-2.0 * (t - 1.0)) * v0;
    EXPECT_LT((smooth.update(m1, t).twist - expected).norm(), 1e-12) << t;
  }
  EXPECT_THROW(smooth.update(m1), std::invalid_argument);  // no time
  smooth.restart();
  EXPECT_LT(smooth.update(m1, 9.0).twist.norm(), 1e-12);
}

// Eye-to-hand, free flying: the target moves by v_e = -eVc v, so the relative motion cTo is
// the eye-in-hand one (exp(-v dt) cTo) whatever eTo: the same run to rounding, every scheme.
TEST(Servo, EyeToHandFreeFlyingMakesTheEyeInHandRelativeMotion) {
  for (vs::Scheme scheme : kSchemes) {
    const bool stereo = vs::is_stereo(scheme);
    vs::SimulationSetup setup;
    setup.target = target_of(stereo);
    setup.cTo = start_pose(stereo);
    setup.cdTo = goal_pose(stereo);
    if (stereo) {
      setup.rig = kRig;
    } else {
      setup.camera = kCamera;
    }
    setup.eTo = vs::pose(Eigen::Vector3d(0.05, 0.0, 0.1), Eigen::Vector3d(0.3, 0.0, -0.2));
    vs::SimulationOptions options;
    options.servo.scheme = scheme;
    options.dt = stereo ? 1.0 / 30.0 : 0.04;
    const vs::SimulationResult in_hand = vs::simulate(setup, options);
    options.configuration = vs::Configuration::kEyeToHand;
    const vs::SimulationResult to_hand = vs::simulate(setup, options);
    EXPECT_EQ(to_hand.status, vs::SimulationStatus::kConverged) << vs::scheme_name(scheme);
    ASSERT_EQ(to_hand.samples, in_hand.samples) << vs::scheme_name(scheme);
    double worst = 0.0;
    for (std::size_t i = 0; i < in_hand.cTo.size(); ++i) {
      worst = std::max(worst, std::abs(in_hand.cTo[i] - to_hand.cTo[i]));
    }
    EXPECT_LT(worst, 1e-9) << vs::scheme_name(scheme);
    // The camera does not move; the path is the target's.
    for (int k = 0; k < to_hand.samples; ++k) {
      for (int i = 0; i < 16; ++i) EXPECT_EQ(to_hand.wTc[16 * k + i], to_hand.wTc[i]);
    }
  }
}

// Eye-to-hand on the gantry: the robot carries the target at eTo in front of a fixed camera and
// ends where the camera sees it at cdTo: wTe = wTc cdTo eTo^-1.
TEST(Servo, EyeToHandGantryConvergesToTheEndEffectorPoseOfTheGoal) {
  for (bool joint_space : {false, true}) {
    vs::SimulationSetup setup;
    setup.target = vs::tetrahedron(0.1);
    setup.camera = kCamera;
    setup.cTo = start_pose(false);
    setup.cdTo = goal_pose(false);
    setup.eTo = vs::pose(Eigen::Vector3d(0.0, 0.0, 0.15), Eigen::Vector3d(M_PI, 0.0, 0.0));
    setup.robot = std::make_shared<vs::CartesianGantry>();
    vs::SimulationOptions options;
    options.servo.scheme = vs::Scheme::kIbvs;
    options.configuration = vs::Configuration::kEyeToHand;
    options.joint_space = joint_space;
    const vs::SimulationResult r = vs::simulate(setup, options);
    ASSERT_EQ(r.status, vs::SimulationStatus::kConverged);
    Eigen::Matrix4d wTc, wTe;
    for (int i = 0; i < 16; ++i) {
      wTc(i / 4, i % 4) = r.wTc[i];
      wTe(i / 4, i % 4) = r.wTe[16 * (r.samples - 1) + i];
    }
    const Eigen::Matrix4d expected = wTc * setup.cdTo.matrix() * vs::inverse(setup.eTo).matrix();
    const Eigen::Matrix4d difference = wTe - expected;
    EXPECT_LT(difference.col(3).norm(), 2e-4);
    EXPECT_LT(difference.block(0, 0, 3, 3).norm(), 1e-3);
    // The target moved, the camera did not.
    EXPECT_GT(r.metrics.path_length, 0.05);
  }
}
