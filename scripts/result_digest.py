#!/usr/bin/env python3
"""Digests of every simulated scheme's recorded run, to compare two builds bit for bit.

A change of compile flags that leaves the arithmetic alone (optimisation level, visibility,
precompiled headers, where a template is instantiated) must leave every result bit-identical.
This runs each scheme `simulate` knows (4 and 20 points, history recorded), a Python loop on
`Servo` and POSIT with and without refinement, and prints one SHA-256 per run over every array
of the result, so that two builds compare with `diff`::

    PYTHONPATH=<build A>/python python scripts/result_digest.py > a.txt
    PYTHONPATH=<build B>/python python scripts/result_digest.py > b.txt
    diff a.txt b.txt
"""

from __future__ import annotations

import hashlib
import sys

import numpy as np
from visualservo import _core as core
from visualservo import paper


def _target(n_points: int) -> np.ndarray:
    if n_points == 4:
        return np.asarray(core.targets.tetrahedron(0.1), dtype=float)
    rng = np.random.default_rng(n_points)
    points = rng.uniform(-0.05, 0.05, size=(n_points, 3))
    return points - points.mean(axis=0)


def digest(scheme: str, n_points: int) -> str:
    """SHA-256 over the arrays and scalars of one recorded 300-iteration run of `scheme`."""
    kwargs = dict(dt=0.04, max_time=12.0, record_history=True)
    if core.scheme(scheme).monocular:
        kwargs["camera"] = paper.monocular_camera()
    else:
        kwargs["rig"] = paper.stereo_rig()
    target = np.asarray(core.targets.square(0.2), dtype=float)
    if not (scheme == "moments" and n_points == 4):
        target = _target(n_points)
    cTo = core.pose([0.01, -0.01, 0.62], [0.05, -0.05, 0.1])
    cdTo = core.pose([-0.01, 0.01, 0.55], [-0.03, 0.04, -0.05])
    result = core.simulate(scheme, target, cTo, cdTo, **kwargs)
    h = hashlib.sha256()
    for name in sorted(n for n in dir(result) if not n.startswith("_")):
        value = getattr(result, name)
        if callable(value):
            continue
        if isinstance(value, np.ndarray):
            h.update(name.encode() + np.ascontiguousarray(value).tobytes())
        else:
            h.update(f"{name}={value!r}".encode())
    return f"{scheme} n={n_points} iterations={result.iterations} {result.status} {h.hexdigest()}"


def _hash(arrays) -> str:
    h = hashlib.sha256()
    for a in arrays:
        h.update(np.ascontiguousarray(np.asarray(a, dtype=float)).tobytes())
    return h.hexdigest()


def servo_digest() -> str:
    """SHA-256 of the twists of 300 steps of a Python loop on `Servo` (the bindings' path)."""
    camera = paper.monocular_camera()
    target = _target(4)
    servo = core.Servo("ibvs", camera=camera, target=target, gain=0.5)
    servo.set_desired_pose(core.pose([-0.01, 0.01, 0.55], [-0.03, 0.04, -0.05]))
    wTc = core.inverse(core.pose([0.01, -0.01, 0.62], [0.05, -0.05, 0.1]))
    twists = []
    for k in range(300):
        p = core.transform_points(core.inverse(wTc), target)
        out = servo.update((camera.project(p), p[:, 2]), t=0.04 * k)
        twists.append(out.twist)
        wTc = core.compose(wTc, core.exp_twist(out.twist, 0.04))
    return f"Servo loop from Python {_hash([*twists, wTc])}"


def pose_digest() -> str:
    """SHA-256 of POSIT poses (with and without refinement) of noisy coplanar and 3D points."""
    camera = paper.monocular_camera()
    rng = np.random.default_rng(3)
    poses = []
    for n, coplanar in ((4, True), (20, True), (8, False), (50, False)):
        P = rng.uniform(-0.1, 0.1, size=(n, 3))
        if coplanar:
            P[:, 2] = 0.0
        cTo = core.pose_from_rvec_tvec([0.4, -0.3, 0.2], [0.03, -0.02, 1.0])
        m = camera.project(P @ cTo[:3, :3].T + cTo[:3, 3])
        m = m + rng.normal(scale=0.5, size=m.shape)
        for refine in (False, True):
            estimate = core.Posit(P).estimate(m, camera, refine=refine)
            poses += [v for v in vars_of(estimate) if isinstance(v, np.ndarray)]
    return f"Posit.estimate {_hash(poses)}"


def vars_of(obj) -> list:
    """The public non-callable attributes of a bound object, by name."""
    names = sorted(n for n in dir(obj) if not n.startswith("_"))
    return [v for v in (getattr(obj, n) for n in names) if not callable(v)]


def main() -> int:
    for scheme in (t.name for t in core.schemes() if t.simulated):
        for n_points in (4, 20):
            try:
                print(digest(scheme, n_points))
            except ValueError as error:  # a scheme that refuses this target says so, same in both
                print(f"{scheme} n={n_points} refused: {error}")
    print(servo_digest())
    print(pose_digest())
    return 0


if __name__ == "__main__":
    sys.exit(main())
