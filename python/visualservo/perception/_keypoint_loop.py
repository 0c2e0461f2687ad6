"""Servoing on keypoints of a textured plane: ``simulate_keypoints``.

The desired image is rendered at cdTo and its keypoints detected (the reference, ids 0..n-1);
their desired depths come from the plane (``TexturedPlane.inverse_depth_plane`` of cdTo). Each
step renders the current image, follows the matched points (``KeypointTracker``: KLT, RANSAC,
re-detection), gives the inliers' pixels and ids to the C++ ``Servo`` of IBVS on the reference
points (`keypoint_servo`: the measurement of matched points, the law on their rows alone, the
robust law by IRLS) and moves the camera by the exact SE(3) exponential, wTc <- wTc exp(dt v).
A frame with fewer than ``min_points`` inliers ends the run 'tracking_lost' (the servo's
'too_few_points'); the run is 'converged' when the RMS pixel error of the inliers falls below
``tolerance_px``.
"""

from __future__ import annotations

import math

import numpy as np

from .. import _checks, _core
from ._keypoints import KeypointMatcher
from ._law import DEPTH_SOURCES, depths_from_homography
from ._textures import keypoint_camera, keypoint_plane
from ._tracking import KeypointTracker, KltTracker

__all__ = ["KeypointSimulationResult", "simulate_keypoints"]


class KeypointSimulationResult:
    """The outcome of a keypoint servo run.

    Attributes
    ----------
    status : str
        'converged', 'tracking_lost' (fewer than ``min_points`` inliers), 'estimation_failed'
        (no depth from the homography),
        'max_time', 'singular' or 'diverged'.
    t : numpy.ndarray, shape (N,)
        Seconds.
    cTo : numpy.ndarray, shape (N, 4, 4)
        The true pose of the plane in the camera at each sample.
    matches, inliers : numpy.ndarray of int, shape (N,)
        Matched and inlier points per sample (the rows of the law).
    error_rms_px : numpy.ndarray, shape (N,)
        RMS of the inliers' pixel errors (0 where fewer than ``min_points``).
    velocity : numpy.ndarray, shape (N, 6)
        Commanded twist (v, omega), m/s and rad/s (zeros at the last sample).
    redetected : numpy.ndarray of bool, shape (N,)
        True where the tracker detected and matched anew.
    max_match_error_px : float or None
        Largest distance between an inlier's pixel and the true projection of the texture point
        its reference keypoint sees, over the run (None if no inlier was ever found).
    final_translation_error, final_rotation_error : float
        Metres and radians, of the last camera pose against the desired one.
    desired_image, first_image : numpy.ndarray, shape (H, W)
        The rendered reference and first images (float in [0, 1]).
    reference_pixels : numpy.ndarray, shape (n, 2)
        The reference keypoints (row i: id i) in the desired image.
    redetections : int
        How many times the tracker detected and matched anew (the first image included).
    """

    def __init__(self, **fields):
        self.__dict__.update(fields)

    @property
    def converged(self) -> bool:
        return self.status == "converged"

    @property
    def iterations(self) -> int:
        return max(len(self.t) - 1, 0)

    def __repr__(self) -> str:
        return (
            f"KeypointSimulationResult(status='{self.status}', iterations={self.iterations}, "
            f"final_translation_error={self.final_translation_error:.3g} m, "
            f"final_rotation_error={self.final_rotation_error:.3g} rad)"
        )


def _pose_error(cTo, cdTo):
    dTc = cdTo @ _core.inverse(cTo)
    return float(np.linalg.norm(dTc[:3, 3])), float(np.linalg.norm(_core.thetau(dTc[:3, :3])))


def reference_points_on_plane(camera, cdTo, pixels):
    """The plane points (n, 3), object frame, metres, that the desired pixels (n, 2) see."""
    n = np.asarray(_core.TexturedPlane.inverse_depth_plane(cdTo))
    m = np.asarray(camera.normalize(pixels))
    inv_z = m @ n[:2] + n[2]
    points_d = np.column_stack([m, np.ones(len(m))]) / inv_z[:, None]
    oTd = _core.inverse(cdTo)
    return points_d @ oTd[:3, :3].T + oTd[:3, 3], 1.0 / inv_z


# A Servo's status that ends a keypoint run, as the run's status.
_SERVO_STATUSES = {
    "too_few_points": "tracking_lost",
    "singular": "singular",
    "estimation_failed": "estimation_failed",
    "non_finite": "diverged",
}


def keypoint_servo(camera, points_o, cdTo, gain, robust, interaction, min_points):
    """The C++ ``Servo`` of a keypoint run: IBVS on the matched reference points.

    Parameters
    ----------
    camera : Camera
    points_o : array_like, shape (n, 3)
        The reference keypoints on the plane, object frame, metres (their ids are the rows).
    cdTo : array_like, shape (4, 4)
        Desired pose of the plane in the camera frame.
    gain : float
        lambda (1/s).
    robust : {None, 'huber', 'tukey'}
        The law's M-estimator (IRLS on the matched rows); None: the plain law.
    interaction : {'current', 'desired', 'mean'}
    min_points : int
        Fewer matched points: the status 'too_few_points'.

    Returns
    -------
    Servo
    """
    servo = _core.Servo(
        "ibvs",
        camera=camera,
        target=np.asarray(points_o, dtype=float),
        gain=gain,
        interaction=interaction,
        robust="none" if robust is None else robust,
        min_points=min_points,
    )
    servo.set_desired_pose(cdTo)
    return servo


def keypoint_servo_step(servo, camera, match, desired_depths, depth):
    """One ``Servo.update`` on the inliers of a frame's matches (their ids).

    Parameters
    ----------
    servo : Servo
        From `keypoint_servo`.
    camera : Camera
    match : KeypointMatch
    desired_depths : numpy.ndarray, shape (n,)
        Z* of every reference keypoint, metres.
    depth : {'homography', 'desired'}
        The current depths in L: from the homography's plane, or the desired depths (none
        given to the servo).

    Returns
    -------
    ServoOutput
        Raises ValueError when the homography gives no depth.
    """
    live = match.inlier_matches()
    ids = np.asarray(live.ids, dtype=np.int32)
    if depth == "desired" or live.count < 4:
        return servo.update(pixels=live.pixels, ids=ids)
    import cv2

    H, _ = cv2.findHomography(live.pixels, live.desired_pixels, 0)
    if H is None:
        raise ValueError("match: degenerate points, no homography")
    z = depths_from_homography(camera, live.pixels, H, desired_depths[live.ids])
    return servo.update(pixels=live.pixels, depths=z, ids=ids)


def simulate_keypoints(
    cTo,
    cdTo,
    *,
    camera=None,
    controller_camera=None,
    plane=None,
    detector="orb",
    features=500,
    gain=1.0,
    dt=0.1,
    max_time=20.0,
    robust=None,
    depth="homography",
    interaction="current",
    min_points=8,
    redetect_below=40,
    tolerance_px=0.5,
):
    """Servo a camera on the keypoints of a textured plane (IBVS on the matched points).

    Parameters
    ----------
    cTo, cdTo : array_like, shape (4, 4)
        Initial and desired poses of the plane in the camera frame.
    camera : Camera, optional
        Default ``keypoint_camera()`` (320 x 240). Without distortion: ``TexturedPlane``
        renders through the pinhole model.
    controller_camera : Camera, optional
        The servo's model of the camera (a calibrated one, say, with its distortion): it
        back-projects the reference keypoints onto the plane, gives the depths from the
        homography and undistorts the pixels in the law, while ``camera`` renders the images.
        Its image size must be the camera's. Default: ``camera``.
    plane : TexturedPlane, optional
        Default ``keypoint_plane()`` (a photograph mosaic, 1.5 x 1.0 m).
    detector : {'orb', 'akaze', 'sift'}, default 'orb'
    features : int, default 500
    gain : float, default 1.0
        lambda (1/s).
    dt : float, default 0.1
        Control period, s.
    max_time : float, default 20
        s.
    robust : {None, 'huber', 'tukey'}
        M-estimator weights on the matched points.
    depth : {'homography', 'desired'}, default 'homography'
        Depths in L: from the homography's plane, or the desired depths.
    interaction : {'current', 'desired', 'mean'}
    min_points : int, default 8
        Fewer inliers end the run 'tracking_lost'.
    redetect_below : int, default 40
        The tracker re-detects when fewer points survive KLT.
    tolerance_px : float, default 0.5
        Convergence: RMS inlier error below it, pixels.

    Returns
    -------
    KeypointSimulationResult
    """
    cTo = _checks.pose(cTo, "cTo")
    cdTo = _checks.pose(cdTo, "cdTo")
    camera = keypoint_camera() if camera is None else camera
    plane = keypoint_plane() if plane is None else plane
    if not isinstance(camera, _core.Camera):
        raise TypeError(f"camera: expected a Camera, got {type(camera).__name__}")
    if not isinstance(plane, _core.TexturedPlane):
        raise TypeError(f"plane: expected a TexturedPlane, got {type(plane).__name__}")
    if camera.has_distortion:  # the images would be pinhole ones read through a distortion
        raise ValueError(
            "camera: TexturedPlane renders through the pinhole model only; pass camera.pinhole()"
        )
    model = camera if controller_camera is None else controller_camera
    if not isinstance(model, _core.Camera):
        raise TypeError(
            f"controller_camera: expected a Camera, got {type(controller_camera).__name__}"
        )
    if (model.width, model.height) != (camera.width, camera.height):
        raise ValueError(
            f"controller_camera: image size {model.width} x {model.height} differs from the "
            f"camera's {camera.width} x {camera.height}"
        )
    if depth not in DEPTH_SOURCES or depth == "given":
        raise ValueError(f"depth: unknown '{depth}'; valid: 'homography', 'desired'")
    gain = _checks.real_number(gain, "gain", minimum=0.0, strict=True)
    dt = _checks.real_number(dt, "dt", minimum=0.0, strict=True)
    max_time = _checks.real_number(max_time, "max_time", minimum=0.0)
    min_points = _checks.integer(min_points, "min_points", minimum=4)
    tolerance_px = _checks.real_number(tolerance_px, "tolerance_px", minimum=0.0, strict=True)
    if cdTo[2, 3] <= 0.0:
        raise ValueError("cdTo: the plane must lie in front of the desired camera")

    matcher = KeypointMatcher(detector, features)
    desired_image = plane.render(camera, cdTo)
    matcher.set_reference(desired_image)
    # The texture points the reference keypoints see (the truth, for the match error) and the
    # servo's model of them, through its own camera model.
    true_points_o, _ = reference_points_on_plane(camera, cdTo, matcher.reference_pixels)
    ref_points_o, desired_depths = reference_points_on_plane(model, cdTo, matcher.reference_pixels)
    tracker = KeypointTracker(matcher, KltTracker(), redetect_below, reference_image=desired_image)
    servo = keypoint_servo(model, ref_points_o, cdTo, gain, robust, interaction, min_points)
    steps = int(math.floor(max_time / dt + 1e-9))
    h = {k: [] for k in ("t", "cTo", "matches", "inliers", "rms", "v", "redetected")}
    status = "max_time"
    max_match_error = None
    first_image = None
    for k in range(steps + 1):
        image = plane.render(camera, cTo)
        if first_image is None:
            first_image = image
        match = tracker.update(image)
        live = match.inlier_matches()
        h["t"].append(k * dt)
        h["cTo"].append(cTo)
        h["matches"].append(match.count)
        h["inliers"].append(live.count)
        h["redetected"].append(tracker.last_redetected)
        twist = np.zeros(6)
        if live.count < min_points:
            h["rms"].append(0.0)
            h["v"].append(twist)
            status = "tracking_lost"
            break
        pts_c = true_points_o[live.ids] @ cTo[:3, :3].T + cTo[:3, 3]
        if np.all(pts_c[:, 2] > 0):
            truth = np.asarray(camera.project(pts_c))
            err = float(np.max(np.linalg.norm(truth - live.pixels, axis=1)))
            max_match_error = err if max_match_error is None else max(max_match_error, err)
        rms = float(np.sqrt(np.mean(np.sum((live.pixels - live.desired_pixels) ** 2, axis=1))))
        h["rms"].append(rms)
        if rms < tolerance_px:
            h["v"].append(twist)
            status = "converged"
            break
        if k == steps:
            h["v"].append(twist)
            break
        try:
            out = keypoint_servo_step(servo, model, match, desired_depths, depth)
        except ValueError:  # enough inliers, but no depth from the homography
            h["v"].append(twist)
            status = "estimation_failed"
            break
        if out.status != "ok":
            h["v"].append(twist)
            status = _SERVO_STATUSES.get(out.status, "diverged")
            break
        twist = np.array(out.twist)
        h["v"].append(twist)
        nxt = _core.inverse(_core.exp_twist(twist, dt)) @ cTo
        if not np.all(np.isfinite(nxt)):
            status = "diverged"
            break
        cTo = nxt
    et, er = _pose_error(h["cTo"][-1], cdTo)
    return KeypointSimulationResult(
        status=status,
        t=np.array(h["t"]),
        cTo=np.array(h["cTo"]),
        matches=np.array(h["matches"], dtype=int),
        inliers=np.array(h["inliers"], dtype=int),
        error_rms_px=np.array(h["rms"]),
        velocity=np.array(h["v"]).reshape(-1, 6),
        redetected=np.array(h["redetected"], dtype=bool),
        max_match_error_px=max_match_error,
        final_translation_error=et,
        final_rotation_error=er,
        desired_image=desired_image,
        first_image=first_image,
        reference_pixels=matcher.reference_pixels,
        redetections=tracker.redetections,
    )
