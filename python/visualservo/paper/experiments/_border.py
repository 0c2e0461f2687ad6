"""The border statement of Table 1: "the object moves towards the border of the image".

Section 4.1 calls the Table 1 task difficult (after Malis, Chaumette and Boudet 1999) because
"the displacement is important and the object moves towards the border of the image". With the
documented defaults (500 px, 10 cm tetrahedron) the target stays far from the border. This
module measures, on the Table 1 task, how near each scheme brings the target to the border
and how much nearer than the start and desired views themselves (a scheme whose image path
bulges outwards *moves the object towards the border*; one that stays within the two views
does not), over focal length and target size, with PBVS (its image path is not controlled)
next to the paper's three schemes.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from ... import _core as core
from ..._extras import require
from .._setups import INFEASIBLE, TASKS, MonocularSetup, desired_border_distance
from ._figures import _in_view, _save
from ._sweeps import SWEEP_LABELS, _applies, _spread, run_cell, status_text

#: Schemes of the border sweep: the paper's three of Table 1, then PBVS and the pose in F_p.
BORDER_SCHEMES = ("ibvs", "ibvs_depth", "points3d", "pbvs", "pose_fp")
#: Swept values: focal length (px, 640 x 480 image) up to where the desired view reaches the
#: border, and tetrahedron edge (m) up to where the start view does.
BORDER_VALUES = {
    "focal_px": (500.0, 750.0, 1000.0, 1100.0, 1200.0, 1400.0, 1600.0, 1800.0, 2000.0),
    "edge_m": (0.1, 0.2, 0.3, 0.35, 0.4, 0.45),
}


def view_geometry(target, cTo, camera) -> dict:
    """Border distance (px) of the target's image and the angle (deg) of its centroid from
    the optical axis, for the object pose `cTo` in the camera."""
    points = core.transform_points(cTo, target)
    centroid = points.mean(axis=0)
    border = (
        None  # no image: a point at or behind the camera (docs/conventions.md)
        if np.any(points[:, 2] <= 0)
        else float(camera.border_distance(camera.project(points)))
    )
    return {
        "border_px": border,
        "off_axis_deg": math.degrees(math.atan2(math.hypot(centroid[0], centroid[1]), centroid[2])),
    }


def border_sweep(
    parameter: str,
    values,
    seeds=(1, 2, 3, 4),
    setup: MonocularSetup | None = None,
    schemes=BORDER_SCHEMES,
    threads: int = 0,
) -> list:
    """Closest approach of the target to the image border on the Table 1 task.

    Parameters
    ----------
    parameter : {'focal_px', 'edge_m'} or any numeric field of MonocularSetup
    values : sequence of float
    seeds : sequence of int
        Pixel-noise seeds (one run each per cell).
    setup : MonocularSetup, optional
        The other parameters (default: the documented defaults).
    schemes : sequence of str

    Returns
    -------
    list of dict
        One row per (value, scheme): ``start_border_px`` and ``desired_border_px`` (the two
        views), ``runs``, ``converged`` (fraction) with its Wilson 95 % interval, ``left_view``
        (seeds ending 'left_field_of_view'), ``statuses``, and, kept apart:
        ``closest_px`` (median closest approach over the converged seeds, with ``_q25`` /
        ``_q75``; None when none converged), ``towards_border_px`` = min(start, desired) -
        ``closest_px`` (how much nearer to the border than either view the run brought the
        target; about 0 when it stays within them), and ``failed_closest_px`` (median over
        the seeds that did not converge, negative when the target left the image; None when
        none failed). Never NaN or inf: a view with a point behind the camera has the border
        distance None. Cells whose desired view does not hold the target are 'infeasible'.
    """
    base = setup or MonocularSetup()
    cTo, cdTo = TASKS["pixels_and_depth"]
    rows = []
    for value in values:
        cell = replace(base, **{parameter: float(value)})
        camera, target = cell.camera(), cell.target()
        start = view_geometry(target, cTo, camera)["border_px"]
        desired = desired_border_distance(target, cdTo, camera)
        for scheme in schemes:
            row = {
                "parameter": parameter,
                "value": float(value),
                "scheme": scheme,
                "start_border_px": start,
                "desired_border_px": desired,
            }
            if desired is None or start is None or desired < 0 or start < 0:
                row.update(
                    runs=0, converged=0.0, converged_low=None, converged_high=None,
                    left_view=0, status=INFEASIBLE, statuses=INFEASIBLE, closest_px=None,
                    closest_px_q25=None, closest_px_q75=None,
                    towards_border_px=None, failed_closest_px=None,
                )  # fmt: skip
                rows.append(row)
                continue
            runs = run_cell(scheme, target, cTo, cdTo, seeds, threads, cell)
            out, ok = runs.out, runs.ok
            border = np.asarray(out["min_border_distance"], dtype=float)
            applies = _applies(out, "min_border_distance")
            closest, q25, q75 = _spread(border[ok], applies[ok])
            row.update(
                runs=len(ok),
                converged=float(ok.mean()),
                converged_low=runs.low,
                converged_high=runs.high,
                left_view=runs.counts.get("left_field_of_view", 0),
                status=runs.status,
                statuses=status_text(runs.counts),
                closest_px=closest,
                closest_px_q25=q25,
                closest_px_q75=q75,
                towards_border_px=None if closest is None else min(start, desired) - closest,
                failed_closest_px=_spread(border[~ok], applies[~ok])[0],
            )
            rows.append(row)
    return rows


def first_crossing(rows: list, scheme: str):
    """The smallest swept value where `scheme` left the view on at least one seed (None if
    nowhere), and the fraction of seeds that did there (None if nowhere)."""
    for r in sorted((r for r in rows if r["scheme"] == scheme), key=lambda r: r["value"]):
        if r["left_view"] > 0:
            return r["value"], r["left_view"] / r["runs"]
    return None, None


def figure_border(sweeps: dict, out, name: str) -> list:
    """Closest approach to the border per scheme against each swept parameter (converged seeds:
    median and IQR band; seeds that left the view: crosses, kept apart), with the start and
    desired views and the border itself."""
    plt = require("matplotlib.pyplot")

    fig, axes = plt.subplots(1, len(sweeps), figsize=(6.2 * len(sweeps), 4.2))
    for ax, (parameter, rows) in zip(np.atleast_1d(axes), sweeps.items()):
        schemes = list(dict.fromkeys(r["scheme"] for r in rows))
        values = sorted({r["value"] for r in rows})
        step = min(np.diff(values)) if len(values) > 1 else 1.0
        for k, scheme in enumerate(schemes):
            sel = [r for r in rows if r["scheme"] == scheme]
            x = np.array([r["value"] for r in sel]) + 0.06 * step * (k - (len(schemes) - 1) / 2)
            y = np.array([r["closest_px"] for r in sel], dtype=float)
            line = ax.plot(x, y, "o-", ms=3, lw=1, label=f"{scheme} (converged)")[0]
            ax.fill_between(
                x,
                np.array([r["closest_px_q25"] for r in sel], dtype=float),  # None: a gap
                np.array([r["closest_px_q75"] for r in sel], dtype=float),
                color=line.get_color(),
                alpha=0.15,
                lw=0,
            )
            failed = [(xv, r["failed_closest_px"]) for xv, r in zip(x, sel) if r["left_view"]]
            if failed:
                ax.plot(
                    *zip(*failed),
                    "x",
                    ms=7,
                    color=line.get_color(),
                    label=f"{scheme}: left the view",
                )
        first = [r for r in rows if r["scheme"] == schemes[0]]
        for key, style, label in (
            ("start_border_px", "k--", "start view"),
            ("desired_border_px", "k:", "desired view"),
        ):
            ax.plot(
                [r["value"] for r in first],
                [_in_view(r[key]) for r in first],
                style,
                lw=1,
                label=label,
            )
        ax.axhline(0.0, color="0.2", lw=1.6, alpha=0.6, label="image border")
        ax.set_xlabel(SWEEP_LABELS.get(parameter, parameter))
        ax.set_ylabel("closest approach to the border (px)")
        ax.set_title(
            "Table 1 task: closest approach to the border\nover "
            + SWEEP_LABELS.get(parameter, parameter),
            fontsize=9,
        )
        ax.legend(fontsize=6)
    fig.tight_layout()
    return _save(fig, out, name)
