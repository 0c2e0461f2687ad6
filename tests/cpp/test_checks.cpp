// The input checks of core/checks.hpp that stand in for a camera: an intrinsic matrix and a
// principal point are accepted exactly when a Camera built from them is.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "servo_test_support.hpp"
#include "visualservo/camera/camera.hpp"
#include "visualservo/core/checks.hpp"

namespace vs = visualservo;

namespace {

using visualservo::testing::invalid_argument_message;

Eigen::Matrix3d matrix(double fx, double fy, double cx, double cy, double skew = 0.0) {
  Eigen::Matrix3d K;
  K << fx, skew, cx, 0.0, fy, cy, 0.0, 0.0, 1.0;
  return K;
}

// The message of what `f` throws, or "" if it does not throw.

}  // namespace

TEST(Checks, CameraBoundsAreTheCamerasOwn) {
  EXPECT_EQ(vs::Camera::kMaxImageSide, vs::kMaxCameraImageSide);
  EXPECT_EQ(vs::Camera::kMaxPrincipalPointOffset, vs::kMaxCameraPrincipalPointOffset);
}

TEST(Checks, CameraMatrixAcceptedExactlyWhenTheLargestCameraIs) {
  // The reference: the camera constructor on K's entries, with the largest image.
  const int side = vs::kMaxCameraImageSide;
  const double reach = vs::kMaxCameraPrincipalPointOffset * side;
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Eigen::Matrix3d> cases = {
      matrix(500.0, 500.0, 320.0, 240.0),
      matrix(500.0, 480.0, 320.0, 240.0, 2.5),
      matrix(500.0, 500.0, -reach, side + reach),       // the principal point's extremes
      matrix(500.0, 500.0, -reach - 1.0, 240.0),        // just beyond them
      matrix(500.0, 500.0, 320.0, side + reach + 1.0),  //
      matrix(-500.0, 500.0, 320.0, 240.0),              // a negative focal length
      matrix(500.0, 0.0, 320.0, 240.0),                 //
      matrix(5e-324, 500.0, 320.0, 240.0),              // 1 / fx overflows
      matrix(1e-200, 1e-200, 320.0, 240.0),             // fx * fy underflows: K^-1 overflows
      matrix(1e-160, 1e-160, 1.0, 1.0, 1e150),          // -skew / (fx fy) overflows
      matrix(500.0, 500.0, inf, 240.0),                 //
      matrix(500.0, nan, 320.0, 240.0),                 //
  };
  int refused = 0;
  for (const Eigen::Matrix3d& K : cases) {
    const std::string camera = invalid_argument_message(
        [&] { vs::Camera(K(0, 0), K(1, 1), K(0, 2), K(1, 2), K(0, 1), side, side); });
    const std::string check = invalid_argument_message([&] { vs::require_camera_matrix(K, "K"); });
    EXPECT_EQ(check.empty(), camera.empty()) << K << "\n" << check << " | " << camera;
    if (!check.empty()) {
      ++refused;
      EXPECT_EQ(check.rfind("K: ", 0), 0u) << check;  // names the argument
    }
  }
  EXPECT_EQ(refused, 9);
  // What no camera's entries can say: the form of the matrix.
  Eigen::Matrix3d lower = matrix(500.0, 500.0, 320.0, 240.0);
  lower(1, 0) = 1.0;
  Eigen::Matrix3d scaled = matrix(500.0, 500.0, 320.0, 240.0);
  scaled(2, 2) = 2.0;
  for (const Eigen::Matrix3d& K : {lower, scaled}) {
    EXPECT_EQ(invalid_argument_message([&] { vs::require_camera_matrix(K, "A"); }),
              "A: must be upper triangular with K[2, 2] = 1 ([[fx, s, cx], [0, fy, cy], [0, 0, "
              "1]])");
  }
}

TEST(Checks, PrincipalPointWithinTenImageSizes) {
  for (const int size : {1, 480, 640, vs::kMaxCameraImageSide}) {
    const double reach = vs::kMaxCameraPrincipalPointOffset * size;
    for (const double c : {-reach, 0.0, 0.5 * size, size + reach}) {
      EXPECT_NO_THROW(vs::require_principal_point(c, size, "cx", "width")) << size << " " << c;
    }
    for (const double c : {std::nextafter(-reach, -1e300), std::nextafter(size + reach, 1e300),
                           std::numeric_limits<double>::infinity()}) {
      const std::string what =
          invalid_argument_message([&] { vs::require_principal_point(c, size, "cx", "width"); });
      EXPECT_EQ(what.rfind("cx: must lie within 10 image widths", 0), 0u) << what;
    }
  }
}
