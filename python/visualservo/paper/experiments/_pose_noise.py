"""How well POSIT knows the pose from the experiments' pixels: the reason for the tolerances.

The monocular experiments stop at 5 mm / 0.5 deg on the true pose, not at the library's
0.1 mm / 0.01 deg: the controller only sees POSIT's pose from noisy, quantized pixels. This
module measures the spread of that pose at the desired pose of a task.
"""

from __future__ import annotations

import math

import numpy as np

from ... import _core as core
from .._setups import MonocularSetup


def pose_noise(cdTo, setup: MonocularSetup | None = None, draws: int = 200, seed: int = 1) -> dict:
    """POSIT's pose error at the pose `cdTo` (object in the camera) over `draws` noise draws.

    Each draw projects the setup's target, adds the setup's uniform pixel noise (PixelNoise,
    seeded `seed`), quantizes to the setup's step, and estimates the pose with POSIT as the
    simulation does (no refinement). Returns the median and 95th percentile of the translation
    error (mm) and of the rotation error (deg), and 'draws'.
    """
    setup = setup or MonocularSetup()
    camera, target = setup.camera(), setup.target()
    pixels = camera.project(core.transform_points(cdTo, target))
    noise = core.PixelNoise.uniform(setup.noise_px, setup.noise_px, seed=seed)
    posit = core.Posit(target)
    cdTo = np.asarray(cdTo)
    t_err, r_err = [], []
    for _ in range(draws):
        measured = noise.apply(pixels)
        if setup.quantization > 0:
            measured = core.quantize(measured, setup.quantization)
        estimate = posit.estimate(measured, camera)
        cTo = np.asarray(estimate.cTo)
        t_err.append(1000.0 * float(np.linalg.norm(cTo[:3, 3] - cdTo[:3, 3])))
        dR = cTo[:3, :3].T @ cdTo[:3, :3]
        r_err.append(math.degrees(float(np.linalg.norm(core.thetau(dR)))))
    return {
        "draws": draws,
        "translation_median_mm": float(np.median(t_err)),
        "translation_p95_mm": float(np.percentile(t_err, 95)),
        "rotation_median_deg": float(np.median(r_err)),
        "rotation_p95_deg": float(np.percentile(r_err, 95)),
    }
