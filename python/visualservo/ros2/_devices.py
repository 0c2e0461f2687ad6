"""A ROS 2 camera (a runtime Sensor), a ROS 2 robot (a runtime Robot) and ROS 2's clock.

``Ros2Camera`` takes ``sensor_msgs/Image`` (and ``CameraInfo``) from a camera driver;
``Ros2Robot`` takes ``sensor_msgs/JointState`` from the robot (``joint_state_broadcaster``),
mapped by joint *name* (any order, extra joints ignored), computes ``bTe`` and ``eJe`` from the
robot's URDF (``UrdfChain``) and sends ``std_msgs/Float64MultiArray`` joint velocities in the
controller's joint order (ros2_control's ``JointGroupVelocityController``) or a
``geometry_msgs/TwistStamped`` of the end effector (MoveIt Servo).

Time is ROS's: header stamps in seconds of the system clock (``time.time()``), which
``Ros2Clock`` gives to the runtime, so that the runtime's staleness bound compares stamps and
now on one clock (or a simulated robot's own time, if it publishes that and ``Ros2Clock`` is
given the same function).

Bad input raises :class:`Ros2InputError` (a ValueError) whose ``status`` names it:
``bad_image``, ``bad_camera_info``, ``missing_joint``, ``bad_joint_state``,
``stale_joint_state``, ``no_joint_state``: a ``visualservo.runtime.InputError``, so that
``visualservo.runtime.run`` ends the run with that status (and the message), and the runtime
sends ``stop()``: a zero command.
"""

import math
import time

import numpy as np

from ..runtime.protocols import InputError

__all__ = ["Ros2Camera", "Ros2Clock", "Ros2InputError", "Ros2Robot"]


class Ros2InputError(InputError):
    """Bad ROS 2 input, with ``status`` its name (module notes): a runtime ``InputError``."""


class Ros2Clock:
    """The runtime's Clock on ROS's time: ``now()`` is ``time.time()`` (s), ``wait_until`` sleeps.

    With a ``trigger`` (a camera's ``wait_for_image``) the wait ends on the first image that is
    there within ``window`` of the deadline, before or after it (at ``t + window`` if none
    comes): a loop at the camera's rate then starts each cycle on an image's arrival instead of
    on a phase of its own, and uses images a transport's delay old rather than up to a period
    older. The rate holds: a cycle starts at most ``window`` from its time, either way.

    Parameters
    ----------
    time_source : callable, default time.time
        Seconds of the clock the stamps are on.
    trigger : callable, optional
        ``trigger(timeout) -> bool``: blocks until an image is ready or ``timeout`` (s) passes,
        True if one is (``Ros2Camera.wait_for_image``).
    window : float, default 0
        How far from a deadline (s, half the loop's period for a camera at the loop's rate) an
        image may start the cycle; 0 (or no trigger): the plain sleep until the deadline.

    Raises
    ------
    ValueError
        If ``window`` is negative or not finite.
    TypeError
        If ``trigger`` is not callable.
    """

    def __init__(self, time_source=time.time, *, trigger=None, window: float = 0.0):
        if trigger is not None and not callable(trigger):
            raise TypeError(f"trigger: expected a callable, got {type(trigger).__name__}")
        window = float(window)
        if not math.isfinite(window) or window < 0:
            raise ValueError(f"window: expected a finite time >= 0 (s), got {window}")
        self._time = time_source
        self._trigger = trigger
        self.window = window

    def __repr__(self) -> str:
        name = getattr(self._time, "__name__", self._time)
        if self._trigger is None:
            return f"Ros2Clock({name!r})"
        return f"Ros2Clock({name!r}, window={self.window:g} s on a trigger)"

    def now(self) -> float:
        """Seconds on the stamps' clock."""
        return float(self._time())

    def wait_until(self, t: float) -> None:
        """Sleep until ``now() >= t``; with a trigger, until an image is ready between
        ``t - window`` and ``t + window`` (or ``t + window`` passes)."""
        t = float(t)
        locked = self._trigger is not None and self.window > 0
        earliest, latest = (t - self.window, t + self.window) if locked else (t, t)
        while True:
            now = self.now()
            if now >= latest:
                return
            if now < earliest:
                time.sleep(earliest - now)
            elif self._trigger(latest - now):
                return


class Ros2Camera:
    """A ROS 2 camera as a runtime Sensor: ``grab() -> (image, stamp)``.

    Parameters
    ----------
    participant : visualservo.ros2.Participant
    image_topic : str, default "/camera/image_raw"
        ``sensor_msgs/Image`` (QoS ``sensor_data``, as camera drivers publish).
    camera_info_topic : str or None, default "/camera/camera_info"
        ``sensor_msgs/CameraInfo``: ``camera`` is its model once one arrived.
    rgb : bool, default True
        Colour images in RGB order (see ``image_from_msg``); False keeps BGR for a bgr8 stream.
    clock : Ros2Clock, optional
        Gives ``grab``'s time when no image is new.
    record : visualservo.ros2.BagWriter, optional
        Writes every image and camera_info taken (at its stamp, on the same topics).
    """

    def __init__(
        self,
        participant,
        image_topic: str = "/camera/image_raw",
        camera_info_topic: str | None = "/camera/camera_info",
        *,
        rgb: bool = True,
        clock=None,
        record=None,
    ):
        from ._messages import CameraInfo, Image

        self.image_topic = image_topic
        self.camera_info_topic = camera_info_topic
        self._record = record
        self._images = participant.subscription(image_topic, Image, "sensor_data")
        self._infos = (
            None
            if camera_info_topic is None
            else participant.subscription(camera_info_topic, CameraInfo, "sensor_data")
        )
        self._rgb = rgb
        self._clock = clock or Ros2Clock()
        self.camera = None
        self.frame_id = ""

    def __repr__(self) -> str:
        return f"Ros2Camera({self.image_topic!r}, camera={self.camera!r})"

    def _update_camera(self) -> None:
        from ._camera_info import camera_from_camera_info

        if self._infos is None:
            return
        info = self._infos.latest()
        if info is not None:
            if self._record is not None:
                self._record.write(self.camera_info_topic, info, info.header.stamp.to_sec())
            try:
                self.camera = camera_from_camera_info(info)
            except ValueError as error:
                raise Ros2InputError("bad_camera_info", str(error)) from None

    def wait_for_image(self, timeout: float) -> bool:
        """Block until an image is available or ``timeout`` (s) passes; True if one is."""
        return self._images.wait(timeout)

    def grab(self):
        """The newest image since the last grab and its stamp (s), or ``(None, now)``.

        Raises
        ------
        Ros2InputError
            ``bad_image`` (unknown encoding, step or data length that do not match the size)
            or ``bad_camera_info``.
        """
        from ._images import image_from_msg

        self._update_camera()
        msg = self._images.latest()
        if msg is None:
            return None, self._clock.now()
        if self._record is not None:
            self._record.write(self.image_topic, msg, msg.header.stamp.to_sec())
        try:
            image = image_from_msg(msg, rgb=self._rgb)
        except ValueError as error:
            raise Ros2InputError("bad_image", str(error)) from None
        self.frame_id = msg.header.frame_id
        return image, msg.header.stamp.to_sec()


class Ros2Robot:
    """A ROS 2 robot as a runtime Robot: joint states in, velocity commands out.

    Parameters
    ----------
    participant : visualservo.ros2.Participant
    chain : visualservo.ros2.UrdfChain
        The robot's kinematics, base to end effector (frame e: the chain's tip, or ``ee_link``).
    joint_states_topic : str, default "/joint_states"
    command_topic : str, default "/forward_velocity_controller/commands"
        ``Float64MultiArray`` of joint velocities (rad/s) in ``controller_joints``' order.
    twist_topic : str, default "/servo_node/delta_twist_cmds"
        ``TwistStamped`` of the end effector in frame ``ee_link`` (MoveIt Servo's input).
    controller_joints : list of str, optional
        The controller's joint order (its ``joints`` parameter); default the chain's order.
    ee_link : str, optional
        The end-effector link (default the chain's tip).
    max_state_age : float, default 0.1
        A joint state older than this (s) when read is ``stale_joint_state``.
    limits : visualservo.runtime.JointLimits, optional
        Default: the URDF's ranges and speeds, accelerations unbounded.
    clock : Ros2Clock, optional
    record : visualservo.ros2.BagWriter, optional
        Writes every joint state accepted and every command sent (commands at ``clock.now()``).
    """

    def __init__(
        self,
        participant,
        chain,
        *,
        joint_states_topic: str = "/joint_states",
        command_topic: str = "/forward_velocity_controller/commands",
        twist_topic: str = "/servo_node/delta_twist_cmds",
        controller_joints=None,
        ee_link: str | None = None,
        max_state_age: float = 0.1,
        limits=None,
        clock=None,
        record=None,
    ):
        from ._messages import Float64MultiArray, JointState, TwistStamped

        self.joint_states_topic = joint_states_topic
        self.command_topic = command_topic
        self.twist_topic = twist_topic
        self._record = record
        self.chain = chain
        self.ee_link = ee_link or chain.tip_link
        if self.ee_link not in chain.links:
            raise ValueError(f"ee_link: {self.ee_link!r} is not on the chain {chain.links}")
        self.controller_joints = list(
            chain.joint_names if controller_joints is None else controller_joints
        )
        if sorted(self.controller_joints) != sorted(chain.joint_names):
            raise ValueError(
                f"controller_joints: {self.controller_joints} are not the chain's joints "
                f"{chain.joint_names}"
            )
        self._to_controller = [chain.joint_names.index(j) for j in self.controller_joints]
        if not (max_state_age > 0 and math.isfinite(max_state_age)):
            raise ValueError(f"max_state_age: must be > 0 s, got {max_state_age}")
        self.max_state_age = float(max_state_age)
        self._limits = chain.limits() if limits is None else limits
        self._clock = clock or Ros2Clock()
        self._states = participant.subscription(joint_states_topic, JointState, "default")
        self._commands = participant.publisher(command_topic, Float64MultiArray, "default")
        self._twists = participant.publisher(twist_topic, TwistStamped, "default")
        self._last = None
        self._last_stamp = -math.inf
        self._kind = "joint"

    def __repr__(self) -> str:
        return f"Ros2Robot({self.chain.robot_name!r}, joints={self.chain.joint_names})"

    @property
    def joint_names(self) -> list:
        """The joints of ``state().q``, in the chain's order (what a recording names them)."""
        return list(self.chain.joint_names)

    @property
    def limits(self):
        """The robot's ``JointLimits`` (the chain's order)."""
        return self._limits

    def wait_for_state(self, timeout: float) -> bool:
        """Block until a joint state is available or ``timeout`` (s) passes; True if one is."""
        deadline = time.monotonic() + timeout
        while self._last is None and time.monotonic() < deadline:
            if self._states.wait(max(deadline - time.monotonic(), 0.0)):
                self._read()
        return self._last is not None

    def _read(self) -> None:
        for msg in self._states.take():
            self._accept(msg)

    def _accept(self, msg) -> None:
        names = list(msg.name)
        index = {}
        for joint in self.chain.joint_names:
            if joint not in names:
                raise Ros2InputError("missing_joint", f"joint_states lacks joint {joint!r}")
            index[joint] = names.index(joint)
        if len(msg.position) != len(names):
            raise Ros2InputError(
                "bad_joint_state", "joint_states: position and name lengths differ"
            )
        q = np.array([msg.position[index[j]] for j in self.chain.joint_names], dtype=np.float64)
        if len(msg.velocity) == len(names):
            qdot = np.array(
                [msg.velocity[index[j]] for j in self.chain.joint_names], dtype=np.float64
            )
        else:
            qdot = np.zeros(self.chain.n)
        if not (np.all(np.isfinite(q)) and np.all(np.isfinite(qdot))):
            raise Ros2InputError(
                "bad_joint_state", "joint_states: a NaN or inf position or velocity"
            )
        stamp = msg.header.stamp.to_sec()
        if stamp < self._last_stamp:
            raise Ros2InputError(
                "stale_joint_state", f"joint_states stamped {stamp:.6f} s, before the last one"
            )
        self._last_stamp = stamp
        self._last = (stamp, q, qdot)
        if self._record is not None:
            self._record.write(self.joint_states_topic, msg, stamp)

    def state(self):
        """The newest joint state, with ``bTe`` and ``eJe`` of the URDF.

        Raises
        ------
        Ros2InputError
            ``no_joint_state``, ``missing_joint``, ``bad_joint_state`` (NaN, inf, lengths) or
            ``stale_joint_state`` (stamped before the previous one, or older than
            ``max_state_age`` now).
        """
        from ..runtime.protocols import RobotState

        self._read()
        if self._last is None:
            raise Ros2InputError("no_joint_state", "no joint_states received yet")
        stamp, q, qdot = self._last
        age = self._clock.now() - stamp
        if age > self.max_state_age:
            raise Ros2InputError("stale_joint_state", f"the newest joint_states is {age:.3f} s old")
        bTe = self.chain.forward_kinematics(q, self.ee_link)
        eJe = self.chain.jacobian(q, self.ee_link)
        return RobotState(t=stamp, q=q.copy(), qdot=qdot.copy(), bTe=bTe, eJe=eJe)

    def link_origins(self, q) -> np.ndarray:
        """The arm drawn as a polyline: the URDF chain's link origins, base to end effector.

        Parameters
        ----------
        q : array_like, shape (n,)
            Joint positions (rad or m), in the chain's order.

        Returns
        -------
        numpy.ndarray, shape (k, 3)
            The origins (m) in the base frame of ``chain.links`` up to ``ee_link``, from the
            URDF's forward kinematics; the last row is ``bTe(q)``'s translation.
        """
        links = self.chain.links[: self.chain.links.index(self.ee_link) + 1]
        return np.array([self.chain.forward_kinematics(q, link)[:3, 3] for link in links])

    def command_joint_velocities(self, qdot) -> None:
        """Publish joint velocities (n,) (rad/s, the chain's order) in the controller's order."""
        from ._messages import Float64MultiArray, MultiArrayDimension, MultiArrayLayout

        qdot = np.asarray(qdot, dtype=np.float64)
        if qdot.shape != (self.chain.n,) or not np.all(np.isfinite(qdot)):
            raise ValueError(f"qdot: expected ({self.chain.n},) finite values, got {qdot.shape}")
        layout = MultiArrayLayout(
            dim=[MultiArrayDimension("joints", self.chain.n, self.chain.n)], data_offset=0
        )
        command = Float64MultiArray(
            layout=layout, data=[float(qdot[i]) for i in self._to_controller]
        )
        self._commands.write(command)
        if self._record is not None:
            self._record.write(self.command_topic, command, self._clock.now())
        self._kind = "joint"

    def command_twist(self, twist_e) -> None:
        """Publish the end effector's twist (v, omega) (6,) in frame ``ee_link`` (m/s, rad/s)."""
        from ._messages import Header, Time, Twist, TwistStamped, Vector3

        v = np.asarray(twist_e, dtype=np.float64)
        if v.shape != (6,) or not np.all(np.isfinite(v)):
            raise ValueError(f"twist_e: expected (6,) finite values, got {v.shape}")
        header = Header(stamp=Time.from_sec(self._clock.now()), frame_id=self.ee_link)
        twist = Twist(linear=Vector3(*map(float, v[:3])), angular=Vector3(*map(float, v[3:])))
        command = TwistStamped(header=header, twist=twist)
        self._twists.write(command)
        if self._record is not None:
            self._record.write(self.twist_topic, command, header.stamp.to_sec())
        self._kind = "twist"

    def stop(self) -> None:
        """A zero command on the interface used last (joint velocities by default)."""
        if self._kind == "twist":
            self.command_twist(np.zeros(6))
        else:
            self.command_joint_velocities(np.zeros(self.chain.n))
