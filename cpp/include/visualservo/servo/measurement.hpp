#pragma once
/// What a sensor delivers to a servo task at one sample.

#include <Eigen/Core>

#include "visualservo/camera/textured_plane.hpp"
#include "visualservo/core/types.hpp"

namespace visualservo {

/// One sample of the sensor, in the controlled frame c (the camera, or a stereo rig's
/// cyclopean frame; docs/conventions.md). Which fields a scheme reads:
/// - ibvs: pixels (n, 2) and depths (n,) (depths only enter L; for InteractionChoice::kDesired
///   they are not used but must still be positive);
/// - ibvs_depth, points3d (monocular): pixels and depths;
/// - points3d with a stereo rig: points (n, 3);
/// - stereo_ibvs, stereo_disparity: pixels (left image) and right (n, 2 each);
/// - pose_fp, pbvs, pbvs_object: cTo;
/// - photometric: image (height x width of the camera, intensities) and cTo, the pose of the
///   textured plane (its depth enters L).
/// With ThreeDSource::kEstimated only the pixels (and right pixels) are needed: Servo fills the
/// 3D part (depths, points, cTo) by POSIT or stereo triangulation.
///
/// Matched points (the point schemes ibvs, ibvs_depth, polar, points3d, stereo_ibvs,
/// stereo_disparity): with `ids` (k,) the pixels (k, 2) are those of the desired points ids(j)
/// (distinct, in [0, n)), any k; the depths (k,) are given, or empty for the desired points'
/// depths. With a stereo rig a point is matched in both images, as a stereo keypoint matcher
/// gives it (a left keypoint matched to the desired image and to its right-image partner on
/// the epipolar line): ids (k,), its left pixels (k, 2) and right pixels (k, 2); points3d on a
/// rig takes the points (k, 3) (ThreeDSource::kTrue) or triangulates them from the left and
/// right pixels (kEstimated). Servo stacks only the rows of the matched points in L and e (all
/// the rows of each: for stereo_ibvs its left and its right rows), ServoStatus::kTooFewPoints
/// below ServoOptions::min_points (the stereo schemes need at least 3 points).
struct Measurement {
  /// Pixels (n, 2) of the target points (left image for a stereo rig).
  Points2 pixels;
  /// Right-image pixels (n, 2) (stereo rig only).
  Points2 right;
  /// Depths Z (n,) of the points in the controlled frame, metres.
  Eigen::VectorXd depths;
  /// Points (n, 3) in the controlled frame, metres.
  Points3 points;
  /// Pose of the object in the controlled frame.
  Pose cTo = Pose::Identity();
  /// The camera image (rows = height, cols = width), photometric scheme only.
  GrayImage image;
  /// Matched points: the indices (k,) of the desired points whose pixels are given (empty: all
  /// n points, in order).
  Eigen::VectorXi ids;
};

}  // namespace visualservo
