"""The image-path metrics of a servo run from its recorded history: how far the image points
bulge off their straight segments, how close they come to the border, how close the robot comes
to a joint limit; the definitions of ``simulate``'s metrics (SimulationMetrics), so that the
image loop reports what the loop on projected points does."""

from __future__ import annotations

import numpy as np


def _distance_to_segments(pixels: np.ndarray, start: np.ndarray, goal: np.ndarray) -> np.ndarray:
    """Distances (n,) of points `pixels` (n, 2) to the segments from `start` to `goal` (n, 2)."""
    span = goal - start
    length2 = np.einsum("ij,ij->i", span, span)
    offsets = pixels - start
    along = np.einsum("ij,ij->i", offsets, span)
    s = np.clip(np.divide(along, length2, out=np.zeros_like(along), where=length2 > 0), 0.0, 1.0)
    return np.linalg.norm(offsets - s[:, None] * span, axis=1)


def path_metrics(
    true_pixels,
    in_front,
    goal_pixels,
    camera,
    *,
    true_pixels_right=None,
    q=None,
    robot=None,
) -> dict:
    """max_pixel_excursion, min_border_distance and min_joint_limit_distance of a history.

    Parameters
    ----------
    true_pixels : array_like, shape (N, n, 2)
        True projections of the target's points at each sample (pixels; left image for a rig).
    in_front : array_like of bool, shape (N,)
        Whether every point was in front of the camera(s) at the sample; the other samples'
        pixels are ignored.
    goal_pixels : array_like, shape (n, 2)
        True projections at the desired pose (pixels, left image for a rig).
    camera : Camera
        The true camera (its image size gives the border).
    true_pixels_right : array_like, shape (N, n, 2), optional
        The right image's true projections (a rig): the border distance is the smaller of the
        two images'.
    q : array_like, shape (N, 6), optional
        Joint positions at each sample (rad or m); with `robot`, whose limits they are measured
        against.
    robot : Robot, optional

    Returns
    -------
    dict
        ``max_pixel_excursion`` (pixels): the largest distance of a point from the straight
        segment joining its projections at the first sample and at the goal (0 if no sample
        is in front); ``min_border_distance`` (pixels, negative outside the image): the
        smallest over the samples in front, None if there is none;
        ``min_joint_limit_distance``: the smallest ``robot.joint_limit_distance(q)`` over the
        samples (a fraction of each joint's range), None without a robot or finite limits.
    """
    pixels = np.asarray(true_pixels, dtype=np.float64)
    front = np.asarray(in_front, dtype=bool)
    goal = np.asarray(goal_pixels, dtype=np.float64)
    excursion, border = 0.0, None
    start = pixels[0] if len(front) and front[0] else None
    for k in np.flatnonzero(front):
        b = camera.border_distance(pixels[k])
        if true_pixels_right is not None:
            b = min(b, camera.border_distance(np.asarray(true_pixels_right[k], dtype=np.float64)))
        border = b if border is None else min(border, b)
        if start is not None:
            excursion = max(excursion, float(_distance_to_segments(pixels[k], start, goal).max()))
    joint = None
    if robot is not None and q is not None:
        distances = [robot.joint_limit_distance(np.asarray(qk, dtype=np.float64)) for qk in q]
        distances = [d for d in distances if d is not None]
        joint = min(distances) if distances else None
    return {
        "max_pixel_excursion": excursion,
        "min_border_distance": None if border is None else float(border),
        "min_joint_limit_distance": None if joint is None else float(joint),
    }
