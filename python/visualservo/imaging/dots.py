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

import functools
import itertools
from dataclasses import dataclass

import numpy as np

from .. import _checks
from .._core import Camera, posit
from .._extras import require
from .images import as_gray

__all__ = ["DotDetection", "DotTracker", "detect_blobs"]

STATES = ("tracking", "not_found", "missing", "merged", "jumped", "ambiguous")
#: A dot's blob: contrast against its local background at least this many times the
#: background's standard deviation (blobs of pure sensor noise reach about 3)...
MIN_CONTRAST_TO_NOISE = 4.0
#: ...and filling at least this fraction of its bounding box (an ellipse fills pi / 4 whatever
#: its size; 0.3 keeps one seen at 70 degrees and turned 45 degrees in the image).
MIN_FILL = 0.3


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
        the gate from its prediction), 'ambiguous' (a symmetric model matched without a guess
        or prior: several orders of the dots fit equally, with different poses; give
        ``initial_pixels`` or ``prior_cTo``).
    areas : numpy.ndarray, shape (n,), or None
        Blob areas (pixels) in model order; None when not valid.
    """

    pixels: np.ndarray | None
    valid: bool
    state: str
    areas: np.ndarray | None


_NOISE_KERNEL = np.array([[1.0, -2.0, 1.0], [-2.0, 4.0, -2.0], [1.0, -2.0, 1.0]])


#: Up to this many blobs, each is measured in its own window (cheaper than whole-image arrays).
_FEW_BLOBS = 64


def _few_centroids(gray, labels, stats, index, dark: bool, sigma: float):
    """_centroids blob by blob in a window around each (the same definitions)."""
    cv2 = require("cv2")

    h, w = gray.shape
    out = []
    kernel = np.ones((3, 3), np.uint8)
    for k in index:
        x, y, bw, bh, area = stats[k]
        x0, y0 = max(x - 4, 0), max(y - 4, 0)
        x1, y1 = min(x + bw + 4, w), min(y + bh + 4, h)
        roi = gray[y0:y1, x0:x1].astype(np.float64)
        window = labels[y0:y1, x0:x1]
        inside = window == k
        near = cv2.dilate(inside.astype(np.uint8), kernel, iterations=2).astype(bool)
        outer = cv2.dilate(inside.astype(np.uint8), kernel, iterations=4).astype(bool)
        ring = outer & ~near & (window == 0)
        core = roi[inside]
        foreground = core.min() if dark else core.max()
        if ring.any():
            background, spread = roi[ring].mean(), roi[ring].std()
        else:
            free = labels == 0
            background = (
                float(np.median(gray[::3, ::3][free[::3, ::3]])) if free.any() else roi.mean()
            )
            spread = 0.0
        contrast = background - foreground
        if abs(contrast) < 1e-9:
            continue
        weight = np.clip((background - roi) / contrast, 0.0, 1.0) * (
            near & ((window == 0) | inside)
        )
        total = weight.sum()
        if not total > 0:
            continue
        vv, uu = np.mgrid[y0:y1, x0:x1]
        snr = abs(contrast) / max(spread, sigma, 1.0)
        out.append(
            ((weight * uu).sum() / total, (weight * vv).sum() / total, area, snr, area / (bw * bh))
        )
    if not out:
        return np.zeros((0, 2)), np.zeros(0), np.zeros(0), np.zeros(0)
    a = np.array(out, dtype=np.float64)
    return a[:, :2].copy(), a[:, 2].copy(), a[:, 3].copy(), a[:, 4].copy()


def _centroids(gray: np.ndarray, binary: np.ndarray, dark: bool, min_area: int, max_area):
    """Sub-pixel centroids (m, 2), areas (m,) and contrasts (m,) of the components of `binary`.

    Vectorised over the components (no Python loop per blob): the background of a blob is the
    mean grey level of the ring 3 to 4 pixels around it (pixels of no component), its
    foreground its darkest (brightest) pixel, and its centroid the first moments of the
    intensity weights within 2 pixels of it (1 inside, the antialiased coverage at the edge).
    A blob without a ring of its own (blobs closer than about 6 pixels) takes the median of the
    pixels of no blob as its background. Also returned: the contrast over the noise (the larger
    of the ring's deviation and the image's, a robust Laplacian estimate; a blob of noise has
    about 3 or less) and the fill of its bounding box (an elliptical dot about pi / 4)."""
    cv2 = require("cv2")

    count, labels, stats, _ = cv2.connectedComponentsWithStats(binary, connectivity=8)
    h, w = gray.shape
    x, y, bw, bh, area = (stats[:, j] for j in range(5))
    keep = (area >= min_area) & (x > 0) & (y > 0) & (x + bw < w) & (y + bh < h)
    if max_area is not None:
        keep &= area <= max_area
    keep[0] = False  # the background component
    empty = np.zeros((0, 2)), np.zeros(0), np.zeros(0), np.zeros(0)
    if not keep.any():
        return empty
    # The image's noise, robust to the sparse edges of dots: the MAD of a Laplacian whose
    # response to white noise of deviation sigma has deviation 6 sigma (Immerkaer 1996), on
    # every third pixel.
    laplacian = cv2.filter2D(gray, cv2.CV_32F, _NOISE_KERNEL)[1:-1:3, 1:-1:3]
    sigma = 1.4826 * float(np.median(np.abs(laplacian))) / 6.0 if laplacian.size else 0.0
    if np.count_nonzero(keep) <= _FEW_BLOBS:
        return _few_centroids(gray, labels, stats, np.nonzero(keep)[0], dark, sigma)
    # Labels of the kept components only (0 elsewhere), as float32 for the max-filters (exact
    # up to 2^24 components).
    relabel = np.where(keep, np.arange(count), 0).astype(np.float32)
    kept = relabel[labels]
    near = cv2.dilate(kept, np.ones((5, 5), np.uint8))  # within 2 px: the weights' support
    outer = cv2.dilate(kept, np.ones((9, 9), np.uint8))  # within 4 px
    free = labels == 0
    ring = free & (near == 0) & (outer > 0)
    g = gray.astype(np.float64)
    ring_label = outer[ring].astype(np.intp)
    n_ring = np.bincount(ring_label, minlength=count).astype(np.float64)
    sum_ring = np.bincount(ring_label, weights=g[ring], minlength=count)
    sq_ring = np.bincount(ring_label, weights=g[ring] ** 2, minlength=count)
    inside = kept > 0
    inside_label = kept[inside].astype(np.intp)
    if dark:
        fg = np.full(count, np.inf)
        np.minimum.at(fg, inside_label, g[inside])
    else:
        fg = np.full(count, -np.inf)
        np.maximum.at(fg, inside_label, g[inside])
    # A blob without ring pixels of its own (crowded blobs, closer than about 6 px: a ring
    # pixel counts for the highest-numbered blob near it) takes the median background.
    fallback = float(np.median(gray[::3, ::3][free[::3, ::3]])) if free.any() else float(g.mean())
    with np.errstate(invalid="ignore", divide="ignore"):
        background = np.where(n_ring > 0, sum_ring / n_ring, fallback)
        spread = np.sqrt(np.maximum(sq_ring / n_ring - (sum_ring / n_ring) ** 2, 0.0))
        spread = np.where(n_ring > 0, spread, 0.0)
        contrast = background - fg
    keep &= np.isfinite(contrast) & (np.abs(contrast) >= 1e-9)
    # Weights in the 2-pixel neighbourhood of each kept blob (another blob's pixels excluded).
    support = (near > 0) & (free | inside)
    k = np.where(inside, kept, near)[support].astype(np.intp)  # a blob's own pixels are its
    ok = keep[k]
    k = k[ok]
    vv, uu = np.nonzero(support)
    vv, uu = vv[ok], uu[ok]
    with np.errstate(invalid="ignore", divide="ignore"):
        weight = np.clip((background[k] - g[support][ok]) / contrast[k], 0.0, 1.0)
    total = np.bincount(k, weights=weight, minlength=count)
    su = np.bincount(k, weights=weight * uu, minlength=count)
    sv = np.bincount(k, weights=weight * vv, minlength=count)
    keep &= total > 0
    index = np.nonzero(keep)[0]
    if len(index) == 0:
        return empty
    centroids = np.column_stack([su[index] / total[index], sv[index] / total[index]])
    with np.errstate(invalid="ignore", divide="ignore"):
        snr = np.abs(contrast[index]) / np.maximum(np.maximum(spread[index], sigma), 1.0)
    fill = area[index] / (bw[index] * bh[index]).astype(np.float64)
    return centroids, area[index].astype(np.float64), snr, fill


def _pose_distance(aTb: np.ndarray, cTd: np.ndarray) -> float:
    """Rotation angle (rad) between two poses plus their translation difference relative to
    the first's distance."""
    dR = aTb[:3, :3].T @ cTd[:3, :3]
    angle = float(np.arccos(np.clip(0.5 * (np.trace(dR) - 1.0), -1.0, 1.0)))
    scale = max(float(np.linalg.norm(aTb[:3, 3])), 1e-9)
    return angle + float(np.linalg.norm(aTb[:3, 3] - cTd[:3, 3])) / scale


def _spread_basis(model: np.ndarray) -> list:
    """Indices of 4 well-spread model points: the farthest from the centroid, the farthest
    from it, the farthest from their line, then the farthest from their plane (or, for a flat
    model, from the three chosen)."""
    centred = model - model.mean(axis=0)
    a = int(np.argmax(np.linalg.norm(centred, axis=1)))
    b = int(np.argmax(np.linalg.norm(model - model[a], axis=1)))
    axis = (model[b] - model[a]) / max(np.linalg.norm(model[b] - model[a]), 1e-300)
    off = (model - model[a]) - np.outer((model - model[a]) @ axis, axis)
    c = int(np.argmax(np.linalg.norm(off, axis=1)))
    normal = np.cross(model[b] - model[a], model[c] - model[a])
    height = np.abs((model - model[a]) @ normal)
    if height.max() > 1e-9 * np.linalg.norm(normal) * np.ptp(model, axis=0).max():
        d = int(np.argmax(height))
    else:
        spread = sum(np.linalg.norm(model - model[j], axis=1) for j in (a, b, c))
        spread[[a, b, c]] = -1.0
        d = int(np.argmax(spread))
    return [a, b, c, d]


def _predict_from_four(model: np.ndarray, basis: list, chosen: np.ndarray, K: np.ndarray):
    """Undistorted pixels (T, n, 2) of every model point predicted by the pose that puts the
    model points `basis` (4 indices) on the pixels `chosen` (T, 4, 2), for all T choices at
    once; NaN where a choice gives no pose (degenerate, or points behind the camera).

    A flat model (all points on one plane): the homography of the 4 correspondences (exact
    under perspective) maps the plane's coordinates of every point. Otherwise: POSIT's
    iterations (scaled orthographic projection corrected by the depths, DeMenthon and Davis
    1995) on the 4 points, a few passes, then the pinhole projection of the model."""
    centred = model - model.mean(axis=0)
    _, sv, vt = np.linalg.svd(centred, full_matrices=False)
    Kinv = np.linalg.inv(K)
    T = len(chosen)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        if sv[2] <= 1e-9 * sv[0]:
            plane = centred @ vt[:2].T  # (n, 2) coordinates in the model's plane
            H = _square_to_quad(chosen) @ np.linalg.inv(_square_to_quad(plane[basis][None])[0])
            h = np.einsum("tij,nj->tni", H, np.column_stack([plane, np.ones(len(model))]))
            return h[:, :, :2] / h[:, :, 2:]
        M = model[basis]
        A = M[1:] - M[0]  # (3, 3), invertible: the basis is not flat
        B = np.linalg.inv(A)
        x = chosen @ Kinv[:2, :2].T + Kinv[:2, 2]  # normalised image coordinates (T, 4, 2)
        eps = np.zeros((T, 3))
        x0, y0 = x[:, :1, 0], x[:, :1, 1]
        for _ in range(8):
            row_i = (x[:, 1:, 0] * (1.0 + eps) - x0) @ B.T  # (f / Z0) times R's first row
            row_j = (x[:, 1:, 1] * (1.0 + eps) - y0) @ B.T  # ... and its second
            nI = np.sqrt(np.einsum("ti,ti->t", row_i, row_i))
            nJ = np.sqrt(np.einsum("ti,ti->t", row_j, row_j))
            i, j = row_i / nI[:, None], row_j / nJ[:, None]
            k = _cross(i, j)
            k /= np.sqrt(np.einsum("ti,ti->t", k, k))[:, None]
            Z0 = 1.0 / np.sqrt(nI * nJ)
            eps = (k @ A.T) / Z0[:, None]
        R = np.stack([i, _cross(k, i), k], axis=1)  # (T, 3, 3), rows i, j, k
        t = np.column_stack([x[:, 0, 0] * Z0, x[:, 0, 1] * Z0, Z0])
        p = np.einsum("tij,nj->tni", R, model - M[0]) + t[:, None, :]
        p[p[:, :, 2] <= 0] = np.nan
        h = p @ K.T
        return h[:, :, :2] / h[:, :, 2:]


@functools.lru_cache(maxsize=8)
def _ordered_choices(m: int) -> np.ndarray:
    """Every ordered choice of 4 of m indices, (m! / (m - 4)!, 4) (read-only, cached)."""
    out = np.array(list(itertools.permutations(range(m), 4)), dtype=np.intp).reshape(-1, 4)
    out.flags.writeable = False
    return out


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise cross products of (T, 3) arrays."""
    return np.column_stack(
        [
            a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1],
            a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2],
            a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0],
        ]
    )


def _square_to_quad(q: np.ndarray) -> np.ndarray:
    """Homographies (T, 3, 3) taking the unit square's corners (0, 0), (1, 0), (1, 1), (0, 1)
    to the 4 points q (T, 4, 2) (Heckbert's closed form; inf or NaN when 3 are collinear)."""
    x, y = q[..., 0], q[..., 1]
    sx, sy = x[:, 0] - x[:, 1] + x[:, 2] - x[:, 3], y[:, 0] - y[:, 1] + y[:, 2] - y[:, 3]
    dx1, dx2 = x[:, 1] - x[:, 2], x[:, 3] - x[:, 2]
    dy1, dy2 = y[:, 1] - y[:, 2], y[:, 3] - y[:, 2]
    den = dx1 * dy2 - dx2 * dy1
    g = (sx * dy2 - dx2 * sy) / den
    h = (dx1 * sy - sx * dy1) / den
    H = np.empty((len(q), 3, 3))
    H[:, 0] = np.column_stack(
        [x[:, 1] - x[:, 0] + g * x[:, 1], x[:, 3] - x[:, 0] + h * x[:, 3], x[:, 0]]
    )
    H[:, 1] = np.column_stack(
        [y[:, 1] - y[:, 0] + g * y[:, 1], y[:, 3] - y[:, 0] + h * y[:, 3], y[:, 0]]
    )
    H[:, 2] = np.column_stack([g, h, np.ones(len(q))])
    return H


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
    gray = as_gray(image, "image")
    polarity, threshold, min_area, max_area = _blob_options(polarity, threshold, min_area, max_area)
    return _blobs(gray, polarity, threshold, min_area, max_area)[:2]


def _blobs(gray, polarity, threshold, min_area, max_area):
    """detect_blobs on a checked grey image, with each blob's contrast-to-noise and fill."""
    cv2 = require("cv2")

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
        POSIT matching: the best permutation must reproject within this RMS (pixels); and in
        every frame, a detection is valid only if a pose of the model reprojects onto it
        within this RMS (blobs that happen to lie near the predictions, such as specks or
        noise, are not the dots).

    Notes
    -----
    After the first frame each dot is predicted at constant velocity from the last two
    frames and associated with the nearest blob; only a window around the predictions (or
    around a guess) is searched for blobs. A lost frame is a state; the next call then
    re-acquires from the last valid pixels, or, when the dots are no longer there, anywhere in
    the image by POSIT matching (of the orders a symmetric model fits, the one nearest the pose
    at which the dots were lost: the order is kept). See the module notes on the centroid bias.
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
        self._lost_at = None  # the pose cTo at which the dots were last seen, once lost
        self.state = "not_found"

    def __repr__(self) -> str:
        return (
            f"DotTracker(points={len(self.model_points)}, polarity='{self.polarity}', "
            f"state='{self.state}')"
        )

    def reset(self, initial_pixels=None) -> None:
        """Forget the track; the next frame is matched from `initial_pixels` or by POSIT.

        Parameters
        ----------
        initial_pixels : array_like, shape (n, 2), optional
            Approximate pixels (u, v) of the n model points, in model order; None: POSIT.
        """
        self._guess = (
            None
            if initial_pixels is None
            else _pixels(initial_pixels, "initial_pixels", len(self.model_points))
        )
        self._last = self._before = self._areas = self._lost_at = None
        self.state = "not_found"

    def _lost(self, state: str) -> DotDetection:
        if self._last is not None:
            self._guess = self._last  # re-acquire near the last valid pixels
            self._lost_at = self._pose_of(self._last)  # ... or anywhere, in the same order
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

    def _pose_of(self, pixels: np.ndarray):
        """The pose cTo (4, 4) that POSIT (refined) gives for `pixels` in model order, or None."""
        if len(self.model_points) < 4:
            return None
        try:
            estimate = posit(
                self.model_points,
                self.camera.undistort(pixels),
                self.camera.pinhole(),
                refine=True,
            )
        except ValueError:
            return None
        return estimate.cTo if estimate.status in ("converged", "max_iterations") else None

    def _first(self, blobs: np.ndarray, guess, prior):
        """The order of `blobs` (index per model point) without a previous frame: from `guess`
        (pixels) or by POSIT matching (a symmetric model's order: the pose nearest `prior`);
        or the state that says why not."""
        n = len(self.model_points)
        if len(blobs) < n:
            return "not_found"
        order = (
            self._assign_to(guess, blobs)
            if guess is not None
            else self._match_by_posit(blobs, prior)
        )
        if order is None:
            return "not_found"
        if isinstance(order, str):
            return order
        if len(set(order.tolist())) < n:
            return "merged"
        if guess is not None:
            gate = self._gate(guess)
            if np.max(np.linalg.norm(blobs[order] - guess, axis=1)) > max(gate, 3.0) * 2:
                return "not_found"
        return order

    def _match_by_posit(self, blobs: np.ndarray, prior=None):
        n, m = len(self.model_points), len(blobs)
        if m > 8:
            return None
        try:
            undistorted = self.camera.undistort(blobs)
        except ValueError:
            return None
        candidates = []
        perms = (
            itertools.permutations(range(m), n)
            if n <= 4
            else self._hypotheses(undistorted)  # 8! = 40,320 POSIT calls otherwise
        )
        for perm in perms:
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
        if prior is not None and len(near) > 1:
            return np.array(min(near, key=lambda c: _pose_distance(prior, c[2]))[1])
        if any(_pose_distance(c[2], near[0][2]) > 1e-2 for c in near[1:]):
            # A symmetric model (a square, a regular tetrahedron): several orders fit as well,
            # with different poses. Taking one would command a motion toward an arbitrary goal.
            return "ambiguous"
        return np.array(min(candidates, key=lambda c: c[0])[1])

    def _hypotheses(self, undistorted: np.ndarray, keep_within: float = 3.0) -> list:
        """Candidate orders of the blobs for a model of 5 or more points: every ordered choice
        of 4 blobs for 4 well-spread model points gives a pose, which predicts where every dot
        is; each dot takes its nearest blob. The orders whose prediction is within
        `keep_within` px RMS of the best are returned (a symmetric model gives several), for
        the full refined POSIT. All the choices at once (numpy, no loop per choice): a
        homography for a flat model, scaled-orthographic iterations (POSIT's) otherwise."""
        model = self.model_points
        m = len(undistorted)
        K = np.asarray(self.camera.pinhole().K)
        tuples = _ordered_choices(m)
        predicted = _predict_from_four(model, _spread_basis(model), undistorted[tuples], K)
        with np.errstate(invalid="ignore", over="ignore"):
            diff = predicted[:, :, None, :] - undistorted[None, None, :, :]
            d = np.sqrt(np.einsum("tnmc,tnmc->tnm", diff, diff))
        d[~np.isfinite(d)] = np.inf
        order = np.argmin(d, axis=2)  # (T, n): the nearest blob of each predicted dot
        nearest = np.take_along_axis(d, order[:, :, None], axis=2)[:, :, 0]
        with np.errstate(invalid="ignore", over="ignore"):
            rms = np.sqrt(np.mean(nearest**2, axis=1))
        ranked = np.sort(order, axis=1)
        ok = np.isfinite(rms) & np.all(np.diff(ranked, axis=1) > 0, axis=1)  # one blob each
        if not ok.any():
            return []
        best = rms[ok].min()
        keep = ok & (rms <= best + keep_within)
        return sorted({tuple(o) for o in order[keep].tolist()})

    def track(self, image) -> DotDetection:
        """Detect and associate the dots of one frame (uint8 grey, BGR or BGRA).

        Parameters
        ----------
        image : numpy.ndarray of uint8, shape (H, W), (H, W, 1), (H, W, 3) or (H, W, 4)
            The frame, the camera's width x height.

        Raises
        ------
        ValueError
            Wrong dtype, shape or channel count, an empty image, or an image whose size is not
            the camera's. Losing the dots is a state of the result, not an error.
        """
        gray = as_gray(image, "image", self.camera)
        blobs, areas = self._measure(gray, self._window(gray.shape))
        n = len(self.model_points)
        guess = self._guess
        if self._last is None:
            order = self._first(blobs, guess, self.prior_cTo)
            if isinstance(order, str) and self._lost_at is not None:
                # Not where they were lost: the whole image, matched by POSIT, the order of a
                # symmetric model being the one nearest the pose they were lost at.
                everywhere, all_areas = self._measure(gray, None)
                retry = self._first(everywhere, None, self._lost_at)
                if not isinstance(retry, str):
                    order, blobs, areas, guess = retry, everywhere, all_areas, None
            if isinstance(order, str):
                return self._lost(order)
            pixels = blobs[order]
        elif len(blobs) < n:
            # Fewer blobs: two dots in one (a blob much larger than any dot was) or one gone.
            grown = len(areas) and areas.max() > self._merge_area(self._areas.max())
            return self._lost("merged" if grown else "missing")
        else:
            # At constant velocity from the last two frames, else where they were last (a
            # motion that reverses each frame, as a saturated loop's chatter does, puts the dots
            # twice their step from the constant-velocity prediction but one step from the
            # last pixels).
            predictions = [self._last]
            if self._before is not None:
                predictions.insert(0, 2 * self._last - self._before)
            for prediction in predictions:
                d = np.linalg.norm(prediction[:, None, :] - blobs[None, :, :], axis=2)
                order = np.argmin(d, axis=1)
                if np.max(d[np.arange(n), order]) <= self._gate(self._last):
                    break
            else:
                return self._lost("jumped")  # no blob near a dot's prediction
            if len(set(order.tolist())) < n or np.any(areas[order] > self._merge_area(self._areas)):
                return self._lost("merged")  # two dots in one blob
            pixels = blobs[order]
        predicted = guess if self._last is None else prediction
        if predicted is not None and self._ambiguous(predicted, blobs, areas, order):
            # A second blob as near a prediction as the gate allows: which one is the dot is
            # unknown (clutter, a field of specks).
            return self._lost("not_found" if self._last is None else "jumped")
        if not self._consistent(pixels):
            # Blobs near the predictions that no pose of the model explains (specks, noise).
            return self._lost("not_found" if self._last is None else "jumped")
        self._before, self._last = self._last, pixels
        self._areas = areas[order]
        self._guess = self._lost_at = None
        self.state = "tracking"
        return DotDetection(pixels.copy(), True, "tracking", areas[order].copy())

    def _measure(self, gray: np.ndarray, window):
        """Centroids (m, 2) and areas (m,) of the dot-like blobs of `gray` in `window` (u0, v0,
        u1, v1) or the whole image (None): clear of the local background's noise and compact
        (a disc's image fills pi / 4 of its box; a speck of noise or a streak does not pass)."""
        u0, v0, u1, v1 = (0, 0, gray.shape[1], gray.shape[0]) if window is None else window
        blobs, areas, snr, fill = _blobs(
            gray[v0:v1, u0:u1], self.polarity, self.threshold, self.min_area, self.max_area
        )
        dotlike = (snr >= MIN_CONTRAST_TO_NOISE) & (fill >= MIN_FILL)
        return blobs[dotlike] + np.array([u0, v0], dtype=np.float64), areas[dotlike]

    def _window(self, shape) -> tuple | None:
        """Pixel box (u0, v0, u1, v1) where the dots can be in this frame, or None (the whole
        image): around the predictions (and the last pixels) by the gate, the dots' size and
        the ring that measures their background; around a guess by twice the gate and half the
        dots' spacing (a dot is no larger, else two would merge). Blobs cut by the box's edge
        are left out, as at the image's border. Everything the association looks at (the
        nearest blob, a rival within the gate) is inside."""
        if self._last is not None:
            predicted = self._last if self._before is None else 2 * self._last - self._before
            centres = np.vstack([predicted, self._last])
            reach = self._gate(self._last) + 2.0 * float(np.sqrt(self._areas.max())) + 8.0
        elif self._guess is not None:
            centres = self._guess
            d = np.linalg.norm(centres[:, None, :] - centres[None, :, :], axis=2)
            d[np.diag_indices_from(d)] = np.inf
            spacing = float(d.min()) if len(centres) > 1 else 0.0
            reach = 2.0 * max(self._gate(centres), 3.0) + 0.5 * spacing + 8.0
        else:
            return None
        h, w = shape
        lo, hi = centres.min(axis=0) - reach, centres.max(axis=0) + reach
        if not (np.all(np.isfinite(lo)) and np.all(np.isfinite(hi))):
            return None
        u0, v0 = max(int(np.floor(lo[0])), 0), max(int(np.floor(lo[1])), 0)
        u1, v1 = min(int(np.ceil(hi[0])) + 1, w), min(int(np.ceil(hi[1])) + 1, h)
        if u1 - u0 < 3 or v1 - v0 < 3 or (u1 - u0) * (v1 - v0) > 0.5 * w * h:
            return None  # off the image (the dots are lost anyway), or most of it
        return u0, v0, u1, v1

    def _ambiguous(self, predicted, blobs, areas, order) -> bool:
        """True if some dot has, within the gate of its prediction, another blob at least half
        the size of the one it was given (a speck of noise at a dot's edge does not count)."""
        gate = self._gate(predicted)
        d = np.linalg.norm(predicted[:, None, :] - blobs[None, :, :], axis=2)
        rival = (d <= gate) & (areas[None, :] >= 0.5 * areas[order][:, None])
        rival[np.arange(len(order)), order] = False
        return bool(rival.any())

    def _consistent(self, pixels: np.ndarray) -> bool:
        """True if a pose of the model reprojects onto `pixels` within max_reprojection (RMS,
        pixels): POSIT refined on the undistorted pixels. Models of 3 points pass."""
        if len(self.model_points) < 4:
            return True
        try:
            undistorted = self.camera.undistort(pixels)
            estimate = posit(self.model_points, undistorted, self.camera.pinhole(), refine=True)
        except ValueError:
            return False
        return (
            estimate.status in ("converged", "max_iterations")
            and estimate.reprojection_rms <= self.max_reprojection
        )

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
