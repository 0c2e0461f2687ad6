"""The sensitivity part of report.md's sections 1 and 3: sentences and tables of the sweeps."""

from __future__ import annotations

from .._setups import INFEASIBLE
from ._report_text import _fmt, _markdown_table, _where, _with_iqr
from ._sweeps import SWEEP_LABELS


def _sweep_block(sweeps: dict, experiment: str, figures: dict) -> list:
    lines = []
    if not sweeps:
        return lines
    lines += ["### Sensitivity", ""]
    lines += _sweep_sentences(sweeps, experiment)
    if "delay" in sweeps:
        lines += ["", _delay_sentence(sweeps["delay"])]
    lines += [
        "",
        "In the tables, `statuses` counts the seeds' outcomes and `converged` is the fraction "
        "converged with its Wilson 95 % interval (`converged_low`, `converged_high`); the "
        "border distance, path ratio and joint margin are medians over the converged seeds "
        "only ('-' when none converged: a failed run's path stops short and its ratio means "
        "nothing); `failed_min_joint_limit_distance` is the failed seeds' median closest "
        "approach to a joint limit, kept apart ('-' when none failed); each median is "
        "followed by its interquartile range over the same seeds, [25th, 75th percentile], "
        "drawn as bands in the figures.",
    ]
    lines.append("")
    for parameter, rows in sweeps.items():
        name = f"sweep_{experiment}_{parameter}"
        lines += [
            f"![{name}]({name}.png)",
            "",
            _markdown_table(
                [_with_iqr(r) for r in rows],
                [
                    "value",
                    "scheme",
                    "statuses",
                    "converged",
                    "converged_low",
                    "converged_high",
                    "min_border_distance_px",
                    "path_ratio",
                    "min_joint_limit_distance",
                    "failed_min_joint_limit_distance",
                    "desired_border_px",
                ],
            ),
            "",
        ]
    return lines


def _sweep_sentences(sweeps: dict, experiment: str) -> list:
    out = []
    for parameter, rows in sweeps.items():
        label = SWEEP_LABELS[parameter]
        feasible = _where(rows, rows[0]["scheme"], lambda r: r["status"] != INFEASIBLE)
        parts = [
            f"Over {label} the task is feasible (whole target in the desired view) at {feasible}"
        ]
        for scheme in dict.fromkeys(r["scheme"] for r in rows):
            conv = _where(rows, scheme, lambda r: r["converged"] == 1.0)
            fails = {}
            for r in rows:
                if r["scheme"] == scheme and r["status"] not in ("converged", INFEASIBLE):
                    fails.setdefault(r["status"], []).append(f"{r['value']:g}")
            text = f"{scheme} converges for every seed at {conv}"
            partial = [
                f"{r['value']:g} ({r['converged'] * r['runs']:.0f} of {r['runs']})"
                for r in rows
                if r["scheme"] == scheme and 0.0 < r["converged"] < 1.0
            ]
            if partial:
                text += ", on part of the seeds at " + ", ".join(partial)
            if fails:
                text += " and most often ends " + "; ".join(
                    f"'{s}' at {', '.join(v)}" for s, v in fails.items()
                )
            parts.append(text)
        out.append("; ".join(parts) + ".")
    return out


def _delay_sentence(rows: list) -> str:
    """What one control step of measurement delay changes, per scheme (the paper's platform
    has latency; the other sections run without it)."""
    cell = {(r["scheme"], r["value"]): r for r in rows}
    parts = []
    for scheme in dict.fromkeys(r["scheme"] for r in rows):
        a, b = cell.get((scheme, 0.0)), cell.get((scheme, 1.0))
        if a is None or b is None:
            continue
        parts.append(
            f"{scheme} converges on {b['converged'] * b['runs']:.0f} of {b['runs']} seeds "
            f"(without delay {a['converged'] * a['runs']:.0f} of {a['runs']}), path ratio "
            f"{_fmt(a['path_ratio'])} -> {_fmt(b['path_ratio'])}, time {_fmt(a['time_s'], 1)} "
            f"-> {_fmt(b['time_s'], 1)} s"
        )
    return (
        "**Loop delay.** With the pixels one control step (0.04 s) late: "
        + "; ".join(parts)
        + " (medians over the converged seeds; `sweep_<experiment>_delay.csv`)."
    )
