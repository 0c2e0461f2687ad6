// The robust law v = -lambda (W L)^+ W e (robust_weights.hpp, ControlLaw::compute_weighted) and
// the matched points of a Servo (matched_points.hpp): the weights by hand, the masked law
// against the law on the kept rows alone, a Servo of matched points against a Servo built on
// those points only, the status when too few are left, and no allocation per update.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "limit_malloc.hpp"
#include "servo_test_support.hpp"
#include "visualservo/control/control_law.hpp"
#include "visualservo/control/robust_weights.hpp"
#include "visualservo/geometry/pose.hpp"
#include "visualservo/geometry/targets.hpp"
#include "visualservo/servo/servo.hpp"

namespace vs = visualservo;

namespace {

using visualservo::testing::spiral;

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

}  // namespace

TEST(RobustWeights, HuberAndTukeyByHand) {
  Eigen::VectorXd r(7);
  r << 0.1, -0.2, 0.05, 0.3, -0.1, 0.0, 9.0;  // one gross outlier
  // median 0.05; |r - med| = 0.05 0.25 0 0.25 0.15 0.05 8.95 -> MAD = 0.15.
  const double sigma = 1.4826 * 0.15;
  vs::RobustWeights huber(vs::RobustKind::kHuber);
  const Eigen::VectorXd wh = huber.compute(r);
  EXPECT_NEAR(huber.median(), 0.05, 1e-15);
  EXPECT_NEAR(huber.scale(), sigma, 1e-15);
  for (int i = 0; i < 7; ++i) {
    const double u = std::abs(r(i) - 0.05) / sigma;
    EXPECT_NEAR(wh(i), u <= 1.345 ? 1.0 : 1.345 / u, 1e-15) << i;
  }
  EXPECT_LT(wh(6), 0.05);
  vs::RobustWeights tukey(vs::RobustKind::kTukey);
  const Eigen::VectorXd wt = tukey.compute(r);
  for (int i = 0; i < 7; ++i) {
    const double q = std::abs(r(i) - 0.05) / sigma / 4.6851;
    EXPECT_NEAR(wt(i), q < 1 ? std::pow(1 - q * q, 2) : 0.0, 1e-15) << i;
  }
  EXPECT_EQ(wt(6), 0.0);
  // Inactive rows weigh 0 and do not enter the median: the even count averages the middle two.
  Eigen::VectorXd active = Eigen::VectorXd::Ones(7);
  active(6) = 0.0;
  const Eigen::VectorXd wm = tukey.compute(r, active);
  EXPECT_EQ(wm(6), 0.0);
  EXPECT_NEAR(tukey.median(), 0.025, 1e-15);  // median of 0.1 -0.2 0.05 0.3 -0.1 0
  // Vanishing residuals: the scale floor keeps every weight 1.
  const Eigen::VectorXd wz = huber.compute(Eigen::VectorXd::Zero(5));
  EXPECT_TRUE((wz.array() == 1.0).all());
  EXPECT_EQ(huber.scale(), 1e-6);
  EXPECT_THROW(vs::RobustWeights(vs::RobustKind::kHuber, -1.0), std::invalid_argument);
  EXPECT_THROW(vs::RobustWeights(vs::RobustKind::kHuber, 0.0, -1.0), std::invalid_argument);
  Eigen::VectorXd bad = r;
  bad(2) = std::nan("");
  EXPECT_THROW(huber.compute(bad), std::invalid_argument);
}

TEST(RobustLaw, MaskedRowsGiveTheLawOfTheKeptRowsAlone) {
  Eigen::Matrix<double, 10, 6> L = Eigen::Matrix<double, 10, 6>::Random();
  Eigen::VectorXd e = Eigen::VectorXd::Random(10);
  Eigen::VectorXd active = Eigen::VectorXd::Ones(10);
  active(2) = active(3) = active(7) = 0.0;
  vs::ControlLaw weighted, plain;
  const vs::Twist v = weighted.compute_weighted(L, e, active).twist;
  vs::InteractionMatrix kept(7, 6);
  Eigen::VectorXd e_kept(7);
  for (int i = 0, j = 0; i < 10; ++i) {
    if (active(i) == 0.0) continue;
    kept.row(j) = L.row(i);
    e_kept(j++) = e(i);
  }
  const vs::Twist reference = plain.compute(kept, e_kept).twist;
  EXPECT_LT((v - reference).norm(), 1e-12 * reference.norm());
  EXPECT_NEAR(weighted.last().error_norm, e_kept.norm(), 1e-14);
  // Huber weights: v = -lambda (W L)^+ W e, W by IRLS on e ~ L x from the plain fit.
  weighted.set_robust(vs::RobustWeights(vs::RobustKind::kHuber));
  e(4) += 8.0;  // an outlier
  const vs::Twist vh = weighted.compute_weighted(L, e, Eigen::VectorXd::Ones(10)).twist;
  vs::RobustWeights huber(vs::RobustKind::kHuber);
  Eigen::VectorXd w = Eigen::VectorXd::Ones(10);
  for (int iteration = 0; iteration < 5; ++iteration) {
    const vs::InteractionMatrix WLi = w.asDiagonal() * L;
    const vs::Vector6d x = WLi.completeOrthogonalDecomposition().solve(w.cwiseProduct(e));
    w = huber.compute(e - L * x);
  }
  EXPECT_LT((weighted.weights() - w).cwiseAbs().maxCoeff(), 1e-9);
  const vs::InteractionMatrix WL = w.asDiagonal() * L;
  const Eigen::VectorXd We = w.asDiagonal() * e;
  const vs::Twist vref = -0.5 * WL.completeOrthogonalDecomposition().solve(We);
  EXPECT_LT((vh - vref).norm(), 1e-12 * vref.norm());
  EXPECT_THROW(weighted.compute_weighted(L, e, Eigen::VectorXd::Ones(9)), std::invalid_argument);
}

TEST(MatchedPoints, ServoOnMatchedPointsIsTheServoOnThosePoints) {
  const vs::Camera camera(500, 500, 320, 240, 0, 640, 480);
  const vs::Points3 target = spiral(8);
  const std::vector<int> ids = {6, 1, 4, 0};  // any order
  vs::Points3 subset(ids.size(), 3);
  for (std::size_t j = 0; j < ids.size(); ++j) subset.row(j) = target.row(ids[j]);
  for (vs::Scheme scheme : {vs::Scheme::kIbvs, vs::Scheme::kIbvsDepth, vs::Scheme::kPoints3d}) {
    vs::ServoModel all_model, subset_model;
    all_model.camera = subset_model.camera = camera;
    all_model.target = target;
    subset_model.target = subset;
    vs::ServoOptions options;
    options.scheme = scheme;
    vs::Servo all(all_model, options), reference(subset_model, options);
    all.set_desired_pose(desired_cTo());
    reference.set_desired_pose(desired_cTo());
    const vs::Points3 pc = vs::transform_points(start_cTo(), subset);
    vs::Measurement m;
    m.pixels = camera.project(pc);
    m.depths = pc.col(2);
    m.points = pc;
    const vs::Twist expected = reference.update(m).twist;
    m.ids = Eigen::Map<const Eigen::VectorXi>(ids.data(), ids.size());
    const vs::ServoOutput& out = all.update(m);
    ASSERT_EQ(out.status, vs::ServoStatus::kOk) << vs::scheme_name(scheme);
    EXPECT_LT((out.twist - expected).norm(), 1e-10 * expected.norm()) << vs::scheme_name(scheme);
    EXPECT_EQ(out.matched_points, 4);
    EXPECT_EQ(out.weights.size(), all.feature_dimension());
    // Without depths the matched points take their desired depths.
    vs::Measurement no_depths = m;
    no_depths.depths.resize(0);
    EXPECT_EQ(all.update(no_depths).status, vs::ServoStatus::kOk);
  }
}

TEST(MatchedPoints, TooFewPointsIsAStatusAndBadIdsAreRefused) {
  const vs::Camera camera(500, 500, 320, 240, 0, 640, 480);
  const vs::Points3 target = spiral(6);
  vs::ServoModel model;
  model.camera = camera;
  model.target = target;
  vs::ServoOptions options;
  vs::Servo servo(model, options);
  servo.set_desired_pose(desired_cTo());
  const vs::Points3 pc = vs::transform_points(start_cTo(), target);
  vs::Measurement m;
  m.ids.resize(2);
  m.ids << 3, 5;
  m.pixels = camera.project(pc.topRows(2));
  m.depths = pc.col(2).head(2);
  const vs::ServoOutput& out = servo.update(m);
  EXPECT_EQ(out.status, vs::ServoStatus::kTooFewPoints);  // ibvs needs 3 points for 6 rows
  EXPECT_EQ(out.twist, vs::Twist::Zero());
  m.ids << 3, 3;
  EXPECT_THROW(servo.update(m), std::invalid_argument);
  m.ids << 3, 6;
  EXPECT_THROW(servo.update(m), std::invalid_argument);
  m.ids << 3, -1;
  EXPECT_THROW(servo.update(m), std::invalid_argument);
  m.ids.resize(3);
  m.ids << 0, 1, 2;  // pixels still 2 rows
  EXPECT_THROW(servo.update(m), std::invalid_argument);
}

TEST(MatchedPoints, RobustUpdateOfAVaryingSubsetAllocatesNothing) {
  if (!vs::testing::malloc_counting_supported()) GTEST_SKIP() << "no malloc counting here";
  const vs::Camera camera(500, 500, 320, 240, 0, 640, 480);
  const vs::Points3 target = spiral(40);
  vs::ServoModel model;
  model.camera = camera;
  model.target = target;
  vs::ServoOptions options;
  options.robust = vs::RobustKind::kTukey;
  vs::Servo servo(model, options);
  servo.set_desired_pose(desired_cTo());
  const vs::Points3 pc = vs::transform_points(start_cTo(), target);
  const vs::Points2 pixels = camera.project(pc);
  // Measurements of 20 to 39 points, prepared before counting (the caller's buffers).
  std::vector<vs::Measurement> ms(20);
  for (int k = 0; k < 20; ++k) {
    const int count = 20 + k;
    ms[k].ids.resize(count);
    ms[k].pixels.resize(count, 2);
    ms[k].depths.resize(count);
    for (int j = 0; j < count; ++j) {
      const int id = (7 * j + k) % 40;  // distinct: 7 is prime to 40
      ms[k].ids(j) = id;
      ms[k].pixels.row(j) = pixels.row(id);
      ms[k].depths(j) = pc(id, 2);
    }
  }
  const long n = vs::testing::allocations_of(
      [&](int i) { EXPECT_EQ(servo.update(ms[i % 20], 0.04 * i).status, vs::ServoStatus::kOk); });
  EXPECT_EQ(n, 0);
}

TEST(RobustLaw, ReweightingOfVaryingMasksAllocatesNothing) {
  if (!vs::testing::malloc_counting_supported()) GTEST_SKIP() << "no malloc counting here";
  // 500 rows, a different 60 to 98 % of them active per call, 20 % gross outliers: the fits by
  // the normal equations; then the same with a rank-deficient L (every fit by the SVD).
  const int m = 500;
  vs::InteractionMatrix L = vs::InteractionMatrix::Random(m, 6);
  const vs::Vector6d x = vs::Vector6d::Random();
  Eigen::VectorXd e = L * x + 0.01 * Eigen::VectorXd::Random(m);
  for (int i = 0; i < m; i += 5) e(i) += 30.0;
  vs::InteractionMatrix L_deficient = L;
  L_deficient.col(4) = 2.0 * L.col(1);
  std::vector<Eigen::VectorXd> masks(20, Eigen::VectorXd::Ones(m));
  for (int k = 0; k < 20; ++k) {
    for (int i = 0; i < m; ++i) {
      if ((7 * i + 13 * k) % 50 < 1 + 2 * k) masks[k](i) = 0.0;
    }
  }
  for (vs::RobustKind kind : {vs::RobustKind::kHuber, vs::RobustKind::kTukey}) {
    for (const vs::InteractionMatrix* matrix : {&L, &L_deficient}) {
      vs::ControlLaw law;
      law.set_robust(vs::RobustWeights(kind));
      const vs::ControlStatus expected =
          matrix == &L ? vs::ControlStatus::kOk : vs::ControlStatus::kSingular;
      EXPECT_EQ(law.compute_weighted(*matrix, e, masks[0]).status, expected);  // sizes the law
      const long n = vs::testing::allocations_of([&](int i) {
        EXPECT_EQ(law.compute_weighted(*matrix, e, masks[i % 20]).status, expected);
      });
      EXPECT_EQ(n, 0) << vs::robust_kind_name(kind) << (matrix == &L ? " full rank" : " rank 5");
    }
  }
}

TEST(RobustWeights, WeightsAtScalesWhoseProductWithTheTuningOverflowsOrUnderflows) {
  // c sigma beyond the largest double or below the smallest normal one: the weights still follow
  // the definitions u = |r - med| / sigma (no NaN from inf / inf or 0 * inf).
  Eigen::VectorXd r(7);
  r << 0.1, -0.2, 0.05, 0.3, -0.1, 0.0, 9.0;
  for (const double unit : {1e307, 1e-300}) {
    const double tuning = unit > 1.0 ? 1e3 : 1e-20;
    const Eigen::VectorXd ru = unit * r;
    const double med = 0.05 * unit, sigma = 1.4826 * 0.15 * unit;
    vs::RobustWeights huber(vs::RobustKind::kHuber, tuning, 0.0);
    vs::RobustWeights tukey(vs::RobustKind::kTukey, tuning, 0.0);
    const Eigen::VectorXd wh = huber.compute(ru), wt = tukey.compute(ru);
    EXPECT_NEAR(huber.scale() / sigma, 1.0, 1e-14) << unit;
    for (int i = 0; i < 7; ++i) {
      const double u = std::abs(ru(i) - med) / sigma, q = u / tuning;
      EXPECT_NEAR(wh(i), u <= tuning ? 1.0 : tuning / u, 1e-14) << unit << " " << i;
      EXPECT_NEAR(wt(i), q < 1 ? std::pow(1 - q * q, 2) : 0.0, 1e-14) << unit << " " << i;
    }
  }
}

TEST(RobustWeights, SetWeightsPlacesTheGatheredRows) {
  vs::RobustWeights robust(vs::RobustKind::kTukey);
  Eigen::VectorXd w(3);
  w << 0.25, 0.5, 1.0;
  Eigen::VectorXi rows(3);
  rows << 4, 0, 2;
  robust.set_weights(w, rows, 6);
  Eigen::VectorXd expected(6);
  expected << 0.5, 0.0, 1.0, 0.0, 0.25, 0.0;
  EXPECT_EQ(robust.weights(), expected);
  rows(1) = 6;
  EXPECT_THROW(robust.set_weights(w, rows, 6), std::invalid_argument);
  EXPECT_THROW(robust.set_weights(w, rows.head(2), 6), std::invalid_argument);
}
