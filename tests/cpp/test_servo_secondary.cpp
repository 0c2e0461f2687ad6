// Servo in joint space: qdot = -lambda (L cVe eJe)^+ e for any number of joints, secondary
// tasks through the classical projector (zero for 6 features on 6 joints) and the norm
// projector of Marey and Chaumette 2010, joint-limit avoidance (Chaumette and Marchand 2001)
// on a 7-joint model and in simulate on the gantry.

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <random>

#include "photometric_test_support.hpp"
#include "visualservo/geometry/exp_twist.hpp"
#include "visualservo/geometry/pose.hpp"
#include "visualservo/geometry/targets.hpp"
#include "visualservo/geometry/twist_transform.hpp"
#include "visualservo/robots/cartesian_gantry.hpp"
#include "visualservo/servo/servo.hpp"
#include "visualservo/simulation/servo_simulation.hpp"

namespace vs = visualservo;

namespace {

const vs::Camera kCamera(500, 500, 320, 240, 0, 640, 480);
const vs::Points3 kTarget = vs::tetrahedron(0.1);
const vs::Pose kStart =
    vs::pose(Eigen::Vector3d(0.02, -0.01, 0.55), Eigen::Vector3d(0.1, -0.15, 0.3));
const vs::Pose kGoal =
    vs::pose(Eigen::Vector3d(-0.03, 0.02, 0.45), Eigen::Vector3d(-0.05, 0.1, -0.1));

vs::Measurement measure(const vs::Pose& cTo) {
  vs::Measurement m;
  m.points = vs::transform_points(cTo, kTarget);
  m.depths = m.points.col(2);
  m.cTo = cTo;
  kCamera.try_project(m.points, m.pixels);
  return m;
}

Eigen::MatrixXd random_jacobian(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd J(6, n);
  for (int c = 0; c < n; ++c)
    for (int r = 0; r < 6; ++r) J(r, c) = u(rng);
  return J;
}

vs::Servo make_servo(vs::ServoOptions options = vs::ServoOptions(),
                     const vs::Pose& eTc = vs::Pose::Identity()) {
  vs::ServoModel model;
  model.camera = kCamera;
  model.target = kTarget;
  model.eTc = eTc;
  vs::Servo servo(model, options);
  servo.set_desired_pose(kGoal);
  return servo;
}

}  // namespace

// qdot = -lambda (L cVe eJe)^+ e against Eigen's SVD, for 6 and 7 joints, and the twists are
// those the joint velocities produce.
TEST(ServoJointSpace, JointVelocitiesArePseudoInverseOfTaskJacobianTimesError) {
  const vs::Pose eTc = vs::pose(Eigen::Vector3d(0.01, 0.0, 0.08), Eigen::Vector3d(0.0, 0.2, 0.1));
  for (int n : {6, 7, 9}) {
    vs::Servo servo = make_servo(vs::ServoOptions(), eTc);
    const Eigen::MatrixXd eJe = random_jacobian(n, 7u + n);
    servo.set_joint_state(eJe, Eigen::VectorXd());
    const vs::ServoOutput& out = servo.update(measure(kStart));
    ASSERT_EQ(out.status, vs::ServoStatus::kOk);
    const Eigen::MatrixXd cVe = vs::twist_transform(vs::inverse(eTc));
    const Eigen::MatrixXd J = out.interaction_matrix * cVe * eJe;
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
    svd.setThreshold(1e-10);  // rank 6 whatever n
    const Eigen::VectorXd expected = -0.5 * svd.solve(out.error);
    ASSERT_EQ(out.qdot.size(), n);
    EXPECT_LT((out.qdot - expected).norm(), 1e-9 * expected.norm()) << n;
    EXPECT_LT((out.twist_e - eJe * out.qdot).norm(), 1e-12);
    EXPECT_LT((out.twist - cVe * eJe * out.qdot).norm(), 1e-12);
    EXPECT_EQ(out.rank, 6);
  }
  // 6 joints with eJe = eVc: the joint law is the Cartesian law.
  vs::Servo cartesian = make_servo(vs::ServoOptions(), eTc);
  const vs::Twist v = cartesian.update(measure(kStart)).twist;
  vs::Servo joints = make_servo(vs::ServoOptions(), eTc);
  joints.set_joint_state(vs::twist_transform(eTc), Eigen::VectorXd());
  EXPECT_LT((joints.update(measure(kStart)).twist - v).norm(), 1e-12 * v.norm());
}

// The laws on their own A and b (partitioned IBVS, photometric servoing) keep them in joint
// space: with 6 or 7 independent joints the camera twist cVe eJe qdot is the Cartesian law's
// -lambda A^+ b, the adaptive gain evaluated at ||b|| in both (before, the joint law took the
// stacked L and e: plain IBVS on the points, theta_z and ln sigma).
TEST(ServoJointSpace, PartitionedAndPhotometricLawsKeepTheirTwist) {
  const vs::Pose eTc = vs::pose(Eigen::Vector3d(0.01, 0.0, 0.08), Eigen::Vector3d(0.0, 0.2, 0.1));
  vs::ServoOptions options;
  options.gain = vs::AdaptiveGain(4.0, 0.4, 30.0);
  options.scheme = vs::Scheme::kPartitioned;
  for (int n : {6, 7}) {
    vs::Servo cartesian = make_servo(options, eTc), joints = make_servo(options, eTc);
    const vs::ServoOutput expected = cartesian.update(measure(kStart));
    joints.set_joint_state(random_jacobian(n, 11u + n), Eigen::VectorXd());
    const vs::ServoOutput& out = joints.update(measure(kStart));
    ASSERT_EQ(out.status, vs::ServoStatus::kOk);
    EXPECT_LT((out.twist - expected.twist).norm(), 1e-10 * expected.twist.norm()) << n;
    EXPECT_EQ(out.gain, expected.gain) << n;
    EXPECT_EQ(out.error_norm, expected.error_norm) << n;
  }
  // Photometric servoing on a textured plane, 2 cm and 2 degrees from the desired view.
  vs::ServoModel model;
  model.camera = vs::testing::photometric_camera();
  model.plane = vs::testing::smooth_plane();
  model.eTc = eTc;
  options.scheme = vs::Scheme::kPhotometric;
  const vs::Pose cdTo = vs::pose(Eigen::Vector3d(0.0, 0.0, 0.5), Eigen::Vector3d(0.05, -0.04, 0.1));
  vs::Measurement m;
  m.cTo = vs::pose(Eigen::Vector3d(0.01, -0.01, 0.02), Eigen::Vector3d(0, 0, 0.035))
              .inverse(Eigen::Isometry) *
          cdTo;
  m.image = model.plane->render(*model.camera, m.cTo);
  for (auto choice : {vs::InteractionChoice::kDesired, vs::InteractionChoice::kCurrent}) {
    options.interaction = choice;
    vs::Servo cartesian(model, options), joints(model, options);
    cartesian.set_desired_pose(cdTo);
    joints.set_desired_pose(cdTo);
    const vs::ServoOutput expected = cartesian.update(m);
    joints.set_joint_state(random_jacobian(7, 5u), Eigen::VectorXd());
    const vs::ServoOutput& out = joints.update(m);
    ASSERT_EQ(out.status, vs::ServoStatus::kOk);
    EXPECT_LT((out.twist - expected.twist).norm(), 1e-9 * expected.twist.norm());
    EXPECT_EQ(out.gain, expected.gain);
  }
}

// Documented: with 6 independent features on 6 joints the task uses every joint, the classical
// projector I - J^+ J is zero and no secondary task can act. With 7 joints it has rank 1 and
// leaves the task untouched: J P = 0.
TEST(ServoJointSpace, ClassicalProjectorIsZeroOnSixJointsAndRankOneOnSeven) {
  vs::Servo six = make_servo();
  six.set_joint_state(random_jacobian(6, 3u), Eigen::VectorXd());
  const Eigen::VectorXd plain = six.update(measure(kStart)).qdot;
  EXPECT_LT(six.projector().norm(), 1e-12);
  six.set_secondary_task(Eigen::VectorXd::Constant(6, 0.3));
  six.set_joint_state(random_jacobian(6, 3u), Eigen::VectorXd());
  EXPECT_LT((six.update(measure(kStart)).qdot - plain).norm(), 1e-12);

  vs::Servo seven = make_servo();
  const Eigen::MatrixXd eJe = random_jacobian(7, 4u);
  seven.set_joint_state(eJe, Eigen::VectorXd());
  const Eigen::VectorXd main_task = seven.update(measure(kStart)).qdot;
  const Eigen::MatrixXd P = seven.projector();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(P);
  EXPECT_NEAR(svd.singularValues()(0), 1.0, 1e-12);
  EXPECT_LT(svd.singularValues()(1), 1e-12);
  EXPECT_LT((P * P - P).norm(), 1e-12);
  const Eigen::MatrixXd J = seven.output().interaction_matrix * eJe;
  EXPECT_LT((J * P).norm(), 1e-10 * J.norm());
  Eigen::VectorXd g(7);
  g << 0.3, -0.2, 0.1, 0.0, 0.5, -0.4, 0.25;
  seven.set_secondary_task(g);
  seven.set_joint_state(eJe, Eigen::VectorXd());
  const vs::ServoOutput& out = seven.update(measure(kStart));
  EXPECT_LT((out.qdot_secondary - P * g).norm(), 1e-12);
  EXPECT_GT(out.qdot_secondary.norm(), 1e-3);
  // The secondary motion does not change the task: J qdot is the same.
  EXPECT_LT((J * out.qdot - J * main_task).norm(), 1e-10 * (J * main_task).norm());
}

// Marey and Chaumette 2010: the norm projector leaves n - 1 free directions on 6 joints, and
// ||e|| still decays at -lambda ||e|| whatever the secondary task: e^t J qdot = -lambda ||e||^2.
TEST(ServoJointSpace, NormProjectorKeepsTheErrorNormDecayAndFreesFiveJoints) {
  vs::ServoOptions options;
  options.projector = vs::Projector::kNorm;
  vs::Servo servo = make_servo(options);
  const Eigen::MatrixXd eJe = random_jacobian(6, 5u);
  servo.set_joint_state(eJe, Eigen::VectorXd());
  servo.set_secondary_task((Eigen::VectorXd(6) << 0.4, -0.3, 0.2, 0.1, -0.5, 0.3).finished());
  const vs::ServoOutput& out = servo.update(measure(kStart));
  ASSERT_EQ(out.status, vs::ServoStatus::kOk);
  EXPECT_EQ(out.norm_weight, 1.0);  // the first update: far from the hand-over
  const Eigen::MatrixXd J = out.interaction_matrix * eJe;
  const double e2 = out.error.squaredNorm();
  EXPECT_NEAR(out.error.dot(J * out.qdot), -0.5 * e2, 1e-10 * e2);
  EXPECT_GT(out.qdot_secondary.norm(), 1e-3);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(servo.projector());
  EXPECT_NEAR(svd.singularValues()(4), 1.0, 1e-12);
  EXPECT_LT(svd.singularValues()(5), 1e-12);
}

// Chaumette and Marchand 2001 on a 7-joint model: a camera flying on a rail (joint 6 moves it
// along its x axis) whose first six joints are the integrals of its own twist. Joint 0 (x) has
// a short stroke: the plain law runs it into its limit, the avoidance moves the rail instead
// and converges with joint 0 kept inside.
TEST(ServoJointSpace, JointLimitAvoidanceOnASevenJointModelUsesTheRail) {
  Eigen::MatrixXd eJe = Eigen::MatrixXd::Zero(6, 7);
  eJe.leftCols(6).setIdentity();
  eJe(0, 6) = 1.0;
  auto run = [&](bool avoid, double& worst_q0, double& final_error) {
    vs::ServoOptions options;
    options.joint_limit_avoidance.enabled = avoid;
    options.joint_limit_avoidance.activation = 0.2;
    options.joint_limit_avoidance.gain = 5.0;
    vs::ServoModel model;
    model.camera = kCamera;
    model.target = kTarget;
    model.joint_lower = Eigen::VectorXd::Constant(7, -1.0);
    model.joint_upper = Eigen::VectorXd::Constant(7, 1.0);
    model.joint_lower(0) = -0.05;
    model.joint_upper(0) = 0.05;
    vs::Servo servo(model, options);
    servo.set_desired_pose(kGoal);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
    vs::Pose wTc = vs::inverse(kStart);
    worst_q0 = 0.0;
    for (int k = 0; k < 1000; ++k) {
      servo.set_joint_state(eJe, q);
      const vs::ServoOutput& out = servo.update(measure(vs::inverse(wTc)));
      EXPECT_EQ(out.status, vs::ServoStatus::kOk);
      q += 0.04 * out.qdot;
      wTc = wTc * vs::exp_twist(out.twist, 0.04);
      worst_q0 = std::max(worst_q0, std::abs(q(0)));
      final_error = out.error_norm;
    }
  };
  double plain_q0, plain_error, avoid_q0, avoid_error;
  run(false, plain_q0, plain_error);
  run(true, avoid_q0, avoid_error);
  EXPECT_GT(plain_q0, 0.08);     // the plain law needs more than joint 0's stroke (0.05)
  EXPECT_LT(avoid_q0, 0.045);    // the avoidance keeps joint 0 inside it
  EXPECT_LT(avoid_error, 1e-5);  // and converges as well: ||e|| ~ 100 px exp(-0.5 t)
  EXPECT_LT(plain_error, 1e-5);
}

// simulate(joint_limit_avoidance): the Table 1 task on a gantry with short x and z strokes.
// The plain law, the joint-space law (the classical projector is zero on 6 joints) and the norm
// law alone all end at a joint limit; the norm law with joint-limit avoidance converges.
TEST(ServoJointSpace, SimulateWithJointLimitAvoidanceConvergesWhereThePlainLawStops) {
  vs::SimulationSetup setup;
  setup.target = kTarget;
  setup.camera = vs::Camera(500, 500, 320, 240, 0, 640, 480);
  // Table 1 of the paper (camera in the object frame, mm and degrees).
  const vs::Pose oTc = vs::pose(Eigen::Vector3d(0.0, 0.0, -0.5), Eigen::Vector3d::Zero());
  const Eigen::Vector3d thetau = Eigen::Vector3d(7.0, 37.0, -70.0) * M_PI / 180.0;
  const vs::Pose oTd = vs::pose(Eigen::Vector3d(-0.225, 0.249, -0.408), thetau);
  setup.cTo = vs::inverse(oTc);
  setup.cdTo = vs::inverse(oTd);
  vs::JointVector lower, upper;
  lower << -0.26, -0.5, -0.2, -170.0 * M_PI / 180, -170.0 * M_PI / 180, -170.0 * M_PI / 180;
  upper << 0.5, 0.5, 0.5, 170.0 * M_PI / 180, 170.0 * M_PI / 180, 170.0 * M_PI / 180;
  vs::JointLimits limits = vs::JointLimits::unlimited();
  limits.lower = lower;
  limits.upper = upper;
  setup.robot = std::make_shared<vs::CartesianGantry>(limits);
  vs::SimulationOptions options;
  options.max_time = 60.0;
  EXPECT_EQ(vs::simulate(setup, options).status, vs::SimulationStatus::kJointLimit);
  options.joint_space = true;
  EXPECT_EQ(vs::simulate(setup, options).status, vs::SimulationStatus::kJointLimit);
  options.servo.projector = vs::Projector::kNorm;
  EXPECT_EQ(vs::simulate(setup, options).status, vs::SimulationStatus::kJointLimit);
  options.servo.joint_limit_avoidance.enabled = true;
  options.servo.joint_limit_avoidance.gain = 4.0;
  const vs::SimulationResult r = vs::simulate(setup, options);
  EXPECT_EQ(r.status, vs::SimulationStatus::kConverged);
  EXPECT_GT(r.metrics.min_joint_limit_distance.value(), 0.03);
}
