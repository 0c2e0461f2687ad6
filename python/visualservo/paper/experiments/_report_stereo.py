"""Section 2 of report.md: pixels and stereo disparity (Figs. 4 to 8) against the runs."""

from __future__ import annotations

import numpy as np

from ... import paper
from .._setups import STEREO_RUNS
from ._report_summary import paired_stereo_motions
from ._report_text import _and, _fmt, _image_sensing_block, _status_line
from ._stereo_findings import SATURATION_DEG_S, SATURATION_M_S


def _stereo_section(
    by: dict,
    summary: list,
    figures: dict,
    motion: dict,
    stereo_rows: list | None,
    findings: dict | None,
    setting: dict | None = None,
) -> list:
    """Section 2 (Figs. 4 to 8): our reading of the motion, the outcome against the paper, the
    noise's share of the path ratios, the runs that stall, the motion sweep, the paper's noise
    against the noise levels of section 5, and the findings."""
    lines = ["## 2. Pixels and stereo disparity (Figs. 4 to 8)", ""]
    lines += [
        f"Our reading of the motion (the paper gives only its size): a rotation of "
        f"{motion['rotation_deg']:.1f} deg (the angle of roll-pitch-yaw (72, 57, 50) "
        f"deg) about an axis {motion['tilt_deg']:.1f} deg from the optical axis and a "
        f"{motion['translation_m'] * 1000:.0f} mm translation, chosen by a seeded "
        "search so that the square stays in both 200 x 200 images at both ends "
        f"(initial border distance {motion['border_px']:.1f} px), ending at a desired view "
        "that the paper does not give either: the square facing the rig, centred, "
        f"{_fmt(_desired_depth(motion), 2)} m ahead (`StereoSetup.desired_depth_m`). The "
        "literal roll-pitch-yaw tilt would put the target out of the rig's narrow view (see "
        "below).",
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
    lines += _image_sensing_block(by, "stereo", "stereo_image")
    st = (setting or {}).get("stereo_setup")
    lines += _stall_line(
        (setting or {}).get("stereo_stalls") or {},
        by,
        st.tolerance_translation if st is not None else None,
    )
    if stereo_rows:
        lines += _stereo_motion_sweep_block(motion, stereo_rows, figures)
    lines += _noise_levels_line(((setting or {}).get("robustness") or {}).get("stereo"))
    if findings:
        lines += _stereo_findings_block(findings)
    return lines


def _stereo_motion_sweep_block(motion: dict, stereo_rows: list, figures: dict) -> list:
    """How the stereo schemes fare over the best candidate readings of the motion
    (`sweep_stereo_motion.csv`)."""
    lines = [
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
    pairs = paired_stereo_motions(stereo_rows)
    lines += [
        "",
        f"Each motion runs with {_and([str(s) for s in pairs['seeds']])} noise seed(s) "
        "(column `runs`). On the "
        f"{pairs['paired']} of {pairs['motions']} motions where stereo image points and "
        "disparity both converge, disparity's path is the straighter on "
        f"{pairs['straighter']} and comes nearer a PA-10 joint limit (smaller "
        f"`min_joint_limit_distance`) on {pairs['smaller_margin']}: its advantage in path and "
        "its cost in joint margin hold on those counts, not on every motion.",
    ]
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
        + (", and only on part of them for the others." if len(always) < len(STEREO_RUNS) else "."),
        "",
    ]
    return lines


def _noise_levels_line(summary) -> list:
    """The paper's pixel noise (+-1 px on u, +-2 px on v: the nominal runs) against section 5's
    pixel-noise levels, which put the same noise on u and v (`robustness.csv`)."""
    if summary is None or len(summary) == 0:
        return []
    u_px, v_px = paper.STEREO_NOISE_PX
    rows = summary.to_dict("records")
    base = {
        r["scheme"]: r for r in rows if r["perturbation"] == "focal_length" and r["level"] == 0.0
    }
    noise = {(r["scheme"], r["level"]): r for r in rows if r["perturbation"] == "pixel_noise"}
    levels = sorted({lv for _, lv in noise})
    parts = []
    for scheme in dict.fromkeys(r["scheme"] for r in rows):
        if scheme not in base:
            continue
        cells = [
            f"+-{lv:g} px {noise[(scheme, lv)]['converged']}/{noise[(scheme, lv)]['runs']}"
            for lv in levels
            if (scheme, lv) in noise
        ]
        parts.append(
            f"{scheme}: paper's noise {base[scheme]['converged']}/{base[scheme]['runs']}, "
            + ", ".join(cells)
        )
    text = (
        f"**The paper's noise against the noise levels of section 5.** The nominal runs use "
        f"the paper's noise, +-{u_px:g} px on u and +-{v_px:g} px on v; section 5's pixel-noise "
        "levels put the same noise on u and v (converged / runs, `robustness.csv`): "
        + "; ".join(parts)
        + "."
    )
    d = "stereo_disparity"
    same_v = (d, v_px) in noise and d in base
    if same_v:
        at_v, nominal = noise[(d, v_px)], base[d]
        text += (
            f" The +-{v_px:g} px level differs from the paper's noise only by the noise on u "
            f"(+-{v_px:g} against +-{u_px:g} px), so "
            + (
                f"disparity's drop from {nominal['converged']}/{nominal['runs']} to "
                f"{at_v['converged']}/{at_v['runs']} there comes from the noise on u, the "
                "coordinate the disparity u_left - u_right is made of."
                if at_v["rate"] < nominal["rate"]
                else "disparity does not suffer from the larger noise on u."
            )
        )
    return [text, ""]


def _desired_depth(motion: dict) -> float:
    """Distance (m) of the square from the rig in the desired view of the motion."""
    return float(np.linalg.norm(np.asarray(motion["cdTo"])[:3, 3]))


def _stall_line(stalls: dict, by: dict, tolerance_m: float | None) -> list:
    """Why a noise-free stereo run ends without converging (`_stereo_findings.stall`)."""
    lines = []
    for (experiment, label), s in stalls.items():
        exact = by.get(("stereo_exact_pixels", label))
        noisy = by.get(("stereo", label))
        text = (
            f"`{experiment}` {label} ends {s['status']}: from {s['constant_since_s']:.1f} s on "
            f"its feature error stays at {s['error_norm']:.2f} px (unchanged to 1e-9), the rig "
            f"{s['translation_error_mm']:.1f} mm from the goal"
            + ("" if tolerance_m is None else f" (tolerance {1000 * tolerance_m:g} mm)")
            + f" and "
            f"{s['creep_mm']:.2f} mm nearer at the end: a dead zone of the 1-px quantization "
            "(whole-pixel residuals whose commanded motion is too small to change any pixel)"
        )
        if exact is not None and exact["status"] == "converged":
            text += f"; without quantization it converges in {_fmt(exact['time_s'], 1)} s"
        if noisy is not None and noisy["status"] == "converged":
            text += (
                f", and with the paper's noise in {_fmt(noisy['time_s'], 1)} s (the noise "
                "dithers the quantization)"
            )
        lines += [text + ".", ""]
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
        + (
            ". The literal roll-pitch-yaw reading (axis "
            f"{lit['tilt_deg']:.1f} deg from the optical axis) is infeasible for every "
            f"translation direction tried (best border {lit['best_border_px']:.0f} px), with the "
            f"desired view of our reading (square facing the rig, centred, "
            f"{lit.get('desired_depth_m', 0.5):g} m ahead); ending instead "
            + ", ".join(
                f"{d:g} m ahead: best border {_fmt(b, 0)} px"
                for d, b in lit.get("by_depth", {}).items()
            )
            + "."
            if lit["best_border_px"] < 0
            else ". The literal roll-pitch-yaw reading is feasible for some translation "
            f"directions (best border {lit['best_border_px']:.0f} px)."
        ),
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
