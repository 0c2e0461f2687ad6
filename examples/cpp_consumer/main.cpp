// Projects the paper's stereo target (an 11 cm square and its centre) into the stereo rig of its
// Section 4.2, triangulates it back, and checks the disparity features s = A p of eq. (14).
#include <cstdio>
#include <visualservo/camera/stereo_rig.hpp>
#include <visualservo/geometry/pose.hpp>
#include <visualservo/geometry/targets.hpp>

int main() {
  using namespace visualservo;
  const Camera camera(300.0, 450.0, 100.0, 100.0, 0.0, 200, 200);
  const StereoRig rig(camera, 0.118);
  const Pose cTo = pose(Eigen::Vector3d(0.02, -0.01, 0.6), Eigen::Vector3d(0.1, -0.2, 0.3));
  const Points3 points_c = transform_points(cTo, square(0.11, true));
  const auto [left, right] = rig.project(points_c);
  const Points3 back = rig.triangulate(left, right);
  const Points3 s = rig.disparity_features(left, right);
  const Points3 As = points_c * rig.disparity_matrix().transpose();
  const double triangulation_error = (back - points_c).cwiseAbs().maxCoeff();
  const double disparity_error = (s - As).cwiseAbs().maxCoeff();
  std::printf("points: %ld, triangulation error %.3g m, |s - A p| %.3g\n",
              static_cast<long>(points_c.rows()), triangulation_error, disparity_error);
  for (Eigen::Index i = 0; i < left.rows(); ++i) {
    std::printf("  left (%7.2f, %7.2f)  right (%7.2f, %7.2f)\n", left(i, 0), left(i, 1),
                right(i, 0), right(i, 1));
  }
  return (triangulation_error < 1e-12 && disparity_error < 1e-12) ? 0 : 1;
}
