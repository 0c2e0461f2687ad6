"""The prose of report.md: each outcome of the paper against the runs and the sweeps."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ... import _core as core
from .._setups import FOV_CASE_TASK, INFEASIBLE, LIBRARY_TOLERANCES, MONOCULAR_SCHEMES, STEREO_RUNS
from ._border import first_crossing
from ._stereo_findings import SATURATION_DEG_S, SATURATION_M_S
from ._sweeps import SWEEP_LABELS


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


def _report(
    out: Path,
    summary: list,
    figures: dict,
    sweeps: dict,
    motion: dict | None,
    stereo_rows: list | None,
    quick: bool,
    elapsed: float,
    analytic: dict | None = None,
    search: dict | None = None,
    findings: dict | None = None,
    border: dict | None = None,
    robustness_lines: list | None = None,
    setting: dict | None = None,
) -> str:
    by = {(r["experiment"], r["scheme"]): r for r in summary}
    lines = [
        "# Reproduction of Section 4 of Cervera et al. (IJRR 2003), in simulation",
        "",
        f"Generated by `visualservo reproduce{' --quick' if quick else ''}` in "
        f"{elapsed:.1f} s. Every number below comes from `summary.csv` / `summary.json` "
        "and the CSV tables beside this file (see Files). The path ratio is everywhere the "
        "length of the controlled frame's path (the camera; the rig's cyclopean frame in "
        "section 2) over the straight distance from its start to its *desired* position; "
        "failed runs' metrics are kept apart from the converged ones. Calibration is exact "
        "in sections 1 to 4; section 5 measures how far each experiment tolerates "
        "calibration errors (the abstract's 'camera calibration is assumed, at least "
        "coarsely', and section 3.5). Defaults for what the paper "
        "does not give (documented in `visualservo.paper.experiments`): "
        + _defaults_text(setting)
        + _pose_noise_text(setting)
        + ".",
        "",
    ]
    # Experiment 1.
    e = "pixels_and_depth"
    ratio = {s: by[(e, s)]["path_ratio"] for s in MONOCULAR_SCHEMES[e]}
    lines += ["## 1. Pixels and depth (Table 1, Figs. 2 and 3)", ""]
    for f in figures[e]:
        lines.append(f"![{f}]({f})")
    r1 = {s: by[(e, s)] for s in MONOCULAR_SCHEMES[e]}
    straighter = (
        r1["ibvs_depth"]["path_ratio"] < r1["ibvs"]["path_ratio"]
        and r1["points3d"]["path_ratio"] < r1["ibvs"]["path_ratio"]
    )
    curved = (
        min(r1["ibvs_depth"]["max_pixel_excursion_px"], r1["points3d"]["max_pixel_excursion_px"])
        > r1["ibvs"]["max_pixel_excursion_px"]
    )
    in_view = all(r["min_border_distance_px"] > 0 for r in r1.values())
    farther = r1["ibvs"]["max_translation_joint_m"] > max(
        r1["ibvs_depth"]["max_translation_joint_m"], r1["points3d"]["max_translation_joint_m"]
    )
    limits = [s for s, r in r1.items() if r["status"] == "joint_limit"]
    lines += [
        "",
        f"Outcome: {_status_line(summary, e)}. "
        + (
            "As in the paper, the camera path is"
            if straighter
            else "Unlike the paper, the camera path is not"
        )
        + " closer to a straight line with depth and with 3D points than with image "
        f"points (ratio {_fmt(ratio['ibvs_depth'])} and "
        f"{_fmt(ratio['points3d'])} against {_fmt(ratio['ibvs'])}). The image "
        "trajectories of the schemes with 3D information are "
        + ("more" if curved else "not more")
        + " curved than those of image points (largest pixel excursion from the straight "
        f"image segment {_fmt(r1['ibvs_depth']['max_pixel_excursion_px'], 1)} and "
        f"{_fmt(r1['points3d']['max_pixel_excursion_px'], 1)} px against "
        f"{_fmt(r1['ibvs']['max_pixel_excursion_px'], 1)} px), as in the paper's Fig. 2, "
        + (
            "and the target stays in view throughout. "
            if in_view
            else "and the target does not always stay in view. "
        )
        + "The gantry is pushed "
        + ("farther" if farther else "not farther")
        + " by image points (largest prismatic joint "
        f"{_fmt(r1['ibvs']['max_translation_joint_m'], 3)} m against "
        f"{_fmt(r1['points3d']['max_translation_joint_m'], 3)} m with 3D points), "
        "the paper's 'better kept from reaching its joint limits'; with "
        f"+-{(setting or {}).get('travel_m', 1.0):g} m of travel "
        + (
            "no run reaches a limit."
            if not limits
            else "these runs stop at a limit: " + ", ".join(limits) + "."
        ),
        "",
    ]
    lines += _two_and_half_d_line(by, e)
    if border:
        lines += _border_block(border)
    lines += _pixels_and_depth_claims(sweeps.get(e, {}))
    for f in figures.get(f"{e}_joints", []):
        lines += [f"![{f}]({f})", ""]
    lines += _sweep_block(sweeps.get(e, {}), e, figures)
    # Experiment 2.
    if motion is not None:
        lines += ["## 2. Pixels and stereo disparity (Figs. 4 to 8)", ""]
        lines += [
            f"Our reading of the motion (the paper gives only its size): a rotation of "
            f"{motion['rotation_deg']:.1f} deg (the angle of roll-pitch-yaw (72, 57, 50) "
            f"deg) about an axis {motion['tilt_deg']:.1f} deg from the optical axis and a "
            f"{motion['translation_m'] * 1000:.0f} mm translation, chosen by a seeded "
            "search so that the square stays in both 200 x 200 images at both ends "
            f"(initial border distance {motion['border_px']:.1f} px); the literal "
            "roll-pitch-yaw tilt would put the target out of the rig's narrow view.",
            "",
        ]
        for f in figures["stereo"]:
            lines.append(f"![{f}]({f})")
        s = {k[1]: r for k, r in by.items() if k[0] == "stereo"}
        lines += [
            "",
            "Outcome: " + _status_line(summary, "stereo") + ". "
            "In the paper convergence is always achieved, better with 3D information, and "
            "the stereo image-point end-effector path is curvy at lambda = 0.5 and 0.1 "
            "alike. Here the rig's path ratio (length of the cyclopean frame's path over the "
            "straight distance from its start to its desired position) is "
            f"{_fmt(s['stereo_ibvs']['path_ratio'])}"
            f" for stereo image points (lambda 0.1: "
            f"{_fmt(s['stereo_ibvs_lambda0.1']['path_ratio'])}), "
            f"{_fmt(s['points3d']['path_ratio'])} for estimated 3D points and "
            f"{_fmt(s['stereo_disparity']['path_ratio'])} for points with disparity, "
            f"converging in {_fmt(s['stereo_ibvs']['time_s'], 1)} s (lambda 0.1: "
            f"{_fmt(s['stereo_ibvs_lambda0.1']['time_s'], 1)} s), "
            f"{_fmt(s['points3d']['time_s'], 1)} s and "
            f"{_fmt(s['stereo_disparity']['time_s'], 1)} s: "
            + (
                "the 3D-point path is the straightest, as in the paper"
                if s["points3d"]["path_ratio"] < s["stereo_ibvs"]["path_ratio"]
                else "the 3D points do not give the straighter path here"
            )
            + (
                "; disparity is straighter than stereo image points"
                if s["stereo_disparity"]["path_ratio"] < s["stereo_ibvs"]["path_ratio"]
                else "; disparity is not straighter than stereo image points"
            )
            + ". Closest approach to a PA-10 joint limit (fraction of the joint's range): "
            + ", ".join(f"{k} {_fmt(r['min_joint_limit_distance'], 3)}" for k, r in s.items())
            + ".",
            "",
        ]
        lines += _stereo_noise_line(by)
        if stereo_rows:
            lines += [
                "Sensitivity to our reading of the motion (the best candidates of the "
                f"search, all {motion['rotation_deg']:.1f} deg and "
                f"{motion['translation_m'] * 1000:.0f} mm; `sweep_stereo_motion.csv`):",
                "",
            ]
            for label, _, _ in STEREO_RUNS:
                sel = [r for r in stereo_rows if r["scheme"] == label]
                conv = sum(r["converged"] == 1.0 for r in sel)
                failed = [r["status"] for r in sel if r["status"] != "converged"]
                ends = {f: failed.count(f) for f in dict.fromkeys(failed)}
                ratios = [r["path_ratio"] for r in sel if r["converged"] == 1.0]
                lines.append(
                    f"- {label}: converged on {conv} of {len(sel)} motions, median path "
                    f"ratio {_fmt(float(np.median(ratios)) if ratios else None)} over the "
                    "converged ones"
                    + (
                        ""
                        if not ends
                        else "; the others end " + ", ".join(f"{k} ({n})" for k, n in ends.items())
                    )
                    + "."
                )
            for f in figures.get("stereo_motion_sweep", []):
                lines += ["", f"![{f}]({f})"]
            always = [
                label
                for label, _, _ in STEREO_RUNS
                if all(r["converged"] == 1.0 for r in stereo_rows if r["scheme"] == label)
            ]
            lines += [
                "",
                "The paper's 'convergence is always achieved' therefore holds on every "
                "motion tried for "
                + (", ".join(always) if always else "no scheme")
                + (
                    ", and only on part of them for the others."
                    if len(always) < len(STEREO_RUNS)
                    else "."
                ),
                "",
            ]
        if findings:
            lines += _stereo_findings_block(findings)
    # Experiment 3.
    e = "object_pose"
    lines += ["## 3. Object pose (Table 2, Figs. 9 and 10)", ""]
    for f in figures[e]:
        lines.append(f"![{f}]({f})")
    pb, ib, fp = (by[(e, s)] for s in ("pbvs", "ibvs", "pose_fp"))
    geometry2 = (setting or {}).get("object_pose", {})
    travel = (setting or {}).get("travel_m", 1.0)
    tolerance = (setting or {}).get("tolerance_translation", 5e-3)
    lines += [
        "",
        f"Outcome: {_status_line(summary, e)}. In the paper PBVS loses the target and "
        "IBVS runs into a joint limit while the pose in F_p converges. With the default "
        "parameters "
        + (
            "PBVS keeps the target in view"
            if pb["status"] != "left_field_of_view"
            else "PBVS loses the target"
        )
        + f" (closest approach {_fmt(pb['min_border_distance_px'], 1)} px; the desired view "
        f"itself has the target's centroid {geometry2['desired']['off_axis_deg']:.0f} deg off "
        f"axis, {geometry2['desired']['border_px']:.1f} px from the border), "
        + (
            "IBVS reaches no joint limit"
            if ib["status"] != "joint_limit"
            else "IBVS stops at a joint limit"
        )
        + f" with +-{travel:g} m of travel, although it drives the gantry farthest "
        f"({_fmt(ib['max_translation_joint_m'], 3)} m against "
        f"{_fmt(fp['max_translation_joint_m'], 3)} m for pose_fp), and pose_fp "
        f"{fp['status']}. The object origin's path in the camera frame (eq. 26: a straight "
        "line for pose_fp) strays from the straight segment by at most "
        f"{_fmt(fp['origin_line_deviation_mm'])} mm with pose_fp against "
        f"{_fmt(ib['origin_line_deviation_mm'])} mm with IBVS; its image path strays by "
        f"{_fmt(fp['origin_image_deviation_px'], 1)} px with pose_fp and "
        f"{_fmt(ib['origin_image_deviation_px'], 1)} px with IBVS: "
        + (
            "in the image IBVS's path is the straighter one (image points are what IBVS "
            "controls; pose_fp's image path is straight only up to the pose noise of POSIT)."
            if ib["origin_image_deviation_px"] < fp["origin_image_deviation_px"]
            else "pose_fp's path is the straighter in the image too."
        )
        + f" PBVS's path ratio of {_fmt(pb['path_ratio'], 3)} is below 1 because the ratio "
        "is taken against the straight distance to the desired position and the run stops "
        f"{1000 * pb['final_translation_error_m']:.1f} mm from it (tolerance "
        f"{1000 * tolerance:g} mm); against the start-to-end distance its path ratio is "
        f"{_fmt(pb['path_ratio_to_end'], 3)}.",
        "",
    ]
    lines += _two_and_half_d_line(by, e)
    lines += _object_pose_claims(sweeps.get(e, {}))
    for f in figures.get(f"{e}_joints", []):
        lines += [f"![{f}]({f})", ""]
    fov = {k[1]: r for k, r in by.items() if k[0] == "object_pose_fov_case"}
    fov_geometry = _task_geometry(*FOV_CASE_TASK)
    if fov:
        lines += ["### Where PBVS does lose the target", ""]
        for f in figures.get("object_pose_fov_case", []):
            lines.append(f"![{f}]({f})")
        lines += [
            "",
            "A supplementary task (`FOV_CASE_TASK`: 800 px camera, the target "
            f"{fov_geometry['start_distance_m']:.2f} m ahead at the start; at the goal the "
            f"camera is {fov_geometry['goal_distance_m']:.2f} m from the target, after a "
            f"{fov_geometry['move_m']:.2f} m move and a {fov_geometry['rotation_deg']:.0f} deg "
            "rotation, with the target "
            f"{_fmt((setting or {}).get('fov_desired_border_px'), 0)} px inside the "
            "desired image), same "
            "gantry, sensing and tolerances: "
            + _status_line(summary, "object_pose_fov_case")
            + ". "
            + (
                "Here the paper's Fig. 9 outcome holds: the straight camera path of PBVS "
                "swings the target out of view while image points and the pose in F_p keep "
                "it."
                if fov["pbvs"]["status"] == "left_field_of_view"
                and fov["pose_fp"]["status"] == "converged"
                else "Outcome: PBVS "
                + fov["pbvs"]["status"]
                + ", IBVS "
                + fov["ibvs"]["status"]
                + ", pose_fp "
                + fov["pose_fp"]["status"]
                + "."
            ),
            "",
        ]
    if search:
        lo, hi = search["pbvs_lost_interval"]
        clo, chi = search["fov_cases_interval"]
        lines += [
            "**How often PBVS loses the target: a seeded search** (`visualservo.paper.experiments."
            f"fov_search`, seed {search['seed']}). {search['count']} random tasks of the "
            "supplementary kind were drawn (the camera "
            f"{search['start_distance_m']:g} m in front of the target at the start; at the goal "
            f"looking at the target from {search['distance_m'][0]:g}-"
            f"{search['distance_m'][1]:g} m, from up to {search['cap_deg']:g} deg off the "
            f"initial axis, aimed up to {search['aim_deg']:g} deg off its centre, with a random "
            "roll), of which "
            f"{search['admissible']} keep the whole target more than "
            f"{search['margin_px']:g} px inside the desired image. On those, with the same "
            f"sensing and tolerances, PBVS leaves the field of view on {search['pbvs_lost']} "
            f"({100 * search['pbvs_lost'] / max(search['admissible'], 1):.0f} %, Wilson 95 % "
            f"interval {100 * lo:.0f}-{100 * hi:.0f} %), and the whole Fig. 9 outcome (PBVS "
            f"loses the target while image points and the pose in F_p converge) holds on "
            f"{search['fov_cases']} ({100 * clo:.0f}-{100 * chi:.0f} %). `FOV_CASE_TASK` is "
            "one task of that kind, found earlier by a search of the same criterion. The "
            f"paper's outcome thus holds on about one such task in "
            f"{search['admissible'] / max(search['fov_cases'], 1):.0f}, while the Table 2 task "
            "as we read it is not one of them.",
            "",
        ]
    lines += _sweep_block(sweeps.get(e, {}), e, figures)
    if analytic:
        lines += _analytic_block(analytic, summary)
    if robustness_lines:
        lines += robustness_lines
    lines += [
        "## Files",
        "",
        "`summary.csv`, `summary.json` (per experiment and scheme), "
        "`sweep_<experiment>_<parameter>.csv` (sensitivity sweeps), `border_<parameter>.csv` "
        "(the Table 1 border statement), `sweep_stereo_motion.csv`, `stereo_spread.csv`, "
        "`stereo_disparity_diagnosis.csv`, `analytic_rotation_speed.csv`, `robustness.csv` "
        "(calibration errors), figures in PNG and SVG, one animated run per experiment (GIF).",
        "",
    ]
    text = "\n".join(lines)
    (out / "report.md").write_text(text)
    return text


def _pixels_and_depth_claims(sweeps: dict) -> list:
    """Plain statements of where the paper's Table 1 claims hold in the sweeps."""
    if not sweeps:
        return []
    cells = straighter = 0
    for rows in sweeps.values():
        by = {(r["scheme"], r["value"]): r for r in rows}
        for value in dict.fromkeys(r["value"] for r in rows):
            group = [by[(s, value)] for s in MONOCULAR_SCHEMES["pixels_and_depth"]]
            if any(r["converged"] < 1.0 for r in group):
                continue
            cells += 1
            ibvs = by[("ibvs", value)]["path_ratio"]
            straighter += (
                by[("ibvs_depth", value)]["path_ratio"] < ibvs
                and by[("points3d", value)]["path_ratio"] < ibvs
            )
    lines = [
        f"With depth and with 3D points the camera path is straighter than with image "
        f"points in {straighter} of the {cells} swept cells where all three converge."
    ]
    travel = sweeps.get("travel_m")
    if travel:
        by = {(r["scheme"], r["value"]): r for r in travel}
        values = sorted({r["value"] for r in travel})
        band = [
            v
            for v in values
            if by[("ibvs", v)]["status"] == "joint_limit"
            and by[("points3d", v)]["converged"] == 1.0
            and by[("ibvs_depth", v)]["converged"] == 1.0
        ]
        if band:
            where = _ranges(values, [v in band for v in values])
            lines.append(
                f"The joint-limit consequence ('better kept from reaching its joint "
                f"limits') shows only for a gantry travel of {where} m, where image "
                "points stop at a limit and the schemes with 3D information converge."
            )
        else:
            lines.append(
                "No swept gantry travel stops image points at a joint limit while the "
                "schemes with 3D information converge."
            )
    return lines + [""]


def _object_pose_claims(sweeps: dict) -> list:
    """Plain statements of where the paper's Table 2 outcome holds in the sweeps."""
    if not sweeps:
        return []
    lines = []
    fov_cells = [
        (p, r["value"])
        for p, rows in sweeps.items()
        for r in rows
        if r["scheme"] == "pbvs" and r["status"] == "left_field_of_view"
    ]
    if fov_cells:
        lines.append(
            "PBVS leaves the field of view at "
            + ", ".join(f"{SWEEP_LABELS[p]} = {v:g}" for p, v in fov_cells)
            + "."
        )
    else:
        gaps = [
            r["desired_border_px"] - r["min_border_distance_px"]
            for rows in sweeps.values()
            for r in rows
            if r["scheme"] == "pbvs" and r["converged"] > 0 and r["status"] != INFEASIBLE
        ]
        lines.append(
            "**PBVS losing the target (the paper's Fig. 9) holds nowhere in the swept "
            "space of this task**: wherever the whole target is in the desired view, "
            "PBVS keeps it in view, its closest approach to the border (median over the "
            "converged seeds) being within "
            f"{_fmt(max(gaps) if gaps else None, 1)} px of the desired view's own "
            "(column desired_border_px); past that the task is infeasible. The failure "
            "needs another task geometry, such as the supplementary task below."
        )
    travel = sweeps.get("travel_m")
    if travel:
        cells = {(r["scheme"], r["value"]): r for r in travel}
        values = sorted({r["value"] for r in travel})
        band = [
            v
            for v in values
            if cells[("ibvs", v)]["status"] == "joint_limit"
            and cells[("pose_fp", v)]["converged"] == 1.0
        ]
        if band:
            where = _ranges(values, [v in band for v in values])
            schemes = MONOCULAR_SCHEMES["object_pose"]
            below = [v for v in values if v < min(band)]
            above = [v for v in values if v > max(band)]
            all_limit = all(
                cells[(sc, v)]["status"] == "joint_limit" for sc in schemes for v in below
            )
            all_conv = all(cells[(sc, v)]["converged"] == 1.0 for sc in schemes for v in above)
            lines.append(
                f"**IBVS stopping at a joint limit while the pose in F_p converges "
                f"holds only for a gantry travel of {where} m** "
                "(the prismatic joints' symmetric range, started at its centre): with "
                + (
                    "less travel every scheme most often stops at a limit"
                    if below and all_limit
                    else "less travel the outcomes are mixed (table below)"
                    if below
                    else "no smaller travel swept"
                )
                + (
                    ", with more every scheme converges on every seed."
                    if above and all_conv
                    else ", with more the outcomes are mixed (table below)."
                    if above
                    else "."
                )
            )
        else:
            lines.append(
                "IBVS stopping at a joint limit while the pose in F_p converges holds "
                "nowhere in the swept gantry travel."
            )
    return lines + [""]


def _sweep_block(sweeps: dict, experiment: str, figures: dict) -> list:
    lines = []
    if not sweeps:
        return lines
    lines += ["### Sensitivity", ""]
    lines += _sweep_sentences(sweeps, experiment)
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


def _analytic_block(analytic: dict, summary: list | None = None) -> list:
    """Section 4: the paper's closed forms against the runs (numbers from summary.json)."""
    speed = analytic["rotation_speed"]
    tet = [r for r in speed if r["target"] == "tetrahedron"]
    sq = [r for r in speed if r["target"] == "square"]
    tet_err = max(r["relative_error"] for r in tet if r["predicted_rad_s"] > 1e-12)
    tet_half_turn = next(r["omega_rad_s"] for r in tet if r["theta_deg"] == 180.0)
    peak = max(tet, key=lambda r: r["omega_rad_s"])
    omegas = [r["omega_rad_s"] for r in sorted(tet, key=lambda r: r["theta_deg"])]
    top = omegas.index(max(omegas))
    rising = all(a < b for a, b in zip(omegas[:top], omegas[1 : top + 1]))
    falling = all(a > b for a, b in zip(omegas[top:], omegas[top + 1 :]))
    sq_half_turn = next(r["omega_rad_s"] for r in sq if r["theta_deg"] == 180.0)
    sq_small = next(r["relative_error"] for r in sq if r["theta_deg"] == 5.0)
    paths = analytic["paths"]
    sensed = {
        r["scheme"]: r["origin_line_deviation_mm"]
        for r in summary or []
        if r["experiment"] == "pixels_and_depth" and r["scheme"] in ("ibvs_depth", "points3d")
    }
    lines = [
        "## 4. The analytic results on the runs",
        "",
        "![analytic_rotation_speed.png](analytic_rotation_speed.png)",
        "",
        "**Section 2.3.2 / eq. (20), rotation speed of 3D-point features.** The first twist "
        "of the 3D-point law for a pure rotation theta of a 10 cm tetrahedron about a generic "
        "axis (`analytic_rotation_speed.csv`) has |omega| = lambda sin(theta) to a relative "
        f"{tet_err:.1e} at every angle tried"
        + (
            f": it grows up to theta = 90 deg (largest, {peak['omega_rad_s']:.3f} rad/s at "
            f"{peak['theta_deg']:g} deg), falls after it"
            if rising and falling
            else ", but it does not rise to 90 deg and fall after it"
        )
        + (
            f", and at theta = 180 deg the camera does not rotate ({tet_half_turn:.1e} rad/s), "
            "as the paper says. The camera therefore accelerates and then decelerates on any "
            "rotation beyond 90 deg."
            if tet_half_turn < 1e-9
            else f"; at theta = 180 deg it still rotates at {tet_half_turn:.3g} rad/s."
        ),
        "",
        "**Eq. (20) is not exact for the square (a finding of this reproduction).** The paper "
        "lists the square among the targets for which eq. (20) holds for every rotation; its "
        "derivation needs sum_i p_i p_i^t = alpha I (eq. 52), which holds for the tetrahedron "
        "and the cube but not for the square (diag(c, c, 0)). On the same task the square's "
        f"|omega| departs from lambda sin(theta) by {sq_small:.1e} (relative) at 5 deg and "
        f"is {sq_half_turn:.3f} rad/s instead of 0 at 180 deg. Eq. (20) is exact for the "
        "square only for rotations about its normal or about an axis in its plane: the tests "
        "`AnalyticScrew.Eq20ForTheSquareOnlyForSpecialAxes` (C++) and "
        "`test_exact_screw_square_only_for_axes_normal_to_or_in_its_plane` (Python) show it.",
        "",
        "![analytic_predicted_paths.png](analytic_predicted_paths.png)",
        "",
        "**Eq. (11), the centroid on a straight line.** On the Table 1 task, free-flying and "
        "noise-free (so that only the discrete-time integration departs from the continuous "
        "closed form), the object centroid in the camera frame stays within "
        + ", ".join(
            f"{paths[s]['line_deviation_mm']:.2f} mm ({s})"
            for s in ("ibvs_depth", "points3d", "pose_fp")
            if s in paths
        )
        + " of the straight segment from its start to its goal, against "
        f"{paths['ibvs']['line_deviation_mm']:.1f} mm for image points. (With the sensor of "
        "the paper's experiment, POSIT on 1-px pixels, the same deviation is the "
        "`origin_line_deviation_mm` column of `summary.csv`"
        + (
            ": " + ", ".join(f"{v:.2f} mm ({k})" for k, v in sensed.items()) + ", set by the "
            "pose noise.)"
            if sensed
            else ".)"
        ),
        "",
    ]
    fp = paths.get("pose_fp")
    if fp:
        lines += [
            "**Eqs. (26) and (35), the pose in F_p.** The simulated object position in the "
            "camera frame stays within "
            f"{fp['max_position_error_mm']:.2f} mm of eq. (26) and the simulated camera "
            f"position within {fp['max_camera_error_mm']:.2f} mm of eq. (35) along the whole "
            "run (the closed forms are continuous-time; the simulation holds each twist over "
            f"dt = {1000 * analytic.get('dt', 0.04):g} ms).",
            "",
        ]
    return lines


def _stereo_findings_block(f: dict) -> list:
    """Which readings of the stereo motion are feasible, the schemes over them, and why
    disparity fails (numbers from summary.json, `stereo_spread.csv`,
    `stereo_disparity_diagnosis.csv`)."""
    feas = f["feasibility"]
    feasible_bins = [r for r in feas if r["feasible"] > 0]
    widest = max((r["tilt_high_deg"] for r in feasible_bins), default=None)
    lit = f["literal"]
    lines = [
        "### Which readings of the motion are feasible",
        "",
        "Over all "
        f"{sum(r['candidates'] for r in feas)} seeded candidate motions of the paper's size "
        "(axis and translation direction uniform on the sphere), the square stays in both "
        "images at the start only when the rotation axis is within "
        f"{'-' if widest is None else format(widest, 'g')} deg of the optical axis: "
        + "; ".join(
            f"{r['tilt_low_deg']:g}-{r['tilt_high_deg']:g} deg: {r['feasible']} of "
            f"{r['candidates']} feasible (best border {_fmt(r['best_border_px'], 1)} px)"
            for r in feas
        )
        + ". The literal roll-pitch-yaw reading (axis "
        f"{lit['tilt_deg']:.1f} deg from the optical axis) is infeasible for every "
        f"translation direction tried (best border {lit['best_border_px']:.0f} px)."
        if lit["best_border_px"] < 0
        else ". The literal roll-pitch-yaw reading is feasible for some translation "
        f"directions (best border {lit['best_border_px']:.0f} px).",
        "",
        "Across the feasible tilts (the "
        + _and(sorted({str(r["motions"]) for r in f["spread"]}) or ["0"])
        + " feasible motions of each bin with the largest border distance, "
        + _and(sorted({str(r["runs"] // max(r["motions"], 1)) for r in f["spread"]}) or ["0"])
        + " noise seed(s) each; `stereo_spread.csv`):",
        "",
    ]
    for r in f["spread"]:
        lines.append(
            f"- tilt {r['tilt_low_deg']:g}-{r['tilt_high_deg']:g} deg, {r['scheme']}: "
            f"{r['converged'] * r['runs']:.0f} of {r['runs']} runs converge (Wilson 95 % "
            f"{100 * r['converged_low']:.0f}-{100 * r['converged_high']:.0f} %; "
            f"{r['statuses']})."
        )
    summ = {(r["variant"], r["scheme"]): r for r in f["diagnosis"]["summary"]}
    d_noisy = summ[("noisy", "stereo_disparity")]
    d_clean = summ[("noise-free", "stereo_disparity")]
    d_sat = summ[("noisy, saturated twist", "stereo_disparity")]
    i_noisy = summ[("noisy", "stereo_ibvs")]
    lines += [
        "",
        "### Why disparity fails on some motions (a finding)",
        "",
        f"On the {d_noisy['motions']} motions of the sweep (`stereo_disparity_diagnosis.csv`), "
        f"disparity converges on {d_noisy['converged']} with the paper's noise "
        f"({d_noisy['failures'] or 'no failure'}) and on {d_clean['converged']} without noise "
        f"({d_clean['failures'] or 'no failure'}), where stereo image points converge on "
        f"{i_noisy['converged']}. Its interaction matrix is about "
        f"{d_noisy['median_condition'] / i_noisy['median_condition']:.1f} times worse "
        f"conditioned (median condition number {d_noisy['median_condition']:.0f} against "
        f"{i_noisy['median_condition']:.0f}), its commanded speeds are "
        + (
            "higher"
            if d_noisy["median_peak_speed_m_s"] > i_noisy["median_peak_speed_m_s"]
            else "not higher"
        )
        + f" (median peak {d_noisy['median_peak_speed_m_s']:.2f} m/s, largest "
        f"{d_noisy['max_peak_speed_m_s']:.2f} m/s, against "
        f"{i_noisy['median_peak_speed_m_s']:.2f} and {i_noisy['max_peak_speed_m_s']:.2f} m/s), "
        "and the failing runs end at, or creep near, the limit of PA-10 joint(s) "
        + (", ".join(f"q{j}" for j in d_noisy["failed_joints"]) or "(none)")
        + f". Saturating the twist ({SATURATION_M_S:g} m/s, {SATURATION_DEG_S:g} deg/s) leaves "
        f"{d_sat['converged']} of {d_sat['motions']} converged "
        f"({d_sat['failures'] or 'no failure'})"
        + (
            ": since the noise-free and the saturated runs fail too, the failures are not a "
            "matter of speed or of noise but of the path the disparity features take "
            "through the arm's joint space, which differs from that of stereo image points."
            if d_sat["converged"] < d_sat["motions"] and d_clean["converged"] < d_clean["motions"]
            else "."
        )
        + " The paper's 'convergence is always achieved' holds for disparity "
        + ("only " if d_noisy["converged"] < d_noisy["motions"] else "here on every motion tried, ")
        + (
            "on part of the feasible motions; it may rest on an arm whose joint ranges the "
            "paper does not give (ours are public nominal values)."
            if d_noisy["converged"] < d_noisy["motions"]
            else "as in the paper."
        ),
        "",
    ]
    return lines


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


def _border_block(border: dict) -> list:
    """Section 4.1's "the object moves towards the border of the image", measured (numbers
    from `border_*.csv`): the two views, the closest approach per scheme, where it crosses."""
    geometry, sweeps = border["geometry"], border["sweeps"]
    paper_schemes = MONOCULAR_SCHEMES["pixels_and_depth"]
    default = border["default"]
    rows0 = {r["scheme"]: r for r in sweeps["focal_px"] if r["value"] == default["focal_px"]}
    closest = {s: rows0[s]["closest_px"] for s in rows0}
    towards = {s: rows0[s]["towards_border_px"] for s in rows0}
    paper_closest = min(closest[s] for s in paper_schemes)
    holds = max(towards[s] for s in paper_schemes)
    margin = min(geometry["start"]["border_px"], geometry["desired"]["border_px"])

    def most_towards(rows, schemes):
        sel = [r for r in rows if r["scheme"] in schemes and r["converged"] > 0]
        return max(sel, key=lambda r: r["towards_border_px"]) if sel else None

    lines = [
        "**'The object moves towards the border of the image' (section 4.1, the reason the "
        "Table 1 task is called difficult after Malis, Chaumette and Boudet 1999).** With the "
        f"defaults the target starts {geometry['start']['border_px']:.0f} px from the border "
        f"(centroid {geometry['start']['off_axis_deg']:.1f} deg off the optical axis) and ends "
        f"{geometry['desired']['border_px']:.0f} px from it "
        f"({geometry['desired']['off_axis_deg']:.1f} deg off axis); the closest approach of the "
        f"paper's schemes over the run is {paper_closest:.0f} px ("
        + ", ".join(f"{s} {closest[s]:.1f} px" for s in paper_schemes)
        + f"; median of {rows0[paper_schemes[0]]['runs']} noise seed(s)), at most "
        f"{holds:.1f} px nearer the border than the nearer of the two views ("
        f"{100 * holds / margin:.0f} % of its {margin:.0f} px margin): "
        + (
            "with these defaults the object does not move towards the border (criterion: "
            "a run moves it towards the border when it comes nearer than both views by more "
            "than 10 % of that margin). "
            if holds < 0.1 * margin
            else "the object does move towards the border. "
        )
        + "Where it does (`border_focal_px.csv`, `border_edge_m.csv`, figure below; nearness "
        "measured on converged seeds only, runs that left the view counted apart):",
        "",
    ]
    worst_all = 0.0
    towards_cells = [
        r
        for rows in sweeps.values()
        for r in rows
        if r["scheme"] in paper_schemes
        and r["converged"] > 0
        and r["towards_border_px"] > 0.1 * min(r["start_border_px"], r["desired_border_px"])
    ]
    for parameter, rows in sweeps.items():
        label = SWEEP_LABELS[parameter]
        values = sorted({r["value"] for r in rows if r["status"] != INFEASIBLE})
        paper_worst = most_towards(rows, paper_schemes)
        worst_all = max(worst_all, paper_worst["towards_border_px"])
        parts = [
            f"- over {label} ({values[0]:g} to {values[-1]:g}, where both views hold the target): "
            f"the paper's schemes bring the target at most "
            f"{paper_worst['towards_border_px']:.1f} px nearer the border than the nearer view "
            f"({paper_worst['scheme']} at {paper_worst['value']:g})"
        ]
        crossings = {}
        for scheme in dict.fromkeys(r["scheme"] for r in rows):
            value, _ = first_crossing(rows, scheme)
            crossings.setdefault(value, []).append(scheme)
        for value, schemes in crossings.items():
            if value is None:
                continue
            cells = [r for r in rows if r["scheme"] in schemes and r["value"] == value]
            c = cells[0]
            counts = list(dict.fromkeys(f"{r['left_view']} of {r['runs']} seeds" for r in cells))
            parts.append(
                f"{_and(schemes)} {'leaves' if len(schemes) == 1 else 'leave'} the view "
                f"from {value:g} on ("
                + (
                    counts[0] + (" each" if len(cells) > 1 else "")
                    if len(counts) == 1
                    else ", ".join(counts)
                )
                + f" there; the start view has the target {c['start_border_px']:.0f} px and "
                f"the desired view {c['desired_border_px']:.0f} px inside)"
            )
        if None in crossings:
            never = crossings[None]
            parts.append(
                _and(never) + (" never leaves it" if len(never) == 1 else " never leave it")
            )
        lines.append("; ".join(parts) + ".")
    pbvs = rows0.get("pbvs")
    if pbvs is not None:
        value, _ = first_crossing(sweeps["focal_px"], "pbvs")
        lines += [
            "",
            "The statement therefore holds for PBVS, whose image path is not controlled: at the "
            f"defaults it brings the target {pbvs['towards_border_px']:.0f} px nearer the border "
            f"than either view (closest {pbvs['closest_px']:.0f} px)"
            + (
                f" and with a focal length of {value:g} px or more it loses the target"
                if value is not None
                else ""
            )
            + ". By the 10 % criterion the paper's schemes (which control the image points, "
            "or the straight centroid path of eq. 11) move the object towards the border "
            + (
                "only at "
                + ", ".join(
                    f"{r['scheme']} at {r['parameter']} = {r['value']:g} "
                    f"({r['towards_border_px']:.1f} px of a "
                    f"{min(r['start_border_px'], r['desired_border_px']):.0f} px margin)"
                    for r in towards_cells
                )
                if towards_cells
                else "nowhere they converge"
            )
            + f" (at most {worst_all:.1f} px anywhere).",
        ]
    lines += ["", "![border_table1.png](border_table1.png)", ""]
    return lines


def _stereo_noise_line(by: dict) -> list:
    """The stereo path ratios with the paper's noise, without it, and without quantization
    either: how much of each ratio the measurement errors make (summary rows
    'stereo_noise_free' and 'stereo_exact_pixels')."""
    labels = [label for label, _, _ in STEREO_RUNS if ("stereo_noise_free", label) in by]
    if not labels:
        return []

    def ratio(experiment, label):
        r = by.get((experiment, label))
        if r is None:
            return "-"
        if r["status"] != "converged":
            return f"{r['status']}"
        return _fmt(r["path_ratio"])

    parts = [
        f"{label} {ratio('stereo', label)} / {ratio('stereo_noise_free', label)} / "
        f"{ratio('stereo_exact_pixels', label)}"
        for label in labels
    ]
    p = {e: by.get((e, "points3d")) for e in ("stereo", "stereo_noise_free", "stereo_exact_pixels")}
    text = (
        "How much of the path ratios is measurement noise (the same runs with the paper's "
        "noise / without the noise, 1-px quantization kept / without either; rows "
        "`stereo_noise_free` and `stereo_exact_pixels` of `summary.csv`): " + "; ".join(parts) + "."
    )
    if all(v is not None and v["status"] == "converged" for v in p.values()):
        noisy, clean, exact = (p[e]["path_ratio"] for e in p)
        text += (
            f" The 3D-point ratio of {noisy:.2f} is thus mostly noise: the triangulated points "
            "jitter with the pixels and the jitter adds length; with exact pixels the ratio is "
            f"{exact:.3f}, {abs(exact - 1.0) * 100:.1f} % from a straight path"
            f"{' (noise-free, quantized: ' + format(clean, '.2f') + ')' if clean else ''}"
            + (
                "; below 1 because the run stops within the tolerance short of the goal"
                if exact < 1.0
                else ""
            )
            + "."
        )
    return [text, ""]


def _pose_noise_text(setting: dict | None) -> str:
    """Why the tolerances: POSIT's pose error at the Table 1 goal (`_pose_noise`)."""
    n = (setting or {}).get("pose_noise")
    if not n:
        return ""
    defaults = LIBRARY_TOLERANCES
    return (
        ": from these pixels POSIT knows the pose at the Table 1 goal to a median "
        f"{n['translation_median_mm']:.1f} mm / {n['rotation_median_deg']:.2f} deg (95th "
        f"percentile {n['translation_p95_mm']:.1f} mm / {n['rotation_p95_deg']:.2f} deg over "
        f"{n['draws']} noise draws), so the library's default tolerances "
        f"({1000 * defaults['tolerance_translation']:g} mm, "
        f"{math.degrees(defaults['tolerance_rotation']):g} deg) would never be met"
    )


def _and(names) -> str:
    """'a', 'a and b', 'a, b and c'."""
    names = list(names)
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + " and " + names[-1]


def _defaults_text(setting: dict | None) -> str:
    """The documented defaults of the experiments, from the setups used."""
    m, st = (setting or {}).get("setup"), (setting or {}).get("stereo_setup")
    if m is None:
        return "see `MonocularSetup` and `StereoSetup`"
    w, h = m.image_size
    text = (
        f"{w} x {h} camera with {m.focal_px:g} px focal length, {100 * m.edge_m:g} cm "
        f"tetrahedron, gantry travel +-{m.travel_m:g} m and wrist +-{m.wrist_deg:g} deg, "
        f"POSIT at {m.rate_3d:g} Hz on pixels with +-{m.noise_px:g} px uniform noise and "
        f"{m.quantization:g} px quantization, tolerances {1000 * m.tolerance_translation:g} mm / "
        f"{m.tolerance_rotation_deg:g} deg"
    )
    if st is not None:
        text += (
            f" ({1000 * st.tolerance_translation:g} mm / {st.tolerance_rotation_deg:g} deg for "
            "stereo)"
        )
    return text
