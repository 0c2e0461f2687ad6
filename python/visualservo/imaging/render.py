"""Rendered camera images of dot targets and fiducial markers (numpy and OpenCV).

Pixel convention (OpenCV's, as in calibrations): the centre of the pixel in row ``r`` and
column ``c`` is at ``(u, v) = (c, r)``. Images are uint8, (H, W) grey or (H, W, 3) BGR.

A dot is a filled disc (or a sphere) drawn with its true perspective outline: the image of a
circle is the conic ``H^-T diag(1, 1, -R^2) H^-1`` (H maps the disc plane to the undistorted
pixels), the image of a sphere the cone tangent to it. Pixel coverage is antialiased with
the first-order signed distance ``F / |grad F|`` to the outline (a 1-px linear ramp), which is
symmetric about the outline: the intensity centroid of a rendered dot is the centroid of its
true outline to about 0.01 px. A marker is drawn per image pixel: the pixel's ray meets the
marker's plane (only points in front of the camera are seen, so a quiet zone reaching behind
the camera is cut at its plane) and the marker's bits are averaged exactly over the pixel's
footprint there; memory is bounded by the image, whatever the quiet zone. Lens distortion:
every image pixel is undistorted (``Camera.undistort``) and looked up in the distortion-free
picture, so the distorted outline is exact too.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .. import _checks
from .._core import Camera, StereoRig, compose, inverse, transform_points
from .._extras import require
from .markers import _dictionary

__all__ = [
    "DotTarget",
    "MarkerTarget",
    "Renderer",
    "dot_outline_centroids",
    "render",
    "render_stereo",
]

_ARUCO_BITS = {"4X4": 4, "5X5": 5, "6X6": 6, "7X7": 7}


@dataclass(frozen=True)
class DotTarget:
    """Dots at model points: discs of radius ``radius`` or spheres, dark on a light background.

    Parameters
    ----------
    points : array_like, shape (n, 3)
        Dot centres in the object frame, metres (the model points of the servo task).
    radius : float
        Disc or sphere radius, metres (> 0).
    shape : {'disc', 'sphere'}
    normals : array_like, shape (n, 3) or (3,), optional
        Disc normals in the object frame (unit after normalisation). Default (0, 0, -1): the
        discs face a camera looking along +z of the object frame, as at the paper's initial
        poses. Discs are two-sided.
    intensity : int
        Grey level of the dots (0-255); the background is ``Renderer.render``'s ``background``.
    """

    points: np.ndarray
    radius: float
    shape: str = "disc"
    normals: np.ndarray | None = None
    intensity: int = 20

    def __post_init__(self):
        points = _checks.real_array(self.points, "points", (None, 3))
        if len(points) == 0 or np.max(np.abs(points)) > 1e100:
            raise ValueError(
                f"points: expected 1 or more points within 1e100 m, got {points.shape}"
            )
        # Bounded as the coordinates are (1e100 m): its square stays a finite double.
        radius = _checks.real_number(self.radius, "radius", minimum=0.0, maximum=1e100, strict=True)
        if self.shape not in ("disc", "sphere"):
            raise ValueError(f"shape: unknown '{self.shape}'; valid: 'disc', 'sphere'")
        normals = _checks.real_array(
            (0.0, 0.0, -1.0) if self.normals is None else self.normals, "normals"
        )
        if normals.shape not in ((3,), points.shape):
            raise ValueError(f"normals: expected shape (3,) or {points.shape}, got {normals.shape}")
        normals = np.broadcast_to(normals, points.shape)
        scale = np.max(np.abs(normals), axis=1, keepdims=True)  # no overflow in the norms
        with np.errstate(invalid="ignore", divide="ignore"):
            normals = normals / scale
        norms = np.linalg.norm(normals, axis=1)
        if not np.all(np.isfinite(norms)) or np.any(norms < 1e-12):
            raise ValueError("normals: must be finite and non-zero")
        intensity = _checks.integer(self.intensity, "intensity", minimum=0, maximum=255)
        object.__setattr__(self, "radius", radius)
        object.__setattr__(self, "intensity", intensity)
        object.__setattr__(self, "points", points)
        object.__setattr__(self, "normals", normals / norms[:, None])

    @property
    def model_points(self) -> np.ndarray:
        """Dot centres (n, 3), object frame, metres."""
        return self.points


@dataclass(frozen=True)
class MarkerTarget:
    """A square ArUco or AprilTag marker on the plane z = 0 of the object frame.

    The marker (its black border included) spans [-side/2, side/2]^2 in x and y, centred on
    the object origin, facing -z; seen by a camera looking along +z with no rotation its top
    edge is at y = -side/2 (image up) and its left edge at x = -side/2. A white quiet zone of
    ``margin * side`` surrounds it.

    Parameters
    ----------
    dictionary : str
        An OpenCV predefined dictionary: 'DICT_4X4_50', ..., 'DICT_APRILTAG_36h11', ...
    marker_id : int
    side : float
        Metres (> 0), the black square's side (OpenCV's markerLength).
    margin : float
        Quiet zone width as a fraction of ``side`` (>= 0).

    Other Parameters
    ----------------
    _texture, _bits
        Computed from the others at construction (the marker's bit image and its side in
        bits, border included); never passed.
    """

    dictionary: str
    marker_id: int
    side: float
    margin: float = 0.25
    _texture: np.ndarray = field(default=None, repr=False, compare=False)
    _bits: int = field(default=0, repr=False, compare=False)

    def __post_init__(self):
        dictionary = _dictionary(self.dictionary, "dictionary")
        object.__setattr__(
            self,
            "side",
            _checks.real_number(self.side, "side", minimum=0.0, maximum=1e100, strict=True),
        )
        object.__setattr__(
            self, "margin", _checks.real_number(self.margin, "margin", minimum=0.0, maximum=1e6)
        )
        count = dictionary.bytesList.shape[0]
        object.__setattr__(self, "marker_id", _checks.integer(self.marker_id, "marker_id"))
        if not 0 <= int(self.marker_id) < count:
            raise ValueError(
                f"marker_id: {self.marker_id} is not in {self.dictionary} (0-{count - 1})"
            )
        cv2 = require("cv2")

        bits = dictionary.markerSize + 2  # the black border is one bit wide
        texture = cv2.aruco.generateImageMarker(dictionary, int(self.marker_id), bits, None, 1)
        object.__setattr__(self, "_texture", texture)
        object.__setattr__(self, "_bits", bits)

    @property
    def model_points(self) -> np.ndarray:
        """Corners (4, 3) in the object frame in OpenCV's order: top-left, top-right,
        bottom-right, bottom-left (clockwise in the image)."""
        h = 0.5 * self.side
        return np.array([[-h, -h, 0.0], [h, -h, 0.0], [h, h, 0.0], [-h, h, 0.0]])


def _disc_conics(camera: Camera, cTo: np.ndarray, target: DotTarget):
    """Per dot: conic C (3, 3) in undistorted pixels, negative inside; depth; or None."""
    K = camera.K
    centres = transform_points(cTo, target.points)
    R = cTo[:3, :3]
    conics = []
    if target.shape == "sphere":
        Kinv = camera.K_inverse
        r2 = target.radius**2
        for c in centres:
            d2 = c @ c
            if c[2] <= target.radius or d2 <= r2:
                conics.append(None)
                continue
            Q = np.outer(c, c) - (d2 - r2) * np.eye(3)  # m^T Q m > 0 inside the tangent cone
            conics.append(-(Kinv.T @ Q @ Kinv))
        return conics, centres[:, 2]
    # All discs at once. An orthonormal basis (a, b) of each disc plane: a = n x e_x (or
    # n x e_y when n is near e_x), normalised, b = n x a.
    n = target.normals @ R.T
    a = np.where(
        (np.abs(n[:, 0]) < 0.9)[:, None],
        np.column_stack([np.zeros(len(n)), n[:, 2], -n[:, 1]]),
        np.column_stack([-n[:, 2], np.zeros(len(n)), n[:, 0]]),
    )
    a /= np.sqrt((a * a).sum(axis=1))[:, None]
    b = np.column_stack(
        [
            n[:, 1] * a[:, 2] - n[:, 2] * a[:, 1],
            n[:, 2] * a[:, 0] - n[:, 0] * a[:, 2],
            n[:, 0] * a[:, 1] - n[:, 1] * a[:, 0],
        ]
    )
    # The whole disc in front of the camera: its lowest point has Z > 0.
    front = centres[:, 2] - target.radius * np.hypot(a[:, 2], b[:, 2]) > 1e-9
    H = np.einsum("ij,njk->nik", K, np.stack([a, b, centres], axis=2))  # disc plane -> pixels
    # adj(H) = det(H) H^-1: the conic adj^T diag(1, 1, -R^2) adj, up to det(H)^2 > 0.
    A = _adjugate(H)
    Q = A.copy()
    Q[:, 2, :] *= -(target.radius**2)
    C = np.einsum("nji,njk->nik", A, Q)
    for k in range(len(C)):
        conics.append(C[k] if front[k] and np.any(A[k]) else None)
    return conics, centres[:, 2]


def _adjugate(M: np.ndarray) -> np.ndarray:
    """Adjugates (det(M) M^-1) of 3 x 3 matrices (..., 3, 3), by cofactors."""
    a, b, c = M[..., 0, 0], M[..., 0, 1], M[..., 0, 2]
    d, e, f = M[..., 1, 0], M[..., 1, 1], M[..., 1, 2]
    g, h, i = M[..., 2, 0], M[..., 2, 1], M[..., 2, 2]
    rows = [
        [e * i - f * h, c * h - b * i, b * f - c * e],
        [f * g - d * i, a * i - c * g, c * d - a * f],
        [d * h - e * g, b * g - a * h, a * e - b * d],
    ]
    return np.stack([np.stack(r, axis=-1) for r in rows], axis=-2)


def _ellipse(C: np.ndarray):
    """Centre (2,), bounding half-extents (2,) and shape matrix M (2, 2) of the ellipse
    (x - c)^T M (x - c) = 1 of the conic C (negative inside), or None if not an ellipse."""
    a, b, d = float(C[0, 0]), float(C[0, 1]), float(C[1, 1])
    det = a * d - b * b
    if not (a > 0 and det > 0):
        return None  # not an ellipse (a parabola or hyperbola: the dot reaches the horizon)
    p, q = float(C[0, 2]), float(C[1, 2])
    cx, cy = -(d * p - b * q) / det, -(a * q - b * p) / det
    k = -(cx * p + cy * q + float(C[2, 2]))  # (x - c)^T A (x - c) = k
    if not k > 0:
        return None
    # M = A / k; the half-extents are sqrt of the diagonal of M^-1 = k A^-1.
    half = np.array([np.sqrt(k * d / det), np.sqrt(k * a / det)])
    return np.array([cx, cy]), half, C[:2, :2] / k


def dot_outline_centroids(camera: Camera, cTo, target: DotTarget) -> np.ndarray:
    """Centroids (n, 2) of the dots' true image outlines, pixels: the ground truth of DotTracker.

    Without distortion the outline is an ellipse and its centroid its centre; with distortion it
    is the area centroid of the distorted outline, computed by Green's theorem on 720 points of
    the ellipse mapped through the distortion. The centroid of a projected disc is *not* the
    projection of its centre (``camera.project(points)``): the nearer half of the disc looks
    larger.

    Parameters
    ----------
    camera : Camera
        The camera (its intrinsics and distortion).
    cTo : array_like, shape (4, 4)
        Pose of the target's object frame o in the camera frame c.
    target : DotTarget
        The dots (centres and radii in frame o, metres).

    Raises
    ------
    ValueError
        A dot not entirely in front of the camera (its image is not a closed outline and has
        no centroid), named by its index; never a NaN row.
    """
    if not isinstance(camera, Camera):
        raise TypeError(f"camera: expected a Camera, got {type(camera).__name__}")
    if not isinstance(target, DotTarget):
        raise TypeError(f"target: expected a DotTarget, got {type(target).__name__}")
    cTo = _checks.pose(cTo, "cTo")
    conics, _ = _disc_conics(camera, cTo, target)
    out = np.empty((len(conics), 2))
    t = np.linspace(0.0, 2.0 * np.pi, 720, endpoint=False)
    circle = np.column_stack([np.cos(t), np.sin(t)])
    for i, C in enumerate(conics):
        e = None if C is None else _ellipse(C)
        if e is None:
            raise ValueError(
                f"cTo: dot {i} is not entirely in front of the camera (no closed outline)"
            )
        centre, _, M = e
        if not camera.has_distortion:
            out[i] = centre
            continue
        L = np.linalg.cholesky(M)  # M = L L^T; boundary x = c + L^-T (cos, sin)
        boundary = centre + circle @ np.linalg.inv(L)
        p = camera.distort(boundary)
        x, y = p[:, 0], p[:, 1]
        xn, yn = np.roll(x, -1), np.roll(y, -1)
        cross = x * yn - xn * y
        area = 0.5 * cross.sum()
        out[i] = [((x + xn) * cross).sum() / (6 * area), ((y + yn) * cross).sum() / (6 * area)]
    return out


def _composite(region: np.ndarray, coverage: np.ndarray, level: float) -> None:
    """region <- region (1 - coverage) + level coverage, in place (uint8 rounded, or float)."""
    if region.dtype == np.uint8:
        f = region.astype(np.float32)
        f += coverage * (np.float32(level) - f)
        region[...] = (f + 0.5).astype(np.uint8)
    else:
        region += coverage * (np.float32(level) - region)


#: Near plane (metres): the parts of a marker closer to the camera's centre plane are cut off.
_NEAR = 1e-6


def _clip_near(polygon: np.ndarray, near: float) -> np.ndarray:
    """The part z >= near of a planar polygon (k, 3) in camera coordinates (Sutherland-Hodgman
    against one plane), as its vertices (j, 3), in order; empty (0, 3) if none is in front."""
    out = []
    k = len(polygon)
    for i in range(k):
        a, b = polygon[i], polygon[(i + 1) % k]
        a_in, b_in = a[2] >= near, b[2] >= near
        if a_in:
            out.append(a)
        if a_in != b_in:
            t = (near - a[2]) / (b[2] - a[2])
            out.append(a + t * (b - a))
    return np.array(out, dtype=np.float64).reshape(-1, 3)


def _footprint(b: np.ndarray) -> np.ndarray:
    """Half the width (in the units of `b`) of the box filter standing for one pixel's square
    mapped by the grid values `b` (h + 2, w + 2: a one-pixel halo around the pixels), shape
    (h, w): half the norm of (db/du, db/dv) (central differences). The box has the area of the
    mapped square when the mapping is a rotation (the bounding box would have up to twice)."""
    du = 0.5 * (b[1:-1, 2:] - b[1:-1, :-2])
    dv = 0.5 * (b[2:, 1:-1] - b[:-2, 1:-1])
    return np.maximum(0.5 * np.sqrt(du * du + dv * dv), 1e-9)


def _overlap(a0, a1, lo: float, hi: float):
    """Length of [a0, a1] inside [lo, hi] (element-wise)."""
    return np.maximum(np.minimum(a1, hi) - np.maximum(a0, lo), 0.0)


def _dark(deficit: np.ndarray, x0, x1, y0, y1) -> np.ndarray:
    """Integral of the piecewise constant bit picture `deficit` (n, n) (cell [c, c + 1] x
    [r, r + 1] holds deficit[r, c], zero outside) over the boxes [x0, x1] x [y0, y1] (bit
    units, element-wise): exact, as the sum over the cells of their value times the box's
    overlap with them. A box narrower than a bit (a pixel where the bits look larger than a
    pixel) meets at most 2 x 2 cells, summed directly; the others over all the cells."""
    n = deficit.shape[0]
    out = np.zeros(x0.shape)
    touch = (x1 > 0) & (x0 < n) & (y1 > 0) & (y0 < n)
    if not touch.any():
        return out
    x0, x1, y0, y1 = x0[touch], x1[touch], y0[touch], y1[touch]
    c0, r0 = np.floor(x0), np.floor(y0)
    small = (x1 < c0 + 2.0) & (y1 < r0 + 2.0)
    value = np.empty(x0.shape)
    if small.any():
        padded = np.zeros((n + 2, n + 2))  # a ring of zero cells around the marker
        padded[1:-1, 1:-1] = deficit
        c, r = c0[small], r0[small]
        a0, a1, b0, b1 = x0[small], x1[small], y0[small], y1[small]
        wx0, wx1 = np.minimum(a1, c + 1.0) - a0, np.maximum(a1 - (c + 1.0), 0.0)
        wy0, wy1 = np.minimum(b1, r + 1.0) - b0, np.maximum(b1 - (r + 1.0), 0.0)
        i0 = (np.clip(c, -1, n) + 1).astype(np.intp)
        i1 = (np.clip(c + 1, -1, n) + 1).astype(np.intp)
        j0 = (np.clip(r, -1, n) + 1).astype(np.intp)
        j1 = (np.clip(r + 1, -1, n) + 1).astype(np.intp)
        value[small] = (padded[j0, i0] * wx0 + padded[j0, i1] * wx1) * wy0 + (
            padded[j1, i0] * wx0 + padded[j1, i1] * wx1
        ) * wy1
    large = ~small
    if large.any():
        edges = np.arange(n + 1, dtype=np.float64)
        ox = np.maximum(
            np.minimum(x1[large, None], edges[1:]) - np.maximum(x0[large, None], edges[:-1]), 0.0
        )
        oy = np.maximum(
            np.minimum(y1[large, None], edges[1:]) - np.maximum(y0[large, None], edges[:-1]), 0.0
        )
        value[large] = ((oy @ deficit) * ox).sum(axis=1)
    out[touch] = value
    return out


class Renderer:
    """Renders images of targets for one camera (precomputes what does not depend on the pose).

    Parameters
    ----------
    camera : Camera
        Intrinsics, distortion and image size of the images.
    """

    def __init__(self, camera: Camera):
        if not isinstance(camera, Camera):
            raise TypeError(f"camera: expected a Camera, got {type(camera).__name__}")
        self.camera = camera
        self.width, self.height = camera.width, camera.height

    def __repr__(self) -> str:
        return f"Renderer(camera={self.camera!r})"

    # -- pixel grids -------------------------------------------------------------------------
    def _grid(self, u0: int, u1: int, v0: int, v1: int):
        """Undistorted positions (X, Y) of the pixel centres of columns u0..u1-1 and rows
        v0..v1-1: broadcastable (1, w) and (h, 1) arrays without distortion, (h, w) with."""
        us = np.arange(u0, u1, dtype=np.float64)[None, :]
        vs_ = np.arange(v0, v1, dtype=np.float64)[:, None]
        if not self.camera.has_distortion:
            return us, vs_
        U, V = np.broadcast_arrays(us, vs_)
        und = self._undistort(np.column_stack([U.ravel(), V.ravel()]))
        return und[:, 0].reshape(U.shape), und[:, 1].reshape(U.shape)

    def _undistort(self, pixels: np.ndarray) -> np.ndarray:
        try:
            return self.camera.undistort(pixels)
        except ValueError:  # pixels beyond the model's fold: never part of a target
            out = np.full_like(pixels, np.nan)
            for i, p in enumerate(pixels):
                try:
                    out[i] = self.camera.undistort(p[None])[0]
                except ValueError:
                    pass
            return out

    def _box(self, points: np.ndarray, pad: float):
        """Integer pixel box [u0, u1) x [v0, v1) covering `points` (image pixels), clipped."""
        if len(points) == 2 and np.all(np.isfinite(points)):
            lo, hi = points[0], points[1]
            umin, umax, vmin, vmax = float(lo[0]), float(hi[0]), float(lo[1]), float(hi[1])
        else:
            umin, umax = float(np.nanmin(points[:, 0])), float(np.nanmax(points[:, 0]))
            vmin, vmax = float(np.nanmin(points[:, 1])), float(np.nanmax(points[:, 1]))
        u0 = max(math.floor(umin - pad), 0)
        u1 = min(math.ceil(umax + pad) + 1, self.width)
        v0 = max(math.floor(vmin - pad), 0)
        v1 = min(math.ceil(vmax + pad) + 1, self.height)
        if u0 >= u1 or v0 >= v1:
            return None
        return u0, u1, v0, v1

    # -- dots --------------------------------------------------------------------------------
    def _draw_dots(self, image: np.ndarray, cTo: np.ndarray, target: DotTarget, scale: float):
        conics, depths = _disc_conics(self.camera, cTo, target)
        fg = float(target.intensity) * scale
        for i in np.argsort(-depths):  # far to near: nearer dots cover farther ones
            C = conics[i]
            e = None if C is None else _ellipse(C)
            if e is None:
                continue
            centre, half, M = e
            if self.camera.has_distortion:
                L = np.linalg.cholesky(M)
                t = np.linspace(0.0, 2.0 * np.pi, 48, endpoint=False)
                ring = centre + np.column_stack([np.cos(t), np.sin(t)]) @ np.linalg.inv(L)
                try:
                    outline = self.camera.distort(ring)
                except ValueError:
                    continue
                box = self._box(outline, 2.0)
            else:
                box = self._box(np.array([centre - half, centre + half]), 1.5)
            if box is None:
                continue
            u0, u1, v0, v1 = box
            X, Y = self._grid(u0, u1, v0, v1)
            # F = m^T C m with m = (X, Y, 1); grad F = 2 (C m)[:2].
            gx = C[0, 0] * X + C[0, 1] * Y + C[0, 2]
            gy = C[1, 0] * X + C[1, 1] * Y + C[1, 2]
            F = X * gx + Y * gy + (C[2, 0] * X + C[2, 1] * Y + C[2, 2])
            if self.camera.has_distortion:
                # Distance in image pixels: the gradient through the undistortion's Jacobian
                # (central differences of the undistorted grid; one-sided at the box edges).
                dXu, dXv = np.gradient(X, axis=1), np.gradient(X, axis=0)
                dYu, dYv = np.gradient(Y, axis=1), np.gradient(Y, axis=0)
                Gu = 2.0 * (gx * dXu + gy * dYu)
                Gv = 2.0 * (gx * dXv + gy * dYv)
                grad = np.hypot(Gu, Gv)
            else:
                grad = 2.0 * np.hypot(gx, gy)
            with np.errstate(invalid="ignore", divide="ignore"):
                coverage = np.clip(0.5 - F / grad, 0.0, 1.0)
            coverage[~np.isfinite(coverage)] = 0.0
            _composite(image[v0:v1, u0:u1], coverage, fg)

    # -- markers -----------------------------------------------------------------------------
    def _draw_marker(self, image: np.ndarray, cTo: np.ndarray, target: MarkerTarget, scale):
        # Per output pixel (memory bounded by the image, whatever the margin): the pixel's ray
        # meets the marker's plane at an object point; its colour is the marker's picture
        # averaged over the pixel's footprint there (a box in the marker's bit units, from the
        # local derivatives of the mapping), exactly (the overlap of that box with each bit).
        box = self._marker_box(cTo, target)
        if box is None:
            return
        u0, u1, v0, v1 = box
        s, bits = target.side, target._bits
        quiet = target.margin * bits  # the quiet zone's width, bits
        deficit = 255.0 - target._texture.astype(np.float64)  # 0 on white bits
        # Undistorted pixel m -> marker bit coordinates: the object point (x, y) of the plane
        # is (Hinv m)[:2] / (Hinv m)[2] with H = K [r1 r2 t]; (Hinv m)[2] = 1 / depth > 0 for
        # the points in front of the camera (the rest of the plane is not seen).
        Hinv = np.linalg.inv(self.camera.K @ np.column_stack([cTo[:3, 0], cTo[:3, 1], cTo[:3, 3]]))
        to_bits = np.array([[bits / s, 0.0, 0.5 * bits], [0.0, bits / s, 0.5 * bits], [0, 0, 1]])
        G = to_bits @ Hinv
        band = 64  # rows per pass: the temporaries stay a few MB
        for va in range(v0, v1, band):
            vb = min(va + band, v1)
            # The band's pixels and a one-pixel halo (for the derivatives).
            X, Y = self._grid(u0 - 1, u1 + 1, va - 1, vb + 1)
            with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
                w = G[2, 0] * X + G[2, 1] * Y + G[2, 2]
                inv = np.where(w > 0, 1.0 / w, np.nan)  # behind the camera: not seen
                bx = (G[0, 0] * X + G[0, 1] * Y + G[0, 2]) * inv
                by = (G[1, 0] * X + G[1, 1] * Y + G[1, 2]) * inv
                # The footprint's half-widths (bits): half the pixel's extent along each axis.
                fx, fy = _footprint(bx), _footprint(by)
                bx, by = bx[1:-1, 1:-1], by[1:-1, 1:-1]
                x0, x1, y0, y1 = bx - fx, bx + fx, by - fy, by + fy
                area = (x1 - x0) * (y1 - y0)
                lo, hi = -quiet, bits + quiet
                cover = _overlap(x0, x1, lo, hi) * _overlap(y0, y1, lo, hi)
                dark = _dark(deficit, x0, x1, y0, y1)
                alpha = cover / area
                colour = (255.0 * cover - dark) / area  # premultiplied by alpha
            bad = ~(np.isfinite(alpha) & np.isfinite(colour))
            alpha[bad] = 0.0
            colour[bad] = 0.0
            alpha = np.clip(alpha, 0.0, 1.0)
            region = image[va:vb, u0:u1]
            blended = region * (1.0 - alpha) + scale * np.clip(colour, 0.0, 255.0)
            region[...] = (blended + 0.5).astype(np.uint8) if region.dtype == np.uint8 else blended

    def _marker_box(self, cTo: np.ndarray, target: MarkerTarget):
        """Pixel box of the visible part of the marker and its quiet zone, or None: the square
        clipped at the near plane in camera coordinates, projected (and distorted)."""
        cam = self.camera
        full = target.side * (1.0 + 2.0 * target.margin)
        corners = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]]) * 0.5 * full
        polygon = _clip_near(transform_points(cTo, corners), _NEAR)
        if len(polygon) == 0:
            return None
        # The pinhole projection, the depths at least the near plane; far beyond the image,
        # a bound keeps the box's arithmetic finite.
        K = cam.K
        with np.errstate(over="ignore", invalid="ignore"):
            z = np.maximum(polygon[:, 2], _NEAR)
            pin = np.column_stack(
                [
                    K[0, 0] * polygon[:, 0] / z + K[0, 1] * polygon[:, 1] / z + K[0, 2],
                    K[1, 1] * polygon[:, 1] / z + K[1, 2],
                ]
            )
        if not np.all(np.isfinite(pin)):
            return None
        pin = np.clip(pin, -1e9, 1e9)
        if cam.has_distortion:
            t = np.linspace(0.0, 1.0, 25)
            edges = np.concatenate(
                [pin[j] + np.outer(t, pin[(j + 1) % len(pin)] - pin[j]) for j in range(len(pin))]
            )
            if np.max(np.abs(edges - cam.K[:2, 2])) > 10.0 * max(self.width, self.height):
                # Far outside: distortion models are not monotonic there, take the whole image
                return 0, self.width, 0, self.height
            try:
                pin = cam.distort(edges)
            except ValueError:
                return 0, self.width, 0, self.height
        return self._box(pin, 2.0)

    # -- the whole image ---------------------------------------------------------------------
    def render(
        self,
        cTo,
        target,
        *,
        background: float = 235.0,
        channels: int = 1,
        blur: float = 0.0,
        noise: float = 0.0,
        gradient: tuple[float, float] = (0.0, 0.0),
        clutter: int = 0,
        seed: int = 0,
    ) -> np.ndarray:
        """The image of `target` at pose `cTo` (object in the camera frame).

        Parameters
        ----------
        cTo : array_like, shape (4, 4)
        target : DotTarget or MarkerTarget, or a sequence of them
        background : float
            Grey level of the background (0-255).
        channels : {1, 3}
            (H, W) grey or (H, W, 3) BGR (grey replicated, as a colour camera of a grey scene).
        blur : float
            Standard deviation (pixels, >= 0) of a Gaussian defocus blur.
        noise : float
            Standard deviation (grey levels, >= 0) of additive Gaussian sensor noise.
        gradient : (float, float)
            Illumination gain change across the image along u and v: the gain is
            ``1 + gu (u / W - 0.5) + gv (v / H - 0.5)``, with ``|gu| + |gv| <= 2`` (a gain
            that stays >= 0).
        clutter : int
            Number of random light rectangles and lines in the background (>= 0), drawn at grey
            levels in ``[background + (255 - background) / 4, 255]``: never darker than the
            background, so that they never look like (dark) dots. On a white background
            (255) they are invisible.
        seed : int
            Seed of the noise and the clutter: the same seed gives the same image, bit for bit.

        Returns
        -------
        numpy.ndarray, uint8, shape (H, W) or (H, W, 3)
        """
        cTo = _checks.pose(cTo, "cTo")
        if _checks.integer(channels, "channels") not in (1, 3):
            raise ValueError(f"channels: must be 1 or 3, got {channels}")
        background = _checks.real_number(background, "background", minimum=0.0, maximum=255.0)
        # A blur wider than the image is a constant image: larger ones would only cost time (a
        # kernel of 6 sigma), so they are refused.
        blur = _checks.real_number(blur, "blur", minimum=0.0, maximum=max(self.width, self.height))
        noise = _checks.real_number(noise, "noise", minimum=0.0, maximum=1e6)
        clutter = _checks.integer(clutter, "clutter", minimum=0, maximum=10_000)
        gu, gv = _checks.real_array(gradient, "gradient", (2,))
        if abs(gu) + abs(gv) > 2.0:
            # Beyond, the gain is negative in a corner (and 1e300 overflows the grey levels).
            raise ValueError(
                f"gradient: |gu| + |gv| must be <= 2 (a gain >= 0 everywhere), got ({gu}, {gv})"
            )
        seed = _checks.integer(seed, "seed", minimum=0)
        targets = list(target) if isinstance(target, (list, tuple)) else [target]
        for t in targets:
            if not isinstance(t, (DotTarget, MarkerTarget)):
                raise TypeError(
                    f"target: expected a DotTarget or MarkerTarget, got {type(t).__name__}"
                )
        rng = np.random.default_rng(seed)
        effects = bool(clutter or gu or gv or blur > 0 or noise > 0)
        if effects:
            image = np.full((self.height, self.width), background, dtype=np.float32)
        else:  # composited in uint8 only where the targets are: the fast path
            image = np.full((self.height, self.width), int(round(background)), dtype=np.uint8)
        if clutter:
            self._draw_clutter(image, int(clutter), background, rng)
        for t in targets:
            if isinstance(t, DotTarget):
                self._draw_dots(image, cTo, t, 1.0)
            else:
                self._draw_marker(image, cTo, t, 1.0)
        if gu or gv:
            u = np.arange(self.width, dtype=np.float32) / self.width - 0.5
            v = np.arange(self.height, dtype=np.float32) / self.height - 0.5
            image *= 1.0 + gv * v[:, None] + gu * u[None, :]
        if blur > 0:
            cv2 = require("cv2")

            image = cv2.GaussianBlur(image, (0, 0), blur)
        if noise > 0:
            image += rng.normal(0.0, noise, image.shape).astype(np.float32)
        out = np.clip(image + 0.5, 0, 255).astype(np.uint8) if effects else image
        if channels == 3:
            out = np.repeat(out[:, :, None], 3, axis=2)
        return out

    def _draw_clutter(self, image, count, background, rng):
        cv2 = require("cv2")

        # Lighter than the background (the dots are dark): a distractor, never a dot.
        low = background + 0.25 * (255.0 - background)
        for _ in range(count):
            level = float(rng.uniform(low, 255.0))
            u, v = rng.uniform(0, self.width), rng.uniform(0, self.height)
            if rng.uniform() < 0.5:
                w, h = rng.uniform(5, self.width / 4), rng.uniform(5, self.height / 4)
                cv2.rectangle(
                    image, (int(u), int(v)), (int(u + w), int(v + h)), level, -1, cv2.LINE_AA
                )
            else:
                u2, v2 = rng.uniform(0, self.width), rng.uniform(0, self.height)
                cv2.line(
                    image,
                    (int(u), int(v)),
                    (int(u2), int(v2)),
                    level,
                    int(rng.integers(1, 4)),
                    cv2.LINE_AA,
                )


def render(camera: Camera, cTo, target, **options) -> np.ndarray:
    """The image of `target` seen by `camera` at pose `cTo`; see ``Renderer.render``.

    A 640 x 480 image of a 4-dot target takes about 0.5 ms (``benchmarks/python/bench.py``);
    build a ``Renderer`` once to render many images with one camera.

    Parameters
    ----------
    camera : Camera
        The camera whose image is rendered.
    cTo : array_like, shape (4, 4)
        Pose of the object frame o in the camera frame c.
    target : DotTarget or MarkerTarget, or a sequence of them
        What is drawn (in frame o).
    **options
        The keywords of ``Renderer.render``.
    """
    return Renderer(camera).render(cTo, target, **options)


def render_stereo(rig: StereoRig, cTo, target, **options) -> tuple[np.ndarray, np.ndarray]:
    """Left and right images of `target` at pose `cTo` in the rig's cyclopean frame.

    Parameters
    ----------
    rig : StereoRig
        The rig: its camera (both sides) and ``cTl``, ``cTr``.
    cTo : array_like, shape (4, 4)
        Pose of the object frame o in the rig's cyclopean frame c.
    target : DotTarget or MarkerTarget, or a sequence of them
        What is drawn (in frame o).
    **options
        The keywords of ``Renderer.render``.

    Returns
    -------
    (left, right) : tuple of numpy.ndarray
        The images of the left (x = -b/2) and right (x = +b/2) cameras.
    """
    if not isinstance(rig, StereoRig):
        raise TypeError(f"rig: expected a StereoRig, got {type(rig).__name__}")
    cTo = _checks.pose(cTo, "cTo")
    renderer = Renderer(rig.camera)
    left = renderer.render(compose(inverse(rig.cTl), cTo), target, **options)
    right = renderer.render(compose(inverse(rig.cTr), cTo), target, **options)
    return left, right
