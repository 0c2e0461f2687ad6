"""Camera images of line and circle targets, drawn with OpenCV (numpy uint8 arrays).

Small renderer of the line and ellipse features: the 3D segments and discs are
projected exactly (``Camera.project`` of their points) and drawn, anti-aliased, on a uniform
background. Pixels (u, v) are OpenCV's: pixel (row v, column u) is centred at (u, v).
"""

from __future__ import annotations

import numpy as np

from . import _core
from ._extras import require

__all__ = ["render_circles", "render_lines"]

_SHIFT = 4  # OpenCV fixed-point bits: sub-pixel vertex positions


def _blank(camera, background):
    return np.full((camera.height, camera.width), background, dtype=np.uint8)


def render_lines(camera, lines_c, thickness=2, foreground=255, background=0, samples=64):
    """Image (H, W) uint8 of 3D segments (n, 6) of the camera frame, drawn ``thickness`` px wide.

    Each segment is cut to its part in front of the camera (Z > 1 mm) and drawn as a polyline
    of ``samples`` projected points (exact: the image of a segment is a segment).

    Raises
    ------
    ValueError
        ``lines_c`` is not (n, 6) or not finite.
    """
    cv2 = require("cv2")

    lines = np.asarray(lines_c, dtype=float)
    if lines.ndim != 2 or lines.shape[1] != 6:
        raise ValueError(f"lines_c: expected shape (n, 6), got {lines.shape}")
    if not np.all(np.isfinite(lines)):
        raise ValueError("lines_c: contains NaN or inf")
    image = _blank(camera, background)
    t = np.linspace(0.0, 1.0, samples)[:, None]
    for row in lines:
        pts = (1 - t) * row[:3] + t * row[3:]
        pts = pts[pts[:, 2] > 1e-3]
        if len(pts) < 2:
            continue
        pix = camera.project(pts)
        poly = np.round(pix * (1 << _SHIFT)).astype(np.int32).reshape(-1, 1, 2)
        cv2.polylines(image, [poly], False, int(foreground), thickness, cv2.LINE_AA, _SHIFT)
    return image


def render_circles(camera, circles_c, foreground=255, background=0, samples=256, supersample=4):
    """Image (H, W) uint8 of filled 3D discs (n, 7) of the camera frame (centre, unit normal,
    radius): the exact image of each circle's boundary (``samples`` points), filled on a grid
    ``supersample`` times finer and area-averaged, so that grey levels are pixel coverage.

    Raises
    ------
    ValueError
        ``circles_c`` is not (n, 7), not finite, or a disc is not wholly in front of the camera.
    """
    cv2 = require("cv2")

    circles = np.asarray(circles_c, dtype=float)
    if circles.ndim != 2 or circles.shape[1] != 7:
        raise ValueError(f"circles_c: expected shape (n, 7), got {circles.shape}")
    if not np.all(np.isfinite(circles)):
        raise ValueError("circles_c: contains NaN or inf")
    k = int(supersample)
    fine = np.zeros((camera.height * k, camera.width * k), dtype=np.uint8)
    phi = np.linspace(0.0, 2 * np.pi, samples, endpoint=False)
    for i, row in enumerate(circles):
        c, n, r = row[:3], row[3:6] / np.linalg.norm(row[3:6]), row[6]
        e1 = np.cross(n, [1.0, 0.0, 0.0] if abs(n[0]) < 0.9 else [0.0, 1.0, 0.0])
        e1 /= np.linalg.norm(e1)
        e2 = np.cross(n, e1)
        pts = c + r * (np.cos(phi)[:, None] * e1 + np.sin(phi)[:, None] * e2)
        if np.any(pts[:, 2] <= 0):
            raise ValueError(f"circles_c: circle {i} is not wholly in front of the camera")
        # Pixel (u, v) covers [u - 1/2, u + 1/2]: its sub-pixel centres are k u + (k - 1) / 2.
        pix = k * _core.Camera.project(camera, pts) + 0.5 * (k - 1)
        poly = np.round(pix * (1 << _SHIFT)).astype(np.int32).reshape(-1, 1, 2)
        cv2.fillPoly(fine, [poly], 255, cv2.LINE_8, _SHIFT)
    cover = cv2.resize(fine, (camera.width, camera.height), interpolation=cv2.INTER_AREA) / 255.0
    image = background + cover * (float(foreground) - background)
    return np.clip(np.round(image), 0, 255).astype(np.uint8)
