#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "visualservo/geometry/pose.hpp"
#include "visualservo/geometry/skew.hpp"
#include "visualservo/geometry/targets.hpp"

namespace vs = visualservo;

namespace {
void expect_centred_with_diagonal_moment(const vs::Points3& p) {
  EXPECT_LT(p.colwise().mean().norm(), 1e-15);
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();  // eq. (19)
  for (Eigen::Index i = 0; i < p.rows(); ++i) {
    const Eigen::Matrix3d S = vs::skew(p.row(i).transpose());
    M += S * S;
  }
  const Eigen::Matrix3d off = M - Eigen::Matrix3d(M.diagonal().asDiagonal());
  EXPECT_LT(off.cwiseAbs().maxCoeff(), 1e-15);
}
}  // namespace

TEST(Targets, TetrahedronIsRegularAndCentred) {
  const vs::Points3 p = vs::tetrahedron(0.2);
  ASSERT_EQ(p.rows(), 4);
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) EXPECT_NEAR((p.row(i) - p.row(j)).norm(), 0.2, 1e-15);
  expect_centred_with_diagonal_moment(p);
}

TEST(Targets, SquareAndCube) {
  const vs::Points3 s = vs::square(0.11, true);
  ASSERT_EQ(s.rows(), 5);
  EXPECT_NEAR((s.row(0) - s.row(1)).norm(), 0.11, 1e-15);
  EXPECT_NEAR((s.row(0) - s.row(2)).norm(), 0.11 * std::sqrt(2.0), 1e-15);
  EXPECT_EQ(s.col(2).cwiseAbs().maxCoeff(), 0.0);
  expect_centred_with_diagonal_moment(s);
  expect_centred_with_diagonal_moment(vs::square(0.3));
  const vs::Points3 c = vs::cube(0.1);
  ASSERT_EQ(c.rows(), 8);
  EXPECT_NEAR(c.rowwise().norm().maxCoeff(), 0.05 * std::sqrt(3.0), 1e-15);
  expect_centred_with_diagonal_moment(c);
  EXPECT_THROW(vs::cube(0.0), std::invalid_argument);
  EXPECT_THROW(vs::tetrahedron(-1.0), std::invalid_argument);
}

TEST(Targets, TransformPoints) {
  const vs::Pose cTo = vs::pose(Eigen::Vector3d(0.1, 0.2, 0.5), Eigen::Vector3d(0.4, 0.1, -0.3));
  const vs::Points3 p = vs::cube(0.1);
  const vs::Points3 q = vs::transform_points(cTo, p);
  for (Eigen::Index i = 0; i < p.rows(); ++i) {
    EXPECT_LT((q.row(i).transpose() - cTo * Eigen::Vector3d(p.row(i).transpose())).norm(), 1e-15);
  }
}

// The forms into a caller-owned array (the Python bindings write into numpy's buffer): the bits
// of transform_points and transform_points_into, only the rows given written, the same check of
// points_o, and a wrong number of rows refused naming the array.
TEST(Targets, TransformPointsIntoAViewGivesTheSameBits) {
  const vs::Pose cTo = vs::pose(Eigen::Vector3d(0.1, 0.2, 0.5), Eigen::Vector3d(0.4, 0.1, -0.3));
  const vs::Points3 p = vs::cube(0.1) * 3.7;
  vs::Points3 out = vs::Points3::Constant(p.rows() + 2, 3, -7.0);
  vs::transform_points(cTo, p, out.middleRows(1, p.rows()));
  vs::Points3 into;
  vs::transform_points_into(cTo, p, into);
  EXPECT_TRUE((out.middleRows(1, p.rows()).array() == vs::transform_points(cTo, p).array()).all());
  EXPECT_TRUE((out.middleRows(1, p.rows()).array() == into.array()).all());
  EXPECT_TRUE((out.row(0).array() == -7.0).all() && (out.bottomRows(1).array() == -7.0).all());
  vs::Points3 bad = p;
  bad(2, 1) = NAN;
  EXPECT_THROW(vs::transform_points(cTo, bad, out.topRows(p.rows())), std::invalid_argument);
  try {
    vs::transform_points(cTo, p, out);
    ADD_FAILURE() << "a wrong number of rows was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("points_a: ", 0), 0u) << e.what();
  }
}
