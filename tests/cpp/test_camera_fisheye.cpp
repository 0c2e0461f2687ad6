// OpenCV's fisheye (equidistant, Kannala-Brandt) model in Camera (camera.hpp): the model by
// hand, its Jacobians (distortion, normalize, project) against central finite differences, the
// inversion against the forward model, the angle limits and the refused coefficients. Agreement
// with cv2.fisheye.projectPoints / undistortPoints is tested in
// tests/python/test_camera_fisheye.py.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

#include "servo_test_support.hpp"
#include "visualservo/camera/camera.hpp"

namespace vs = visualservo;

namespace {

using visualservo::testing::invalid_argument_message;

constexpr double kPi = 3.141592653589793;

vs::Camera fisheye_camera(double skew = 0.0) {
  Eigen::VectorXd k(4);
  k << -0.013, 0.0021, -0.0034, 0.0007;
  return vs::Camera(285.0, 286.5, 321.0, 238.5, skew, 640, 480, k, vs::LensModel::kFisheye);
}

}  // namespace

TEST(CameraFisheye, ForwardModelByHand) {
  const vs::Camera camera = fisheye_camera(0.7);
  EXPECT_EQ(camera.model(), vs::LensModel::kFisheye);
  EXPECT_TRUE(camera.has_distortion());
  EXPECT_EQ(camera.distortion().size(), 4);
  EXPECT_FALSE(camera.pinhole().has_distortion());
  vs::Points3 p(2, 3);
  p << 0.4, -0.3, 0.5, -1.2, 0.9, 0.2;
  const vs::Points2 uv = camera.project(p);
  for (int i = 0; i < 2; ++i) {
    const double x = p(i, 0) / p(i, 2), y = p(i, 1) / p(i, 2), r = std::hypot(x, y);
    const double t = std::atan(r);
    const double td = t + -0.013 * std::pow(t, 3) + 0.0021 * std::pow(t, 5) -
                      0.0034 * std::pow(t, 7) + 0.0007 * std::pow(t, 9);
    const double xd = td / r * x, yd = td / r * y;
    EXPECT_NEAR(uv(i, 0), 285.0 * xd + 0.7 * yd + 321.0, 1e-11);
    EXPECT_NEAR(uv(i, 1), 286.5 * yd + 238.5, 1e-11);
  }
  // A point on the axis lands on the principal point.
  vs::Points3 axis(1, 3);
  axis << 0.0, 0.0, 2.0;
  EXPECT_NEAR(camera.project(axis)(0, 0), 321.0, 1e-12);
}

TEST(CameraFisheye, NormalizeInvertsTheModelOverTheImage) {
  const vs::Camera camera = fisheye_camera(0.7);
  vs::Points2 pixels(0, 2);
  for (int u = 0; u <= 640; u += 40) {
    for (int v = 0; v <= 480; v += 40) {
      pixels.conservativeResize(pixels.rows() + 1, 2);
      pixels.row(pixels.rows() - 1) << u, v;
    }
  }
  const vs::Points2 xy = camera.normalize(pixels);
  const vs::Points2 back = camera.denormalize(xy);
  EXPECT_LT((back - pixels).cwiseAbs().maxCoeff(), 1e-9);
  const vs::Points2 undistorted = camera.undistort(pixels);
  EXPECT_LT((camera.distort(undistorted) - pixels).cwiseAbs().maxCoeff(), 1e-9);
  // The corners are about 60 deg off axis: far beyond what a pinhole of this focal length sees.
  EXPECT_GT(std::atan(std::hypot(xy(0, 0), xy(0, 1))), 55.0 * kPi / 180.0);
}

TEST(CameraFisheye, JacobiansMatchCentralDifferences) {
  const vs::Camera camera = fisheye_camera(0.7);
  // Distortion Jacobian, near the axis (the series limit) and far off it.
  vs::Points2 xy(4, 2);
  xy << 0.0, 0.0, 1e-9, -2e-9, 0.3, -0.2, -1.6, 1.1;
  const auto J = camera.distortion_jacobian(xy);
  const double h = 1e-7;
  for (int i = 0; i < xy.rows(); ++i) {
    for (int k = 0; k < 2; ++k) {
      vs::Points2 plus = xy.row(i), minus = xy.row(i);
      plus(0, k) += h;
      minus(0, k) -= h;
      const vs::Points2 d = (camera.denormalize(plus) - camera.denormalize(minus)) / (2 * h);
      // denormalize = K o distortion: undo K's upper triangle.
      const double dyd = d(0, 1) / 286.5, dxd = (d(0, 0) - 0.7 * dyd) / 285.0;
      EXPECT_NEAR(J(i, k), dxd, 1e-7) << i << " " << k;
      EXPECT_NEAR(J(i, 2 + k), dyd, 1e-7) << i << " " << k;
    }
  }
  // Jacobian of normalize, d(x, y)/d(u, v).
  vs::Points2 uv(3, 2);
  uv << 321.0, 238.5, 100.0, 400.0, 630.0, 20.0;
  const auto N = camera.normalize_jacobian(uv);
  const double hp = 1e-4;
  for (int i = 0; i < uv.rows(); ++i) {
    for (int k = 0; k < 2; ++k) {
      vs::Points2 plus = uv.row(i), minus = uv.row(i);
      plus(0, k) += hp;
      minus(0, k) -= hp;
      const vs::Points2 d = (camera.normalize(plus) - camera.normalize(minus)) / (2 * hp);
      EXPECT_NEAR(N(i, k), d(0, 0), 1e-9 * (1.0 + std::abs(d(0, 0)))) << i << " " << k;
      EXPECT_NEAR(N(i, 2 + k), d(0, 1), 1e-9 * (1.0 + std::abs(d(0, 1)))) << i << " " << k;
    }
  }
  // Jacobian of project, d(u, v)/d(X, Y, Z).
  vs::Points3 p(3, 3);
  p << 0.0, 0.0, 1.0, 0.4, -0.3, 0.5, -1.2, 0.9, 0.3;
  const auto P = camera.project_jacobian(p);
  const double hx = 1e-7;
  for (int i = 0; i < p.rows(); ++i) {
    for (int k = 0; k < 3; ++k) {
      vs::Points3 plus = p.row(i), minus = p.row(i);
      plus(0, k) += hx;
      minus(0, k) -= hx;
      const vs::Points2 d = (camera.project(plus) - camera.project(minus)) / (2 * hx);
      EXPECT_NEAR(P(i, k), d(0, 0), 1e-5 * (1.0 + std::abs(d(0, 0)))) << i << " " << k;
      EXPECT_NEAR(P(i, 3 + k), d(0, 1), 1e-5 * (1.0 + std::abs(d(0, 1)))) << i << " " << k;
    }
  }
}

TEST(CameraFisheye, PointsAtOrBeyondNinetyDegreesAreRefusedNeverNaN) {
  const vs::Camera camera = fisheye_camera();
  vs::Points3 side(1, 3);
  side << 1.0, 0.0, 0.0;  // exactly 90 deg off axis
  vs::Points2 pixels;
  EXPECT_FALSE(camera.try_project(side, pixels));
  EXPECT_NE(invalid_argument_message([&] { camera.project(side); }).find("90 deg"),
            std::string::npos);
  side << 1.0, 0.0, -0.5;  // behind
  EXPECT_FALSE(camera.try_project(side, pixels));
  EXPECT_FALSE(camera.sees(side)(0));
  // Just in front of the plane Z = 0 (X / Z overflows): finite, at the image radius of 90 deg.
  side << 1.0, 0.0, 1e-310;
  ASSERT_TRUE(camera.try_project(side, pixels));
  EXPECT_TRUE(pixels.allFinite());
  const double t = kPi / 2;
  const double td_90 = t - 0.013 * std::pow(t, 3) + 0.0021 * std::pow(t, 5) -
                       0.0034 * std::pow(t, 7) + 0.0007 * std::pow(t, 9);
  EXPECT_NEAR(pixels(0, 0), 321.0 + 285.0 * td_90, 1e-9);
  EXPECT_NEAR(pixels(0, 1), 238.5, 1e-12);
  // A pixel whose radius exceeds theta_d(90 deg) has no ray: normalize refuses it.
  vs::Points2 far(1, 2);
  far << 321.0 + 285.0 * 1.7, 238.5;
  EXPECT_NE(invalid_argument_message([&] { camera.normalize(far); }).find("pixels"),
            std::string::npos);
  vs::Points2 out(1, 2);
  EXPECT_FALSE(camera.try_undistort(far, out));
}

TEST(CameraFisheye, RaysBeyondTheTurnOfTheModelProjectNowhere) {
  // theta_d = theta (1 - 0.25 theta^2) grows up to theta = sqrt(4 / 3) = 1.1547 rad only:
  // with a small image (its corners below that) the camera is valid, the rays beyond refused.
  Eigen::VectorXd k(4);
  k << -0.25, 0.0, 0.0, 0.0;
  const vs::Camera camera(300.0, 300.0, 100.0, 100.0, 0.0, 200, 200, k, vs::LensModel::kFisheye);
  EXPECT_NEAR(camera.max_angle(), std::sqrt(4.0 / 3.0), 1e-12);
  vs::Points3 p(1, 3);
  p << std::tan(1.2), 0.0, 1.0;
  vs::Points2 pixels;
  EXPECT_FALSE(camera.try_project(p, pixels));
  EXPECT_FALSE(camera.sees(p)(0));
  p << std::tan(1.1), 0.0, 1.0;
  EXPECT_TRUE(camera.try_project(p, pixels));
}

TEST(CameraFisheye, ModelFoldingInsideTheImageIsRefused) {
  Eigen::VectorXd k(4);
  k << -0.25, 0.0, 0.0, 0.0;  // turns back at 66 deg, theta_d = 0.77: inside a wide image
  const std::string what = invalid_argument_message(
      [&] { vs::Camera(200.0, 200.0, 320.0, 240.0, 0.0, 640, 480, k, vs::LensModel::kFisheye); });
  EXPECT_EQ(what.rfind("distortion", 0), 0u) << what;
  EXPECT_NE(what.find("monotonic"), std::string::npos) << what;
  Eigen::VectorXd five(5);
  five.setZero();
  EXPECT_EQ(invalid_argument_message([&] {
              vs::Camera(200.0, 200.0, 320.0, 240.0, 0.0, 640, 480, five, vs::LensModel::kFisheye);
            }).rfind("distortion", 0),
            0u);
  k << std::nan(""), 0.0, 0.0, 0.0;
  EXPECT_EQ(invalid_argument_message([&] {
              vs::Camera(200.0, 200.0, 320.0, 240.0, 0.0, 640, 480, k, vs::LensModel::kFisheye);
            }).rfind("distortion", 0),
            0u);
}

TEST(CameraFisheye, FieldOfViewThroughTheModel) {
  Eigen::VectorXd k = Eigen::VectorXd::Zero(4);  // pure equidistant: theta = r_d
  const vs::Camera camera(250.0, 250.0, 320.0, 240.0, 0.0, 640, 480, k, vs::LensModel::kFisheye);
  EXPECT_NEAR(camera.horizontal_fov(), 640.0 / 250.0, 1e-12);
  EXPECT_NEAR(camera.vertical_fov(), 480.0 / 250.0, 1e-12);
  EXPECT_NE(camera.repr().find("fisheye"), std::string::npos);
}
