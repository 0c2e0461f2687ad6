"""Dot detection and tracking: threshold, connected components, moment centroids, association.

The centroid bias
-----------------
The centroid of the image of a disc is not the projection of the disc's centre: under
perspective the nearer half of a tilted disc looks larger, so the area centroid of its
elliptical image is displaced from ``camera.project(centre)`` towards the nearer side. The
bias grows with the radius squared and the tilt and falls with the distance; it is zero for
a disc parallel to the image plane (an affine view). For a 1 cm radius disc 0.5 m from a
500 px camera it is 0.064 px at 20 degrees of tilt, 0.099 px at 40 degrees (0.149 px 10 cm off
the optical axis) and 0.087 px at 60 degrees (measured with ``dot_outline_centroids``; tested
in ``tests/python/test_imaging.py``, shown in ``notebooks/04_images.ipynb``). DotTracker reports
centroids; ``imaging.dot_outline_centroids`` gives their exact ground truth, and the servo
loop feeds the centroids to the controller as the projections of the model points (as a real
dot tracker does), so the bias acts as a small feature error.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np

from .. import _checks
from .._core import Camera, posit
from .._extras import require
from .images import as_gray

__all__ = ["DotDetection", "DotTracker", "detect_blobs"]

STATES = ("tracking", "not_found", "missing", "merged", "jumped")


@dataclass(frozen=True)
class DotDetection:
    """One frame's result.

    Attributes
    ----------
    pixels : numpy.ndarray, shape (n, 2), or None
        Dot centroids (u, v) in the model's point order, pixels as the image shows them; None
        when not valid (a missing measurement is absent, never NaN: docs/conventions.md,
        "Missing measurements").
    valid : bool
        True if every dot was found and associated (then `pixels` and `areas` are arrays).
    state : str
        'tracking', or why not: 'not_found' (no consistent set of dots), 'missing' (fewer
        blobs than dots), 'merged' (two dots in one blob), 'jumped' (a dot moved farther than
        the gate from its prediction).
    areas : numpy.ndarray, shape (n,), or None
        Blob areas (pixels) in model order; None when not valid.
    """

    pixels: np.ndarray | None
    valid: bool
    state: str
    areas: np.ndarray | None


def _centroids(gray: np.ndarray, binary: np.ndarray, dark: bool, min_area: int, max_area):
    """Sub-pixel centroids (m, 2) and areas (m,) of the connected components of `binary`."""
    cv2 = require("cv2")

    count, labels, stats, _ = cv2.connectedComponentsWithStats(binary, connectivity=8)
    h, w = gray.shape
    centroids, areas = [], []
    kernel = np.ones((3, 3), np.uint8)
    for k in range(1, count):
        x, y, bw, bh, area = stats[k]
        if area < min_area or (max_area is not None and area > max_area):
            continue
        if x == 0 or y == 0 or x + bw == w or y + bh == h:
            continue  # cut by the image border: its centroid is not the dot's
        x0, y0 = max(x - 3, 0), max(y - 3, 0)
        x1, y1 = min(x + bw + 3, w), min(y + bh + 3, h)
        roi = gray[y0:y1, x0:x1].astype(np.float64)
        inside = labels[y0:y1, x0:x1] == k
        near = cv2.dilate(inside.astype(np.uint8), kernel, iterations=2).astype(bool)
        ring = ~near & (labels[y0:y1, x0:x1] == 0)
        background = np.median(roi[ring]) if ring.any() else (roi.max() if dark else roi.min())
        core = roi[inside]
        foreground = core.min() if dark else core.max()
        contrast = background - foreground
        if abs(contrast) < 1e-9:
            continue
        # Intensity weights: 1 inside, the antialiased (partial) coverage at the edge, 0 outside.
        weight = np.clip((background - roi) / contrast, 0.0, 1.0) * near
        total = weight.sum()
        vv, uu = np.mgrid[y0:y1, x0:x1]
        centroids.append(((weight * uu).sum() / total, (weight * vv).sum() / total))
        areas.append(float(area))
    return np.array(centroids, dtype=np.float64).reshape(-1, 2), np.array(areas, dtype=np.float64)


def _blob_options(polarity, threshold, min_area, max_area):
    """The checked options of detect_blobs (also DotTracker's)."""
    if polarity not in ("dark", "bright"):
        raise ValueError(f"polarity: unknown '{polarity}'; valid: 'dark', 'bright'")
    if threshold is not None:
        threshold = _checks.real_number(threshold, "threshold", minimum=0.0, maximum=255.0)
    min_area = _checks.integer(min_area, "min_area", minimum=1, maximum=2**31 - 1)  # pixels
    if max_area is not None:
        max_area = _checks.integer(max_area, "max_area", minimum=min_area)
    return polarity, threshold, min_area, max_area


def _pixels(value, name: str, n: int) -> np.ndarray:
    return _checks.real_array(value, name, (n, 2))


def detect_blobs(image, polarity: str = "dark", threshold=None, min_area: int = 4, max_area=None):
    """Blobs of an image: (centroids (m, 2), areas (m,)), unordered.

    Thresholding (Otsu's when `threshold` is None), 8-connected components, and for each
    component the first moments of its intensity weights (antialiased edge pixels count with
    their partial coverage), giving sub-pixel centroids. Components touching the image border
    are left out (a dot cut by the border has a biased centroid): a dot leaving the image is
    then 'missing' for the tracker.

    Parameters
    ----------
    image : numpy.ndarray, uint8
        Grey (H, W), BGR or BGRA (H, W, 3 or 4).
    polarity : {'dark', 'bright'}
        Dots darker or brighter than the background.
    threshold : float, optional
        Grey level separating dots from the background; default Otsu's.
    min_area, max_area : int
        Accepted component areas (pixels).
    """
    cv2 = require("cv2")

    gray = as_gray(image, "image")
    polarity, threshold, min_area, max_area = _blob_options(polarity, threshold, min_area, max_area)
    dark = polarity == "dark"
    mode = cv2.THRESH_BINARY_INV if dark else cv2.THRESH_BINARY
    if threshold is None:
        _, binary = cv2.threshold(gray, 0, 1, mode | cv2.THRESH_OTSU)
    else:
        _, binary = cv2.threshold(gray, float(threshold), 1, mode)
    return _centroids(gray, binary, dark, int(min_area), max_area)


class DotTracker:
    """Tracks the dots of a point model in images, in the model's point order.

    Parameters
    ----------
    camera : Camera
        The camera of the images (size checked; K and distortion used by POSIT matching).
    model_points : array_like, shape (n, 3)
        The dots' centres in the object frame, metres (n >= 4 for POSIT matching).
    initial_pixels : array_like, shape (n, 2), optional
        A guess of the dots' pixels at the first frame: blobs are associated to it by the
        assignment of least total distance. Without it the first frame is matched by POSIT over
        the permutations of the blobs (least reprojection error).
    prior_cTo : array_like, shape (4, 4), optional
        For a symmetric model (a regular tetrahedron, a square) several permutations reproject
        equally well; among those within 0.5 px of the best, the one whose pose is nearest
        this prior is taken.
    polarity, threshold, min_area, max_area :
        As in ``detect_blobs``.
    gate : float, optional
        Largest distance (pixels) of a dot from its prediction before it counts as 'jumped';
        default 0.45 times the smallest distance between two dots in the previous frame.
    max_reprojection : float
        POSIT matching: the best permutation must reproject within this RMS (pixels).

    Notes
    -----
    After the first frame each dot is predicted at constant velocity from the last two
    frames and associated with the nearest blob. A lost frame is a state; the next call then
    re-acquires from the last valid pixels. See the module notes on the centroid bias.
    """

    def __init__(
        self,
        camera: Camera,
        model_points,
        *,
        initial_pixels=None,
        prior_cTo=None,
        polarity: str = "dark",
        threshold=None,
        min_area: int = 4,
        max_area=None,
        gate=None,
        max_reprojection: float = 2.0,
    ):
        if not isinstance(camera, Camera):
            raise TypeError(f"camera: expected a Camera, got {type(camera).__name__}")
        model = _checks.real_array(model_points, "model_points", (None, 3))
        if len(model) < 3 or np.max(np.abs(model)) > 1e100:
            raise ValueError(
                f"model_points: expected n >= 3 points within 1e100 m, got shape {model.shape}"
            )
        self.camera = camera
        self.model_points = model
        self.polarity, self.threshold, self.min_area, self.max_area = _blob_options(
            polarity, threshold, min_area, max_area
        )
        self.gate = (
            None if gate is None else _checks.real_number(gate, "gate", minimum=0.0, strict=True)
        )
        self.max_reprojection = _checks.real_number(
            max_reprojection, "max_reprojection", minimum=0.0, strict=True
        )
        self.prior_cTo = None if prior_cTo is None else _checks.pose(prior_cTo, "prior_cTo")
        if initial_pixels is not None:
            initial_pixels = _pixels(initial_pixels, "initial_pixels", len(model))
        self._guess = initial_pixels
        self._last = None
        self._before = None
        self._areas = None
        self.state = "not_found"

    def __repr__(self) -> str:
        return (
            f"DotTracker(points={len(self.model_points)}, polarity='{self.polarity}', "
            f"state='{self.state}')"
        )

    def reset(self, initial_pixels=None) -> None:
        """Forget the track; the next frame is matched from `initial_pixels` or by POSIT."""
        self._guess = (
            None
            if initial_pixels is None
            else _pixels(initial_pixels, "initial_pixels", len(self.model_points))
        )
        self._last = self._before = self._areas = None
        self.state = "not_found"

    def _lost(self, state: str) -> DotDetection:
        if self._last is not None:
            self._guess = self._last  # re-acquire near the last valid pixels
        self._last = self._before = None
        self.state = state
        return DotDetection(None, False, state, None)

    def _assign_to(self, guess: np.ndarray, blobs: np.ndarray):
        """Blob index per model point minimising the total distance to `guess`."""
        n, m = len(guess), len(blobs)
        d = np.linalg.norm(guess[:, None, :] - blobs[None, :, :], axis=2)
        if m <= 8:
            best, best_cost = None, np.inf
            for perm in itertools.permutations(range(m), n):
                cost = d[np.arange(n), perm].sum()
                if cost < best_cost:
                    best, best_cost = perm, cost
            return np.array(best)
        return np.argmin(d, axis=1)

    def _match_by_posit(self, blobs: np.ndarray):
        n, m = len(self.model_points), len(blobs)
        if m > 8:
            return None
        try:
            undistorted = self.camera.undistort(blobs)
        except ValueError:
            return None
        candidates = []
        for perm in itertools.permutations(range(m), n):
            estimate = posit(
                self.model_points, undistorted[list(perm)], self.camera.pinhole(), refine=True
            )
            if estimate.status in ("converged", "max_iterations"):
                candidates.append((estimate.reprojection_rms, perm, estimate.cTo))
        if not candidates:
            return None
        best = min(c[0] for c in candidates)
        if best > self.max_reprojection:
            return None
        near = [c for c in candidates if c[0] <= best + 0.5]
        if self.prior_cTo is not None and len(near) > 1:

            def distance(c):
                dR = c[2][:3, :3].T @ self.prior_cTo[:3, :3]
                angle = np.arccos(np.clip(0.5 * (np.trace(dR) - 1.0), -1.0, 1.0))
                return angle + np.linalg.norm(c[2][:3, 3] - self.prior_cTo[:3, 3]) / max(
                    np.linalg.norm(self.prior_cTo[:3, 3]), 1e-9
                )

            return np.array(min(near, key=distance)[1])
        return np.array(min(candidates, key=lambda c: c[0])[1])

    def track(self, image) -> DotDetection:
        """Detect and associate the dots of one frame (uint8 grey, BGR or BGRA).

        Raises
        ------
        ValueError
            Wrong dtype, shape or channel count, an empty image, or an image whose size is not
            the camera's. Losing the dots is a state of the result, not an error.
        """
        gray = as_gray(image, "image", self.camera)
        blobs, areas = detect_blobs(
            gray, self.polarity, self.threshold, self.min_area, self.max_area
        )
        n = len(self.model_points)
        if len(blobs) < n:
            if self._last is None:
                return self._lost("not_found")
            # Fewer blobs: two dots in one (a blob much larger than any dot was) or one gone.
            grown = len(areas) and areas.max() > self._merge_area(self._areas.max())
            return self._lost("merged" if grown else "missing")
        if self._last is None:
            order = (
                self._assign_to(self._guess, blobs)
                if self._guess is not None
                else self._match_by_posit(blobs)
            )
            if order is None:
                return self._lost("not_found")
            if len(set(order.tolist())) < n:
                return self._lost("merged")
            pixels = blobs[order]
            if self._guess is not None:
                gate = self._gate(self._guess)
                if np.max(np.linalg.norm(pixels - self._guess, axis=1)) > max(gate, 3.0) * 2:
                    return self._lost("not_found")
        else:
            prediction = self._last if self._before is None else 2 * self._last - self._before
            d = np.linalg.norm(prediction[:, None, :] - blobs[None, :, :], axis=2)
            order = np.argmin(d, axis=1)
            if np.max(d[np.arange(n), order]) > self._gate(self._last):
                return self._lost("jumped")  # no blob near a dot's prediction
            if len(set(order.tolist())) < n or np.any(areas[order] > self._merge_area(self._areas)):
                return self._lost("merged")  # two dots in one blob
            pixels = blobs[order]
        self._before, self._last = self._last, pixels
        self._areas = areas[order]
        self._guess = None
        self.state = "tracking"
        return DotDetection(pixels.copy(), True, "tracking", areas[order].copy())

    @staticmethod
    def _merge_area(area):
        """Area beyond which a blob holds more than the dot of `area` pixels: 25% more, plus
        the quantisation of a small blob's outline (about 2 sqrt(area) pixels)."""
        return 1.25 * area + 2.0 * np.sqrt(area)

    def _gate(self, pixels: np.ndarray) -> float:
        if self.gate is not None:
            return float(self.gate)
        d = np.linalg.norm(pixels[:, None, :] - pixels[None, :, :], axis=2)
        d[np.diag_indices_from(d)] = np.inf
        return max(0.45 * float(d.min()), 3.0)
