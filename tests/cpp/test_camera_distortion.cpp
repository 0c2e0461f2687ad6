// OpenCV's distortion model in Camera (camera.hpp): the model by hand, its Jacobian against
// central finite differences, the Newton inversion (normalize, undistort) against the forward
// model, and the pinhole case unchanged. Agreement with cv2.projectPoints / cv2.undistortPoints
// is tested in tests/python/test_camera_distortion.py (OpenCV is not a dependency of the core).

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "visualservo/camera/camera.hpp"
#include "visualservo/camera/distortion_bound.hpp"

namespace vs = visualservo;

namespace {

vs::Camera rational_camera() {
  Eigen::VectorXd d(12);
  d << -0.28, 0.09, 1.2e-3, -8e-4, -0.012, 0.05, -0.01, 0.004, 1e-3, -2e-4, 5e-4, 1e-4;
  return vs::Camera(612.0, 608.0, 318.5, 242.25, 0.0, 640, 480, d);
}

}  // namespace

TEST(CameraDistortion, ForwardModelByHand) {
  Eigen::VectorXd d(5);
  d << -0.2, 0.05, 1e-3, 2e-3, 0.01;
  const vs::Camera camera(500.0, 510.0, 320.0, 240.0, 1.5, 640, 480, d);
  vs::Points3 p(1, 3);
  p << 0.12, -0.07, 0.8;
  const double x = 0.15, y = -0.0875, r2 = x * x + y * y;
  const double radial = 1.0 - 0.2 * r2 + 0.05 * r2 * r2 + 0.01 * r2 * r2 * r2;
  const double xd = x * radial + 2.0 * 1e-3 * x * y + 2e-3 * (r2 + 2.0 * x * x);
  const double yd = y * radial + 1e-3 * (r2 + 2.0 * y * y) + 2.0 * 2e-3 * x * y;
  const vs::Points2 uv = camera.project(p);
  EXPECT_NEAR(uv(0, 0), 500.0 * xd + 1.5 * yd + 320.0, 1e-12);
  EXPECT_NEAR(uv(0, 1), 510.0 * yd + 240.0, 1e-12);
  EXPECT_EQ(camera.distortion().size(), 5);
  EXPECT_TRUE(camera.has_distortion());
  EXPECT_FALSE(camera.pinhole().has_distortion());
  EXPECT_EQ(rational_camera().distortion().size(), 12);
}

TEST(CameraDistortion, JacobianMatchesCentralDifferences) {
  const vs::Camera camera = rational_camera();
  for (const auto& [x, y] : {std::pair{0.1, -0.2}, std::pair{-0.45, 0.3}, std::pair{0.0, 0.0}}) {
    double xd, yd;
    Eigen::Matrix2d J;
    ASSERT_TRUE(camera.distort_normalized(x, y, xd, yd, &J));
    const double h = 1e-6;
    Eigen::Matrix2d numeric;
    for (int k = 0; k < 2; ++k) {
      double xp, yp, xm, ym;
      camera.distort_normalized(x + (k == 0) * h, y + (k == 1) * h, xp, yp);
      camera.distort_normalized(x - (k == 0) * h, y - (k == 1) * h, xm, ym);
      numeric(0, k) = (xp - xm) / (2 * h);
      numeric(1, k) = (yp - ym) / (2 * h);
    }
    EXPECT_LT((J - numeric).cwiseAbs().maxCoeff(), 1e-8) << x << ", " << y;
  }
}

TEST(CameraDistortion, NormalizeInvertsProjectAcrossTheImage) {
  const vs::Camera camera = rational_camera();
  vs::Points2 uv(0, 2);
  for (int u = 0; u <= 640; u += 80) {
    for (int v = 0; v <= 480; v += 80) {
      uv.conservativeResize(uv.rows() + 1, 2);
      uv.row(uv.rows() - 1) << u, v;
    }
  }
  const vs::Points2 xy = camera.normalize(uv);
  // Back through the forward model: the same pixels to well below 1e-9 px.
  EXPECT_LT((camera.denormalize(xy) - uv).cwiseAbs().maxCoeff(), 1e-9);
  // Undistorted pixels are K (x, y); distort inverts undistort.
  const vs::Points2 ideal = camera.undistort(uv);
  EXPECT_LT((camera.pinhole().denormalize(xy) - ideal).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((camera.distort(ideal) - uv).cwiseAbs().maxCoeff(), 1e-9);
  // Projecting 3D points on those rays gives the pixels back.
  vs::Points3 p(xy.rows(), 3);
  p.col(0) = 2.0 * xy.col(0);
  p.col(1) = 2.0 * xy.col(1);
  p.col(2).setConstant(2.0);
  EXPECT_LT((camera.project(p) - uv).cwiseAbs().maxCoeff(), 1e-9);
  // In place, without allocation, the same result.
  vs::Points2 inplace = uv;
  ASSERT_TRUE(camera.try_undistort(inplace, inplace));
  EXPECT_LT((inplace - ideal).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(CameraDistortion, PinholeUnchangedBitForBit) {
  const vs::Camera plain(500.0, 520.0, 300.0, 200.0, -3.0, 600, 400);
  const vs::Camera zeros(500.0, 520.0, 300.0, 200.0, -3.0, 600, 400, Eigen::VectorXd::Zero(5));
  EXPECT_FALSE(zeros.has_distortion());
  vs::Points3 p(2, 3);
  p << 0.1, -0.05, 0.5, -0.2, 0.3, 2.0;
  EXPECT_EQ(plain.project(p), zeros.project(p));
  const vs::Points2 uv = plain.project(p);
  EXPECT_EQ(zeros.undistort(uv), uv);
  EXPECT_EQ(zeros.distort(uv), uv);
  EXPECT_EQ(zeros.normalize(uv), plain.normalize(uv));
}

TEST(CameraDistortion, RejectsBadCoefficientsAndUninvertiblePixels) {
  EXPECT_THROW(vs::Camera(1.0, 1.0, 0, 0, 0, 10, 10, Eigen::VectorXd::Zero(3)),
               std::invalid_argument);
  Eigen::VectorXd tilted = Eigen::VectorXd::Zero(14);
  tilted(12) = 0.01;
  EXPECT_THROW(vs::Camera(1.0, 1.0, 0, 0, 0, 10, 10, tilted), std::invalid_argument);
  Eigen::VectorXd nan = Eigen::VectorXd::Zero(5);
  nan(0) = NAN;
  EXPECT_THROW(vs::Camera(1.0, 1.0, 0, 0, 0, 10, 10, nan), std::invalid_argument);
  // Strong barrel distortion: xd(r) = r (1 - 0.5 r^2) peaks at xd = 0.544 (r = 0.816); a
  // distorted radius beyond that has no preimage.
  Eigen::VectorXd barrel = Eigen::VectorXd::Zero(5);
  barrel(0) = -0.5;
  const vs::Camera camera(100.0, 100.0, 50.0, 50.0, 0.0, 100, 100, barrel);
  vs::Points2 far(1, 2);
  far << 50.0 + 100.0 * 0.7, 50.0;
  EXPECT_THROW(camera.normalize(far), std::invalid_argument);
  vs::Points2 out(1, 2);
  EXPECT_FALSE(camera.try_undistort(far, out));
  far << 50.0 + 100.0 * 0.5, 50.0;
  EXPECT_NEAR(camera.denormalize(camera.normalize(far))(0, 0), far(0, 0), 1e-9);
}

// Every coefficient is bounded by kMaxDistortionCoefficient, the message naming it: k1 = 1e300
// overflowed the polynomial to infinite pixels; the bound itself is accepted and projects where
// the formula puts it.
TEST(CameraDistortion, CoefficientsBeyondTheBoundAreRefusedByName) {
  const char* names[] = {"k1", "k2", "p1", "p2", "k3", "k4", "k5", "k6", "s1", "s2", "s3", "s4"};
  for (int i = 0; i < 12; ++i) {
    Eigen::VectorXd d = Eigen::VectorXd::Zero(12);
    d(i) = 1e300;
    try {
      vs::Camera(500.0, 500.0, 320.0, 240.0, 0.0, 640, 480, d);
      ADD_FAILURE() << names[i] << " = 1e300 accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()).rfind(std::string("distortion: ") + names[i] + " (", 0), 0u)
          << e.what();
    }
  }
  for (int i = 0; i < 4; ++i) {
    Eigen::VectorXd k = Eigen::VectorXd::Zero(4);
    k(i) = -1e300;
    EXPECT_THROW(vs::Camera(500.0, 500.0, 320.0, 240.0, 0.0, 640, 480, k, vs::LensModel::kFisheye),
                 std::invalid_argument);
  }
  Eigen::VectorXd at_bound = Eigen::VectorXd::Zero(4);
  at_bound(0) = vs::kMaxDistortionCoefficient;
  const vs::Camera camera(500.0, 500.0, 320.0, 240.0, 0.0, 640, 480, at_bound);
  vs::Points3 p(1, 3);
  p << -0.64, -0.48, 1.0;  // the ray of the image corner (0, 0)
  const double radial = 1.0 + vs::kMaxDistortionCoefficient * (0.64 * 0.64 + 0.48 * 0.48);
  const vs::Points2 uv = camera.project(p);
  EXPECT_NEAR(uv(0, 0), 500.0 * -0.64 * radial + 320.0, 1e-6 * std::abs(500.0 * 0.64 * radial));
  EXPECT_NEAR(uv(0, 1), 500.0 * -0.48 * radial + 240.0, 1e-6 * std::abs(500.0 * 0.48 * radial));
}
