// Conversions between poses and OpenCV's (rvec, tvec).

#include <gtest/gtest.h>

#include <stdexcept>

#include "visualservo/estimation/rvec_tvec.hpp"
#include "visualservo/geometry/pose.hpp"
#include "visualservo/geometry/rotation.hpp"

namespace visualservo {
namespace {

TEST(RvecTvec, RoundTrips) {
  const Eigen::Vector3d rvec(0.3, -1.2, 2.0), tvec(0.1, -0.2, 1.5);
  const Pose cTo = pose_from_rvec_tvec(rvec, tvec);
  // A point maps as x_c = R(rvec) x_o + tvec.
  const Eigen::Vector3d x_o(0.05, 0.02, -0.03);
  EXPECT_TRUE((cTo * x_o).isApprox(rotation(rvec) * x_o + tvec, 1e-15));
  const auto back = pose_to_rvec_tvec(cTo);
  EXPECT_TRUE(back.first.isApprox(rvec, 1e-12));
  EXPECT_TRUE(back.second.isApprox(tvec, 1e-15));
  EXPECT_THROW(pose_from_rvec_tvec(Eigen::Vector3d(NAN, 0, 0), tvec), std::invalid_argument);
}

}  // namespace
}  // namespace visualservo
