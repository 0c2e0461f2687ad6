"""The library's kinematic robots and a projected target as a Robot, a Sensor and a Clock.

``KinematicRobot`` wraps ``FreeFlyingCamera``, ``CartesianGantry`` or ``Pa10Arm``: it holds the
last command and is its own simulated clock, so that waiting steps the robot (``Robot.step``,
the exact SE(3) exponential of ``simulate``). ``ProjectionSensor`` projects a target model
through a ``Camera`` from the pose the robot puts the camera at (eye-in-hand) or the target at
(eye-to-hand), on the same clock, and knows the true pose (``true_cTo``). Together they run the
runtime without MuJoCo, step for step like ``simulate``.
"""

from __future__ import annotations

import numpy as np

from .. import _checks
from .. import _core as core
from .protocols import JointLimits, RobotState

__all__ = ["KinematicRobot", "ProjectionSensor"]


def _pose(value, name: str) -> np.ndarray:
    return np.array(_checks.pose(value, name), dtype=np.float64)


class KinematicRobot:
    """A kinematic robot of the library as a runtime Robot and Clock (simulated time).

    Parameters
    ----------
    robot : FreeFlyingCamera, CartesianGantry or Pa10Arm
        The robot; the adapter drives this object itself (its ``q`` moves).
    dt : float, default 0.04
        Integration step (s, > 0): ``wait_until(t)`` holds the last command over whole steps
        of dt until the time reaches t (within half a step), so a runtime at rate 1 / dt steps
        once per cycle, as ``simulate`` does.
    qddot_max : float or array_like (n,), default inf
        The acceleration limits the adapter reports (rad/s^2 or m/s^2): the runtime applies
        them; the kinematic robot itself follows any command instantly.
    t0 : float, default 0
        Time of the clock at the start (s).

    Notes
    -----
    A joint command is held as given (``Robot.step`` scales it uniformly to the velocity
    limits and clamps each joint at its position limits); a twist command is turned into joint
    velocities at every step by ``Robot.joint_velocities`` (damped least squares), as
    ``simulate`` does for Cartesian control. ``limit_reached`` says whether the last step
    clamped a joint.
    """

    def __init__(self, robot, *, dt: float = 0.04, qddot_max=np.inf, t0: float = 0.0):
        if not isinstance(robot, core.Robot):
            raise TypeError(f"robot: expected a visualservo Robot (Pa10Arm, ...), got {robot!r}")
        self._robot = robot
        self.dt = _checks.real_number(dt, "dt", minimum=0.0, strict=True)
        self._t0 = _checks.real_number(t0, "t0")
        n = robot.dof
        accel = np.broadcast_to(np.asarray(qddot_max, dtype=np.float64), (n,)).copy()
        if np.any(np.isnan(accel)) or np.any(accel <= 0):
            raise ValueError("qddot_max: each limit must be > 0 (inf: none)")
        self._qddot_max = accel
        self._steps = 0
        self._mode = "joint"
        self._command = np.zeros(n)
        self._qdot = np.zeros(n)
        self.limit_reached = False

    def __repr__(self) -> str:
        return f"KinematicRobot({self._robot.name}, dt={self.dt:g}, t={self.now():g})"

    @property
    def robot(self):
        """The wrapped robot."""
        return self._robot

    @property
    def limits(self) -> JointLimits:
        """The robot's joint range and speed limits and the adapter's acceleration limits."""
        r = self._robot
        return JointLimits(
            q_min=np.array(r.lower_limits, dtype=np.float64),
            q_max=np.array(r.upper_limits, dtype=np.float64),
            qdot_max=np.array(r.velocity_limits, dtype=np.float64),
            qddot_max=self._qddot_max.copy(),
        )

    def state(self) -> RobotState:
        """q, the joint velocities of the last step, bTe and eJe (6, 6) now."""
        r = self._robot
        return RobotState(
            t=self.now(),
            q=np.array(r.q, dtype=np.float64),
            qdot=self._qdot.copy(),
            bTe=np.array(r.bTe, dtype=np.float64),
            eJe=np.array(r.jacobian(), dtype=np.float64),
        )

    def _checked(self, value, name: str, n: int) -> np.ndarray:
        v = _checks.real_array(value, name, (n,))
        return np.array(v, dtype=np.float64)

    def command_joint_velocities(self, qdot) -> None:
        """Hold the joint velocities `qdot` (n,) (rad/s or m/s) until the next command.

        Parameters
        ----------
        qdot : array_like, shape (n,)
            Joint velocities, rad/s (revolute joints) or m/s (prismatic joints); n = ``dof``.
        """
        self._command = self._checked(qdot, "qdot", self._robot.dof)
        self._mode = "joint"

    def command_twist(self, twist_e) -> None:
        """Hold the end-effector twist `twist_e` (6,) (v, omega) in frame e, m/s and rad/s.

        Parameters
        ----------
        twist_e : array_like, shape (6,)
            End-effector twist (v, omega) in frame e, m/s and rad/s.
        """
        self._command = self._checked(twist_e, "twist_e", 6)
        self._mode = "twist"

    def stop(self) -> None:
        """Command zero (the kinematic robot stops at once)."""
        self._command = np.zeros(self._robot.dof)
        self._mode = "joint"
        self._qdot = np.zeros(self._robot.dof)

    def now(self) -> float:
        """Simulated time (s): t0 + steps * dt."""
        return self._t0 + self._steps * self.dt

    def wait_until(self, t: float) -> None:
        """Step the robot, the last command held, until the time reaches `t` (s).

        Parameters
        ----------
        t : float
            Simulated time to reach, seconds (the steps end within dt / 2 of it).
        """
        while self.now() + 0.5 * self.dt <= t:
            self._step()

    def _step(self) -> None:
        r = self._robot
        if self._mode == "twist":
            qdot = np.array(r.joint_velocities(self._command).qdot, dtype=np.float64)
        else:
            qdot = self._command
        if np.any(qdot):
            stepped = r.step(qdot, self.dt)
            self.limit_reached = bool(stepped.limit_reached)
            self._qdot = qdot * float(stepped.velocity_scale)
        else:
            self.limit_reached = False
            self._qdot = np.zeros(r.dof)
        self._steps += 1


class ProjectionSensor:
    """A camera that sees a target model: the projected pixels (or a rendered image) of it.

    Parameters
    ----------
    camera : Camera
        The true camera (its distortion applied to the pixels).
    target : array_like, shape (n, 3)
        Target points in the object frame o (m).
    robot : KinematicRobot
        The robot carrying the camera (eye-in-hand) or the target (eye-to-hand); its clock
        stamps the frames.
    cTo : array_like (4, 4)
        The target's pose in the camera frame at the start: places the target in the world
        (eye-in-hand) or the camera (eye-to-hand), as ``simulate`` does.
    eTc : array_like (4, 4), default identity
        Eye-in-hand: the camera on the end effector.
    configuration : {'eye_in_hand', 'eye_to_hand'}, default 'eye_in_hand'
    eTo : array_like (4, 4), default identity
        Eye-to-hand: the target on the end effector.
    measurement : {'pixels', 'pixels_and_depths', 'cTo', 'image'}, default 'pixels'
        What ``grab`` returns: the (n, 2) pixels, the tuple (pixels, depths (n,) m), the true
        pose (4, 4), or an image rendered by ``imaging.Renderer`` of `image_target`.
    image_target : imaging.DotTarget or imaging.MarkerTarget, optional
        What the image shows (measurement 'image').
    drop_after : int, optional
        Stop delivering frames after this many (grab then returns (None, t)): a camera that
        stops, for tests of the watchdog.

    Notes
    -----
    A point at or behind the camera cannot be projected: ``grab`` then returns ``(None, t)``,
    and ``true_in_view()`` is False, which the runtime reports as 'left_field_of_view'.
    """

    _MEASUREMENTS = ("pixels", "pixels_and_depths", "cTo", "image")

    def __init__(
        self,
        camera,
        target,
        robot: KinematicRobot,
        cTo,
        *,
        eTc=None,
        configuration: str = "eye_in_hand",
        eTo=None,
        measurement: str = "pixels",
        image_target=None,
        drop_after: int | None = None,
    ):
        if not isinstance(camera, core.Camera):
            raise TypeError(f"camera: expected a Camera, got {camera!r}")
        if not isinstance(robot, KinematicRobot):
            raise TypeError(f"robot: expected a KinematicRobot, got {robot!r}")
        if configuration not in ("eye_in_hand", "eye_to_hand"):
            raise ValueError(
                f"configuration: unknown '{configuration}'; valid: 'eye_in_hand', 'eye_to_hand'"
            )
        if measurement not in self._MEASUREMENTS:
            raise ValueError(
                f"measurement: unknown '{measurement}'; valid: "
                + ", ".join(repr(m) for m in self._MEASUREMENTS)
            )
        points = _checks.real_array(target, "target", (None, 3))
        if points.shape[0] < 1:
            raise ValueError("target: needs at least one point")
        if measurement == "image" and image_target is None:
            raise ValueError("image_target: measurement 'image' needs a DotTarget or MarkerTarget")
        self.camera = camera
        self.points = np.array(points, dtype=np.float64)
        self.robot = robot
        self.configuration = configuration
        self.measurement = measurement
        self.image_target = image_target
        self.drop_after = drop_after
        self.eTc = np.eye(4) if eTc is None else _pose(eTc, "eTc")
        self.eTo = np.eye(4) if eTo is None else _pose(eTo, "eTo")
        cTo = _pose(cTo, "cTo")
        bTe = robot.robot.bTe
        if configuration == "eye_in_hand":
            self.wTo = bTe @ self.eTc @ cTo
            self.wTc = None
        else:
            self.wTo = None
            self.wTc = bTe @ self.eTo @ core.inverse(cTo)
        self._renderer = None
        self._frames = 0
        if self._project(self.true_cTo()) is None:
            raise ValueError("cTo: the target is not in front of the camera at the start")

    def __repr__(self) -> str:
        return (
            f"ProjectionSensor({self.points.shape[0]} points, {self.configuration}, "
            f"measurement='{self.measurement}')"
        )

    def true_cTo(self) -> np.ndarray:
        """The true pose (4, 4) of the target in the camera frame, now."""
        bTe = self.robot.robot.bTe
        if self.configuration == "eye_in_hand":
            return core.inverse(bTe @ self.eTc) @ self.wTo
        return core.inverse(self.wTc) @ bTe @ self.eTo

    def _project(self, cTo):
        points_c = core.transform_points(cTo, self.points)
        if np.any(points_c[:, 2] <= 0):
            return None
        return points_c, self.camera.project(points_c)

    def true_in_view(self) -> bool:
        """True if every target point is in front of the camera and inside the image."""
        projected = self._project(self.true_cTo())
        return projected is not None and bool(self.camera.all_in_view(projected[1]))

    def grab(self):
        """(measurement or image, time stamp s) now; (None, t) behind the camera or dropped."""
        t = self.robot.now()
        if self.drop_after is not None and self._frames >= self.drop_after:
            return None, t
        cTo = self.true_cTo()
        projected = self._project(cTo)
        if projected is None:
            return None, t
        self._frames += 1
        points_c, pixels = projected
        if self.measurement == "pixels":
            return pixels, t
        if self.measurement == "pixels_and_depths":
            return (pixels, points_c[:, 2].copy()), t
        if self.measurement == "cTo":
            return cTo, t
        if self._renderer is None:
            from ..imaging.render import Renderer

            self._renderer = Renderer(self.camera)
        return self._renderer.render(cTo, self.image_target, seed=self._frames), t
