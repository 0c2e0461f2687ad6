"""Microseconds of one ``Servo.update`` of matched points with robust weights (print only).

200 matched points out of 250 desired ones (a different subset every update, as a matcher
delivers them), 20 % of them gross mismatches, IBVS with Tukey weights: the per-frame cost of
the control law in a keypoint servo loop, through the Python binding. Run from the repository:

    PYTHONPATH=build-dev/python python benchmarks/python/matched_robust_update.py
"""

from __future__ import annotations

import time

import numpy as np
import visualservo as vs


def main(repeats: int = 2000) -> None:
    rng = np.random.default_rng(1)
    camera = vs.Camera(500.0, 500.0, 320.0, 240.0, width=640, height=480)
    target = np.column_stack(
        [rng.uniform(-0.2, 0.2, 250), rng.uniform(-0.15, 0.15, 250), rng.uniform(-0.02, 0.02, 250)]
    )
    cTo = vs.pose([0.02, -0.01, 0.55], [0.1, -0.15, 0.3])
    points = vs.transform_points(cTo, target)
    pixels, depths = camera.project(points), points[:, 2]
    frames = []
    for _ in range(16):
        ids = np.sort(rng.choice(250, 200, replace=False))
        p = pixels[ids].copy()
        bad = rng.choice(200, 40, replace=False)
        p[bad] += rng.uniform(-80, 80, (40, 2))
        frames.append((p, depths[ids].copy(), ids))
    for kind in ("none", "huber", "tukey"):
        servo = vs.Servo("ibvs", camera=camera, target=target, robust=kind)
        servo.set_desired_pose(vs.pose([-0.03, 0.02, 0.45], [-0.05, 0.1, -0.1]))
        for p, d, ids in frames:  # warm up: workspaces sized
            servo.update(pixels=p, depths=d, ids=ids)
        start = time.perf_counter()
        for i in range(repeats):
            p, d, ids = frames[i % 16]
            servo.update(pixels=p, depths=d, ids=ids)
        elapsed = (time.perf_counter() - start) / repeats
        # On a shared machine the wall time counts the other processes' time slices: the CPU
        # time of the least disturbed of 40 batches of 320 updates is the figure to compare.
        batches = []
        for _ in range(40):
            cpu = time.process_time()
            for i in range(320):
                p, d, ids = frames[i % 16]
                servo.update(pixels=p, depths=d, ids=ids)
            batches.append((time.process_time() - cpu) / 320)
        print(
            f"Servo.update, 200 matched points of 250, robust={kind!r}: {elapsed * 1e6:.1f} us"
            f" (CPU time, best batch: {min(batches) * 1e6:.1f} us)"
        )


if __name__ == "__main__":
    main()
