// The named schemes as stacks of smaller families (make_scheme_stack): their members, their
// stacked s, e and L against the family's own (bit for bit, the row order kept), the
// closed-form inverse of the pose schemes against the family's, the same stack built by hand,
// and FeatureStack::interleave's checks.

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "visualservo/features/pbvs_camera_pose_features.hpp"
#include "visualservo/features/pbvs_object_pose_features.hpp"
#include "visualservo/features/points_with_depth_features.hpp"
#include "visualservo/features/stereo_disparity_features.hpp"
#include "visualservo/features/stereo_image_point_features.hpp"
#include "visualservo/features/two_and_half_d_features.hpp"
#include "visualservo/geometry/pose.hpp"
#include "visualservo/geometry/targets.hpp"
#include "visualservo/servo/scheme_stack.hpp"
#include "visualservo/servo/servo.hpp"

namespace vs = visualservo;

namespace {

const vs::Camera& camera() {
  static const vs::Camera c(600, 620, 320, 240, 0.5, 640, 480);
  return c;
}

const vs::StereoRig& rig() {
  static const vs::StereoRig r(vs::Camera(300, 450, 100, 100, 0, 200, 200), 0.118);
  return r;
}

const vs::Pose kStart =
    vs::pose(Eigen::Vector3d(0.02, -0.01, 0.6), Eigen::Vector3d(0.1, -0.2, 0.3));
const vs::Pose kGoal =
    vs::pose(Eigen::Vector3d(-0.01, 0.02, 0.45), Eigen::Vector3d(0.0, 0.1, -0.1));

vs::Measurement measure(const vs::Pose& cTo, const vs::Points3& target, bool stereo) {
  vs::Measurement m;
  m.points = vs::transform_points(cTo, target);
  m.depths = m.points.col(2);
  m.cTo = cTo;
  if (stereo) {
    rig().try_project(m.points, m.pixels, m.right);
  } else {
    camera().try_project(m.points, m.pixels);
  }
  return m;
}

vs::Servo named_servo(vs::Scheme scheme, const vs::Points3& target) {
  vs::ServoModel model;
  if (vs::is_stereo(scheme)) {
    model.rig = rig();
  } else {
    model.camera = camera();
  }
  model.target = target;
  vs::ServoOptions options;
  options.scheme = scheme;
  options.interaction = vs::InteractionChoice::kMean;
  return vs::Servo(model, options);
}

std::vector<std::string> names(const vs::FeatureStack& stack) {
  std::vector<std::string> out;
  for (std::size_t k = 0; k < stack.size(); ++k) out.push_back(stack.member(k).name());
  return out;
}

// The servo's stacked e and L equal the family's, and so does the closed-form inverse.
void expect_family(const vs::Servo& servo, const vs::FeatureBase& family,
                   const vs::Matrix6d* family_inverse = nullptr) {
  const vs::FeatureBase& f = *servo.feature_stack().features();
  ASSERT_EQ(f.dimension(), family.dimension());
  EXPECT_TRUE(f.value() == family.value());
  EXPECT_TRUE(f.desired() == family.desired());
  EXPECT_TRUE(f.error() == family.error());
  EXPECT_TRUE(f.interaction_matrix() == family.interaction_matrix());
  const vs::Matrix6d* inverse = servo.feature_stack().interaction_matrix_inverse();
  ASSERT_EQ(inverse != nullptr, family_inverse != nullptr);
  if (inverse) {
    EXPECT_TRUE(*inverse == *family_inverse);
  }
}

}  // namespace

TEST(SchemeStack, PointsWithDepthAreScaledImagePointsAndDepthsInTheFamilysOrder) {
  const vs::Points3 target = vs::cube(0.1);
  vs::Servo servo = named_servo(vs::Scheme::kIbvsDepth, target);
  EXPECT_EQ(names(servo.feature_stack()),
            (std::vector<std::string>{"scaled_image_points", "point_depths"}));
  servo.set_desired_pose(kGoal);
  const vs::Measurement d = measure(kGoal, target, false), m = measure(kStart, target, false);
  servo.update(m);
  vs::PointsWithDepthFeatures family(camera());
  family.set_desired(d.pixels, d.depths);
  family.update(m.pixels, m.depths);
  expect_family(servo, family);
  // The depth rows: s = Z_i, L_i = (0, 0, -1, -Y_i, X_i, 0).
  const vs::InteractionMatrix& L = servo.interaction_matrix();
  for (Eigen::Index i = 0; i < target.rows(); ++i) {
    EXPECT_NEAR(servo.value()(3 * i + 2), m.points(i, 2), 1e-15);
    EXPECT_NEAR(L(3 * i + 2, 2), -1.0, 1e-15);
    EXPECT_NEAR(L(3 * i + 2, 3), -m.points(i, 1), 1e-15);
    EXPECT_NEAR(L(3 * i + 2, 4), m.points(i, 0), 1e-15);
  }
}

TEST(SchemeStack, StereoSchemesAreTheirCamerasRowsInTheFamilysOrder) {
  const vs::Points3 target = vs::tetrahedron(0.1);
  const vs::Measurement d = measure(kGoal, target, true), m = measure(kStart, target, true);
  vs::Servo ibvs = named_servo(vs::Scheme::kStereoIbvs, target);
  EXPECT_EQ(names(ibvs.feature_stack()),
            (std::vector<std::string>{"left_image_points", "right_image_points"}));
  ibvs.set_desired_pose(kGoal);
  ibvs.update(m);
  vs::StereoImagePointFeatures points(rig(), vs::InteractionChoice::kMean);
  points.set_desired(d.pixels, d.right);
  points.update(m.pixels, m.right);
  expect_family(ibvs, points);

  vs::Servo disparity = named_servo(vs::Scheme::kStereoDisparity, target);
  EXPECT_EQ(names(disparity.feature_stack()),
            (std::vector<std::string>{"scaled_cyclopean_points", "inverse_disparities"}));
  disparity.set_desired_pose(kGoal);
  disparity.update(m);
  vs::StereoDisparityFeatures family(rig());
  family.set_desired(d.pixels, d.right);
  family.update(m.pixels, m.right);
  expect_family(disparity, family);
}

TEST(SchemeStack, PoseSchemesAreTranslationAndRotationWithTheFamilysInverse) {
  const vs::Points3 target = vs::tetrahedron(0.1);
  const vs::Measurement m = measure(kStart, target, false);
  vs::Servo pbvs = named_servo(vs::Scheme::kPbvs, target);
  EXPECT_EQ(names(pbvs.feature_stack()),
            (std::vector<std::string>{"camera_translation", "camera_thetau"}));
  pbvs.set_desired_pose(kGoal);
  pbvs.update(m);
  vs::PbvsCameraPoseFeatures camera_pose(kGoal);
  camera_pose.update(kStart);
  expect_family(pbvs, camera_pose, &camera_pose.interaction_matrix_inverse());

  vs::Servo object = named_servo(vs::Scheme::kPbvsObject, target);
  EXPECT_EQ(names(object.feature_stack()),
            (std::vector<std::string>{"object_translation", "object_thetau"}));
  object.set_desired_pose(kGoal);
  object.update(m);
  vs::PbvsObjectPoseFeatures object_pose(kGoal);
  object_pose.update(kStart);
  expect_family(object, object_pose, &object_pose.interaction_matrix_inverse());

  vs::Servo two_half = named_servo(vs::Scheme::kTwoAndHalfD, target);
  EXPECT_EQ(names(two_half.feature_stack()),
            (std::vector<std::string>{"reference_point", "reference_log_depth", "camera_thetau"}));
  two_half.set_desired_pose(kGoal);
  two_half.update(m);
  vs::TwoAndHalfDFeatures family(kGoal, target.colwise().mean().transpose());
  family.update(kStart);
  expect_family(two_half, family, &family.interaction_matrix_inverse());
  // The inverse is L's: L L^-1 = I.
  const vs::Matrix6d L = two_half.interaction_matrix();
  EXPECT_LT((L * *two_half.feature_stack().interaction_matrix_inverse() - vs::Matrix6d::Identity())
                .norm(),
            1e-12);
}

TEST(SchemeStack, TheStackBuiltByHandIsTheNamedScheme) {
  const vs::Points3 target = vs::tetrahedron(0.1);
  vs::ServoModel model;
  model.camera = camera();
  model.target = target;
  vs::ServoOptions options;
  options.scheme = vs::Scheme::kIbvsDepth;
  vs::Servo named(model, options);
  vs::FeatureStack stack;
  stack.add(vs::scaled_image_point_task_feature(camera()));
  stack.add(vs::point_depth_task_feature(camera()));
  stack.interleave({2, 1});
  vs::Servo by_hand(model, options, std::move(stack));
  named.set_desired_pose(kGoal);
  by_hand.set_desired_pose(kGoal);
  const vs::Measurement m = measure(kStart, target, false);
  const vs::ServoOutput a = named.update(m);
  const vs::ServoOutput& b = by_hand.update(m);
  EXPECT_TRUE(a.error == b.error);
  EXPECT_TRUE(a.interaction_matrix == b.interaction_matrix);
  EXPECT_TRUE(a.twist == b.twist);

  // Without the law's closed-form inverse the pose stack runs the pseudo-inverse: the same
  // L and e, and the twist to rounding.
  options.scheme = vs::Scheme::kPbvs;
  vs::Servo pbvs(model, options);
  vs::FeatureStack pose;
  pose.add(vs::camera_translation_task_feature());
  pose.add(vs::camera_thetau_task_feature());
  vs::Servo pose_by_hand(model, options, std::move(pose));
  pbvs.set_desired_pose(kGoal);
  pose_by_hand.set_desired_pose(kGoal);
  const vs::ServoOutput c = pbvs.update(m);
  const vs::ServoOutput& e = pose_by_hand.update(m);
  EXPECT_TRUE(c.error == e.error);
  EXPECT_TRUE(c.interaction_matrix == e.interaction_matrix);
  EXPECT_LT((c.twist - e.twist).norm(), 1e-12 * c.twist.norm());
}

TEST(SchemeStack, InterleaveChecksItsCounts) {
  const vs::Points3 target = vs::tetrahedron(0.1);
  vs::FeatureStack stack;
  stack.add(vs::scaled_image_point_task_feature(camera()));
  stack.add(vs::point_depth_task_feature(camera()));
  EXPECT_THROW(stack.interleave({2}), std::invalid_argument);
  EXPECT_THROW(stack.interleave({2, 0}), std::invalid_argument);
  stack.interleave({1, 1});  // 8 and 4 rows are not 1 per point each
  try {
    stack.set_desired(measure(kGoal, target, false));
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("point_depths"), std::string::npos) << e.what();
  }
  vs::FeatureStack selected;
  selected.add(vs::scaled_image_point_task_feature(camera()), {0, 1});
  selected.add(vs::point_depth_task_feature(camera()));
  EXPECT_THROW(selected.interleave({2, 1}), std::invalid_argument);
}
