"""Counter-based random numbers (a function of seed, stream, index and column, vectorized over
the index), the initial poses of random tasks and the perturbed keywords of a run."""

from __future__ import annotations

import math
import zlib

import numpy as np

from .. import _core as core

_GOLDEN = np.uint64(0x9E3779B97F4A7C15)
_MIX1 = np.uint64(0xBF58476D1CE4E5B9)
_MIX2 = np.uint64(0x94D049BB133111EB)


def _mix(x: np.ndarray) -> np.ndarray:
    """SplitMix64's finalizer on uint64 arrays (wrapping arithmetic)."""
    with np.errstate(over="ignore"):
        x = x + _GOLDEN
        x = (x ^ (x >> np.uint64(30))) * _MIX1
        x = (x ^ (x >> np.uint64(27))) * _MIX2
    return x ^ (x >> np.uint64(31))


def _stream(name: str) -> int:
    return zlib.crc32(name.encode())


def _keys(seed: int, stream: str, indices: np.ndarray) -> np.ndarray:
    base = _mix(np.array([seed], dtype=np.uint64)) ^ np.uint64(_stream(stream))
    return _mix(_mix(base) ^ np.asarray(indices, dtype=np.uint64))


def _uniform(seed: int, stream: str, indices, count: int) -> np.ndarray:
    """(len(indices), count) uniforms in [0, 1), a function of (seed, stream, index, column)."""
    keys = _keys(seed, stream, indices)[:, None]
    columns = np.arange(1, count + 1, dtype=np.uint64)[None, :]
    bits = _mix(keys ^ _mix(columns))
    return (bits >> np.uint64(11)).astype(np.float64) * (1.0 / 9007199254740992.0)


def _unit_vectors(u: np.ndarray) -> np.ndarray:
    """Uniform unit vectors (m, 3) from two uniform columns (m, 2)."""
    z = 2.0 * u[:, 0] - 1.0
    phi = 2.0 * math.pi * u[:, 1]
    r = np.sqrt(np.maximum(0.0, 1.0 - z * z))
    return np.stack([r * np.cos(phi), r * np.sin(phi), z], axis=1)


def _displaced(cdTo, angle, axis, distance, direction) -> np.ndarray:
    """(m, 4, 4) poses cTo = inverse(dTc) cdTo of cameras displaced from the desired one by
    dTc = (R(axis * angle), distance * direction) (Rodrigues' formula, eq. 68)."""
    m = len(angle)
    k = np.zeros((m, 3, 3))
    k[:, 0, 1], k[:, 0, 2], k[:, 1, 2] = -axis[:, 2], axis[:, 1], -axis[:, 0]
    k[:, 1, 0], k[:, 2, 0], k[:, 2, 1] = axis[:, 2], -axis[:, 1], axis[:, 0]
    s, c = np.sin(angle)[:, None, None], np.cos(angle)[:, None, None]
    dRc = np.eye(3) + s * k + (1.0 - c) * (k @ k)
    t = distance[:, None] * direction
    cRd = np.transpose(dRc, (0, 2, 1))
    out = np.zeros((m, 4, 4))
    out[:, :3, :3] = cRd @ cdTo[:3, :3]
    out[:, :3, 3] = np.einsum("mij,mj->mi", cRd, cdTo[:3, 3] - t)
    out[:, 3, 3] = 1.0
    return out


def _in_view(camera, target, cTo, margin) -> np.ndarray:
    """(m,) bool: every target point in front of the camera and `margin` px inside the image."""
    points = np.einsum("mij,nj->mni", cTo[:, :3, :3], target) + cTo[:, None, :3, 3]
    z = points[..., 2]
    front = np.all(z > 1e-3, axis=1)
    z = np.where(z > 1e-3, z, 1.0)
    x, y = points[..., 0] / z, points[..., 1] / z
    u = camera.fx * x + camera.skew * y + camera.cx
    v = camera.fy * y + camera.cy
    border = np.minimum(np.minimum(u, camera.width - u), np.minimum(v, camera.height - v))
    return front & np.all(border >= margin, axis=1)


def initial_poses(task, seed: int, seed_indices) -> list:
    """What `Campaign.initial_poses` does for `task` (a campaign's `_Task`) and campaign `seed`."""
    indices = np.asarray(seed_indices, dtype=np.int64)
    if task.kind == "benchmark":
        return [task.base.cTo] * len(indices)
    camera = task.base.camera
    target = np.asarray(task.base.target, dtype=float)
    cdTo = np.asarray(task.base.cdTo, dtype=float)
    poses = np.empty((len(indices), 4, 4))
    pending = np.arange(len(indices))
    for attempt in range(1000):
        if len(pending) == 0:
            break
        u = _uniform(seed, f"task/{task.name}/{attempt}", indices[pending], 6)
        low, high = np.radians(task.angle_deg)
        cTo = _displaced(
            cdTo,
            low + (high - low) * u[:, 0],
            _unit_vectors(u[:, 1:3]),
            task.distance_m[0] + (task.distance_m[1] - task.distance_m[0]) * u[:, 3],
            _unit_vectors(u[:, 4:6]),
        )
        ok = _in_view(camera, target, cTo, task.margin_px)
        poses[pending[ok]] = cTo[ok]
        pending = pending[~ok]
    if len(pending):
        raise ValueError(
            f"tasks.{task.name}: no initial pose with the target in view after 1000 draws; "
            "narrow angle_deg or distance_m"
        )
    return list(poses)


def perturbed(kwargs: dict, task, p, level: float, indices, seed: int):
    """What `Campaign._perturbed` does to the run keywords `kwargs` of `task` (a `_Task`) under
    perturbation `p` (a `_Perturbation`) at `level`: (kwargs shared by the chunk, per-run
    overrides or None)."""
    kind = p.kind
    if kind == "none" or (level == 0.0 and kind not in ("rate_2d",)):
        return kwargs, None
    camera = task.base.camera
    stereo = "rig" in kwargs

    def with_camera(cam):
        if stereo:
            return {"controller_rig": core.StereoRig(cam, task.base.baseline)}
        return {"controller_camera": cam}

    if kind == "focal_length":
        cam = core.Camera(
            camera.fx * (1 + level),
            camera.fy * (1 + level),
            camera.cx,
            camera.cy,
            camera.skew,
            width=camera.width,
            height=camera.height,
        )
        kwargs.update(with_camera(cam))
        return kwargs, None
    if kind == "stereo_baseline":
        if stereo:
            kwargs["controller_rig"] = core.StereoRig(camera, task.base.baseline * (1 + level))
        return kwargs, None
    if kind == "pixel_noise":
        kwargs["noise"] = core.PixelNoise.uniform(level, level)
        return kwargs, None
    if kind == "delay":
        kwargs["delay"] = bool(level)
        return kwargs, None
    if kind == "rate_2d":
        kwargs["rate_2d"] = level
        return kwargs, None
    if kind == "depth":
        kwargs["depth_scale"] = 1.0 + level
        return kwargs, None
    if kind == "distortion":
        lens = core.Camera(
            camera.fx,
            camera.fy,
            camera.cx,
            camera.cy,
            camera.skew,
            width=camera.width,
            height=camera.height,
            distortion=[level, 0.0, 0.0, 0.0, 0.0],
        )
        if stereo:
            kwargs["rig"] = core.StereoRig(lens, task.base.baseline)
            kwargs["controller_rig"] = core.StereoRig(camera, task.base.baseline)
        else:
            kwargs["camera"] = lens
            kwargs["controller_camera"] = camera
        return kwargs, None
    overrides = []
    if kind == "target_model":
        target = np.asarray(task.base.target, dtype=float)
        n = len(target)
        u = _uniform(seed, f"perturbation/{p.name}", indices, 2 * n)
        for k in range(len(indices)):
            moves = _unit_vectors(u[k].reshape(n, 2)) * level
            overrides.append({"controller_target": target + moves})
        return kwargs, overrides
    u = _uniform(seed, f"perturbation/{p.name}", indices, 2)
    if kind == "principal_point":
        phi = 2.0 * math.pi * u[:, 0]
        for k in range(len(indices)):
            cam = core.Camera(
                camera.fx,
                camera.fy,
                camera.cx + level * math.cos(phi[k]),
                camera.cy + level * math.sin(phi[k]),
                camera.skew,
                width=camera.width,
                height=camera.height,
            )
            overrides.append(with_camera(cam))
        return kwargs, overrides
    if task.robot == "free":
        return kwargs, None  # eTc does not act on a free-flying camera
    eTc = np.asarray(kwargs.get("eTc", np.eye(4)), dtype=float)
    directions = _unit_vectors(u)
    for k in range(len(indices)):
        if kind == "hand_eye_rotation":
            error = core.pose([0.0, 0.0, 0.0], math.radians(level) * directions[k])
        else:
            error = core.pose(level * directions[k], [0.0, 0.0, 0.0])
        overrides.append({"controller_eTc": eTc @ error})
    return kwargs, overrides
