"""Robustness of the paper's three experiments to calibration errors and noise.

The paper's abstract says camera calibration "is assumed, at least coarsely", that IBVS "has been
found generally satisfactory and robust in the presence of camera and hand-eye calibration
errors", and section 3.5 that the pose law is stable when L^-1 L > 0, "surely met ... in the
absence of calibration errors". This module measures how far that holds: the three experiments
of Section 4 (Table 1 on the gantry, Table 2 on the gantry, the stereo motion on the PA-10, each
with the setups of `visualservo.paper.experiments`: POSIT or the rig for the 3D data, noise,
quantization, rates) under the errors of `visualservo.campaign` (focal length, principal point,
hand-eye rotation and translation, pixel noise, stereo baseline, target model, unmodelled radial
distortion), N seeds per cell
(each seed draws the pixel noise and the direction of the error), through campaigns. Success
rates carry Wilson 95% intervals, median times bootstrap 95% intervals.

A level is *robust* when the success rate's Wilson 95% interval lies above `CONFIDENT_RATE`
(0.9: its lower bound is at least 0.9), *not robust* when it lies below (its upper bound is
under 0.9), *undecided* otherwise (too few seeds: 35 successes out of 35 are needed for a lower
bound of 0.9). A claim "holds up to" the largest level robust with every smaller one, and "fails
from" the smallest level not robust.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ... import campaign as campaign_module
from ... import paper, targets, tasks
from ..._extras import require
from .._setups import MONOCULAR_SCHEMES, MonocularSetup, StereoSetup
from .._stereo_motion import stereo_motion

#: Lower Wilson bound of the success rate that counts as "robust" at a level.
CONFIDENT_RATE = 0.9

#: Perturbations and levels of the monocular experiments (focal level 0 is the baseline).
MONOCULAR_PERTURBATIONS = {
    "focal_length": ("focal_length", [0.0, 0.1, 0.2, 0.4]),
    "principal_point": ("principal_point", [10.0, 25.0, 50.0]),
    "hand_eye_rotation": ("hand_eye_rotation", [2.0, 5.0, 10.0]),
    "hand_eye_translation": ("hand_eye_translation", [0.01, 0.03]),
    "pixel_noise": ("pixel_noise", [1.0, 2.0, 4.0]),
    "target_model": ("target_model", [0.003, 0.01]),
    "distortion": ("distortion", [-0.1, -0.3]),
}
#: The stereo experiment adds the baseline error. Lens distortion is not run on the rig: the
#: rectified rig model has undistorted images by definition (it refuses a distorted camera,
#: every such cell would be 'invalid_setup', not a failure of the scheme).
STEREO_PERTURBATIONS = {
    **{k: v for k, v in MONOCULAR_PERTURBATIONS.items() if k != "distortion"},
    "stereo_baseline": ("stereo_baseline", [0.05, 0.1, 0.2]),
}
#: The errors of the abstract's "robust in the presence of camera and hand-eye calibration
#: errors" (camera intrinsics and hand-eye), and the image-based scheme of each experiment.
CALIBRATION_ERRORS = (
    "focal_length",
    "principal_point",
    "hand_eye_rotation",
    "hand_eye_translation",
)
IMAGE_BASED = {"pixels_and_depth": "ibvs", "object_pose": "ibvs", "stereo": "stereo_ibvs"}
#: The paper's laws with 3D features (section 3.5's stability statement is about them).
THREE_D_SCHEMES = ("ibvs_depth", "points3d", "pose_fp", "stereo_disparity")
UNITS = {
    "focal_length": "relative",
    "principal_point": "px",
    "hand_eye_rotation": "deg",
    "hand_eye_translation": "m",
    "pixel_noise": "px",
    "target_model": "m",
    "stereo_baseline": "relative",
    "distortion": "k1",
}
STEREO_SCHEMES = ("stereo_ibvs", "points3d", "stereo_disparity")


def _spec(name, schemes, task, robot, options, perturbations, seeds, quick) -> dict:
    chosen = {}
    for label, (kind, levels) in perturbations.items():
        if quick and len(levels) > 2:
            levels = [levels[0], levels[-1]]
        chosen[label] = {"kind": kind, "levels": list(levels)}
    return {
        "campaign": {
            "name": name,
            "seed": 2003,
            "seeds": int(seeds),
            "chunk_size": max(1, int(seeds)),
            "schemes": list(schemes),
        },
        "options": options,
        "tasks": {task: {"kind": "benchmark", "benchmark": task, "robot": robot}},
        "perturbations": chosen,
    }


def campaigns(seeds: int = 100, quick: bool = False) -> dict:
    """{experiment: Campaign} of the three experiments with the paper's setups."""
    mono = MonocularSetup()
    mono_options = {
        "gain": mono.gain,
        "dt": mono.dt,
        "rate_2d": mono.rate_2d,
        "rate_3d": mono.rate_3d,
        "three_d": "estimated",
        "quantization": mono.quantization,
        "noise_px": mono.noise_px,
        "tolerance_translation": mono.tolerance_translation,
        "tolerance_rotation": math.radians(mono.tolerance_rotation_deg),
        "max_time": mono.max_time,
    }
    st = StereoSetup()
    motion = stereo_motion(st)
    stereo_task = tasks.BenchmarkTask(
        name="stereo_motion",
        source="Cervera et al. 2003, section 4.2 (rig, noise, motion size); motion as in "
        "visualservo.paper.experiments",
        description="the stereo experiment's motion on the PA-10",
        target=np.asarray(targets.square(paper.STEREO_SQUARE_SIDE_M, center=True)),
        cTo=np.asarray(motion["cTo"]),
        cdTo=np.asarray(motion["cdTo"]),
        camera=paper.stereo_rig().camera,
        baseline=paper.STEREO_BASELINE_M,
        eTc=st.eTc(),
        sensor="rig",
        pa10_start="home",  # the arm at home at the start, as in the stereo experiment
    )
    stereo_options = {
        "gain": 0.5,
        "dt": st.dt,
        "rate_2d": paper.STEREO_RATE_HZ,
        "three_d": "estimated",
        "quantization": st.quantization,
        "noise_px": list(st.noise_px),
        "tolerance_translation": st.tolerance_translation,
        "tolerance_rotation": math.radians(st.tolerance_rotation_deg),
        "max_time": st.max_time,
    }
    out = {
        "pixels_and_depth": campaign_module.Campaign(
            _spec(
                "robustness_pixels_and_depth",
                MONOCULAR_SCHEMES["pixels_and_depth"],
                "table1",
                "gantry",
                mono_options,
                MONOCULAR_PERTURBATIONS,
                seeds,
                quick,
            )
        ),
        "object_pose": campaign_module.Campaign(
            _spec(
                "robustness_object_pose",
                MONOCULAR_SCHEMES["object_pose"],
                "table2",
                "gantry",
                mono_options,
                MONOCULAR_PERTURBATIONS,
                seeds,
                quick,
            )
        ),
        "stereo": campaign_module.Campaign(
            _spec(
                "robustness_stereo",
                STEREO_SCHEMES,
                "stereo_motion",
                "pa10",
                stereo_options,
                STEREO_PERTURBATIONS,
                seeds,
                quick,
            ),
            extra_tasks={"stereo_motion": stereo_task},
        ),
    }
    return out


def holds_up_to(rows) -> tuple:
    """(largest level robust with every smaller one, or None; smallest level not robust, or
    None), from summary rows (level, rate_low, rate_high) of one scheme and perturbation."""
    held, failed, chain = None, None, True
    # Levels by magnitude (the distortion levels k1 are negative).
    for r in sorted(rows, key=lambda r: abs(r["level"])):
        if r["rate_high"] < CONFIDENT_RATE and failed is None:
            failed = r["level"]
        chain = chain and r["rate_low"] >= CONFIDENT_RATE
        if chain:
            held = r["level"]
    return held, failed


def verdict(rows, unit: str) -> str:
    """A sentence: how far robustness holds over `rows` (see `holds_up_to`)."""
    held, failed = holds_up_to(rows)
    top = max((r["level"] for r in rows), key=abs)
    parts = []
    if held is not None:
        parts.append(
            "holds at every level tested" if held == top else f"holds up to {held:g} {unit}"
        )
    if failed is not None:
        parts.append(f"fails from {failed:g} {unit}")
    if not parts or (held != top and failed is None):
        parts.append(
            "undecided" + (" beyond" if held is not None else "") + " (intervals straddle 0.9)"
        )
    return ", ".join(parts)


def run(seeds: int = 100, quick: bool = False, progress=None) -> dict:
    """Run the three campaigns; returns {experiment: (frame, summary)}; `progress(done, total,
    message)` is called per experiment."""
    out = {}
    chosen = campaigns(seeds, quick)
    for i, (name, campaign) in enumerate(chosen.items()):
        if progress is not None:
            progress(i, len(chosen), f"robustness: {name} ({campaign.n_runs} runs)")
        frame = campaign_module.run_campaign(campaign, progress=False)
        out[name] = (frame, campaign_module.summarize(frame))
    return out


def _baseline(summary):
    """Summary rows of the no-error baseline (focal_length level 0), by scheme."""
    rows = summary[(summary["perturbation"] == "focal_length") & (summary["level"] == 0.0)]
    return {r["scheme"]: r for r in rows.to_dict("records")}


def write(out_dir, results: dict) -> tuple:
    """robustness.csv, one figure per experiment and perturbation; returns (files, lines of the
    report's robustness section)."""
    pd = require("pandas")

    out = Path(out_dir)
    frames = []
    files = []
    figures = {}
    for name, (_, summary) in results.items():
        # The time to converge applies to every converged run: its count is `converged`.
        s = summary.drop(columns=["time_to_converge_count"])
        s.insert(0, "experiment", name)
        frames.append(s)
        figs = campaign_module.plot(summary, out, prefix=f"robustness_{name}", units=UNITS)
        files += figs
        figures[name] = figs
    table = pd.concat(frames, ignore_index=True)
    table.to_csv(out / "robustness.csv", index=False)
    files.append("robustness.csv")
    seeds = int(table["runs"].max())
    lines = [
        "## 5. Calibration errors (section 3.5 and the abstract): robustness campaigns",
        "",
        'The abstract assumes calibration "at least coarsely" and says IBVS is robust to camera',
        "and hand-eye calibration errors; section 3.5 proves stability without calibration",
        "errors. Here each experiment of Section 4 runs with its setup (POSIT or the rig for the",
        f"3D data, noise, quantization, rates, the robot) under each error, {seeds} seeds per",
        "cell (each seed draws the pixel noise and the direction of the error; `visualservo.",
        "campaign`). Success rates with Wilson 95% intervals. A level is robust when the",
        f"interval lies above {CONFIDENT_RATE:g}, not robust when it lies below; robustness",
        "*holds up to* the largest level robust with every smaller one and *fails from* the",
        "smallest level not robust; between them the intervals straddle the threshold",
        "(undecided). Every cell is in `robustness.csv` (with its statuses); figures",
        "`robustness_*.png` (rate and median time to converge against the error, bands for the",
        "intervals).",
        "",
    ]
    if seeds < 35:
        lines += [
            f"With {seeds} seeds per cell (`--quick`) even 100% success has a Wilson lower bound",
            "under 0.9 (35 of 35 are needed): the verdicts below stay undecided; the full run",
            "uses 100 seeds.",
            "",
        ]
    lines += _claims_summary(results)
    exceptions = []
    for name, (_, summary) in results.items():
        base = _baseline(summary)
        lines.append(f"### {name}")
        lines.append("")
        for scheme in dict.fromkeys(summary["scheme"]):
            b = base.get(scheme)
            if b is not None:
                lines.append(
                    f"- **{scheme}**, no calibration error: success {b['rate']:.2f} "
                    f"[{b['rate_low']:.2f}, {b['rate_high']:.2f}] ({b['statuses']})."
                )
            for pert in dict.fromkeys(summary["perturbation"]):
                rows = summary[(summary["scheme"] == scheme) & (summary["perturbation"] == pert)]
                rows = rows.to_dict("records")
                if pert != "focal_length" and b is not None:
                    rows = [dict(b, level=0.0)] + rows
                unit = UNITS.get(pert, "")
                detail = ", ".join(
                    f"{r['level']:g}: {r['rate']:.2f} [{r['rate_low']:.2f}, {r['rate_high']:.2f}]"
                    for r in sorted(rows, key=lambda r: abs(r["level"]))
                )
                text = verdict(rows, unit)
                lines.append(f"  - {pert}: {text} (level {unit}: success [95%]: {detail}).")
                if text != "holds at every level tested":
                    worst = min(rows, key=lambda r: (r["rate"], -r["level"]))
                    exceptions.append(
                        f"{name} / {scheme} / {pert}: {text} (at {worst['level']:g} {unit}: "
                        f"{worst['statuses']})"
                    )
        lines.append("")
        lines += [f"![{f}]({f})" for f in figures[name]]
        lines.append("")
    total = sum(len(set(s["scheme"])) * len(set(s["perturbation"])) for _, s in results.values())
    lines += [
        "### How far the robustness claims hold",
        "",
        f"Over the ranges tested, {total - len(exceptions)} of {total} (experiment, scheme, "
        "error) combinations succeed at every level with a Wilson lower bound of at least "
        f"{CONFIDENT_RATE:g}; the others:",
        "",
    ]
    lines += [f"- {e}" for e in exceptions] or ["- none"]
    lines.append("")
    return files, lines


def _rows_with_baseline(summary, scheme, pert):
    """Summary rows of one scheme and error, with the no-error baseline as level 0."""
    base = _baseline(summary).get(scheme)
    rows = summary[(summary["scheme"] == scheme) & (summary["perturbation"] == pert)]
    rows = rows.to_dict("records")
    if pert != "focal_length" and base is not None:
        rows = [dict(base, level=0.0)] + rows
    return rows


def _claims_summary(results: dict) -> list:
    """How far the paper's two calibration statements hold, computed from the verdicts: the
    abstract's image-based robustness to camera and hand-eye errors, and section 3.5's
    stability of the 3D-feature laws (stated without calibration errors) under them."""
    abstract, three_d, other = [], [], []
    for name, (_, summary) in results.items():
        for scheme in dict.fromkeys(summary["scheme"]):
            for pert in CALIBRATION_ERRORS:
                if pert not in set(summary["perturbation"]):
                    continue
                rows = _rows_with_baseline(summary, scheme, pert)
                text = verdict(rows, UNITS.get(pert, ""))
                entry = (name, scheme, pert, text)
                if IMAGE_BASED.get(name) == scheme:
                    abstract.append(entry)
                elif scheme in THREE_D_SCHEMES:
                    three_d.append(entry)
                else:
                    other.append(entry)

    def tally(entries):
        everywhere = "holds at every level tested"
        held = [e for e in entries if e[3] == everywhere]
        other = [f"{n} / {s} / {p}: {t}" for n, s, p, t in entries if t != everywhere]
        return held, other

    a_held, a_other = tally(abstract)
    t_held, t_other = tally(three_d)
    o_held, o_other = tally(other)
    top = {p: max(lv for lv in MONOCULAR_PERTURBATIONS[p][1]) for p in CALIBRATION_ERRORS}
    ranges = ", ".join(f"{p} up to {top[p]:g} {UNITS[p]}" for p in CALIBRATION_ERRORS)
    lines = [
        f"**How far the statements hold** (camera and hand-eye errors tested: {ranges}). "
        f"The abstract's image-based robustness: the image-based scheme of each experiment "
        f"holds at every level in {len(a_held)} of {len(abstract)} (experiment, error) cases"
        + ("." if not a_other else "; not in: " + "; ".join(a_other) + ".")
        + " Section 3.5's stability of the laws with 3D features, proved without calibration "
        f"errors: they hold at every level in {len(t_held)} of {len(three_d)} cases"
        + ("." if not t_other else "; not in: " + "; ".join(t_other) + ".")
        + (
            f" Classic PBVS, for comparison: {len(o_held)} of {len(other)}"
            + ("." if not o_other else "; not in: " + "; ".join(o_other) + ".")
            if other
            else ""
        )
        + " Calibration is thus needed only coarsely where these verdicts say 'holds', and "
        "the errors where a scheme fails are listed with their statuses below.",
        "",
    ]
    return lines
