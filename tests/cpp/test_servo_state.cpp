// Servo::state and Servo::restore: a servo rebuilt from the same model, options and task and
// restored from a running servo's state gives the next outputs bit for bit (smooth start,
// joint space with the norm projector, eye-to-hand, a DoF mask); a state of another task is
// refused naming "state".

#include <gtest/gtest.h>

#include <stdexcept>

#include "visualservo/geometry/pose.hpp"
#include "visualservo/geometry/targets.hpp"
#include "visualservo/servo/servo.hpp"

namespace vs = visualservo;

namespace {

const vs::Camera& camera() {
  static const vs::Camera c(600, 620, 320, 240, 0, 640, 480);
  return c;
}

vs::Measurement measure(int k) {
  vs::Measurement m;
  m.cTo = vs::pose(Eigen::Vector3d(0.02 + 1e-3 * k, -0.01, 0.6), Eigen::Vector3d(0.1, -0.2, 0.3));
  m.points = vs::transform_points(m.cTo, vs::tetrahedron(0.1));
  m.depths = m.points.col(2);
  camera().try_project(m.points, m.pixels);
  return m;
}

struct Case {
  vs::ServoModel model;
  vs::ServoOptions options;
  bool joints = false;
};

Case make_case(int which) {
  Case c;
  c.model.camera = camera();
  c.model.target = vs::tetrahedron(0.1);
  if (which == 0) {
    c.options.smooth_start = 2.0;
  } else if (which == 1) {
    c.options.projector = vs::Projector::kNorm;
    c.joints = true;
  } else if (which == 2) {
    c.model.configuration = vs::Configuration::kEyeToHand;
    c.model.bTc = vs::pose(Eigen::Vector3d(0.5, 0.0, 1.0), Eigen::Vector3d(3.1, 0.0, 0.0));
  }
  c.options.scheme = vs::Scheme::kIbvsDepth;
  return c;
}

void prepare(vs::Servo& servo, const Case& c, int which, int k) {
  if (c.joints) {
    Eigen::MatrixXd eJe = Eigen::MatrixXd::Identity(6, 7);
    eJe(0, 6) = 0.3 + 0.01 * k;
    servo.set_joint_state(eJe, Eigen::VectorXd());
  }
  if (which == 2) {
    servo.set_end_effector_pose(
        vs::pose(Eigen::Vector3d(0.4, 0.1 * k, 0.3), Eigen::Vector3d(0.0, 0.2, 0.1 * k)));
  }
}

}  // namespace

TEST(ServoState, ARestoredServoContinuesBitForBit) {
  for (int which = 0; which < 4; ++which) {
    const Case c = make_case(which);
    vs::Servo servo(c.model, c.options);
    if (which == 3) servo.set_controlled_dof({true, true, false, true, true, true});
    servo.set_desired_pose(
        vs::pose(Eigen::Vector3d(0.0, 0.0, 0.5), Eigen::Vector3d(0.0, 0.0, 0.0)));
    for (int k = 0; k < 3; ++k) {
      prepare(servo, c, which, k);
      ASSERT_EQ(servo.update(measure(k), 0.1 * k).status, vs::ServoStatus::kOk) << which;
    }
    vs::Servo copy(c.model, c.options);
    copy.restore(servo.state());
    EXPECT_EQ(copy.value(), servo.value()) << which;
    EXPECT_EQ(copy.controlled_dof(), servo.controlled_dof());
    for (int k = 3; k < 6; ++k) {
      prepare(servo, c, which, k);
      prepare(copy, c, which, k);
      const vs::ServoOutput a = servo.update(measure(k), 0.1 * k);
      const vs::ServoOutput& b = copy.update(measure(k), 0.1 * k);
      ASSERT_EQ(a.status, vs::ServoStatus::kOk) << which;
      EXPECT_EQ(a.twist, b.twist) << which << " " << k;
      EXPECT_EQ(a.twist_e, b.twist_e) << which << " " << k;
      EXPECT_EQ(a.qdot, b.qdot) << which << " " << k;
      EXPECT_EQ(a.norm_weight, b.norm_weight) << which << " " << k;
    }
    if (c.joints) {
      EXPECT_EQ(copy.projector(), servo.projector());
    }
  }
}

TEST(ServoState, AStateOfAnotherTaskIsRefusedNamingIt) {
  const Case c = make_case(0);
  vs::Servo servo(c.model, c.options);
  servo.set_desired_pose(vs::pose(Eigen::Vector3d(0.0, 0.0, 0.5), Eigen::Vector3d(0.0, 0.0, 0.0)));
  servo.update(measure(0), 0.0);
  vs::ServoState state = servo.state();
  vs::ServoOptions other = c.options;
  other.scheme = vs::Scheme::kIbvs;  // 8 rows where the state has 12
  vs::Servo ibvs(c.model, other);
  EXPECT_THROW(
      {
        try {
          ibvs.restore(state);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("state"), std::string::npos) << e.what();
          throw;
        }
      },
      std::invalid_argument);
  state.t0 = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(servo.restore(state), std::invalid_argument);
}
