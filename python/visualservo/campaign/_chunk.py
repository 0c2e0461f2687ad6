"""The runs of one chunk: one `simulate_many` call, or one run at a time when a run cannot be
set up, as the columns of the campaign's rows."""

from __future__ import annotations

import numpy as np

from .. import _core as core
from .. import tasks as _tasks
from ._columns import METRICS, _nullable
from ._sampling import _keys


def run_chunk(campaign, group: int, start: int, stop: int, threads: int = 0) -> dict:
    """What `Campaign.run_chunk` does: the rows of seeds [start, stop) of `campaign`'s `group`
    (a campaign's initial poses and perturbed keywords, its own methods, so that a test can
    replace them)."""
    s, t, p, level_index = campaign.groups[group]
    scheme = campaign.schemes[s]
    task = campaign.tasks[t]
    perturbation = campaign.perturbations[p]
    level = perturbation.levels[level_index]
    indices = np.arange(start, stop, dtype=np.int64)
    count = len(indices)
    base_scheme, _ = _tasks.parse_scheme(scheme)
    noise_seeds = (_keys(campaign.seed, "noise", indices) >> np.uint64(1)).tolist()
    errors = [""] * count
    try:
        starts = campaign.initial_poses(t, indices)
        kwargs, overrides = campaign._perturbed(scheme, task, perturbation, level, indices)
    except ValueError as error:
        starts, kwargs, overrides = None, None, None
        errors = [str(error)] * count
    out = None
    if starts is not None:
        try:
            out = core.simulate_many(
                base_scheme,
                task.base.target,
                starts,
                [task.base.cdTo],
                seeds=noise_seeds,
                threads=threads,
                overrides=overrides,
                **kwargs,
            )
        except ValueError:
            out = None
    if out is None:  # one run at a time: the failing ones become rows with their status
        rows = []
        for k in range(count):
            try:
                if starts is None:
                    raise ValueError(errors[k])
                rows.append(
                    core.simulate_many(
                        base_scheme,
                        task.base.target,
                        [starts[k]],
                        [task.base.cdTo],
                        seeds=[noise_seeds[k]],
                        threads=1,
                        overrides=None if overrides is None else [overrides[k]],
                        **kwargs,
                    )
                )
            except ValueError as error:
                errors[k] = str(error)
                rows.append(None)
        out = {
            "status": [r["status"][0] if r else "invalid_setup" for r in rows],
            "converged": np.array([bool(r["converged"][0]) if r else False for r in rows]),
            "iterations": np.array([int(r["iterations"][0]) if r else 0 for r in rows]),
        }
        for m in METRICS:
            out[m] = np.array([float(r[m][0]) if r else 0.0 for r in rows])
            applies = [bool(r.get("has_" + m, [True])[0]) if r else False for r in rows]
            out["has_" + m] = np.array(applies, dtype=bool)
    columns = {
        "run": group * campaign.seeds + indices,
        "scheme": [scheme] * count,
        "task": [task.name] * count,
        "perturbation": [perturbation.name] * count,
        "level": np.full(count, level),
        "seed_index": indices,
        "status": list(out["status"]),
        "converged": np.asarray(out["converged"], dtype=bool),
        "iterations": np.asarray(out["iterations"], dtype=np.int64),
    }
    for m in METRICS:
        values = np.asarray(out[m], dtype=np.float64)
        applies = np.asarray(out.get("has_" + m, np.ones(count, dtype=bool)), dtype=bool)
        columns[m] = _nullable(values, applies)
    columns["error"] = errors
    return columns
