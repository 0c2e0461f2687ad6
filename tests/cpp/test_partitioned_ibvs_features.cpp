// Partitioned IBVS (Corke and Hutchinson 2001, Sec. III): the values of theta_z and ln sigma, the
// law A^+ b against the explicit partition r_xy = J_xy^+ (s_dot* - J_z r_z), and the optical-axis
// rotation tasks without retreat. L (also the rows of theta_z and ln sigma) against central
// finite differences and the generic properties: the typed suite (test_feature_families.cpp).

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <cmath>
#include <limits>

#include "servo_test_support.hpp"
#include "visualservo/control/control_law.hpp"
#include "visualservo/features/image_point_features.hpp"
#include "visualservo/features/partitioned_ibvs_features.hpp"
#include "visualservo/geometry/exp_twist.hpp"
#include "visualservo/geometry/rotation.hpp"
#include "visualservo/geometry/targets.hpp"

namespace vs = visualservo;

namespace {
const vs::Camera kCamera(800.0, 780.0, 320.0, 240.0, 2.0, 640, 480);
const vs::Camera kSquare(800.0, 800.0, 320.0, 240.0, 0.0, 640, 480);  // square pixels

// The shoelace area of the convex hull by brute force: the polygon of the points that are
// extreme in some direction, sorted by angle about their mean (independent of the class).
double hull_area(const vs::Points2& xy) {
  std::vector<std::pair<double, int>> extreme;
  const Eigen::RowVector2d g = xy.colwise().mean();
  for (Eigen::Index i = 0; i < xy.rows(); ++i) {
    bool on_hull = false;
    for (int k = 0; k < 3600 && !on_hull; ++k) {
      const Eigen::RowVector2d d(std::cos(k * M_PI / 1800), std::sin(k * M_PI / 1800));
      Eigen::Index best;
      (xy * d.transpose()).maxCoeff(&best);
      on_hull = best == i;
    }
    if (on_hull) extreme.emplace_back(std::atan2(xy(i, 1) - g(1), xy(i, 0) - g(0)), int(i));
  }
  std::sort(extreme.begin(), extreme.end());
  double area = 0.0;
  for (std::size_t k = 0; k < extreme.size(); ++k) {
    const int a = extreme[k].second, b = extreme[(k + 1) % extreme.size()].second;
    area += 0.5 * (xy(a, 0) * xy(b, 1) - xy(b, 0) * xy(a, 1));
  }
  return area;
}
}  // namespace

TEST(PartitionedIbvsFeatures, ValuesOfTheAngleAndTheArea) {
  vs::Random r(6);
  const vs::Points3 model = vs::cube(0.1);
  for (int trial = 0; trial < 10; ++trial) {
    const vs::Points3 pd = vs::transform_points(vs::testing::random_cTo(r), model);
    const vs::Points3 pc = vs::transform_points(vs::testing::random_cTo(r), model);
    vs::PartitionedIbvsFeatures f(kCamera);
    f.set_desired_from_points(pd);
    f.update_from_points(pc);
    const vs::Points2 xy = kCamera.normalize(kCamera.project(pc));
    const vs::Points2 xy_d = kCamera.normalize(kCamera.project(pd));
    // (i, j) is the longest desired segment.
    const Eigen::Index i = f.segment_first(), j = f.segment_second();
    for (Eigen::Index a = 0; a < 8; ++a)
      for (Eigen::Index b = 0; b < 8; ++b)
        EXPECT_LE((xy_d.row(a) - xy_d.row(b)).norm(), (xy_d.row(i) - xy_d.row(j)).norm() + 1e-15);
    const Eigen::Index n2 = 16;
    EXPECT_NEAR(f.value()(n2), std::atan2(xy(j, 1) - xy(i, 1), xy(j, 0) - xy(i, 0)), 1e-12);
    EXPECT_NEAR(f.area(), hull_area(xy), 1e-12);
    EXPECT_NEAR(f.value()(n2 + 1), 0.5 * std::log(hull_area(xy)), 1e-9);
    EXPECT_NEAR(f.desired_area(), hull_area(xy_d), 1e-12);
    EXPECT_LE(std::abs(f.error()(n2)), M_PI);
    for (Eigen::Index k = 0; k < n2; ++k) {
      EXPECT_NEAR(f.value()(k), kCamera.project(pc)(k / 2, k % 2), 1e-9);
    }
    EXPECT_NEAR(f.interaction_matrix()(n2, 5), -1.0, 1e-12);  // the image turns at -omega_z
  }
}

// The law through ControlLaw (v = -lambda A^+ b) is the partition of Corke and Hutchinson:
// v_z and omega_z prescribed from the two z features, r_xy the least-squares solution of the
// points' equations with the z motion's share removed.
TEST(PartitionedIbvsFeatures, ControlMatrixGivesThePartitionedLaw) {
  vs::Random r(7);
  const vs::Points3 model = vs::cube(0.1);
  for (int trial = 0; trial < 10; ++trial) {
    vs::PartitionedIbvsFeatures f(kCamera);
    const vs::Points3 pd = vs::transform_points(vs::testing::random_cTo(r), model);
    f.set_desired_from_points(pd);
    f.update_from_points(vs::transform_points(vs::testing::random_cTo(r), model));
    const double lambda = 0.7;
    vs::ControlLaw law{vs::AdaptiveGain(lambda)};
    const vs::Twist v = law.compute(f.control_matrix(), f.control_error()).twist;

    // Explicit: gains from the desired L's diagonal terms, then the 4-column least squares.
    vs::PartitionedIbvsFeatures at_desired(kCamera);
    at_desired.set_desired_from_points(pd);
    at_desired.update_from_points(pd);
    const Eigen::Index n2 = 16;
    const vs::InteractionMatrix& Ld = at_desired.interaction_matrix();
    const double wz = -lambda * f.error()(n2) / Ld(n2, 5);
    const double vz = -lambda * f.error()(n2 + 1) / Ld(n2 + 1, 2);
    const vs::InteractionMatrix& L = f.interaction_matrix();
    Eigen::MatrixXd Jxy(n2, 4);
    Jxy << L.topRows(n2).col(0), L.topRows(n2).col(1), L.topRows(n2).col(3), L.topRows(n2).col(4);
    const Eigen::VectorXd rhs =
        -lambda * f.error().head(n2) - L.topRows(n2).col(2) * vz - L.topRows(n2).col(5) * wz;
    const Eigen::Vector4d rxy = Jxy.colPivHouseholderQr().solve(rhs);
    vs::Twist expected;
    expected << rxy(0), rxy(1), vz, rxy(2), rxy(3), wz;
    EXPECT_LT((v - expected).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + expected.norm())) << trial;
    EXPECT_NEAR(wz, lambda * f.error()(n2), 1e-12);  // omega_z = lambda (theta_z - theta_z*)
  }
}

// ControlLaw::compute_partitioned, the law's fast path on A's block form: the twist, status,
// rank and condition number of compute(A, b), with a saturation and an end effector, on random
// poses of the cube and on the optical-axis rotation of a square (A's J_xy block then has
// zero entries of its own).
TEST(PartitionedIbvsFeatures, ComputePartitionedIsTheLawOnA) {
  vs::Random r(17);
  const vs::Pose eTc = vs::pose(Eigen::Vector3d(0.0, 0.01, 0.1), Eigen::Vector3d(0.1, 0.0, 0.3));
  for (int trial = 0; trial < 40; ++trial) {
    const bool square = trial % 4 == 0;
    const vs::Points3 model = square ? vs::square(0.2) : vs::cube(0.1);
    vs::PartitionedIbvsFeatures f(trial % 2 ? kCamera : kSquare);
    const vs::Pose cdTo = vs::pose(Eigen::Vector3d(0.0, 0.0, 0.6), Eigen::Vector3d::Zero());
    const vs::Pose cTo =
        square ? vs::pose(Eigen::Vector3d(0.0, 0.0, 0.6), Eigen::Vector3d(0.0, 0.0, 0.5 * trial))
               : vs::testing::random_cTo(r);
    f.set_desired_from_points(
        vs::transform_points(square ? cdTo : vs::testing::random_cTo(r), model));
    f.update_from_points(vs::transform_points(cTo, model));
    vs::ControlLaw plain{vs::AdaptiveGain(4.0, 0.4, 30.0)}, block{vs::AdaptiveGain(4.0, 0.4, 30.0)};
    for (vs::ControlLaw* law : {&plain, &block}) {
      law->set_saturation(0.3, 0.5);
      law->set_eTc(eTc);
    }
    const vs::ControlOutput a = plain.compute(f.control_matrix(), f.control_error());
    const vs::ControlOutput b = block.compute_partitioned(f.control_matrix(), f.control_error());
    EXPECT_FALSE(b.used_svd) << trial;
    EXPECT_EQ(b.used_svd, a.used_svd) << trial;
    EXPECT_EQ(b.status, a.status) << trial;
    EXPECT_EQ(b.rank, a.rank) << trial;
    EXPECT_NEAR(b.condition_number, a.condition_number, 1e-13 * a.condition_number) << trial;
    EXPECT_EQ(b.gain, a.gain) << trial;
    EXPECT_EQ(b.saturation_scale == 1.0, a.saturation_scale == 1.0) << trial;
    EXPECT_NEAR(b.saturation_scale, a.saturation_scale, 1e-14) << trial;
    EXPECT_LE((b.twist - a.twist).cwiseAbs().maxCoeff(), 1e-15 * a.twist.cwiseAbs().maxCoeff())
        << trial;
    EXPECT_LE((b.twist_e - a.twist_e).cwiseAbs().maxCoeff(),
              1e-15 * a.twist_e.cwiseAbs().maxCoeff())
        << trial;
  }
  // The same errors as compute.
  vs::PartitionedIbvsFeatures f(kCamera);
  f.set_desired_from_points(vs::transform_points(vs::testing::random_cTo(r), vs::cube(0.1)));
  f.update_from_points(vs::transform_points(vs::testing::random_cTo(r), vs::cube(0.1)));
  vs::ControlLaw law;
  Eigen::VectorXd b = f.control_error();
  EXPECT_THROW(law.compute_partitioned(f.control_matrix(), b.head(17)), std::invalid_argument);
  b(3) = std::nan("");
  EXPECT_THROW(law.compute_partitioned(f.control_matrix(), b), std::invalid_argument);
  vs::InteractionMatrix A = f.control_matrix();
  A(16, 5) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(law.compute_partitioned(A, f.control_error()), std::invalid_argument);
}

namespace {
struct TaskRun {
  double retreat = 0.0;  // largest increase of the target depth along the optical axis (m)
  double final_error = 0.0;
  bool converged = false;
};

// A rotation of `angle` about the optical axis of a square 0.6 m ahead, by `scheme`.
template <class Features>
TaskRun optical_axis_task(double angle, Features f, int steps = 1500) {
  const vs::Points3 model = vs::square(0.2);
  const vs::Pose cdTo = vs::pose(Eigen::Vector3d(0.0, 0.0, 0.6), Eigen::Vector3d::Zero());
  vs::Pose cTo = vs::pose(Eigen::Vector3d(0.0, 0.0, 0.6), Eigen::Vector3d(0.0, 0.0, angle));
  f.set_desired_from_points(vs::transform_points(cdTo, model));
  vs::ControlLaw law(vs::AdaptiveGain(0.5));
  TaskRun run;
  for (int k = 0; k < steps; ++k) {
    f.update_from_points(vs::transform_points(cTo, model));
    vs::ControlOutput out;
    if constexpr (std::is_same_v<Features, vs::PartitionedIbvsFeatures>) {
      out = law.compute(f.control_matrix(), f.control_error());
    } else {
      out = law.compute(f.interaction_matrix(), f.error());
    }
    if (out.status == vs::ControlStatus::kSingular) break;
    cTo = vs::exp_twist(out.twist, 0.04).inverse(Eigen::Isometry) * cTo;
    run.retreat = std::max(run.retreat, cTo.translation().z() - 0.6);
    if (cTo.translation().z() > 10.0) break;  // classic IBVS at 180 degrees: gone
  }
  const vs::Pose dTc = cdTo * cTo.inverse(Eigen::Isometry);
  run.final_error = dTc.translation().norm() + vs::thetau(dTc.linear()).norm();
  run.converged = run.final_error < 1e-6;
  return run;
}
}  // namespace

// The optical-axis rotation tasks (Chaumette 1998; Corke and Hutchinson 2001, Sec. V): classic
// IBVS moves the camera back along its axis (by more than 5 cm from 90 degrees on, without
// bound at 180), the partitioned law does not (v_z follows ln sigma, constant under a pure
// rotation) and converges. Measured (square pixels, lambda = 0.5, dt = 0.04 s): no retreat up
// to 150 degrees; at 170 and 180 degrees the pure rotation is an unstable trajectory of the x-y
// sub-law (rounding errors of 1e-14 grow into a sideways excursion of about 1 cm), and the camera
// moves back by at most 0.35 mm, then forward, before converging.
TEST(PartitionedIbvsFeatures, NoRetreatOnTheOpticalAxisRotationTasks) {
  for (double degrees : {30.0, 60.0, 90.0, 120.0, 150.0, 170.0, 180.0}) {
    const double angle = degrees * M_PI / 180.0;
    const TaskRun partitioned = optical_axis_task(angle, vs::PartitionedIbvsFeatures(kSquare));
    const TaskRun ibvs = optical_axis_task(angle, vs::ImagePointFeatures(kSquare));
    EXPECT_TRUE(partitioned.converged) << degrees << " " << partitioned.final_error;
    EXPECT_LT(partitioned.retreat, degrees < 160.0 ? 1e-5 : 5e-4) << degrees;
    if (degrees >= 90.0) {
      EXPECT_GT(ibvs.retreat, 0.05) << degrees;
    }
    EXPECT_GT(ibvs.retreat, 20.0 * partitioned.retreat + 1e-3) << degrees;
  }
}

TEST(PartitionedIbvsFeatures, DegenerateAndBadInput) {
  vs::Points3 line(3, 3);
  line << 0.0, 0.0, 0.0, 0.05, 0.0, 0.0, 0.1, 0.0, 0.0;  // collinear: no polygon
  const vs::Pose dTo = vs::pose(Eigen::Vector3d(0, 0, 0.5), Eigen::Vector3d(0.1, 0.2, 0.0));
  vs::PartitionedIbvsFeatures f(kCamera);
  EXPECT_THROW(f.set_desired_from_points(vs::transform_points(dTo, line)), vs::DegenerateFeature);
  const vs::Points3 model = vs::square(0.1);
  const vs::Points3 pd = vs::transform_points(dTo, model);
  EXPECT_THROW(f.update_from_points(pd), std::invalid_argument);  // no desired
  f.set_desired_from_points(pd);
  vs::Points3 flat = pd;
  flat.col(1).setZero();  // on a plane through the camera centre: one image line
  EXPECT_THROW(f.update_from_points(flat), vs::DegenerateFeature);
  EXPECT_THROW(f.update(kCamera.project(pd).topRows(3), pd.col(2).head(3)), std::invalid_argument);
  Eigen::VectorXd z = pd.col(2);
  z(0) = 0.0;
  EXPECT_THROW(f.update(kCamera.project(pd), z), std::invalid_argument);
  f.update_from_points(pd);
  EXPECT_LT(f.error().cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(f.control_error().cwiseAbs().maxCoeff(), 1e-12);
}
