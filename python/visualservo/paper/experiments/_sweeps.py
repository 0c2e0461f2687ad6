"""Sweeps: sensitivity of the experiments to what the paper does not give."""

from __future__ import annotations

import math
from dataclasses import replace
from typing import NamedTuple

import numpy as np

from ... import _core as core
from ... import paper, targets
from ..._statuses import status_counts, status_text, wilson_interval
from .._setups import (
    INFEASIBLE,
    MONOCULAR_SCHEMES,
    STEREO_RUNS,
    TASKS,
    MonocularSetup,
    StereoSetup,
    desired_border_distance,
)
from .._stereo_motion import stereo_candidates

SWEEP_VALUES = {
    "focal_px": (
        250.0,
        300.0,
        350.0,
        400.0,
        450.0,
        475.0,
        500.0,
        525.0,
        550.0,
        600.0,
        700.0,
        800.0,
    ),
    "edge_m": (0.04, 0.06, 0.08, 0.10, 0.12, 0.14, 0.16, 0.20),
    "travel_m": (0.20, 0.24, 0.26, 0.28, 0.30, 0.31, 0.32, 0.33, 0.35, 0.40, 0.60, 1.00),
    "delay": (0.0, 1.0),
}
SWEEP_LABELS = {
    "focal_px": "focal length (px), 640 x 480 image",
    "edge_m": "tetrahedron edge (m)",
    "travel_m": "gantry travel +- (m)",
    "delay": "measurement delay (control steps of 0.04 s)",
}


def _spread(values, applies=None):
    """Median, 25th and 75th percentiles of the values where `applies` (all by default), or
    (None, None, None) when there are none (docs/conventions.md, "Missing measurements")."""
    v = np.asarray(values, dtype=float)
    if applies is not None:
        v = v[np.asarray(applies, dtype=bool)]
    if v.size == 0:
        return (None, None, None)
    q25, q50, q75 = np.percentile(v, [25, 50, 75])
    return (float(q50), float(q25), float(q75))


def _applies(out: dict, field: str) -> np.ndarray:
    """Where the simulate_many metric `field` applies (its has_<field>; every run otherwise)."""
    return np.asarray(out.get("has_" + field, np.ones(len(out["status"]), bool)), dtype=bool)


#: Metrics of a sweep row: (row key, simulate_many field). Medians and interquartile ranges are
#: over the converged seeds only: a failed run's path stops short, so its ratio means nothing.
SWEEP_METRICS = (
    ("min_border_distance_px", "min_border_distance"),
    ("path_ratio", "path_ratio"),
    ("max_pixel_excursion_px", "max_pixel_excursion"),
    ("min_joint_limit_distance", "min_joint_limit_distance"),
)


class CellRuns(NamedTuple):
    """The runs of one sweep cell (see run_cell)."""

    out: dict  #: simulate_many's columns
    ok: np.ndarray  #: converged, per seed
    counts: dict  #: runs per status
    low: float  #: Wilson interval of the converged fraction
    high: float

    @property
    def status(self) -> str:
        """The most frequent status."""
        return max(self.counts, key=self.counts.get)


def run_cell(scheme, target, cTo, cdTo, seeds, threads, cell) -> CellRuns:
    """One cell of a sweep: a run of `scheme` from cTo to cdTo per seed, under the cell's setup
    options (``cell.kwargs()``), on `threads` threads, with its status counts and interval."""
    out = core.simulate_many(
        scheme,
        target,
        [cTo] * len(seeds),
        [cdTo],
        seeds=list(seeds),
        threads=threads,
        **cell.kwargs(),
    )
    statuses = list(out["status"])
    ok = np.asarray(out["converged"], dtype=bool)
    low, high = wilson_interval(int(ok.sum()), len(ok))
    return CellRuns(out, ok, status_counts(statuses), low, high)


def _quick_values(values):
    picked = list(values[::3])
    if picked[-1] != values[-1]:
        picked.append(values[-1])
    return tuple(picked)


def sweep(
    experiment: str,
    parameter: str,
    values,
    seeds=(1, 2, 3, 4),
    setup: MonocularSetup | None = None,
    schemes=None,
    threads: int = 0,
) -> list:
    """Sensitivity of a monocular experiment to one unknown, over noise seeds.

    Parameters
    ----------
    experiment : {'pixels_and_depth', 'object_pose'}
    parameter : {'focal_px', 'edge_m', 'travel_m', 'delay'} or any numeric field of MonocularSetup
    values : sequence of float
    seeds : sequence of int
        Pixel-noise seeds; each (value, scheme) cell runs once per seed via simulate_many.
    setup : MonocularSetup, optional
        The other parameters (default: the documented defaults).
    schemes : sequence of str, optional
        Default: the experiment's schemes.

    Returns
    -------
    list of dict
        One row per (value, scheme): the value, the scheme, ``converged`` (fraction of seeds)
        with ``runs`` and its Wilson 95 % interval ``converged_low`` / ``converged_high``,
        ``status`` (the most frequent one, or 'infeasible' when the desired view does not hold
        the target), ``statuses`` ('status:count' joined by '|'), the desired view's border
        distance (px), and, over the converged seeds only (None when none converged or the
        metric does not apply), the medians of min_border_distance_px, path_ratio,
        max_pixel_excursion_px, min_joint_limit_distance and time_s, each metric with its
        interquartile range (``<metric>_q25``, ``<metric>_q75``).
        ``failed_min_joint_limit_distance`` is the median closest approach to a joint limit of
        the failed seeds (None when none failed or without joint limits). Never NaN or inf.
    """
    base = setup or MonocularSetup()
    schemes = tuple(schemes or MONOCULAR_SCHEMES[experiment])
    cTo, cdTo = TASKS[experiment]
    rows = []
    for value in values:
        cell = replace(base, **{parameter: value})
        target = cell.target()
        border = desired_border_distance(target, cdTo, cell.camera())
        for scheme in schemes:
            row = {
                "experiment": experiment,
                "parameter": parameter,
                "value": float(value),
                "scheme": scheme,
                "desired_border_px": border,
            }
            if border is None or border < 0:
                row.update(
                    converged=0.0,
                    runs=0,
                    converged_low=None,
                    converged_high=None,
                    status=INFEASIBLE,
                    statuses=INFEASIBLE,
                    time_s=None,
                    failed_min_joint_limit_distance=None,
                )
                for key, _ in SWEEP_METRICS:
                    row.update({key: None, f"{key}_q25": None, f"{key}_q75": None})
                rows.append(row)
                continue
            runs = run_cell(scheme, target, cTo, cdTo, seeds, threads, cell)
            out, ok = runs.out, runs.ok
            row.update(
                converged=float(np.mean(ok)),
                runs=len(ok),
                converged_low=runs.low,
                converged_high=runs.high,
                status=runs.status,
                statuses=status_text(runs.counts),
                time_s=_spread(np.asarray(out["time_to_converge"])[ok])[0],
                failed_min_joint_limit_distance=_spread(
                    np.asarray(out["min_joint_limit_distance"])[~ok],
                    _applies(out, "min_joint_limit_distance")[~ok],
                )[0],
            )
            for key, field in SWEEP_METRICS:
                median, q25, q75 = _spread(np.asarray(out[field])[ok], _applies(out, field)[ok])
                row.update({key: median, f"{key}_q25": q25, f"{key}_q75": q75})
            rows.append(row)
    return rows


def sweep_stereo_motions(
    setup: StereoSetup | None = None, count: int = 12, seeds=(3,), threads: int = 0
) -> list:
    """Sensitivity of the stereo experiment to our reading of the motion.

    Runs every STEREO_RUNS entry on the `count` best candidates of `stereo_candidates` (all of
    the paper's size: 80.6 deg, 250 mm). Returns one row per (candidate, run label): the
    candidate's rank, initial border distance and tilt of its axis from the optical axis, the
    status and the metrics of the run (first seed) and the fraction of seeds converged.
    """
    setup = setup or StereoSetup()
    chosen = stereo_candidates(setup)[:count]
    square = targets.square(paper.STEREO_SQUARE_SIDE_M, center=True)
    cdTo = core.pose([0.0, 0.0, setup.desired_depth_m], [0.0, 0.0, 0.0])
    rows = []
    for label, scheme, gain in STEREO_RUNS:
        starts = [c[3] for c in chosen for _ in seeds]
        run_seeds = [s for _ in chosen for s in seeds]
        out = core.simulate_many(
            scheme, square, starts, [cdTo], seeds=run_seeds, threads=threads, **setup.kwargs(gain)
        )
        for k, c in enumerate(chosen):
            sl = slice(k * len(seeds), (k + 1) * len(seeds))
            ok = np.asarray(out["converged"][sl], dtype=bool)
            statuses = list(out["status"][sl])
            counts = status_counts(statuses)
            low, high = wilson_interval(int(ok.sum()), len(ok))
            rows.append(
                {
                    "experiment": "stereo",
                    "parameter": "motion_rank",
                    "value": k,
                    "scheme": label,
                    "initial_border_px": c[0],
                    "tilt_deg": math.degrees(math.acos(min(1.0, abs(c[1][2])))),
                    "converged": float(np.mean(ok)),
                    "runs": len(ok),
                    "converged_low": low,
                    "converged_high": high,
                    "status": max(counts, key=counts.get),
                    "statuses": status_text(counts),
                    "path_ratio": _spread(
                        np.asarray(out["path_ratio"][sl])[ok], _applies(out, "path_ratio")[sl][ok]
                    )[0],
                    "min_border_distance_px": _spread(
                        out["min_border_distance"][sl], _applies(out, "min_border_distance")[sl]
                    )[0],
                    "min_joint_limit_distance": _spread(
                        out["min_joint_limit_distance"][sl],
                        _applies(out, "min_joint_limit_distance")[sl],
                    )[0],
                }
            )
    return rows
