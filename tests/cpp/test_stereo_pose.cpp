// Pose of a known model from a stereo rig: triangulation, rigid fit, optional refinement.

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "visualservo/camera/pixel_noise.hpp"
#include "visualservo/estimation/stereo_pose.hpp"
#include "visualservo/geometry/pose.hpp"
#include "visualservo/geometry/rotation.hpp"
#include "visualservo/geometry/targets.hpp"

namespace visualservo {
namespace {

// The paper's stereo experiment: a_u = 300, a_v = 450 px, b = 118 mm, 200 x 200 px, an 11 cm
// square with its centre.
const StereoRig kRig(Camera(300.0, 450.0, 100.0, 100.0, 0.0, 200, 200), 0.118);

TEST(StereoPose, RecoversExactPose) {
  const Points3 P = square(0.11, true);
  const Pose cTo = pose(Eigen::Vector3d(0.01, 0.02, 0.7), Eigen::Vector3d(0.4, -0.3, 1.0));
  const auto lr = kRig.project(transform_points(cTo, P));
  for (bool refine : {false, true}) {
    const StereoPoseEstimate r = stereo_pose(P, lr.first, lr.second, kRig, refine);
    EXPECT_LT((r.cTo.matrix() - cTo.matrix()).cwiseAbs().maxCoeff(), 1e-10);
    EXPECT_LT(r.residual_rms, 1e-10);
    EXPECT_LT(r.reprojection_rms, 1e-8);
    EXPECT_EQ(r.status, PoseStatus::kConverged);
    EXPECT_LT((r.points_c - transform_points(cTo, P)).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(StereoPose, RefinementImprovesNoisyEstimates) {
  // With the paper's uniform noise (+-1 px on u, +-2 px on v), fitting in 3D weighs the poorly
  // measured depth like the rest; the reprojection refinement should not be worse in median.
  const Points3 P = square(0.11, true);
  PixelNoise noise = PixelNoise::uniform(1.0, 2.0, 42);
  std::vector<double> err_fit, err_refined;
  for (int trial = 0; trial < 200; ++trial) {
    const Pose cTo = pose(Eigen::Vector3d(0.01, -0.01, 0.5 + 0.002 * trial),
                          Eigen::Vector3d(0.3, 0.002 * trial, -0.2));
    auto lr = kRig.project(transform_points(cTo, P));
    noise.apply_in_place(lr.first);
    noise.apply_in_place(lr.second);
    const StereoPoseEstimate a = stereo_pose(P, lr.first, lr.second, kRig, false);
    const StereoPoseEstimate b = stereo_pose(P, lr.first, lr.second, kRig, true);
    EXPECT_LE(b.reprojection_rms, a.reprojection_rms + 1e-12);
    err_fit.push_back((a.cTo.translation() - cTo.translation()).norm());
    err_refined.push_back((b.cTo.translation() - cTo.translation()).norm());
  }
  std::nth_element(err_fit.begin(), err_fit.begin() + 100, err_fit.end());
  std::nth_element(err_refined.begin(), err_refined.begin() + 100, err_refined.end());
  EXPECT_LT(err_refined[100], err_fit[100]);
}

TEST(StereoPose, RejectsBadInput) {
  const Points3 P = square(0.11, true);
  const Pose cTo = pose(Eigen::Vector3d(0, 0, 0.7), Eigen::Vector3d::Zero());
  const auto lr = kRig.project(transform_points(cTo, P));
  EXPECT_THROW(stereo_pose(P, Points2(lr.first.topRows(4)), lr.second, kRig),
               std::invalid_argument);
  // Left and right swapped: negative disparities.
  EXPECT_THROW(stereo_pose(P, lr.second, lr.first, kRig), std::invalid_argument);
}

}  // namespace
}  // namespace visualservo
