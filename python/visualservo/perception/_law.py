"""IBVS on a varying set of matched points, computed with the library's features and law.

The seam for a compiled version: `matched_ibvs_step` takes one frame's `KeypointMatch` (ids,
current and desired pixels, inliers, homography), stacks only the rows of the matched inliers
(``ImagePointFeatures`` made for those k points, its L and e), weights them (M-estimator
weights W of `point_weights`, or given) and returns ``ControlLaw.compute(W L, W e)``:
v = -lambda (W L)^+ W e.
"""

from __future__ import annotations

import numpy as np

from .. import _checks, _core
from ._keypoints import KeypointMatch
from ._robust import ROBUST_METHODS, point_weights

__all__ = ["MatchedStep", "depths_from_homography", "matched_ibvs_step"]

DEPTH_SOURCES = ("desired", "homography", "given")


def depths_from_homography(camera, pixels, homography, desired_depths) -> np.ndarray:
    """Depths Z (k,) of coplanar points from the homography to the desired image.

    With H the pixel homography (current to desired), G = K^-1 H K normalized to a middle
    singular value of 1 is the Euclidean homography, Z* m* = Z G m for the normalized
    coordinates m, m*; so Z = Z* / (G m)_z, with Z* the points' depths in the desired view.

    Parameters
    ----------
    camera : Camera
        Its pinhole part is used: `pixels` are undistorted pixels.
    pixels : array_like, shape (k, 2)
        Current undistorted pixels.
    homography : array_like, shape (3, 3)
    desired_depths : array_like, shape (k,)
        Z* of the same points, metres (> 0).

    Returns
    -------
    numpy.ndarray, shape (k,)
        Metres. Raises ValueError when a depth would be non-positive or non-finite.
    """
    p = _checks.real_array(pixels, "pixels", (None, 2))
    H = _checks.real_array(homography, "homography", (3, 3))
    zd = _checks.real_array(desired_depths, "desired_depths", (len(p),))
    K = np.asarray(camera.K)
    G = np.linalg.inv(K) @ H @ K
    s = np.linalg.svd(G, compute_uv=False)
    if not s[1] > 0.0:
        raise ValueError("homography: singular")
    G /= s[1]
    m = np.column_stack([p, np.ones(len(p))]) @ np.linalg.inv(K).T
    w = m @ G[2]
    if np.median(w) < 0:
        w = -w
    with np.errstate(divide="ignore", invalid="ignore"):
        Z = zd / w
    if not np.all(np.isfinite(Z)) or np.any(Z <= 0.0):
        raise ValueError("homography: gives a non-positive or non-finite depth")
    return Z


class MatchedStep:
    """One control step on matched points.

    Attributes
    ----------
    output : ControlOutput
        The law's twist (camera frame, m/s and rad/s), status, rank, condition.
    ids : numpy.ndarray of int64, shape (k,)
        The reference ids of the rows used.
    weights : numpy.ndarray, shape (k,)
        The weight of each point (ones for the plain law).
    depths : numpy.ndarray, shape (k,)
        Depths used in L, metres.
    error : numpy.ndarray, shape (2 k,)
        e = s - s* (undistorted pixels), before weighting.
    """

    def __init__(self, output, ids, weights, depths, error):
        """Parameters
        ----------
        output : ControlOutput
            The law's output.
        ids : numpy.ndarray of int64, shape (k,)
            The reference ids of the rows used.
        weights : numpy.ndarray, shape (k,)
            The weight of each point.
        depths : numpy.ndarray, shape (k,)
            Depths used in L, metres.
        error : numpy.ndarray, shape (2 k,)
            e = s - s* (undistorted pixels), before weighting.
        """
        self.output = output
        self.ids = ids
        self.weights = weights
        self.depths = depths
        self.error = error

    @property
    def twist(self) -> np.ndarray:
        """The commanded camera twist (6,)."""
        return np.asarray(self.output.twist)

    def __repr__(self) -> str:
        return (
            f"MatchedStep(points={len(self.ids)}, status='{self.output.status}', "
            f"error_rms_px={np.sqrt(np.mean(self.error**2)) if self.error.size else 0.0:.3g})"
        )


def matched_ibvs_step(
    match,
    camera,
    desired_depths,
    law,
    *,
    depth="desired",
    depths=None,
    robust=None,
    weights=None,
    interaction="current",
    min_scale=1.0,
    min_points=4,
):
    """v = -lambda (W L)^+ W e on the inliers of one frame's matches (image points, eq. 2).

    Parameters
    ----------
    match : KeypointMatch
    camera : Camera
        Pixels are undistorted with it (``Camera.undistort``) before the features.
    desired_depths : array_like, shape (n,)
        Z* of every reference keypoint (indexed by id), metres (> 0).
    law : ControlLaw
    depth : {'desired', 'homography', 'given'}, default 'desired'
        Z of the current points in L: their desired depth, from the homography's plane
        (`depths_from_homography`), or `depths`.
    depths : array_like, shape (k_inliers,), optional
        With ``depth='given'``: the inliers' depths, metres.
    robust : {None, 'huber', 'tukey'}
        M-estimator weights of the errors (`point_weights`); None: the plain law.
    weights : array_like, shape (k_inliers,), optional
        Explicit weights in [0, 1] (instead of `robust`).
    interaction : {'current', 'desired', 'mean'}
        As ``ImagePointFeatures``.
    min_scale : float, default 1.0
        Pixels: the smallest MAD scale of the `robust` weights (`point_weights`).
    min_points : int, default 4
        Fewer inliers (or fewer points of non-zero weight than 3) raise ValueError.

    Returns
    -------
    MatchedStep
    """
    if not isinstance(match, KeypointMatch):
        raise TypeError(f"match: expected a KeypointMatch, got {type(match).__name__}")
    if not isinstance(camera, _core.Camera):
        raise TypeError(f"camera: expected a Camera, got {type(camera).__name__}")
    if not isinstance(law, _core.ControlLaw):
        raise TypeError(f"law: expected a ControlLaw, got {type(law).__name__}")
    if depth not in DEPTH_SOURCES:
        raise ValueError(f"depth: unknown '{depth}'; valid: " + ", ".join(DEPTH_SOURCES))
    if robust is not None and robust not in ROBUST_METHODS:
        raise ValueError(f"robust: unknown '{robust}'; valid: None, " + ", ".join(ROBUST_METHODS))
    zd_all = _checks.real_array(desired_depths, "desired_depths", (None,))
    if np.any(zd_all <= 0.0):
        raise ValueError("desired_depths: must be > 0")
    live = match.inlier_matches()
    k = live.count
    if k < max(min_points, 3):
        raise ValueError(f"match: {k} inliers, fewer than the {max(min_points, 3)} needed")
    if live.ids.max() >= len(zd_all):
        raise ValueError(
            f"desired_depths: {len(zd_all)} values but a match has id {live.ids.max()}"
        )
    pix = np.asarray(camera.undistort(live.pixels))
    pix_d = np.asarray(camera.undistort(live.desired_pixels))
    zd = zd_all[live.ids]
    if depth == "desired":
        z = zd
    elif depth == "homography":
        if live.homography is None:
            raise ValueError("match: no homography for depth='homography'")
        # The homography of the undistorted pixels (the plane's homography is exact there).
        import cv2

        H, _ = cv2.findHomography(pix, pix_d, 0)
        if H is None:
            raise ValueError("match: degenerate points, no homography")
        z = depths_from_homography(camera, pix, H, zd)
    else:
        z = _checks.real_array(depths, "depths", (k,))
        if np.any(z <= 0.0):
            raise ValueError("depths: must be > 0")
    features = _core.ImagePointFeatures(camera, interaction)
    features.set_desired(pix_d, zd)
    features.update(pix, z)
    L = np.asarray(features.interaction_matrix)
    e = np.asarray(features.error)
    if weights is not None:
        w = _checks.real_array(weights, "weights", (k,))
        if np.any(w < 0.0) or np.any(w > 1.0):
            raise ValueError("weights: must lie in [0, 1]")
    elif robust is not None:
        w = point_weights(e.reshape(-1, 2), robust, min_scale)
    else:
        w = np.ones(k)
    if np.count_nonzero(w > 0.0) < 3:
        raise ValueError("match: fewer than 3 points keep a non-zero weight")
    w2 = np.repeat(w, 2)
    out = law.compute(L * w2[:, None], e * w2)
    return MatchedStep(out, live.ids, w, z, e)
