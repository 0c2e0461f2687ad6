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


def _spread(keypoints, shape, count, cells=(8, 6)):
    """At most `count` keypoints spread over the image: the strongest of each cell of a grid
    first (count / cells each), then the strongest of the others."""
    if len(keypoints) <= count:
        return list(keypoints)
    h, w = shape
    order = sorted(range(len(keypoints)), key=lambda i: -keypoints[i].response)
    per_cell = max(1, count // (cells[0] * cells[1]))
    used = {}
    first, rest = [], []
    for i in order:
        x, y = keypoints[i].pt
        c = (min(int(x * cells[0] / w), cells[0] - 1), min(int(y * cells[1] / h), cells[1] - 1))
        if used.get(c, 0) < per_cell:
            used[c] = used.get(c, 0) + 1
            first.append(i)
        else:
            rest.append(i)
    chosen = (first + rest)[:count]
    return [keypoints[i] for i in chosen]


def _create_detector(cv2, detector: str, features: int):
    if detector == "orb":
        # A low FAST threshold: rendered textures have softer corners than camera images. Twice
        # the keypoints wanted are detected, then spread over the image (`_spread`): ORB's
        # strongest corners cluster on the most textured part of a scene.
        return cv2.ORB_create(
            nfeatures=2 * features, fastThreshold=12, edgeThreshold=15, patchSize=15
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
        norm = cv2.NORM_L2 if detector == "sift" else cv2.NORM_HAMMING
        self._matcher = cv2.BFMatcher(norm)
        self._reference_pixels = np.zeros((0, 2))
        self._reference_descriptors = None
        self._reference_shape = None

    def detect(self, image, name: str = "image"):
        """Keypoints of `image`: (pixels (n, 2) float64, descriptors (n, d) or None if n = 0).

        `image`: uint8 grey/BGR, or float grey in [0, 1], (H, W).
        """
        gray = gray8(image, name)
        if self.detector == "orb":
            keypoints = _spread(self._detector.detect(gray, None), gray.shape, self.features)
            keypoints, descriptors = self._detector.compute(gray, keypoints)
        else:
            keypoints, descriptors = self._detector.detectAndCompute(gray, None)
        pixels = np.array([kp.pt for kp in keypoints], dtype=np.float64).reshape(-1, 2)
        return pixels, (descriptors if len(keypoints) else None)

    def set_reference(self, image) -> int:
        """Detect the reference (desired) image's keypoints; their ids are 0..n-1.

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
        pairs = self._matcher.knnMatch(descriptors, self._reference_descriptors, k=2)
        best = {}  # reference id -> (distance, current index)
        for pair in pairs:
            if len(pair) < 2:
                continue
            m, second = pair
            if m.distance < self.ratio * second.distance:
                if m.trainIdx not in best or m.distance < best[m.trainIdx][0]:
                    best[m.trainIdx] = (m.distance, m.queryIdx)
        if not best:
            return empty
        ids = np.array(sorted(best), dtype=np.int64)
        current = pixels[[best[i][1] for i in ids]]
        desired = self._reference_pixels[ids]
        inliers, H = fit_model(current, desired, self.model, self.ransac_threshold)
        return KeypointMatch(ids, current, desired, inliers, H, self.model)

    def __repr__(self) -> str:
        return (
            f"KeypointMatcher(detector='{self.detector}', features={self.features}, "
            f"ratio={self.ratio}, model='{self.model}', reference_keypoints="
            f"{len(self._reference_pixels)})"
        )
