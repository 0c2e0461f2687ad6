"""The summary table at the head of report.md: each claim of the paper, the paper's value, the
reproduced value and a verdict, all computed from the runs."""

from __future__ import annotations

from .._setups import MONOCULAR_SCHEMES, STEREO_RUNS
from ._report_text import _fmt, _markdown_table, _ranges

#: The verdicts, from the strongest to the weakest.
VERDICTS = ("holds", "holds in part", "does not hold", "not shown")


def _verdict(default_holds: bool, holds_somewhere: bool) -> str:
    """'holds' when it holds on the paper's task and everywhere swept, 'holds in part' when on
    one of them, 'does not hold' otherwise."""
    if default_holds and holds_somewhere is True:
        return "holds"
    if default_holds or holds_somewhere:
        return "holds in part"
    return "does not hold"


def paired_stereo_motions(stereo_rows: list) -> dict:
    """Stereo image points against disparity on the motions where both converge.

    Returns
    -------
    dict
        'paired': motions where both converge; 'straighter': those where disparity's path ratio
        is below stereo image points'; 'smaller_margin': those where disparity comes closer to a
        PA-10 joint limit (smaller `min_joint_limit_distance`); 'seeds': noise seeds per motion.
    """
    by = {(r["scheme"], r["value"]): r for r in stereo_rows}
    values = sorted({r["value"] for r in stereo_rows})
    paired = [
        v
        for v in values
        if by.get(("stereo_ibvs", v), {}).get("converged") == 1.0
        and by.get(("stereo_disparity", v), {}).get("converged") == 1.0
    ]
    straighter = [
        v
        for v in paired
        if by[("stereo_disparity", v)]["path_ratio"] < by[("stereo_ibvs", v)]["path_ratio"]
    ]
    smaller = [
        v
        for v in paired
        if by[("stereo_disparity", v)]["min_joint_limit_distance"]
        < by[("stereo_ibvs", v)]["min_joint_limit_distance"]
    ]
    seeds = sorted({int(r["runs"]) for r in stereo_rows})
    return {
        "motions": len(values),
        "paired": len(paired),
        "straighter": len(straighter),
        "smaller_margin": len(smaller),
        "seeds": seeds,
    }


def claim_rows(
    by: dict,
    sweeps: dict,
    stereo_rows: list | None = None,
    search: dict | None = None,
    analytic: dict | None = None,
    border: dict | None = None,
) -> list:
    """One row per claim: {'claim', 'paper', 'reproduced', 'verdict'} (verdict in VERDICTS).

    Parameters
    ----------
    by : dict
        {(experiment, scheme): summary row}.
    sweeps : dict
        {experiment: {parameter: sweep rows}}.
    stereo_rows, search, analytic, border : optional
        The stereo motion sweep, the seeded field-of-view search, the analytic results and the
        Table 1 border statement (`reproduce`'s); a claim whose data is missing is 'not shown'.
    """
    rows = []
    t1 = {s: by[("pixels_and_depth", s)] for s in MONOCULAR_SCHEMES["pixels_and_depth"]}
    # Table 1: straighter camera path with 3D information.
    cells = straighter = 0
    for rows_p in sweeps.get("pixels_and_depth", {}).values():
        cell = {(r["scheme"], r["value"]): r for r in rows_p}
        for value in dict.fromkeys(r["value"] for r in rows_p):
            group = [cell[(s, value)] for s in MONOCULAR_SCHEMES["pixels_and_depth"]]
            if any(r["converged"] < 1.0 for r in group):
                continue
            cells += 1
            ib = cell[("ibvs", value)]["path_ratio"]
            straighter += (
                cell[("ibvs_depth", value)]["path_ratio"] < ib
                and cell[("points3d", value)]["path_ratio"] < ib
            )
    default = (
        t1["ibvs_depth"]["path_ratio"] < t1["ibvs"]["path_ratio"]
        and t1["points3d"]["path_ratio"] < t1["ibvs"]["path_ratio"]
    )
    rows.append(
        {
            "claim": "Table 1: camera path straighter with depth and with 3D points (Fig. 3)",
            "paper": "straighter than image points",
            "reproduced": f"path ratio {_fmt(t1['ibvs_depth']['path_ratio'])} (depth), "
            f"{_fmt(t1['points3d']['path_ratio'])} (3D points) against "
            f"{_fmt(t1['ibvs']['path_ratio'])}; straighter in {straighter} of {cells} swept "
            "cells",
            "verdict": _verdict(default, straighter == cells if cells else None),
        }
    )
    # Table 1: image paths more curved with 3D features.
    exc = {s: r["max_pixel_excursion_px"] for s, r in t1.items()}
    curved = min(exc["ibvs_depth"], exc["points3d"]) > exc["ibvs"]
    rows.append(
        {
            "claim": "Table 1: image paths more curved with 3D features (Fig. 2)",
            "paper": "more curved",
            "reproduced": f"largest excursion {_fmt(exc['ibvs_depth'], 1)} / "
            f"{_fmt(exc['points3d'], 1)} px against {_fmt(exc['ibvs'], 1)} px",
            "verdict": "holds" if curved else "does not hold",
        }
    )
    # Table 1: image points push the gantry towards its limits.
    farther = t1["ibvs"]["max_translation_joint_m"] > t1["points3d"]["max_translation_joint_m"]
    band = _joint_limit_band(sweeps.get("pixels_and_depth", {}), "ibvs", ("ibvs_depth", "points3d"))
    rows.append(
        {
            "claim": "Table 1: 3D features keep the gantry from its joint limits",
            "paper": "image points reach a limit",
            "reproduced": "largest prismatic joint "
            f"{_fmt(t1['ibvs']['max_translation_joint_m'], 3)} m (image points) against "
            f"{_fmt(t1['points3d']['max_translation_joint_m'], 3)} m; "
            + (
                f"image points alone stop at a limit for a travel of {band} m"
                if band
                else "no swept travel stops image points alone"
            ),
            "verdict": "holds in part" if farther and band else _verdict(farther, False),
        }
    )
    # Table 1: the object moves towards the border.
    if border:
        default_value = border["default"]["focal_px"]
        rows0 = {
            r["scheme"]: r for r in border["sweeps"]["focal_px"] if r["value"] == default_value
        }
        margin = min(
            border["geometry"]["start"]["border_px"], border["geometry"]["desired"]["border_px"]
        )
        towards = max(rows0[s]["towards_border_px"] for s in MONOCULAR_SCHEMES["pixels_and_depth"])
        pbvs = rows0.get("pbvs")
        pbvs_towards = pbvs is not None and pbvs["towards_border_px"] >= 0.1 * margin
        rows.append(
            {
                "claim": "Table 1: the object moves towards the image border",
                "paper": "towards the border",
                "reproduced": f"the paper's schemes at most {towards:.1f} px nearer than the "
                f"views ({margin:.0f} px margin)"
                + (f"; PBVS {pbvs['towards_border_px']:.0f} px nearer" if pbvs else ""),
                "verdict": "holds"
                if towards >= 0.1 * margin
                else ("holds in part" if pbvs_towards else "does not hold"),
            }
        )
    # Stereo: convergence always achieved.
    if stereo_rows:
        conv = {
            label: (
                sum(r["converged"] == 1.0 for r in stereo_rows if r["scheme"] == label),
                sum(r["scheme"] == label for r in stereo_rows),
            )
            for label, _, _ in STEREO_RUNS
        }
        always = all(k == n for k, n in conv.values())
        rows.append(
            {
                "claim": "Stereo: convergence is always achieved",
                "paper": "always",
                "reproduced": ", ".join(f"{s} {k}/{n} motions" for s, (k, n) in conv.items()),
                "verdict": "holds"
                if always
                else ("holds in part" if any(k for k, _ in conv.values()) else "does not hold"),
            }
        )
        pairs = paired_stereo_motions(stereo_rows)
        rows.append(
            {
                "claim": "Stereo: disparity straighter than stereo image points",
                "paper": "better with 3D information",
                "reproduced": f"straighter on {pairs['straighter']} of {pairs['paired']} motions "
                f"where both converge; nearer a joint limit on {pairs['smaller_margin']} of them",
                "verdict": "holds"
                if pairs["paired"] and pairs["straighter"] == pairs["paired"]
                else ("holds in part" if pairs["straighter"] else "does not hold"),
            }
        )
    st = {k[1]: r for k, r in by.items() if k[0] == "stereo"}
    if st:
        straightest = min(
            st, key=lambda s: st[s]["path_ratio"] if st[s]["status"] == "converged" else 1e9
        )
        rows.append(
            {
                "claim": "Stereo: 3D points give the straightest path",
                "paper": "straightest",
                "reproduced": ", ".join(f"{s} {_fmt(r['path_ratio'])}" for s, r in st.items()),
                "verdict": "holds" if straightest == "points3d" else "does not hold",
            }
        )
    # Table 2.
    t2 = {s: by[("object_pose", s)] for s in MONOCULAR_SCHEMES["object_pose"]}
    lost = t2["pbvs"]["status"] == "left_field_of_view"
    text = f"Table 2 task: PBVS {t2['pbvs']['status']}"
    if search:
        text += (
            f"; lost on {search['pbvs_lost']} of {search['admissible']} random tasks of the "
            "seeded search"
        )
    rows.append(
        {
            "claim": "Table 2: PBVS loses the target (Fig. 9)",
            "paper": "loses the target",
            "reproduced": text,
            "verdict": _verdict(lost, bool(search and search["pbvs_lost"])),
        }
    )
    limit = t2["ibvs"]["status"] == "joint_limit"
    band2 = _joint_limit_band(sweeps.get("object_pose", {}), "ibvs", ("pose_fp",))
    rows.append(
        {
            "claim": "Table 2: IBVS runs into a joint limit",
            "paper": "joint limit",
            "reproduced": f"Table 2 task: IBVS {t2['ibvs']['status']}"
            + (f"; stops at a limit for a travel of {band2} m" if band2 else ""),
            "verdict": _verdict(limit, bool(band2)),
        }
    )
    rows.append(
        {
            "claim": "Table 2: the pose in F_p converges, object origin on a line (eq. 26)",
            "paper": "converges",
            "reproduced": f"{t2['pose_fp']['status']}, origin within "
            f"{_fmt(t2['pose_fp']['origin_line_deviation_mm'])} mm of the line",
            "verdict": "holds" if t2["pose_fp"]["status"] == "converged" else "does not hold",
        }
    )
    if analytic:
        tet = [r for r in analytic["rotation_speed"] if r["target"] == "tetrahedron"]
        sq = [r for r in analytic["rotation_speed"] if r["target"] == "square"]
        err = max(r["relative_error"] for r in tet if r["predicted_rad_s"] > 1e-12)
        sq_half = next(r["omega_rad_s"] for r in sq if r["theta_deg"] == 180.0)
        rows.append(
            {
                "claim": "Eq. (20): rotation speed lambda sin(theta), tetrahedron and square",
                "paper": "exact for both",
                "reproduced": f"tetrahedron to {err:.1e} (relative); square {sq_half:.3f} rad/s "
                "at 180 deg instead of 0",
                "verdict": "holds in part"
                if err < 1e-6 and sq_half > 1e-6
                else _verdict(err < 1e-6, False),
            }
        )
    return rows


def _joint_limit_band(sweeps: dict, scheme: str, others) -> str:
    """The swept gantry travels (m) where `scheme` stops at a joint limit while `others`
    converge on every seed, as ranges; '' when none."""
    travel = sweeps.get("travel_m")
    if not travel:
        return ""
    cell = {(r["scheme"], r["value"]): r for r in travel}
    values = sorted({r["value"] for r in travel})
    band = [
        v
        for v in values
        if cell[(scheme, v)]["status"] == "joint_limit"
        and all(cell[(o, v)]["converged"] == 1.0 for o in others)
    ]
    return _ranges(values, [v in band for v in values]) if band else ""


def summary_block(rows: list) -> list:
    """The summary table's markdown lines, with the count per verdict."""
    counts = {v: sum(r["verdict"] == v for r in rows) for v in VERDICTS}
    return [
        "## Summary",
        "",
        f"{len(rows)} claims: "
        + ", ".join(f"{n} {v}" for v, n in counts.items() if n)
        + " (computed from the runs below; 'holds in part': on the paper's task or in the "
        "swept space, not both).",
        "",
        _markdown_table(rows, ["claim", "paper", "reproduced", "verdict"]),
        "",
    ]
