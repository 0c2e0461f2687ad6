"""``python benchmarks/python/bench.py``: the speed figures of the Python package, printed.

In one run: microseconds per iteration of each scheme's whole simulated loop (sensing, features,
interaction matrix, pseudo-inverse, twist, integration) with 4 and 20 points; the control path
alone (features, L, pseudo-inverse, twist), timed in C++ by the benchmarks/ module
``visualservo._bench`` when it is built (a build tree: ``scripts/dev_build.sh``), else timed
from Python through the bindings and labelled so; microseconds per whole 500-iteration
4-point IBVS run through ``simulate``; runs per second of ``simulate_many`` with 1 and 2 threads;
the pose-estimation figures; and the campaign layer (`visualservo.campaign`) against raw
simulate_many, its thread scaling, Parquet streaming and a 2-worker Dask LocalCluster. Each
figure is the best of several repetitions, to keep the noise of a shared machine out.
Reference: ViSP's 4-point IBVS iteration (and coplanar pose), measured in the same run by
benchmarks/visp/'s side-by-side program where it is built (`_bench_visp`), else said unavailable.
"""

from __future__ import annotations

import argparse
import sys

import _bench_features
import _bench_runtime
import _bench_sim
import _bench_visp
import bench_images
import bench_pose
import numpy as np
from _bench_campaign import campaign_figures
from _timing import best_of as _best
from visualservo import _core as core
from visualservo import paper

try:  # benchmarks/ (C++ timings): built in a build tree next to _core, never installed
    from visualservo import _bench
except ImportError:
    _bench = None

# The line, ellipse, polar, partitioned and moment families against 4-point image points.
family_control_ratios = _bench_features.control_ratios

#: The schemes `simulate` runs, from the registry (`visualservo.schemes`).
SCHEMES = tuple(t.name for t in core.schemes() if t.simulated)


def _moment_target() -> np.ndarray:
    """The 0.2 m square of the benchmark tasks (4 coplanar points): the moments scheme runs on
    it with the invariants for symmetric objects (alpha from c_40, S from c_30)."""
    return np.asarray(core.targets.square(0.2), dtype=float)


def _target(n_points: int) -> np.ndarray:
    if n_points == 4:
        return core.targets.tetrahedron(0.1)
    rng = np.random.default_rng(n_points)
    points = rng.uniform(-0.05, 0.05, size=(n_points, 3))
    return points - points.mean(axis=0)


def _task(scheme: str, n_points: int, iterations: int) -> tuple:
    stereo = not core.scheme(scheme).monocular
    dt = 0.04
    kwargs = dict(
        dt=dt,
        max_time=iterations * dt,
        tolerance_translation=1e-300,
        tolerance_rotation=1e-300,
        record_history=False,
    )
    if stereo:
        kwargs["rig"] = paper.stereo_rig()
    else:
        kwargs["camera"] = paper.monocular_camera()
    cTo = core.pose([0.01, -0.01, 0.62], [0.05, -0.05, 0.1])
    cdTo = core.pose([-0.01, 0.01, 0.55], [-0.03, 0.04, -0.05])
    target = _moment_target() if scheme == "moments" and n_points == 4 else _target(n_points)
    return (scheme, target, cTo, cdTo), kwargs


def loop_iteration_us(
    scheme: str, n_points: int, iterations: int = 1000, repeats: int = 5
) -> float:
    """Microseconds per iteration of a whole simulated loop of `scheme` (no history)."""
    args, kwargs = _task(scheme, n_points, iterations)
    result = core.simulate(*args, **kwargs)
    if result.iterations != iterations:
        raise RuntimeError(f"{scheme}: ran {result.iterations} iterations ({result.status})")
    return 1e6 * _best(lambda: core.simulate(*args, **kwargs), repeats) / iterations


#: The feature classes the Python control path times directly (the other schemes run through
#: their Servo).
_FEATURE_CLASSES = {
    "ibvs": core.ImagePointFeatures,
    "ibvs_depth": core.PointsWithDepthFeatures,
    "points3d": core.Points3DFeatures,
    "stereo_ibvs": core.StereoImagePointFeatures,
    "stereo_disparity": core.StereoDisparityFeatures,
}


def _control_path(scheme: str, n_points: int):
    """A feature family, a control law and two alternating measurements for `scheme`."""
    camera = core.Camera(800.0, 800.0, 320.0, 240.0, width=640, height=480)
    rig = core.StereoRig(camera, 0.12)
    model = _target(n_points)
    dTo = core.pose([0.02, -0.01, 0.5], [0.1, -0.05, 0.2])
    poses = (
        core.pose([0.05, 0.03, 0.7], [-0.2, 0.3, 0.6]),
        core.pose([0.051, 0.029, 0.701], [-0.2, 0.31, 0.6]),
    )
    points = [core.transform_points(T, model) for T in poses]
    law = core.ControlLaw(0.5)
    law.eTc = core.pose([0.0, 0.0, 0.1], [0.0, 0.0, 0.3])
    pose_features = {
        "pose_fp": core.PoseFpFeatures,
        "pbvs": core.PbvsCameraPoseFeatures,
        "pbvs_object": core.PbvsObjectPoseFeatures,
    }
    if scheme not in pose_features and scheme not in _FEATURE_CLASSES:
        # No feature class of its own in Python (2.5d, the issue-11 families): its Servo, the
        # same path.
        servo = core.Servo(scheme, camera=camera, target=model, gain=0.5)
        servo.set_desired_pose(dTo)
        if core.scheme(scheme).measurement == "pose":
            return servo, None, [(T,) for T in poses], None
        return servo, None, [((camera.project(p), p[:, 2].copy()),) for p in points], None
    if scheme in pose_features:
        f = pose_features[scheme](dTo)
        return f, law, [(T,) for T in poses], True
    cls = _FEATURE_CLASSES[scheme]
    if core.scheme(scheme).measurement == "stereo_pixels":
        f = cls(rig)
        measurements = [rig.project(p) for p in points]
    else:
        f = cls(camera)
        measurements = [(camera.project(p), p[:, 2].copy()) for p in points]
    f.set_desired_from_points(core.transform_points(dTo, model))
    return f, law, measurements, False


def control_path_python_us(
    scheme: str, n_points: int, iterations: int = 2000, repeats: int = 3
) -> float:
    """Microseconds per control iteration of `scheme` timed from Python: the same path as
    benchmarks/control_iteration.cpp (update, L, pseudo-inverse, twist) plus the binding calls."""
    f, law, measurements, pose = _control_path(scheme, n_points)

    def loop():
        for i in range(iterations):
            f.update(*measurements[i % 2])
            if law is None:  # a Servo: update computed the twist
                continue
            if pose:
                law.compute_with_inverse(f.interaction_matrix_inverse, f.error)
            else:
                law.compute(f.interaction_matrix, f.error)

    return 1e6 * _best(loop, repeats) / iterations


def ibvs_run_us(repeats: int = 10) -> float:
    """Microseconds per whole 500-iteration 4-point IBVS run via simulate (with history)."""
    args, kwargs = _task("ibvs", 4, 500)
    kwargs["record_history"] = True
    assert core.simulate(*args, **kwargs).iterations == 500
    return 1e6 * _best(lambda: core.simulate(*args, **kwargs), repeats)


def simulate_many_rate(threads: int, tasks: int = 64, repeats: int = 3) -> float:
    """Runs per second of simulate_many (500-iteration 4-point IBVS tasks) on `threads`."""
    rng = np.random.default_rng(0)
    (scheme, target, _, cdTo), kwargs = _task("ibvs", 4, 500)
    starts = [
        core.pose(rng.uniform(-0.02, 0.02, 3) + [0.0, 0.0, 0.6], rng.uniform(-0.1, 0.1, 3))
        for _ in range(tasks)
    ]
    seconds = _best(
        lambda: core.simulate_many(scheme, target, starts, [cdTo], threads=threads, **kwargs),
        repeats,
    )
    return tasks / seconds


def servo_update_us(scheme: str = "ibvs", iterations: int = 2000, repeats: int = 5) -> tuple:
    """Microseconds per ``Servo.update`` from Python (4 points), alone and with the robot step
    of a user's loop (project the target, update, integrate the twist): (update, loop); loop is
    None (not timed) for a scheme other than 'ibvs'."""
    camera = paper.monocular_camera()
    target = _target(4)
    (_, _, cTo, cdTo), _ = _task(scheme, 4, 1)
    servo = core.Servo(scheme, camera=camera, target=target)
    servo.set_desired_pose(cdTo)
    points = core.transform_points(cTo, target)
    measurement = (camera.project(points), points[:, 2])
    if core.scheme(scheme).pose:
        measurement = cTo

    def updates():
        for _ in range(iterations):
            servo.update(measurement)

    def loop():
        wTc = core.inverse(cTo)
        for _ in range(iterations):
            cTo_k = core.inverse(wTc)
            p = core.transform_points(cTo_k, target)
            out = servo.update((camera.project(p), p[:, 2]))
            wTc = core.compose(wTc, core.exp_twist(out.twist, 0.04))

    update_us = 1e6 * _best(updates, repeats) / iterations
    loop_us = 1e6 * _best(loop, repeats) / iterations if scheme == "ibvs" else None
    return update_us, loop_us


def run(print_fn=print, only: str = "all", campaign_runs: int = 10000, million=False) -> dict:
    """Run every benchmark, print the figures and return them as a dict.

    `only` = 'loop' (the loop, control path, simulate, simulate_many and pose figures) or
    'campaign' (the campaign figures: `campaign_runs` runs; `million` adds a measured
    1,000,000-run campaign).
    """
    figures: dict = {}
    if only == "campaign":
        figures.update(campaign_figures(campaign_runs, million=million, print_fn=print_fn))
        return figures
    print_fn("visualservo benchmark (best of several repetitions; lower is better)")
    print_fn("\nWhole simulated loop, microseconds per iteration")
    print_fn(f"  {'scheme':<18}{'4 points':>10}{'20 points':>11}")
    for scheme in SCHEMES:
        row = [loop_iteration_us(scheme, n) for n in (4, 20)]
        figures[f"loop_us/{scheme}"] = row
        print_fn(f"  {scheme:<18}{row[0]:>10.2f}{row[1]:>11.2f}")
    if _bench is not None:
        print_fn(
            "\nControl path only (features, L, pseudo-inverse, twist), microseconds per "
            "iteration, timed in C++ (benchmarks/)"
        )
        for name in _bench.schemes():
            row = [_bench.control_iteration_us(name, n, 20000) for n in (4, 20)]
            figures[f"control_us/{name}"] = row
            print_fn(f"  {name:<20}{row[0]:>8.2f}{row[1]:>9.2f}")
        row = [_bench.control_iteration_us("ibvs", n, 20000, "mean") for n in (4, 20)]
        figures["control_us/ibvs_mean"] = row
        print_fn(f"  {'ibvs (mean L)':<20}{row[0]:>8.2f}{row[1]:>9.2f}")
    else:
        print_fn(
            "\nControl path only (features, L, pseudo-inverse, twist), microseconds per "
            "iteration, timed from Python: binding calls included (the C++ timings of "
            "benchmarks/ are not built in an installed package; see benchmarks/README.md)"
        )
        for name in SCHEMES:
            row = [control_path_python_us(name, n) for n in (4, 20)]
            figures[f"control_python_us/{name}"] = row
            print_fn(f"  {name:<20}{row[0]:>8.2f}{row[1]:>9.2f}")
    figures["visp_reference"] = _bench_visp.reference(print_fn)  # measured now, or unavailable
    update_us, loop_us = servo_update_us()
    figures["servo_update_python_us"] = update_us
    figures["servo_loop_python_us"] = loop_us
    print_fn(
        f"\nServo.update from Python, 4-point IBVS: {update_us:.2f} us per call; with the robot"
        f" step of a user's loop (project, update, integrate): {loop_us:.2f} us per iteration"
    )
    figures.update(_bench_runtime.run(print_fn))
    run_us = ibvs_run_us()
    figures["ibvs_500_iterations_us"] = run_us
    print_fn(
        f"\n500-iteration 4-point IBVS run via simulate: {run_us:.0f} us "
        f"({run_us / 500:.2f} us per iteration, history recorded)"
    )
    for threads in (1, 2):
        rate = simulate_many_rate(threads)
        figures[f"simulate_many_runs_per_s/{threads}"] = rate
        print_fn(
            f"simulate_many, {threads} thread{'s' if threads > 1 else ''}: "
            f"{rate:.0f} runs/s (500-iteration 4-point IBVS)"
        )
    figures["simulation_rows"] = _bench_sim.run(print_fn)
    figures.update(_bench_features.run(print_fn))
    print_fn("\nPose estimation")
    figures["pose"] = bench_pose.run(print_fn=print_fn)
    if only == "all":
        figures.update(campaign_figures(campaign_runs, million=million, print_fn=print_fn))
    figures["images"] = bench_images.run(print_fn=print_fn)
    return figures


def main(argv: list[str] | None = None) -> int:
    """The command line: ``bench.py [--only loop|campaign] [--campaign-runs N] [--million]``."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument(
        "--only", choices=("all", "loop", "campaign"), default="all", help="which section to run"
    )
    parser.add_argument(
        "--campaign-runs",
        type=int,
        default=10000,
        help="runs of the campaign benchmarks (default: 10000)",
    )
    parser.add_argument(
        "--million",
        action="store_true",
        help="also run 1,000,000 campaign runs streamed to Parquet (minutes)",
    )
    args = parser.parse_args(argv)
    run(only=args.only, campaign_runs=args.campaign_runs, million=args.million)
    return 0


if __name__ == "__main__":
    sys.exit(main())
