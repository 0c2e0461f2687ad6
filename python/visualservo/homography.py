"""The 2 1/2 D terms from the homography of a planar target, with no 3D model (Malis,
Chaumette and Boudet 1999): what `TwoAndHalfDFeatures.update_from_ratio` takes.

With m and m* the normalized coordinates of a point of the plane in the current and desired
images, Z* m* = Z H m for the Euclidean homography H = c*Rc + c*t_c n^t / d (n, d the plane in
the current frame; its middle singular value is 1). H is estimated from the pixels
(``cv2.findHomography``), normalized, and decomposed (``cv2.decomposeHomographyMat``); of the
four solutions, the two that keep every point in front of both cameras remain, and the one whose
plane normal is nearest `normal_hint` is kept. Then Z / Z* = 1 / (H m)_z.
"""

from __future__ import annotations

import numpy as np

from . import _checks, _core
from ._extras import require


def two_and_half_d_terms(pixels, desired_pixels, camera, reference=0, normal_hint=(0, 0, 1)):
    """(x, y, depth_ratio, dRc) of the reference point from current and desired pixels.

    Parameters
    ----------
    pixels, desired_pixels : array_like, shape (n, 2)
        The same n >= 4 coplanar points in the current and desired images, pixels.
    camera : Camera
        Intrinsics (K).
    reference : int, default 0
        Index of the reference point.
    normal_hint : array_like, shape (3,), default (0, 0, 1)
        Rough plane normal n in the current camera frame, oriented so that n^t X = d > 0 for the
        plane's points (away from the camera: the optical axis for a target seen face on), to
        pick one of the two physical solutions.

    Returns
    -------
    x, y : float
        Normalized coordinates of the reference point in the current image.
    depth_ratio : float
        Z / Z* of the reference point.
    dRc : ndarray, shape (3, 3)
        Rotation of the current camera frame in the desired one, c*Rc.
    """
    cv2 = require("cv2")

    if not isinstance(camera, _core.Camera):
        raise TypeError(f"camera: expected a Camera, got {type(camera).__name__}")
    p = np.ascontiguousarray(_checks.real_array(pixels, "pixels", (None, 2)))
    pd = np.ascontiguousarray(_checks.real_array(desired_pixels, "desired_pixels", (None, 2)))
    if p.shape[0] < 4:
        raise ValueError(f"pixels: expected n >= 4 points, got {p.shape[0]}")
    if pd.shape != p.shape:
        raise ValueError(f"desired_pixels: expected shape {p.shape} (as pixels), got {pd.shape}")
    # Pixels beyond 1e100 overflow the homography's normal equations.
    for name, a in (("pixels", p), ("desired_pixels", pd)):
        if np.max(np.abs(a)) > 1e100:
            raise ValueError(f"{name}: has coordinates above 1e100 in magnitude")
    reference = _checks.integer(reference, "reference", minimum=0, maximum=len(p) - 1)
    hint = _checks.real_array(normal_hint, "normal_hint", (3,))
    K = np.asarray(camera.K)
    H, _ = cv2.findHomography(p, pd, 0)
    if H is None or not np.all(np.isfinite(H)) or abs(np.linalg.det(H)) < 1e-300:
        raise ValueError("pixels, desired_pixels: no homography (degenerate points)")
    Hn = np.linalg.inv(K) @ H @ K
    Hn /= np.linalg.svd(Hn, compute_uv=False)[1]
    m = np.array([*camera.normalize(p[reference : reference + 1])[0], 1.0])
    if (Hn @ m)[2] < 0:
        Hn = -Hn
    _, rotations, _, normals = cv2.decomposeHomographyMat(K @ Hn @ np.linalg.inv(K), K)
    before = np.asarray(camera.normalize(p), dtype=np.float32).reshape(-1, 1, 2)
    after = np.asarray(camera.normalize(pd), dtype=np.float32).reshape(-1, 1, 2)
    visible = cv2.filterHomographyDecompByVisibleRefpoints(rotations, normals, before, after)
    candidates = [] if visible is None else [int(i) for i in np.ravel(visible)]
    if not candidates:  # near the goal (t ~ 0) every solution has the same rotation
        candidates = list(range(len(rotations)))
    best = max(candidates, key=lambda i: float(np.ravel(normals[i]) @ hint))
    U, _, Vt = np.linalg.svd(np.asarray(rotations[best]))  # the nearest rotation
    dRc = U @ np.diag([1.0, 1.0, np.linalg.det(U @ Vt)]) @ Vt
    ratio = 1.0 / (Hn @ m)[2]
    if not (
        np.isfinite(ratio) and ratio > 0.0 and np.all(np.isfinite(m)) and np.all(np.isfinite(dRc))
    ):
        raise ValueError(
            "pixels, desired_pixels: the homography gives no finite depth ratio (degenerate or "
            "inconsistent points)"
        )
    return float(m[0]), float(m[1]), float(ratio), dRc
