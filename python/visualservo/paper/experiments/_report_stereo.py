"""Section 2 of report.md: pixels and stereo disparity (Figs. 4 to 8) against the runs."""

from __future__ import annotations

import numpy as np

from .._setups import STEREO_RUNS
from ._report_text import _and, _fmt, _status_line
from ._stereo_findings import SATURATION_DEG_S, SATURATION_M_S


def _stereo_section(
    by: dict,
    summary: list,
    figures: dict,
    motion: dict,
    stereo_rows: list | None,
    findings: dict | None,
) -> list:
    """Section 2 (Figs. 4 to 8): our reading of the motion, the outcome against the paper, the
    noise's share of the path ratios, the motion sweep and the findings."""
    lines = ["## 2. Pixels and stereo disparity (Figs. 4 to 8)", ""]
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
        lines += _stereo_motion_sweep_block(motion, stereo_rows, figures)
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
