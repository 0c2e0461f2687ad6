"""The experiments with image sensing: rendered dots, detected and tracked
(``simulate(..., sensing="image")``), beside the geometric runs on projected points."""

from __future__ import annotations

import math

from ... import _simulate, paper, targets
from .._setups import MONOCULAR_SCHEMES, STEREO_RUNS, TASKS, MonocularSetup, StereoSetup
from .._stereo_motion import stereo_motion

#: Summary experiment name of each experiment's image-sensing runs.
IMAGE_EXPERIMENTS = {
    "pixels_and_depth": "pixels_and_depth_image",
    "object_pose": "object_pose_image",
    "stereo": "stereo_image",
}


def monocular_image_runs(experiment: str, setup: MonocularSetup | None = None) -> dict:
    """{scheme: ImageSimulationResult} of Table 1 ('pixels_and_depth') or Table 2
    ('object_pose') with rendered dots at the tetrahedron's vertices.

    The setup's camera, gantry, gain, control period, tolerances and budget; the pixels are the
    detected dot centroids (sub-pixel, from the rendered image: no added noise nor
    quantization), the 3D data POSIT on them at every step (the renderer runs at the control
    rate).
    """
    setup = setup or MonocularSetup()
    cTo, cdTo = TASKS[experiment]
    return {
        s: _simulate.simulate(
            s,
            setup.target(),
            cTo,
            cdTo,
            sensing="image",
            camera=setup.camera(),
            robot=setup.robot(),
            gain=setup.gain,
            dt=setup.dt,
            tolerance_translation=setup.tolerance_translation,
            tolerance_rotation=math.radians(setup.tolerance_rotation_deg),
            max_time=setup.max_time,
        )
        for s in MONOCULAR_SCHEMES[experiment]
    }


def stereo_image_runs(setup: StereoSetup | None = None) -> dict:
    """{label: ImageSimulationResult} of STEREO_RUNS on the PA-10 with the rig's two images
    rendered and the square's dots tracked in both (our reading of the motion, the setup's
    gains, rate, tolerances and budgets; no added noise nor quantization)."""
    setup = setup or StereoSetup()
    motion = stereo_motion(setup)
    square = targets.square(paper.STEREO_SQUARE_SIDE_M, center=True)
    out = {}
    for label, scheme, gain in STEREO_RUNS:
        kw = setup.kwargs(gain)
        out[label] = _simulate.simulate(
            scheme,
            square,
            motion["cTo"],
            motion["cdTo"],
            sensing="image",
            rig=kw["rig"],
            robot=kw["robot"],
            eTc=kw["eTc"],
            gain=gain,
            dt=kw["dt"],
            tolerance_translation=kw["tolerance_translation"],
            tolerance_rotation=kw["tolerance_rotation"],
            max_time=kw["max_time"],
        )
    return out
