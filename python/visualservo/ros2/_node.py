"""The two nodes: ``sim-robot`` (a MuJoCo arm acting as a ROS 2 robot) and ``servo``.

``run_sim_robot`` publishes, every period of wall time, the arm's rendered image (``bgr8``),
its camera_info, its joint_states and, latched, its ``/robot_description`` (the URDF of
``arm_urdf`` with the camera as the tip); the true pose of the target in the camera frame goes
out on ``/tf`` (``camera_optical_frame`` -> ``target``) for whoever judges a run. It executes
the latest ``Float64MultiArray`` joint velocity command, and a command older than
``command_timeout`` counts as zero: a servo node that dies leaves the arm still.

``run_servo`` waits for the URDF and the camera_info, then runs ``visualservo.runtime.run``
with a ``Servo`` on a ``Ros2Camera`` and a ``Ros2Robot``, publishes the status on
``/diagnostics``, and stops the robot (a zero command) when the run ends, whatever the reason,
SIGTERM included.
"""

import math
import signal
import time

import numpy as np

__all__ = ["SIM_TARGET_POINTS", "run_servo", "run_sim_robot"]

#: The simulated target's dots (m, target frame): an irregular quadrilateral, told apart by
#: pose estimation without a hint.
SIM_TARGET_POINTS = np.array(
    [[-0.05, -0.04, 0.0], [0.045, -0.035, 0.0], [0.04, 0.05, 0.0], [-0.035, 0.03, 0.0]]
)
_SIM_CAMERA = dict(fx=300.0, fy=290.0, cx=163.0, cy=118.0, width=320, height=240)


def _terminate_as_interrupt():
    def handler(signum, frame):
        raise KeyboardInterrupt

    signal.signal(signal.SIGTERM, handler)


def _tf_message(cTo: np.ndarray, stamp: float):
    from ..sim.mujoco._mjcf import quaternion
    from ._messages import Header, Quaternion, TFMessage, Time, Transform, TransformStamped, Vector3

    w, x, y, z = (float(v) for v in quaternion(cTo[:3, :3]))
    transform = Transform(
        translation=Vector3(*(float(v) for v in cTo[:3, 3])), rotation=Quaternion(x, y, z, w)
    )
    header = Header(stamp=Time.from_sec(stamp), frame_id="camera_optical_frame")
    return TFMessage(transforms=[TransformStamped(header, "target", transform)])


def pose_from_tf(message) -> np.ndarray:
    """``aTb`` (4, 4) of the first transform of a ``TFMessage`` (frame_id a, child b)."""
    tr = message.transforms[0].transform
    q = tr.rotation
    x, y, z, w = q.x, q.y, q.z, q.w
    T = np.eye(4)
    T[:3, :3] = [
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ]
    T[:3, 3] = [tr.translation.x, tr.translation.y, tr.translation.z]
    return T


def run_sim_robot(
    arm: str = "panda",
    *,
    rate: float = 25.0,
    max_time: float = math.inf,
    command_timeout: float = 0.25,
    domain_id: int = 0,
    loopback_only: bool = False,
    prefix: str = "",
) -> int:
    """Run the simulated arm as a ROS 2 robot until ``max_time`` (s of wall time) or SIGTERM.

    Parameters
    ----------
    arm : {"panda", "ur5e"}
    rate : float, default 25
        Publishing rate (Hz). The physics follows the wall clock: it steps up to each frame's
        time, and up to each command's arrival before it executes that command.
    max_time : float, default inf
    command_timeout : float, default 0.25
        A command older than this (s) is taken as zero.
    domain_id : int, default 0
    loopback_only : bool, default False
        ``use_loopback_only`` first.
    prefix : str, default ""
        Prepended to every topic but ``/tf``, ``/robot_description`` (e.g. ``/sim``).

    Returns
    -------
    int
        0.

    Notes
    -----
    It executes joint velocities (``/forward_velocity_controller/commands``) and twists of the
    flange in the flange's frame (``/servo_node/delta_twist_cmds``, through the Jacobian at
    each step), the newest of either.
    """
    from cyclonedds.core import WaitSet
    from cyclonedds.util import duration

    import visualservo as vs
    from visualservo.imaging import DotTarget
    from visualservo.sim import mujoco as vsm

    from ._camera_info import camera_info_from_camera
    from ._images import msg_from_image
    from ._memory import reuse_freed_memory
    from ._messages import (
        Float64MultiArray,
        Header,
        Image,
        JointState,
        String,
        TFMessage,
        Time,
        TwistStamped,
    )
    from ._transport import Participant
    from ._urdf import arm_urdf

    if arm not in ("panda", "ur5e"):
        raise ValueError(f"arm: expected 'panda' or 'ur5e', got {arm!r}")
    _terminate_as_interrupt()
    reuse_freed_memory()  # each image's copies in reused memory, not freshly faulted in
    camera = vs.Camera(
        _SIM_CAMERA["fx"], _SIM_CAMERA["fy"], _SIM_CAMERA["cx"], _SIM_CAMERA["cy"],
        width=_SIM_CAMERA["width"], height=_SIM_CAMERA["height"],
    )  # fmt: skip
    target = DotTarget(SIM_TARGET_POINTS, radius=0.008)
    scene = (vsm.PandaScene if arm == "panda" else vsm.UR5eScene)(camera, target)
    description = vsm.PANDA if arm == "panda" else vsm.UR5E
    eTc = vs.inverse(scene.wTe()) @ scene.wTc()
    node = Participant(domain_id, loopback_only=loopback_only)
    urdf = node.publisher("/robot_description", String, "latched")
    urdf.write(String(arm_urdf(description, eTc)))
    images = node.publisher(f"{prefix}/camera/image_raw", Image, "sensor_data")
    infos = node.publisher(
        f"{prefix}/camera/camera_info", type(camera_info_from_camera(camera)), "sensor_data"
    )
    joints = node.publisher(f"{prefix}/joint_states", JointState, "default")
    tf = node.publisher("/tf", TFMessage, "default")
    commands = node.subscription(
        f"{prefix}/forward_velocity_controller/commands", Float64MultiArray
    )
    twists = node.subscription(f"{prefix}/servo_node/delta_twist_cmds", TwistStamped)
    names = [f"joint{i + 1}" for i in range(description.n)]
    period = 1.0 / rate
    held = {"qdot": np.zeros(description.n), "twist_e": None, "at": -math.inf}
    # one wait for either command, so that each is executed from its arrival on, as a real
    # robot's controller does, not from the next frame's period
    inbox = WaitSet(node._dp)
    inbox.attach(commands._condition)
    inbox.attach(twists._condition)

    def take_commands() -> None:
        for msg in commands.take():
            data = np.asarray(msg.data, dtype=np.float64)
            if data.shape == (description.n,) and np.all(np.isfinite(data)):
                held.update(qdot=data, twist_e=None, at=time.monotonic())
        for msg in twists.take():
            v, w = msg.twist.linear, msg.twist.angular
            data = np.array([v.x, v.y, v.z, w.x, w.y, w.z], dtype=np.float64)
            if np.all(np.isfinite(data)):
                held.update(twist_e=data, at=time.monotonic())

    def step_to(until: float) -> None:
        """The physics, under the command held, up to the wall time ``until`` (s)."""
        if time.monotonic() - held["at"] > command_timeout:
            held.update(qdot=np.zeros(description.n), twist_e=None)
        if held["twist_e"] is not None:
            # A Cartesian controller (MoveIt Servo's part): the flange's twist through the
            # current Jacobian, at every command and frame.
            held["qdot"] = np.linalg.lstsq(scene.eJe(), held["twist_e"], rcond=None)[0]
        dt = (until - start) - (scene.now() - sim_start)
        if dt > 0:
            scene.step(held["qdot"], dt)

    start, sim_start = time.monotonic(), scene.now()
    k = 0
    try:
        while time.monotonic() - start < max_time:
            frame_at = start + (k + 1) * period
            while True:
                now = time.monotonic()
                step_to(min(now, frame_at))  # under the command held until now
                take_commands()  # then those that came meanwhile (even when behind time)
                if now >= frame_at:
                    break
                inbox.wait(duration(seconds=frame_at - now))
            stamp = time.time()
            header = Header(stamp=Time.from_sec(stamp), frame_id="camera_optical_frame")
            image = msg_from_image(scene.render(), "bgr8", stamp=stamp, frame_id=header.frame_id)
            info = camera_info_from_camera(camera, stamp=stamp, frame_id=header.frame_id)
            joints.write(
                JointState(
                    header=Header(stamp=Time.from_sec(stamp)), name=names,
                    position=[float(v) for v in scene.q], velocity=[float(v) for v in scene.qdot],
                )
            )  # fmt: skip
            images.write(image)
            infos.write(info)
            tf.write(_tf_message(scene.true_cTo(), stamp))
            k += 1
    except KeyboardInterrupt:
        pass
    finally:
        scene.close()
    return 0


def run_servo(
    *,
    cdTo,
    scheme: str = "ibvs",
    rate: float = 25.0,
    max_time: float = 60.0,
    image_topic: str = "/camera/image_raw",
    camera_info_topic: str = "/camera/camera_info",
    joint_states_topic: str = "/joint_states",
    command_topic: str = "/forward_velocity_controller/commands",
    status_topic: str = "/diagnostics",
    max_image_age: float = 0.2,
    error_tolerance: float = 0.3,
    domain_id: int = 0,
    loopback_only: bool = False,
    wait: float = 30.0,
    record=None,
    rerun=None,
    target_points=None,
    target=None,
    command: str = "joint",
    twist_topic: str = "/servo_node/delta_twist_cmds",
    max_linear_speed: float = 0.1,
    max_angular_speed: float = 0.5,
    lock_to_images: bool = True,
):
    """Servo a ROS 2 robot on a target of dots until the run ends; stop it.

    Parameters
    ----------
    cdTo : array_like, shape (4, 4)
        The desired pose of the target in the camera frame (m).
    scheme : str, default "ibvs"
        The ``Servo`` scheme.
    rate : float, default 25
        Loop rate (Hz).
    max_time : float, default 60
        Time limit (s).
    image_topic, camera_info_topic, joint_states_topic, command_topic, status_topic : str
        The topics (the command: ``Float64MultiArray`` joint velocities).
    max_image_age : float, default 0.2
        An image older than this (s) stops the run ('stale_measurement') and the robot.
    error_tolerance : float, default 0.3
        Convergence on ||e|| (pixels for ``ibvs``: the run has no ground truth).
    domain_id : int, default 0
    loopback_only : bool, default False
    wait : float, default 30
        How long to wait for the URDF, camera_info, an image and a joint state (s).
    record : str or os.PathLike, optional
        A ROS 2 bag (directory, MCAP storage) of the images, camera_info, joint states and
        commands the node took and sent, its status and ``/tf`` (the simulator's true pose).
    rerun : str or os.PathLike, optional
        A Rerun ``.rrd`` of the run (error, joint velocities, the camera's path, the arm).
    target_points : array_like, shape (n, 3), optional
        The target's dots (m, target frame), tracked by ``DotTracker``; default the simulated
        target's ``SIM_TARGET_POINTS``.
    target : str, optional
        The target as ``visualservo track`` names it (``imaging.track.parse_target``):
        ``aruco:DICT:ID:SIDE`` (a marker's four corners, ``MarkerDetector``) or ``dots:FILE``;
        instead of `target_points`.
    command : {"joint", "twist"}, default "joint"
        Joint velocities (``Float64MultiArray`` on `command_topic`, a ros2_control velocity
        controller) or the flange's twist (``TwistStamped`` in the flange's frame on
        `twist_topic`, MoveIt Servo's input).
    twist_topic : str, default "/servo_node/delta_twist_cmds"
    max_linear_speed, max_angular_speed : float, default 0.1 m/s, 0.5 rad/s
        Twist commands: the speed limits (one common scale keeps the screw axis).
    lock_to_images : bool, default True
        Start each cycle on an image's arrival, within half a period of its time either way
        (``Ros2Clock``'s trigger): the images used are the transport's delay old. False: the
        loop keeps a phase of its own, and uses images up to a period older.

    Returns
    -------
    visualservo.runtime.RunResult
    """
    import visualservo as vs
    from visualservo import runtime
    from visualservo.imaging import DotTracker

    from ._bag import BagWriter
    from ._devices import Ros2Camera, Ros2Clock, Ros2InputError, Ros2Robot
    from ._memory import reuse_freed_memory
    from ._messages import (
        DiagnosticArray,
        DiagnosticStatus,
        Header,
        KeyValue,
        String,
        TFMessage,
        Time,
    )
    from ._transport import Participant
    from ._urdf import UrdfChain

    if command not in ("joint", "twist"):
        raise ValueError(f"command: expected 'joint' or 'twist', got {command!r}")
    if target is not None and target_points is not None:
        raise ValueError("target: give target or target_points, not both")
    if not isinstance(lock_to_images, bool):
        raise TypeError(f"lock_to_images: expected a bool, got {type(lock_to_images).__name__}")
    if target is not None and not isinstance(target, str):
        raise TypeError(f"target: expected a str like 'aruco:DICT:ID:SIDE', got {type(target)}")
    points = SIM_TARGET_POINTS if target_points is None else np.asarray(target_points, float)
    if (
        points.ndim != 2
        or points.shape[1] != 3
        or len(points) < 4
        or not np.all(np.isfinite(points))
    ):
        raise ValueError(f"target_points: expected (n >= 4, 3) finite metres, got {points.shape}")
    _terminate_as_interrupt()
    reuse_freed_memory()  # each image's copies in reused memory, not freshly faulted in
    node = Participant(domain_id, loopback_only=loopback_only)
    descriptions = node.subscription("/robot_description", String, "latched")
    status_pub = node.publisher(status_topic, DiagnosticArray)
    if not descriptions.wait(wait):
        raise RuntimeError("run_servo: no /robot_description within the wait")
    chain = UrdfChain(descriptions.latest().data)
    clock = Ros2Clock()
    bag = None if record is None else BagWriter(record)
    truth = node.subscription("/tf", TFMessage) if bag is not None else None
    if bag is not None:  # the connections first: the first write of a type is slow
        from ._messages import CameraInfo, Float64MultiArray, Image, JointState, TwistStamped

        for topic, message_type in (
            (image_topic, Image),
            (camera_info_topic, CameraInfo),
            (joint_states_topic, JointState),
            (command_topic, Float64MultiArray)
            if command == "joint"
            else (twist_topic, TwistStamped),
            (status_topic, DiagnosticArray),
            ("/tf", TFMessage),
        ):
            bag.declare(topic, message_type)
    camera = Ros2Camera(node, image_topic, camera_info_topic, rgb=False, clock=clock, record=bag)
    robot = Ros2Robot(
        node, chain, joint_states_topic=joint_states_topic, command_topic=command_topic,
        twist_topic=twist_topic, ee_link="flange" if "flange" in chain.links else None,
        clock=clock, max_state_age=max_image_age, record=bag,
    )  # fmt: skip
    # The loop's cycles start on the images' arrival (within half a period of their time): with
    # its own phase, a loop at the camera's rate would use images up to a period (and, when the
    # phases cross, two) old.
    window = 0.5 / rate if isinstance(rate, (int, float)) and rate > 0 else 0.0
    window = window if lock_to_images else 0.0
    loop_clock = Ros2Clock(trigger=camera.wait_for_image, window=window)
    deadline = time.monotonic() + wait
    while camera.camera is None and time.monotonic() < deadline:
        camera.wait_for_image(0.5)
        camera.grab()
    if camera.camera is None or not robot.wait_for_state(max(deadline - time.monotonic(), 0.1)):
        raise RuntimeError("run_servo: no camera_info or joint_states within the wait")
    while True:  # the first states of a robot that is starting may be late
        try:
            q = robot.state().q
            break
        except Ros2InputError:
            if time.monotonic() > deadline:
                raise
            time.sleep(0.05)
    eTc = vs.inverse(chain.forward_kinematics(q, robot.ee_link)) @ chain.forward_kinematics(q)
    if target is None:
        tracker = DotTracker(camera.camera, points)
    else:
        from visualservo.imaging.track import parse_target

        tracker, points = parse_target(target, camera.camera)
    servo = vs.Servo(
        scheme, camera=camera.camera, target=points, eTc=eTc, gain=1.0,
        three_d="estimated", refine_pose=True,
    )  # fmt: skip
    servo.set_desired_pose(np.asarray(cdTo, dtype=np.float64))
    # one detection ahead, so that the first cycle's measurement is not made stale by the
    # detector's first call (its imports and caches, up to half a second on a loaded machine)
    frame = None
    while frame is None and time.monotonic() < deadline:
        camera.wait_for_image(0.5)
        frame, _ = camera.grab()
    if frame is not None:
        if hasattr(tracker, "reset"):
            tracker.track(frame)
            tracker.reset()
        else:
            tracker.detect(frame)
    # and the loop's first cycle on an image after that one: a warm detector returns within
    # the camera's period, and a first cycle without a new image has no measurement at all
    camera.wait_for_image(max(deadline - time.monotonic(), 0.1))
    iteration = [0]

    def publish_status(status: str, level: int, error_norm: float) -> None:
        values = [
            KeyValue("status", status),
            KeyValue("iteration", str(iteration[0])),
            KeyValue("error_norm", repr(float(error_norm))),
        ]
        stamp = time.time()
        diagnostic = DiagnosticStatus(
            level=level, name="visualservo", message=status, values=values
        )
        message = DiagnosticArray(header=Header(stamp=Time.from_sec(stamp)), status=[diagnostic])
        status_pub.write(message)
        if bag is not None:
            bag.write(status_topic, message, stamp)
            for tf in truth.take():
                bag.write(
                    "/tf", tf, tf.transforms[0].header.stamp.to_sec() if tf.transforms else stamp
                )

    def every_cycle() -> bool:
        iteration[0] += 1
        publish_status("ok", 0, math.nan)
        return False

    try:
        result = runtime.run(
            servo, camera, robot, tracker, rate=rate, max_time=max_time, clock=loop_clock,
            max_measurement_age=max_image_age, error_tolerance=error_tolerance, stop=every_cycle,
            joint_space=command == "joint", max_linear_speed=max_linear_speed,
            max_angular_speed=max_angular_speed,
        )  # fmt: skip
    finally:
        robot.stop()
    last = next((c.error for c in reversed(result.history) if c.error is not None), None)
    norm = math.nan if last is None else float(np.linalg.norm(last))
    publish_status(result.status, 0 if result.status == "converged" else 2, norm)
    if bag is not None:
        bag.close()
    if rerun is not None:
        from ._rerun_sink import RerunSink

        with RerunSink(rerun, camera.camera) as sink:
            sink.log_run(
                result,
                wTc=lambda cycle: chain.forward_kinematics(cycle.q),
                arm=lambda cycle: robot.link_origins(cycle.q),
                qdot_max=robot.limits.qdot_max,
            )
    return result
