"""Section 3 of report.md: the object pose (Table 2, Figs. 9 and 10) against the runs."""

from __future__ import annotations

from .._setups import FOV_CASE_TASK, INFEASIBLE, MONOCULAR_SCHEMES
from ._report_arm import _arm_block
from ._report_sweeps import _sweep_block
from ._report_text import (
    _fmt,
    _image_sensing_block,
    _ranges,
    _status_line,
    _task_geometry,
    _two_and_half_d_line,
)
from ._sweeps import SWEEP_LABELS


def _object_pose_section(
    by: dict, summary: list, figures: dict, sweeps: dict, search: dict | None, setting: dict | None
) -> list:
    """Section 3 (Table 2, Figs. 9 and 10): the outcome against the paper, where the claims hold
    in the sweeps, the supplementary task, the seeded search, the sensitivity tables."""
    e = "object_pose"
    lines = ["## 3. Object pose (Table 2, Figs. 9 and 10)", ""]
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
        f"{_fmt(ib['origin_line_deviation_mm'])} mm with IBVS and "
        f"{_fmt(pb['origin_line_deviation_mm'])} mm with PBVS (which moves the camera, not the "
        "object origin, on a straight line); its image path strays by "
        f"{_fmt(fp['origin_image_deviation_px'], 1)} px with pose_fp, "
        f"{_fmt(ib['origin_image_deviation_px'], 1)} px with IBVS and "
        f"{_fmt(pb['origin_image_deviation_px'], 1)} px with PBVS: "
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
    lines += _image_sensing_block(by, "object_pose", "object_pose_image")
    lines += _arm_block(by, (setting or {}).get("arm", []), "object_pose")
    lines += _real_robot_gap(sweeps.get(e, {}).get("delay"))
    lines += _object_pose_claims(sweeps.get(e, {}))
    for f in figures.get(f"{e}_joints", []):
        lines += [f"![{f}]({f})", ""]
    lines += _fov_case_block(by, summary, figures, setting)
    if search:
        lines += _fov_search_block(search)
    lines += _sweep_block(sweeps.get(e, {}), e, figures)
    return lines


def _fov_case_block(by: dict, summary: list, figures: dict, setting: dict | None) -> list:
    """The supplementary task where PBVS does lose the target (`FOV_CASE_TASK`)."""
    fov = {k[1]: r for k, r in by.items() if k[0] == "object_pose_fov_case"}
    fov_geometry = _task_geometry(*FOV_CASE_TASK)
    if not fov:
        return []
    lines = ["### Where PBVS does lose the target", ""]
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
    return lines


def _fov_search_block(search: dict) -> list:
    """How often PBVS loses the target over the seeded search's random tasks (`fov_search`)."""
    lo, hi = search["pbvs_lost_interval"]
    clo, chi = search["fov_cases_interval"]
    return [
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


def _real_robot_gap(delay_rows: list | None) -> list:
    """What separates these simulated runs from the paper's runs on the real gantry (Figs. 9c
    and 10), with the share of it measured here: the loop delay (the delay sweep), the
    calibration (section 5); the arm's dynamics are not simulated on the gantry."""
    if not delay_rows:
        return []
    cell = {(r["scheme"], r["value"]): r for r in delay_rows}
    parts = []
    for scheme in dict.fromkeys(r["scheme"] for r in delay_rows):
        a, b = cell.get((scheme, 0.0)), cell.get((scheme, 1.0))
        if a is None or b is None or a["path_ratio"] is None or b["path_ratio"] is None:
            continue
        parts.append(
            f"{scheme} {100 * (b['path_ratio'] - a['path_ratio']) / a['path_ratio']:+.1f} %"
        )
    return [
        "**Simulation against the paper's real runs (Figs. 9c and 10).** These runs leave out "
        "three things of the real gantry: its latency, its calibration errors and its "
        "dynamics (the simulated gantry follows the commanded twist exactly). The first two "
        "are measured here: one control step of measurement delay changes the path ratio by "
        + (", ".join(parts) if parts else "an amount not measured (no scheme converged)")
        + " (sensitivity table below), and section 5 gives the calibration errors each scheme "
        "tolerates. The shapes of the real curves can thus differ from the simulated ones by "
        "at least these amounts. " + _delay_outcomes(cell),
        "",
    ]


def _delay_outcomes(cell: dict) -> str:
    """Whether the delay brings about the paper's real outcomes (PBVS losing the target, IBVS
    at a joint limit) on this task."""
    pbvs, ibvs = cell.get(("pbvs", 1.0)), cell.get(("ibvs", 1.0))
    if pbvs is None or ibvs is None:
        return ""
    lost = "left_field_of_view" in pbvs["statuses"]
    limit = "joint_limit" in ibvs["statuses"]
    return (
        "With the delay, PBVS "
        + ("loses the target on some seeds" if lost else "keeps the target on every seed")
        + f" ({pbvs['statuses']}) and IBVS "
        + ("stops at a joint limit on some seeds" if limit else "reaches no joint limit")
        + f" ({ibvs['statuses']}): "
        + (
            "the delay alone does not explain the paper's real outcomes on this task."
            if not (lost or limit)
            else "the delay brings about part of the paper's real outcomes."
        )
    )
