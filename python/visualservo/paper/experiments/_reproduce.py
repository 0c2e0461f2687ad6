"""`reproduce`: every experiment and sweep, written as figures, CSV, JSON and report.md."""

from __future__ import annotations

import csv
import json
import time
from dataclasses import asdict, replace
from pathlib import Path
from typing import Callable

import numpy as np

from ... import _core as core
from ... import paper, targets
from ..._extras import require
from ...plotting import animate
from .._setups import (
    FOV_CASE_FOCAL_PX,
    FOV_CASE_TASK,
    MONOCULAR_SCHEMES,
    TASKS,
    MonocularSetup,
    StereoSetup,
    desired_border_distance,
)
from .._stereo_motion import stereo_motion
from . import _robustness
from ._analytic import (
    figure_predicted_paths,
    figure_rotation_speed,
    predicted_paths,
    rotation_speed_rows,
)
from ._arm import ARM_FIELDS, arm_rows
from ._border import BORDER_VALUES, border_sweep, figure_border, view_geometry
from ._figures import (
    _figure_images,
    _figure_joints,
    _figure_stereo_motions,
    _figure_stereo_run,
    _figure_sweep,
    _figure_trajectories,
)
from ._fov_search import fov_search
from ._image_sensing import IMAGE_EXPERIMENTS, monocular_image_runs, stereo_image_runs
from ._pose_noise import pose_noise
from ._report import _report
from ._runs import object_pose, object_pose_fov_case, pixels_and_depth, run_monocular, stereo
from ._stereo_findings import (
    disparity_diagnosis,
    feasibility_by_tilt,
    literal_reading,
    spread_runs,
    stall,
)
from ._summary import SUMMARY_FIELDS, _json_safe, summary_row
from ._sweeps import SWEEP_LABELS, SWEEP_VALUES, _quick_values, sweep, sweep_stereo_motions


def _write_csv(path: Path, rows: list, fields=None) -> None:
    fields = list(fields or (rows[0].keys() if rows else []))
    with path.open("w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=fields)
        writer.writeheader()
        for r in rows:
            writer.writerow({k: r.get(k) for k in fields})


def _animation(experiment, runs, target, camera, cdTo, out, quick) -> str:
    """One run of the experiment (its first scheme) animated: camera view and 3D path (GIF)."""
    plt = require("matplotlib.pyplot")

    name = f"{experiment}_animation.gif"
    anim = animate(
        next(iter(runs.values())),
        target,
        camera,
        cdTo=cdTo,
        path=out / name,
        max_frames=10 if quick else 30,
    )
    plt.close(anim._fig)
    return name


def reproduce(
    out_dir, quick: bool = False, progress: Callable[[int, int, str], None] | None = None
) -> dict:
    """Run every experiment and write figures, summary.csv, summary.json, sweeps and report.md.

    Parameters
    ----------
    out_dir : str or Path
        Output folder (created).
    quick : bool
        Every third sweep value (also of the border sweeps), one noise seed instead of eight,
        4 stereo motions instead of 24, and 10 seeds per robustness cell (two levels per error)
        instead of 100.
    progress : callable(done, total, message), optional
        Called before each step and once at the end (done == total).

    Returns
    -------
    dict
        'summary' (list of rows, SUMMARY_FIELDS), 'sweeps' ({experiment: {parameter: rows}}),
        'stereo_motion', 'stereo_motion_sweep', 'analytic', 'fov_search', 'stereo_findings',
        'robustness', 'border' (the Table 1 border statement: the two views' geometry and the
        `border_sweep` rows per parameter), 'files' (names written), 'elapsed_s'.
    """
    matplotlib = require("matplotlib")

    matplotlib.use("Agg")
    start = time.perf_counter()
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    seeds = (1,) if quick else tuple(range(1, 9))
    values = {p: (_quick_values(v) if quick else v) for p, v in SWEEP_VALUES.items()}
    steps = ["pixels_and_depth", "object_pose", "stereo"]
    steps += [f"sweep {e} {p}" for e in MONOCULAR_SCHEMES for p in values]
    steps += ["stereo motion sweep", "robustness", "report"]
    total, done = len(steps), 0

    def tick(message):
        nonlocal done
        if progress is not None:
            progress(done, total, message)
        done += 1

    setup = MonocularSetup()
    summary, figures, files = [], {}, []
    tick("experiment 1: pixels and depth (Table 1)")
    runs1 = pixels_and_depth(setup)
    # 2 1/2 D visual servoing (Malis, Chaumette and Boudet 1999), the hybrid scheme the paper
    # points to and the source of its Table 1 task, on the same gantry and sensing (POSIT).
    runs1["2.5d"] = run_monocular("pixels_and_depth", "2.5d", setup)
    tick("experiment 3: object pose (Table 2)")
    runs3 = object_pose(setup)
    runs3["2.5d"] = run_monocular("object_pose", "2.5d", setup)
    for e, runs, title in (
        ("pixels_and_depth", runs1, "Table 1: image trajectories"),
        ("object_pose", runs3, "Table 2: image trajectories"),
    ):
        summary += [summary_row(e, s, r, camera=setup.camera()) for s, r in runs.items()]
        cdTo = TASKS[e][1]
        wTo = np.asarray(next(iter(runs.values())).wTc[0]) @ TASKS[e][0]
        desired = setup.camera().project(core.transform_points(cdTo, setup.target()))
        figs = _figure_images(runs, title, out, f"{e}_image", desired=desired)
        figs += _figure_trajectories(
            runs,
            f"{e}: camera trajectories",
            out,
            f"{e}_camera_3d",
            setup.target(),
            wTo,
            goal=wTo @ core.inverse(cdTo),
        )
        files += figs
        figures[e] = [f for f in figs if f.endswith(".png")]
        files.append(_animation(e, runs, setup.target(), setup.camera(), TASKS[e][1], out, quick))
    runs_fov = object_pose_fov_case(setup)
    fov_setup = replace(setup, focal_px=FOV_CASE_FOCAL_PX)
    summary += [
        summary_row("object_pose_fov_case", k, r, camera=fov_setup.camera())
        for k, r in runs_fov.items()
    ]
    figs = _figure_images(
        runs_fov,
        "Supplement to Table 2: a task where PBVS loses the target",
        out,
        "object_pose_fov_case_image",
        desired=fov_setup.camera().project(
            core.transform_points(FOV_CASE_TASK[1], fov_setup.target())
        ),
    )
    files += figs
    figures["object_pose_fov_case"] = [f for f in figs if f.endswith(".png")]
    search = fov_search(setup, count=100 if quick else 300)
    tick("experiment 2: stereo (PA-10)")
    stereo_setup = StereoSetup()
    motion = stereo_motion(stereo_setup)
    runs2 = stereo(stereo_setup)
    summary += [summary_row("stereo", k, r, gantry_robot=False) for k, r in runs2.items()]
    # The same runs without the pixel noise, and without noise nor quantization: how much of
    # each metric the measurement errors make (summary rows, no figures).
    stalls = {}
    for experiment, kwargs in (
        ("stereo_noise_free", {"noise": False}),
        ("stereo_exact_pixels", {"noise": False, "quantized": False}),
    ):
        for k, r in stereo(stereo_setup, **kwargs).items():
            summary.append(summary_row(experiment, k, r, gantry_robot=False))
            if not r.converged:
                stalls[(experiment, k)] = stall(r, motion["cdTo"])
    # Each experiment again with image sensing: rendered dots, detected and tracked.
    for e in ("pixels_and_depth", "object_pose"):
        summary += [
            summary_row(IMAGE_EXPERIMENTS[e], k, r, camera=setup.camera())
            for k, r in monocular_image_runs(e, setup).items()
        ]
    summary += [
        summary_row(IMAGE_EXPERIMENTS["stereo"], k, r, gantry_robot=False)
        for k, r in stereo_image_runs(stereo_setup).items()
    ]
    figs = []
    square = targets.square(paper.STEREO_SQUARE_SIDE_M, center=True)
    rig = stereo_setup.kwargs(0.5)["rig"]
    desired_lr = np.stack(rig.project(core.transform_points(motion["cdTo"], square)))
    for label, r in runs2.items():
        figs += _figure_stereo_run(label, r, out, desired=desired_lr)
    first = next(iter(runs2.values()))
    wTo = np.asarray(first.wTc[0]) @ motion["cTo"]
    figs += _figure_trajectories(
        runs2,
        "stereo: end-effector trajectories",
        out,
        "stereo_end_effector_3d",
        square,
        wTo,
        end_effector=True,
        goal=wTo @ core.inverse(motion["cdTo"]) @ core.inverse(stereo_setup.eTc()),
    )
    files += figs
    figures["stereo"] = [f for f in figs if f.endswith(".png")]
    files.append(
        _animation("stereo", runs2, square, paper.stereo_rig(), motion["cdTo"], out, quick)
    )

    sweeps: dict = {}
    for e in MONOCULAR_SCHEMES:
        for p, v in values.items():
            tick(f"sweep {e}: {SWEEP_LABELS[p]}")
            rows = sweep(e, p, v, seeds=seeds, setup=setup)
            sweeps.setdefault(e, {})[p] = rows
            name = f"sweep_{e}_{p}"
            _write_csv(out / f"{name}.csv", rows)
            files += [f"{name}.csv"] + _figure_sweep(rows, e, p, out, name)
    tick("stereo: sensitivity to the reading of the motion")
    stereo_rows = sweep_stereo_motions(stereo_setup, count=4 if quick else 24)
    _write_csv(out / "sweep_stereo_motion.csv", stereo_rows)
    files.append("sweep_stereo_motion.csv")
    files += _figure_stereo_motions(stereo_rows, out, "sweep_stereo_motion")
    figures["stereo_motion_sweep"] = ["sweep_stereo_motion.png"]
    findings = {
        "feasibility": feasibility_by_tilt(stereo_setup),
        "literal": literal_reading(stereo_setup),
        "spread": spread_runs(
            stereo_setup, per_bin=2 if quick else 4, seeds=(1,) if quick else (1, 2, 3)
        ),  # fmt: skip
        "diagnosis": disparity_diagnosis(stereo_setup, count=4 if quick else 24),
    }
    _write_csv(out / "stereo_spread.csv", findings["spread"])
    _write_csv(out / "stereo_disparity_diagnosis.csv", findings["diagnosis"]["rows"])
    files += ["stereo_spread.csv", "stereo_disparity_diagnosis.csv"]
    # Joints against their limits where the paper's joint-limit outcome shows in the sweep.
    for e, first_scheme in (("pixels_and_depth", "ibvs"), ("object_pose", "ibvs")):
        rows = sweeps.get(e, {}).get("travel_m", [])
        cells = {(r["scheme"], r["value"]): r for r in rows}
        band = [
            r["value"]
            for r in rows
            if r["scheme"] == first_scheme
            and r["status"] == "joint_limit"
            and all(
                cells[(s, r["value"])]["converged"] == 1.0
                for s in MONOCULAR_SCHEMES[e]
                if s != first_scheme
            )
        ]
        if band:
            travel_setup = replace(setup, travel_m=band[0])
            runs_j = (
                pixels_and_depth(travel_setup)
                if e == "pixels_and_depth"
                else object_pose(travel_setup)
            )
            name = f"{e}_joints"
            figs = _figure_joints(
                runs_j,
                f"{e}: joints against their limits, gantry travel +-{band[0]:g} m",
                out,
                name,
            )
            files += figs
            figures[f"{e}_joints"] = [f for f in figs if f.endswith(".png")]

    # Section 4.1's border statement on the Table 1 task.
    border_values = {p: (_quick_values(v) if quick else v) for p, v in BORDER_VALUES.items()}
    border_sweeps = {
        p: border_sweep(p, v, seeds=seeds, setup=setup) for p, v in border_values.items()
    }
    for p, rows in border_sweeps.items():
        _write_csv(out / f"border_{p}.csv", rows)
        files.append(f"border_{p}.csv")
    files += figure_border(border_sweeps, out, "border_table1")
    cTo1, cdTo1 = TASKS["pixels_and_depth"]
    border = {
        "default": {"focal_px": setup.focal_px, "edge_m": setup.edge_m},
        "geometry": {
            "start": view_geometry(setup.target(), cTo1, setup.camera()),
            "desired": view_geometry(setup.target(), cdTo1, setup.camera()),
        },
        "sweeps": border_sweeps,
    }
    # Tables 1 and 2 on the simulated Panda arm (when MuJoCo is installed).
    arm = arm_rows(setup)
    if arm is not None:
        _write_csv(out / "panda.csv", arm, ARM_FIELDS)
        files.append("panda.csv")
    tick("robustness to calibration errors and noise (campaigns)")
    robustness = _robustness.run(seeds=10 if quick else 100, quick=quick)
    robustness_files, robustness_lines = _robustness.write(out, robustness)
    files += robustness_files

    # Section 4 of the report: the analytic results on the runs.
    speed_rows = rotation_speed_rows(gain=setup.gain)
    _write_csv(out / "analytic_rotation_speed.csv", speed_rows)
    files += ["analytic_rotation_speed.csv"]
    files += figure_rotation_speed(speed_rows, out, "analytic_rotation_speed")
    paths = predicted_paths(
        setup, TASKS["pixels_and_depth"], schemes=("ibvs", "ibvs_depth", "points3d", "pose_fp")
    )
    files += figure_predicted_paths(paths, out, "analytic_predicted_paths")
    analytic = {
        "dt": setup.dt,
        "rotation_speed": speed_rows,
        "paths": {
            k: {m: v for m, v in e.items() if m.endswith("_mm")} | {"status": e["result"].status}
            for k, e in paths.items()
        },
    }
    tick("summary and report")
    _write_csv(out / "summary.csv", summary, SUMMARY_FIELDS)
    elapsed = time.perf_counter() - start
    meta = {
        "quick": quick,
        "elapsed_s": elapsed,
        "monocular_setup": asdict(setup),
        "stereo_setup": asdict(stereo_setup),
        "stereo_motion": {
            k: (np.asarray(v).tolist() if isinstance(v, np.ndarray) else v)
            for k, v in motion.items()
        },
        "summary": summary,
        "sweeps": sweeps,
        "stereo_motion_sweep": stereo_rows,
        "analytic": analytic,
        "fov_search": search,
        "stereo_findings": findings,
        "border": border,
    }
    (out / "summary.json").write_text(json.dumps(_json_safe(meta), indent=1, allow_nan=False))
    _report(
        out,
        summary,
        figures,
        sweeps,
        motion,
        stereo_rows,
        quick,
        elapsed,
        analytic,
        search,
        findings,
        border=border,
        robustness_lines=robustness_lines,
        setting={
            "fov_desired_border_px": desired_border_distance(
                fov_setup.target(), FOV_CASE_TASK[1], fov_setup.camera()
            ),
            "pose_noise": pose_noise(TASKS["pixels_and_depth"][1], setup),
            "setup": setup,
            "stereo_setup": stereo_setup,
            "stereo_stalls": stalls,
            "arm": arm,
            "robustness": {k: s for k, (_, s) in robustness.items()},
            "travel_m": setup.travel_m,
            "tolerance_translation": setup.tolerance_translation,
            "object_pose": {
                name: view_geometry(setup.target(), T, setup.camera())
                for name, T in zip(("start", "desired"), TASKS["object_pose"])
            },
        },
    )
    files += ["summary.csv", "summary.json", "report.md"]
    if progress is not None:
        progress(total, total, "done")
    return {
        "summary": summary,
        "sweeps": sweeps,
        "stereo_motion": motion,
        "stereo_motion_sweep": stereo_rows,
        "analytic": analytic,
        "fov_search": search,
        "stereo_findings": findings,
        "robustness": {k: summary for k, (_, summary) in robustness.items()},
        "border": border,
        "files": files,
        "elapsed_s": elapsed,
    }
