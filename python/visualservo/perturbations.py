"""Seeded perturbed variants of the classic tasks, and their success rates with Wilson intervals.

A classic task of `visualservo.tasks` is perfectly centred and noise-free, which can hide an
instability that the smallest departure reveals (the partitioned law below). A *perturbation
spec* names what is perturbed and by how much; every seed draws one variant of the task:

- ``target_offset_m``: the target points are shifted (in the object frame) by this distance in
  a random direction, at the start and at the goal alike (the target's centre leaves the axis
  the task rotates about);
- ``camera_offset_m``: the initial camera is moved by this distance in a random direction;
- ``camera_rotation_deg``: ... and turned by this angle about a random axis;
- ``pixel_noise_px``: uniform pixel noise of this half-width on u and v (`PixelNoise`, seeded
  with the variant's seed), with the convergence tolerances relaxed to `NOISY_TOLERANCES`
  (a noisy run cannot come within 0.1 mm of the goal);
- ``depth_error``: the controller's 3D data (depths, points, pose translation) is scaled by
  ``1 + depth_error`` (``depth_scale`` of `simulate`), a relative error of the depths.

`run_perturbed` runs every scheme on every task under each *kind* of perturbation alone (one
variant family per key of the spec), over ``seeds`` seeds, and returns one row per (task,
kind, scheme): the number of converged runs, the 95 % Wilson interval of the success rate and
the statuses. `partitioned_lateral_offset` measures the partitioned-IBVS instability: the
sideways swing of the camera on a rotation about the optical axis with the target off the axis.
"""

from __future__ import annotations

import math

import numpy as np

from . import _checks
from . import _core as core
from . import tasks as tasks_module
from ._statuses import status_counts, status_text, wilson_interval

__all__ = [
    "DEFAULT_PERTURBATION",
    "NOISY_TOLERANCES",
    "PERTURBATION_KEYS",
    "PERTURBED_FIELDS",
    "check_perturbation",
    "partitioned_lateral_offset",
    "perturbed_case",
    "run_perturbed",
]

#: The keys a perturbation spec may hold (see the module docstring), with their units.
PERTURBATION_KEYS = (
    "target_offset_m",
    "camera_offset_m",
    "camera_rotation_deg",
    "pixel_noise_px",
    "depth_error",
)

#: The perturbations of the suite (ours): 1 mm of target offset (the size that shows the
#: partitioned instability), 2 cm and 2 deg of initial camera error, +-0.5 px of pixel noise,
#: 10 % depth error.
DEFAULT_PERTURBATION = {
    "target_offset_m": 0.001,
    "camera_offset_m": 0.02,
    "camera_rotation_deg": 2.0,
    "pixel_noise_px": 0.5,
    "depth_error": 0.1,
}

#: Convergence tolerances of the noisy variants (those of the reproduction's noisy monocular
#: runs): 5 mm and 0.5 deg on the true camera pose.
NOISY_TOLERANCES = {"tolerance_translation": 5e-3, "tolerance_rotation": math.radians(0.5)}

#: Columns of `run_perturbed`'s rows.
PERTURBED_FIELDS = (
    "task",
    "perturbation",
    "size",
    "scheme",
    "runs",
    "converged",
    "success_rate",
    "wilson_low",
    "wilson_high",
    "statuses",
)


def check_perturbation(spec) -> dict:
    """The spec as {key: float}, every key of `PERTURBATION_KEYS`, every value finite and >= 0.

    Parameters
    ----------
    spec : mapping
        {key: size}; units in the key's name (m, deg, px; depth_error is relative).

    Raises
    ------
    TypeError
        `spec` not a mapping, or a size not a real number.
    ValueError
        An unknown key (named, with the valid ones), a negative size, or a depth error of -1 or
        less (a depth scale that is not positive).
    """
    if not hasattr(spec, "items"):
        raise TypeError(f"perturbation: expected a mapping, got {type(spec).__name__}")
    out = {}
    for key, value in spec.items():
        if key not in PERTURBATION_KEYS:
            raise ValueError(
                f"perturbation: unknown key '{key}'; valid: {', '.join(PERTURBATION_KEYS)}"
            )
        out[key] = _checks.real_number(value, f"perturbation['{key}']", minimum=0.0)
    return out


def _unit_vector(rng: np.random.Generator) -> np.ndarray:
    v = rng.normal(size=3)
    return v / np.linalg.norm(v)


def perturbed_case(task, spec, seed: int) -> tuple:
    """One seeded variant of `task`: (target, cTo, cdTo, options).

    Parameters
    ----------
    task : BenchmarkTask
    spec : mapping
        A perturbation spec (`check_perturbation`).
    seed : int
        The variant's seed (the random directions and the pixel noise).

    Returns
    -------
    target : numpy.ndarray, shape (n, 3)
        Target points in the object frame, metres.
    cTo, cdTo : numpy.ndarray, shape (4, 4)
        Initial and desired poses of the object in the camera frame.
    options : dict
        Keywords of `simulate` the perturbation sets (noise, tolerances, depth_scale).
    """
    spec = check_perturbation(spec)
    seed = _checks.integer(seed, "seed", minimum=0)
    rng = np.random.default_rng(seed)
    target = np.array(task.target, dtype=float)
    cTo = np.array(task.cTo, dtype=float)
    options = {}
    # Draws in a fixed order, whatever the spec holds, so one key's draw does not depend on
    # which other keys are present.
    target_direction = _unit_vector(rng)
    camera_direction = _unit_vector(rng)
    rotation_axis = _unit_vector(rng)
    target = target + spec.get("target_offset_m", 0.0) * target_direction
    move = core.pose(
        spec.get("camera_offset_m", 0.0) * camera_direction,
        math.radians(spec.get("camera_rotation_deg", 0.0)) * rotation_axis,
    )
    cTo = core.inverse(move) @ cTo  # the initial camera moved by `move` in its own frame
    noise = spec.get("pixel_noise_px", 0.0)
    if noise > 0:
        options["noise"] = core.PixelNoise.uniform(noise, noise, seed=seed)
        options.update(NOISY_TOLERANCES)
    if spec.get("depth_error", 0.0) > 0:
        options["depth_scale"] = 1.0 + spec["depth_error"]
    return target, np.asarray(cTo, dtype=float), np.array(task.cdTo, dtype=float), options


def _run_one(task, scheme: str, spec: dict, seed: int, options: dict) -> str:
    """The status of one perturbed run (free-flying); 'invalid_setup' when refused."""
    base, _ = tasks_module.parse_scheme(scheme)
    target, cTo, cdTo, extra = perturbed_case(task, spec, seed)
    kwargs = task.kwargs(scheme, "free", **options)
    kwargs.update(extra)
    kwargs["record_history"] = False
    try:
        return core.simulate(base, target, cTo, cdTo, **kwargs).status
    except ValueError:  # e.g. the perturbed target out of view at the start or the goal
        return "invalid_setup"


def run_perturbed(
    schemes,
    tasks=None,
    perturbation=None,
    seeds: int = 20,
    progress=None,
    **options,
) -> list[dict]:
    """Every scheme on every task under each kind of perturbation alone, over `seeds` seeds.

    Parameters
    ----------
    schemes : sequence of str
        Scheme names (`visualservo.tasks.parse_scheme`); the set is the caller's.
    tasks : sequence of str or BenchmarkTask, optional
        Default: every task of `visualservo.tasks.TASKS`.
    perturbation : mapping, optional
        {kind: size} (`check_perturbation`); default `DEFAULT_PERTURBATION`. Each key makes one
        family of variants, perturbed by that key alone.
    seeds : int, default 20
        Variants per (task, kind): seeds 0 .. seeds - 1.
    progress : callable(done, total, message), optional
    **options
        Keywords of `simulate` for every run (they replace the tasks' defaults).

    Returns
    -------
    list of dict
        One row per (task, kind, scheme), columns `PERTURBED_FIELDS`: ``runs``, ``converged``
        (count), ``success_rate``, the 95 % Wilson interval ``wilson_low``/``wilson_high`` and
        ``statuses`` ('status:count|...'). Free-flying camera only.
    """
    spec = check_perturbation(DEFAULT_PERTURBATION if perturbation is None else perturbation)
    seeds = _checks.integer(seeds, "seeds", minimum=1)
    schemes = list(schemes)
    for s in schemes:
        tasks_module.parse_scheme(s)
    built = [
        tasks_module.get_task(t) if isinstance(t, str) else t for t in (tasks or tasks_module.TASKS)
    ]
    rows = []
    total = len(built) * len(spec) * len(schemes)
    for task in built:
        for kind, size in spec.items():
            for scheme in schemes:
                if progress is not None:
                    progress(len(rows), total, f"{task.name} {kind} {scheme}")
                statuses = [
                    _run_one(task, scheme, {kind: size}, seed, options) for seed in range(seeds)
                ]
                k = statuses.count("converged")
                low, high = wilson_interval(k, seeds)
                rows.append(
                    {
                        "task": task.name,
                        "perturbation": kind,
                        "size": size,
                        "scheme": scheme,
                        "runs": seeds,
                        "converged": k,
                        "success_rate": k / seeds,
                        "wilson_low": low,
                        "wilson_high": high,
                        "statuses": status_text(status_counts(statuses)),
                    }
                )
    if progress is not None:
        progress(total, total, "done")
    return rows


def partitioned_lateral_offset(
    angles_deg=(30.0, 40.0, 50.0, 60.0, 90.0, 120.0, 140.0, 150.0, 180.0),
    offset_m: float = 0.001,
    scheme: str = "partitioned",
    **options,
) -> list[dict]:
    """The sideways swing of the camera on a rotation about the optical axis, target off axis.

    The task is `visualservo.tasks.gans_optical_axis_rotation` at each angle, with the target
    shifted by `offset_m` along the object's x axis (the image plane's): the rotation axis then
    misses the target's centre by `offset_m`. Returns, per angle, the status, the time to
    converge (s, None if it did not) and the largest sideways distance (in the plane normal to
    the optical axis) of the camera from its start, metres, with and without the offset.

    Parameters
    ----------
    angles_deg : sequence of float
        Rotations about the optical axis, degrees.
    offset_m : float, default 0.001
        Lateral offset of the target, metres.
    scheme : str, default 'partitioned'
    **options
        Keywords of `simulate` (default those of the tasks: gain 0.5, dt 0.04 s, 30 s).
    """
    offset_m = _checks.real_number(offset_m, "offset_m", minimum=0.0)
    base, extra = tasks_module.parse_scheme(scheme)
    out = []
    for angle in angles_deg:
        angle = _checks.real_number(angle, "angles_deg")
        task = tasks_module.gans_optical_axis_rotation(angle_deg=angle)
        row = {"angle_deg": angle, "offset_m": offset_m}
        for label, shift in (("centred", 0.0), ("offset", offset_m)):
            kwargs = task.kwargs(scheme, "free", **options)
            target = task.target + np.array([shift, 0.0, 0.0])
            result = core.simulate(base, target, task.cTo, task.cdTo, **kwargs)
            positions = np.asarray(result.wTc)[:, :3, 3]
            axis = np.asarray(result.wTc)[0, :3, 2]  # the initial optical axis (world frame)
            moved = positions - positions[0]
            sideways = moved - np.outer(moved @ axis, axis)
            row[f"{label}_status"] = result.status
            t = result.metrics["time_to_converge"]
            row[f"{label}_time_s"] = None if t is None else float(t)
            row[f"{label}_sideways_m"] = float(np.max(np.linalg.norm(sideways, axis=1)))
        out.append(row)
    return out
