"""``visualservo.sim.arm_demo``: an arm run's film, its kinematic twin, its tables and figures.

One short Panda run (gain 5, about 22 cycles) is shared by the tests; the twin must start at the
physics' own start pose, the table must agree with the run's metrics and ground truth, and the
pixel error with a projection written out here.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from visualservo.sim.mujoco import _gl

_gl.choose_backend()  # MUJOCO_GL must be set before MuJoCo is imported
pytest.importorskip("mujoco", reason='MuJoCo is not installed (pip install "visualservo[mujoco]")')

import visualservo as vs  # noqa: E402
from visualservo import runtime  # noqa: E402
from visualservo.sim import arm_demo  # noqa: E402


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    error = _gl.renderer_error()  # the run renders: skip where no headless OpenGL starts
    if error:
        pytest.skip(error)
    record = tmp_path_factory.mktemp("arm") / "run.parquet"
    return arm_demo.run_arm(
        "ibvs", "dots", "panda", "eye_in_hand", gain=5.0, film_every=5, record=record
    )


def test_the_recording_replays_bit_for_bit_on_a_new_servo(run):
    outputs = runtime.replay(run.record, run.new_servo())
    recorded = [c.qdot for c in run.result.history if c.updated]
    assert len(outputs) == len(recorded) > 10
    for output, qdot in zip(outputs, recorded):
        np.testing.assert_array_equal(np.asarray(output.qdot), qdot)


def test_the_run_converges_on_the_true_pose_and_keeps_every_fifth_frame(run):
    result = run.result
    assert result.status == "converged", (result.status, result.message)
    t_err, r_err = run.final_errors
    assert t_err < 1.5e-3 and r_err < math.radians(0.4)
    # The sensor is grabbed once per cycle: frames of cycles 0, 5, 10, ...
    assert len(run.frames) == math.ceil(len(result.history) / 5)
    times = [f[0] for f in run.frames]
    np.testing.assert_allclose(np.diff(times), 5 / run.rate, atol=1e-9)
    for _, image, view in run.frames:
        assert image.shape == (240, 320, 3) and image.dtype == np.uint8
        assert view.shape == (240, 320, 3) and view.std() > 5  # a scene, not a blank
    np.testing.assert_allclose(run.cTo0, result.history[0].true_cTo, atol=1e-12)
    assert "converged" in run.summary() and "ArmRun(" in repr(run)


def test_pixel_error_is_the_mean_distance_of_the_projections():
    camera = arm_demo.default_camera()
    points = np.array([[0.0, 0.0, 0.0], [0.05, 0.0, 0.0], [0.0, 0.05, 0.0]])
    cTo = vs.pose([0.01, 0.0, 0.4], [0.0, 0.0, 0.0])
    cdTo = vs.pose([0.0, 0.0, 0.4], [0.0, 0.0, 0.0])
    # Written out: u = fx X / Z + cx, so a 1 cm shift in X at 0.4 m moves every point by 7.5 px.
    assert arm_demo.pixel_error(cTo, cdTo, points, camera) == pytest.approx(300.0 * 0.01 / 0.4)
    assert arm_demo.pixel_error(cdTo, cdTo, points, camera) == 0.0


def test_the_kinematic_twin_starts_where_the_arm_did_and_converges(run):
    twin = arm_demo.run_kinematic(run)
    assert twin.status == "converged"
    np.testing.assert_allclose(twin.history[0].true_cTo, run.cTo0, atol=1e-12)
    rows = arm_demo.comparison_rows(run, {"twin": twin})
    assert [r["label"] for r in rows] == ["MuJoCo Panda (dynamics, rendered)", "twin"]
    for row, result in zip(rows, (run.result, twin)):
        assert row["status"] == result.status and row["cycles"] == result.iterations
        assert row["final_mm"] == pytest.approx(
            result.metrics["final_translation_error"] * 1e3, abs=1e-3
        )
        assert 0.0 < row["min_scale"] <= 1.0
    assert rows[1]["min_scale"] == 1.0  # the free-flying camera has no joint limits
    # The rendered, lagging arm and the exact twin end within a millimetre of each other.
    assert abs(rows[0]["final_mm"] - rows[1]["final_mm"]) < 1.0


def test_figures_and_gif_are_written(run, tmp_path):
    files = arm_demo.write_run(run, tmp_path)
    names = sorted(p.rsplit("/", 1)[-1] for p in files)
    assert names == ["errors.png", "errors.svg", "joints.png", "joints.svg", "run.gif"]
    from PIL import Image

    with Image.open(tmp_path / "run.gif") as gif:
        assert gif.n_frames == len(run.frames) and gif.size[1] == 196
        durations = []
        for k in range(gif.n_frames):
            gif.seek(k)
            durations.append(gif.info["duration"])
    # Real time (every fifth 40-ms cycle: 200 ms a frame), the end held one second more.
    assert durations == [200] * (len(run.frames) - 1) + [1200]


@pytest.mark.parametrize(
    "kwargs, name",
    [
        ({"scheme": "stereo_ibvs"}, "scheme"),
        ({"target": "circles"}, "target"),
        ({"arm": "kuka"}, "arm"),
        ({"configuration": "on_the_table"}, "configuration"),
        ({"gain": -1.0}, "gain"),
        ({"film_every": -1}, "film_every"),
    ],
)
def test_bad_arguments_name_themselves(kwargs, name):
    with pytest.raises(ValueError, match=name):
        arm_demo.run_arm(**kwargs)


def test_a_name_of_the_wrong_type_is_a_type_error():
    with pytest.raises(TypeError, match="arm"):
        arm_demo.run_arm(arm=7)


def test_a_marker_carried_by_the_hand_converges_eye_to_hand():
    """The marker rides on the flange (a thin textured box: MuJoCo draws planes on static
    bodies only) and the fixed camera servos it to the goal, judged on the physics' pose."""
    error = _gl.renderer_error()
    if error:
        pytest.skip(error)
    film = arm_demo.run_arm("ibvs", "aruco", "panda", "eye_to_hand")
    assert film.result.status == "converged"
    assert film.result.metrics["final_translation_error"] < 2e-3  # m
    assert math.degrees(film.result.metrics["final_rotation_error"]) < 0.5
