"""The command limits of the runtime: one common scale factor per command, so its direction is
kept (clipping each joint on its own would turn the arm off the path the servo asked for)."""

from __future__ import annotations

import math

import numpy as np

__all__ = ["limit_joint_velocities", "limit_twist"]


def _common_scale(values: np.ndarray, bounds: np.ndarray) -> float:
    """Largest s in [0, 1] with s |values_i| <= bounds_i for every i (bounds > 0, may be inf)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        worst = float(np.max(np.abs(values) / bounds, initial=0.0))  # inf bounds give 0
    return 1.0 / worst if worst > 1.0 else 1.0


def limit_joint_velocities(
    qdot: np.ndarray, qdot_previous: np.ndarray, qdot_max: np.ndarray, qddot_max: np.ndarray, dt
) -> tuple[np.ndarray, float]:
    """Scale a joint-velocity command into the velocity and acceleration limits.

    First the whole command is scaled so that every ``|qdot_i| <= qdot_max_i`` (its direction
    kept); then the whole change from the previous command is scaled so that every
    ``|qdot_i - qdot_previous_i| <= qddot_max_i dt``: the command moves along the straight line
    from the previous command towards the requested one. Both limits then hold, since the
    previous command was within the velocity limits and the box they form is convex.

    Parameters
    ----------
    qdot : numpy.ndarray, shape (n,)
        Requested joint velocities (rad/s or m/s).
    qdot_previous : numpy.ndarray, shape (n,)
        The previous command (within the limits).
    qdot_max, qddot_max : numpy.ndarray, shape (n,)
        Joint speed (rad/s or m/s) and acceleration (rad/s^2 or m/s^2) limits, > 0, may be inf.
    dt : float
        Time between the two commands (s, > 0).

    Returns
    -------
    command : numpy.ndarray, shape (n,)
        The joint velocities to send.
    scale : float
        The smallest of the two factors in [0, 1] (1: the command is unchanged).
    """
    qdot = np.asarray(qdot, dtype=np.float64)
    s_velocity = _common_scale(qdot, qdot_max)
    wanted = qdot * s_velocity if s_velocity < 1.0 else qdot
    change = wanted - qdot_previous
    s_acceleration = _common_scale(change, np.asarray(qddot_max) * dt)
    if s_acceleration < 1.0:
        command = qdot_previous + s_acceleration * change
    else:
        command = wanted
    return command, min(s_velocity, s_acceleration)


def limit_twist(
    twist: np.ndarray, max_linear_speed: float, max_angular_speed: float
) -> tuple[np.ndarray, float]:
    """Scale a twist (v, omega) so that ``|v| <= max_linear_speed`` (m/s) and
    ``|omega| <= max_angular_speed`` (rad/s), by one factor (its screw axis kept).

    Returns
    -------
    twist : numpy.ndarray, shape (6,)
    scale : float
        The factor applied, in [0, 1].
    """
    twist = np.asarray(twist, dtype=np.float64)
    s = 1.0
    linear = float(np.linalg.norm(twist[:3]))
    angular = float(np.linalg.norm(twist[3:]))
    if linear > max_linear_speed:
        s = min(s, max_linear_speed / linear)
    if angular > max_angular_speed:
        s = min(s, max_angular_speed / angular)
    if s < 1.0 and math.isfinite(s):
        return twist * s, s
    return twist, 1.0
