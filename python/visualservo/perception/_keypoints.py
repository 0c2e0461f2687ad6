"""Keypoint detection, descriptor matching and outlier rejection (OpenCV).

A `KeypointMatcher` holds the keypoints of a reference (desired) image, each with an id (its
index among the reference keypoints). `match(image)` detects keypoints in a new image, matches
their descriptors to the reference (nearest neighbour with Lowe's ratio test, one match per
reference id) and rejects the outliers with RANSAC: a homography for a planar scene, the
fundamental matrix otherwise. The result is a `KeypointMatch`: the ids, the current and desired
pixels, the inlier mask and the homography (current pixels to desired pixels).
"""

from __future__ import annotations

import numpy as np

from .. import _checks
from ._images import gray8

__all__ = ["DETECTORS", "KeypointMatch", "KeypointMatcher"]

DETECTORS = ("orb", "akaze", "sift")
_MODELS = ("homography", "fundamental")


def _spread(pixels, response, shape, count, cells=(8, 6)) -> np.ndarray:
    """Indices of at most `count` keypoints spread over the image: the strongest of each cell
    of a grid first (count / cells each), then the strongest of the others.

    `pixels` (n, 2) and `response` (n,) of the keypoints; `shape` (H, W) of the image.
    """
    n = len(pixels)
    order = np.argsort(-response, kind="stable")
    if n <= count:
        return np.arange(n)
    h, w = shape
    cx = np.minimum((pixels[:, 0] * (cells[0] / w)).astype(np.int64), cells[0] - 1)
    cy = np.minimum((pixels[:, 1] * (cells[1] / h)).astype(np.int64), cells[1] - 1)
    cell = (cy * cells[0] + cx)[order]
    # Rank of each keypoint within its cell, strongest first: group by cell, keeping the order.
    by_cell = np.argsort(cell, kind="stable")
    grouped = cell[by_cell]
    starts = np.flatnonzero(np.r_[True, grouped[1:] != grouped[:-1]])
    sizes = np.diff(np.r_[starts, n])
    rank = np.empty(n, np.int64)
    rank[by_cell] = np.arange(n) - np.repeat(starts, sizes)
    first = rank < max(1, count // (cells[0] * cells[1]))
    return np.concatenate([order[first], order[~first]])[:count]


def _create_detector(cv2, detector: str, features: int):
    if detector == "orb":
        # A low FAST threshold: rendered textures have softer corners than camera images (at 20
        # the smooth noise plane loses its track). Twice the keypoints wanted are detected, then
        # spread over the image (`_spread`): ORB's strongest corners cluster on the most
        # textured part of a scene. Five pyramid levels 1.3 apart span nearly the scale range
        # of eight 1.2 apart (2.9x against 3.6x) on 15 % less image: 11.0 ms per 640 x 480
        # frame instead of 18.8 (medians of one run of the bench's match) with more inliers.
        return cv2.ORB_create(
            nfeatures=2 * features,
            fastThreshold=12,
            edgeThreshold=15,
            patchSize=15,
            nlevels=5,
            scaleFactor=1.3,
        )
    if detector == "sift":
        return cv2.SIFT_create(nfeatures=features)
    if detector == "akaze":
        make = getattr(cv2, "AKAZE_create", None)
        if make is None and hasattr(cv2, "xfeatures2d"):
            make = getattr(cv2.xfeatures2d, "AKAZE_create", None)
        if make is None:
            raise RuntimeError(
                "detector: this OpenCV build has no AKAZE (OpenCV 5 moved it to the contrib "
                "modules); pip install opencv-contrib-python-headless, or use 'orb' or 'sift'"
            )
        return make()
    raise ValueError(f"detector: unknown '{detector}'; valid: " + ", ".join(DETECTORS))


class KeypointMatch:
    """The keypoints of one image matched to the reference (desired) image.

    Attributes
    ----------
    ids : numpy.ndarray of int64, shape (k,)
        Index of each matched point among the reference keypoints (distinct).
    pixels : numpy.ndarray, shape (k, 2)
        Their pixels in the current image (u, v), as the image shows them.
    desired_pixels : numpy.ndarray, shape (k, 2)
        Their pixels in the reference image.
    inliers : numpy.ndarray of bool, shape (k,)
        True for the matches the RANSAC model keeps (all False when no model was found).
    homography : numpy.ndarray, shape (3, 3), or None
        H with desired ~ H [u, v, 1]^t (pixels), H[2, 2] = 1, fitted to the inliers; None for
        the fundamental-matrix model or when fewer than 4 matches were found.
    model : {'homography', 'fundamental'}
    """

    def __init__(self, ids, pixels, desired_pixels, inliers, homography, model="homography"):
        """Parameters
        ----------
        ids : array_like of int, shape (k,)
            The `ids` attribute: reference keypoint index of each match.
        pixels, desired_pixels : array_like, shape (k, 2)
            Current and reference pixels (u, v) of the matches.
        inliers : array_like of bool, shape (k,)
            The RANSAC inlier mask.
        homography : array_like, shape (3, 3), or None
            H with desired ~ H [u, v, 1]^t (pixels), or None.
        model : {'homography', 'fundamental'}, default 'homography'
            The RANSAC model that chose the inliers.
        """
        self.ids = np.asarray(ids, dtype=np.int64).reshape(-1)
        self.pixels = np.asarray(pixels, dtype=np.float64).reshape(-1, 2)
        self.desired_pixels = np.asarray(desired_pixels, dtype=np.float64).reshape(-1, 2)
        self.inliers = np.asarray(inliers, dtype=bool).reshape(-1)
        k = len(self.ids)
        if not (len(self.pixels) == len(self.desired_pixels) == len(self.inliers) == k):
            raise ValueError(
                "pixels, desired_pixels, inliers: need as many rows as ids "
                f"({k}), got {len(self.pixels)}, {len(self.desired_pixels)}, {len(self.inliers)}"
            )
        self.homography = None if homography is None else np.asarray(homography, np.float64)
        self.model = model

    @property
    def count(self) -> int:
        """Number of matches k."""
        return len(self.ids)

    @property
    def inlier_count(self) -> int:
        """Number of inliers."""
        return int(self.inliers.sum())

    def inlier_matches(self) -> KeypointMatch:
        """The same match restricted to its inliers (the mask then all True)."""
        m = self.inliers
        return KeypointMatch(
            self.ids[m], self.pixels[m], self.desired_pixels[m], m[m], self.homography, self.model
        )

    def __repr__(self) -> str:
        return (
            f"KeypointMatch(count={self.count}, inliers={self.inlier_count}, model='{self.model}', "
            f"homography={'None' if self.homography is None else 'found'})"
        )


def fit_model(pixels, desired_pixels, model="homography", threshold=3.0):
    """RANSAC fit of the matches: (inlier mask (k,), homography (3, 3) or None).

    The homography maps current pixels to desired pixels (refined on the inliers by OpenCV);
    with ``model='fundamental'`` the epipolar constraint rejects the outliers and no
    homography is returned. Fewer than 4 (homography) or 8 (fundamental) matches: no inlier.

    Parameters
    ----------
    pixels : array_like, shape (k, 2)
        Current pixels (u, v) of the matches.
    desired_pixels : array_like, shape (k, 2)
        Their reference (desired) pixels, row by row.
    model : {'homography', 'fundamental'}, default 'homography'
        The RANSAC model.
    threshold : float, default 3.0
        RANSAC inlier threshold, pixels (reprojection error for the homography, distance to
        the epipolar line for the fundamental matrix).
    """
    import cv2

    p = np.ascontiguousarray(pixels, dtype=np.float64).reshape(-1, 2)
    pd = np.ascontiguousarray(desired_pixels, dtype=np.float64).reshape(-1, 2)
    k = len(p)
    none = np.zeros(k, dtype=bool)
    if model == "homography":
        if k < 4:
            return none, None
        H, mask = cv2.findHomography(p, pd, cv2.RANSAC, threshold, maxIters=2000, confidence=0.999)
        if H is None or mask is None or not np.all(np.isfinite(H)):
            return none, None
        return mask.ravel().astype(bool), H / H[2, 2]
    if model == "fundamental":
        if k < 8:
            return none, None
        F, mask = cv2.findFundamentalMat(p, pd, cv2.FM_RANSAC, threshold, 0.999)
        if F is None or mask is None:
            return none, None
        return mask.ravel().astype(bool)[:k], None
    raise ValueError(f"model: unknown '{model}'; valid: " + ", ".join(_MODELS))


class KeypointMatcher:
    """Keypoints of a reference image, matched in new images (OpenCV detectors).

    Parameters
    ----------
    detector : {'orb', 'akaze', 'sift'}, default 'orb'
        ORB (binary, fast), AKAZE (binary; OpenCV 5 has it only in the contrib build) or SIFT.
    features : int, default 500
        Most keypoints kept per image (ORB and SIFT; AKAZE keeps its own count).
    ratio : float, default 0.8
        Lowe's ratio test: a match is kept when its descriptor distance is below ``ratio`` times
        the second nearest one's, in (0, 1].
    model : {'homography', 'fundamental'}, default 'homography'
        Outlier rejection: RANSAC homography for a planar scene, fundamental matrix otherwise.
    ransac_threshold : float, default 3.0
        Pixels: reprojection (homography) or epipolar distance (fundamental) of an inlier.
    """

    def __init__(
        self, detector="orb", features=500, ratio=0.8, model="homography", ransac_threshold=3.0
    ):
        import cv2

        if not isinstance(detector, str):
            raise TypeError(f"detector: expected a str, got {type(detector).__name__}")
        if model not in _MODELS:
            raise ValueError(f"model: unknown '{model}'; valid: " + ", ".join(_MODELS))
        self.detector = detector
        self.features = _checks.integer(features, "features", minimum=8, maximum=1_000_000)
        self.ratio = _checks.real_number(ratio, "ratio", minimum=0.0, strict=True, maximum=1.0)
        self.model = model
        self.ransac_threshold = _checks.real_number(
            ransac_threshold, "ransac_threshold", minimum=0.0, strict=True
        )
        self._cv2 = cv2
        self._detector = _create_detector(cv2, detector, self.features)
        self._reference_pixels = np.zeros((0, 2))
        self._reference_descriptors = None
        self._reference_shape = None

    def detect(self, image, name: str = "image"):
        """Keypoints of `image`: (pixels (n, 2) float64, descriptors (n, d) or None if n = 0).

        Parameters
        ----------
        image : numpy.ndarray, shape (H, W) or (H, W, 3)
            uint8 grey/BGR, or float grey in [0, 1].
        name : str, default "image"
            Argument name the errors of a bad image give.
        """
        gray = gray8(image, name)
        cv2 = self._cv2
        keypoints, descriptors = self._detector.detectAndCompute(gray, None)
        if not keypoints:
            return np.zeros((0, 2)), None
        pixels = cv2.KeyPoint_convert(keypoints).astype(np.float64).reshape(-1, 2)
        if self.detector == "orb":
            # The descriptors of every detected keypoint (one image pyramid, where detect then
            # compute on the chosen half built it twice: 1.5 ms more per 640 x 480 frame),
            # then the spread half kept.
            response = np.fromiter((kp.response for kp in keypoints), np.float64, len(keypoints))
            chosen = _spread(pixels, response, gray.shape, self.features)
            pixels, descriptors = pixels[chosen], descriptors[chosen]
        return pixels, descriptors

    def set_reference(self, image) -> int:
        """Detect the reference (desired) image's keypoints; their ids are 0..n-1.

        Parameters
        ----------
        image : numpy.ndarray, shape (H, W) or (H, W, 3)
            The reference image: uint8 grey/BGR, or float grey in [0, 1].

        Returns
        -------
        int
            The number n of reference keypoints.

        Raises
        ------
        ValueError
            A bad image (named 'image') or fewer than 4 keypoints found in it.
        """
        pixels, descriptors = self.detect(image)
        if len(pixels) < 4:
            raise ValueError(f"image: only {len(pixels)} keypoints found in the reference image")
        self._reference_pixels = pixels
        self._reference_descriptors = descriptors
        self._reference_shape = gray8(image).shape
        return len(pixels)

    @property
    def reference_pixels(self) -> np.ndarray:
        """Pixels (n, 2) of the reference keypoints, row i = id i."""
        return self._reference_pixels.copy()

    def match(self, image) -> KeypointMatch:
        """Match the keypoints of `image` to the reference ones.

        Parameters
        ----------
        image : numpy.ndarray, shape (H, W) or (H, W, 3)
            The current image, the reference's size: uint8 grey/BGR, or float grey in [0, 1].

        Returns
        -------
        KeypointMatch
            Every ratio-test match (one per reference id, the closest descriptor), with the
            RANSAC inliers marked. Few or no matches are a valid result (inliers all False).

        Raises
        ------
        ValueError
            No reference image set, or a bad image (named 'image', including a size other than
            the reference's).
        """
        if self._reference_descriptors is None:
            raise ValueError("image: set_reference(image) must come before match(image)")
        gray = gray8(image)
        if gray.shape != self._reference_shape:
            raise ValueError(
                f"image: {gray.shape[1]} x {gray.shape[0]} pixels but the reference is "
                f"{self._reference_shape[1]} x {self._reference_shape[0]}"
            )
        pixels, descriptors = self.detect(gray)
        empty = KeypointMatch(np.zeros(0), np.zeros((0, 2)), np.zeros((0, 2)), [], None, self.model)
        if descriptors is None or len(pixels) < 2:
            return empty
        # The two nearest reference descriptors of each one, as arrays (cv2.batchDistance:
        # knnMatch's DMatch objects and a Python loop over them cost 1 ms more per frame).
        cv2 = self._cv2
        sift = self.detector == "sift"
        dist, nearest = cv2.batchDistance(
            descriptors,
            self._reference_descriptors,
            cv2.CV_32F if sift else cv2.CV_32S,
            normType=cv2.NORM_L2 if sift else cv2.NORM_HAMMING,
            K=2,
        )
        dist = dist.astype(np.float64)
        keep = (nearest[:, 1] >= 0) & (dist[:, 0] < self.ratio * dist[:, 1])
        query = np.flatnonzero(keep)
        if len(query) == 0:
            return empty
        train, d0 = nearest[query, 0].astype(np.int64), dist[query, 0]
        # One match per reference id: its closest descriptor (the first on a tie).
        order = np.lexsort((query, d0, train))
        ids, first = np.unique(train[order], return_index=True)
        current = pixels[query[order[first]]]
        desired = self._reference_pixels[ids]
        inliers, H = fit_model(current, desired, self.model, self.ransac_threshold)
        return KeypointMatch(ids, current, desired, inliers, H, self.model)

    def __repr__(self) -> str:
        return (
            f"KeypointMatcher(detector='{self.detector}', features={self.features}, "
            f"ratio={self.ratio}, model='{self.model}', reference_keypoints="
            f"{len(self._reference_pixels)})"
        )
