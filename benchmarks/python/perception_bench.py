"""Speed of the keypoint pipeline (prints figures; not a test).

    PYTHONPATH=python python benchmarks/python/perception_bench.py [--repeats N]

Per 640 x 480 frame of the photograph-mosaic plane on one core: ORB detection (500 features),
matching to the reference and RANSAC homography; pyramidal KLT of 200 points with its
forward-backward check; one robust IBVS step on 200 matched points (``matched_ibvs_step``, the
features and law of the compiled core, Tukey weights). Medians over the repeats, milliseconds.
"""

from __future__ import annotations

import argparse
import os
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")

import cv2
import numpy as np
import visualservo as vs
from visualservo import perception as P


def _median_ms(fn, repeats):
    """Median wall-clock and CPU (process) milliseconds of fn(); on a loaded machine the CPU
    time is the one-core figure."""
    fn()  # warm up
    wall, cpu = [], []
    for _ in range(repeats):
        t, c = time.perf_counter(), time.process_time()
        fn()
        wall.append(time.perf_counter() - t)
        cpu.append(time.process_time() - c)
    return 1e3 * float(np.median(wall)), 1e3 * float(np.median(cpu))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--repeats", type=int, default=50)
    args = parser.parse_args(argv)
    cv2.setNumThreads(1)
    camera = vs.Camera(500.0, 500.0, 319.5, 239.5, width=640, height=480)
    plane = vs.TexturedPlane(P.photo_texture(), 1.5, 1.0, 0.5)
    cdTo = vs.pose([0.0, 0.0, 0.55], [0.04, -0.03, 0.05])
    cTo = vs.compose(vs.inverse(vs.pose([0.03, -0.02, 0.03], [0.03, 0.02, 0.08])), cdTo)
    desired = plane.render(camera, cdTo)
    current = plane.render(camera, cTo)
    nearby = plane.render(
        camera, vs.compose(vs.inverse(vs.pose([0.002, 0.0, 0.0], [0, 0, 0])), cTo)
    )
    gray = np.round(current * 255).astype(np.uint8)
    gray_next = np.round(nearby * 255).astype(np.uint8)

    matcher = P.KeypointMatcher("orb", 500)
    n_ref = matcher.set_reference(desired)
    match = matcher.match(gray)
    print(f"reference keypoints {n_ref}, matches {match.count}, inliers {match.inlier_count}")
    wall, cpu = _median_ms(lambda: matcher.match(gray), args.repeats)
    print(
        f"ORB detect + match + RANSAC, 640 x 480, 500 features: {wall:.2f} ms wall, "
        f"{cpu:.2f} ms CPU (goal <= 10)"
    )

    pixels = match.pixels[match.inliers][:200]
    if len(pixels) < 200:  # top up with corners so that exactly 200 points are tracked
        extra = cv2.goodFeaturesToTrack(gray, 400, 0.01, 5).reshape(-1, 2)
        pixels = np.vstack([pixels, extra])[:200]
    klt = P.KltTracker()
    for label, tracker in (
        ("forward", P.KltTracker(forward_backward=None)),
        ("forward + backward", klt),
    ):
        wall, cpu = _median_ms(lambda t=tracker: t.track(gray, gray_next, pixels), args.repeats)
        print(
            f"KLT of {len(pixels)} points ({label}): {wall:.2f} ms wall, {cpu:.2f} ms CPU "
            "(goal <= 3)"
        )

    rng = np.random.default_rng(0)
    ids = np.arange(200)
    desired_px = rng.uniform([20, 20], [620, 460], (200, 2))
    current_px = desired_px + rng.normal(0, 5, (200, 2))
    m200 = P.KeypointMatch(ids, current_px, desired_px, np.ones(200, bool), None)
    depths = np.full(200, 0.55)
    law = vs.ControlLaw(0.5)
    wall, cpu = _median_ms(
        lambda: P.matched_ibvs_step(m200, camera, depths, law, robust="tukey"), args.repeats
    )
    print(
        f"robust IBVS step, 200 matched points (Python seam): {1e3 * wall:.0f} us wall, "
        f"{1e3 * cpu:.0f} us CPU"
    )


if __name__ == "__main__":
    main()
