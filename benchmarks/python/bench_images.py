"""Speed figures of the image path: rendering, dot tracking and marker detection."""

from __future__ import annotations

import os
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


def _best_cpu_ms(fn, repeats: int) -> float:
    """Milliseconds of this thread's CPU time of the fastest of `repeats` calls of fn(): on a
    shared machine, what a call costs without the waits for a core (the wall time is that
    times the oversubscription). OpenCV's worker threads are not counted: the figures are
    taken with them off (``cv2.setNumThreads(1)``)."""
    best = float("inf")
    for _ in range(repeats):
        start = time.thread_time()
        fn()
        best = min(best, time.thread_time() - start)
    return best * 1e3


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
    # A frame of 33,867 specks (1 x 2 pixels on a 3-pixel grid) tracked from a guess: the
    # per-frame cost of the blob measurements, vectorised (goal <= 20 ms).
    specks = np.full((480, 640), 230, np.uint8)
    specks[1:478:3, 1:639:3] = 20
    specks[2:478:3, 1:639:3] = 20
    guess = camera.project(core.transform_points(cTo, points))
    crowd = imaging.DotTracker(camera, points, initial_pixels=guess, min_area=2)
    figures["blobs_in_specks_frame"] = len(imaging.detect_blobs(specks, min_area=2)[0])
    figures["track_specks_640x480_ms"] = 1e-3 * _best_us(
        lambda: (crowd.reset(initial_pixels=guess), crowd.track(specks)), number=3, repeats=3
    )
    # First frame of 8 dots without a guess: pose hypotheses from 4 blobs (goal <= 50 ms).
    eight = np.array(
        [
            [-0.06, -0.05, 0.0],
            [0.06, -0.05, 0.0],
            [0.05, 0.06, 0.0],
            [-0.05, 0.05, 0.0],
            [0.0, -0.02, 0.03],
            [0.02, 0.02, 0.0],
            [-0.03, 0.0, 0.02],
            [0.03, -0.035, 0.01],
        ]
    )
    eight_image = renderer.render(cTo, imaging.DotTarget(eight, 0.006))
    figures["first_frame_8_dots_ms"] = 1e-3 * _best_us(
        lambda: imaging.DotTracker(camera, eight).track(eight_image), number=1, repeats=3
    )
    # The tracker's goals in CPU time of one thread (see _best_cpu_ms), with the load average.
    import cv2

    threads = cv2.getNumThreads()
    cv2.setNumThreads(1)
    try:
        figures["track_4_dots_cpu_ms"] = _best_cpu_ms(lambda: tracker.track(image), 30)
        figures["track_specks_cpu_ms"] = _best_cpu_ms(
            lambda: (crowd.reset(initial_pixels=guess), crowd.track(specks)), 5
        )
        figures["first_frame_8_dots_cpu_ms"] = _best_cpu_ms(
            lambda: imaging.DotTracker(camera, eight).track(eight_image), 5
        )
    finally:
        cv2.setNumThreads(threads)
    figures["load_average"] = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print_fn("\nImages (640 x 480), microseconds per image")
    print_fn(f"  render, 4 dots (goal <= 1000)   {figures['render_4_dots_640x480_us']:8.0f}")
    print_fn(f"  DotTracker.track, 4 dots        {figures['track_4_dots_640x480_us']:8.0f}")
    print_fn(f"  render, ArUco marker            {figures['render_marker_640x480_us']:8.0f}")
    print_fn(f"  MarkerDetector.detect           {figures['detect_marker_640x480_us']:8.0f}")
    print_fn(
        f"  DotTracker.track, {figures['blobs_in_specks_frame']} blobs (goal <= 20 ms): "
        f"{figures['track_specks_640x480_ms']:.1f} ms"
    )
    print_fn(
        "  DotTracker first frame, 8 dots, no guess (goal <= 50 ms): "
        f"{figures['first_frame_8_dots_ms']:.1f} ms"
    )
    print_fn(
        f"  CPU time of one thread, load average {figures['load_average']:.1f}: 4 dots "
        f"{figures['track_4_dots_cpu_ms']:.1f} ms, "
        f"{figures['blobs_in_specks_frame']} blobs {figures['track_specks_cpu_ms']:.1f} ms, "
        f"first frame of 8 dots {figures['first_frame_8_dots_cpu_ms']:.1f} ms"
    )
    return figures
