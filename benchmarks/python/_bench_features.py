"""Benchmark rows of the line, ellipse, polar, partitioned, moment and photometric families
(printed by bench.py).

The control path of every scheme of ``Scheme`` (lines and ellipses included: 4 points give 2
lines and 1 ellipse) is timed in C++ by ``visualservo._bench.control_iteration_us``; here: each
family against 4-point image points (the median of ratios measured side by side, the
issue's goal at most 1.3 x) and photometric servoing on 160 x 120 images (the issue's goal at
least 200 iterations per second).
"""

from __future__ import annotations

import statistics
import time

from visualservo import _core as core

try:  # benchmarks/ (C++ timings): built in a build tree next to _core, never installed
    from visualservo import _bench
except ImportError:
    _bench = None

FAMILIES = ("polar", "partitioned", "moments", "lines", "ellipses")
GOAL_RATIO = 1.3
GOAL_PHOTOMETRIC_RATE = 200.0


def control_ratios(rounds: int = 41, iterations: int = 4000) -> dict:
    """Control-path cost (C++, 4 points: 2 lines, 1 ellipse) of each of these families over that
    of 4-point image points: the median over `rounds` of the ratio measured side by side,
    image points, the family twice, image points again (a few milliseconds), so that both
    sides of each ratio see the same state of the machine. On a shared virtual machine whose
    speed drifts by 20-40 % from second to second, best-of-n figures taken seconds apart moved
    such a ratio by +-0.1 from run to run; these medians move by about 0.01. Empty without the
    C++ harness (an installed wheel)."""
    if _bench is None:
        return {}
    ratios: dict = {name: [] for name in FAMILIES}
    for _ in range(rounds):
        for name in FAMILIES:
            before = _bench.control_iteration_us("ibvs", 4, iterations)
            family = _bench.control_iteration_us(name, 4, iterations)
            family += _bench.control_iteration_us(name, 4, iterations)
            after = _bench.control_iteration_us("ibvs", 4, iterations)
            ratios[name].append(family / (before + after))
    return {name: statistics.median(values) for name, values in ratios.items()}


def photometric_rates(repeats: int = 5) -> dict:
    """Microseconds per photometric iteration on 160 x 120 (best of `repeats`): the C++ figures
    of benchmarks/ when built, else a whole ``simulate_photometric`` run timed from Python."""
    if _bench is not None:
        return {
            name: min(_bench.photometric_iteration_us(name, 300) for _ in range(repeats))
            for name in _bench.photometric_names()
        }
    from visualservo import photometric

    camera, plane, cdTo = photometric.camera(), photometric.plane(), photometric.desired_pose()
    cTo = photometric.displaced(cdTo, [0.01, -0.01, 0.02], [0.0, 0.0, 0.02])
    # Tolerances that no run meets (they must be > 0): every run takes its 200 iterations.
    kwargs = dict(max_iterations=200, tolerance_translation=1e-300, tolerance_rotation=1e-300)
    kwargs["record_history"] = False
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        result = core.simulate_photometric(camera, plane, cTo, cdTo, **kwargs)
        best = min(best, (time.perf_counter() - start) / max(1, result.iterations))
    return {"simulate_photometric (Python call)": 1e6 * best}


def run(print_fn=print) -> dict:
    """Print and return the rows: family ratios and photometric rates."""
    figures: dict = {}
    ratios = control_ratios()
    if ratios:
        print_fn(
            "\nLines, ellipses, polar, partitioned, moments: control path against 4-point image "
            "points (C++)"
        )
    for name, ratio in ratios.items():
        figures[f"control_ratio/{name}"] = ratio
        verdict = "within" if ratio <= GOAL_RATIO else "above"
        print_fn(
            f"  {name}: {ratio:.2f} x image points at 4 points, median of 41 side-by-side ratios "
            f"({verdict} the goal of {GOAL_RATIO} x)"
        )
    print_fn("\nPhotometric servoing on 160 x 120 (Collewet and Marchand 2011)")
    for name, us in photometric_rates().items():
        figures[f"photometric_us/{name}"] = us
        print_fn(f"  {name:<36}{us:>9.1f} us  {1e6 / us:>8.0f} iterations/s")
    print_fn(f"  (the issue's bound: >= {GOAL_PHOTOMETRIC_RATE:.0f} iterations/s)")
    return figures
