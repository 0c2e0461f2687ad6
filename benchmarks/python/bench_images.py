"""Speed figures of the image path: rendering, dot tracking and marker detection."""

from __future__ import annotations

import time

import numpy as np
from visualservo import _core as core

__all__ = ["run"]


def _best_us(fn, number: int = 200, repeats: int = 5) -> float:
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        for _ in range(number):
            fn()
        best = min(best, (time.perf_counter() - start) / number)
    return best * 1e6


def run(print_fn=print) -> dict:
    """Time a 640 x 480 image of a 4-dot target (goal: at most 1 ms), the dot tracker on it,
    a marker image and its detection; print the figures and return them."""
    from visualservo import imaging

    camera = core.Camera(500.0, 500.0, 320.0, 240.0, width=640, height=480)
    points = np.array(
        [[-0.05, -0.05, 0.0], [0.05, -0.05, 0.0], [0.05, 0.05, 0.0], [-0.05, 0.05, 0.0]]
    )
    dots = imaging.DotTarget(points, 0.01)
    cTo = core.pose([0.01, -0.02, 0.5], [0.3, -0.4, 0.2])
    renderer = imaging.Renderer(camera)
    image = renderer.render(cTo, dots)
    tracker = imaging.DotTracker(camera, points, prior_cTo=cTo)
    tracker.track(image)
    marker = imaging.MarkerTarget("DICT_4X4_50", 7, 0.1)
    marker_image = renderer.render(cTo, marker)
    detector = imaging.MarkerDetector("DICT_4X4_50", 7, 0.1, camera)
    figures = {
        "render_4_dots_640x480_us": _best_us(lambda: renderer.render(cTo, dots)),
        "track_4_dots_640x480_us": _best_us(lambda: tracker.track(image), number=50),
        "render_marker_640x480_us": _best_us(lambda: renderer.render(cTo, marker), number=50),
        "detect_marker_640x480_us": _best_us(lambda: detector.detect(marker_image), number=20),
    }
    print_fn("\nImages (640 x 480), microseconds per image")
    print_fn(f"  render, 4 dots (goal <= 1000)   {figures['render_4_dots_640x480_us']:8.0f}")
    print_fn(f"  DotTracker.track, 4 dots        {figures['track_4_dots_640x480_us']:8.0f}")
    print_fn(f"  render, ArUco marker            {figures['render_marker_640x480_us']:8.0f}")
    print_fn(f"  MarkerDetector.detect           {figures['detect_marker_640x480_us']:8.0f}")
    return figures
