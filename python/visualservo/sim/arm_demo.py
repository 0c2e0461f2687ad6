"""The arm in the loop, shown: a servo task on a MuJoCo arm, filmed, plotted and compared.

``run_arm`` builds a scene of ``visualservo.sim.mujoco`` (the Panda or the UR5e, dots or an
ArUco marker, eye-in-hand or eye-to-hand), drives it with ``runtime.run`` from its rendered
images and keeps a film of the camera's view beside a view of the arm. ``run_kinematic`` runs
the same task (same camera, start pose, goal, scheme, gain and rate) on the library's kinematic
free-flying robot, from exact projections or from images of ``imaging.Renderer``, so that what
the arm's dynamics, its lag and MuJoCo's rendering change can be measured. The figures
(``plot_joints``, ``plot_comparison``) and the GIF (``save_animation``) are what the
notebook 06_arm_in_the_loop and ``visualservo arm`` (``write_run``) show.

MuJoCo is imported only when a scene is built (``pip install "visualservo[mujoco]"``);
matplotlib and Pillow only by the functions that draw.
"""

from __future__ import annotations

import dataclasses
import math
import os

import numpy as np

from .. import _checks
from .. import _core as core

__all__ = [
    "ARMS",
    "CONFIGURATIONS",
    "SCHEMES",
    "TARGETS",
    "ArmRun",
    "comparison_rows",
    "default_camera",
    "default_goal",
    "pixel_error",
    "plot_comparison",
    "plot_joints",
    "run_arm",
    "run_kinematic",
    "save_animation",
    "save_figure",
    "write_run",
]

#: Monocular schemes that run from the pixels of a detector (their 3D part estimated).
SCHEMES = ("ibvs", "ibvs_depth", "points3d", "pose_fp", "pbvs", "pbvs_object")
TARGETS = ("dots", "aruco")
ARMS = ("panda", "ur5e")
CONFIGURATIONS = ("eye_in_hand", "eye_to_hand")

# An irregular quadrilateral of 8-mm dots (POSIT tells its dots apart without a hint) and a
# 8-cm ArUco marker: the targets of the closed-loop tests of the arms.
_DOT_POINTS = np.array(
    [[-0.05, -0.04, 0.0], [0.045, -0.035, 0.0], [0.04, 0.05, 0.0], [-0.035, 0.03, 0.0]]
)
_DOT_RADIUS = 0.008
_MARKER = ("DICT_4X4_50", 5, 0.08)
# Goals 0.3 m from the target, moved and turned from the start (0.45 m eye-in-hand, 0.35 m
# eye-to-hand): 15-25 deg of rotation, a few centimetres across.
_GOALS = {
    "eye_in_hand": ([0.015, -0.01, 0.3], [0.08, -0.06, 0.25]),
    "eye_to_hand": ([-0.01, 0.015, 0.3], [0.1, 0.05, -0.2]),
}


def default_camera():
    """The 320 x 240 camera of the demonstrations: fx != fy, an off-centre principal point.

    Returns
    -------
    Camera
        fx = 300, fy = 290 px, (cx, cy) = (163, 118) px, no distortion.
    """
    return core.Camera(300.0, 290.0, 163.0, 118.0, width=320, height=240)


def default_goal(configuration: str = "eye_in_hand") -> np.ndarray:
    """The desired pose ``cdTo`` (4, 4) of the demonstrations' target in the camera frame (m).

    Parameters
    ----------
    configuration : {'eye_in_hand', 'eye_to_hand'}
    """
    _choice(configuration, "configuration", CONFIGURATIONS)
    translation, thetau = _GOALS[configuration]
    return np.array(core.pose(translation, thetau), dtype=np.float64)


def _choice(value, name, valid):
    if not isinstance(value, str):
        raise TypeError(f"{name}: expected a str, got {type(value).__name__}")
    if value not in valid:
        raise ValueError(f"{name}: unknown {value!r}; valid: {', '.join(valid)}")
    return value


def _target_and_detector(target: str, camera):
    from ..imaging import DotTarget, DotTracker, MarkerDetector, MarkerTarget

    if target == "dots":
        model = DotTarget(_DOT_POINTS, radius=_DOT_RADIUS)
        return model, model.points, DotTracker(camera, model.points)
    model = MarkerTarget(*_MARKER)
    return model, model.model_points, MarkerDetector(*_MARKER, camera=camera)


def pixel_error(cTo, cdTo, points, camera) -> float:
    """Mean distance (px) between the target's points seen from ``cTo`` and from ``cdTo``.

    Parameters
    ----------
    cTo, cdTo : array_like, shape (4, 4)
        The current and the desired pose of the target in the camera frame (m).
    points : array_like, shape (n, 3)
        The target's points in its frame o (m).
    camera : Camera

    Returns
    -------
    float
        Pixels: the image error a person sees, whatever the scheme's own features.
    """
    points = _checks.real_array(points, "points", (None, 3))
    now = camera.project(core.transform_points(_checks.pose(cTo, "cTo"), points))
    goal = camera.project(core.transform_points(_checks.pose(cdTo, "cdTo"), points))
    return float(np.mean(np.linalg.norm(np.asarray(now) - np.asarray(goal), axis=1)))


@dataclasses.dataclass(repr=False)
class ArmRun:
    """A servo task run on a MuJoCo arm (``run_arm``), with its film.

    Attributes
    ----------
    scheme, target, arm, configuration : str
        The task: a name of ``SCHEMES``, ``TARGETS``, ``ARMS`` and ``CONFIGURATIONS``.
    camera : Camera
    points : numpy.ndarray, shape (n, 3)
        The target's points in its frame o (m): the dots' centres or the marker's corners.
    cdTo : numpy.ndarray, shape (4, 4)
        The desired pose of the target in the camera frame (m).
    cTo0 : numpy.ndarray, shape (4, 4)
        The true pose at the start, from the physics (m).
    gain, rate : float
        lambda (1/s) and the loop's rate (Hz).
    tolerances : (float, float)
        Convergence on the true pose: translation (m) and rotation (rad).
    result : runtime.RunResult
        Status, history (with the physics' true ``cTo`` of every cycle) and metrics.
    limits : runtime.JointLimits
        The arm's joint range (rad), speed (rad/s) and acceleration (rad/s^2) limits.
    frames : list of (float, numpy.ndarray, numpy.ndarray)
        Every ``film_every``-th cycle: the time (s), the camera's image and a view of the arm
        (uint8 (H, W, 3), RGB).
    scene : ArmScene
        The scene at the end of the run (its renderers closed).
    record : str or None
        The Parquet recording, if one was written.
    servo_options : dict
        The keywords the run's ``Servo`` was built with (``new_servo``).
    """

    scheme: str
    target: str
    arm: str
    configuration: str
    camera: object
    points: np.ndarray
    cdTo: np.ndarray
    cTo0: np.ndarray
    gain: float
    rate: float
    tolerances: tuple
    result: object
    limits: object
    frames: list
    scene: object
    record: str | None = None
    servo_options: dict = dataclasses.field(default_factory=dict)

    def new_servo(self):
        """A fresh ``Servo`` built and taught as the run's (for ``runtime.replay``)."""
        servo = core.Servo(self.scheme, **self.servo_options)
        servo.set_desired_pose(self.cdTo)
        return servo

    @property
    def final_errors(self) -> tuple[float, float]:
        """The final true pose error: translation (m) and rotation (rad)."""
        m = self.result.metrics
        return m["final_translation_error"], m["final_rotation_error"]

    def summary(self) -> str:
        """One line: the status, cycles, time and the final true pose error (mm, deg)."""
        t_err, r_err = self.final_errors
        return (
            f"{self.arm} {self.configuration} {self.target} {self.scheme}: "
            f"{self.result.status} after {self.result.iterations} cycles "
            f"({self.result.history[-1].t:.2f} s); final true pose error "
            f"{t_err * 1e3:.2f} mm, {math.degrees(r_err):.2f} deg"
        )

    def __repr__(self) -> str:
        return (
            f"ArmRun(arm='{self.arm}', configuration='{self.configuration}', "
            f"target='{self.target}', scheme='{self.scheme}', status='{self.result.status}', "
            f"iterations={self.result.iterations}, frames={len(self.frames)})"
        )


class _FilmingSensor:
    """The scene as the runtime's sensor, keeping every k-th image and a view of the arm."""

    def __init__(self, scene, every: int, view_size, draw):
        self.scene, self.every, self.view_size, self.draw = scene, every, view_size, draw
        self.camera = scene.camera
        self.frames = []
        self._count = 0

    def grab(self):
        image, stamp = self.scene.grab()
        if self.every and self._count % self.every == 0:
            self.frames.append((stamp, self.draw(image), self._view()))
        self._count += 1
        return image, stamp

    def _view(self):
        import cv2

        width, height = self.view_size
        # The camera and the target in the middle of the view, the arm's base in it too.
        lookat = (self.scene.wTc()[:3, 3] + self.scene.wTo()[:3, 3] + self.scene.wTb()[:3, 3]) / 3
        view = self.scene.render_view(
            width, height, lookat=lookat, distance=1.25, azimuth=150.0, elevation=-15.0
        )
        return cv2.cvtColor(view, cv2.COLOR_BGR2RGB)

    def true_cTo(self):
        return self.scene.true_cTo()

    def true_in_view(self):
        return self.scene.true_in_view()


def _annotator(camera, goal_pixels):
    """Draws the goal's pixels (green crosses) on a BGR image and returns it as RGB."""
    import cv2

    def draw(image):
        rgb = cv2.cvtColor(image, cv2.COLOR_BGR2RGB)
        for u, v in goal_pixels:
            cv2.drawMarker(
                rgb, (int(round(u)), int(round(v))), (0, 170, 0), cv2.MARKER_CROSS, 14, 2
            )
        return rgb

    return draw


def run_arm(
    scheme: str = "ibvs",
    target: str = "dots",
    arm: str = "panda",
    configuration: str = "eye_in_hand",
    *,
    camera=None,
    cdTo=None,
    gain: float = 1.0,
    rate: float = 25.0,
    max_time: float = 12.0,
    tolerance_translation: float = 1.5e-3,
    tolerance_rotation: float = math.radians(0.4),
    record=None,
    film_every: int = 3,
    view_size=(320, 240),
) -> ArmRun:
    """Run a servo task on a MuJoCo arm from its rendered images, filming it.

    The scene (``PandaScene`` or ``UR5eScene``, its defaults: the target on the table below
    the hand camera, or carried by the hand 0.35 m before a fixed camera), a ``Servo`` in joint
    space with the 3D part estimated from the pixels (POSIT refined), the detector
    (``DotTracker`` or ``MarkerDetector``) and ``runtime.run`` with the scene as sensor, robot
    and clock; convergence is judged on the physics' true pose.

    Parameters
    ----------
    scheme : str, default 'ibvs'
        One of ``SCHEMES``.
    target : {'dots', 'aruco'}, default 'dots'
        Four 8-mm dots on a plate, or an 8-cm ArUco marker (DICT_4X4_50, id 5).
    arm : {'panda', 'ur5e'}, default 'panda'
    configuration : {'eye_in_hand', 'eye_to_hand'}, default 'eye_in_hand'
    camera : Camera, optional
        Default ``default_camera()`` (320 x 240).
    cdTo : array_like, shape (4, 4), optional
        Desired pose of the target in the camera frame (m); default ``default_goal``.
    gain : float, default 1
        lambda (1/s, > 0).
    rate : float, default 25
        Loop and camera rate (Hz).
    max_time : float, default 12
        Time limit (s).
    tolerance_translation, tolerance_rotation : float, default 1.5 mm, 0.4 deg
        Convergence on the true pose (m, rad): rendered dots leave a floor of 0.5-1 mm.
    record : str or os.PathLike, optional
        Write every cycle to this Parquet file (``runtime.replay`` reads it).
    film_every : int, default 3
        Keep every k-th frame and a view of the arm (0: no film, a faster run).
    view_size : (int, int), default (320, 240)
        Width and height of the arm's view (px).

    Returns
    -------
    ArmRun

    Raises
    ------
    ValueError
        An unknown scheme, target, arm or configuration, a bad gain, rate or time (naming it),
        and the errors of the scene (a target outside the view at the start, ...).
    ImportError
        MuJoCo is not installed (the message names ``pip install "visualservo[mujoco]"``).
    """
    from .. import runtime
    from .mujoco import PandaScene, UR5eScene

    _choice(scheme, "scheme", SCHEMES)
    _choice(target, "target", TARGETS)
    _choice(arm, "arm", ARMS)
    _choice(configuration, "configuration", CONFIGURATIONS)
    gain = _checks.real_number(gain, "gain", minimum=0.0, strict=True)
    film_every = _checks.integer(film_every, "film_every", minimum=0)
    camera = default_camera() if camera is None else camera
    if not isinstance(camera, core.Camera):
        raise TypeError(f"camera: expected a Camera, got {type(camera).__name__}")
    cdTo = default_goal(configuration) if cdTo is None else np.array(_checks.pose(cdTo, "cdTo"))
    model, points, detector = _target_and_detector(target, camera)
    Scene = PandaScene if arm == "panda" else UR5eScene
    scene = Scene(camera, model, configuration=configuration)
    options = dict(camera=camera, target=points, gain=gain, three_d="estimated", refine_pose=True)
    if configuration == "eye_in_hand":
        options["eTc"] = core.inverse(scene.wTe()) @ scene.wTc()
    else:
        options.update(configuration="eye_to_hand", bTc=core.inverse(scene.wTb()) @ scene.wTc())
    servo = core.Servo(scheme, **options)
    servo.set_desired_pose(cdTo)
    goal_pixels = camera.project(core.transform_points(cdTo, points))
    sensor = _FilmingSensor(scene, film_every, view_size, _annotator(camera, goal_pixels))
    cTo0 = scene.true_cTo()
    try:
        result = runtime.run(
            servo,
            sensor,
            scene,
            detector,
            rate=rate,
            max_time=max_time,
            configuration=configuration,
            cdTo=cdTo,
            tolerance_translation=tolerance_translation,
            tolerance_rotation=tolerance_rotation,
            record=record,
        )
    finally:
        scene.close()
    return ArmRun(
        scheme=scheme,
        target=target,
        arm=arm,
        configuration=configuration,
        camera=camera,
        points=np.array(points, dtype=np.float64),
        cdTo=cdTo,
        cTo0=cTo0,
        gain=gain,
        rate=float(rate),
        tolerances=(tolerance_translation, tolerance_rotation),
        result=result,
        limits=scene.limits,
        frames=sensor.frames,
        scene=scene,
        record=None if record is None else os.fspath(record),
        servo_options=options,
    )


def run_kinematic(run: ArmRun, measurement: str = "pixels", *, max_time: float = 12.0):
    """The task of ``run`` on the kinematic free-flying robot: no dynamics, no lag.

    The robot (``FreeFlyingCamera``) carries the camera (eye-in-hand) or the target
    (eye-to-hand) and executes each commanded twist exactly over the period (``simulate``'s
    model); the start pose, goal, camera, scheme, gain, rate and tolerances are the arm run's.

    Parameters
    ----------
    run : ArmRun
    measurement : {'pixels', 'image'}, default 'pixels'
        The exact projections of the target's points, or images of ``imaging.Renderer``
        through the run's detector (rendering and detection without the arm).
    max_time : float, default 12
        Time limit (s).

    Returns
    -------
    runtime.RunResult
        With the true ``cTo`` of every cycle.
    """
    from .. import runtime

    if not isinstance(run, ArmRun):
        raise TypeError(f"run: expected an ArmRun, got {type(run).__name__}")
    _choice(measurement, "measurement", ("pixels", "image"))
    model, points, detector = _target_and_detector(run.target, run.camera)
    robot = runtime.KinematicRobot(core.FreeFlyingCamera(), dt=1.0 / run.rate)
    sensor = runtime.ProjectionSensor(
        run.camera,
        points,
        robot,
        run.cTo0,
        configuration=run.configuration,
        measurement=measurement,
        image_target=model if measurement == "image" else None,
    )
    options = dict(
        camera=run.camera, target=points, gain=run.gain, three_d="estimated", refine_pose=True
    )
    if run.configuration == "eye_to_hand":
        options.update(configuration="eye_to_hand", bTc=sensor.wTc)
    servo = core.Servo(run.scheme, **options)
    servo.set_desired_pose(run.cdTo)
    return runtime.run(
        servo,
        sensor,
        robot,
        detector if measurement == "image" else None,
        rate=run.rate,
        max_time=max_time,
        joint_space=False,
        configuration=run.configuration,
        cdTo=run.cdTo,
        tolerance_translation=run.tolerances[0],
        tolerance_rotation=run.tolerances[1],
    )


def _positions(result, configuration):
    """(N, 3) the moving frame's position, m: the camera in o (eye-in-hand), the target in c."""
    cTo = result.true_cTo
    if configuration == "eye_to_hand":
        return cTo[:, :3, 3]
    return np.array([core.inverse(T)[:3, 3] for T in cTo])


def comparison_rows(run: ArmRun, others: dict | None = None) -> list[dict]:
    """A table: the arm run and the same task elsewhere, one row each.

    Parameters
    ----------
    run : ArmRun
    others : dict of str to runtime.RunResult, optional
        Labelled runs of the same task (``run_kinematic``).

    Returns
    -------
    list of dict
        label, status, cycles, time_s (to the end), final_mm, final_deg (true pose error),
        path_mm (of the camera in o, or the target in c), path_ratio, final_px (mean pixel
        distance to the goal's image), min_scale (the smallest factor by which the runtime
        scaled a command into the joint limits; 1: none).
    """
    rows = []
    for label, result in [(_arm_label(run), run.result)] + list((others or {}).items()):
        m = result.metrics
        rows.append(
            {
                "label": label,
                "status": result.status,
                "cycles": result.iterations,
                "time_s": round(result.history[-1].t, 3),
                "final_mm": round(m["final_translation_error"] * 1e3, 3),
                "final_deg": round(math.degrees(m["final_rotation_error"]), 3),
                "path_mm": round(m["path_length"] * 1e3, 1),
                "path_ratio": round(m["path_ratio"], 3),
                "final_px": round(
                    pixel_error(result.true_cTo[-1], run.cdTo, run.points, run.camera), 3
                ),
                "min_scale": round(1.0 - m["max_safety_scale_reduction"], 3),
            }
        )
    return rows


def _arm_label(run):
    name = {"panda": "Panda", "ur5e": "UR5e"}[run.arm]
    return f"MuJoCo {name} (dynamics, rendered)"


def plot_joints(run: ArmRun, fig=None):
    """The joint trajectories against their limits: positions in their range, speeds.

    Parameters
    ----------
    run : ArmRun
    fig : matplotlib.figure.Figure, optional

    Returns
    -------
    matplotlib.figure.Figure
        Left: each joint's position as a fraction of its range (0 and 1 are the limits, dashed);
        right: each joint's speed as a fraction of its limit (+-1 dashed), against time (s).
        The start of the run is marked.
    """
    import matplotlib.pyplot as plt

    fig = fig or plt.figure(figsize=(10.0, 3.8))
    axes = fig.subplots(1, 2)
    result, limits = run.result, run.limits
    t, q = result.t, result.q
    qdot = np.array([c.qdot_measured for c in result.history])
    span = limits.q_max - limits.q_min
    colors = plt.get_cmap("tab10")
    for j in range(q.shape[1]):
        color = colors(j)
        axes[0].plot(t, (q[:, j] - limits.q_min[j]) / span[j], color=color, label=f"joint {j + 1}")
        axes[1].plot(t, qdot[:, j] / limits.qdot_max[j], color=color, label=f"joint {j + 1}")
        axes[0].plot(t[0], (q[0, j] - limits.q_min[j]) / span[j], "o", color=color, ms=4)
    axes[0].plot([], [], "ko", ms=4, label="start")
    for ax, bound in ((axes[0], (0.0, 1.0)), (axes[1], (-1.0, 1.0))):
        for k, b in enumerate(bound):
            ax.axhline(b, color="k", ls="--", lw=1.0, label=None if k else "limit")
        ax.set_xlabel("time (s)")
        ax.grid(alpha=0.3)
    axes[0].set_ylim(-0.05, 1.05)
    axes[1].set_ylim(-1.1, 1.1)
    axes[0].set_ylabel("(q - q_min) / (q_max - q_min)")
    axes[1].set_ylabel("qdot / qdot_max")
    axes[0].set_title("joint positions in their range (dashed: limits; dots: start)")
    axes[1].set_title("joint speeds against their limits (dashed)")
    handles, labels = axes[0].get_legend_handles_labels()
    axes[1].legend(
        handles, labels, loc="center left", bbox_to_anchor=(1.02, 0.5), fontsize=8, frameon=False
    )
    fig.suptitle(_arm_label(run) + f": {run.configuration}, {run.target}, {run.scheme}")
    fig.tight_layout()
    return fig


def plot_comparison(run: ArmRun, others: dict | None = None, fig=None):
    """The arm run beside the same task elsewhere: image error, pose error and path.

    Parameters
    ----------
    run : ArmRun
    others : dict of str to runtime.RunResult, optional
        Labelled runs of the same task (``run_kinematic``); none: the arm run alone.
    fig : matplotlib.figure.Figure, optional

    Returns
    -------
    matplotlib.figure.Figure
        Mean pixel distance to the goal's image (px, log) and the true translation error
        (mm, log) against time (s); the path of the camera in the target frame (eye-in-hand;
        of the target in the camera frame eye-to-hand) seen from above (x, y in mm), the
        start and the goal marked.
    """
    import matplotlib.pyplot as plt
    from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter

    fig = fig or plt.figure(figsize=(12.0, 3.9))
    axes = fig.subplots(1, 3)
    runs = [(_arm_label(run), run.result)] + list((others or {}).items())
    styles = ["-", "--", ":", "-."]
    for k, (label, result) in enumerate(runs):
        style = dict(ls=styles[k % 4], lw=1.8 if k == 0 else 1.4, color=f"C{k}")
        cTo = result.true_cTo
        pixels = [pixel_error(T, run.cdTo, run.points, run.camera) for T in cTo]
        translation = [np.linalg.norm((run.cdTo @ core.inverse(T))[:3, 3]) * 1e3 for T in cTo]
        axes[0].semilogy(result.t, np.maximum(pixels, 1e-3), label=label, **style)
        axes[1].semilogy(result.t, np.maximum(translation, 1e-3), label=label, **style)
        path = _positions(result, run.configuration) * 1e3
        axes[2].plot(path[:, 0], path[:, 1], label=label, **style)
    start = _positions(runs[0][1], run.configuration)[0] * 1e3
    goal = (
        run.cdTo[:3, 3] if run.configuration == "eye_to_hand" else core.inverse(run.cdTo)[:3, 3]
    ) * 1e3
    axes[2].plot(*start[:2], "ko", ms=7, label="start")
    axes[2].plot(*goal[:2], "*", color="gold", mec="k", ms=14, label="goal")
    axes[1].axhline(run.tolerances[0] * 1e3, color="grey", ls=":", lw=1.0, label="stop tolerance")
    axes[0].set_ylabel("mean distance to the goal's image (px)")
    axes[1].set_ylabel("true translation error (mm)")
    for ax in axes[:2]:
        ax.set_xlabel("time (s)")
    frame = (
        "target in the camera frame"
        if run.configuration == "eye_to_hand"
        else ("camera in the target frame")
    )
    axes[2].set_xlabel(f"x (mm), {frame}")
    axes[2].set_ylabel("y (mm)")
    axes[2].set_aspect("equal", adjustable="datalim")
    axes[0].set_title("image error")
    axes[1].set_title("pose error (from the ground truth)")
    axes[2].set_title("path, seen along z")
    plain = FuncFormatter(lambda value, _: f"{value:g}")
    for ax in axes[:2]:  # 1, 2, 5, 10 rather than powers of ten, no minor labels
        ax.yaxis.set_major_locator(LogLocator(base=10.0, subs=(1.0, 2.0, 5.0)))
        ax.yaxis.set_major_formatter(plain)
        ax.yaxis.set_minor_formatter(NullFormatter())
    for ax in axes:
        ax.grid(alpha=0.3)
    handles, labels = axes[1].get_legend_handles_labels()
    extra = axes[2].get_legend_handles_labels()
    handles += extra[0][len(runs) :]
    labels += extra[1][len(runs) :]
    # Below the axes: a legend that hides no curve.
    fig.legend(handles, labels, loc="lower center", ncol=min(len(labels), 6), fontsize=8,
               frameon=False)  # fmt: skip
    fig.suptitle(f"{run.configuration}, {run.target}, {run.scheme}, gain {run.gain:g}/s")
    fig.tight_layout(rect=(0, 0.08, 1, 1))
    return fig


def save_figure(fig, out, name: str) -> list[str]:
    """Write ``fig`` as ``out/name.png`` (120 dpi) and ``out/name.svg``; return the paths."""
    os.makedirs(out, exist_ok=True)
    paths = []
    for ext, options in (("png", {"dpi": 120}), ("svg", {})):
        path = os.path.join(os.fspath(out), f"{name}.{ext}")
        fig.savefig(path, bbox_inches="tight", **options)
        paths.append(path)
    return paths


def save_animation(run: ArmRun, path, *, scale: float = 0.75, fps: float | None = None) -> str:
    """Write the run's film as a GIF: the camera's view (goal's points as green crosses) beside
    a view of the arm, the time and error in a caption.

    Parameters
    ----------
    run : ArmRun
        Filmed (``film_every`` > 0).
    path : str or os.PathLike
        The GIF to write.
    scale : float, default 0.75
        Size of each view relative to its render.
    fps : float, optional
        Frames per second of the GIF; default real time (rate / film_every).

    Returns
    -------
    str
        The path written.
    """
    from PIL import Image, ImageDraw

    if not run.frames:
        raise ValueError("run: it has no film (run_arm(..., film_every=0))")
    scale = _checks.real_number(scale, "scale", minimum=0.0, strict=True)
    times = [f[0] for f in run.frames]
    period = times[1] - times[0] if len(times) > 1 else 1.0 / run.rate
    fps = 1.0 / period if fps is None else _checks.real_number(fps, "fps", minimum=0, strict=True)
    stamps = {round(c.t, 9): c for c in run.result.history}
    pictures = []
    for t, image, view in run.frames:
        left, right = Image.fromarray(image), Image.fromarray(view)
        size = (int(left.width * scale), int(left.height * scale))
        left = left.resize(size, Image.BILINEAR)
        right = right.resize((int(right.width * scale * size[1] / (right.height * scale)),
                              size[1]), Image.BILINEAR)  # fmt: skip
        caption = 16
        frame = Image.new("RGB", (left.width + right.width + 4, size[1] + caption), "white")
        frame.paste(left, (0, caption))
        frame.paste(right, (left.width + 4, caption))
        cycle = stamps.get(round(t, 9))
        text = f"t = {t:4.2f} s   camera (+: goal)   |   arm"
        if cycle is not None and cycle.true_cTo is not None:
            error = pixel_error(cycle.true_cTo, run.cdTo, run.points, run.camera)
            text = f"t = {t:4.2f} s  error {error:5.1f} px   camera (+: goal)  |  arm"
        ImageDraw.Draw(frame).text((4, 2), text, fill="black")
        pictures.append(frame.quantize(colors=96, method=Image.MEDIANCUT))
    durations = [int(round(1000.0 / fps))] * len(pictures)
    durations[-1] += 1000  # the end held for a second
    path = os.fspath(path)
    pictures[0].save(
        path,
        save_all=True,
        append_images=pictures[1:],
        duration=durations,
        loop=0,
        optimize=True,
    )
    return path


def write_run(run: ArmRun, out) -> list[str]:
    """Write the run's figures (PNG and SVG) and its GIF into ``out``; return the paths.

    ``out/joints.{png,svg}`` (``plot_joints``), ``out/errors.{png,svg}`` (``plot_comparison``
    of the run alone) and ``out/run.gif`` (``save_animation``, when the run was filmed).
    """
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    files = []
    for name, draw in (("joints", plot_joints), ("errors", plot_comparison)):
        fig = draw(run)
        files += save_figure(fig, out, name)
        plt.close(fig)
    if run.frames:
        files.append(save_animation(run, os.path.join(os.fspath(out), "run.gif")))
    return files
