"""``visualservo ros2 servo ...`` and ``visualservo ros2 sim-robot ...``: arguments and dispatch."""

import math

__all__ = ["add_parser", "main", "servo_arguments"]

DEFAULT_DESIRED = "0.015,-0.01,0.3,0.08,-0.06,0.25"


def add_parser(commands) -> None:
    """Add the ``ros2`` command (with ``servo`` and ``sim-robot``) to an argparse subparsers."""
    ros2 = commands.add_parser("ros2", help="servo a ROS 2 robot over DDS; a simulated one")
    nodes = ros2.add_subparsers(dest="node", required=True)
    common = dict(type=int, default=0, help="ROS_DOMAIN_ID (default 0)")
    servo = nodes.add_parser("servo", help="run the servo loop on a ROS 2 camera and robot")
    servo.add_argument("--scheme", default="ibvs", help="Servo scheme (default ibvs)")
    servo.add_argument(
        "--target",
        default=None,
        help="the target: aruco:DICT:ID:SIDE (a marker, side in m) or dots:FILE, as "
        "'visualservo track'; a pose x,y,z,rx,ry,rz is taken as --desired (default: the sim's "
        "dots)",
    )
    servo.add_argument(
        "--desired",
        default=None,
        help="desired pose of the target in the camera, x,y,z (m),rx,ry,rz (rad, u theta) "
        f"(default {DEFAULT_DESIRED})",
    )
    servo.add_argument(
        "--dots",
        default=None,
        help="the target's dots, (n, 3) metres in a .npy or text file (default: the sim's)",
    )
    servo.add_argument("--image-topic", default="/camera/image_raw")
    servo.add_argument("--camera-info-topic", default="/camera/camera_info")
    servo.add_argument("--joint-states", default="/joint_states")
    servo.add_argument("--command-topic", default="/forward_velocity_controller/commands")
    servo.add_argument(
        "--command",
        dest="command_kind",  # not "command": the top-level parser's subcommand
        choices=["joint", "twist"],
        default="joint",
        help="joint velocities (Float64MultiArray on --command-topic) or the flange's twist "
        "(TwistStamped on --twist-topic, MoveIt Servo's input)",
    )
    servo.add_argument("--twist-topic", default="/servo_node/delta_twist_cmds")
    servo.add_argument("--max-linear-speed", type=float, default=0.1, help="m/s (twist)")
    servo.add_argument("--max-angular-speed", type=float, default=0.5, help="rad/s (twist)")
    servo.add_argument("--rate", type=float, default=25.0, help="Hz (default 25)")
    servo.add_argument("--max-time", type=float, default=60.0, help="s (default 60)")
    servo.add_argument("--max-image-age", type=float, default=0.2, help="s (default 0.2)")
    servo.add_argument(
        "--error-tolerance", type=float, default=0.3, help="converged below ||e|| (default 0.3)"
    )
    servo.add_argument("--record", default=None, help="write a ROS 2 bag (a new directory)")
    servo.add_argument("--rerun", default=None, help="write a Rerun recording (.rrd)")
    servo.add_argument("--domain-id", **common)
    servo.add_argument("--loopback-only", action="store_true", help="DDS on 127.0.0.1 only")
    sim = nodes.add_parser("sim-robot", help="a MuJoCo arm acting as a ROS 2 robot")
    sim.add_argument("--arm", choices=["panda", "ur5e"], default="panda")
    sim.add_argument("--rate", type=float, default=25.0, help="Hz (default 25)")
    sim.add_argument("--max-time", type=float, default=math.inf, help="s (default: forever)")
    sim.add_argument("--domain-id", **common)
    sim.add_argument("--loopback-only", action="store_true", help="DDS on 127.0.0.1 only")


def main(args) -> int:
    """Run the node ``args.node`` with its parsed arguments; the process's exit code."""
    from ._node import run_servo, run_sim_robot

    if args.node == "sim-robot":
        return run_sim_robot(
            args.arm,
            rate=args.rate,
            max_time=args.max_time,
            domain_id=args.domain_id,
            loopback_only=args.loopback_only,
        )
    result = run_servo(**servo_arguments(args))
    print(f"ros2 servo: {result.status} after {result.iterations} iterations {result.message}")
    return 0 if result.status == "converged" else 1


def _pose_spec(spec: str, name: str):
    import visualservo as vs

    try:
        values = [float(v) for v in spec.split(",")]
    except ValueError:
        values = []
    if len(values) != 6:
        raise ValueError(f"{name}: expected x,y,z,rx,ry,rz, got {spec!r}")
    return vs.pose(values[:3], values[3:])


def servo_arguments(args) -> dict:
    """The keyword arguments of ``run_servo`` of parsed ``ros2 servo`` arguments.

    ``--target`` is a target (``aruco:...``, ``dots:FILE``) or, as before ``--desired``
    existed, the desired pose; ``--dots`` the simulated-style dots file.
    """
    import numpy as np

    target, desired = args.target, args.desired
    if target is not None and not target.startswith(("aruco:", "dots:")):
        if desired is not None:
            raise ValueError("--target: a pose here and --desired too; give --desired only")
        target, desired = None, target
    dots = None
    if args.dots is not None:
        if target is not None:
            raise ValueError("--dots: give --dots or --target, not both")
        dots = np.load(args.dots) if args.dots.endswith(".npy") else np.loadtxt(args.dots, ndmin=2)
    return dict(
        cdTo=_pose_spec(desired or DEFAULT_DESIRED, "--desired"),
        scheme=args.scheme,
        rate=args.rate,
        max_time=args.max_time,
        image_topic=args.image_topic,
        camera_info_topic=args.camera_info_topic,
        joint_states_topic=args.joint_states,
        command_topic=args.command_topic,
        max_image_age=args.max_image_age,
        error_tolerance=args.error_tolerance,
        domain_id=args.domain_id,
        loopback_only=args.loopback_only,
        record=args.record,
        rerun=args.rerun,
        target_points=dots,
        target=target,
        command=args.command_kind,
        twist_topic=args.twist_topic,
        max_linear_speed=args.max_linear_speed,
        max_angular_speed=args.max_angular_speed,
    )
