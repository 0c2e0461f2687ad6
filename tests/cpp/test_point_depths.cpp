// Depths of model points from a pose.

#include <gtest/gtest.h>

#include "visualservo/estimation/point_depths.hpp"
#include "visualservo/geometry/pose.hpp"
#include "visualservo/geometry/targets.hpp"

namespace visualservo {
namespace {

TEST(PointDepths, AreTheCameraFrameZ) {
  const Points3 P = cube(0.2);
  const Pose cTo = pose(Eigen::Vector3d(0.1, -0.1, 0.9), Eigen::Vector3d(0.5, 0.4, -0.3));
  const Eigen::VectorXd Z = point_depths(P, cTo);
  const Points3 pc = transform_points(cTo, P);
  ASSERT_EQ(Z.size(), 8);
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(Z(i), pc(i, 2), 1e-15);
}

}  // namespace
}  // namespace visualservo
