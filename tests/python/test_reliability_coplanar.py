"""Estimated 3D on flat targets: no estimation_failed on frames a user would call good.

A square of dots seen nearly fronto-parallel at 0.3-0.6 m, rendered and detected (0.1-0.3 px
of detection error): with the default ``refine_pose=False``, coplanar POSIT alone stopped at
spurious fixed points on most frames. A coplanar model is now always refined, in ``Servo`` and
in ``simulate``."""

import numpy as np
import pytest
import visualservo as vs
from visualservo import imaging as im

CAMERA = vs.Camera(600.0, 600.0, 320.0, 240.0, width=640, height=480)
SQUARE = np.array([[-0.05, -0.05, 0.0], [0.05, -0.05, 0.0], [0.05, 0.05, 0.0], [-0.05, 0.05, 0.0]])


def approach(count):
    """Nearly fronto-parallel poses from 0.6 m to 0.3 m, with a slow small wobble."""
    k = np.arange(count)
    return [
        vs.pose(
            [0.01 * np.sin(0.3 * i), -0.008 * np.cos(0.2 * i), 0.6 - 0.3 * i / (count - 1)],
            [0.02 * np.sin(0.5 * i), 0.015 * np.cos(0.4 * i), 0.05 * np.sin(0.1 * i)],
        )
        for i in k
    ]


def test_servo_estimates_every_rendered_frame_of_a_planar_approach():
    renderer = im.Renderer(CAMERA)
    dots = im.DotTarget(SQUARE, 0.008)
    truth = approach(40)
    tracker = im.DotTracker(
        CAMERA, SQUARE, initial_pixels=CAMERA.project(vs.transform_points(truth[0], SQUARE))
    )
    servo = vs.Servo("pbvs", camera=CAMERA, target=SQUARE, three_d="estimated")
    servo.set_desired_pose(vs.pose([0.0, 0.0, 0.3], [0.0, 0.0, 0.0]))
    errors, statuses = [], []
    for k, cTo in enumerate(truth):
        found = tracker.track(renderer.render(cTo, dots, noise=2.0, seed=k))
        assert found.valid, k
        true_px = CAMERA.project(vs.transform_points(cTo, SQUARE))
        errors.append(np.abs(found.pixels - true_px).max())
        out = servo.update(found.pixels)
        statuses.append(out.status)
    assert max(errors) < 0.5  # frames a user would call good
    assert statuses.count("estimation_failed") == 0, statuses
    assert set(statuses) == {"ok"}


def test_simulate_with_estimated_pose_on_a_flat_target_is_not_failed_by_pixel_noise():
    # Noisy pixels (0.2 px uniform) on a nearly fronto-parallel square; default refine_pose.
    cdTo = vs.pose([0.0, 0.0, 0.3], [0.0, 0.0, 0.0])
    statuses = []
    for seed in range(8):
        cTo = vs.pose([0.01, -0.01, 0.55], [0.03, -0.02, 0.05 * seed])
        r = vs.simulate(
            "pbvs",
            SQUARE,
            cTo,
            cdTo,
            camera=CAMERA,
            three_d="estimated",
            noise=vs.PixelNoise.uniform(0.2, 0.2),
            seed=seed,
            max_time=20.0,
            tolerance_translation=2e-3,
            tolerance_rotation=np.radians(0.5),
        )
        statuses.append(r.status)
    assert "estimation_failed" not in statuses, statuses
    assert statuses.count("converged") >= 6, statuses


def test_image_loop_with_refine_pose_false_on_dots():
    cdTo = vs.pose([0.0, 0.0, 0.35], [0.0, 0.0, 0.0])
    cTo = vs.pose([0.01, -0.01, 0.5], [0.02, -0.03, 0.05])
    r = vs.simulate(
        "pbvs",
        SQUARE,
        cTo,
        cdTo,
        camera=CAMERA,
        sensing="image",
        refine_pose=False,
        max_time=3.0,
        tolerance_translation=1e-3,
        tolerance_rotation=np.radians(0.3),
    )
    assert r.status in ("converged", "max_time"), r.status
    assert r.status != "estimation_failed"


@pytest.mark.parametrize("refine_pose", [False, True])
def test_non_coplanar_model_keeps_its_choice(refine_pose):
    # A tetrahedron is not coplanar: refine_pose still decides (the unrefined POSIT is exact
    # on exact pixels there).
    tetra = vs.targets.tetrahedron(0.1)
    servo = vs.Servo(
        "pbvs", camera=CAMERA, target=tetra, three_d="estimated", refine_pose=refine_pose
    )
    servo.set_desired_pose(vs.pose([0.0, 0.0, 0.3], [0.0, 0.0, 0.0]))
    cTo = vs.pose([0.01, 0.0, 0.5], [0.1, 0.0, 0.0])
    out = servo.update(CAMERA.project(vs.transform_points(cTo, tetra)))
    assert out.status == "ok"
