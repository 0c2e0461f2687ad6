"""``run``: the fixed-rate servo loop of simulated and real robots alike."""

from __future__ import annotations

import math

import numpy as np

from .. import _checks
from .. import _core as core
from ._latency import LatencyBuffer, predict
from ._measurement import TrackingLost, copy_measurement, detect, measured_pixels, update_servo
from ._result import Cycle, RunResult
from ._safety import limit_joint_velocities, limit_twist
from .protocols import Clock, InputError, JointLimits, Robot, WallClock

__all__ = ["run"]

_SERVO_FAILURES = {
    "singular": "singular",
    "estimation_failed": "estimation_failed",
    "non_finite": "diverged",
}


def _pose_error(cTo: np.ndarray, cdTo: np.ndarray) -> tuple[float, float]:
    """Translation (m) and rotation (rad) between the current and desired camera poses: the
    expressions of ``simulate``'s convergence test."""
    cTo_inverse = core.inverse(cTo)
    dtc = cdTo[:3, :3] @ cTo_inverse[:3, 3] + cdTo[:3, 3]
    angle = float(np.linalg.norm(core.thetau(cdTo[:3, :3] @ cTo_inverse[:3, :3])))
    return float(np.linalg.norm(dtc)), angle


def _joint_limit_distance(q: np.ndarray, limits: JointLimits) -> float | None:
    finite = np.isfinite(limits.q_min) & np.isfinite(limits.q_max)
    if not finite.any():
        return None
    lo, hi, qf = limits.q_min[finite], limits.q_max[finite], q[finite]
    return float(np.min(np.minimum(qf - lo, hi - qf) / (hi - lo)))


def _read_state(robot, n: int):
    """q (n,), qdot (n,), bTe (4, 4), eJe (6, n) of ``robot.state()`` as float64 copies;
    ValueError naming the field when one has the wrong shape or is not finite."""
    state = robot.state()
    fields = []
    for name, shape in (("q", (n,)), ("qdot", (n,)), ("bTe", (4, 4)), ("eJe", (6, n))):
        value = np.array(getattr(state, name), dtype=np.float64)
        if value.shape != shape:
            raise ValueError(f"robot.state().{name}: expected shape {shape}, got {value.shape}")
        if not np.all(np.isfinite(value)):
            raise ValueError(f"robot.state().{name}: not finite")
        fields.append(value)
    return fields


def _check_limits(limits, n: int) -> JointLimits:
    if not isinstance(limits, JointLimits):
        raise TypeError(f"limits: expected a runtime.JointLimits, got {type(limits).__name__}")
    fields = {}
    for name in ("q_min", "q_max", "qdot_max", "qddot_max"):
        a = _checks.real_array(getattr(limits, name), f"limits.{name}", (n,), finite=False)
        if np.any(np.isnan(a)):
            raise ValueError(f"limits.{name}: NaN")
        fields[name] = np.array(a, dtype=np.float64)
    if np.any(fields["qdot_max"] <= 0) or np.any(fields["qddot_max"] <= 0):
        raise ValueError("limits: qdot_max and qddot_max must be > 0 (inf: none)")
    if np.any(fields["q_min"] >= fields["q_max"]):
        raise ValueError("limits: q_min must be below q_max for every joint")
    return JointLimits(**fields)


def run(
    servo,
    sensor,
    robot,
    detector=None,
    *,
    rate: float = 25.0,
    max_time: float = 60.0,
    clock=None,
    joint_space: bool = True,
    configuration: str = "eye_in_hand",
    cdTo=None,
    tolerance_translation: float = 1e-4,
    tolerance_rotation: float = math.radians(0.01),
    error_tolerance: float = 1e-3,
    divergence_factor: float = 10.0,
    robot_singular_threshold: float = 1e-3,
    limits: JointLimits | None = None,
    max_linear_speed: float = math.inf,
    max_angular_speed: float = math.inf,
    max_measurement_age: float | None = None,
    latency: int = 0,
    compensate_latency: bool = False,
    camera=None,
    latency_depth: float | None = None,
    record=None,
    stop=None,
) -> RunResult:
    """Run a servo task on a robot at a fixed rate until it converges, fails or times out.

    Each cycle k, at time t_k = k / rate after the start: read the robot's state and the
    sensor's frame (and the true pose when the sensor or robot knows it), turn the frame into a
    measurement (the detector), check the ends of the run, update the servo, scale its command
    into the limits, send it, and wait for the next cycle (which steps a simulated robot). The
    run ends with a status, never an exception; the robot is then sent ``stop()`` (a zero
    command), whatever the reason, an exception in the detector, servo or driver included.

    Parameters
    ----------
    servo : Servo
        The task, with its desired state set (``set_desired_pose`` or
        ``set_desired_measurement``).
    sensor : Sensor
        ``grab() -> (frame, timestamp)``: the measurement itself, or an image for `detector`.
    robot : Robot
        ``state()``, ``limits``, ``command_joint_velocities``, ``command_twist``, ``stop``.
    detector : callable or object with ``track``/``detect``, optional
        Turns a frame into the servo's measurement (``imaging.DotTracker``,
        ``imaging.MarkerDetector``, a function). A result None or not ``valid`` is a lost
        target: the run ends 'tracking_lost'. None: the frame is the measurement.
    rate : float, default 25
        Loop rate (Hz, > 0).
    max_time : float, default 60
        Time limit (s, > 0): the run ends 'max_time' after ceil(max_time * rate) periods. A
        cycle that overruns its period by more than a whole period skips the periods it missed
        (``metrics["missed_periods"]``) instead of running their cycles back to back.
    clock : Clock, optional
        Default: the robot if it implements ``now`` and ``wait_until`` (a simulator), else
        ``WallClock()``.
    joint_space : bool, default True
        Send joint velocities (qdot = -lambda (L cVe eJe)^+ e, the servo given ``eJe`` and
        ``q`` every cycle), else the end-effector twist ``twist_e``.
    configuration : {'eye_in_hand', 'eye_to_hand'}, default 'eye_in_hand'
        As the servo's: eye-to-hand, the servo is given the end effector's pose ``bTe``.
    cdTo : array_like (4, 4), optional
        The desired pose of the target in the camera frame. With ground truth (``true_cTo()``
        on the sensor or robot) the run converges when the true pose is within the
        tolerances, the test of ``simulate``; otherwise when ``||e|| < error_tolerance``.
    tolerance_translation, tolerance_rotation : float, default 1e-4 m, 0.01 deg
        Convergence on the true pose (m, rad).
    error_tolerance : float, default 1e-3
        Convergence on the error norm (units of the features) without ground truth.
    divergence_factor : float, default 10
        With ground truth and cdTo: 'diverged' when the target is farther than this times the
        larger of its initial and desired distances.
    robot_singular_threshold : float, default 1e-3
        'robot_singular' when the smallest singular value of eJe falls below it (0: never).
    limits : JointLimits, optional
        The limits to enforce; default ``robot.limits``. 'joint_limit' when a joint is at or
        beyond its position range.
    max_linear_speed, max_angular_speed : float, default inf
        Twist commands (``joint_space=False``): the speed limits of the end-effector twist
        (m/s, rad/s), applied by one common factor.
    max_measurement_age : float, optional
        The watchdog: the run stops 'stale_measurement' when the measurement fed to the servo
        is older than this (s). Default (latency + 1.5) / rate: one frame may be missed, not two.
    latency : int, default 0
        The latency model: the servo is fed the measurement `latency` frames old.
    compensate_latency : bool, default False
        Predict that old measurement forward with the camera twists commanded since
        (``s + L sum(twist dt)``; pixels need `camera`, and depths from the measurement or
        `latency_depth`; a pose measurement is moved by the displacement). Eye-in-hand only.
    camera : Camera, optional
        The camera model of the latency compensation.
    latency_depth : float, optional
        Depth (m) of the points for the compensation of pixels given without depths.
    record : str or path, optional
        Write every cycle to this file, by its suffix: ``.parquet`` (any other suffix too), a
        Parquet file; ``.mcap``, a ROS 2 bag (the directory ``run/`` of ``run.mcap``, the ros2
        extra); ``.rrd``, a Rerun recording (rerun-sdk). ``replay`` reads the first two.
    stop : callable, optional
        ``stop() -> bool`` called every cycle: True ends the run 'stopped'.

    Returns
    -------
    RunResult
        ``status`` (``RUN_STATUSES``), ``iterations``, ``history`` (a ``Cycle`` per cycle) and
        ``metrics``. A KeyboardInterrupt ends the run 'stopped'; an ``InputError`` of the sensor
        or robot (bad input, named) ends it with its ``status`` (``INPUT_STATUSES``); any other
        exception 'exception', with ``message`` naming it; the history up to it is kept.

    Raises
    ------
    TypeError, ValueError
        Bad arguments (checked before the robot moves).
    """
    if not isinstance(servo, core.Servo):
        raise TypeError(f"servo: expected a visualservo Servo, got {type(servo).__name__}")
    if not servo.has_desired:
        raise ValueError("servo: set its desired state first (set_desired_pose or ...measurement)")
    if not callable(getattr(sensor, "grab", None)):
        raise TypeError(f"sensor: expected a Sensor (with grab()), got {type(sensor).__name__}")
    if not isinstance(robot, Robot):
        raise TypeError(
            f"robot: expected a Robot (state, limits, command_joint_velocities, command_twist, "
            f"stop), got {type(robot).__name__}"
        )
    if clock is None:
        clock = robot if isinstance(robot, Clock) else WallClock()
    elif not isinstance(clock, Clock):
        raise TypeError(f"clock: expected a Clock (now, wait_until), got {type(clock).__name__}")
    rate = _checks.real_number(rate, "rate", minimum=0.0, strict=True)
    max_time = _checks.real_number(max_time, "max_time", minimum=0.0, strict=True)
    if configuration not in ("eye_in_hand", "eye_to_hand"):
        raise ValueError(
            f"configuration: unknown '{configuration}'; valid: 'eye_in_hand', 'eye_to_hand'"
        )
    latency = _checks.integer(latency, "latency", minimum=0)
    if compensate_latency and configuration != "eye_in_hand":
        raise ValueError("compensate_latency: supported eye-in-hand only")
    if camera is not None and not isinstance(camera, core.Camera):
        raise TypeError(f"camera: expected a Camera, got {type(camera).__name__}")
    if cdTo is not None:
        cdTo = np.array(_checks.pose(cdTo, "cdTo"), dtype=np.float64)
    for value, name in (
        (tolerance_translation, "tolerance_translation"),
        (tolerance_rotation, "tolerance_rotation"),
        (error_tolerance, "error_tolerance"),
        (divergence_factor, "divergence_factor"),
    ):
        _checks.real_number(value, name, minimum=0.0, strict=True)
    for value, name in (
        (max_linear_speed, "max_linear_speed"),
        (max_angular_speed, "max_angular_speed"),
    ):
        if not (value == math.inf or _checks.real_number(value, name, minimum=0.0, strict=True)):
            raise ValueError(f"{name}: must be > 0 (inf: no limit)")
    _checks.real_number(robot_singular_threshold, "robot_singular_threshold", minimum=0.0)
    period = 1.0 / rate
    if max_measurement_age is None:
        max_measurement_age = (latency + 1.5) * period
    max_measurement_age = _checks.real_number(
        max_measurement_age, "max_measurement_age", minimum=0.0, strict=True
    )
    if latency_depth is not None:
        latency_depth = _checks.real_number(latency_depth, "latency_depth", minimum=0, strict=True)
    if stop is not None and not callable(stop):
        raise TypeError("stop: expected a callable returning bool")

    bad_start = None
    try:
        n = int(np.asarray(robot.state().q).shape[0])
    except InputError as error:
        # Bad input from the start (a driver may take the bad sample when it reports it): the
        # loop raises it again at once, to end the run with its status and a zero command; the
        # joints are counted by the limits.
        bad_start = error
        n = int(np.asarray((robot.limits if limits is None else limits).q_min).shape[0])
    limits = _check_limits(robot.limits if limits is None else limits, n)
    truth_source = next((s for s in (sensor, robot) if hasattr(s, "true_cTo")), None)
    view_source = sensor if hasattr(sensor, "true_in_view") else None
    eye_to_hand = configuration == "eye_to_hand"
    cVe = core.twist_transform(core.inverse(np.asarray(servo.law.eTc)))
    steps = int(math.ceil(max_time * rate - 1e-9))
    if not joint_space:
        servo.clear_joint_state()  # the Cartesian law, whatever the servo did before

    recorder = None
    if record is not None:
        from ._recording import open_recorder

        recorder = open_recorder(
            record,
            servo=servo,
            rate=rate,
            joint_space=joint_space,
            configuration=configuration,
            sensor=sensor,
            robot=robot,
        )

    history: list[Cycle] = []
    buffer = LatencyBuffer(latency)
    previous = np.zeros(n) if joint_space else np.zeros(6)
    reference = None
    status, message = None, ""
    ages: list[float] = []
    t_start = clock.now()
    k = 0  # the cycle
    slot = 0  # its period: k plus the periods skipped after overruns
    missed = 0

    frame = stamp = None

    def add(cycle: Cycle) -> None:
        history.append(cycle)
        if recorder is not None:
            recorder.append(
                cycle, frame=frame, frame_stamp=None if stamp is None else stamp - t_start
            )

    try:
        if bad_start is not None:
            raise bad_start
        while True:
            t = clock.now() - t_start
            q, qdot_measured, bTe, eJe = _read_state(robot, n)
            truth = None
            if truth_source is not None:
                truth = np.array(truth_source.true_cTo(), dtype=np.float64)
                if truth.shape != (4, 4) or not np.all(np.isfinite(truth)):
                    raise ValueError("true_cTo(): expected a finite (4, 4) pose")
                if reference is None and cdTo is not None:
                    reference = max(np.linalg.norm(truth[:3, 3]), np.linalg.norm(cdTo[:3, 3]))
            frame, stamp = sensor.grab()
            lost = None
            new_frame = False
            if frame is not None:
                try:
                    measurement = copy_measurement(detect(detector, frame))
                except TrackingLost as error:
                    lost = str(error)
                else:
                    buffer.push(measurement, float(stamp) - t_start)
                    new_frame = True
            cycle = Cycle(
                index=k,
                t=t,
                stamp=None,
                measurement=None,
                status="",
                error=None,
                twist=None,
                twist_e=None,
                qdot=None,
                command_kind="stop",
                command=np.zeros(n if joint_space else 6),
                scale=1.0,
                q=q,
                qdot_measured=qdot_measured,
                bTe=bTe,
                eJe=eJe,
                true_cTo=truth,
            )

            # The ends of the run, in the order of simulate's: what the truth says first.
            end = None
            used = buffer.used()
            if stop is not None and stop():
                end, message = "stopped", "stop() asked for it"
            elif view_source is not None and not view_source.true_in_view():
                end = "left_field_of_view"
            elif (
                truth is not None
                and cdTo is not None
                and all(
                    e < tol
                    for e, tol in zip(
                        _pose_error(truth, cdTo), (tolerance_translation, tolerance_rotation)
                    )
                )
            ):
                end = "converged"
            elif np.any(q <= limits.q_min) or np.any(q >= limits.q_max):
                end = "joint_limit"
            elif reference is not None and not (
                np.linalg.norm(truth[:3, 3]) <= divergence_factor * reference
            ):
                end = "diverged"
            elif (
                robot_singular_threshold > 0
                and np.linalg.svd(eJe, compute_uv=False).min() < robot_singular_threshold
            ):
                end = "robot_singular"
            elif lost is not None:
                end, message = "tracking_lost", lost
            elif slot >= steps:
                end = "max_time"
            elif used is None or t - used[1] > max_measurement_age:
                end = "stale_measurement"
                if used is not None:
                    ages.append(t - used[1])
            if end is None and not new_frame and k > 0:
                # No new frame, but a recent one: hold the last command (sent again, for the
                # drivers whose own watchdog wants a command every cycle).
                cycle.status = "no_frame"
                ages.append(t - used[1])
                command = previous
            elif end is None:
                measurement, stamp_used, displacement = used
                ages.append(t - stamp_used)
                if compensate_latency and latency > 0:
                    measurement = predict(measurement, displacement, camera, latency_depth)
                cycle.measurement = measurement
                cycle.stamp = stamp_used
                out = update_servo(
                    servo,
                    measurement,
                    t,
                    eJe=eJe if joint_space else None,
                    q=q,
                    bTe=bTe if eye_to_hand else None,
                )
                cycle.status = out.status
                cycle.error = np.array(out.error, dtype=np.float64)
                cycle.twist = np.array(out.twist, dtype=np.float64)
                cycle.twist_e = np.array(out.twist_e, dtype=np.float64)
                cycle.qdot = None if out.qdot is None else np.array(out.qdot, dtype=np.float64)
                if out.status != "ok":
                    end = _SERVO_FAILURES.get(out.status, "diverged")
                elif (truth is None or cdTo is None) and out.error_norm < error_tolerance:
                    end = "converged"
                elif joint_space:
                    if cycle.qdot is None:
                        raise RuntimeError("the servo gave no joint velocities in joint space")
                    command, cycle.scale = limit_joint_velocities(
                        cycle.qdot, previous, limits.qdot_max, limits.qddot_max, period
                    )
                else:
                    command, cycle.scale = limit_twist(
                        cycle.twist_e, max_linear_speed, max_angular_speed
                    )
            if end is not None:
                status = end
                if not cycle.status:
                    cycle.status = end
                robot.stop()
                add(cycle)
                break
            if joint_space:
                robot.command_joint_velocities(command)
                cycle.command_kind = "joint"
            else:
                robot.command_twist(command)
                cycle.command_kind = "twist"
            cycle.command = np.array(command, dtype=np.float64)
            previous = cycle.command
            if compensate_latency and latency > 0:
                twist_e = eJe @ command if joint_space else command
                buffer.moved(cVe @ twist_e, period)
            add(cycle)
            k += 1
            slot += 1
            late = clock.now() - (t_start + slot * period)
            if late > period:
                # An overrun of more than a period: skip the periods missed rather than run
                # their cycles back to back (a burst of commands on stale frames).
                skipped = int(late // period)
                slot += skipped
                missed += skipped
            clock.wait_until(t_start + slot * period)
    except KeyboardInterrupt:
        status, message = "stopped", "KeyboardInterrupt"
    except InputError as error:  # bad input a sensor or robot names: a status of its own
        status, message = error.status, str(error)
    except Exception as error:  # a failure of the detector, servo or driver is a status
        status, message = "exception", f"{type(error).__name__}: {error}"
    finally:
        try:
            robot.stop()
        except Exception as error:
            message = (message + "; " if message else "") + f"stop() failed: {error}"
            status = status or "exception"
        border_camera = camera if camera is not None else getattr(sensor, "camera", None)
        if not isinstance(border_camera, core.Camera):
            border_camera = None
        metrics = _metrics(history, cdTo, status, limits, ages, eye_to_hand, servo, border_camera)
        metrics["missed_periods"] = missed
        if recorder is not None:
            try:
                recorder.close(status=status, message=message, metrics=metrics)
            except Exception as error:  # the run's result is kept; the file may be incomplete
                message = (message + "; " if message else "") + f"recording failed: {error}"
    return RunResult(status, history, metrics, rate, message)


def _metrics(history, cdTo, status, limits, ages, eye_to_hand, servo, camera) -> dict:
    truths = [c.true_cTo for c in history]
    have_truth = bool(history) and all(T is not None for T in truths)
    if have_truth:
        # The moving frame's position: the camera in the object frame (eye-in-hand), the
        # target in the camera frame (eye-to-hand); as simulate's, in the world.
        positions = [T[:3, 3] if eye_to_hand else core.inverse(T)[:3, 3] for T in truths]
    else:
        eTc = np.asarray(servo.law.eTc)
        positions = [(c.bTe if eye_to_hand else c.bTe @ eTc)[:3, 3] for c in history]
    path = float(sum(np.linalg.norm(b - a) for a, b in zip(positions, positions[1:])))
    straight = None
    final_t = final_r = None
    if have_truth and cdTo is not None:
        goal = cdTo[:3, 3] if eye_to_hand else core.inverse(cdTo)[:3, 3]
        straight = float(np.linalg.norm(goal - positions[0]))
        final_t, final_r = _pose_error(truths[-1], cdTo)
    if straight is None:
        ratio = None
    elif straight > 0:
        ratio = path / straight
    else:
        ratio = 1.0 if path == 0 else None
    borders = []
    if camera is not None:
        for c in history:
            pixels = measured_pixels(c.measurement)
            if pixels is not None:
                borders.append(float(camera.border_distance(pixels)))
    distances = [_joint_limit_distance(c.q, limits) for c in history]
    distances = [d for d in distances if d is not None]
    return {
        "path_length": path,
        "straight_distance": straight,
        "path_ratio": ratio,
        "time_to_converge": history[-1].t if status == "converged" and history else None,
        "final_translation_error": final_t,
        "final_rotation_error": final_r,
        "min_joint_limit_distance": min(distances) if distances else None,
        "min_border_distance": min(borders) if borders else None,
        "max_measurement_age": max(ages) if ages else None,
        "max_safety_scale_reduction": 1.0 - min((c.scale for c in history), default=1.0),
    }
