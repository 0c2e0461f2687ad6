"""Frame-to-frame pyramidal KLT tracking of matched keypoints, with re-detection.

`KltTracker` follows pixels from one image to the next (``cv2.calcOpticalFlowPyrLK``) with a
forward-backward check. `KeypointTracker` keeps the set of points matched to the reference
image: it tracks them with KLT, rejects the outliers with RANSAC on the tracked pixels against
their desired ones, and re-detects and re-matches (``KeypointMatcher.match``) when fewer than
``redetect_below`` points survive.
"""

from __future__ import annotations

import numpy as np

from .. import _checks
from ._images import gray8
from ._keypoints import KeypointMatch, KeypointMatcher, fit_model

__all__ = ["KeypointTracker", "KltTracker"]


class KltTracker:
    """Pyramidal Lucas-Kanade tracking of pixels between two images.

    Parameters
    ----------
    window : int, default 11
        Side of the square search window, pixels (odd, >= 3). 11 costs half of 15 (the work
        grows with the window's area) and tracks the library's textures as closely.
    levels : int, default 3
        Pyramid levels above the full image (0: none).
    forward_backward : float or None, default 1.0
        Pixels: a point tracked back to the first image farther than this from where it started
        is dropped. None: no backward tracking (half the cost, no check).
    """

    def __init__(self, window=11, levels=3, forward_backward=1.0):
        self.window = _checks.integer(window, "window", minimum=3, maximum=201)
        self.levels = _checks.integer(levels, "levels", minimum=0, maximum=10)
        self.forward_backward = (
            None
            if forward_backward is None
            else _checks.real_number(forward_backward, "forward_backward", minimum=0.0, strict=True)
        )

    def track(self, previous, current, pixels):
        """Track `pixels` of image `previous` into image `current`.

        Parameters
        ----------
        previous, current : numpy.ndarray, shape (H, W)
            uint8 grey (or BGR), or float grey in [0, 1]; the same size.
        pixels : array_like, shape (n, 2)
            (u, v) pixels in `previous`.

        Returns
        -------
        tracked : numpy.ndarray, shape (n, 2)
            Pixels in `current` (the input pixel where lost).
        ok : numpy.ndarray of bool, shape (n,)
            True where tracked, inside the image and passing the forward-backward check.
        """
        import cv2

        a = gray8(previous, "previous")
        b = gray8(current, "current")
        if a.shape != b.shape:
            raise ValueError(f"current: shape {b.shape} differs from previous {a.shape}")
        p = _checks.real_array(pixels, "pixels", (None, 2))
        n = len(p)
        if n == 0:
            return np.zeros((0, 2)), np.zeros(0, dtype=bool)
        p32 = p.astype(np.float32).reshape(-1, 1, 2)
        params = dict(
            winSize=(self.window, self.window),
            maxLevel=self.levels,
            criteria=(cv2.TERM_CRITERIA_EPS | cv2.TERM_CRITERIA_COUNT, 30, 0.01),
        )
        q32, ok1, _ = cv2.calcOpticalFlowPyrLK(a, b, p32, None, **params)
        q = q32.reshape(-1, 2).astype(np.float64)
        h, w = a.shape
        inside = (q[:, 0] >= 0) & (q[:, 0] <= w - 1) & (q[:, 1] >= 0) & (q[:, 1] <= h - 1)
        ok = ok1.ravel().astype(bool) & inside & np.isfinite(q).all(axis=1)
        if self.forward_backward is not None:
            back, ok2, _ = cv2.calcOpticalFlowPyrLK(b, a, q32, None, **params)
            fb = np.linalg.norm(back.reshape(-1, 2) - p32.reshape(-1, 2), axis=1)
            ok &= ok2.ravel().astype(bool) & (fb <= self.forward_backward)
        q[~ok] = p[~ok]
        return q, ok

    def __repr__(self) -> str:
        return (
            f"KltTracker(window={self.window}, levels={self.levels}, "
            f"forward_backward={self.forward_backward})"
        )


class KeypointTracker:
    """The points matched to a reference image, followed from frame to frame.

    ``update(image)`` tracks the current inliers by KLT from the previous image, keeps those
    RANSAC still accepts against their desired pixels, and falls back to detection and matching
    (``matcher.match``) on the first image and whenever fewer than ``redetect_below`` points
    survive.

    Parameters
    ----------
    matcher : KeypointMatcher
        With its reference image set.
    klt : KltTracker, optional
        Default ``KltTracker()``.
    redetect_below : int, default 40
        Re-detect when fewer tracked inliers remain (>= 4).
    reference_image : numpy.ndarray, optional
        The matcher's reference image. With it, once the inliers lie within ``refine_within_px``
        (RMS) of their desired pixels, each tracked point is also tracked by KLT from its desired
        pixel in the reference image (starting at the tracked pixel) and moved there when the
        two agree within 4 pixels: near the goal the two images look alike, and this removes the
        drift that frame-to-frame tracking accumulates.
    refine_within_px : float, default 15
    """

    def __init__(
        self, matcher, klt=None, redetect_below=40, reference_image=None, refine_within_px=15.0
    ):
        if not isinstance(matcher, KeypointMatcher):
            raise TypeError(f"matcher: expected a KeypointMatcher, got {type(matcher).__name__}")
        if klt is not None and not isinstance(klt, KltTracker):
            raise TypeError(f"klt: expected a KltTracker or None, got {type(klt).__name__}")
        self.matcher = matcher
        self.klt = klt if klt is not None else KltTracker()
        self.redetect_below = _checks.integer(redetect_below, "redetect_below", minimum=4)
        self._reference = (
            None if reference_image is None else gray8(reference_image, "reference_image")
        )
        self.refine_within_px = _checks.real_number(
            refine_within_px, "refine_within_px", minimum=0.0
        )
        self._previous = None
        self._match = None
        self.redetections = 0
        self.last_redetected = False

    def reset(self) -> None:
        """Forget the previous image: the next update detects and matches."""
        self._previous = None
        self._match = None

    def update(self, image) -> KeypointMatch:
        """The match of `image` (see the class notes); its inliers are the points kept.

        Parameters
        ----------
        image : numpy.ndarray, shape (H, W) or (H, W, 3)
            The current image, the reference's size: uint8 grey/BGR, or float grey in [0, 1].
        """
        gray = gray8(image)
        match = None
        self.last_redetected = False
        if self._previous is not None and self._match is not None:
            live = self._match.inlier_matches()
            tracked, ok = self.klt.track(self._previous, gray, live.pixels)
            if ok.sum() >= self.redetect_below:
                ids, pix, des = live.ids[ok], tracked[ok], live.desired_pixels[ok]
                pix = self._refine(gray, pix, des)
                inliers, H = fit_model(pix, des, self.matcher.model, self.matcher.ransac_threshold)
                if inliers.sum() >= self.redetect_below:
                    match = KeypointMatch(ids, pix, des, inliers, H, self.matcher.model)
        if match is None:
            match = self.matcher.match(gray)
            self.redetections += 1
            self.last_redetected = True
        self._previous = gray
        self._match = match
        return match

    def _refine(self, gray, pixels, desired_pixels):
        """`pixels` moved to their KLT registration against the reference image, near the goal."""
        if self._reference is None or self._reference.shape != gray.shape:
            return pixels
        rms = np.sqrt(np.mean(np.sum((pixels - desired_pixels) ** 2, axis=1)))
        if rms > self.refine_within_px:
            return pixels
        import cv2

        start = desired_pixels.astype(np.float32).reshape(-1, 1, 2)
        guess = pixels.astype(np.float32).reshape(-1, 1, 2)
        q, ok, _ = cv2.calcOpticalFlowPyrLK(
            self._reference,
            gray,
            start,
            guess.copy(),
            winSize=(self.klt.window, self.klt.window),
            maxLevel=1,
            criteria=(cv2.TERM_CRITERIA_EPS | cv2.TERM_CRITERIA_COUNT, 30, 0.01),
            flags=cv2.OPTFLOW_USE_INITIAL_FLOW,
        )
        q = q.reshape(-1, 2).astype(np.float64)
        good = ok.ravel().astype(bool) & (np.linalg.norm(q - pixels, axis=1) < 4.0)
        out = pixels.copy()
        out[good] = q[good]
        return out

    def __repr__(self) -> str:
        return (
            f"KeypointTracker(matcher={self.matcher!r}, klt={self.klt!r}, "
            f"redetect_below={self.redetect_below}, redetections={self.redetections})"
        )
