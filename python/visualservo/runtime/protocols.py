"""The two small protocols a servo loop needs, implemented by simulators and real drivers alike.

A *sensor* gives what the camera saw and when; a *robot* gives its joint state and Jacobian and
takes velocity commands; a *clock* says what time it is and waits. A real driver waits on the
wall clock; a simulator implements the clock itself, so that waiting steps its physics. The
runtime (``visualservo.runtime.run``) sees only these methods, so the same loop drives a MuJoCo
arm, the library's kinematic robots and a real robot (docs/conventions.md: SI units, twists
``(v, omega)`` translation first, poses ``aTb`` as (4, 4) float64 arrays).

Ground truth is optional: a sensor or robot that knows the true pose of the target in the
camera frame has ``true_cTo() -> (4, 4)``, and the runtime then judges convergence on it; a
sensor that knows whether the whole target is in the image has ``true_in_view() -> bool``, and
the runtime ends a run 'left_field_of_view' when it is not (docs/runtime.md). A robot that can
draw itself has ``link_origins(q) -> (k, 3)``, its links' origins in the base frame from the
base to the end effector, and a Rerun recording then shows the arm in 3D.

Bad input is named: a sensor's ``grab`` or a robot's ``state`` that receives data it cannot use
(an image of an unknown encoding, joint states missing a joint, NaN, an old stamp) raises
``InputError`` with one of ``INPUT_STATUSES``; the runtime ends the run with that status and a
zero command, where any other exception is the status 'exception'.
"""

from __future__ import annotations

import dataclasses
from typing import Protocol, runtime_checkable

import numpy as np

__all__ = [
    "INPUT_STATUSES",
    "Clock",
    "InputError",
    "JointLimits",
    "Robot",
    "RobotState",
    "Sensor",
    "WallClock",
]

# The named bad inputs a sensor or robot may end a run with.
INPUT_STATUSES = (
    "bad_image",
    "bad_camera_info",
    "no_camera_info",
    "missing_joint",
    "bad_joint_state",
    "stale_joint_state",
    "no_joint_state",
)


class InputError(ValueError):
    """Bad input a sensor or robot received, with ``status`` (one of ``INPUT_STATUSES``) its name.

    Parameters
    ----------
    status : str
        One of ``INPUT_STATUSES``.
    message : str
        What was wrong (the message is ``"<status>: <message>"``).

    Raises
    ------
    ValueError
        If `status` is not one of ``INPUT_STATUSES``.
    """

    def __init__(self, status: str, message: str):
        if status not in INPUT_STATUSES:
            raise ValueError(f"status: unknown '{status}'; valid: {', '.join(INPUT_STATUSES)}")
        super().__init__(f"{status}: {message}")
        self.status = status

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.status!r}, {str(self)!r})"


@dataclasses.dataclass(frozen=True)
class RobotState:
    """The robot's state at one instant.

    Attributes
    ----------
    t : float
        Time of the state (s, on the robot's clock).
    q : numpy.ndarray, shape (n,)
        Joint positions (rad or m).
    qdot : numpy.ndarray, shape (n,)
        Joint velocities (rad/s or m/s).
    bTe : numpy.ndarray, shape (4, 4)
        Pose of the end effector (frame e) in the robot's base frame b.
    eJe : numpy.ndarray, shape (6, n)
        Jacobian of the end effector's twist (v, omega), expressed in frame e, with respect to
        qdot: twist_e = eJe @ qdot.
    """

    t: float
    q: np.ndarray
    qdot: np.ndarray
    bTe: np.ndarray
    eJe: np.ndarray


@dataclasses.dataclass(frozen=True)
class JointLimits:
    """Limits of a robot's joints, each a (n,) array (inf where a joint has none).

    Attributes
    ----------
    q_min, q_max : numpy.ndarray, shape (n,)
        Joint position range (rad or m).
    qdot_max : numpy.ndarray, shape (n,)
        Largest joint speed ``|qdot_i|`` (rad/s or m/s).
    qddot_max : numpy.ndarray, shape (n,)
        Largest joint acceleration ``|qddot_i|`` (rad/s^2 or m/s^2).
    """

    q_min: np.ndarray
    q_max: np.ndarray
    qdot_max: np.ndarray
    qddot_max: np.ndarray


@runtime_checkable
class Sensor(Protocol):
    """A camera, or anything that measures: ``grab() -> (frame, timestamp)``.

    ``frame`` is an image (numpy uint8, (H, W) or (H, W, 3)) for a detector to read, or a
    measurement the servo takes directly (pixels (n, 2), say); ``timestamp`` is the time (s, on
    the same clock as the robot's) at which it was taken, so the runtime can tell a stale frame.
    ``grab`` returns ``(None, t)`` when no new frame is available.
    """

    def grab(self) -> tuple[object, float]: ...


@runtime_checkable
class Robot(Protocol):
    """A robot driven by velocity: its state, its limits and two ways to command it.

    ``command_joint_velocities(qdot)`` (n,) and ``command_twist(twist_e)`` (6,) (end-effector
    twist in frame e) each hold until the next command; ``stop()`` commands zero. A robot that
    offers only one interface raises ``NotImplementedError`` for the other only if the runtime is
    asked to use it.
    """

    @property
    def limits(self) -> JointLimits: ...

    def state(self) -> RobotState: ...

    def command_joint_velocities(self, qdot: np.ndarray) -> None:
        """Hold joint velocities until the next command.

        Parameters
        ----------
        qdot : numpy.ndarray, shape (n,)
            Joint velocities, rad/s (revolute joints) or m/s (prismatic joints).
        """

    def command_twist(self, twist_e: np.ndarray) -> None:
        """Hold an end-effector twist until the next command.

        Parameters
        ----------
        twist_e : numpy.ndarray, shape (6,)
            End-effector twist (v, omega) in frame e, m/s and rad/s.
        """

    def stop(self) -> None: ...


@runtime_checkable
class Clock(Protocol):
    """Time and waiting: ``now()`` (s) and ``wait_until(t)``.

    A simulator is its own clock: ``wait_until(t)`` advances its physics (with the last command
    held) until its time reaches t, so a simulated run takes as long as its computation.
    """

    def now(self) -> float: ...

    def wait_until(self, t: float) -> None:
        """Return once the clock's time reaches `t`.

        Parameters
        ----------
        t : float
            Time to wait for, seconds, on the clock's own time base (that of ``now()``).
        """


class WallClock:
    """The real time of a real robot: ``time.monotonic`` and ``time.sleep``."""

    def __repr__(self) -> str:
        return "WallClock()"

    def now(self) -> float:
        import time

        return time.monotonic()

    def wait_until(self, t: float) -> None:
        """Sleep until ``time.monotonic()`` reaches `t`; return at once if it has.

        Parameters
        ----------
        t : float
            Time to wait for, seconds, on the ``time.monotonic`` time base.
        """
        import time

        delay = t - time.monotonic()
        if delay > 0:
            time.sleep(delay)
