"""The arms the library describes itself: published kinematics, ranges and speed limits.

Each arm is a chain ``bTe(q) = P_1 Rz(q_1) P_2 Rz(q_2) ... P_n Rz(q_n) F``: a fixed transform
before each revolute joint (about its local z) and a fixed flange transform F. Both
Denavit-Hartenberg conventions reduce to it:

- modified DH (Craig; Franka's table): frame i = frame i-1 Rx(alpha_i) Tx(a_i) Rz(theta_i)
  Tz(d_i), so P_i = Rx(alpha_i) Tx(a_i) Tz(d_i) and F is the flange offset;
- standard DH (Universal Robots' table): frame i = frame i-1 Rz(theta_i) Tz(d_i) Tx(a_i)
  Rx(alpha_i), so P_1 = I, P_i = Tz(d_{i-1}) Tx(a_{i-1}) Rx(alpha_{i-1}) and F = Tz(d_n)
  Tx(a_n) Rx(alpha_n).

Masses come from the capsules' volume (the scene writer's density); a visual-servoing loop
driven through joint servos with gravity compensation depends on them only through the
servos' gains, which are scaled by the joint-space inertia.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

__all__ = ["PANDA", "UR5E", "ArmDescription"]


def _rx(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    T = np.eye(4)
    T[1:3, 1:3] = [[c, -s], [s, c]]
    return T


def _rz(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    T = np.eye(4)
    T[0:2, 0:2] = [[c, -s], [s, c]]
    return T


def _translation(x: float, y: float, z: float) -> np.ndarray:
    T = np.eye(4)
    T[:3, 3] = (x, y, z)
    return T


@dataclasses.dataclass(frozen=True)
class ArmDescription:
    """A revolute arm from its DH table and its datasheet limits.

    Attributes
    ----------
    name : str
    convention : {'modified', 'standard'}
        Which Denavit-Hartenberg convention ``dh`` follows (module notes).
    dh : numpy.ndarray, shape (n, 4)
        Per joint (a, d, alpha, theta_offset): metres, metres, radians, radians.
    flange : numpy.ndarray, shape (4, 4)
        Modified convention: the flange in the last joint's frame. Standard: applied after the
        last row (identity for UR's table, whose last frame is the flange).
    q_min, q_max, qdot_max, qddot_max : numpy.ndarray, shape (n,)
        Joint range (rad), speed (rad/s) and acceleration (rad/s^2) limits.
    q_home : numpy.ndarray, shape (n,)
        A configuration with the flange's z axis pointing down over the table (rad).
    radius : numpy.ndarray, shape (n + 1,)
        Capsule radius of the base and of each link (m).
    """

    name: str
    convention: str
    dh: np.ndarray
    flange: np.ndarray
    q_min: np.ndarray
    q_max: np.ndarray
    qdot_max: np.ndarray
    qddot_max: np.ndarray
    q_home: np.ndarray
    radius: np.ndarray

    def __repr__(self) -> str:
        return f"ArmDescription(name={self.name!r}, joints={len(self.dh)}, {self.convention} DH)"

    @property
    def n(self) -> int:
        """Number of joints."""
        return len(self.dh)

    def joint_transforms(self) -> tuple[list[np.ndarray], np.ndarray]:
        """The fixed transforms ``P_i`` (n of (4, 4)) and the flange ``F`` (4, 4), module notes."""
        P, F = [], self.flange
        if self.convention == "modified":
            for a, d, alpha, offset in self.dh:
                P.append(_rx(alpha) @ _translation(a, 0, 0) @ _translation(0, 0, d) @ _rz(offset))
        else:
            previous = np.eye(4)
            for a, d, alpha, offset in self.dh:
                P.append(previous @ _rz(offset))
                previous = _translation(0, 0, d) @ _translation(a, 0, 0) @ _rx(alpha)
            F = previous @ self.flange
        return P, F

    def forward_kinematics(self, q) -> np.ndarray:
        """bTe (4, 4): the flange in the base frame at joint positions q (n,) in rad."""
        q = np.asarray(q, dtype=float)
        P, F = self.joint_transforms()
        T = np.eye(4)
        for Pi, qi in zip(P, q):
            T = T @ Pi @ _rz(qi)
        return T @ F


# Franka Emika Panda: the modified-DH table, flange 0.107 m beyond joint 7, and the joint
# ranges, speeds and accelerations of Franka's "Robot and interface specifications".
PANDA = ArmDescription(
    name="panda",
    convention="modified",
    dh=np.array(
        [
            [0.0, 0.333, 0.0, 0.0],
            [0.0, 0.0, -math.pi / 2, 0.0],
            [0.0, 0.316, math.pi / 2, 0.0],
            [0.0825, 0.0, math.pi / 2, 0.0],
            [-0.0825, 0.384, -math.pi / 2, 0.0],
            [0.0, 0.0, math.pi / 2, 0.0],
            [0.088, 0.0, math.pi / 2, 0.0],
        ]
    ),
    flange=_translation(0.0, 0.0, 0.107),
    q_min=np.array([-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973]),
    q_max=np.array([2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973]),
    qdot_max=np.array([2.1750, 2.1750, 2.1750, 2.1750, 2.6100, 2.6100, 2.6100]),
    qddot_max=np.array([15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0]),
    q_home=np.array([0.0, -0.3, 0.0, -2.2, 0.0, 1.9, math.pi / 4]),
    radius=np.array([0.07, 0.065, 0.065, 0.06, 0.06, 0.055, 0.05, 0.045]),
)

# Universal Robots UR5e: the standard-DH table UR publishes, +-360 deg on every joint and
# 180 deg/s (datasheet). UR publishes no joint accelerations: 2 pi rad/s^2 is chosen, below the
# controller's defaults, and is only what the runtime's limiter uses.
UR5E = ArmDescription(
    name="ur5e",
    convention="standard",
    dh=np.array(
        [
            [0.0, 0.1625, math.pi / 2, 0.0],
            [-0.425, 0.0, 0.0, 0.0],
            [-0.3922, 0.0, 0.0, 0.0],
            [0.0, 0.1333, math.pi / 2, 0.0],
            [0.0, 0.0997, -math.pi / 2, 0.0],
            [0.0, 0.0996, 0.0, 0.0],
        ]
    ),
    flange=np.eye(4),
    q_min=np.full(6, -2 * math.pi),
    q_max=np.full(6, 2 * math.pi),
    qdot_max=np.full(6, math.pi),
    qddot_max=np.full(6, 2 * math.pi),
    q_home=np.array([0.0, -1.9, 1.9, -1.571, -1.571, 0.0]),
    radius=np.array([0.075, 0.06, 0.055, 0.045, 0.04, 0.04, 0.035]),
)
