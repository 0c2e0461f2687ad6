"""Servoing from rendered images: ``simulate(..., sensing="image")``.

Each control step renders the true scene (``Renderer``), runs the detector and tracker
(``DotTracker`` or ``MarkerDetector``), and feeds the detected pixels, as the image shows them,
to the task (``Servo``, which undistorts them with its camera model); the camera (or robot)
then moves by the commanded twist exactly as in ``simulate``. Detection failure ends the run
with the status 'tracking_lost' (never an exception, never NaN); the history keeps the detected
pixels next to the true projections, with a flag per sample saying which were measured
(docs/conventions.md, "Missing measurements").
"""

from __future__ import annotations

import math

import numpy as np

from .. import _core as core
from ._image_sensing import _ImageSensing
from ._path_metrics import path_metrics
from .render import DotTarget, MarkerTarget

__all__ = ["ImageSimulationResult", "simulate_images"]

_STATUSES = set(core.simulation_statuses())


class ImageSimulationResult:
    """The outcome of a servo run from images: the fields of ``SimulationResult`` plus
    ``true_pixels`` (N, n, 2) (and ``true_pixels_right``) next to the detected ``pixels``.

    Attributes
    ----------
    status : str
        One of ``visualservo.simulation_statuses()``: 'converged', ..., 'tracking_lost'.
    scheme : str
    t : numpy.ndarray, shape (N,)
    cTo, wTc : numpy.ndarray, shape (N, 4, 4)
    wTe : numpy.ndarray (N, 4, 4) or None
    q : numpy.ndarray (N, 6) or None
    pixels, true_pixels : numpy.ndarray, shape (N, n, 2)
        Detected (left image for a rig) and truly projected pixels. Never NaN: where
        ``detected[k]`` is False (nothing detected: the last sample of a 'tracking_lost' or
        'left_field_of_view' run) ``pixels[k]`` repeats the last detected pixels (the true
        pixels of the first sample if none was detected yet); where ``in_front[k]`` is False (a
        point at or behind a camera) ``true_pixels[k]`` repeats the previous sample's.
    pixels_right, true_pixels_right : numpy.ndarray (N, n, 2) or None
        The same for the right camera of a rig (the same flags).
    detected : numpy.ndarray of bool, shape (N,)
        True where the tracker(s) detected every point: ``pixels[k]`` is a measurement.
    in_front : numpy.ndarray of bool, shape (N,)
        True where every point is in front of the camera(s): ``true_pixels[k]`` is a projection.
    error, features : numpy.ndarray, shape (N, m)
    velocity : numpy.ndarray, shape (N, 6)
    condition : numpy.ndarray, shape (N,)
    detection_states : list of str
        The tracker's state at each sample.
    metrics : dict
        path_length, straight_distance, path_ratio, max_pixel_excursion,
        min_border_distance, min_joint_limit_distance (from the true pixels and the joint
        positions, as ``SimulationResult.metrics`` defines them), time_to_converge,
        final_translation_error, final_rotation_error, max_detection_error (px, detected vs
        true pixels over the samples both flags hold). A metric that does not apply is None,
        never NaN or inf (as in ``SimulationResult.metrics``): time_to_converge of a run that
        did not converge, path_ratio when the straight distance is 0 and the camera moved,
        min_joint_limit_distance without a robot, max_detection_error when no sample was both
        detected and in front.
    """

    def __init__(self, **fields):
        self.__dict__.update(fields)

    @property
    def converged(self) -> bool:
        return self.status == "converged"

    @property
    def iterations(self) -> int:
        return max(len(self.t) - 1, 0)

    @property
    def samples(self) -> int:
        return len(self.t)

    @property
    def path_ratio(self) -> float | None:
        return self.metrics["path_ratio"]

    @property
    def n_points(self) -> int:
        return self.pixels.shape[1]

    def __repr__(self) -> str:
        return (
            f"ImageSimulationResult(scheme='{self.scheme}', status='{self.status}', "
            f"iterations={self.iterations}, path_ratio={_text(self.metrics['path_ratio'])})"
        )


def _text(value) -> str:
    """A metric for __repr__: 4 significant digits, or None."""
    return "None" if value is None else f"{value:.4g}"


def _pose_error(cTo: np.ndarray, cdTo: np.ndarray) -> tuple[float, float]:
    """Translation (m) and rotation (rad) between the current and desired camera poses."""
    dT = cTo @ np.linalg.inv(cdTo)  # c T d
    angle = float(np.linalg.norm(core.thetau(dT[:3, :3])))
    return float(np.linalg.norm(np.linalg.inv(dT)[:3, 3])), angle


def _finite_or_none(compute, *args):
    """The array `compute(*args)` returns, or None if it is not finite or the core refuses it."""
    try:
        value = compute(*args)
    except ValueError:  # a non-finite pose or twist refused by the core
        return None
    return value if np.all(np.isfinite(value)) else None


def _moved(wTc: np.ndarray, twist: np.ndarray, dt: float) -> np.ndarray:
    """wTc after the camera moves with `twist` (camera frame) for `dt` seconds."""
    return wTc @ core.exp_twist(twist, dt)


def _object_pose(wTc: np.ndarray, wTo: np.ndarray) -> np.ndarray:
    """cTo of the object at wTo seen from the camera at wTc."""
    return core.inverse(wTc) @ wTo


def simulate_images(
    scheme: str,
    target,
    cTo,
    cdTo,
    *,
    camera=None,
    rig=None,
    image_target=None,
    dot_radius=None,
    render_options=None,
    gain=0.5,
    dt: float = 0.04,
    max_time: float = 60.0,
    interaction: str = "current",
    three_d: str = "estimated",
    refine_pose: bool = True,
    robot=None,
    eTc=None,
    controller_camera=None,
    tolerance_translation: float = 1e-4,
    tolerance_rotation: float = math.radians(0.01),
    max_linear_speed: float = math.inf,
    max_angular_speed: float = math.inf,
    divergence_factor: float = 10.0,
    seed: int = 0,
) -> ImageSimulationResult:
    """One servo run with image sensing; called by ``simulate(..., sensing="image")``.

    Parameters
    ----------
    scheme, target, cTo, cdTo, camera, rig, gain, dt, max_time, interaction, refine_pose,
    robot, eTc, controller_camera, tolerance_translation, tolerance_rotation,
    max_linear_speed, max_angular_speed, divergence_factor :
        As in ``simulate`` (`camera` or `rig` is the true one, with its distortion; the
        controller uses `controller_camera`, default the true camera).
    image_target : DotTarget or MarkerTarget, optional
        What the images show. Default: dots (discs facing -z of the object frame) at the target
        points, radius `dot_radius` (default 6% of the target's extent). A MarkerTarget needs
        ``target`` = its ``model_points``.
    dot_radius : float, optional
        Radius (m) of the default dots; default 6% of the target's extent.
    render_options : dict, optional
        Passed to ``Renderer.render`` (blur, noise, gradient, clutter; the seed advances per
        image from `seed`).
    three_d : {'estimated', 'true'}, default 'estimated'
        3D data from the detected pixels (POSIT, or the rig), or the true depths / points /
        pose next to the detected pixels.
    refine_pose : bool, default True
        Refine POSIT's pose by Levenberg-Marquardt (unlike ``simulate``'s default): detected
        pixels are never exact, and on a coplanar target (a marker, a square of dots) POSIT's
        unrefined fixed point is then often reported 'spurious_fixed_point'.
    seed : int
        Seed of the first image's noise and clutter.

    Returns
    -------
    ImageSimulationResult

    Notes
    -----
    The desired features are taught by showing: the image at `cdTo` is rendered and detected
    (so the disc-centroid bias, the same at the goal, cancels there). The dot trackers start
    from the true projections of the first and the desired images, as a user would click the
    dots; from then on they track frame to frame.
    """
    setup = _setup(
        scheme,
        target,
        cTo,
        cdTo,
        camera=camera,
        rig=rig,
        image_target=image_target,
        dot_radius=dot_radius,
        render_options=render_options,
        gain=gain,
        dt=dt,
        max_time=max_time,
        interaction=interaction,
        three_d=three_d,
        refine_pose=refine_pose,
        robot=robot,
        eTc=eTc,
        controller_camera=controller_camera,
        tolerance_translation=tolerance_translation,
        tolerance_rotation=tolerance_rotation,
        max_linear_speed=max_linear_speed,
        max_angular_speed=max_angular_speed,
        divergence_factor=divergence_factor,
        seed=seed,
    )
    history = _loop(
        setup,
        robot.clone() if robot is not None else None,
        dt=dt,
        max_time=max_time,
        tolerance_translation=tolerance_translation,
        tolerance_rotation=tolerance_rotation,
        divergence_factor=divergence_factor,
    )
    return _result(setup, history)


class _Setup:
    """A run ready to start: the checked inputs, the task with its desired features taught,
    the sensing and the detectors placed at the initial pose."""

    def __init__(self, **fields):
        self.__dict__.update(fields)

    def __repr__(self) -> str:
        return f"_Setup(scheme='{self.scheme}', stereo={self.stereo})"


#: The keywords simulate_images shares with simulate take the field list's defaults, but for
#: the 3D data: image sensing estimates it from the detections (three_d='estimated', refined).
_IMAGE_DEFAULTS = {"three_d": "estimated", "refine_pose": True}
simulate_images.__kwdefaults__.update(
    {
        name: _IMAGE_DEFAULTS.get(name, default)
        for name, default, _ in core.SimulationOptions.fields()
        if name in simulate_images.__kwdefaults__
    }
)


def _setup(
    scheme,
    target,
    cTo,
    cdTo,
    *,
    camera,
    rig,
    image_target,
    dot_radius,
    render_options,
    gain,
    dt,
    max_time,
    interaction,
    three_d,
    refine_pose,
    robot,
    eTc,
    controller_camera,
    tolerance_translation,
    tolerance_rotation,
    max_linear_speed,
    max_angular_speed,
    divergence_factor,
    seed,
) -> _Setup:
    """Check the inputs (the errors of ``simulate``, before the first image), build the task,
    teach it the desired features by showing the desired image, and place the detectors."""
    traits = core.scheme(scheme)  # ValueError naming `scheme` for an unknown name
    if not traits.simulated:
        raise ValueError(
            f"scheme: '{scheme}' does not sense target points: run it with its own loop "
            "(simulate_photometric for 'photometric')"
        )
    stereo = not traits.monocular or (camera is None and rig is not None)
    if stereo and rig is None:
        raise ValueError(f"rig: scheme '{scheme}' needs a stereo rig (rig=StereoRig(...))")
    if not stereo and camera is None:
        raise ValueError("camera: image sensing needs camera=Camera(...) or rig=StereoRig(...)")
    if three_d not in ("estimated", "true"):
        raise ValueError(f"three_d: unknown '{three_d}'; valid: 'estimated', 'true'")
    points = np.asarray(target, dtype=np.float64)
    if points.ndim != 2 or points.shape[1] != 3:
        raise ValueError(f"target: expected shape (n, 3), got {points.shape}")
    cTo = np.asarray(cTo, dtype=np.float64)
    cdTo = np.asarray(cdTo, dtype=np.float64)
    eTc = np.eye(4) if eTc is None else np.asarray(eTc, dtype=np.float64)
    true_camera = rig.camera if stereo else camera
    if image_target is None:
        extent = float(np.ptp(points, axis=0).max())
        image_target = DotTarget(points, dot_radius or 0.06 * max(extent, 1e-3))
    if isinstance(image_target, MarkerTarget):
        if points.shape != (4, 3) or not np.allclose(points, image_target.model_points):
            raise ValueError("target: a MarkerTarget's servo target is its model_points")
    elif not isinstance(image_target, DotTarget):
        raise TypeError(f"image_target: expected a DotTarget or MarkerTarget, got {image_target!r}")
    # The C++ loop's validation and caps on the same keywords (max_time / dt at most 1e7 steps,
    # finite tolerances, a divergence factor > 1, ...): the same errors as simulate(), before
    # the first image.
    kwargs = dict(
        gain=gain,
        dt=dt,
        max_time=max_time,
        interaction=interaction,
        three_d=three_d,
        refine_pose=refine_pose,
        tolerance_translation=tolerance_translation,
        tolerance_rotation=tolerance_rotation,
        max_linear_speed=max_linear_speed,
        max_angular_speed=max_angular_speed,
        divergence_factor=divergence_factor,
        seed=seed,
        record_history=False,
    )
    models = dict(camera=camera, rig=rig, robot=robot, controller_camera=controller_camera)
    kwargs.update({k: v for k, v in models.items() if v is not None})
    if eTc is not None:
        kwargs["eTc"] = eTc
    core.ServoSimulation(scheme, points, cTo, cdTo, **kwargs)
    render_options = dict(render_options or {})
    render_options.pop("seed", None)
    servo = core.Servo(
        scheme,
        camera=None if stereo else (controller_camera or camera),
        rig=rig if stereo else None,
        target=points,
        eTc=eTc,
        gain=gain,
        interaction=interaction,
        three_d=three_d,
        refine_pose=refine_pose,
        max_linear_speed=max_linear_speed,
        max_angular_speed=max_angular_speed,
    )
    sensing = _ImageSensing(
        scheme,
        traits,
        stereo,
        points,
        true_camera,
        rig,
        image_target,
        render_options,
        three_d,
        seed,
    )

    # Desired features, taught by showing the rendered desired image.
    goal = sensing.project(cdTo)
    if goal is None or not all(true_camera.all_in_view(g) for g in goal):
        raise ValueError("cdTo: the target is not entirely in the image at the desired pose")
    desired = sensing.detect(sensing.make_detectors(cdTo), cdTo, -1)
    if not all(d.valid for d in desired):
        raise ValueError("cdTo: the target cannot be detected in the desired image")
    d_meas = sensing.measurement(desired, cdTo)
    if isinstance(d_meas, dict):
        servo.set_desired_measurement(**d_meas)
    else:
        servo.set_desired_measurement(d_meas)
    if sensing.project(cTo) is None:
        raise ValueError("cTo: the target is not in front of the camera at the initial pose")
    detectors = sensing.make_detectors(cTo)
    return _Setup(
        scheme=scheme,
        stereo=stereo,
        cTo=cTo,
        cdTo=cdTo,
        eTc=eTc,
        true_camera=true_camera,
        servo=servo,
        sensing=sensing,
        detectors=detectors,
    )


class _History:
    """What a run recorded, sample by sample, and how it ended."""

    def __init__(self, **fields):
        self.__dict__.update(fields)

    def __repr__(self) -> str:
        return f"_History(status='{self.status}', samples={len(self.h['t'])})"


def _loop(
    setup: _Setup,
    robot,
    *,
    dt,
    max_time,
    tolerance_translation,
    tolerance_rotation,
    divergence_factor,
) -> _History:
    """The closed loop: image, detection, task update and motion (of the camera, or of
    `robot`, which it moves) until a status ends the run; every sample recorded."""
    cTo, cdTo, eTc = setup.cTo, setup.cdTo, setup.eTc
    servo, sensing, detectors = setup.servo, setup.sensing, setup.detectors
    true_camera, stereo = setup.true_camera, setup.stereo
    # The world: the object frame for a free-flying camera, the robot base otherwise.
    if robot is not None:
        wTo = robot.bTe @ eTc @ cTo
    else:
        wTo = np.eye(4)
    wTc = wTo @ core.inverse(cTo)
    start = wTc.copy()
    goal_wTc = wTo @ core.inverse(cdTo)
    reference = max(np.linalg.norm(cTo[:3, 3]), np.linalg.norm(cdTo[:3, 3]))
    m = servo.feature_dimension
    h = {
        k: []
        for k in "t cTo wTc wTe q pixels true right true_right detected front error features v "
        "cond".split()
    }
    states = []
    status = "running"
    # A status a step decided (an overflowing step, a joint limit, the camera running away):
    # as in the C++ loop, the run ends with it at the next sample, after that sample's view
    # and convergence checks.
    pending = None
    path_length = 0.0
    steps = int(math.ceil(max_time / dt - 1e-9))
    T = cTo.copy()

    def record(found, truth, twist, out):
        h["t"].append(len(h["t"]) * dt)
        h["cTo"].append(T.copy())
        h["wTc"].append(wTc.copy())
        if robot is not None:
            h["wTe"].append(wTc @ core.inverse(eTc))
            h["q"].append(np.array(robot.q, dtype=float))
        # A missing row repeats the last one (docs/conventions.md, "Missing measurements"); the
        # first sample is always in front (checked before the run), so the fills exist.
        seen = bool(found) and all(f.valid for f in found)
        front = truth is not None
        h["detected"].append(seen)
        h["front"].append(front)
        views = ("pixels", "true") + (("right", "true_right") if stereo else ())
        for key, j in zip(views, (0, 0, 1, 1)):
            if key in ("pixels", "right") and seen:
                h[key].append(found[j].pixels)
            elif key in ("true", "true_right") and front:
                h[key].append(truth[j])
            elif h[key]:
                h[key].append(h[key][-1])
            else:  # nothing detected at the first sample: its true pixels
                h[key].append(truth[j])
        has = out is not None and out.status == "ok"
        h["error"].append(np.asarray(out.error) if has else np.zeros(m))
        h["features"].append(servo.value if has else np.zeros(m))
        h["v"].append(np.asarray(twist, dtype=float))
        h["cond"].append(out.condition_number if has else 0.0)
        states.append(found[0].state if found else "not_found")

    zero = np.zeros(6)
    for k in range(steps + 1):
        truth = sensing.project(T)
        in_view = truth is not None and all(true_camera.all_in_view(p) for p in truth)
        if not in_view:
            record(None, truth, zero, None)
            status = "left_field_of_view"
            break
        found = sensing.detect(detectors, T, k)
        et, er = _pose_error(T, cdTo)
        if et < tolerance_translation and er < tolerance_rotation:
            record(found, truth, zero, None)
            status = "converged"
            break
        if pending is not None:
            record(found, truth, zero, None)
            status = pending
            break
        if not all(f.valid for f in found):
            record(found, truth, zero, None)
            status = "tracking_lost"
            break
        if k == steps:
            record(found, truth, zero, None)
            status = "max_time"
            break
        meas = sensing.measurement(found, T)
        out = servo.update(**meas) if isinstance(meas, dict) else servo.update(meas)
        if out.status != "ok":
            record(found, truth, zero, None)
            status = {"singular": "singular", "estimation_failed": "estimation_failed"}.get(
                out.status, "diverged"
            )
            break
        record(found, truth, out.twist, out)
        before = wTc[:3, 3].copy()
        wTc_before = wTc
        # An enormous twist (gain=1e300, say) overflows the step: as the C++ loop does, the run
        # keeps its last finite state and ends diverged, without numpy's overflow warnings.
        with np.errstate(over="ignore", invalid="ignore"):
            limit_reached = False
            if robot is None:
                wTc = _finite_or_none(_moved, wTc, out.twist, dt)
            else:
                jv = robot.joint_velocities(out.twist_e)
                if np.all(np.isfinite(jv.qdot)):
                    limit_reached = robot.step(jv.qdot, dt).limit_reached
                    wTc = robot.bTe @ eTc
                else:
                    wTc = None
            T_next = None if wTc is None else _finite_or_none(_object_pose, wTc, wTo)
            moved = np.inf if T_next is None else float(np.linalg.norm(wTc[:3, 3] - before))
        if not math.isfinite(path_length + moved):
            wTc = wTc_before
            pending = "diverged"
            continue
        T = T_next
        path_length += moved
        if limit_reached:
            pending = "joint_limit"
        if not np.linalg.norm(T[:3, 3]) <= divergence_factor * reference:
            pending = "diverged"
    assert status in _STATUSES, status
    return _History(
        status=status,
        h=h,
        states=states,
        path_length=path_length,
        T=T,
        start=start,
        goal_wTc=goal_wTc,
        robot=robot,
    )


def _result(setup: _Setup, history: _History) -> ImageSimulationResult:
    """The run's result: the history as arrays and the metrics of ``simulate``."""
    status, h, states, robot = history.status, history.h, history.states, history.robot
    path_length, T = history.path_length, history.T
    scheme, stereo, true_camera = setup.scheme, setup.stereo, setup.true_camera
    straight = float(np.linalg.norm(history.goal_wTc[:3, 3] - history.start[:3, 3]))
    et, er = _pose_error(T, setup.cdTo)
    detected = np.array(h["pixels"])
    true_px = np.array(h["true"])
    both = np.array(h["detected"]) & np.array(h["front"])
    image_path = path_metrics(
        true_px,
        h["front"],
        setup.sensing.project(setup.cdTo)[0],
        true_camera,
        true_pixels_right=np.array(h["true_right"]) if stereo else None,
        q=h["q"] if robot is not None else None,
        robot=robot,
    )
    metrics = {
        "path_length": path_length,
        "straight_distance": straight,
        "path_ratio": path_length / straight
        if straight > 0
        else (1.0 if path_length == 0 else None),
        **image_path,
        "time_to_converge": h["t"][-1] if status == "converged" else None,
        "final_translation_error": et,
        "final_rotation_error": er,
        "max_detection_error": float(np.abs(detected[both] - true_px[both]).max())
        if both.any()
        else None,
    }
    return ImageSimulationResult(
        status=status,
        scheme=scheme,
        stereo=stereo,
        image_size=(true_camera.width, true_camera.height),
        t=np.array(h["t"]),
        cTo=np.array(h["cTo"]),
        wTc=np.array(h["wTc"]),
        wTe=np.array(h["wTe"]) if robot is not None else None,
        q=np.array(h["q"]) if robot is not None else None,
        joint_limits=(robot.lower_limits, robot.upper_limits) if robot is not None else None,
        pixels=detected,
        true_pixels=true_px,
        pixels_right=np.array(h["right"]) if stereo else None,
        true_pixels_right=np.array(h["true_right"]) if stereo else None,
        detected=np.array(h["detected"], dtype=bool),
        in_front=np.array(h["front"], dtype=bool),
        error=np.array(h["error"]),
        features=np.array(h["features"]),
        velocity=np.array(h["v"]),
        condition=np.array(h["cond"]),
        detection_states=states,
        metrics=metrics,
    )
