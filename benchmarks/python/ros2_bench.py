"""Latency of a 640 x 480 rgb8 sensor_msgs/Image between two processes over loopback DDS.

    python benchmarks/python/ros2_bench.py [--frames 300] [--rate 30] [--bag]

The publisher (a child process) writes ``--frames`` images at ``--rate`` Hz on ``/bench/image``
(ROS 2's default QoS: reliable, keep last 10), each stamped with CLOCK_MONOTONIC, which every
process of a Linux machine shares; this process takes them and prints the median and 99th
percentile of receive time minus stamp (ms): serialization, the DDS transport over loopback and
deserialization into a numpy image, and the median of each stage (the writer's source timestamp
splits the publisher's part from the transport's). It runs twice: with glibc's default heap,
where every copy of an image faults fresh pages in, and after ``ros2.reuse_freed_memory()`` in
both processes. Both ends use the loopback-only Cyclone configuration, inside a network
namespace of their own (``unshare -n``) when run as root.

``--loop`` runs the closed loop across processes at ``--rate`` Hz: ``visualservo ros2 sim-robot``
(the MuJoCo Panda, rendering 320 x 240 images) as a child process, ``run_servo`` (the runtime
on ``Ros2Camera`` and ``Ros2Robot``) in this one, and prints the age of the image each cycle
fed to the servo (the loop's time minus the image's capture stamp, taken before the simulator
renders it). The in-process runtime feeds the frame it grabs in the same cycle (age 0), so that
age is the latency the processes add; the goal is at most one frame (a period). It runs twice:
the loop on a phase of its own, and on the images' arrival (``run_servo``'s default).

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


def publish(frames: int, rate: float, reuse_memory: bool) -> int:
    from visualservo import ros2

    if reuse_memory:
        ros2.reuse_freed_memory()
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


_STAGES = (
    ("build + CDR", "msg_from_image and the CDR, until Cyclone's write takes the sample"),
    ("DDS", "Cyclone's write, loopback and the reader's wake-up"),
    ("take", "the bytes taken and the Image of them"),
    ("numpy", "image_from_msg"),
)


def measure(sub, frames: int, rate: float, reuse_memory: bool) -> tuple[np.ndarray, np.ndarray]:
    """Latencies (s) of ``frames`` images and their stages (frames, 4), one heap setting."""
    from visualservo import ros2

    sub.take()  # what a previous publisher left
    command = [sys.executable, __file__, "--publish", "--frames", str(frames), "--rate", str(rate)]
    child = subprocess.Popen(command + (["--reuse-memory"] if reuse_memory else []))
    # the writer's source timestamp is on the wall clock, the stamps on CLOCK_MONOTONIC
    wall_minus_monotonic = time.time() - time.monotonic()
    latencies, stages = [], []
    deadline = time.monotonic() + 30.0 + frames / rate
    while len(latencies) < frames and time.monotonic() < deadline:
        if not sub.wait(0.5):
            continue
        woken = time.monotonic()
        messages = sub.take()
        taken = time.monotonic()
        for msg in messages:
            ros2.image_from_msg(msg)
            done = time.monotonic()
            stamp = msg.header.stamp.to_sec()
            written = msg.sample_info.source_timestamp * 1e-9 - wall_minus_monotonic
            latencies.append(done - stamp)
            stages.append((written - stamp, woken - written, taken - woken, done - taken))
    child.wait(timeout=30)
    return np.array(latencies), np.array(stages)


def image_latency(frames: int, rate: float) -> int:
    from visualservo import ros2

    ros2.use_loopback_only()
    sub = ros2.Participant(0).subscription("/bench/image", ros2.Image)
    print(f"640x480 rgb8 Image over loopback, {frames} frames at {rate:g} Hz (ms):")
    complete = True
    for reuse_memory in (False, True):
        if reuse_memory:
            ros2.reuse_freed_memory()  # process-wide: the default heap's run goes first
        latencies, stages = measure(sub, frames, rate, reuse_memory)
        complete = complete and len(latencies) == frames
        ms = latencies * 1e3
        heap = "ros2.reuse_freed_memory()" if reuse_memory else "glibc's default heap     "
        print(
            f"  {heap}: median {np.median(ms):.2f}, p99 {np.percentile(ms, 99):.2f}, "
            f"max {ms.max():.2f} ({len(ms)}/{frames} frames)"
        )
        medians = np.median(stages, axis=0) * 1e3
        print(
            "    stages (median): "
            + ", ".join(f"{name} {m:.2f}" for (name, _), m in zip(_STAGES, medians))
        )
    return 0 if complete else 1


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
    period = 1e3 / rate
    print(
        f"closed loop across processes at {rate:g} Hz, age of the image each update used "
        f"(ms; in-process: 0; goal <= 1 frame = {period:.1f} ms):"
    )
    for lock in (False, True):
        sim = subprocess.Popen([*cli, "--rate", str(rate)], env=env)
        try:
            result = run_servo(
                cdTo=vs.pose([0.015, -0.01, 0.3], [0.08, -0.06, 0.25]),
                rate=rate,
                max_time=frames / rate,
                max_image_age=0.5,
                error_tolerance=1e-9,  # run the whole time
                loopback_only=True,
                lock_to_images=lock,
            )
        finally:
            sim.terminate()
            sim.wait(timeout=30)
        ages = np.array([c.t - c.stamp for c in result.history if c.updated]) * 1e3
        name = "cycles on the images' arrival" if lock else "a phase of its own         "
        if ages.size == 0:
            print(f"  {name}: no update ({result.status}: {result.message})")
            continue
        print(
            f"  {name}: median {np.median(ages):.1f}, p99 {np.percentile(ages, 99):.1f}, "
            f"max {ages.max():.1f} = {np.median(ages) / period:.2f} / "
            f"{np.percentile(ages, 99) / period:.2f} / {ages.max() / period:.2f} frames "
            f"({result.status}, {len(ages)} updates, "
            f"{result.metrics['missed_periods']} periods missed)"
        )
    return 0


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=300)
    parser.add_argument("--rate", type=float, default=30.0)
    parser.add_argument("--bag", action="store_true", help="time the bag writer instead")
    parser.add_argument("--loop", action="store_true", help="the closed loop across processes")
    parser.add_argument("--publish", action="store_true", help=argparse.SUPPRESS)
    parser.add_argument("--reuse-memory", action="store_true", help=argparse.SUPPRESS)
    parser.add_argument("--isolated", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.publish:
        return publish(args.frames, args.rate, args.reuse_memory)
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
    return loop(args.frames, args.rate) if args.loop else image_latency(args.frames, args.rate)


if __name__ == "__main__":
    sys.exit(main())
