"""Section 1 of report.md: pixels and depth (Table 1, Figs. 2 and 3) against the runs."""

from __future__ import annotations

from .._setups import INFEASIBLE, MONOCULAR_SCHEMES
from ._border import first_crossing
from ._report_arm import _arm_block
from ._report_sweeps import _sweep_block
from ._report_text import (
    _and,
    _fmt,
    _image_sensing_block,
    _ranges,
    _status_line,
    _two_and_half_d_line,
)
from ._sweeps import SWEEP_LABELS


def _pixels_and_depth_section(
    by: dict, summary: list, figures: dict, sweeps: dict, border: dict | None, setting: dict | None
) -> list:
    """Section 1 (Table 1, Figs. 2 and 3): the outcome against the paper, the border statement,
    where the claims hold in the sweeps, the sensitivity tables."""
    e = "pixels_and_depth"
    ratio = {s: by[(e, s)]["path_ratio"] for s in MONOCULAR_SCHEMES[e]}
    lines = ["## 1. Pixels and depth (Table 1, Figs. 2 and 3)", ""]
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
    lines += _image_sensing_block(by, "pixels_and_depth", "pixels_and_depth_image")
    lines += _arm_block(by, (setting or {}).get("arm", []), "pixels_and_depth")
    if border:
        lines += _border_block(border)
    lines += _pixels_and_depth_claims(sweeps.get(e, {}))
    for f in figures.get(f"{e}_joints", []):
        lines += [f"![{f}]({f})", ""]
    lines += _sweep_block(sweeps.get(e, {}), e, figures)
    return lines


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
