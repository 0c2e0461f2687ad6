"""The main experiments (Tables 1 and 2) on the simulated Panda arm (MuJoCo), judged on the
physics' true poses."""

from __future__ import annotations

import math

import numpy as np

from ... import _core as core
from ... import tasks
from ...sim import _suite_platform
from .._setups import MONOCULAR_SCHEMES, MonocularSetup

#: The suite's task of each experiment (the paper's poses, the reproduction's camera and target).
ARM_TASKS = {"pixels_and_depth": tasks.table1, "object_pose": tasks.table2}
#: Summary experiment name of each experiment's runs on the Panda.
ARM_EXPERIMENTS = {e: f"{e}_panda" for e in ARM_TASKS}
#: The fields of a Panda row (`arm_row`).
ARM_FIELDS = (
    "experiment",
    "scheme",
    "status",
    "time_s",
    "path_ratio",
    "min_joint_limit_distance",
    "min_border_distance_px",
    "final_translation_error_m",
    "final_rotation_error_deg",
)


def arm_runs(experiment: str, setup: MonocularSetup | None = None, schemes=None) -> dict:
    """{scheme: runtime.RunResult} of the experiment's schemes on the MuJoCo Panda.

    The Panda's dynamics, joint servos and limits (``visualservo.sim._suite_platform``, the
    camera 6 cm beyond the flange, the motion centred on the arm's home pose); the camera sees
    the exact projections from the physics' true pose, POSIT (refined) gives the 3D data;
    the setup's gain, control period, budget and tolerances, checked on the true pose.

    Raises
    ------
    ImportError
        MuJoCo not installed (``pip install "visualservo[mujoco]"``).
    """
    setup = setup or MonocularSetup()
    task = ARM_TASKS[experiment]()
    return {
        s: _suite_platform.simulate(
            task,
            s,
            gain=setup.gain,
            dt=setup.dt,
            max_time=setup.max_time,
            tolerance_translation=setup.tolerance_translation,
            tolerance_rotation=math.radians(setup.tolerance_rotation_deg),
        )
        for s in (schemes or MONOCULAR_SCHEMES[experiment])
    }


def arm_row(experiment: str, scheme: str, result, cdTo) -> dict:
    """One row (`ARM_FIELDS`) of a Panda run; the final errors from the physics' true pose of
    the object in the camera frame against ``cdTo`` (4, 4)."""
    m = result.metrics
    cTo = np.asarray(result.true_cTo)[-1]
    cdTc = np.asarray(cdTo) @ core.inverse(cTo)
    return {
        "experiment": ARM_EXPERIMENTS[experiment],
        "scheme": scheme,
        "status": result.status,
        "time_s": float(m["time_to_converge"]) if result.converged else float(result.t[-1]),
        "path_ratio": None if m["path_ratio"] is None else float(m["path_ratio"]),
        "min_joint_limit_distance": m.get("min_joint_limit_distance"),
        "min_border_distance_px": m.get("min_border_distance"),
        "final_translation_error_m": float(np.linalg.norm(cdTc[:3, 3])),
        "final_rotation_error_deg": math.degrees(float(np.linalg.norm(core.thetau(cdTc[:3, :3])))),
    }


def arm_rows(setup: MonocularSetup | None = None) -> list | None:
    """The rows of both experiments on the Panda, or None when MuJoCo is not installed."""
    try:
        import mujoco  # noqa: F401  (only to know whether the arm can run)
    except ImportError:
        return None
    rows = []
    for e, make in ARM_TASKS.items():
        cdTo = make().cdTo
        rows += [arm_row(e, s, r, cdTo) for s, r in arm_runs(e, setup).items()]
    return rows
