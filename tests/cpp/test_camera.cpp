#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>
#include <string>

#include "visualservo/camera/camera.hpp"

namespace vs = visualservo;

TEST(Camera, ProjectsByHand) {
  const vs::Camera camera(800.0, 600.0, 320.0, 240.0, 2.0, 640, 480);
  vs::Points3 p(2, 3);
  p << 0.1, -0.05, 0.5, -0.2, 0.3, 2.0;
  const vs::Points2 uv = camera.project(p);
  // u = fx X/Z + s Y/Z + cx, v = fy Y/Z + cy.
  EXPECT_DOUBLE_EQ(uv(0, 0), 800.0 * 0.2 + 2.0 * -0.1 + 320.0);
  EXPECT_DOUBLE_EQ(uv(0, 1), 600.0 * -0.1 + 240.0);
  EXPECT_DOUBLE_EQ(uv(1, 0), 800.0 * -0.1 + 2.0 * 0.15 + 320.0);
  EXPECT_DOUBLE_EQ(uv(1, 1), 600.0 * 0.15 + 240.0);
  // K p / Z gives the same pixels.
  const Eigen::Vector3d h = camera.K() * p.row(1).transpose();
  EXPECT_NEAR(h.x() / h.z(), uv(1, 0), 1e-12);
  EXPECT_LT((camera.K_inverse() - camera.K().inverse()).cwiseAbs().maxCoeff(), 1e-15);
}

// project into a caller-owned array (the Python binding writes into numpy's buffer): the bits
// of project and try_project, only the rows given written, the same errors, and a wrong number
// of rows refused naming the array.
TEST(Camera, ProjectIntoAViewGivesTheSameBits) {
  const vs::Camera camera(812.5, 797.25, 331.0, 245.5, 1.75, 640, 480);
  vs::Points3 p(3, 3);
  p << 0.1, -0.05, 0.5, -0.2, 0.3, 2.0, 0.01, 0.02, 0.7;
  vs::Points2 out = vs::Points2::Constant(5, 2, -7.0);
  camera.project(p, out.middleRows(1, 3));
  vs::Points2 tried;
  ASSERT_TRUE(camera.try_project(p, tried));
  EXPECT_TRUE((out.middleRows(1, 3).array() == camera.project(p).array()).all());
  EXPECT_TRUE((out.middleRows(1, 3).array() == tried.array()).all());
  EXPECT_TRUE((out.row(0).array() == -7.0).all() && (out.row(4).array() == -7.0).all());
  vs::Points3 behind = p;
  behind(1, 2) = -1.0;
  EXPECT_THROW(camera.project(behind, out.topRows(3)), std::invalid_argument);
  try {
    camera.project(p, out);
    ADD_FAILURE() << "a wrong number of rows was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("pixels: ", 0), 0u) << e.what();
  }
}

TEST(Camera, NormalizeInvertsDenormalize) {
  const vs::Camera camera(500.0, 520.0, 300.0, 200.0, -3.0, 600, 400);
  vs::Points2 uv(3, 2);
  uv << 0.0, 0.0, 123.4, 321.0, 599.0, 399.0;
  EXPECT_LT((camera.denormalize(camera.normalize(uv)) - uv).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Camera, ViewChecksAndFieldOfView) {
  const vs::Camera camera(100.0, 100.0, 100.0, 50.0, 0.0, 200, 100);
  vs::Points2 uv(4, 2);
  uv << 10, 10, 199, 99, -1, 50, 100, 101;
  const auto inside = camera.in_view(uv);
  EXPECT_TRUE(inside(0));
  EXPECT_TRUE(inside(1));
  EXPECT_FALSE(inside(2));
  EXPECT_FALSE(inside(3));
  EXPECT_FALSE(camera.in_view(uv.topRows(2), 5.0)(1));
  EXPECT_DOUBLE_EQ(camera.border_distance(uv), -1.0);
  EXPECT_DOUBLE_EQ(camera.border_distance(uv.topRows(2)), 1.0);
  EXPECT_THROW(camera.border_distance(uv.topRows(0)), std::invalid_argument);  // no distance
  EXPECT_NEAR(camera.horizontal_fov(), 2.0 * std::atan(1.0), 1e-15);
  EXPECT_NEAR(camera.vertical_fov(), 2.0 * std::atan(0.5), 1e-15);
  vs::Points3 p(3, 3);
  p << 0, 0, 1, 0, 0, -1, 2, 0, 1;
  const auto seen = camera.sees(p);
  EXPECT_TRUE(seen(0));
  EXPECT_FALSE(seen(1));
  EXPECT_FALSE(seen(2));
}

TEST(Camera, RejectsBadInput) {
  EXPECT_THROW(vs::Camera(0.0, 1.0, 0, 0, 0, 10, 10), std::invalid_argument);
  EXPECT_THROW(vs::Camera(1.0, -1.0, 0, 0, 0, 10, 10), std::invalid_argument);
  EXPECT_THROW(vs::Camera(1.0, 1.0, NAN, 0, 0, 10, 10), std::invalid_argument);
  EXPECT_THROW(vs::Camera(1.0, 1.0, 0, 0, 0, 0, 10), std::invalid_argument);
  const vs::Camera camera(100.0, 100.0, 50.0, 50.0, 0.0, 100, 100);
  vs::Points3 behind(1, 3);
  behind << 0.0, 0.0, 0.0;
  EXPECT_THROW(camera.project(behind), std::invalid_argument);
  vs::Points2 out;
  EXPECT_FALSE(camera.try_project(behind, out));
  behind << 0.0, NAN, 1.0;
  EXPECT_THROW(camera.project(behind), std::invalid_argument);
  Eigen::Matrix3d K = camera.K();
  K(2, 0) = 0.1;
  EXPECT_THROW(vs::Camera::from_matrix(K, 100, 100), std::invalid_argument);
  const vs::Camera copy = vs::Camera::from_matrix(camera.K(), 100, 100);
  EXPECT_EQ(copy.K(), camera.K());
}
