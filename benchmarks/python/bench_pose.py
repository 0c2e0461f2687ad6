"""Speed of the pose estimators: the pose rows with their goals, then microseconds per
pose for n = 4, 8, 20, 100 points.

The goal rows (`goal_rows`), measured side by side in one run, each figure the best of many
short batches (a batch of about half a millisecond is rarely preempted on a shared machine):
coplanar POSIT + refinement timed in C++ against OpenCV's SQPnP (``cv2.solvePnP`` with
``cv2.SOLVEPNP_SQPNP``, from Python) on the same points for n = 4, 10, 20, 50, 100, 200 (goal:
faster at every n, and <= 10 us at n = 20), and POSIT from Python at n = 4 (goal: <= 2 us).

POSIT, coplanar POSIT and POSIT + refinement, timed inside C++ (benchmarks/: no binding
overhead; only in a build tree, where the module ``visualservo._bench`` is built) and from
Python (``Posit.estimate``: what a Python servo loop pays), and OpenCV's ``cv2.solvePnP``
(ITERATIVE, EPNP, SQPNP) from Python when cv2 is importable. Run with
``python benchmarks/python/bench_pose.py``.

The scene: a camera with f = 800 px, random targets in a 20 cm box (a 20 cm square for the
coplanar rows) about 1 m ahead, 0.5 px Gaussian noise, a fixed seed.
"""

import time

import numpy as np
from visualservo import _core

try:  # benchmarks/ (C++ timings): built in a build tree next to _core, never installed
    from visualservo import _bench
except ImportError:
    _bench = None

CAMERA = _core.Camera(800.0, 800.0, 320.0, 240.0, width=640, height=480)
SIZES = (4, 8, 20, 100)
GOAL_SIZES = (4, 10, 20, 50, 100, 200)
GOAL_COPLANAR_N20_US = 10.0
GOAL_PYTHON_POSIT_US = 2.0


def _scene(n, coplanar, seed):
    rng = np.random.default_rng(seed)
    P = rng.uniform(-0.1, 0.1, size=(n, 3))
    if coplanar:
        P[:, 2] = 0.0
    cTo = _core.pose_from_rvec_tvec([0.4, -0.3, 0.2], [0.03, -0.02, 1.0])
    m = CAMERA.project(P @ cTo[:3, :3].T + cTo[:3, 3])
    return P, m + rng.normal(scale=0.5, size=m.shape)


def _python_time(fn, repeat):
    fn()
    start = time.perf_counter()
    for _ in range(repeat):
        fn()
    return (time.perf_counter() - start) / repeat * 1e6


def _best_us(time_batch, batches, batch_seconds=5e-4):
    """Best over `batches` batches of the mean microseconds per call; `time_batch(calls)`
    returns the mean microseconds of `calls` calls. The calls per batch are chosen from one
    call so that a batch lasts about `batch_seconds`."""
    one = time_batch(1)
    calls = max(1, int(batch_seconds * 1e6 / max(one, 1e-3)))
    return min(time_batch(calls) for _ in range(batches))


def _python_batch(fn):
    def time_batch(calls):
        start = time.perf_counter()
        for _ in range(calls):
            fn()
        return (time.perf_counter() - start) / calls * 1e6

    return time_batch


def goal_rows(print_fn=print, batches=40, sizes=GOAL_SIZES):
    """The pose rows with their goals, printed; returns a dict of the figures (us).

    coplanar POSIT + refinement is timed inside C++ (``visualservo._bench``, a build tree) or,
    in an installed package, from Python (binding overhead included, and labelled so).
    """
    try:
        import cv2
    except ImportError:
        cv2 = None
    figures = {}
    where = "C++" if _bench is not None else "Python (benchmarks/ not built)"
    print_fn(
        f"coplanar POSIT + refinement ({where}) against cv2.solvePnP SQPNP (Python), same points, "
        f"0.5 px noise; best of {batches} batches, microseconds per pose"
    )
    print_fn(f"  {'n':>5}{'POSIT+ref':>11}{'SQPnP':>9}{'SQPnP/ours':>12}  goal")
    K = CAMERA.K
    for n in sizes:
        P, m = _scene(n, True, seed=n)
        if _bench is not None:

            def ours(calls, P=P, m=m):
                return _bench.estimation_us(P, m, CAMERA, refine=True, repeat=calls)

        else:
            solver = _core.Posit(P)
            ours = _python_batch(lambda s=solver, m=m: s.estimate(m, CAMERA, refine=True))
        # Interleaved: one batch of each in turn, so that both see the same load.
        ours_us = sqpnp_us = float("inf")
        sqpnp = (
            _python_batch(lambda P=P, m=m: cv2.solvePnP(P, m, K, None, flags=cv2.SOLVEPNP_SQPNP))
            if cv2 is not None
            else None
        )
        for _ in range(batches):
            ours_us = min(ours_us, _best_us(ours, 1))
            if sqpnp is not None:
                sqpnp_us = min(sqpnp_us, _best_us(sqpnp, 1))
        figures[f"coplanar_refined_us/{n}"] = ours_us
        goal = "faster than SQPnP"
        if n == 20:
            goal += f", <= {GOAL_COPLANAR_N20_US:g} us"
        if sqpnp is None:
            print_fn(f"  {n:>5}{ours_us:>11.2f}{'-':>9}{'-':>12}  {goal} (cv2 missing)")
            continue
        figures[f"sqpnp_us/{n}"] = sqpnp_us
        met = ours_us < sqpnp_us and (n != 20 or ours_us <= GOAL_COPLANAR_N20_US)
        print_fn(
            f"  {n:>5}{ours_us:>11.2f}{sqpnp_us:>9.2f}{sqpnp_us / ours_us:>11.1f}x  {goal}: "
            f"{'met' if met else 'NOT met'}"
        )
    P, m = _scene(4, False, seed=4)
    solver = _core.Posit(P)
    python_us = _best_us(_python_batch(lambda: solver.estimate(m, CAMERA)), batches)
    figures["posit_python_us/4"] = python_us
    line = f"POSIT from Python (Posit.estimate), n = 4: {python_us:.2f} us"
    if _bench is not None:
        cpp_us = _best_us(lambda calls: _bench.estimation_us(P, m, CAMERA, repeat=calls), batches)
        figures["posit_cpp_us/4"] = cpp_us
        line += f" ({cpp_us:.2f} us of it in C++)"
    verdict = "met" if python_us <= GOAL_PYTHON_POSIT_US else "NOT met"
    print_fn(f"{line}; goal <= {GOAL_PYTHON_POSIT_US:g} us: {verdict}")
    return figures


def measure(repeat=2000):
    """Rows (name, n, microseconds) of every estimator at every size."""
    try:
        import cv2
    except ImportError:
        cv2 = None
    rows = []
    for n in SIZES:
        for label, coplanar, refine in (
            ("POSIT", False, False),
            ("coplanar POSIT", True, False),
            ("POSIT + refinement", False, True),
            ("coplanar POSIT + refinement", True, True),
        ):
            P, m = _scene(n, coplanar, seed=n)
            if _bench is not None:
                us = _bench.estimation_us(P, m, CAMERA, refine=refine, repeat=repeat)
                rows.append((label + " [C++]", n, us))
            solver = _core.Posit(P)
            rows.append(
                (
                    label + " [Python]",
                    n,
                    _python_time(
                        lambda s=solver, m=m, r=refine: s.estimate(m, CAMERA, refine=r), repeat
                    ),
                )
            )
        if cv2 is not None:
            P, m = _scene(n, False, seed=n)
            K = CAMERA.K
            for name in ("ITERATIVE", "EPNP", "SQPNP"):
                flag = getattr(cv2, "SOLVEPNP_" + name)
                try:  # ITERATIVE needs 6 points for a non-planar target
                    us = _python_time(
                        lambda f=flag, P=P, m=m, K=K: cv2.solvePnP(P, m, K, None, flags=f), repeat
                    )
                except cv2.error:
                    continue
                rows.append((f"cv2.solvePnP {name} [Python]", n, us))
    return rows


def run(print_fn=print, repeat=2000, batches=40):
    """Print the goal rows (`goal_rows`), then a table of microseconds per pose (rows:
    estimators, columns: n). Returns {"goals": goal_rows' figures, "table": [(name, n, us)]}."""
    goals = goal_rows(print_fn, batches=batches)
    rows = measure(repeat)
    names = list(dict.fromkeys(r[0] for r in rows))
    table = {(r[0], r[1]): r[2] for r in rows}
    print_fn(f"microseconds per pose (mean of {repeat} calls)")
    print_fn(f"{'estimator':42s}" + "".join(f"{'n=' + str(n):>10s}" for n in SIZES))
    for name in names:
        print_fn(
            f"{name:42s}"
            + "".join(
                f"{table[(name, n)]:10.2f}" if (name, n) in table else f"{'-':>10s}" for n in SIZES
            )
        )
    return {"goals": goals, "table": rows}


if __name__ == "__main__":
    run()
