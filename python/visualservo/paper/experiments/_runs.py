"""Runs: the experiments of Section 4, each a dict of `SimulationResult` with full history."""

from __future__ import annotations

from dataclasses import replace

from ... import _core as core
from ... import paper, targets
from .._setups import (
    FOV_CASE_FOCAL_PX,
    FOV_CASE_TASK,
    MONOCULAR_SCHEMES,
    STEREO_RUNS,
    TASKS,
    MonocularSetup,
    StereoSetup,
)
from .._stereo_motion import stereo_motion


def run_monocular(experiment: str, scheme: str, setup: MonocularSetup | None = None):
    """One run of Table 1 ('pixels_and_depth') or Table 2 ('object_pose') with full history."""
    setup = setup or MonocularSetup()
    cTo, cdTo = TASKS[experiment]
    return core.simulate(scheme, setup.target(), cTo, cdTo, **setup.kwargs())


def pixels_and_depth(setup: MonocularSetup | None = None) -> dict:
    """Experiment 1 (Table 1): {scheme: SimulationResult} for ibvs, ibvs_depth, points3d."""
    return {
        s: run_monocular("pixels_and_depth", s, setup)
        for s in MONOCULAR_SCHEMES["pixels_and_depth"]
    }


def object_pose(setup: MonocularSetup | None = None) -> dict:
    """Experiment 3 (Table 2): {scheme: SimulationResult} for pbvs, ibvs, pose_fp."""
    return {s: run_monocular("object_pose", s, setup) for s in MONOCULAR_SCHEMES["object_pose"]}


def object_pose_fov_case(setup: MonocularSetup | None = None) -> dict:
    """Supplement to experiment 3: {scheme: SimulationResult} on FOV_CASE_TASK (pbvs, ibvs,
    pose_fp), the setup's gantry, sensing and tolerances with an 800 px camera. Here the
    straight camera path of PBVS swings the target out of view, the paper's Fig. 9 outcome."""
    setup = replace(setup or MonocularSetup(), focal_px=FOV_CASE_FOCAL_PX)
    cTo, cdTo = FOV_CASE_TASK
    return {
        s: core.simulate(s, setup.target(), cTo, cdTo, **setup.kwargs())
        for s in MONOCULAR_SCHEMES["object_pose"]
    }


def stereo(setup: StereoSetup | None = None, noise: bool = True, quantized: bool = True) -> dict:
    """Experiment 2 (Figs. 4-8): {label: SimulationResult} of STEREO_RUNS on the PA-10 rig.

    ``noise=False`` drops the pixel noise of section 4.2, ``quantized=False`` the 1-px
    quantization (to tell how much of a metric comes from the measurement errors)."""
    setup = setup or StereoSetup()
    motion = stereo_motion(setup)
    square = targets.square(paper.STEREO_SQUARE_SIDE_M, center=True)
    out = {}
    for label, scheme, gain in STEREO_RUNS:
        kwargs = setup.kwargs(gain)
        if not noise:
            kwargs.pop("noise")
        if not quantized:
            kwargs["quantization"] = 0.0
        out[label] = core.simulate(scheme, square, motion["cTo"], motion["cdTo"], **kwargs)
    return out
