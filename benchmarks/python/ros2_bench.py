"""Latency of a 640 x 480 rgb8 sensor_msgs/Image between two processes over loopback DDS.

    python benchmarks/python/ros2_bench.py [--frames 300] [--rate 30] [--bag]

The publisher (a child process) writes ``--frames`` images at ``--rate`` Hz on ``/bench/image``
(ROS 2's default QoS: reliable, keep last 10), each stamped with CLOCK_MONOTONIC, which every
process of a Linux machine shares; this process takes them and prints the median and 99th
percentile of receive time minus stamp (ms): serialization, the DDS transport over loopback and
deserialization into a numpy image. Both ends use the loopback-only Cyclone configuration, inside
a network namespace of their own (``unshare -n``) when run as root.

``--loop`` runs the closed loop across processes at ``--rate`` Hz: ``visualservo ros2 sim-robot``
(the MuJoCo Panda, rendering 320 x 240 images) as a child process, ``run_servo`` (the runtime
on ``Ros2Camera`` and ``Ros2Robot``) in this one, and prints the age of the image each cycle
fed to the servo (the loop's time minus the image's capture stamp). The in-process runtime
feeds the frame it grabs in the same cycle (age 0), so that age is the latency the processes
add; the goal is at most one frame (a period).

``--bag`` times the ROS 2 bag writer instead: images with camera_info and joint states written at
``--rate``, the cost per frame, the frames that took longer than a period, and the images read
back.
"""

import argparse
import os
import shlex
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np


def _package_parent() -> str:
    """The folder that holds the visualservo package this process imports (installed or on
    PYTHONPATH, a development build's links not resolved), for the child processes."""
    import visualservo

    return str(Path(visualservo.__file__).absolute().parents[1])


def publish(frames: int, rate: float) -> int:
    from visualservo import ros2

    ros2.use_loopback_only()
    node = ros2.Participant(0)
    pub = node.publisher("/bench/image", ros2.Image)
    if not pub.wait_for_subscribers(1, timeout=20.0):
        return 1
    time.sleep(0.5)
    image = np.random.default_rng(0).integers(0, 256, (480, 640, 3), dtype=np.uint8)
    period = 1.0 / rate
    start = time.monotonic()
    for i in range(frames):
        time.sleep(max(0.0, start + i * period - time.monotonic()))
        msg = ros2.msg_from_image(image, "rgb8", stamp=time.monotonic(), frame_id="camera")
        pub.write(msg)
    time.sleep(1.0)
    return 0


def measure(frames: int, rate: float) -> int:
    from visualservo import ros2

    ros2.use_loopback_only()
    node = ros2.Participant(0)
    sub = node.subscription("/bench/image", ros2.Image)
    child = subprocess.Popen(
        [sys.executable, __file__, "--publish", "--frames", str(frames), "--rate", str(rate)]
    )
    latencies = []
    deadline = time.monotonic() + 30.0 + frames / rate
    while len(latencies) < frames and time.monotonic() < deadline:
        if not sub.wait(0.5):
            continue
        for msg in sub.take():
            ros2.image_from_msg(msg)
            latencies.append(time.monotonic() - msg.header.stamp.to_sec())
    child.wait(timeout=30)
    ms = np.array(latencies) * 1e3
    print(f"640x480 rgb8 Image over loopback, {len(ms)}/{frames} frames at {rate:g} Hz:")
    print(
        f"  latency median {np.median(ms):.2f} ms, p99 {np.percentile(ms, 99):.2f} ms, "
        f"max {ms.max():.2f} ms"
    )
    return 0 if len(ms) == frames else 1


def bag(frames: int, rate: float) -> None:
    """Write ``frames`` 640 x 480 rgb8 images (with camera_info and joint states) at ``rate``."""
    import tempfile

    import visualservo as vs
    from visualservo import ros2

    image = np.random.default_rng(0).integers(0, 256, (480, 640, 3), dtype=np.uint8)
    camera = vs.Camera(500.0, 500.0, 320.0, 240.0, width=640, height=480)
    period, late, costs = 1.0 / rate, 0, []
    with tempfile.TemporaryDirectory() as folder:
        with ros2.BagWriter(Path(folder) / "bench") as writer:
            writer.declare("/camera/image_raw", ros2.Image)
            start = time.monotonic()
            for i in range(frames):
                time.sleep(max(0.0, start + i * period - time.monotonic()))
                t0 = time.monotonic()
                t = t0 - start
                writer.write("/camera/image_raw", ros2.msg_from_image(image, stamp=t), t)
                info = ros2.camera_info_from_camera(camera, stamp=t)
                writer.write("/camera/camera_info", info, t)
                writer.write("/joint_states", ros2.JointState(name=["j1"], position=[t]), t)
                costs.append(time.monotonic() - t0)
                late += costs[-1] > period
        back = len(ros2.read_bag(Path(folder) / "bench", topics=["/camera/image_raw"]))
    ms = np.array(costs) * 1e3
    print(f"bag of 640x480 rgb8 images at {rate:g} Hz: {back}/{frames} images in the bag,")
    print(
        f"  write per frame median {np.median(ms):.2f} ms, p99 {np.percentile(ms, 99):.2f} ms, "
        f"{late} frames over the period"
    )


def loop(frames: int, rate: float) -> int:
    """The cross-process loop: the age of the images the servo used, against a period."""
    import visualservo as vs
    from visualservo import ros2
    from visualservo.ros2._node import run_servo

    ros2.use_loopback_only()
    env = dict(os.environ)
    env.pop("CYCLONEDDS_URI", None)
    env["PYTHONPATH"] = os.pathsep.join([_package_parent(), env.get("PYTHONPATH", "")])
    env.setdefault("MUJOCO_GL", "egl")
    cli = [sys.executable, "-m", "visualservo", "ros2", "sim-robot", "--loopback-only"]
    sim = subprocess.Popen([*cli, "--rate", str(rate)], env=env)
    try:
        result = run_servo(
            cdTo=vs.pose([0.015, -0.01, 0.3], [0.08, -0.06, 0.25]),
            rate=rate,
            max_time=frames / rate,
            max_image_age=0.5,
            error_tolerance=1e-9,  # run the whole time
            loopback_only=True,
        )
    finally:
        sim.terminate()
        sim.wait(timeout=30)
    ages = np.array([c.t - c.stamp for c in result.history if c.updated]) * 1e3
    period = 1e3 / rate
    print(
        f"closed loop across processes at {rate:g} Hz ({result.status}, {len(ages)} updates, "
        f"{result.metrics['missed_periods']} periods missed):"
    )
    print(
        f"  image age when used: median {np.median(ages):.1f} ms, p99 "
        f"{np.percentile(ages, 99):.1f} ms, max {ages.max():.1f} ms = "
        f"{np.median(ages) / period:.2f} / {np.percentile(ages, 99) / period:.2f} / "
        f"{ages.max() / period:.2f} frames (in-process: 0; goal <= 1 frame, {period:.1f} ms)"
    )
    return 0


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=300)
    parser.add_argument("--rate", type=float, default=30.0)
    parser.add_argument("--bag", action="store_true", help="time the bag writer instead")
    parser.add_argument("--loop", action="store_true", help="the closed loop across processes")
    parser.add_argument("--publish", action="store_true", help=argparse.SUPPRESS)
    parser.add_argument("--isolated", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.publish:
        return publish(args.frames, args.rate)
    if args.bag:
        bag(args.frames, args.rate)
        return 0
    if not args.isolated and os.geteuid() == 0 and shutil.which("unshare"):
        if subprocess.run(["unshare", "-n", "true"], capture_output=True).returncode == 0:
            command = [
                sys.executable,
                __file__,
                "--isolated",
                "--frames",
                str(args.frames),
                "--rate",
                str(args.rate),
            ] + (["--loop"] if args.loop else [])
            return subprocess.call(
                ["unshare", "-n", "sh", "-c", f"ip link set lo up && exec {shlex.join(command)}"]
            )
    return loop(args.frames, args.rate) if args.loop else measure(args.frames, args.rate)


if __name__ == "__main__":
    sys.exit(main())
