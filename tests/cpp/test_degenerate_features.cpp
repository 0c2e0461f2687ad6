// One degenerate-configuration behaviour for every feature family (bad input): the
// family raises DegenerateFeature (a std::invalid_argument) when the measured configuration
// leaves its features undefined; during a run Servo (hence simulate / ServoSimulation) and
// PhotometricServo turn it into the status `singular`, with a zero, finite twist: never NaN,
// never an exception.

#include <gtest/gtest.h>

#include <cmath>

#include "photometric_test_support.hpp"
#include "visualservo/features/degenerate_feature.hpp"
#include "visualservo/features/ellipse_features.hpp"
#include "visualservo/features/line_features.hpp"
#include "visualservo/features/photometric_features.hpp"
#include "visualservo/geometry/pose.hpp"
#include "visualservo/geometry/targets.hpp"
#include "visualservo/servo/servo.hpp"
#include "visualservo/simulation/photometric_simulation.hpp"

namespace vs = visualservo;

namespace {

const vs::Camera kCamera(800.0, 800.0, 320.0, 240.0, 0.0, 640, 480);

// A Servo of `scheme` on a 4-point target, desired pose 0.5 m ahead, fed one measurement.
vs::ServoOutput degenerate_update(vs::Scheme scheme, const vs::Points2& pixels,
                                  const Eigen::VectorXd& depths) {
  vs::ServoModel model;
  model.camera = kCamera;
  model.target = vs::square(0.1);
  model.target(3, 2) = 0.02;  // not coplanar: every scheme is defined at the desired pose
  vs::ServoOptions options;
  options.scheme = scheme;
  vs::Servo servo(model, options);
  servo.set_desired_pose(vs::pose(Eigen::Vector3d(0.01, -0.01, 0.5), Eigen::Vector3d(0.1, 0, 0)));
  vs::Measurement m;
  m.pixels = pixels;
  m.depths = depths;
  return servo.update(m, 0.0);
}

void expect_singular_status(const vs::ServoOutput& out, const char* family) {
  EXPECT_EQ(out.status, vs::ServoStatus::kSingular) << family;
  EXPECT_TRUE(out.twist.isZero(0.0)) << family;
  EXPECT_TRUE(out.twist_e.isZero(0.0)) << family;
  EXPECT_TRUE(out.error.allFinite() && out.interaction_matrix.allFinite()) << family;
}

}  // namespace

TEST(DegenerateFeature, PolarPointsAtThePrincipalPointAreASingularStatus) {
  vs::Points2 pixels(4, 2);
  pixels.rowwise() = Eigen::RowVector2d(kCamera.cx(), kCamera.cy());  // coincident, rho = 0
  expect_singular_status(
      degenerate_update(vs::Scheme::kPolar, pixels, Eigen::Vector4d::Constant(0.5)), "polar");
}

TEST(DegenerateFeature, CollinearOrCoincidentPointsAreASingularStatus) {
  vs::Points2 collinear(4, 2);
  collinear << 300, 200, 320, 220, 340, 240, 360, 260;
  expect_singular_status(
      degenerate_update(vs::Scheme::kPartitioned, collinear, Eigen::Vector4d::Constant(0.5)),
      "partitioned");
  vs::Points2 coincident(4, 2);
  coincident.rowwise() = Eigen::RowVector2d(300.0, 200.0);
  expect_singular_status(
      degenerate_update(vs::Scheme::kMoments, coincident, Eigen::Vector4d::Constant(0.5)),
      "moments");
}

// Points 0 and 1 on one ray: the edge between them passes through the optical centre, its image
// is a point, rho and theta are undefined.
TEST(DegenerateFeature, ALineThroughTheOpticalCentreIsASingularStatus) {
  vs::Points2 pixels(4, 2);
  pixels << 300, 200, 300, 200, 340, 240, 330, 200;
  const Eigen::Vector4d depths(0.5, 0.6, 0.5, 0.5);
  expect_singular_status(degenerate_update(vs::Scheme::kLines, pixels, depths), "lines");
  // The family itself: a plane through the optical centre raises DegenerateFeature.
  vs::LineFeatures f;
  vs::Lines3 line(1, 6);
  line << -0.1, 0.02, 0.5, 0.1, 0.03, 0.6;
  f.set_desired_from_lines(line);
  vs::Points2 rt(1, 2);
  rt << 0.1, 0.3;
  vs::Planes4 through_centre(1, 4);
  through_centre << 0.0, 0.0, 1.0, 0.0;
  EXPECT_THROW(f.update(rt, through_centre), vs::DegenerateFeature);
  EXPECT_FALSE(f.has_value());
}

// Points 0, 1, 2 in the plane X = 0, which holds the optical centre: the circle through them is
// seen edge-on, its image is a segment.
TEST(DegenerateFeature, ACircleSeenEdgeOnIsASingularStatus) {
  const Eigen::Vector3d p[3] = {{0.0, -0.03, 0.5}, {0.0, 0.0, 0.6}, {0.0, 0.04, 0.55}};
  vs::Points2 pixels(4, 2);
  Eigen::Vector4d depths;
  for (int i = 0; i < 3; ++i) {
    pixels.row(i) << kCamera.cx() + kCamera.fx() * p[i].x() / p[i].z(),
        kCamera.cy() + kCamera.fy() * p[i].y() / p[i].z();
    depths(i) = p[i].z();
  }
  pixels.row(3) << 360.0, 250.0;
  depths(3) = 0.5;
  expect_singular_status(degenerate_update(vs::Scheme::kEllipses, pixels, depths), "ellipses");
  // The family itself: a segment-like ellipse raises DegenerateFeature in update.
  vs::EllipseFeatures f;
  vs::Circles3 c(1, 7);
  c << 0.0, 0.0, 0.5, 0.0, 0.0, 1.0, 0.05;
  f.set_desired_from_circles(c);
  vs::Ellipses segment(1, 5);
  segment << 0.01, 0.02, 1e-3, 0.0, 0.0;
  vs::InverseDepthPlanes plane(1, 3);
  plane << 0.0, 0.0, 2.0;
  EXPECT_THROW(f.update(segment, plane), vs::DegenerateFeature);
}

// A plane whose left half is a constant grey: the desired view (right half) is textured, the
// initial view (left half) has no gradient. The run ends `singular` at its first step.
TEST(DegenerateFeature, AConstantViewEndsAPhotometricRunSingular) {
  vs::GrayImage texture = vs::testing::smooth_plane().texture();
  texture.leftCols(texture.cols() / 2).setConstant(0.5);
  const vs::TexturedPlane plane(texture, 0.8, 0.6, 0.5);
  const vs::Pose cdTo = vs::pose(Eigen::Vector3d(-0.2, 0.0, 0.4), Eigen::Vector3d::Zero());
  const vs::Pose cTo = vs::pose(Eigen::Vector3d(0.2, 0.0, 0.4), Eigen::Vector3d::Zero());
  for (const auto choice : {vs::InteractionChoice::kDesired, vs::InteractionChoice::kCurrent}) {
    vs::PhotometricOptions o;
    o.interaction = choice;
    const vs::PhotometricResult r =
        vs::simulate_photometric(vs::testing::photometric_camera(), plane, cTo, cdTo, o);
    EXPECT_EQ(r.status, vs::SimulationStatus::kSingular);
    EXPECT_EQ(r.iterations, 0);
    EXPECT_TRUE(r.cTo.matrix().allFinite());
    EXPECT_TRUE(std::isfinite(r.cost));
  }
  vs::PhotometricFeatures f(vs::testing::photometric_camera());
  f.set_desired(plane.render(vs::testing::photometric_camera(), cdTo),
                vs::TexturedPlane::inverse_depth_plane(cdTo));
  const vs::GrayImage empty = vs::GrayImage::Constant(120, 160, 0.5);  // all background
  EXPECT_THROW(f.update(empty, vs::TexturedPlane::inverse_depth_plane(cTo)), vs::DegenerateFeature);
  EXPECT_FALSE(f.has_value());
}
