"""The campaign's figures: one per perturbation, success rate and median metric against the
level."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from .._extras import require
from ..palette import scheme_color, scheme_marker

#: Units of the metrics in the figures' labels.
_METRIC_UNITS = {
    "path_length": "m",
    "straight_distance": "m",
    "path_ratio": "1",
    "max_pixel_excursion": "px",
    "min_border_distance": "px",
    "min_joint_limit_distance": "fraction of range",
    "time_to_converge": "s",
    "final_translation_error": "m",
    "final_rotation_error": "rad",
}


def plot(
    summary,
    out_dir,
    metric: str = "time_to_converge",
    prefix: str = "perturbation",
    units: dict | None = None,
) -> list:
    """One figure per perturbation: success rate (top) and median `metric` of the converged
    runs (bottom) against the level, a column per task, a line per scheme (colours and markers
    of `visualservo.palette`, small horizontal offsets so that equal curves stay visible), bands
    for the 95% intervals, the legend outside the axes. PNG and SVG; returns the file names
    written to `out_dir`. `units`: {perturbation name: unit of its level} (e.g. from the
    campaign's kinds, `PERTURBATIONS`).

    Parameters
    ----------
    summary : pandas.DataFrame
        The table of `summarize` (its rate, rate_low, rate_high and ``{metric}_*`` columns).
    out_dir : str or os.PathLike
        Directory of the figures (created if missing).
    metric : str, default "time_to_converge"
        The metric whose median is plotted (the one `summary` was made with).
    prefix : str, default "perturbation"
        Start of the file names, ``{prefix}_{perturbation name}.png`` and ``.svg``.
    units : dict, optional
        {perturbation name: unit of its level}, shown on the level axis.
    """
    matplotlib = require("matplotlib")

    matplotlib.use("Agg")
    plt = require("matplotlib.pyplot")

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    units = units or {}
    metric_unit = _METRIC_UNITS.get(metric, "")
    files = []
    for name, p in summary.groupby("perturbation", sort=False):
        tasks = list(dict.fromkeys(p["task"]))
        schemes = list(dict.fromkeys(p["scheme"]))
        fig, axes = plt.subplots(
            2,
            len(tasks),
            figsize=(3.8 * len(tasks) + 1.8, 5.6),
            squeeze=False,
            sharex="col",
            layout="constrained",
        )
        levels = np.sort(p["level"].unique().astype(np.float64))
        spread = float(np.ptp(levels)) if len(levels) > 1 else 1.0
        labelled = set()
        for c, task in enumerate(tasks):
            for scheme, s in p[p["task"] == task].groupby("scheme", sort=False):
                s = s.sort_values("level")
                shift = 0.012 * spread * (schemes.index(scheme) - (len(schemes) - 1) / 2)
                x = s["level"].to_numpy(dtype=np.float64) + shift
                colour, marker = scheme_color(scheme), scheme_marker(scheme)
                style = dict(color=colour, marker=marker, ms=4, lw=1.2, mfc="none")
                label = None if scheme in labelled else scheme
                labelled.add(scheme)
                axes[0][c].plot(x, s["rate"], label=label, **style)
                axes[0][c].fill_between(
                    x, s["rate_low"], s["rate_high"], color=colour, alpha=0.15, lw=0
                )
                ok = s[f"{metric}_median"].notna().to_numpy(dtype=bool)
                med = s[f"{metric}_median"][ok].to_numpy(dtype=np.float64)
                axes[1][c].plot(x[ok], med, **style)
                axes[1][c].fill_between(
                    x[ok],
                    s[f"{metric}_low"][ok].to_numpy(dtype=np.float64),
                    s[f"{metric}_high"][ok].to_numpy(dtype=np.float64),
                    color=colour,
                    alpha=0.15,
                    lw=0,
                )
            axes[0][c].set_title(str(task), fontsize=10)
            axes[0][c].set_ylim(-0.04, 1.04)
            unit = units.get(name, "")
            axes[1][c].set_xlabel(f"{_readable(name)} ({unit or 1})")
        axes[0][0].set_ylabel("success rate (1)\nWilson 95% band")
        axes[1][0].set_ylabel(f"median {metric.replace('_', ' ')} ({metric_unit})\nconverged runs")
        fig.legend(loc="outside right upper", fontsize=8, title="scheme", title_fontsize=8)
        fig.suptitle(f"perturbation: {_readable(name)}", fontsize=11)
        stem = f"{prefix}_{re.sub(r'[^A-Za-z0-9_]+', '_', name)}"
        for ext in ("png", "svg"):
            fig.savefig(out / f"{stem}.{ext}", dpi=130 if ext == "png" else None)
            files.append(f"{stem}.{ext}")
        plt.close(fig)
    return files


def _readable(name: str) -> str:
    """An identifier as words for a figure ('hand_eye_rotation' -> 'hand-eye rotation')."""
    return str(name).replace("hand_eye", "hand-eye").replace("_", " ")
