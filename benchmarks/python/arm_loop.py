"""Speed and memory of the MuJoCo arm in the loop (prints figures; not a test, not installed).

    PYTHONPATH=python python benchmarks/python/arm_loop.py [--frames 200] [--runs 10]

Per part of one loop cycle at 320 x 240 and 640 x 480 (a Panda, a dot target eye-in-hand):
frames per second of the render, the dot detection, the servo update, the Jacobians, and the
physics of one 40 ms period (20 steps of 2 ms); then the wall time of a 200-frame
``runtime.run`` and the resident memory after each of 10 consecutive runs. Also the tracking
of a joint-velocity command by the two velocity interfaces of the scenes.
"""

from __future__ import annotations

import argparse
import math
import resource
import time

import numpy as np
from visualservo.sim.mujoco import _gl

_gl.choose_backend()

import visualservo as vs  # noqa: E402
from visualservo import runtime  # noqa: E402
from visualservo.imaging import DotTarget, DotTracker  # noqa: E402
from visualservo.sim.mujoco import PandaScene, UR5eScene  # noqa: E402

DOTS = DotTarget(
    [[-0.05, -0.04, 0.0], [0.045, -0.035, 0.0], [0.04, 0.05, 0.0], [-0.035, 0.03, 0.0]],
    radius=0.006,
)
CDTO = vs.pose([0.015, -0.01, 0.3], [0.08, -0.06, 0.25])


def _camera(width, height):
    s = width / 320.0
    return vs.Camera(300.0 * s, 290.0 * s, 163.0 * s, 118.0 * s, width=width, height=height)


def _rate(fn, seconds=1.0):
    fn()
    count, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        fn()
        count += 1
    return count / (time.perf_counter() - start)


def _servo(scene):
    eTc = vs.inverse(scene.wTe()) @ scene.wTc()
    servo = vs.Servo(
        "ibvs",
        camera=scene.camera,
        target=DOTS.points,
        eTc=eTc,
        gain=1.0,
        three_d="estimated",
        refine_pose=True,
    )
    servo.set_desired_pose(CDTO)
    return servo


def parts(width, height):
    scene = PandaScene(_camera(width, height), DOTS)
    image = scene.render()
    tracker = DotTracker(scene.camera, DOTS.points)
    pixels = tracker.track(image).pixels
    servo = _servo(scene)
    state = scene.state()
    figures = {
        "render": _rate(scene.render),
        "detect": _rate(lambda: tracker.track(image)),
        "servo": _rate(lambda: servo.update(pixels, eJe=state.eJe, q=state.q)),
        "jacobians": _rate(lambda: (scene.eJe(), scene.camera_jacobian())),
        "physics (40 ms)": _rate(lambda: scene.step(np.zeros(7), 0.04)),
    }
    total = 1.0 / sum(1.0 / v for v in figures.values())
    print(f"{width} x {height}:")
    for name, value in figures.items():
        print(f"  {name:16s} {value:9.0f} /s  ({1e3 / value:6.3f} ms)")
    print(f"  {'whole cycle':16s} {total:9.0f} /s  ({1e3 / total:6.3f} ms)")


def one_run(frames):
    scene = PandaScene(_camera(320, 240), DOTS)
    servo = _servo(scene)
    start = time.perf_counter()
    result = runtime.run(
        servo,
        scene,
        scene,
        DotTracker(scene.camera, DOTS.points),
        rate=25.0,
        max_time=frames / 25.0,
        cdTo=CDTO,
        tolerance_translation=1e-9,  # run all the frames
        tolerance_rotation=1e-9,
    )
    elapsed = time.perf_counter() - start
    scene.close()
    return elapsed, result


def _rss_mb():
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def tracking(cls, interface, bandwidth=50.0, rate=25.0, duration=2.0):
    """RMS and largest |q - integral of the command| (rad), RMS |qdot - command| (rad/s)."""
    scene = cls(_camera(320, 240), DOTS, interface=interface, bandwidth=bandwidth)
    rng = np.random.default_rng(0)
    n = scene.n
    amplitude, frequency = rng.uniform(0.15, 0.3, n), rng.uniform(0.3, 1.0, n)
    phase = rng.uniform(0, 2 * math.pi, n)
    ideal, dt = scene.q, 1.0 / rate
    eq, ev = [], []
    for k in range(int(duration * rate)):
        qdot = amplitude * np.sin(2 * math.pi * frequency * k * dt + phase)
        scene.step(qdot, dt)
        ideal = ideal + qdot * dt
        eq.append(scene.q - ideal)
        ev.append(scene.qdot - qdot)
    eq, ev = np.array(eq), np.array(ev)
    return np.sqrt(np.mean(eq**2)), np.abs(eq).max(), np.sqrt(np.mean(ev**2))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=200)
    parser.add_argument("--runs", type=int, default=10)
    args = parser.parse_args()
    print(f"MUJOCO_GL={_gl.os.environ.get('MUJOCO_GL')}")
    for size in ((320, 240), (640, 480)):
        parts(*size)
    elapsed, result = one_run(args.frames)
    print(f"{args.frames}-frame run at 320 x 240: {elapsed:.2f} s ({result.iterations} cycles, "
          f"{result.iterations / elapsed:.0f} cycles/s, status {result.status})")  # fmt: skip
    memory = []
    for _ in range(args.runs):
        one_run(args.frames)
        memory.append(_rss_mb())
    print(f"resident memory after each of {args.runs} runs (MB): "
          + " ".join(f"{m:.0f}" for m in memory))  # fmt: skip
    print("velocity tracking (sinusoidal joint-velocity command at 25 Hz, 2 s, bandwidth 50):")
    for cls in (PandaScene, UR5eScene):
        for interface in ("position", "velocity"):
            rms_q, max_q, rms_v = tracking(cls, interface)
            print(f"  {cls.__name__:10s} {interface:9s} position error RMS {rms_q:.1e} rad, "
                  f"max {max_q:.1e} rad; velocity error RMS {rms_v:.1e} rad/s")  # fmt: skip


if __name__ == "__main__":
    main()
