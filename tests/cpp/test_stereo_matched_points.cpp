// Matched points in the stereo schemes (stereo_ibvs, stereo_disparity, points3d on a rig's 3D
// points): a Servo given k of its n points (ids, left and right pixels or points) against a
// Servo built on those k points alone, in Cartesian and joint space, with the 3D data given or
// triangulated; the rows of each matched point active; too few points a status; bad ids and
// pixels refused by name.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "servo_test_support.hpp"
#include "visualservo/camera/stereo_rig.hpp"
#include "visualservo/geometry/pose.hpp"
#include "visualservo/geometry/targets.hpp"
#include "visualservo/servo/servo.hpp"

namespace vs = visualservo;

namespace {

using visualservo::testing::invalid_argument_message;

using visualservo::testing::spiral;

vs::Pose start_cTo() {
  return vs::pose(Eigen::Vector3d(0.02, -0.01, 0.55), Eigen::Vector3d(0.1, -0.15, 0.3));
}
vs::Pose desired_cTo() {
  return vs::pose(Eigen::Vector3d(-0.03, 0.02, 0.45), Eigen::Vector3d(-0.05, 0.1, -0.1));
}

vs::StereoRig rig() { return vs::StereoRig(vs::Camera(500, 500, 320, 240, 0, 640, 480), 0.12); }

vs::Servo make_servo(vs::Scheme scheme, vs::ThreeDSource three_d, const vs::Points3& target) {
  vs::ServoModel model;
  model.rig = rig();
  model.target = target;
  model.eTc = vs::pose(Eigen::Vector3d(0.0, 0.05, 0.1), Eigen::Vector3d(0.0, 0.0, 0.3));
  vs::ServoOptions options;
  options.scheme = scheme;
  options.three_d = three_d;
  vs::Servo servo(model, options);
  servo.set_desired_pose(desired_cTo());
  return servo;
}

// The measurement of the points `target` seen from `cTo` (left, right pixels, points, depths).
vs::Measurement measure(const vs::Points3& target, const vs::Pose& cTo) {
  vs::Measurement m;
  m.points = vs::transform_points(cTo, target);
  const auto pixels = rig().project(m.points);
  m.pixels = pixels.first;
  m.right = pixels.second;
  m.depths = m.points.col(2);
  return m;
}

vs::Points3 rows_of(const vs::Points3& target, const std::vector<int>& ids) {
  vs::Points3 subset(static_cast<Eigen::Index>(ids.size()), 3);
  for (std::size_t j = 0; j < ids.size(); ++j) {
    subset.row(static_cast<Eigen::Index>(j)) = target.row(ids[j]);
  }
  return subset;
}

struct Case {
  vs::Scheme scheme;
  vs::ThreeDSource three_d;
};
const std::vector<Case>& cases() {
  static const std::vector<Case> all = {
      {vs::Scheme::kStereoIbvs, vs::ThreeDSource::kTrue},
      {vs::Scheme::kStereoIbvs, vs::ThreeDSource::kEstimated},
      {vs::Scheme::kStereoDisparity, vs::ThreeDSource::kTrue},
      {vs::Scheme::kStereoDisparity, vs::ThreeDSource::kEstimated},
      {vs::Scheme::kPoints3d, vs::ThreeDSource::kTrue},
      {vs::Scheme::kPoints3d, vs::ThreeDSource::kEstimated},
  };
  return all;
}

std::string label(const Case& c) {
  return std::string(vs::scheme_name(c.scheme)) +
         (c.three_d == vs::ThreeDSource::kTrue ? " true" : " estimated");
}

// What a stereo matcher delivers for the points `ids`: their left and right pixels (and, for
// three_d='true', their 3D points), in the ids' order.
vs::Measurement matched(const vs::Points3& target, const std::vector<int>& ids,
                        const vs::Pose& cTo) {
  vs::Measurement m = measure(rows_of(target, ids), cTo);
  m.ids = Eigen::Map<const Eigen::VectorXi>(ids.data(), static_cast<Eigen::Index>(ids.size()));
  return m;
}

}  // namespace

TEST(StereoMatchedPoints, TwistOfKOfNPointsIsTheTwistOfTheKPointsAlone) {
  const vs::Points3 target = spiral(10);
  // The ids in any order; the reference on the same points in the points' order, the order
  // in which the law sums the matched rows (so that the two agree to rounding, however
  // ill-conditioned the scheme's L: the disparity features' is).
  const std::vector<int> ids = {7, 2, 9, 0, 5}, sorted = {0, 2, 5, 7, 9};
  for (const Case& c : cases()) {
    vs::Servo all = make_servo(c.scheme, c.three_d, target);
    vs::Servo reference = make_servo(c.scheme, c.three_d, rows_of(target, sorted));
    vs::Measurement full = measure(rows_of(target, sorted), start_cTo());
    const vs::Twist expected = reference.update(full).twist;
    ASSERT_EQ(reference.output().status, vs::ServoStatus::kOk) << label(c);
    const vs::ServoOutput& out = all.update(matched(target, ids, start_cTo()));
    ASSERT_EQ(out.status, vs::ServoStatus::kOk) << label(c);
    EXPECT_LT((out.twist - expected).norm(), 1e-12 * expected.norm()) << label(c);
    EXPECT_EQ(out.matched_points, 5);
    // Every row of a matched point active (stereo_ibvs: its left and its right rows), the
    // others masked.
    const Eigen::Index per_point = all.feature_dimension() / target.rows();
    ASSERT_EQ(out.weights.size(), all.feature_dimension());
    for (Eigen::Index i = 0; i < target.rows(); ++i) {
      const bool is_matched = std::find(ids.begin(), ids.end(), i) != ids.end();
      for (Eigen::Index r = 0; r < per_point; ++r) {
        EXPECT_EQ(out.weights(i * per_point + r), is_matched ? 1.0 : 0.0) << label(c);
      }
    }
    // All points afterwards: the full law again.
    vs::Servo fresh = make_servo(c.scheme, c.three_d, target);
    const vs::Measurement every = measure(target, start_cTo());
    const vs::Twist v_all = fresh.update(every).twist;
    EXPECT_LT((all.update(every).twist - v_all).norm(), 1e-13 * v_all.norm()) << label(c);
  }
}

TEST(StereoMatchedPoints, JointSpaceLawOfKOfNPointsIsThatOfTheKPointsAlone) {
  const vs::Points3 target = spiral(9);
  const std::vector<int> ids = {8, 1, 4, 6}, sorted = {1, 4, 6, 8};
  Eigen::MatrixXd eJe(6, 7);
  for (Eigen::Index r = 0; r < 6; ++r) {
    for (Eigen::Index j = 0; j < 7; ++j)
      eJe(r, j) = std::sin(1.0 + 3.0 * r * r + 1.7 * j + 0.9 * r * j);  // rank 6
  }
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  for (const Case& c : cases()) {
    vs::Servo all = make_servo(c.scheme, c.three_d, target);
    vs::Servo reference = make_servo(c.scheme, c.three_d, rows_of(target, sorted));
    all.set_joint_state(eJe, q);
    reference.set_joint_state(eJe, q);
    const Eigen::VectorXd expected =
        reference.update(measure(rows_of(target, sorted), start_cTo())).qdot;
    ASSERT_EQ(reference.output().status, vs::ServoStatus::kOk) << label(c);
    const vs::ServoOutput& out = all.update(matched(target, ids, start_cTo()));
    ASSERT_EQ(out.status, vs::ServoStatus::kOk) << label(c);
    // Two backward-stable SVDs of the same rows (here with the unmatched ones as zero rows)
    // agree to about eps kappa(J): 1e-12, or that bound for the disparity features' kappa 1e4.
    const double tolerance = std::max(1e-12, 4.0 * 2.2e-16 * out.condition_number);
    EXPECT_LT((out.qdot - expected).norm(), tolerance * expected.norm()) << label(c);
    EXPECT_LT((out.twist_e - eJe * out.qdot).norm(), 1e-12 * out.twist_e.norm()) << label(c);
    EXPECT_EQ(out.rank, reference.output().rank) << label(c);
  }
}

TEST(StereoMatchedPoints, TooFewPointsIsAStatus) {
  const vs::Points3 target = spiral(8);
  for (const Case& c : cases()) {
    vs::Servo servo = make_servo(c.scheme, c.three_d, target);
    // Two points: the features need three (two leave the rotation about their line free).
    const vs::ServoOutput& out = servo.update(matched(target, {3, 6}, start_cTo()));
    EXPECT_EQ(out.status, vs::ServoStatus::kTooFewPoints) << label(c);
    EXPECT_EQ(out.twist, vs::Twist::Zero()) << label(c);
    EXPECT_EQ(out.matched_points, 2) << label(c);
    // Three are enough, and the next update recovers.
    EXPECT_EQ(servo.update(matched(target, {3, 6, 1}, start_cTo())).status, vs::ServoStatus::kOk)
        << label(c);
  }
}

TEST(StereoMatchedPoints, BadIdsAndPixelsAreRefusedByName) {
  const vs::Points3 target = spiral(6);
  for (const Case& c : cases()) {
    vs::Servo servo = make_servo(c.scheme, c.three_d, target);
    const bool points = c.scheme == vs::Scheme::kPoints3d && c.three_d == vs::ThreeDSource::kTrue;
    vs::Measurement m = matched(target, {0, 2, 4}, start_cTo());
    vs::Measurement twice = m;
    twice.ids << 0, 2, 2;
    EXPECT_NE(invalid_argument_message([&] { servo.update(twice); }).find("ids"),
              std::string::npos);
    vs::Measurement outside = m;
    outside.ids << 0, 2, 6;
    EXPECT_NE(invalid_argument_message([&] { servo.update(outside); }).find("ids"),
              std::string::npos);
    vs::Measurement negative = m;
    negative.ids << -1, 2, 4;
    EXPECT_NE(invalid_argument_message([&] { servo.update(negative); }).find("ids"),
              std::string::npos);
    vs::Measurement many = measure(spiral(7), start_cTo());
    many.ids = Eigen::VectorXi::LinSpaced(7, 0, 6);
    EXPECT_NE(invalid_argument_message([&] { servo.update(many); }).find("ids"), std::string::npos);
    if (points) {
      vs::Measurement short_points = m;
      short_points.points.conservativeResize(2, 3);
      EXPECT_NE(invalid_argument_message([&] { servo.update(short_points); }).find("points"),
                std::string::npos)
          << label(c);
    } else {
      vs::Measurement short_left = m;
      short_left.pixels.conservativeResize(2, 2);
      EXPECT_NE(invalid_argument_message([&] { servo.update(short_left); }).find("pixels"),
                std::string::npos)
          << label(c);
      vs::Measurement short_right = m;
      short_right.right.conservativeResize(2, 2);
      EXPECT_NE(invalid_argument_message([&] { servo.update(short_right); }).find("right"),
                std::string::npos)
          << label(c);
    }
    // The servo still runs after refusing bad input.
    EXPECT_EQ(servo.update(m).status, vs::ServoStatus::kOk) << label(c);
  }
}
