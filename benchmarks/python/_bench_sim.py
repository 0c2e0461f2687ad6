"""The simulation rows of bench.py, each with its
goal, measured side by side in one run:

- one whole simulated 4-point IBVS iteration of ``simulate`` (goal <= 0.5 us), from Python (a
  1000-iteration run divided by 1000) and, in a build tree, timed inside C++ (benchmarks/);
- a whole 500-iteration 4-point run via ``simulate`` with its history (goal <= 0.3 ms);
- ``simulate_many`` on 2 threads against 1 (1,500 tasks of 500 iterations; goal >= 1.95x on a
  quiet machine, no worse than the fair share under load): the median wall-clock ratio of
  side-by-side rounds, two independent processes side by side for the machine's ceiling, the
  two threads beside one busy process against a fair share (2/3 of that ceiling), and how it
  splits into the CPU share the scheduler gave (process CPU seconds per wall second, 2 threads
  against 1) and the work efficiency (CPU seconds per task of 1 thread over those of 2: 1 when
  threads add no work of their own: no lock, no contention, no serial part left idle);
- the README's Python loop on ``vs.Servo``: update + control (``Servo.update``) + integration
  (``compose(wTc, exp_twist(twist, dt))``) per iteration (goal <= 2 us), and the same with the
  simulated sensor of the README (transform, project) for reference.

Single-thread figures are the best of several repetitions and the two-thread ratio the median of
side-by-side rounds; the load average is printed with them.
"""

from __future__ import annotations

import os
import time

import numpy as np
from visualservo import _core as core
from visualservo import paper

try:  # benchmarks/ (C++ timings): built in a build tree next to _core, never installed
    from visualservo import _bench
except ImportError:
    _bench = None

GOAL_ITERATION_US = 0.5
GOAL_RUN_US = 300.0
GOAL_SCALING = 1.95
GOAL_PYTHON_LOOP_US = 2.0


def _task(iterations: int, record_history: bool):
    """bench._task('ibvs', 4, iterations): every run takes exactly `iterations` steps."""
    dt = 0.04
    args = (
        "ibvs",
        core.targets.tetrahedron(0.1),
        core.pose([0.01, -0.01, 0.62], [0.05, -0.05, 0.1]),
        core.pose([-0.01, 0.01, 0.55], [-0.03, 0.04, -0.05]),
    )
    kwargs = dict(
        camera=paper.monocular_camera(),
        dt=dt,
        max_time=iterations * dt,
        tolerance_translation=1e-300,
        tolerance_rotation=1e-300,
        record_history=record_history,
    )
    return args, kwargs


def _best(fn, repeats: int) -> float:
    """Best wall seconds of `repeats` calls; the best CPU seconds of the calling thread go to
    _best.cpu (robust to the load of a shared machine, which stretches the wall time)."""
    best = cpu = float("inf")
    for _ in range(repeats):
        start, start_cpu = time.perf_counter(), time.thread_time()
        fn()
        best = min(best, time.perf_counter() - start)
        cpu = min(cpu, time.thread_time() - start_cpu)
    _best.cpu = cpu
    return best


def iteration_us(repeats: int = 30) -> tuple:
    """Microseconds per iteration of a 1000-iteration simulate run (no history), from Python:
    (wall, CPU of the calling thread)."""
    args, kwargs = _task(1000, False)
    assert core.simulate(*args, **kwargs).iterations == 1000
    wall = _best(lambda: core.simulate(*args, **kwargs), repeats)
    return 1e6 * wall / 1000, 1e6 * _best.cpu / 1000


def run_us(repeats: int = 30) -> tuple:
    """Microseconds of a whole 500-iteration simulate run with its history, from Python:
    (wall, CPU of the calling thread)."""
    args, kwargs = _task(500, True)
    assert core.simulate(*args, **kwargs).iterations == 500
    wall = _best(lambda: core.simulate(*args, **kwargs), repeats)
    return 1e6 * wall, 1e6 * _best.cpu


def _many_tasks(tasks: int):
    (scheme, target, _, cdTo), kwargs = _task(500, False)
    rng = np.random.default_rng(0)
    starts = [
        core.pose(rng.uniform(-0.02, 0.02, 3) + [0.0, 0.0, 0.6], rng.uniform(-0.1, 0.1, 3))
        for _ in range(tasks)
    ]
    return (scheme, target, starts, [cdTo]), kwargs


def _timed_many(args, kwargs, threads: int) -> tuple:
    wall, cpu = time.perf_counter(), time.process_time()
    core.simulate_many(*args, threads=threads, **kwargs)
    return time.perf_counter() - wall, time.process_time() - cpu


def _fork_context():
    """multiprocessing's fork context, or None where fork is not available."""
    import multiprocessing

    if "fork" not in multiprocessing.get_all_start_methods():
        return None
    return multiprocessing.get_context("fork")


def _pair_worker(args, kwargs, barrier, queue) -> None:
    barrier.wait()
    queue.put(_timed_many(args, kwargs, 1)[0])


def _two_processes_s(args, kwargs):
    """Wall seconds of two independent (forked) processes, each running simulate_many of the
    same tasks on 1 thread, started together; None where fork is not available."""
    context = _fork_context()
    if context is None:
        return None
    barrier, queue = context.Barrier(2), context.Queue()
    workers = [
        context.Process(target=_pair_worker, args=(args, kwargs, barrier, queue)) for _ in range(2)
    ]
    for worker in workers:
        worker.start()
    walls = [queue.get(), queue.get()]
    for worker in workers:
        worker.join()
    return max(walls)


def _busy(stop) -> None:
    while not stop.is_set():
        sum(range(10000))


def _under_load_s(args, kwargs, rounds: int):
    """Best wall seconds of simulate_many on 2 threads while one other process keeps a core busy
    (3 runnable threads on 2 cores: a fair share is 2/3 of the machine); None without fork."""
    context = _fork_context()
    if context is None:
        return None
    stop = context.Event()
    hog = context.Process(target=_busy, args=(stop,))
    hog.start()
    try:
        time.sleep(0.05)
        return min(_timed_many(args, kwargs, 2)[0] for _ in range(rounds))
    finally:
        stop.set()
        hog.join()


def simulate_many_figures(tasks: int = 1500, rounds: int = 9) -> dict:
    """simulate_many of 500-iteration runs, 2 threads on `tasks` tasks against 1 thread on half
    as many, so that both take about the same wall time. Each round times 1 thread, 2 threads,
    2 threads, 1 thread (under a second): both sides of its ratio, 2 (t1 + t1') / (t2 + t2'),
    see the same state of the machine for as long. This VM's speed drifts by 20-40 % over
    seconds; best-of figures taken seconds apart moved the ratio by +-0.1 between runs, and
    with 1-thread rounds twice as long as 2-thread ones a round's ratio could exceed 2. Then
    two independent 1-thread processes run half the tasks each, at once: what two cores give
    two programs that share nothing, the machine's own ceiling. The ratio judged is the median
    over the rounds; the best-of ratio, the scheduler's CPU share and the work efficiency (CPU
    seconds per task of 1 thread over those of 2) are given with it, and 2 threads beside one
    busy process (under load)."""
    import statistics

    half = max(1, tasks // 2)
    args_1, kwargs = _many_tasks(half)
    args_2, _ = _many_tasks(2 * half)
    ratios, pair_ratios = [], []
    best = {1: float("inf"), 2: float("inf")}
    totals = {1: [0.0, 0.0], 2: [0.0, 0.0]}  # wall, CPU
    for _ in range(rounds):
        walls = {1: 0.0, 2: 0.0}
        for threads in (1, 2, 2, 1):
            wall, cpu = _timed_many(args_1 if threads == 1 else args_2, kwargs, threads)
            best[threads] = min(best[threads], wall)
            totals[threads][0] += wall
            totals[threads][1] += cpu
            walls[threads] += wall
        ratios.append(2.0 * walls[1] / walls[2])
        pair = _two_processes_s(args_1, kwargs)
        if pair is not None:
            pair_ratios.append(walls[1] / pair)  # 2 x (mean 1-thread wall) / pair wall
    loaded = _under_load_s(args_2, kwargs, max(1, rounds // 2))
    (w1, c1), (w2, c2) = totals[1], totals[2]
    return {
        "tasks": 2 * half,
        "rounds": rounds,
        "wall_1_s": best[1],  # half the tasks
        "wall_2_s": best[2],
        "ratio": statistics.median(ratios),
        "ratio_min": min(ratios),
        "ratio_max": max(ratios),
        "best_ratio": 2.0 * best[1] / best[2],
        "two_processes_ratio": statistics.median(pair_ratios) if pair_ratios else None,
        # 2 threads beside one busy process against 1 thread alone (runs per second).
        "under_load_ratio": 2.0 * best[1] / loaded if loaded else None,
        "scheduler_share": (c2 / w2) / (c1 / w1),
        "work_efficiency": 2.0 * c1 / c2,
    }


def python_loop_us(iterations: int = 2000, repeats: int = 7) -> tuple:
    """The README's loop on vs.Servo, microseconds per iteration: update + control +
    integration with the measurement given (wall, CPU), the same with the README's simulated
    sensor (wall, CPU)."""
    camera = paper.monocular_camera()
    (_, target, cTo, cdTo), _ = _task(1, False)
    servo = core.Servo("ibvs", camera=camera, target=target, gain=0.5)
    servo.set_desired_pose(cdTo)
    dt = 0.04
    points_c = core.transform_points(cTo, target)
    measurement = (camera.project(points_c), points_c[:, 2].copy())

    def given():
        wTc = core.inverse(cTo)
        for k in range(iterations):
            out = servo.update(measurement, t=dt * k)
            wTc = core.compose(wTc, core.exp_twist(out.twist, dt))

    def sensed():
        wTc = core.inverse(cTo)
        for k in range(iterations):
            p = core.transform_points(core.inverse(wTc), target)
            out = servo.update((camera.project(p), p[:, 2]), t=dt * k)
            wTc = core.compose(wTc, core.exp_twist(out.twist, dt))

    given_wall = _best(given, repeats)
    given_cpu = _best.cpu
    sensed_wall = _best(sensed, repeats)
    return tuple(1e6 * x / iterations for x in (given_wall, given_cpu, sensed_wall, _best.cpu))


def _verdict(ok: bool) -> str:
    return "meets" if ok else "misses"


def run(print_fn=print) -> dict:
    """Measure and print the simulation rows with their goals; returns the figures.
    Each single-thread figure is given as wall time and as CPU time of the calling thread (the
    two agree on a quiet machine; under load the CPU figure is the one to compare)."""
    load = os.getloadavg()[0]
    figures: dict = {"load_average": load}
    print_fn(
        f"\nThe simulation rows (4-point IBVS; best of several repetitions; "
        f"load average {load:.1f} on {os.cpu_count()} cores; wall / CPU time)"
    )
    us, cpu = iteration_us()
    figures["iteration_us"], figures["iteration_cpu_us"] = us, cpu
    line = f"  whole simulated iteration via simulate: {us:.3f} / {cpu:.3f} us"
    if _bench is not None:
        cpp = min(_bench.simulated_iteration_us(1000, 10) for _ in range(3))
        figures["iteration_cpp_us"] = cpp
        line += f" (wall, timed inside C++: {cpp:.3f} us)"
        us = min(us, cpp)
    best = min(us, cpu)
    print_fn(f"{line}; goal <= {GOAL_ITERATION_US} us: {_verdict(best <= GOAL_ITERATION_US)}")
    run, cpu = run_us()
    figures["run_500_us"], figures["run_500_cpu_us"] = run, cpu
    print_fn(
        f"  500-iteration run via simulate, history recorded: {run:.0f} / {cpu:.0f} us; goal <= "
        f"{GOAL_RUN_US:.0f} us: {_verdict(min(run, cpu) <= GOAL_RUN_US)}"
    )
    many = simulate_many_figures()
    figures["simulate_many"] = many
    print_fn(
        f"  simulate_many, runs of 500 iterations per second, 2 threads ({many['tasks']} tasks) "
        f"against 1 ({many['tasks'] // 2}): {many['ratio']:.2f}x (median of {many['rounds']} "
        f"side-by-side rounds, range {many['ratio_min']:.2f}-{many['ratio_max']:.2f}; best 1 "
        f"thread {many['wall_1_s']:.3f} s, best 2 threads {many['wall_2_s']:.3f} s: "
        f"{many['best_ratio']:.2f}x); goal >= {GOAL_SCALING}x quiet: "
        f"{_verdict(many['ratio'] >= GOAL_SCALING)}"
    )
    if many["two_processes_ratio"] is not None:
        print_fn(
            f"    two independent 1-thread processes side by side (the machine's ceiling): "
            f"{many['two_processes_ratio']:.2f}x"
        )
    if many["under_load_ratio"] is not None:
        # A fair share: 2 of the 3 runnable threads, of what the machine gives 2 busy cores.
        ceiling = many["two_processes_ratio"] or 2.0
        fair = 2.0 / 3.0 * ceiling
        print_fn(
            f"    under load (one busy process beside it), 2 threads against 1 thread alone: "
            f"{many['under_load_ratio']:.2f}x; a fair share, 2/3 of the two-process ceiling: "
            f"{fair:.2f}x: {_verdict(many['under_load_ratio'] >= 0.95 * fair)} (within 5 %)"
        )
    print_fn(
        f"    = CPU share the scheduler gave 2 threads against 1: {many['scheduler_share']:.2f}x"
        f" x work efficiency (CPU s per task of 1 thread / of 2): {many['work_efficiency']:.3f}"
    )
    given, given_cpu, sensed, sensed_cpu = python_loop_us()
    figures["python_loop_us"], figures["python_loop_cpu_us"] = given, given_cpu
    figures["python_loop_sensed_us"], figures["python_loop_sensed_cpu_us"] = sensed, sensed_cpu
    ok = min(given, given_cpu) <= GOAL_PYTHON_LOOP_US
    print_fn(
        f"  Python loop on vs.Servo (README): update + control + integration {given:.2f} / "
        f"{given_cpu:.2f} us per iteration; goal <= {GOAL_PYTHON_LOOP_US} us: {_verdict(ok)}"
    )
    print_fn(
        f"    with the README's simulated sensor (transform + project): {sensed:.2f} / "
        f"{sensed_cpu:.2f} us"
    )
    return figures
