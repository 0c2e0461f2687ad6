"""The image loop's excursion, border and joint-margin metrics (max_pixel_excursion,
min_border_distance, min_joint_limit_distance): the function that computes them from a history
gives the C++ loop's own metrics on the C++ loop's recorded history, and an image run reports
them (so summary.csv's image rows have them) close to the same run on projected points."""

import numpy as np
import pytest
import visualservo as vs
from visualservo.imaging._path_metrics import path_metrics
from visualservo.paper.experiments._summary import summary_row

CAMERA = vs.Camera(500.0, 500.0, 320.0, 240.0, width=640, height=480)
SQUARE = np.array([[-0.05, -0.05, 0.0], [0.05, -0.05, 0.0], [0.05, 0.05, 0.0], [-0.05, 0.05, 0.0]])
START = vs.pose([0.02, -0.01, 0.55], [0.1, -0.15, 0.3])
GOAL = vs.pose([-0.03, 0.02, 0.45], [-0.05, 0.1, -0.1])
ETC = vs.pose([0.0, 0.0, 0.05], [0.0, 0.0, 0.0])
NAMES = ("max_pixel_excursion", "min_border_distance", "min_joint_limit_distance")


def _true_pixels(camera, cTo_history, views=None):
    views = [np.eye(4)] if views is None else views
    return [
        np.array([camera.project(vs.transform_points(V @ cTo, SQUARE)) for cTo in cTo_history])
        for V in views
    ]


@pytest.mark.parametrize(
    "robot",
    [
        None,
        lambda: vs.Pa10Arm(),
        # Short strokes: the margin shrinks to a limit, and the run ends there.
        lambda: vs.CartesianGantry(
            lower_limits=np.r_[[-0.02] * 3, np.radians([-170.0] * 3)],
            upper_limits=np.r_[[0.02] * 3, np.radians([170.0] * 3)],
        ),
    ],
    ids=["free", "pa10", "short_gantry"],
)
def test_the_metrics_of_a_history_are_the_cpp_loops_on_its_history(robot):
    kwargs = dict(camera=CAMERA)
    if robot is not None:
        kwargs.update(robot=robot(), eTc=ETC)
    run = vs.simulate("ibvs", SQUARE, START, GOAL, **kwargs)
    (pixels,) = _true_pixels(CAMERA, run.cTo)
    (goal,) = _true_pixels(CAMERA, [GOAL])
    got = path_metrics(
        pixels,
        np.ones(run.samples, dtype=bool),
        goal[0],
        CAMERA,
        q=run.q,
        robot=kwargs.get("robot"),
    )
    for name in NAMES:
        expected = run.metrics[name]
        if expected is None:
            assert got[name] is None, name
        else:
            assert got[name] == pytest.approx(expected, rel=1e-12, abs=1e-9), name
    assert got["max_pixel_excursion"] > 0.1  # a curved image path, not a vacuous 0
    if robot is None:
        assert got["min_joint_limit_distance"] is None
    else:
        assert got["min_joint_limit_distance"] is not None


def test_a_rig_takes_the_nearer_of_its_two_images_to_the_border():
    rig = vs.StereoRig(CAMERA, 0.1)
    # Off to the side: the points come nearest a vertical border, at another distance in each
    # image.
    start = vs.pose([0.12, -0.01, 0.55], [0.1, -0.15, 0.3])
    run = vs.simulate("stereo_ibvs", SQUARE, start, GOAL, rig=rig)
    left, right = _true_pixels(CAMERA, run.cTo, views=(vs.inverse(rig.cTl), vs.inverse(rig.cTr)))
    (goal,) = _true_pixels(CAMERA, [GOAL], views=(vs.inverse(rig.cTl),))
    front = np.ones(run.samples, dtype=bool)
    got = path_metrics(left, front, goal[0], CAMERA, true_pixels_right=right)
    left_only = path_metrics(left, front, goal[0], CAMERA)
    for name in NAMES:
        expected = run.metrics[name]
        assert got[name] == (None if expected is None else pytest.approx(expected, rel=1e-12))
    right_only = path_metrics(right, front, goal[0], CAMERA)
    assert left_only["min_border_distance"] != right_only["min_border_distance"]
    assert got["min_border_distance"] == min(
        left_only["min_border_distance"], right_only["min_border_distance"]
    )


def test_samples_behind_the_camera_do_not_count():
    pixels = np.array([[[100.0, 100.0]], [[1e6, -1e6]], [[120.0, 100.0]]])
    front = np.array([True, False, True])
    got = path_metrics(pixels, front, np.array([[140.0, 100.0]]), CAMERA)
    assert got["min_border_distance"] == 100.0  # the sample at (1e6, -1e6) left out
    assert got["max_pixel_excursion"] == 0.0  # on the segment
    assert path_metrics(pixels[:1], [False], pixels[0, :1], CAMERA)["min_border_distance"] is None


def test_an_image_run_reports_the_metrics_and_its_summary_row_has_them():
    arm = dict(robot=vs.Pa10Arm(), eTc=ETC)
    points = vs.simulate("ibvs", SQUARE, START, GOAL, camera=CAMERA, **arm)
    arm["robot"] = vs.Pa10Arm()
    images = vs.simulate("ibvs", SQUARE, START, GOAL, camera=CAMERA, sensing="image", **arm)
    assert images.status == points.status == "converged"
    # The recorded history gives them: the same function on the result's arrays.
    (goal,) = _true_pixels(CAMERA, [GOAL])
    again = path_metrics(
        images.true_pixels, images.in_front, goal[0], CAMERA, q=images.q, robot=vs.Pa10Arm()
    )
    for name in NAMES:
        assert images.metrics[name] == again[name]
    # The same run sensed from images: close to the projected points' (sub-pixel detection).
    assert images.metrics["max_pixel_excursion"] == pytest.approx(
        points.metrics["max_pixel_excursion"], abs=0.1
    )
    assert images.metrics["min_border_distance"] == pytest.approx(
        points.metrics["min_border_distance"], abs=0.5
    )
    assert images.metrics["min_joint_limit_distance"] == pytest.approx(
        points.metrics["min_joint_limit_distance"], abs=1e-3
    )
    row = summary_row("table1_image", "ibvs", images, gantry_robot=False)
    assert row["max_pixel_excursion_px"] == images.metrics["max_pixel_excursion"]
    assert row["min_border_distance_px"] == images.metrics["min_border_distance"]
    assert row["min_joint_limit_distance"] == images.metrics["min_joint_limit_distance"]
