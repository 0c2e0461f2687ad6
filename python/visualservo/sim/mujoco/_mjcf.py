"""The MJCF writer of the library's own arms: capsules on a table, nothing downloaded.

``arm_xml(arm)`` returns a self-contained MJCF string: a table whose top is the plane z = 0 of
the world, the arm's base at the world origin, one body per link (hinge about its local z, the
datasheet range), capsules from each joint to the next, a box hand on the flange and the flange
site ``flange`` (frame e). Gravity is compensated on every link (``gravcomp``); contacts are
enabled between the arm and the table only (``contype``/``conaffinity``), so that a hand that
reaches the table is reported, while the capsules of neighbouring links may overlap.
The camera, the target and the actuators are added by the scene (``_scene``), the same way
as for a user's MJCF.
"""

from __future__ import annotations

import numpy as np

from ._arms import ArmDescription

__all__ = ["HAND_HALF_SIZE", "TABLE_GEOM", "arm_xml", "quaternion", "vector"]

TABLE_GEOM = "table"
HAND_HALF_SIZE = (0.03, 0.09, 0.025)  # the box on the flange, m: x, y, z (z from the flange)
_DENSITY = 1000.0  # kg/m^3: link masses of a few kilograms
_ARMATURE = 0.1  # kg m^2: rotor inertia seen at each joint, keeps the wrist servos stiff


def vector(values) -> str:
    """A space-separated MJCF vector."""
    return " ".join(f"{float(v):.17g}" for v in values)


def quaternion(R: np.ndarray) -> np.ndarray:
    """Unit quaternion (w, x, y, z) of a rotation matrix (3, 3), w >= 0."""
    R = np.asarray(R, dtype=float)
    trace = np.trace(R)
    if trace > 0:
        s = 2.0 * np.sqrt(1.0 + trace)
        q = [0.25 * s, (R[2, 1] - R[1, 2]) / s, (R[0, 2] - R[2, 0]) / s, (R[1, 0] - R[0, 1]) / s]
    else:
        i = int(np.argmax(np.diag(R)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * np.sqrt(1.0 + R[i, i] - R[j, j] - R[k, k])
        q = [0.0] * 4
        q[0] = (R[k, j] - R[j, k]) / s
        q[1 + i] = 0.25 * s
        q[1 + j] = (R[j, i] + R[i, j]) / s
        q[1 + k] = (R[k, i] + R[i, k]) / s
    q = np.asarray(q)
    q = q / np.linalg.norm(q)
    return -q if q[0] < 0 else q


def _segment(body: str, start, end, radius: float, rgba: str) -> str:
    start, end = np.asarray(start, float), np.asarray(end, float)
    common = f'contype="1" conaffinity="0" rgba="{rgba}" density="{_DENSITY}"'
    if np.linalg.norm(end - start) < 1e-6:
        return (
            f'<geom name="{body}_geom" type="sphere" size="{radius}" pos="{vector(start)}" '
            f"{common}/>"
        )
    return (
        f'<geom name="{body}_geom" type="capsule" size="{radius}" '
        f'fromto="{vector(start)} {vector(end)}" {common}/>'
    )


def arm_xml(arm: ArmDescription, timestep: float = 0.002) -> str:
    """The MJCF of ``arm`` on its table (module notes).

    Parameters
    ----------
    arm : ArmDescription
    timestep : float
        Physics time step, s.

    Returns
    -------
    str
        MJCF; joints ``joint1`` .. ``jointn``, bodies ``base``, ``link1`` .. ``linkn``, the
        flange site ``flange`` and the table geom ``table``.
    """
    P, F = arm.joint_transforms()
    colours = ("0.92 0.92 0.92 1", "0.3 0.3 0.32 1")
    rest = [p[:3, 3] for p in P[1:]] + [F[:3, 3]]
    body_xml = ""
    # Innermost first: each body holds its joint, its capsule to the next joint, its child.
    hx, hy, hz = HAND_HALF_SIZE
    hand = (
        f'<site name="flange" pos="{vector(F[:3, 3])}" quat="{vector(quaternion(F[:3, :3]))}" '
        f'size="0.005"/>'
        f'<body name="hand" pos="{vector(F[:3, 3])}" quat="{vector(quaternion(F[:3, :3]))}" '
        f'gravcomp="1"><geom name="hand_geom" type="box" size="{hx} {hy} {hz}" pos="0 0 {hz}" '
        f'contype="1" conaffinity="0" rgba="0.3 0.3 0.32 1" density="{_DENSITY}"/></body>'
    )
    for i in reversed(range(arm.n)):
        name = f"link{i + 1}"
        T = P[i]
        inner = hand if i == arm.n - 1 else body_xml
        # A first joint at the base (standard DH) starts its capsule one radius up, clear of
        # the table it stands on.
        at_base = i == 0 and np.linalg.norm(T[:3, 3]) < 1e-9
        start = (0.0, 0.0, 1.2 * arm.radius[1] if at_base else 0.0)
        body_xml = (
            f'<body name="{name}" pos="{vector(T[:3, 3])}" quat="{vector(quaternion(T[:3, :3]))}" '
            f'gravcomp="1">'
            f'<joint name="joint{i + 1}" type="hinge" axis="0 0 1" limited="true" '
            f'range="{arm.q_min[i]:.17g} {arm.q_max[i]:.17g}" armature="{_ARMATURE}" '
            f'damping="0.0"/>'
            f"{_segment(name, start, rest[i], arm.radius[i + 1], colours[i % 2])}"
            f"{inner}</body>"
        )
    base = (
        f'<body name="base" pos="0 0 0">'
        f"{_segment('base', (0, 0, 0), P[0][:3, 3], arm.radius[0], colours[1])}"
        f"{body_xml}</body>"
    )
    return (
        f'<mujoco model="{arm.name}">'
        f'<compiler angle="radian" autolimits="true"/>'
        f'<option timestep="{timestep:.17g}" integrator="implicitfast"/>'
        f'<visual><headlight ambient="0.55 0.55 0.55" diffuse="0.45 0.45 0.45" '
        f'specular="0 0 0"/></visual>'
        f"<worldbody>"
        f'<light name="top" pos="0.4 0 2.5" dir="0 0 -1" directional="true" '
        f'diffuse="0.3 0.3 0.3" specular="0 0 0" castshadow="false"/>'
        f'<geom name="{TABLE_GEOM}" type="box" size="1.0 1.0 0.02" pos="0.3 0 -0.02" '
        f'contype="0" conaffinity="1" rgba="0.82 0.8 0.76 1"/>'
        f"{base}</worldbody></mujoco>"
    )
