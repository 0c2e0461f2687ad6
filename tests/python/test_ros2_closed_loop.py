"""The closed loop across processes on loopback: ``sim-robot`` and ``ros2 servo`` (ros2_loop.py).

Each scenario runs the simulated Panda in one process and the servo node in another, watched
from a third; inside a network namespace of their own (``unshare -n``) when run as root. The
arm's end is judged on the physics' true pose, published by the simulator on ``/tf``.
"""

import json
import os
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("cyclonedds", reason="the ROS 2 bridge needs pip install 'visualservo[ros2]'")
pytest.importorskip("mujoco", reason="the simulated robot needs pip install 'visualservo[mujoco]'")

HERE = Path(__file__).resolve().parent


def _scenario(name, *extra):
    from visualservo import ros2

    env = dict(os.environ)
    root = str(Path(ros2.__file__).absolute().parents[2])  # not resolved: a dev build links
    env["PYTHONPATH"] = os.pathsep.join([root, str(HERE), env.get("PYTHONPATH", "")])
    env.setdefault("MUJOCO_GL", "egl")
    env.pop("CYCLONEDDS_URI", None)
    command = [sys.executable, str(HERE / "ros2_loop.py"), name, *map(str, extra)]
    if os.geteuid() == 0 and shutil.which("unshare"):
        if subprocess.run(["unshare", "-n", "true"], capture_output=True).returncode == 0:
            command = [
                "unshare",
                "-n",
                "sh",
                "-c",
                f"ip link set lo up && exec {shlex.join(command)}",
            ]
    out = subprocess.run(command, env=env, capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stdout + out.stderr
    return json.loads(out.stdout.strip().splitlines()[-1]), out.stdout + out.stderr


def test_the_arm_converges_on_the_physics_true_pose_and_is_left_at_zero(tmp_path):
    seen, log = _scenario("converge", tmp_path)
    assert seen["servo_returncode"] == 0, log
    assert seen["translation_error_m"] < 2e-3, log
    assert seen["rotation_error_deg"] < 0.5, log
    assert seen["moving_commands"] > 10
    assert seen["last_command"] == [0.0] * 7  # the node stops the robot when it ends
    # the node's bag: what it took and sent, with the types ROS 2 reads
    from rosbags.rosbag2 import Reader
    from visualservo import ros2

    with Reader(tmp_path / "run") as reader:
        types = {c.topic: c.msgtype for c in reader.connections}
        counts = {c.topic: c.msgcount for c in reader.connections}
    assert types == {
        "/camera/image_raw": "sensor_msgs/msg/Image",
        "/camera/camera_info": "sensor_msgs/msg/CameraInfo",
        "/joint_states": "sensor_msgs/msg/JointState",
        "/forward_velocity_controller/commands": "std_msgs/msg/Float64MultiArray",
        "/diagnostics": "diagnostic_msgs/msg/DiagnosticArray",
        "/tf": "tf2_msgs/msg/TFMessage",
    }
    assert counts["/forward_velocity_controller/commands"] == seen["commands"]
    assert counts["/camera/image_raw"] > 10 and counts["/tf"] > 10
    commands = ros2.read_bag(tmp_path / "run", topics=["/forward_velocity_controller/commands"])
    assert commands[-1].message.data == [0.0] * 7
    status = ros2.read_bag(tmp_path / "run", topics=["/diagnostics"])[-1].message.status[0]
    assert status.message == "converged" and status.level == 0
    rr = pytest.importorskip("rerun", reason="the Rerun recording needs rerun-sdk")
    entities = {c.entity_path for c in rr.chunk.RrdReader(tmp_path / "run.rrd").stream()}
    assert {"/error/norm", "/joints/qdot/0", "/world/camera_path", "/world/arm"} <= entities


def test_the_arm_converges_on_twist_commands_and_is_left_at_zero():
    # --command twist: the servo sends the flange's TwistStamped (MoveIt Servo's input), the
    # simulator executes it through the physics' Jacobian.
    seen, log = _scenario("converge-twist")
    assert seen["servo_returncode"] == 0, log
    assert seen["translation_error_m"] < 2e-3, log
    assert seen["rotation_error_deg"] < 0.5, log
    assert seen["moving_commands"] > 10
    assert seen["last_command"] == [0.0] * 6
    # Still: the position servos bring the joints to rest exponentially after the zero command,
    # so the residual speed depends on when the last joint state was sampled (1.1e-9 rad/s seen).
    assert seen["last_qdot"] is not None and max(map(abs, seen["last_qdot"])) < 1e-6


def test_killing_the_image_publisher_makes_the_servo_publish_zero():
    seen, log = _scenario("kill-sim")
    assert seen["zero_after_event_s"] is not None, log
    assert seen["last_command"] == [0.0] * 7, log
    assert seen["servo_returncode"] == 1, log
    print(f"zero command {seen['zero_after_event_s'] * 1e3:.0f} ms after the kill")


def test_terminating_the_servo_node_leaves_a_zero_command():
    seen, log = _scenario("term-servo")
    assert seen["last_command"] == [0.0] * 7, log
    assert seen["zero_after_event_s"] is not None, log


def test_a_servo_killed_outright_leaves_the_arm_still_by_the_robots_watchdog():
    seen, log = _scenario("kill-servo")
    assert seen["servo_returncode"] == -9
    assert seen["last_command"] is not None and any(v != 0 for v in seen["last_command"])
    assert max(abs(v) for v in seen["last_qdot"]) < 1e-6, log
