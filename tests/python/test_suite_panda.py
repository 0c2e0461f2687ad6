"""The MuJoCo Panda as a platform of the classic problem suite (``visualservo.tasks.run``).

The placement is checked on the physics' own ground truth (the true ``cTo`` at the solved start
and goal configurations), a run on its final true pose, and the tasks and schemes the arm cannot
take on their status and reason.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from visualservo.sim.mujoco import _gl

_gl.choose_backend()  # MUJOCO_GL must be set before MuJoCo is imported
pytest.importorskip("mujoco", reason='MuJoCo is not installed (pip install "visualservo[mujoco]")')

import visualservo as vs  # noqa: E402
from visualservo import tasks as benchmarks  # noqa: E402
from visualservo.sim import _suite_platform  # noqa: E402
from visualservo.sim.mujoco import PANDA, PandaScene  # noqa: E402

TASK = "gans_rotation_parallel_to_image"


def _pose_error(cTo, cdTo):
    dTc = np.asarray(cdTo) @ vs.inverse(cTo)
    return np.linalg.norm(dTc[:3, 3]), math.degrees(np.linalg.norm(vs.thetau(dTc[:3, :3])))


def test_the_start_and_goal_configurations_see_the_task_poses():
    task = benchmarks.get_task(TASK)
    q_start, q_goal, wTo = _suite_platform.fit(task)
    scene = PandaScene(task.camera, _suite_platform._dots(task), q0=q_start, wTo=wTo)
    for q, cTo in ((q_start, task.cTo), (q_goal, task.cdTo)):
        assert np.all(q > PANDA.q_min) and np.all(q < PANDA.q_max)
        scene.reset(q)
        t_err, r_err = _pose_error(scene.true_cTo(), cTo)
        assert t_err < 1e-4 and r_err < 0.01, (t_err, r_err)
    assert scene.collision() is None
    # The target rests on or above the table top (z = 0).
    assert vs.transform_points(wTo, task.target)[:, 2].min() > 0.0


def test_a_scheme_runs_on_the_panda_and_a_stereo_one_cannot():
    rows = benchmarks.run(schemes=["pbvs", "stereo_ibvs"], tasks=[TASK], platforms=["panda_mujoco"])
    by_scheme = {r["scheme"]: r for r in rows}
    pbvs = by_scheme["pbvs"]
    assert (pbvs["task"], pbvs["platform"], pbvs["status"]) == (TASK, "panda_mujoco", "converged")
    # simulate's tolerances (0.1 mm, 0.01 deg) met on the physics' true pose
    assert pbvs["final_translation_error_m"] < 1e-4
    assert pbvs["final_rotation_error_deg"] < 0.01
    assert 0.0 < pbvs["max_joint_excursion"] < 1.0 and pbvs["time_to_converge_s"] > 0
    stereo = by_scheme["stereo_ibvs"]
    assert stereo["status"] == "invalid_setup" and "stereo rig" in stereo["error"]
    # The free-flying camera converges too, and sooner: the arm's limits and lag cost time.
    free = benchmarks.run(schemes=["pbvs"], tasks=[TASK], platforms=["free"])[0]
    assert free["status"] == "converged"
    assert pbvs["time_to_converge_s"] >= free["time_to_converge_s"]


def test_a_task_beyond_the_arms_reach_is_an_invalid_setup():
    task = benchmarks.get_task("gans_optical_axis_translation")  # the camera starts 1.2 m up
    with pytest.raises(ValueError, match="does not fit the Panda's workspace"):
        _suite_platform.fit(task)
    row = _suite_platform.run_row(task, "ibvs", benchmarks.SCORE_FIELDS)
    assert row["status"] == "invalid_setup" and not row["converged"]
    assert "out of the arm's reach" in row["error"]


def test_an_option_the_panda_does_not_take_is_an_invalid_setup():
    task = benchmarks.get_task(TASK)
    row = _suite_platform.run_row(task, "pbvs", benchmarks.SCORE_FIELDS, pixel_noise=1.0)
    assert row["status"] == "invalid_setup" and "pixel_noise" in row["error"]
