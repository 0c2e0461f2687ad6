"""Summaries: one row of summary.csv per run, and the JSON form of the results."""

from __future__ import annotations

import math

import numpy as np

SUMMARY_FIELDS = (
    "experiment",
    "scheme",
    "status",
    "iterations",
    "time_s",
    "path_length_m",
    "straight_distance_m",
    "path_ratio",
    "end_distance_m",
    "path_ratio_to_end",
    "max_pixel_excursion_px",
    "min_border_distance_px",
    "min_joint_limit_distance",
    "max_translation_joint_m",
    "max_wrist_joint_deg",
    "origin_line_deviation_mm",
    "origin_image_deviation_px",
    "final_translation_error_m",
    "final_rotation_error_deg",
)


def _line_deviation(points: np.ndarray) -> float:
    """Largest distance of `points` (N, d) to the segment from the first to the last one."""
    start, end = points[0], points[-1]
    span = end - start
    length2 = float(span @ span)
    offsets = points - start
    s = np.clip(offsets @ span / length2, 0.0, 1.0) if length2 > 0 else np.zeros(len(points))
    return float(np.linalg.norm(offsets - np.outer(s, span), axis=1).max())


def origin_deviations(result, camera) -> tuple:
    """How far the object origin strays from a straight path, in space and in the image.

    Returns (mm, px): the largest distance of the origin's positions in the camera frame,
    cTo[:, :3, 3], to the segment joining the first and last ones, and the same for its
    projection through `camera` (pixels). A straight 3D path in the camera frame projects to a
    straight image path: the claim of eqs. (26) and (31) for 'pose_fp'.
    """
    origin = np.asarray(result.cTo)[:, :3, 3]
    pixels = camera.project(origin)
    return _line_deviation(origin) * 1000.0, _line_deviation(pixels)


def summary_row(
    experiment: str, label: str, result, gantry_robot: bool = True, camera=None
) -> dict:
    """One row of summary.csv: SI units except pixels and degrees (named in the keys).

    ``path_ratio`` is the camera (controlled-frame) path length over the straight distance
    from the start to the *desired* position (``straight_distance_m``): below 1 when a run stops
    short of the goal on a nearly straight path (within the tolerance, or failed);
    ``end_distance_m`` is the straight distance from the start to where the run *ended* and
    ``path_ratio_to_end`` the path length over it (at least 1 by the triangle inequality);
    ``time_s`` is the time to converge, or the duration of the run when it did not converge;
    ``min_joint_limit_distance`` is normalised by each joint's range (0: at a limit, 0.5:
    centred); the ``max_*_joint`` columns are the largest ``|q|`` reached on the gantry (None
    for the PA-10, whose joints are all revolute); ``origin_*_deviation`` see
    `origin_deviations` (None without `camera`). A value that does not apply is None, never NaN
    or inf (docs/conventions.md, "Missing measurements and metrics that do not apply"), as are
    the metrics of the run that are None.
    """
    m = result.metrics
    positions = np.asarray(result.wTc)[:, :3, 3]
    end_distance = float(np.linalg.norm(positions[-1] - positions[0]))
    q = np.asarray(result.q) if (result.q is not None and gantry_robot) else None
    line_mm, image_px = origin_deviations(result, camera) if camera is not None else (None, None)
    return {
        "experiment": experiment,
        "scheme": label,
        "status": result.status,
        "iterations": int(result.iterations),
        "time_s": float(m["time_to_converge"]) if result.converged else float(result.t[-1]),
        "path_length_m": float(m["path_length"]),
        "straight_distance_m": float(m["straight_distance"]),
        "path_ratio": _number(m["path_ratio"]),
        "end_distance_m": end_distance,
        "path_ratio_to_end": float(m["path_length"]) / end_distance if end_distance > 0 else None,
        "max_pixel_excursion_px": _number(m.get("max_pixel_excursion")),
        "min_border_distance_px": _number(m.get("min_border_distance")),
        "min_joint_limit_distance": _number(m.get("min_joint_limit_distance")),
        "max_translation_joint_m": float(np.abs(q[:, :3]).max()) if q is not None else None,
        "max_wrist_joint_deg": float(np.degrees(np.abs(q[:, 3:]).max())) if q is not None else None,
        "origin_line_deviation_mm": line_mm,
        "origin_image_deviation_px": image_px,
        "final_translation_error_m": float(m["final_translation_error"]),
        "final_rotation_error_deg": math.degrees(float(m["final_rotation_error"])),
    }


def _number(value):
    """A metric as a float, None where it does not apply."""
    return None if value is None else float(value)


def _json_safe(value):
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {k: _json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_json_safe(v) for v in value]
    if isinstance(value, np.generic):
        return _json_safe(value.item())
    return value
