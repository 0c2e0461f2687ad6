"""The MuJoCo Panda as a platform of the classic problem suite (``visualservo.tasks``).

A task of ``visualservo.tasks`` (a target, the start and goal poses ``cTo``, ``cdTo``, a camera)
runs on the simulated Panda of ``visualservo.sim.mujoco`` (eye-in-hand, the camera 6 cm beyond the
flange): its dynamics, its joint servos' lag, its joint ranges, speed and acceleration limits. The
camera sees the exact projections of the task's points from the physics' true pose (no rendering:
the classic problems are about the control law, and the other platforms see exact points too); the
servo estimates the 3D part from them (POSIT, refined), as on a real arm.

Placement, as the PA-10's 'centred' start (``BenchmarkTask.pa10_q0``): the middle of the
camera's motion is the camera's pose at the Panda's home configuration, so that both ends lie
around it; if the target would then be below the table top, everything is lifted until it
rests 5 mm above it. The start and goal configurations come from inverse kinematics (damped
least squares on the camera site's Jacobian) from home. A task *fits* the Panda when both
converge (0.1 mm, 0.01 deg) inside the joint ranges with the camera above the table; one that
does not is the row status 'invalid_setup' with the reason, as the stereo schemes' rows.
"""

from __future__ import annotations

import math

import numpy as np

from .. import _core as core
from .. import _scheme_names

__all__ = ["PLATFORM", "fit", "run_row", "simulate"]

#: The platform's name on the scoreboard.
PLATFORM = "panda_mujoco"

_LIFT_CLEARANCE = 0.005  # m: the target's lowest point above the table top when lifted
_CAMERA_CLEARANCE = 0.05  # m: the camera's lowest height above the table at the start and goal
_MONOCULAR = ("ibvs", "ibvs_depth", "points3d", "pose_fp", "pbvs", "pbvs_object", "moments")


def _dots(task):
    from ..imaging import DotTarget

    return DotTarget(np.asarray(task.target, dtype=np.float64), radius=0.005)


def _solve(scene, wTc_goal, q_start, limits, iterations: int = 200):
    """Joint positions (n,) putting the camera at ``wTc_goal`` (4, 4), or None."""
    q = np.array(q_start, dtype=np.float64)
    for _ in range(iterations):
        scene.reset(q)
        cTg = core.inverse(scene.wTc()) @ wTc_goal
        error = np.concatenate([cTg[:3, 3], np.asarray(core.thetau(cTg[:3, :3]))])
        if np.linalg.norm(error[:3]) < 1e-4 and np.linalg.norm(error[3:]) < math.radians(0.01):
            return q
        J = scene.camera_jacobian()
        step = J.T @ np.linalg.solve(J @ J.T + 1e-4 * np.eye(6), error)
        q = np.clip(q + step, limits.q_min, limits.q_max)
    return None


def fit(task):
    """Place ``task`` in the Panda's workspace: (q_start (7,), q_goal (7,), wTo (4, 4)).

    Parameters
    ----------
    task : tasks.BenchmarkTask
        A monocular task (its camera, target and the poses ``cTo``, ``cdTo``).

    Returns
    -------
    tuple
        The start and goal joint positions (rad) and the target's pose in the world (m).

    Raises
    ------
    ValueError
        'task: ... does not fit the Panda's workspace' with the reason.
    """
    from .mujoco import PANDA, PandaScene

    dots = _dots(task)
    scene = PandaScene(task.camera, dots)
    limits = scene.limits
    wTc_home = scene.wTc()
    motion = np.asarray(core.pose_vector(np.asarray(task.cTo) @ core.inverse(task.cdTo)))
    half = np.asarray(core.pose(0.5 * motion[:3], 0.5 * motion[3:]))
    wTc0 = wTc_home @ core.inverse(half)
    wTo = wTc0 @ np.asarray(task.cTo)
    lowest = float(np.min(core.transform_points(wTo, dots.points)[:, 2]))
    if lowest < _LIFT_CLEARANCE:
        wTo[2, 3] += _LIFT_CLEARANCE - lowest
    wTc0 = wTo @ core.inverse(task.cTo)
    wTcd = wTo @ core.inverse(task.cdTo)
    solutions = []
    for label, wTc in (("start", wTc0), ("goal", wTcd)):
        if wTc[2, 3] < _CAMERA_CLEARANCE:
            raise ValueError(
                f"task: {task.name} does not fit the Panda's workspace (the camera at the "
                f"{label} would be {wTc[2, 3]:.3f} m above the table)"
            )
        q = _solve(scene, wTc, PANDA.q_home, limits)
        if q is None:
            raise ValueError(
                f"task: {task.name} does not fit the Panda's workspace (the camera pose at the "
                f"{label}, {np.round(wTc[:3, 3], 3).tolist()} m, is out of the arm's reach "
                "within its joint ranges)"
            )
        solutions.append(q)
    scene.close()
    return solutions[0], solutions[1], wTo


class _TrueProjection:
    """A sensor: the exact pixels (n, 2) of the task's points from the physics' true pose."""

    def __init__(self, scene, points, camera):
        self.scene, self.points, self.camera = scene, points, camera

    def grab(self):
        cTo = self.scene.true_cTo()
        points_c = core.transform_points(cTo, self.points)
        if np.any(points_c[:, 2] <= 0):
            return None, self.scene.now()
        return np.asarray(self.camera.project(points_c)), self.scene.now()

    def true_cTo(self):
        return self.scene.true_cTo()

    def true_in_view(self):
        points_c = core.transform_points(self.scene.true_cTo(), self.points)
        return bool(np.all(points_c[:, 2] > 0)) and bool(
            self.camera.all_in_view(self.camera.project(points_c))
        )


def simulate(task, scheme: str, *, gain: float = 0.5, dt: float = 0.04, max_time: float = 30.0,
             tolerance_translation: float = 1e-4,
             tolerance_rotation: float = math.radians(0.01)):  # fmt: skip
    """Run ``scheme`` on ``task`` on the MuJoCo Panda (``fit``), at the rate 1 / ``dt``.

    Parameters
    ----------
    task : tasks.BenchmarkTask
    scheme : str
        A monocular scheme of ``tasks.SCHEMES`` ('ibvs:desired' and the like too).
    gain : float, default 0.5
        lambda (1/s).
    dt : float, default 0.04
        Control period (s): the camera's frames and the commands.
    max_time : float, default 30
        Time limit (s).
    tolerance_translation, tolerance_rotation : float, default 0.1 mm, 0.01 deg
        Convergence on the physics' true pose (m, rad), as ``simulate``'s.

    Returns
    -------
    runtime.RunResult

    Raises
    ------
    ValueError
        A stereo scheme, or a task that does not fit (``fit``).
    """
    from .. import runtime
    from .mujoco import PandaScene

    base, extra = _scheme_names.parse_scheme(scheme)
    if base not in _MONOCULAR or task.sensor == "rig":
        raise ValueError(f"scheme: {scheme} needs a stereo rig; the Panda carries one camera")
    q_start, _, wTo = fit(task)
    points = np.asarray(task.target, dtype=np.float64)
    scene = PandaScene(task.camera, _dots(task), q0=q_start, wTo=wTo)
    eTc = core.inverse(scene.wTe()) @ scene.wTc()
    servo = core.Servo(base, camera=task.camera, target=points, eTc=eTc, gain=gain,
                       three_d="estimated", refine_pose=True, **extra)  # fmt: skip
    servo.set_desired_pose(task.cdTo)
    try:
        return runtime.run(
            servo,
            _TrueProjection(scene, points, task.camera),
            scene,
            rate=1.0 / dt,
            max_time=max_time,
            cdTo=task.cdTo,
            tolerance_translation=tolerance_translation,
            tolerance_rotation=tolerance_rotation,
        )
    finally:
        scene.close()


def run_row(task, scheme: str, fields, **options) -> dict:
    """One scoreboard row (``fields``) of ``scheme`` on ``task`` on the Panda.

    The metrics that a runtime run gives (status, time to converge, path ratio, final errors,
    closest approaches to the image border and to a joint limit, the peak speeds of the
    servo's camera twist, the largest joint excursion); the others are None. A task that
    does not fit, a stereo scheme or an option of ``simulate`` other than gain, dt and
    max_time is the status 'invalid_setup' with ``error``.
    """
    from .mujoco import PANDA

    row = dict.fromkeys(fields)
    unsupported = sorted(set(options) - {"gain", "dt", "max_time"})
    if unsupported:  # never a run that silently ignores what was asked (noise, ...)
        row.update(
            status="invalid_setup",
            converged=False,
            error=f"options: {unsupported} not supported on {PLATFORM} (gain, dt, max_time are)",
        )
        return row
    settings = {**_scheme_names.DEFAULT_OPTIONS, **options}
    try:
        result = simulate(task, scheme, **settings)
    except ValueError as error:
        row.update(status="invalid_setup", converged=False, error=str(error))
        return row
    m = result.metrics
    twists = np.array([c.twist for c in result.history if c.twist is not None])
    span = np.ptp(result.q, axis=0) / (PANDA.q_max - PANDA.q_min)
    cTo = result.true_cTo
    distance = np.linalg.norm(cTo[:, :3, 3], axis=1)
    row.update(
        status=result.status,
        converged=result.converged,
        time_to_converge_s=m["time_to_converge"],
        path_ratio=m["path_ratio"],
        max_retreat_m=float(max(0.0, np.max(distance - distance[0]))),
        min_border_distance_px=m["min_border_distance"],
        max_joint_excursion=float(np.max(span)),
        min_joint_limit_distance=m["min_joint_limit_distance"],
        peak_linear_speed_m_s=float(np.max(np.linalg.norm(twists[:, :3], axis=1)))
        if len(twists)
        else None,
        peak_angular_speed_deg_s=float(np.degrees(np.max(np.linalg.norm(twists[:, 3:], axis=1))))
        if len(twists)
        else None,
        final_translation_error_m=m["final_translation_error"],
        final_rotation_error_deg=math.degrees(m["final_rotation_error"]),
    )
    return row
