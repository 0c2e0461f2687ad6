// Discrete image moments (Tahri and Chaumette 2005): values against a direct computation of the
// moments (the paper's asymmetric invariants and the invariants and orientations for symmetric
// objects), the coplanar (plane) form equal to the per-point one and L of both forms against
// central finite differences for every orientation and invariant choice, the block-triangular L
// at a desired pose with the target plane parallel to the image plane (asymmetric and symmetric
// targets), the data's choices, the full-turn alpha, closed loops, and the degenerate point
// sets. The generic properties: the typed suite (test_feature_families.cpp).

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "servo_test_support.hpp"
#include "visualservo/control/control_law.hpp"
#include "visualservo/features/angle_error.hpp"
#include "visualservo/features/point_moment_features.hpp"
#include "visualservo/geometry/exp_twist.hpp"
#include "visualservo/geometry/rotation.hpp"
#include "visualservo/geometry/targets.hpp"

namespace vs = visualservo;

namespace {
const vs::Camera kCamera(800.0, 780.0, 320.0, 240.0, 2.0, 640, 480);

// A planar target (z = 0) without symmetry, 4 points centred on their centroid.
vs::Points3 planar_target() {
  vs::Points3 p(4, 3);
  p << -0.05, -0.03, 0.0, 0.07, -0.03, 0.0, 0.04, 0.04, 0.0, -0.02, 0.05, 0.0;
  p.rowwise() -= p.colwise().mean();
  return p;
}

// A regular polygon of `sides` corners on a circle of radius r (z = 0).
vs::Points3 regular_polygon(int sides, double r) {
  vs::Points3 p(sides, 3);
  for (int k = 0; k < sides; ++k) {
    const double t = 2.0 * M_PI * k / sides + 0.3;
    p.row(k) << r * std::cos(t), r * std::sin(t), 0.0;
  }
  return p;
}

// A rectangle 0.2 x 0.12 m (z = 0): centrally symmetric, anisotropic second-order moments.
vs::Points3 rectangle() {
  vs::Points3 p(4, 3);
  p << -0.1, -0.06, 0.0, 0.1, -0.06, 0.0, 0.1, 0.06, 0.0, -0.1, 0.06, 0.0;
  return p;
}

constexpr vs::MomentOrientation kOrientations[] = {vs::MomentOrientation::kSecondOrder,
                                                   vs::MomentOrientation::kThirdOrder,
                                                   vs::MomentOrientation::kFourthOrder};
constexpr vs::MomentInvariants kInvariants[] = {vs::MomentInvariants::kAsymmetric,
                                                vs::MomentInvariants::kSymmetric};

double mu(const vs::Points2& xy, int p, int q) {
  const Eigen::RowVector2d g = xy.colwise().mean();
  double m = 0.0;
  for (Eigen::Index k = 0; k < xy.rows(); ++k) {
    m += std::pow(xy(k, 0) - g(0), p) * std::pow(xy(k, 1) - g(1), q);
  }
  return m;
}
}  // namespace

TEST(PointMomentFeatures, ValuesFromTheMoments) {
  vs::Random r(8);
  const vs::Points3 model = vs::cube(0.1);
  for (int trial = 0; trial < 10; ++trial) {
    const vs::Points3 pd = vs::transform_points(vs::testing::random_cTo(r), model);
    const vs::Points3 pc = vs::transform_points(vs::testing::random_cTo(r), model);
    vs::PointMomentFeatures f(kCamera, vs::MomentOrientation::kSecondOrder,
                              vs::MomentInvariants::kAsymmetric);
    f.set_desired_from_points(pd);
    f.update_from_points(pc);
    const vs::Points2 xy = kCamera.normalize(kCamera.project(pc));
    const vs::Points2 xy_d = kCamera.normalize(kCamera.project(pd));
    const double a = mu(xy, 2, 0) + mu(xy, 0, 2), a_d = mu(xy_d, 2, 0) + mu(xy_d, 0, 2);
    const double zd = pd.col(2).mean(), an = zd * std::sqrt(a_d / a);
    const Eigen::RowVector2d g = xy.colwise().mean();
    const double I1 = std::pow(mu(xy, 2, 0) - mu(xy, 0, 2), 2) + 4 * std::pow(mu(xy, 1, 1), 2);
    const double I2 =
        std::pow(mu(xy, 0, 3) - 3 * mu(xy, 2, 1), 2) + std::pow(mu(xy, 3, 0) - 3 * mu(xy, 1, 2), 2);
    Eigen::VectorXd s(5);
    s << an * g(0), an * g(1), an, I1 / (a * a), I2 / (a * a * a);
    EXPECT_LT((f.value().head(5) - s).cwiseAbs().maxCoeff(), 1e-12) << trial;
    // alpha: the principal axis, on the branch (alpha or alpha + pi) of the full turn.
    const double alpha = 0.5 * std::atan2(2 * mu(xy, 1, 1), mu(xy, 2, 0) - mu(xy, 0, 2));
    EXPECT_NEAR(vs::wrap_angle_period(f.value()(5) - alpha, M_PI), 0.0, 1e-12) << trial;
    EXPECT_NEAR(f.desired()(2), zd, 1e-12);  // a_n* = Z*
    EXPECT_LE(std::abs(f.error()(5)), 0.5 * f.alpha_period());
  }
}

// The symmetric invariants S = w exp(-i k alpha) / a^(3/2) (w = c_30, or c_21 with the
// orientation c_30) and the orientation
// alpha = arg(o) / h (o = c_20, c_30, c_40), from the centred moments mu_pq computed directly.
TEST(PointMomentFeatures, SymmetricValuesFromTheMoments) {
  vs::Random r(9);
  using C = std::complex<double>;
  for (const vs::Points3& model : {vs::cube(0.1), vs::tetrahedron(0.1), vs::square(0.2)}) {
    for (const vs::MomentOrientation orientation : kOrientations) {
      for (int trial = 0; trial < 4; ++trial) {
        const vs::Points3 pd = vs::transform_points(vs::testing::random_cTo(r), model);
        const vs::Points3 pc = vs::transform_points(vs::testing::random_cTo(r), model);
        vs::PointMomentFeatures f(kCamera, orientation, vs::MomentInvariants::kSymmetric);
        f.set_desired_from_points(pd);
        f.update_from_points(pc);
        EXPECT_EQ(f.orientation(), orientation);
        EXPECT_EQ(f.invariants(), vs::MomentInvariants::kSymmetric);
        const vs::Points2 xy = kCamera.normalize(kCamera.project(pc));
        const double a = mu(xy, 2, 0) + mu(xy, 0, 2);
        const C c20(mu(xy, 2, 0) - mu(xy, 0, 2), 2 * mu(xy, 1, 1));
        const C c30(mu(xy, 3, 0) - 3 * mu(xy, 1, 2), 3 * mu(xy, 2, 1) - mu(xy, 0, 3));
        const C c40(mu(xy, 4, 0) - 6 * mu(xy, 2, 2) + mu(xy, 0, 4),
                    4 * mu(xy, 3, 1) - 4 * mu(xy, 1, 3));
        const int h = orientation == vs::MomentOrientation::kSecondOrder  ? 2
                      : orientation == vs::MomentOrientation::kThirdOrder ? 3
                                                                          : 4;
        const C o = h == 2 ? c20 : h == 3 ? c30 : c40;
        const double alpha = f.value()(5);
        EXPECT_NEAR(vs::wrap_angle_period(alpha - std::arg(o) / h, 2 * M_PI / h), 0.0, 1e-12);
        EXPECT_NEAR(f.alpha_period(), f.full_turn() ? 2 * M_PI : 2 * M_PI / h, 1e-15);
        const C c21(mu(xy, 3, 0) + mu(xy, 1, 2), mu(xy, 2, 1) + mu(xy, 0, 3));
        const C w = h == 3 ? c21 : c30;
        const int k = h == 3 ? (f.full_turn() ? 1 : 0) : (f.full_turn() ? 3 : 4);
        const C S = w * std::polar(1.0, -k * alpha) / std::pow(a, 1.5);
        EXPECT_NEAR(f.value()(3), S.real(), 1e-12);
        EXPECT_NEAR(f.value()(4), S.imag(), 1e-12);
      }
    }
  }
}

// L of the per-point (non-coplanar) form and of the plane (coplanar) form against central
// finite differences, for every orientation and invariant choice, on a planar target without
// symmetry, the square and the rectangle.
TEST(PointMomentFeatures, InteractionMatchesFiniteDifferencesForEveryChoice) {
  vs::Random r(12);
  for (const vs::Points3& model : {planar_target(), vs::square(0.2), rectangle()}) {
    for (const vs::MomentOrientation orientation : kOrientations) {
      for (const vs::MomentInvariants invariants : kInvariants) {
        for (int trial = 0; trial < 3; ++trial) {
          const vs::Pose cTo = vs::testing::random_cTo(r, 1.0);
          const vs::Pose dTo = vs::testing::random_cTo(r, 1.0);
          const auto with_desired = [&] {
            vs::PointMomentFeatures f(kCamera, orientation, invariants);
            f.set_desired_from_points(vs::transform_points(dTo, model));
            return f;
          };
          const auto per_point = [&](const vs::Pose& T) {
            vs::PointMomentFeatures g = with_desired();
            g.update_from_points(vs::transform_points(T, model));
            return Eigen::VectorXd(g.error());
          };
          const auto coplanar = [&](const vs::Pose& T) {
            vs::PointMomentFeatures g = with_desired();
            g.update_with_plane(kCamera.project(vs::transform_points(T, model)),
                                vs::plane_inverse_depth(T.translation(), T.linear().col(2)));
            return Eigen::VectorXd(g.error());
          };
          vs::PointMomentFeatures f = with_desired();
          f.update_from_points(vs::transform_points(cTo, model));
          vs::PointMomentFeatures p = with_desired();
          p.update_with_plane(kCamera.project(vs::transform_points(cTo, model)),
                              vs::plane_inverse_depth(cTo.translation(), cTo.linear().col(2)));
          for (int twist = 0; twist < 2; ++twist) {
            const vs::Twist xi = vs::testing::random_twist(r);
            EXPECT_LT(vs::testing::fd_mismatch(per_point, f.interaction_matrix(), cTo, xi, 1e-6),
                      1e-6);
            EXPECT_LT(vs::testing::fd_mismatch(coplanar, p.interaction_matrix(), cTo, xi, 1e-6),
                      1e-6);
          }
        }
      }
    }
  }
}

// The data's choices (header): the paper's features for a set without symmetry, c_40 and S for
// the square, c_20 and S for the rectangle, c_30 and S for the equilateral triangle, c_40 and S
// for the tetrahedron; the full turn only without central symmetry.
TEST(PointMomentFeatures, TheDataChooseTheOrientationAndTheInvariants) {
  const vs::Pose front = vs::pose(Eigen::Vector3d(0.0, 0.0, 0.6), Eigen::Vector3d::Zero());
  const vs::Camera square_pixels(800.0, 800.0, 320.0, 240.0, 0.0, 640, 480);
  struct Case {
    vs::Points3 model;
    vs::MomentOrientation orientation;
    vs::MomentInvariants invariants;
    bool full_turn;
  };
  using O = vs::MomentOrientation;
  using I = vs::MomentInvariants;
  for (const Case& c : {Case{planar_target(), O::kSecondOrder, I::kAsymmetric, true},
                        Case{vs::square(0.2), O::kFourthOrder, I::kSymmetric, false},
                        Case{rectangle(), O::kSecondOrder, I::kSymmetric, false},
                        Case{regular_polygon(3, 0.1), O::kThirdOrder, I::kSymmetric, false},
                        Case{vs::tetrahedron(0.1), O::kFourthOrder, I::kSymmetric, false}}) {
    vs::PointMomentFeatures f(square_pixels);
    EXPECT_EQ(f.orientation(), O::kAuto);
    f.set_desired_from_points(vs::transform_points(front, c.model));
    EXPECT_EQ(f.orientation(), c.orientation) << c.model;
    EXPECT_EQ(f.invariants(), c.invariants) << c.model;
    EXPECT_EQ(f.full_turn(), c.full_turn) << c.model;
  }
  // A set option wins over the data.
  vs::PointMomentFeatures f(square_pixels, O::kFourthOrder, I::kAsymmetric);
  f.set_desired_from_points(vs::transform_points(front, planar_target()));
  EXPECT_EQ(f.orientation(), O::kFourthOrder);
  EXPECT_EQ(f.invariants(), I::kAsymmetric);
  EXPECT_NE(f.repr().find("orientation='fourth', invariants='asymmetric'"), std::string::npos)
      << f.repr();
  EXPECT_EQ(vs::enum_from_name<O>("third"), O::kThirdOrder);
  EXPECT_THROW(vs::enum_from_name<I>("round"), std::invalid_argument);
}

// A target's symmetry is one of s: the square turned by 90 degrees about the optical axis, or
// the tetrahedron by 180, gives the same point set, so the same s (e = 0). Without central
// symmetry alpha is a full-turn angle: the half turn of the planar target is seen (e_alpha = pi)
// where the principal axis alone (modulo pi) would not see it.
TEST(PointMomentFeatures, SymmetriesAndTheFullTurn) {
  const vs::Camera square_pixels(800.0, 800.0, 320.0, 240.0, 0.0, 640, 480);
  const vs::Pose front = vs::pose(Eigen::Vector3d(0.0, 0.0, 0.6), Eigen::Vector3d::Zero());
  for (const auto& [model, angle] :
       {std::pair{vs::square(0.2), M_PI / 2}, std::pair{vs::tetrahedron(0.1), M_PI}}) {
    vs::PointMomentFeatures f(square_pixels);
    f.set_desired_from_points(vs::transform_points(front, model));
    f.update_from_points(vs::transform_points(
        vs::pose(Eigen::Vector3d(0.0, 0.0, 0.6), Eigen::Vector3d(0.0, 0.0, angle)), model));
    EXPECT_LT(f.error().cwiseAbs().maxCoeff(), 1e-12);
  }
  vs::PointMomentFeatures f(square_pixels);
  f.set_desired_from_points(vs::transform_points(front, planar_target()));
  ASSERT_TRUE(f.full_turn());
  EXPECT_NEAR(f.alpha_period(), 2 * M_PI, 1e-15);
  for (double turn : {M_PI - 0.2, -M_PI + 0.2, 0.4, 2.0}) {
    f.update_from_points(vs::transform_points(
        vs::pose(Eigen::Vector3d(0.0, 0.0, 0.6), Eigen::Vector3d(0.0, 0.0, turn)),
        planar_target()));
    EXPECT_NEAR(f.error()(5), turn, 1e-12) << turn;  // the object and alpha turn alike
  }
}

// The coplanar form of Tahri and Chaumette: the depths from 1/Z = A x + B y + C.
TEST(PointMomentFeatures, PlaneFormEqualsPerPointDepths) {
  vs::Random r(10);
  const vs::Points3 model = planar_target();
  for (int trial = 0; trial < 10; ++trial) {
    const vs::Pose cTo = vs::testing::random_cTo(r, 1.0);
    const vs::Points3 pc = vs::transform_points(cTo, model);
    vs::PointMomentFeatures a(kCamera), b(kCamera);
    for (auto* f : {&a, &b}) f->set_desired_from_points(vs::transform_points(cTo, model));
    a.update_from_points(pc);
    const Eigen::Vector3d plane =
        vs::plane_inverse_depth(cTo.translation(), cTo.linear().col(2));  // z_o = 0
    b.update_with_plane(kCamera.project(pc), plane);
    EXPECT_LT((a.value() - b.value()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((a.interaction_matrix() - b.interaction_matrix()).cwiseAbs().maxCoeff(), 1e-9);
  }
  vs::PointMomentFeatures f(kCamera);
  f.set_desired_from_points(vs::transform_points(
      vs::pose(Eigen::Vector3d(0, 0, 0.5), Eigen::Vector3d(0.1, 0, 0)), model));
  EXPECT_THROW(f.update_with_plane(
                   kCamera.project(vs::transform_points(
                       vs::pose(Eigen::Vector3d(0, 0, 0.5), Eigen::Vector3d::Zero()), model)),
                   Eigen::Vector3d(0.0, 0.0, -2.0)),
               std::invalid_argument);  // behind the camera
  EXPECT_THROW(vs::plane_inverse_depth(Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 0, 1)),
               std::invalid_argument);  // through the camera centre
}

namespace {
// At the desired pose of a plane parallel to the image plane (Tahri and Chaumette 2005): L's
// first three columns are [-I_3; 0] and its last (y_n, -x_n, 0, 0, 0, -1).
void expect_translation_and_omega_z_columns(const vs::PointMomentFeatures& f) {
  const vs::InteractionMatrix& L = f.interaction_matrix();
  Eigen::Matrix<double, 6, 3> left = Eigen::Matrix<double, 6, 3>::Zero();
  left.topRows<3>() = -Eigen::Matrix3d::Identity();
  EXPECT_LT((L.leftCols<3>() - left).cwiseAbs().maxCoeff(), 1e-12);
  vs::Vector6d last;
  last << f.value()(1), -f.value()(0), 0.0, 0.0, 0.0, -1.0;
  EXPECT_LT((L.col(5) - last).cwiseAbs().maxCoeff(), 1e-12);
}
}  // namespace

// Tahri and Chaumette 2005: for a target plane parallel to the image plane, x_n, y_n, a_n move
// as -v_x, -v_y, -v_z and P_x, P_y, alpha not at all with v; omega_z turns (x_n, y_n) and alpha
// only. L is then block-triangular, [[-I, B], [0, C]], with C invertible.
TEST(PointMomentFeatures, NearlyDiagonalAtTheDesiredPoseForAParallelPlane) {
  const vs::Points3 model = planar_target();
  for (const Eigen::Vector3d& t :
       {Eigen::Vector3d(0.0, 0.0, 0.6), Eigen::Vector3d(0.04, -0.03, 0.5),
        Eigen::Vector3d(-0.1, 0.05, 0.8)}) {
    for (double psi : {0.0, 0.7, -2.0}) {
      const vs::Pose cdTo = vs::pose(t, Eigen::Vector3d(0.0, 0.0, psi));
      vs::PointMomentFeatures f(kCamera);
      const vs::Points3 pd = vs::transform_points(cdTo, model);
      f.set_desired_from_points(pd);
      f.update_from_points(pd);
      const vs::InteractionMatrix& L = f.interaction_matrix();
      expect_translation_and_omega_z_columns(f);
      EXPECT_NEAR(f.value()(2), t.z(), 1e-12);  // a_n = Z*
      const Eigen::Matrix2d C = L.block<2, 2>(3, 3);
      EXPECT_GT(std::abs(C.determinant()), 1e-6 * C.squaredNorm());
      EXPECT_LT(f.error().cwiseAbs().maxCoeff(), 1e-15);
    }
  }
}

// The same block-triangular L for the symmetric targets (auto choices): the square (c_40, S),
// the rectangle (c_20, S), the equilateral triangle (c_30, S from c_21). S* = 0 (the symmetry
// cancels w): omega_z moves neither s_4 nor s_5.
TEST(PointMomentFeatures, NearlyDiagonalAtTheDesiredPoseForSymmetricTargets) {
  const vs::Camera square_pixels(800.0, 800.0, 320.0, 240.0, 0.0, 640, 480);
  for (const vs::Points3& model : {vs::square(0.2), rectangle(), regular_polygon(3, 0.1)}) {
    for (const Eigen::Vector3d& t :
         {Eigen::Vector3d(0.0, 0.0, 0.6), Eigen::Vector3d(0.04, -0.03, 0.5),
          Eigen::Vector3d(-0.1, 0.05, 0.8)}) {
      for (double psi : {0.0, 0.7, -2.0}) {
        const vs::Pose cdTo = vs::pose(t, Eigen::Vector3d(0.0, 0.0, psi));
        vs::PointMomentFeatures f(square_pixels);
        const vs::Points3 pd = vs::transform_points(cdTo, model);
        f.set_desired_from_points(pd);
        f.update_with_plane(square_pixels.project(pd),
                            vs::plane_inverse_depth(cdTo.translation(), cdTo.linear().col(2)));
        EXPECT_EQ(f.invariants(), vs::MomentInvariants::kSymmetric);
        const vs::InteractionMatrix& L = f.interaction_matrix();
        expect_translation_and_omega_z_columns(f);
        // C invertible; for the target centred on the optical axis, c times a rotation (or
        // reflection): equal singular values.
        const Eigen::JacobiSVD<Eigen::Matrix2d> svd(L.block<2, 2>(3, 3));
        EXPECT_GT(svd.singularValues()(1), 1e-3);
        if (t.head<2>().isZero()) {
          EXPECT_NEAR(svd.singularValues()(1), svd.singularValues()(0), 1e-12);
        }
        EXPECT_LT(f.error().cwiseAbs().maxCoeff(), 1e-15);
      }
    }
  }
}

namespace {
// The closed loop (lambda = 0.5, dt = 0.04 s, 60 s) from cTo to the planar target 0.6 m ahead;
// returns the final error norm and the final pose error (translation + rotation angle).
std::pair<double, double> moment_servo(vs::Pose cTo, const vs::Points3& model = planar_target()) {
  const vs::Pose cdTo = vs::pose(Eigen::Vector3d(0.0, 0.0, 0.6), Eigen::Vector3d::Zero());
  vs::PointMomentFeatures f(kCamera);
  f.set_desired_from_points(vs::transform_points(cdTo, model));
  vs::ControlLaw law(vs::AdaptiveGain(0.5));
  for (int k = 0; k < 1500; ++k) {
    f.update_from_points(vs::transform_points(cTo, model));
    const vs::ControlOutput& out = law.compute(f.interaction_matrix(), f.error());
    EXPECT_NE(out.status, vs::ControlStatus::kSingular);
    cTo = vs::exp_twist(out.twist, 0.04).inverse(Eigen::Isometry) * cTo;
  }
  const vs::Pose dTc = cdTo * cTo.inverse(Eigen::Isometry);
  return {f.error().norm(), dTc.translation().norm() + vs::thetau(dTc.linear()).norm()};
}
}  // namespace

// Closed loop from displacements with rotations about every axis: converges.
TEST(PointMomentFeatures, ServoConvergesOnAPlanarTarget) {
  for (const auto& [t, thetau] :
       {std::pair{Eigen::Vector3d(0.03, -0.02, 0.7), Eigen::Vector3d(0.1, -0.08, 0.5)},
        std::pair{Eigen::Vector3d(0.05, -0.04, 0.75), Eigen::Vector3d(0.2, -0.15, 0.8)}}) {
    const auto [e, pose_error] = moment_servo(vs::pose(t, thetau));
    EXPECT_LT(e, 1e-10);
    EXPECT_LT(pose_error, 1e-8);
  }
}

// The half turn about the optical axis of the target without symmetry: the full-turn alpha sees
// it and the loop converges (with alpha modulo pi it stalled, e_alpha = 0).
TEST(PointMomentFeatures, ServoConvergesOnTheHalfTurn) {
  const auto [e, pose_error] =
      moment_servo(vs::pose(Eigen::Vector3d(0.0, 0.0, 0.6), Eigen::Vector3d(0.0, 0.0, M_PI)));
  EXPECT_LT(e, 1e-10);
  EXPECT_LT(pose_error, 1e-8);
}

// The square with the invariants for symmetric objects (c_40, S): converges from rotations about
// every axis (less than 45 degrees about the optical axis, the half period of its alpha).
TEST(PointMomentFeatures, ServoConvergesOnTheSquare) {
  for (const auto& [t, thetau] :
       {std::pair{Eigen::Vector3d(0.03, -0.02, 0.7), Eigen::Vector3d(0.1, -0.08, 0.5)},
        std::pair{Eigen::Vector3d(-0.04, 0.03, 0.8), Eigen::Vector3d(-0.25, 0.2, -0.6)}}) {
    const auto [e, pose_error] = moment_servo(vs::pose(t, thetau), vs::square(0.2));
    EXPECT_LT(e, 1e-10);
    EXPECT_LT(pose_error, 1e-8);
  }
}

// Six features of eight point coordinates: s = s* does not determine the pose globally. From
// a tilt of 0.3 rad about the y axis the loop converges (e below 1e-13) to a pose 3.8 cm and
// 3.7 degrees away from the desired one: another pose with the same six moments of this target
// (measured; with other 4- and 5-point targets such aliases appear from tilts of 0.1 rad).
TEST(PointMomentFeatures, ZeroErrorAtAnotherPoseFromATilt) {
  const auto [e, pose_error] =
      moment_servo(vs::pose(Eigen::Vector3d(0.0, 0.0, 0.6), Eigen::Vector3d(0.0, 0.3, 0.0)));
  EXPECT_LT(e, 1e-10);
  EXPECT_GT(pose_error, 0.05);
}

TEST(PointMomentFeatures, DegenerateSetsAndBadInput) {
  const vs::Pose front = vs::pose(Eigen::Vector3d(0, 0, 0.5), Eigen::Vector3d::Zero());
  vs::PointMomentFeatures f(kCamera);
  // A square seen fronto-parallel: isotropic second-order moments, no orientation from c_20
  // (the orientation set to "second"; the data would choose c_40).
  const vs::Camera square_pixels(800.0, 800.0, 320.0, 240.0, 0.0, 640, 480);
  vs::PointMomentFeatures g(square_pixels, vs::MomentOrientation::kSecondOrder);
  try {
    g.set_desired_from_points(vs::transform_points(front, vs::square(0.1)));
    FAIL() << "no exception";
  } catch (const vs::DegenerateFeature& e) {
    EXPECT_NE(std::string(e.what()).find("alpha"), std::string::npos) << e.what();
  }
  // A regular pentagon: c_20 = c_30 = c_40 = 0, no orientation from moments up to order 4.
  vs::PointMomentFeatures pentagon(square_pixels);
  try {
    pentagon.set_desired_from_points(vs::transform_points(front, regular_polygon(5, 0.1)));
    FAIL() << "no exception";
  } catch (const vs::DegenerateFeature& e) {
    EXPECT_NE(std::string(e.what()).find("no orientation"), std::string::npos) << e.what();
  }
  // During a run: the orientation moment c_30 (set) vanishes for the rectangle, centrally
  // symmetric: the update throws DegenerateFeature and leaves no value, never NaN.
  const vs::Points3 symmetric = vs::transform_points(front, rectangle());
  vs::PointMomentFeatures third(square_pixels, vs::MomentOrientation::kThirdOrder);
  third.set_desired_from_points(vs::transform_points(front, planar_target()));
  EXPECT_THROW(third.update_from_points(symmetric), vs::DegenerateFeature);  // c_30 = 0
  EXPECT_FALSE(third.has_value());
  EXPECT_TRUE(third.value().allFinite() && third.interaction_matrix().allFinite());
  vs::Points3 same(3, 3);
  same << 0.0, 0.0, 0.5, 0.0, 0.0, 0.5, 0.0, 0.0, 0.5;
  EXPECT_THROW(f.set_desired_from_points(same), vs::DegenerateFeature);  // coincident
  const vs::Points3 pd = vs::transform_points(front, planar_target());
  EXPECT_THROW(f.update_from_points(pd), std::invalid_argument);  // no desired
  f.set_desired_from_points(pd);
  EXPECT_THROW(f.update(kCamera.project(pd).topRows(3), pd.col(2).head(3)), std::invalid_argument);
  vs::Points2 bad = kCamera.project(pd);
  bad(1, 1) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(f.update(bad, pd.col(2)), std::invalid_argument);
}
