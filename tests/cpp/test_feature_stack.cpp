// A task stacked from features (FeatureStack, Servo's stack constructor): the stacked e and L
// against the members' own, a selection, the single-member stack against the named scheme,
// the centroid depth's L against finite differences, and GenericFeature's checks.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "visualservo/features/centroid_depth_feature.hpp"
#include "visualservo/features/generic_feature.hpp"
#include "visualservo/features/image_point_features.hpp"
#include "visualservo/geometry/exp_twist.hpp"
#include "visualservo/geometry/pose.hpp"
#include "visualservo/geometry/targets.hpp"
#include "visualservo/servo/servo.hpp"

namespace vs = visualservo;

namespace {

const vs::Camera& camera() {
  static const vs::Camera c(600, 620, 320, 240, 0, 640, 480);
  return c;
}

vs::Measurement measure(const vs::Pose& cTo, const vs::Points3& target) {
  vs::Measurement m;
  m.points = vs::transform_points(cTo, target);
  m.depths = m.points.col(2);
  m.cTo = cTo;
  camera().try_project(m.points, m.pixels);
  return m;
}

const vs::Pose kStart =
    vs::pose(Eigen::Vector3d(0.02, -0.01, 0.6), Eigen::Vector3d(0.1, -0.2, 0.3));
const vs::Pose kGoal =
    vs::pose(Eigen::Vector3d(-0.01, 0.02, 0.45), Eigen::Vector3d(0.0, 0.1, -0.1));

}  // namespace

TEST(FeatureStack, StacksTheMembersRowsWithTheirSelection) {
  const vs::Points3 target = vs::tetrahedron(0.1);
  vs::FeatureStack stack;
  stack.add(vs::image_point_task_feature(camera(), vs::InteractionChoice::kCurrent), {1, 4, 7});
  stack.add(vs::centroid_depth_task_feature(camera(), false));
  stack.set_desired(measure(kGoal, target));
  stack.update(measure(kStart, target));
  vs::ImagePointFeatures points(camera());
  points.set_desired_from_points(vs::transform_points(kGoal, target));
  points.update_from_points(vs::transform_points(kStart, target));
  const vs::FeatureBase& f = *stack.features();
  ASSERT_EQ(f.dimension(), 4);
  const int rows[] = {1, 4, 7};
  for (int r = 0; r < 3; ++r) {
    EXPECT_NEAR(f.error()(r), points.error()(rows[r]), 1e-15);
    EXPECT_LT((f.interaction_matrix().row(r) - points.interaction_matrix().row(rows[r])).norm(),
              1e-15);
  }
  EXPECT_EQ(stack.first_row(1), 3);
  EXPECT_EQ(stack.name(), "image_points + centroid_depth");
}

TEST(FeatureStack, CentroidDepthInteractionMatchesFiniteDifferences) {
  const vs::Points3 target = vs::tetrahedron(0.1);
  vs::CentroidDepthFeature f;
  f.set_desired_from_points(vs::transform_points(kGoal, target));
  f.update_from_points(vs::transform_points(kStart, target));
  const double h = 1e-7;
  for (int k = 0; k < 6; ++k) {
    vs::Twist v = vs::Twist::Zero();
    v(k) = 1.0;
    // The camera moves by exp(h v): the object in the new camera frame is exp(h v)^-1 cTo.
    const vs::Pose moved = vs::inverse(vs::exp_twist(v, h)) * kStart;
    vs::CentroidDepthFeature g;
    g.set_desired_from_points(vs::transform_points(kGoal, target));
    g.update_from_points(vs::transform_points(moved, target));
    EXPECT_NEAR((g.value()(0) - f.value()(0)) / h, f.interaction_matrix()(0, k), 1e-6) << k;
  }
}

TEST(FeatureStack, OneSchemeMemberIsTheNamedScheme) {
  const vs::Points3 target = vs::tetrahedron(0.1);
  vs::ServoModel model;
  model.camera = camera();
  model.target = target;
  for (vs::Scheme scheme : {vs::Scheme::kIbvs, vs::Scheme::kPoseFp, vs::Scheme::kPartitioned}) {
    vs::ServoOptions options;
    options.scheme = scheme;
    vs::Servo named(model, options);
    vs::FeatureStack stack;
    stack.add(vs::make_scheme_feature(scheme, options.interaction, camera(), std::nullopt, false,
                                      target, std::nullopt));
    vs::Servo stacked(model, options, std::move(stack));
    named.set_desired_pose(kGoal);
    stacked.set_desired_pose(kGoal);
    const vs::Measurement m = measure(kStart, target);
    const vs::Twist a = named.update(m).twist, b = stacked.update(m).twist;
    EXPECT_EQ(a, b) << vs::scheme_name(scheme);
    EXPECT_TRUE(stacked.stacked());
  }
}

TEST(FeatureStack, GenericFeatureRefusesWrongShapesAndNaNNamingItself) {
  vs::GenericFeature f("mine");
  EXPECT_THROW(f.set_desired(Eigen::VectorXd()), std::invalid_argument);
  f.set_desired(Eigen::Vector2d(1.0, 2.0));
  try {
    f.update(Eigen::Vector2d(1.0, 2.0), Eigen::MatrixXd::Zero(2, 5));
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("feature 'mine': L"), std::string::npos) << e.what();
  }
  try {
    f.update(Eigen::Vector2d(NAN, 2.0), Eigen::MatrixXd::Zero(2, 6));
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("feature 'mine': s"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(f.has_value());
  f.update(Eigen::Vector2d(1.5, 2.0), Eigen::MatrixXd::Ones(2, 6));
  EXPECT_DOUBLE_EQ(f.error()(0), 0.5);
}

TEST(FeatureStack, EmptyStackAndEmptyDofMaskAreRefused) {
  vs::ServoModel model;
  model.camera = camera();
  EXPECT_THROW(vs::Servo(model, vs::ServoOptions(), vs::FeatureStack()), std::invalid_argument);
  vs::FeatureStack stack;
  stack.add(vs::image_point_task_feature(camera(), vs::InteractionChoice::kCurrent));
  vs::Servo servo(model, vs::ServoOptions(), std::move(stack));
  EXPECT_THROW(servo.set_controlled_dof({false, false, false, false, false, false}),
               std::invalid_argument);
}
