"""Photometric visual servoing helpers (Collewet and Marchand 2011): textures, the standard
task, and the convergence domain over a grid of initial displacements.

The C++ core does the work: ``TexturedPlane`` renders the plane (bilinear sampling through the
exact plane homography), ``PhotometricFeatures`` is the feature (s = the intensities,
L = -(dI/dx L_x + dI/dy L_y)), ``simulate_photometric`` the closed loop. Poses are (4, 4)
float64 arrays (``cTo``: the plane's frame in the camera frame), metres and radians.
"""

from __future__ import annotations

import numpy as np

from . import _checks, _core
from ._extras import require

__all__ = ["camera", "convergence_domain", "desired_pose", "displaced", "plane", "smooth_texture"]


def smooth_texture(shape=(300, 400), seed=0, blur=6.0):
    """A seeded smooth random texture, float64 (rows, cols) in [0, 1].

    White noise blurred by a Gaussian of ``blur`` texels (standard deviation), rescaled to
    [0.1, 0.9]: the low-frequency texture photometric servoing needs to converge.
    """
    cv2 = require("cv2")

    shape = tuple(_checks.integer(k, "shape", minimum=2, maximum=100_000) for k in shape)
    if len(shape) != 2:
        raise ValueError(f"shape: expected (rows, cols), got {shape}")
    seed = _checks.integer(seed, "seed", minimum=0)
    # A blur wider than the texture leaves it constant (no gradient): refused, as its cost.
    blur = _checks.real_number(blur, "blur", minimum=0.0, strict=True, maximum=max(shape))
    rng = np.random.default_rng(seed)
    noise = rng.uniform(0.0, 1.0, size=shape)
    t = cv2.GaussianBlur(noise, (0, 0), sigmaX=blur, sigmaY=blur, borderType=cv2.BORDER_REFLECT)
    t = (t - t.min()) / (t.max() - t.min())
    return 0.1 + 0.8 * t


def camera():
    """The 160 x 120 camera of the photometric experiments (a_u = a_v = 200 px)."""
    return _core.Camera(200.0, 200.0, 79.5, 59.5, width=160, height=120)


def plane(seed=0):
    """A 0.8 x 0.6 m textured plane (smooth_texture(seed)), background 0.5."""
    return _core.TexturedPlane(smooth_texture(seed=seed), 0.8, 0.6, 0.5)


def desired_pose():
    """The desired pose cdTo: the plane 0.5 m ahead, slightly tilted."""
    return _core.pose([0.0, 0.0, 0.5], [0.05, -0.04, 0.1])


def displaced(cdTo, translation, rotation):
    """cTo of the camera displaced from the desired one by ``translation`` (m) and
    ``rotation`` (u theta, rad), both in the desired camera frame: cTo = (cdTc)^-1 cdTo with
    cdTc = pose(translation, rotation)."""
    cdTo = _checks.pose(cdTo, "cdTo")
    translation = _checks.real_array(translation, "translation", (3,))
    rotation = _checks.real_array(rotation, "rotation", (3,))
    return _core.compose(_core.inverse(_core.pose(translation, rotation)), cdTo)


def convergence_domain(
    translations,
    rotations,
    translation_axis=0,
    rotation_axis=2,
    camera_=None,
    plane_=None,
    cdTo=None,
    **options,
):
    """Run simulate_photometric on a grid of initial displacements.

    Parameters
    ----------
    translations : array_like, shape (n,)
        Displacements (m) of the camera along ``translation_axis`` (0, 1, 2: x, y, z of the
        desired camera frame).
    rotations : array_like, shape (m,)
        Rotations (rad) about ``rotation_axis``.
    camera_, plane_, cdTo : optional
        Default: ``camera()``, ``plane()``, ``desired_pose()``.
    **options
        Passed to ``simulate_photometric`` (gain, mu, interaction, max_iterations, ...).

    Returns
    -------
    dict
        'status' (m, n) array of str, 'converged' (m, n) bool, 'iterations' (m, n) int,
        'corner_error_px' (m, n) float (final largest image displacement of the plane's
        corners), 'translations', 'rotations'.
    """
    cam = camera_ if camera_ is not None else camera()
    pl = plane_ if plane_ is not None else plane()
    goal = cdTo if cdTo is not None else desired_pose()
    translations = np.asarray(translations, dtype=float)
    rotations = np.asarray(rotations, dtype=float)
    shape = (rotations.size, translations.size)
    status = np.empty(shape, dtype=object)
    iterations = np.zeros(shape, dtype=int)
    corner = np.zeros(shape)
    options.setdefault("record_history", False)
    for i, rot in enumerate(rotations):
        for j, tr in enumerate(translations):
            t = np.zeros(3)
            t[translation_axis] = tr
            w = np.zeros(3)
            w[rotation_axis] = rot
            r = _core.simulate_photometric(cam, pl, displaced(goal, t, w), goal, **options)
            status[i, j] = r.status
            iterations[i, j] = r.iterations
            corner[i, j] = r.corner_error_px
    return {
        "status": status,
        "converged": status == "converged",
        "iterations": iterations,
        "corner_error_px": corner,
        "translations": translations,
        "rotations": rotations,
    }
