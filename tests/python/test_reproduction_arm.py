"""Tables 1 and 2 on the simulated Panda arm: rows from the physics' true poses."""

import math

import numpy as np
import pytest

mujoco = pytest.importorskip("mujoco", reason="the Panda runs need MuJoCo (visualservo[mujoco])")

import visualservo as vs  # noqa: E402
from visualservo.paper.experiments import _arm, _report_arm  # noqa: E402


@pytest.fixture(scope="module")
def table2_pose_fp():
    setup = _arm.MonocularSetup()
    runs = _arm.arm_runs("object_pose", setup, schemes=["pose_fp"])
    return setup, runs["pose_fp"]


def test_panda_row_from_the_physics_true_pose(table2_pose_fp):
    setup, run = table2_pose_fp
    cdTo = _arm.ARM_TASKS["object_pose"]().cdTo
    row = _arm.arm_row("object_pose", "pose_fp", run, cdTo)
    assert tuple(row) == _arm.ARM_FIELDS
    # Independently: the true object pose at the end against the goal.
    last = np.asarray(run.true_cTo)[-1]
    offset = np.asarray(cdTo) @ vs.inverse(last)
    assert row["final_translation_error_m"] == pytest.approx(np.linalg.norm(offset[:3, 3]))
    angle = math.degrees(np.linalg.norm(vs.thetau(offset[:3, :3])))
    assert row["final_rotation_error_deg"] == pytest.approx(angle)
    if row["status"] == "converged":  # judged on the true pose, with the setup's tolerances
        assert row["final_translation_error_m"] <= setup.tolerance_translation
        assert row["final_rotation_error_deg"] <= setup.tolerance_rotation_deg + 1e-9
    assert row["experiment"] == "object_pose_panda"


def test_panda_block_counts_the_outcomes_like_the_gantry(table2_pose_fp):
    _, run = table2_pose_fp
    row = _arm.arm_row("object_pose", "pose_fp", run, _arm.ARM_TASKS["object_pose"]().cdTo)
    gantry = {("object_pose", "pose_fp"): {"status": row["status"], "path_ratio": 1.1}}
    text = "\n".join(_report_arm._arm_block(gantry, [row], "object_pose"))
    assert "the outcome is the gantry's for 1 of 1 schemes" in text
    gantry[("object_pose", "pose_fp")]["status"] = "joint_limit"
    text = "\n".join(_report_arm._arm_block(gantry, [row], "object_pose"))
    assert "the outcome is the gantry's for 0 of 1 schemes" in text
    assert "not run" in "\n".join(_report_arm._arm_block(gantry, None, "object_pose"))
