"""The latency model (the measurement the servo gets is k frames old) and its compensation.

The compensation predicts the old measurement forward over the k cycles it missed, with the
camera twists the runtime commanded since it was taken: s_pred = s + L @ sum(twist_j dt_j)
(first order), with L the interaction matrix of the measured points (eq. 2 of the paper,
docs/conventions.md: a static point moves as p_dot = -v - omega x p in the camera frame).
"""

from __future__ import annotations

import collections

import numpy as np

from .. import _core as core

__all__ = ["LatencyBuffer", "predict"]


class LatencyBuffer:
    """The last k + 1 measurements and the camera displacements commanded since each.

    ``push(measurement, stamp)`` adds a frame; ``used()`` gives the one k frames old (the
    oldest until k + 1 frames have come) with its stamp and the sum of the camera twists times
    dt commanded since it was taken (6,).
    """

    def __init__(self, latency: int):
        self.latency = latency
        self._frames = collections.deque(maxlen=latency + 1)

    def __repr__(self) -> str:
        return f"LatencyBuffer(latency={self.latency}, frames={len(self._frames)})"

    def push(self, measurement, stamp: float) -> None:
        self._frames.append([measurement, stamp, np.zeros(6)])

    def moved(self, twist_c: np.ndarray, dt: float) -> None:
        """The camera moved by twist_c (6,) for dt (s): add it to every frame's displacement."""
        for frame in self._frames:
            frame[2] = frame[2] + twist_c * dt

    def used(self):
        """(measurement, stamp, displacement (6,)) of the frame k old, or None if empty."""
        if not self._frames:
            return None
        measurement, stamp, displacement = self._frames[0]
        return measurement, stamp, displacement.copy()


def _predict_points(camera, pixels, depths, displacement):
    """Pixels (n, 2) and depths (n,) after the camera moved by `displacement` (v, omega) dt."""
    x = camera.normalize(pixels)  # undistorted normalized coordinates (n, 2)
    v, w = displacement[:3], displacement[3:]
    X, Y, Z = x[:, 0], x[:, 1], depths
    # s_dot = L v for normalized image points (eq. 2), applied to the displacement.
    xdot = -v[0] / Z + X * v[2] / Z + X * Y * w[0] - (1 + X * X) * w[1] + Y * w[2]
    ydot = -v[1] / Z + Y * v[2] / Z + (1 + Y * Y) * w[0] - X * Y * w[1] - X * w[2]
    # Z_dot = -v_z - (omega x p)_z with p = Z (x, y, 1).
    zdot = -v[2] - (w[0] * Y * Z - w[1] * X * Z)
    xp, yp, zp = X + xdot, Y + ydot, Z + zdot
    return camera.denormalize(np.stack([xp, yp], axis=1)), zp


def predict(measurement, displacement: np.ndarray, camera=None, depth=None):
    """The measurement predicted forward over the camera `displacement` (6,) = sum(twist dt).

    Parameters
    ----------
    measurement : array, tuple or dict
        Pixels (n, 2) (with `depth`), (pixels, depths), a dict with 'pixels' (and 'depths'),
        or a pose cTo (4, 4) (or a dict with 'cTo').
    displacement : numpy.ndarray, shape (6,)
        Sum of the camera twists (v, omega) times their dt since the measurement (m, rad).
    camera : Camera
        The camera model (pixel measurements).
    depth : float, optional
        Depth (m) of every point when the measurement has none.

    Returns
    -------
    The predicted measurement, of the same form. A pose is moved by the inverse of the
    camera's displacement, ``exp_twist(displacement)^-1 cTo``.
    """
    if not np.any(displacement):
        return measurement

    def points(pixels, depths):
        if camera is None:
            raise ValueError("camera: latency compensation of pixels needs the camera model")
        if depths is None:
            if depth is None:
                raise ValueError(
                    "latency_depth: latency compensation of pixels without depths needs it"
                )
            depths = np.full(pixels.shape[0], float(depth))
        return _predict_points(camera, pixels, depths, displacement)

    def pose(cTo):
        return core.inverse(core.exp_twist(displacement, 1.0)) @ cTo

    if isinstance(measurement, dict):
        out = dict(measurement)
        if "cTo" in out:
            out["cTo"] = pose(out["cTo"])
        if "pixels" in out:
            pixels, depths = points(out["pixels"], out.get("depths"))
            out["pixels"] = pixels
            if "depths" in out:
                out["depths"] = depths
        return out
    if isinstance(measurement, tuple):
        if len(measurement) == 2 and measurement[0].ndim == 2 and measurement[1].ndim == 1:
            return points(measurement[0], measurement[1])
        raise ValueError("measurement: latency compensation takes (pixels, depths) tuples only")
    if measurement.shape == (4, 4):
        return pose(measurement)
    return points(measurement, None)[0]
