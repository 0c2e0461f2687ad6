"""The pieces every section of report.md uses: number formats, tables, ranges, status lines."""

from __future__ import annotations

import math

import numpy as np

from ... import _core as core
from .._setups import MONOCULAR_SCHEMES


def _fmt(x, digits=2) -> str:
    if isinstance(x, str):
        return x
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "-"
    if isinstance(x, float) and math.isinf(x):
        return "inf" if x > 0 else "-inf"
    if isinstance(x, float):
        return f"{x:.{digits}f}"
    return str(x)


def _and(names) -> str:
    """'a', 'a and b', 'a, b and c'."""
    names = list(names)
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + " and " + names[-1]


def _task_geometry(cTo, cdTo) -> dict:
    """Distances (m) of the camera to the target at start and goal, the camera's move (m) and
    rotation (deg) between them."""
    cTo, cdTo = np.asarray(cTo), np.asarray(cdTo)
    cdTc = cdTo @ core.inverse(cTo)
    return {
        "start_distance_m": float(np.linalg.norm(cTo[:3, 3])),
        "goal_distance_m": float(np.linalg.norm(cdTo[:3, 3])),
        "move_m": float(np.linalg.norm(cdTc[:3, 3])),
        "rotation_deg": float(np.degrees(np.linalg.norm(core.thetau(cdTc[:3, :3])))),
    }


def _markdown_table(rows: list, columns: list) -> str:
    lines = ["| " + " | ".join(columns) + " |", "|" + "---|" * len(columns)]
    for r in rows:
        lines.append("| " + " | ".join(_fmt(r.get(c)) for c in columns) + " |")
    return "\n".join(lines)


def _ranges(values, mask) -> str:
    """The swept values where mask holds, as contiguous ranges ('0.2-0.3, 0.6')."""
    parts, run = [], []
    for v, m in zip(values, mask):
        if m:
            run.append(v)
        elif run:
            parts.append(run)
            run = []
    if run:
        parts.append(run)
    if not parts:
        return "nowhere in the swept range"
    return ", ".join(f"{p[0]:g}" if len(p) == 1 else f"{p[0]:g} to {p[-1]:g}" for p in parts)


def _where(rows, scheme, predicate) -> str:
    sel = [r for r in rows if r["scheme"] == scheme]
    return _ranges([r["value"] for r in sel], [predicate(r) for r in sel])


def _status_line(summary: list, experiment: str) -> str:
    parts = []
    for r in summary:
        if r["experiment"] != experiment:
            continue
        if r["status"] == "converged":
            text = (
                f"{r['scheme']} converged in {_fmt(r['time_s'], 1)} s (path ratio "
                f"{_fmt(r['path_ratio'])}, closest to border "
                f"{_fmt(r['min_border_distance_px'], 1)} px, "
            )
        else:
            # A failed run's path stops short: its path ratio is not compared (kept apart).
            text = (
                f"{r['scheme']} ended {r['status']} after {_fmt(r['time_s'], 1)} s (failed: "
                f"path ratio not compared; closest to border "
                f"{_fmt(r['min_border_distance_px'], 1)} px, "
            )
        if r["max_translation_joint_m"] is None:
            text += f"closest to a joint limit {_fmt(r['min_joint_limit_distance'], 3)} of range)"
        else:
            text += f"max |q_xyz| {_fmt(r['max_translation_joint_m'], 3)} m)"
        parts.append(text)
    return ", ".join(parts)


def _two_and_half_d_line(by: dict, experiment: str) -> list:
    """The 2 1/2 D row of an experiment against the paper's schemes (not in the paper's tables)."""
    r = by.get((experiment, "2.5d"))
    if r is None:
        return []
    others = {
        s: by[(experiment, s)] for s in MONOCULAR_SCHEMES[experiment] if (experiment, s) in by
    }
    done = {s: o for s, o in others.items() if o["status"] == "converged"}
    text = (
        "**2 1/2 D visual servoing** (Malis, Chaumette and Boudet 1999; not in the paper's "
        "tables, run on the same gantry with the same POSIT sensing): "
        f"{r['status']}"
    )
    if r["status"] == "converged":
        text += (
            f" in {_fmt(r['time_s'], 1)} s, camera path ratio {_fmt(r['path_ratio'])} "
            f"(the paper's converged schemes: "
            + ", ".join(f"{s} {_fmt(o['path_ratio'])}" for s, o in done.items())
            + f"), closest approach to the border {_fmt(r['min_border_distance_px'], 1)} px, "
            f"object origin within {_fmt(r['origin_image_deviation_px'], 1)} px of a straight "
            "image line (its reference point, the object origin, moves on a straight image "
            "line in continuous time)."
        )
    else:
        text += "."
    return [text, ""]


def _with_iqr(row: dict) -> dict:
    """A sweep row with each median metric shown as 'median [q25, q75]'."""
    out = dict(row)
    for key in ("min_border_distance_px", "path_ratio", "min_joint_limit_distance"):
        median = row.get(key)
        if median is None or (isinstance(median, float) and math.isnan(median)):
            continue
        q25, q75 = row.get(f"{key}_q25"), row.get(f"{key}_q75")
        if q25 is None or q75 is None:
            continue
        out[key] = f"{_fmt(median)} [{_fmt(q25)}, {_fmt(q75)}]"
    return out


def _image_sensing_block(by: dict, experiment: str, image_experiment: str) -> list:
    """The experiment's runs on projected points beside the same runs with image sensing
    (rendered dots, detected and tracked; summary rows `image_experiment`)."""
    schemes = [s for (e, s) in by if e == image_experiment]
    if not schemes:
        return []
    rows = []
    for s in schemes:
        g, i = by.get((experiment, s)), by[(image_experiment, s)]
        row = {"scheme": s}
        for key, r in (("points", g), ("image", i)):
            if r is None:
                continue
            row[f"{key}: status"] = r["status"]
            row[f"{key}: time (s)"] = _fmt(r["time_s"], 1)
            row[f"{key}: path ratio"] = _fmt(r["path_ratio"]) if r["status"] == "converged" else "-"
        rows.append(row)
    same = sum(
        by.get((experiment, s), {}).get("status") == by[(image_experiment, s)]["status"]
        for s in schemes
    )
    return [
        f"**Image sensing beside the geometric runs** (rows `{image_experiment}` of "
        "`summary.csv`): the same runs with the target's dots rendered, detected and tracked "
        '(`simulate(..., sensing="image")`: sub-pixel dot centroids, no added noise nor '
        f"quantization). The outcome is the same for {same} of {len(schemes)} schemes.",
        "",
        _markdown_table(
            rows,
            [
                "scheme",
                "points: status",
                "points: time (s)",
                "points: path ratio",
                "image: status",
                "image: time (s)",
                "image: path ratio",
            ],
        ),
        "",
    ]
