"""The benchmarks of benchmarks/ (module visualservo._bench, built in a build tree only) and the
Python fallback of ``python benchmarks/python/bench.py`` against an installed package."""

import math

import bench
import numpy as np
import pytest
import visualservo as vs

try:
    from visualservo import _bench
except ImportError:  # an installed wheel: benchmarks/ is not part of it
    _bench = None

needs_bench = pytest.mark.skipif(_bench is None, reason="benchmarks/ not built (installed wheel)")


def test_the_benchmarks_are_not_part_of_the_library():
    for name in (
        "benchmark_schemes",
        "benchmark_control_iteration",
        "estimation_benchmark",
        "benchmark_feature_iteration",
        "benchmark_feature_names",
    ):
        assert not hasattr(vs, name) and not hasattr(vs._core, name)


@needs_bench
def test_the_cpp_benchmark_runs_every_scheme_of_simulate():
    # The names of Scheme: those of simulate, and 'photometric' (a Servo scheme measuring images,
    # timed on 160 x 120 images whatever n_points).
    assert sorted(_bench.schemes()) == sorted((*bench.SCHEMES, "photometric"))
    for scheme in _bench.schemes():
        for n in (4, 20):
            us = _bench.control_iteration_us(scheme, n, 20)
            assert math.isfinite(us) and us > 0
    assert _bench.control_iteration_us("ibvs", 4, 20, "mean") > 0
    with pytest.raises(ValueError, match="^scheme: unknown scheme 'nope'"):
        _bench.control_iteration_us("nope", 4, 10)
    with pytest.raises(ValueError, match="^n_points"):
        _bench.control_iteration_us("ibvs", 2, 10)
    with pytest.raises(ValueError, match="^repeats"):
        _bench.control_iteration_us("ibvs", 4, 0)


@needs_bench
def test_the_cpp_photometric_timing_returns_positive_microseconds():
    assert _bench.photometric_names() == [
        "photometric_desired",
        "photometric_current",
        "photometric_loop",
    ]
    for name in _bench.photometric_names():
        assert _bench.photometric_iteration_us(name, 2) > 0.0
    with pytest.raises(ValueError, match="^name: unknown benchmark 'nope'"):
        _bench.photometric_iteration_us("nope", 2)
    with pytest.raises(ValueError, match="^repeats"):
        _bench.photometric_iteration_us("photometric_loop", 0)


@needs_bench
def test_the_cpp_estimation_timing_returns_positive_microseconds():
    camera = vs.Camera(800.0, 800.0, 320.0, 240.0, width=640, height=480)
    P = vs.targets.cube(0.1)
    m = camera.project(vs.transform_points(vs.pose([0.0, 0.0, 1.0], [0.1, 0.2, 0.3]), P))
    assert _bench.estimation_us(P, m, camera, repeat=10) > 0.0
    with pytest.raises(ValueError, match="^repeat"):
        _bench.estimation_us(P, m, camera, repeat=0)
    with pytest.raises(TypeError, match="^image_points: complex"):
        _bench.estimation_us(P, m + 0j, camera, repeat=1)


def test_the_python_fallback_times_the_same_control_path_for_every_scheme():
    for scheme in bench.SCHEMES:
        f, law, measurements, pose = bench._control_path(scheme, 4)
        out = f.update(*measurements[0])
        if law is not None:
            out = (
                law.compute_with_inverse(f.interaction_matrix_inverse, f.error)
                if pose
                else law.compute(f.interaction_matrix, f.error)
            )
        assert out.status == "ok" and np.all(np.isfinite(out.twist_e))
        assert np.linalg.norm(out.twist) > 0  # the two measurement sets differ from s*
        assert bench.control_path_python_us(scheme, 4, iterations=5, repeats=1) > 0


# The simulation rows.
def test_the_simulation_rows_time_the_issue_task_and_print_every_goal(monkeypatch):
    import _bench_sim

    args, kwargs = _bench_sim._task(7, False)
    assert vs.simulate(*args, **kwargs).iterations == 7  # tolerances 1e-300: every step runs
    many = _bench_sim.simulate_many_figures(tasks=6, rounds=1)
    assert many["tasks"] == 6 and many["wall_1_s"] > 0 and many["wall_2_s"] > 0
    # Runs per second: 2 threads on 6 tasks against 1 thread on 3.
    assert math.isclose(many["best_ratio"], 2 * many["wall_1_s"] / many["wall_2_s"])
    # One round: its ratio is the median, the minimum and the maximum.
    assert many["ratio"] == many["ratio_min"] == many["ratio_max"] > 0
    assert many["two_processes_ratio"] > 0 and many["under_load_ratio"] > 0  # Linux: fork
    loop = _bench_sim.python_loop_us(iterations=3, repeats=1)
    assert len(loop) == 4 and all(math.isfinite(x) and x > 0 for x in loop)
    # The printing with every goal (the timings replaced by the figures above and fixed ones).
    monkeypatch.setattr(_bench_sim, "iteration_us", lambda: (0.4, 0.45))
    monkeypatch.setattr(_bench_sim, "run_us", lambda: (350.0, 340.0))
    monkeypatch.setattr(_bench_sim, "simulate_many_figures", lambda: many)
    monkeypatch.setattr(_bench_sim, "python_loop_us", lambda: loop)
    lines = []
    _bench_sim.run(print_fn=lines.append)
    text = "\n".join(lines)
    assert "under load (one busy process beside it)" in text and "machine's ceiling" in text
    for goal in ("goal <= 0.5 us", "goal <= 300 us", "goal >= 1.95x", "goal <= 2.0 us"):
        assert goal in text
    assert "0.400 / 0.450 us" in text and "350 / 340 us" in text


@needs_bench
def test_the_cpp_simulation_timings_run_the_bench_task():
    assert _bench.simulated_iteration_us(5, 1) > 0
    assert _bench.simulated_iteration_us(5, 1, True) > 0
    seconds = _bench.simulate_many_seconds(4, 5, 1, [1, 2])
    assert len(seconds) == 2 and all(s > 0 for s in seconds)
    with pytest.raises(ValueError, match="^iterations"):
        _bench.simulated_iteration_us(0, 1)
    with pytest.raises(ValueError, match="^tasks"):
        _bench.simulate_many_seconds(0, 5, 1, [1])
