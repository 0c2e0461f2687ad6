"""The closed loop across processes: ``sim-robot`` and ``ros2 servo`` on loopback DDS.

``python ros2_loop.py SCENARIO [FOLDER]`` starts both nodes as child processes and watches the
topics from this one (``/tf``: the physics' true cTo; the command topic; ``/joint_states``), then
prints one JSON line of what it saw. Scenarios:

- ``converge``: the servo runs to its end (recording ``FOLDER/run`` and ``FOLDER/run.rrd``
  when FOLDER is given);
- ``kill-sim``: once the arm moves, the sim-robot (the image publisher) is killed;
- ``term-servo``: once the arm moves, the servo gets SIGTERM;
- ``kill-servo``: once the arm moves, the servo is SIGKILLed (it cannot send anything);
- ``converge-twist``: as ``converge``, the servo sending the flange's twist (TwistStamped).
"""

import json
import math
import os
import signal
import subprocess
import sys
import time

import numpy as np

CDTO = ([0.015, -0.01, 0.3], [0.08, -0.06, 0.25])


def _values(msg) -> np.ndarray:
    """A command's numbers: the joint velocities, or the twist (v, omega)."""
    if hasattr(msg, "twist"):
        v, w = msg.twist.linear, msg.twist.angular
        return np.array([v.x, v.y, v.z, w.x, w.y, w.z])
    return np.asarray(msg.data)


def main(scenario: str, record: str | None = None) -> int:
    import visualservo as vs
    from visualservo import ros2
    from visualservo.ros2._node import pose_from_tf

    ros2.use_loopback_only()
    node = ros2.Participant(0)
    tf = node.subscription("/tf", ros2.TFMessage)
    twist = scenario.endswith("-twist")
    if twist:
        commands = node.subscription("/servo_node/delta_twist_cmds", ros2.TwistStamped)
    else:
        commands = node.subscription(
            "/forward_velocity_controller/commands", ros2.Float64MultiArray
        )
    joints = node.subscription("/joint_states", ros2.JointState)
    env = dict(os.environ)
    env.pop("CYCLONEDDS_URI", None)
    cli = [sys.executable, "-m", "visualservo", "ros2"]
    sim = subprocess.Popen([*cli, "sim-robot", "--arm", "panda", "--loopback-only"], env=env)
    target = ",".join(repr(float(v)) for v in CDTO[0] + CDTO[1])
    servo = subprocess.Popen(
        # staleness bound 1 s: a loaded test machine stalls a process for 0.2-0.6 s at times
        [*cli, "servo", "--loopback-only", "--max-time", "30", "--max-image-age", "1.0"]
        + ["--target", target]
        + (["--command", "twist"] if twist else [])
        + ([] if record is None else ["--record", record + "/run", "--rerun", record + "/run.rrd"]),
        env=env,
    )
    seen = {"scenario": scenario, "commands": 0, "moving_commands": 0}
    last_pose, last_command, last_qdot = None, None, None
    event_at, zero_after_event = None, None
    deadline = time.monotonic() + 60.0
    try:
        while time.monotonic() < deadline:
            for msg in tf.take():
                last_pose = pose_from_tf(msg)
            for msg in joints.take():
                last_qdot = np.asarray(msg.velocity)
            for msg in commands.take():
                last_command = _values(msg)
                seen["commands"] += 1
                moving = bool(np.any(last_command != 0))
                seen["moving_commands"] += moving
                if event_at is not None and not moving and zero_after_event is None:
                    zero_after_event = time.monotonic() - event_at
            if event_at is None and seen["moving_commands"] >= 10 and "converge" not in scenario:
                event_at = time.monotonic()
                if scenario == "kill-sim":
                    sim.kill()
                elif scenario == "term-servo":
                    servo.send_signal(signal.SIGTERM)
                elif scenario == "kill-servo":
                    servo.kill()
            if servo.poll() is not None:
                if scenario != "kill-servo":
                    break
                if time.monotonic() - event_at > 1.5:  # the sim's watchdog had its time
                    break
            time.sleep(0.005)
        time.sleep(0.3)
        for msg in commands.take():
            last_command = _values(msg)
        for msg in joints.take():
            last_qdot = np.asarray(msg.velocity)
        for msg in tf.take():
            last_pose = pose_from_tf(msg)
    finally:
        for p in (servo, sim):
            if p.poll() is None:
                p.send_signal(signal.SIGTERM)
        for p in (servo, sim):
            try:
                p.wait(timeout=10)
            except subprocess.TimeoutExpired:
                p.kill()
    seen["servo_returncode"] = servo.returncode
    seen["event_happened"] = event_at is not None
    seen["last_command"] = None if last_command is None else last_command.tolist()
    seen["last_qdot"] = None if last_qdot is None else last_qdot.tolist()
    seen["zero_after_event_s"] = zero_after_event
    if last_pose is not None:
        cdTo = vs.pose(*CDTO)
        dTc = cdTo @ vs.inverse(last_pose)
        seen["translation_error_m"] = float(np.linalg.norm(dTc[:3, 3]))
        seen["rotation_error_deg"] = math.degrees(np.linalg.norm(vs.thetau(dTc[:3, :3])))
    print(json.dumps(seen))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], *sys.argv[2:]))
