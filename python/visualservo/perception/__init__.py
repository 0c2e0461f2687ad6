"""Perception for real scenes: keypoints in the loop, robust weights, camera and hand-eye
calibration (OpenCV).

Keypoints
    ``KeypointMatcher`` (ORB, AKAZE, SIFT; RANSAC homography or fundamental matrix),
    ``KltTracker`` and ``KeypointTracker`` (pyramidal KLT with re-detection), ``KeypointMatch``
    (ids, pixels, desired pixels, inliers, homography), ``matched_ibvs_step`` (IBVS on the
    matched rows, optionally robust), ``simulate_keypoints`` (``simulate(..., sensing=
    "keypoints")``) on ``keypoint_plane()``, a photograph mosaic.
Robust weights
    ``huber_weights``, ``tukey_weights``, ``mad_scale``, ``point_weights``.
Camera calibration
    ``calibrate_camera`` (chessboard or ChArUco ``Board``, ``parse_board``), its
    ``IntrinsicsCalibration`` and ``plot_coverage``; ``render_board`` and ``board_poses`` make
    boards seen through a known camera (the tests' ground truth).
Hand-eye calibration
    ``calibrate_hand_eye`` (eye-in-hand eTc, eye-to-hand bTc; OpenCV's methods and a
    refinement of the reprojection error), ``HandEyeCalibration``, ``DegenerateMotionWarning``.
"""

from ._boards import Board, board_poses, parse_board, render_board
from ._handeye import (
    HAND_EYE_METHODS,
    DegenerateMotionWarning,
    HandEyeCalibration,
    calibrate_hand_eye,
)
from ._intrinsics import IntrinsicsCalibration, calibrate_camera, plot_coverage
from ._keypoint_loop import KeypointSimulationResult, simulate_keypoints
from ._keypoints import DETECTORS, KeypointMatch, KeypointMatcher, fit_model
from ._law import MatchedStep, depths_from_homography, matched_ibvs_step
from ._robust import huber_weights, mad_scale, point_weights, tukey_weights
from ._textures import keypoint_camera, keypoint_desired_pose, keypoint_plane, photo_texture
from ._tracking import KeypointTracker, KltTracker

__all__ = [
    "Board",
    "DegenerateMotionWarning",
    "HAND_EYE_METHODS",
    "HandEyeCalibration",
    "calibrate_hand_eye",
    "IntrinsicsCalibration",
    "board_poses",
    "calibrate_camera",
    "parse_board",
    "plot_coverage",
    "render_board",
    "DETECTORS",
    "KeypointMatch",
    "KeypointMatcher",
    "KeypointSimulationResult",
    "KeypointTracker",
    "KltTracker",
    "MatchedStep",
    "depths_from_homography",
    "fit_model",
    "huber_weights",
    "keypoint_camera",
    "keypoint_desired_pose",
    "keypoint_plane",
    "mad_scale",
    "matched_ibvs_step",
    "photo_texture",
    "point_weights",
    "simulate_keypoints",
    "tukey_weights",
]
