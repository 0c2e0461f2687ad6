// Polar image points (rho, theta): values against the normalized coordinates, the 180-degree
// rotation about the optical axis as a pure rotation, and the principal-point degeneracy. Eq. (6)
// of Corke, Spindler and Chaumette 2009 against central finite differences, zeros before the
// first update, no allocation per update and bad input: the typed suite
// (test_feature_families.cpp).

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include "servo_test_support.hpp"
#include "visualservo/control/control_law.hpp"
#include "visualservo/features/image_point_features.hpp"
#include "visualservo/features/polar_point_features.hpp"
#include "visualservo/geometry/exp_twist.hpp"
#include "visualservo/geometry/rotation.hpp"
#include "visualservo/geometry/targets.hpp"

namespace vs = visualservo;

namespace {
const vs::Camera kCamera(800.0, 780.0, 320.0, 240.0, 2.0, 640, 480);
}

TEST(PolarPointFeatures, ValuesAndInteractionChoices) {
  const vs::Points3 model = vs::cube(0.1);
  const vs::Pose dTo = vs::pose(Eigen::Vector3d(0.01, 0.02, 0.5), Eigen::Vector3d(0.1, 0.2, 0.3));
  const vs::Pose cTo = vs::pose(Eigen::Vector3d(0.05, 0.0, 0.7), Eigen::Vector3d(0.0, 0.3, 2.9));
  const vs::Points3 pd = vs::transform_points(dTo, model), pc = vs::transform_points(cTo, model);
  vs::PolarPointFeatures cur(kCamera), des(kCamera, vs::InteractionChoice::kDesired);
  for (auto* f : {&cur, &des}) {
    f->set_desired_from_points(pd);
    f->update(kCamera.project(pc), pc.col(2));
  }
  const vs::Points2 xy = kCamera.normalize(kCamera.project(pc));
  const vs::Points2 xy_d = kCamera.normalize(kCamera.project(pd));
  for (Eigen::Index i = 0; i < model.rows(); ++i) {
    const double rho = std::sqrt(xy(i, 0) * xy(i, 0) + xy(i, 1) * xy(i, 1));
    EXPECT_NEAR(cur.value()(2 * i), rho, 1e-12);
    EXPECT_NEAR(std::cos(cur.value()(2 * i + 1)) * rho, xy(i, 0), 1e-12);
    EXPECT_NEAR(std::sin(cur.value()(2 * i + 1)) * rho, xy(i, 1), 1e-12);
    // The angular error is a difference on the circle, within pi of the others.
    const double d = std::atan2(xy(i, 1), xy(i, 0)) - std::atan2(xy_d(i, 1), xy_d(i, 0));
    EXPECT_NEAR(std::cos(cur.error()(2 * i + 1)), std::cos(d), 1e-12);
    EXPECT_NEAR(std::sin(cur.error()(2 * i + 1)), std::sin(d), 1e-12);
    EXPECT_LT(std::abs(cur.error()(2 * i + 1) - cur.error()(1)), M_PI);
    const double rho_d = std::hypot(xy_d(i, 0), xy_d(i, 1));
    const Eigen::Matrix<double, 2, 6> Ld =
        vs::polar_point_interaction(rho_d, std::atan2(xy_d(i, 1), xy_d(i, 0)), pd(i, 2));
    EXPECT_LT((des.interaction_matrix().middleRows<2>(2 * i) - Ld).cwiseAbs().maxCoeff(), 1e-12);
    // omega_z moves only the angles, at -1.
    EXPECT_DOUBLE_EQ(cur.interaction_matrix()(2 * i, 5), 0.0);
    EXPECT_DOUBLE_EQ(cur.interaction_matrix()(2 * i + 1, 5), -1.0);
  }
}

// The angular errors against their definition (docs/conventions.md): the representatives of
// theta_i - theta_i* within pi of their circular mean arg sum exp(i (theta_i - theta_i*)),
// computed here with std::complex; small rotations about the optical axis (every difference
// within pi / 2: e_i is the difference itself) and large ones (the mean is needed).
TEST(PolarPointFeatures, AngularErrorsAreTheBranchWithinPiOfTheirCircularMean) {
  const vs::Points3 model = vs::cube(0.1);
  const vs::Pose dTo = vs::pose(Eigen::Vector3d(0.01, 0.02, 0.5), Eigen::Vector3d(0.1, 0.2, 0.3));
  const vs::Points3 pd = vs::transform_points(dTo, model);
  vs::PolarPointFeatures f(kCamera);
  f.set_desired_from_points(pd);
  for (const double turn : {0.0, 0.05, -0.4, 1.2, 1.6, 2.5, -3.0, 3.1, M_PI}) {
    for (const double tilt : {0.0, 0.3}) {
      const vs::Pose cTo = vs::compose(
          vs::pose(Eigen::Vector3d(0.0, 0.0, 0.1), Eigen::Vector3d(tilt, 0.0, turn)), dTo);
      const vs::Points3 pc = vs::transform_points(cTo, model);
      f.update_from_points(pc);
      std::complex<double> sum(0.0, 0.0);
      std::vector<double> d(static_cast<std::size_t>(model.rows()));
      for (Eigen::Index i = 0; i < model.rows(); ++i) {
        d[i] = f.value()(2 * i + 1) - f.desired()(2 * i + 1);
        sum += std::polar(1.0, d[i]);
      }
      const double mean = std::arg(sum);
      bool small = true;
      for (Eigen::Index i = 0; i < model.rows(); ++i) {
        const double e = f.error()(2 * i + 1);
        EXPECT_LT(std::abs(e - mean), M_PI) << "turn " << turn << ", point " << i;
        EXPECT_NEAR(std::remainder(e - d[i], 2.0 * M_PI), 0.0, 1e-12);
        small = small && std::abs(d[i]) < M_PI / 2;
      }
      if (small) {  // e_i = theta_i - theta_i* exactly
        for (Eigen::Index i = 0; i < model.rows(); ++i) EXPECT_EQ(f.error()(2 * i + 1), d[i]);
      }
    }
  }
}

// Chaumette's (1998) half turn about the optical axis: classic IBVS only retreats (see
// test_image_point_features.cpp); with polar points the error lies in the span of the omega_z
// column of L, so the camera turns in place and converges by a pure rotation.
TEST(PolarPointFeatures, HalfTurnAboutTheOpticalAxisConvergesByAPureRotation) {
  const vs::Camera cam(800.0, 800.0, 320.0, 240.0, 0.0, 640, 480);
  const vs::Points3 model = vs::square(0.2);
  const vs::Pose cdTo = vs::pose(Eigen::Vector3d(0.0, 0.0, 0.6), Eigen::Vector3d::Zero());
  for (double angle : {M_PI, 0.75 * M_PI, -0.9 * M_PI}) {
    vs::Pose cTo = vs::pose(Eigen::Vector3d(0.0, 0.0, 0.6), Eigen::Vector3d(0.0, 0.0, angle));
    vs::PolarPointFeatures f(cam);
    f.set_desired_from_points(vs::transform_points(cdTo, model));
    vs::ControlLaw law(vs::AdaptiveGain(0.5));
    const double dt = 0.04;
    double max_translation = 0.0, max_off_axis = 0.0;
    for (int k = 0; k < 1500; ++k) {
      f.update_from_points(vs::transform_points(cTo, model));
      const vs::ControlOutput& out = law.compute(f.interaction_matrix(), f.error());
      ASSERT_EQ(out.status, vs::ControlStatus::kOk) << angle << " step " << k;
      max_off_axis = std::max(max_off_axis, out.twist.head<5>().cwiseAbs().maxCoeff());
      cTo = vs::exp_twist(out.twist, dt).inverse(Eigen::Isometry) * cTo;
      max_translation = std::max(max_translation, (cTo.translation() - cdTo.translation()).norm());
    }
    EXPECT_LT(max_translation, 1e-9) << angle;  // the camera never leaves its place
    EXPECT_LT(max_off_axis, 1e-9) << angle;     // omega_z only
    const Eigen::Vector3d thetau = vs::thetau((cdTo * cTo.inverse(Eigen::Isometry)).linear());
    EXPECT_LT(thetau.norm(), 1e-9) << angle;  // converged: exp(-0.5 * 60) of pi
  }
}

TEST(PolarPointFeatures, PointAtThePrincipalPointIsAValueError) {
  vs::Points3 model = vs::square(0.1, true);  // its centre on the optical axis
  const vs::Points3 pd =
      vs::transform_points(vs::pose(Eigen::Vector3d(0, 0, 0.5), Eigen::Vector3d::Zero()), model);
  const vs::Camera cam(800.0, 800.0, 320.0, 240.0, 0.0, 640, 480);
  vs::PolarPointFeatures f(cam);
  EXPECT_THROW(f.set_desired_from_points(pd), vs::DegenerateFeature);
  const vs::Points3 off =
      vs::transform_points(vs::pose(Eigen::Vector3d(0.03, 0, 0.5), Eigen::Vector3d::Zero()), model);
  f.set_desired_from_points(off);
  try {
    f.update_from_points(pd);
    FAIL() << "no exception";
  } catch (const vs::DegenerateFeature& e) {
    EXPECT_NE(std::string(e.what()).find("principal point"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(f.value().allFinite());
}

TEST(PolarPointFeatures, RejectsBadInput) {
  const vs::Points3 model = vs::square(0.1);
  const vs::Points3 pd =
      vs::transform_points(vs::pose(Eigen::Vector3d(0, 0, 0.5), Eigen::Vector3d::Zero()), model);
  vs::PolarPointFeatures f(kCamera);
  EXPECT_THROW(f.update(kCamera.project(pd), pd.col(2)), std::invalid_argument);  // no desired
  EXPECT_THROW(f.set_desired_from_points(pd.topRows(2)), std::invalid_argument);  // too few
  f.set_desired_from_points(pd);
  const vs::Points2 pix = kCamera.project(pd);
  Eigen::VectorXd z = pd.col(2);
  EXPECT_THROW(f.update(pix.topRows(3), z.head(3)), std::invalid_argument);
  z(1) = -0.2;
  EXPECT_THROW(f.update(pix, z), std::invalid_argument);
  vs::Points2 bad = pix;
  bad(0, 0) = std::nan("");
  EXPECT_THROW(f.update(bad, pd.col(2)), std::invalid_argument);
}
