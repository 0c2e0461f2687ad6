"""Statistics of a campaign's runs: success rates with Wilson intervals, medians with bootstrap
intervals."""

from __future__ import annotations

import numpy as np

from .. import _checks
from .._extras import require
from .._statuses import status_counts, status_text, wilson_interval


def bootstrap_median(values, resamples: int = 2000, level: float = 0.95, seed: int = 0) -> tuple:
    """(median, low, high): the median and its percentile bootstrap interval (seeded).

    Missing values (None, pandas <NA>: a metric that does not apply to a run) and non-finite
    ones are left out (``len`` of what is left is the count of the statistic); with none left
    the result is (None, None, None), never NaN or inf (docs/conventions.md, "Missing
    measurements and metrics that do not apply").

    Parameters
    ----------
    values : array_like or pandas.Series, shape (n,)
        The sample, in the metric's own unit (e.g. seconds); None, <NA>, NaN and inf are left
        out.
    resamples : int, default 2000
        Number of bootstrap resamples, in [1, 10**7].
    level : float, default 0.95
        Confidence level of the interval, in (0, 1].
    seed : int, default 0
        Non-negative seed of the resampling generator (same seed, same interval).
    """
    if hasattr(values, "dropna"):  # a pandas Series or array: <NA> left out
        values = values.dropna().to_numpy(dtype=np.float64)
    elif isinstance(values, (list, tuple)):
        values = [v for v in values if v is not None]
    x = _checks.real_array(values, "values", (None,), finite=False)
    resamples = _checks.integer(resamples, "resamples", minimum=1, maximum=10**7)
    level = _checks.real_number(level, "level", minimum=0.0, strict=True, maximum=1.0)
    seed = _checks.integer(seed, "seed", minimum=0)
    x = x[np.isfinite(x)]
    if x.size == 0:
        return (None, None, None)
    rng = np.random.default_rng(seed)
    medians = np.empty(resamples)
    block = max(1, 2_000_000 // x.size)
    for first in range(0, resamples, block):
        count = min(block, resamples - first)
        picks = rng.integers(0, x.size, size=(count, x.size))
        medians[first : first + count] = np.median(x[picks], axis=1)
    alpha = (1 - level) / 2
    low, high = np.quantile(medians, [alpha, 1 - alpha])
    return (float(np.median(x)), float(low), float(high))


def summarize(frame, metric: str = "time_to_converge", resamples: int = 2000):
    """Per (scheme, task, perturbation, level): runs, successes, rate with its Wilson 95%
    interval, and the median of `metric` over the converged runs with a bootstrap 95% interval.

    Parameters
    ----------
    frame : pandas.DataFrame
        One row per run, with columns scheme, task, perturbation, level, converged (bool),
        status and `metric` (the runs table of a campaign).
    metric : str, default "time_to_converge"
        Column whose median (over the converged runs) is summarized.
    resamples : int, default 2000
        Bootstrap resamples of each median's interval (`bootstrap_median`).

    Returns
    -------
    pandas.DataFrame
        Columns scheme, task, perturbation, level, runs, converged, rate, rate_low, rate_high,
        ``{metric}_count`` (the converged runs to which `metric` applies: those of the median),
        ``{metric}_median``, ``{metric}_low``, ``{metric}_high`` (pandas "Float64", <NA> when
        the count is 0), statuses (e.g. "converged:95, left_field_of_view:5",
        `status_counts` / `status_text`).
    """
    pd = require("pandas")

    rows = []
    keys = ["scheme", "task", "perturbation", "level"]
    for n_group, (key, g) in enumerate(frame.groupby(keys, sort=False)):
        n = len(g)
        k = int(g["converged"].sum())
        low, high = wilson_interval(k, n)
        used = g.loc[g["converged"], metric].dropna()
        med = bootstrap_median(used, resamples, seed=n_group)
        rows.append(
            dict(
                zip(keys, key),
                runs=n,
                converged=k,
                rate=k / n if n else 0.0,
                rate_low=low,
                rate_high=high,
                **{
                    f"{metric}_count": len(used),
                    f"{metric}_median": med[0],
                    f"{metric}_low": med[1],
                    f"{metric}_high": med[2],
                },
                statuses=status_text(status_counts(g["status"]), separator=", "),
            )
        )
    summary = pd.DataFrame(rows)
    for c in (f"{metric}_median", f"{metric}_low", f"{metric}_high"):
        if c in summary:
            summary[c] = pd.array(summary[c].tolist(), dtype="Float64")
    return summary
