"""Benchmark rows of the runtime (printed by ``bench.py``): what ``runtime.run``
costs per cycle on the kinematic adapters, against ``simulate``'s C++ loop on the same task.

The task is the one the runtime's tests compare with ``simulate``: 4-point IBVS (a
tetrahedron, true depths), gain 0.5, 25 Hz, the PA-10 in joint space, converging in 383
cycles. At 25 Hz a cycle has 40 ms; the runtime's own share is what these rows show.
"""

from __future__ import annotations

import os
import tempfile
import time

from visualservo import _core as core
from visualservo import runtime


def _task():
    camera = core.Camera(500.0, 500.0, 320.0, 240.0, width=640, height=480)
    target = core.targets.tetrahedron(0.1)
    cTo = core.pose([0.02, -0.01, 0.55], [0.1, -0.15, 0.3])
    cdTo = core.pose([-0.03, 0.02, 0.45], [-0.05, 0.1, -0.1])
    eTc = core.pose([0.0, 0.0, 0.05], [0.0, 0.0, 0.0])
    return camera, target, cTo, cdTo, eTc


def runtime_cycle_us(record: bool = False, repeats: int = 3, max_time: float = 20.0) -> float:
    """Microseconds per cycle of ``runtime.run`` (kinematic PA-10 in joint space, best of
    `repeats`), writing the Parquet recording when `record`."""
    camera, target, cTo, cdTo, eTc = _task()
    best = float("inf")
    with tempfile.TemporaryDirectory() as directory:
        for _ in range(repeats):
            robot = runtime.KinematicRobot(core.Pa10Arm(), dt=0.04)
            sensor = runtime.ProjectionSensor(
                camera, target, robot, cTo, eTc=eTc, measurement="pixels_and_depths"
            )
            servo = core.Servo("ibvs", camera=camera, target=target, eTc=eTc, gain=0.5)
            servo.set_desired_pose(cdTo)
            path = os.path.join(directory, "run.parquet") if record else None
            start = time.perf_counter()
            result = runtime.run(
                servo, sensor, robot, rate=25.0, max_time=max_time, cdTo=cdTo, record=path
            )
            best = min(best, (time.perf_counter() - start) / result.samples)
    return 1e6 * best


def simulate_sample_us(repeats: int = 3, max_time: float = 20.0) -> float:
    """Microseconds per sample of ``simulate`` on the same task (best of `repeats`)."""
    camera, target, cTo, cdTo, eTc = _task()
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        result = core.simulate(
            "ibvs",
            target,
            cTo,
            cdTo,
            camera=camera,
            robot=core.Pa10Arm(),
            eTc=eTc,
            joint_space=True,
            gain=0.5,
            dt=0.04,
            max_time=max_time,
        )
        best = min(best, (time.perf_counter() - start) / result.samples)
    return 1e6 * best


def run(print_fn=print, repeats: int = 3, max_time: float = 20.0) -> dict:
    """Print and return the runtime's figures (microseconds per cycle)."""
    figures = {
        "runtime_cycle_us": runtime_cycle_us(False, repeats, max_time),
        "runtime_cycle_recorded_us": runtime_cycle_us(True, repeats, max_time),
        "runtime_simulate_sample_us": simulate_sample_us(repeats, max_time),
    }
    print_fn(
        "\nruntime.run on the kinematic PA-10 (4-point IBVS, joint space, 25 Hz): "
        f"{figures['runtime_cycle_us']:.0f} us per cycle, "
        f"{figures['runtime_cycle_recorded_us']:.0f} us with the Parquet recording; "
        f"simulate on the same task: {figures['runtime_simulate_sample_us']:.1f} us per sample"
    )
    return figures
