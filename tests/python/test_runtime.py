"""visualservo.runtime on the kinematic adapters: the loop against simulate, its safety, the
latency model and the recording's replay."""

import math

import numpy as np
import pytest
import visualservo as vs
from visualservo import runtime as rt

CAMERA = vs.Camera(500.0, 500.0, 320.0, 240.0, width=640, height=480)
TARGET = vs.targets.tetrahedron(0.1)
CTO = vs.pose([0.02, -0.01, 0.55], [0.1, -0.15, 0.3])
CDTO = vs.pose([-0.03, 0.02, 0.45], [-0.05, 0.1, -0.1])
ETC = vs.pose([0.0, 0.0, 0.05], [0.0, 0.0, 0.0])
RATE = 25.0


def make_servo(scheme="ibvs", gain=0.5, **kwargs):
    servo = vs.Servo(scheme, camera=CAMERA, target=TARGET, eTc=ETC, gain=gain, **kwargs)
    servo.set_desired_pose(CDTO)
    return servo


def make_task(robot_model=None, measurement="pixels_and_depths", cTo=CTO, **robot_options):
    robot = rt.KinematicRobot(robot_model or vs.Pa10Arm(), dt=1.0 / RATE, **robot_options)
    sensor = rt.ProjectionSensor(CAMERA, TARGET, robot, cTo, eTc=ETC, measurement=measurement)
    return robot, sensor


class Wrapped:
    """A sensor around a ProjectionSensor that changes what it delivers from frame `after` on:
    `mode` 'none' (no frame), 'old' (stamps older by `age` s), 'blank' (an empty image)."""

    def __init__(self, sensor, after, mode, age=0.0, truth=True):
        self.sensor, self.after, self.mode, self.age = sensor, after, mode, age
        self.count = 0
        if truth:
            self.true_cTo = sensor.true_cTo

    def grab(self):
        frame, t = self.sensor.grab()
        self.count += 1
        if self.count <= self.after:
            return frame, t
        if self.mode == "none":
            return None, t
        if self.mode == "old":
            return frame, t - self.age
        return np.full_like(frame, 235), t


def assert_stopped(robot):
    """The robot holds still after the run: its command is zero."""
    q = robot.robot.q.copy()
    robot.wait_until(robot.now() + 0.2)
    np.testing.assert_array_equal(robot.robot.q, q)
    np.testing.assert_array_equal(robot.state().qdot, 0.0)


# --- the loop against simulate --------------------------------------------------------------


@pytest.mark.parametrize(
    "model, joint_space",
    [
        (vs.Pa10Arm, True),
        (vs.Pa10Arm, False),
        (vs.FreeFlyingCamera, False),
        (vs.CartesianGantry, True),
    ],
)
def test_run_on_kinematic_adapters_matches_simulate(model, joint_space):
    # Same scheme, gain and period, and the same order (measure, test convergence on the true
    # pose, update, command, step): the same trajectory to rounding.
    sim = vs.simulate(
        "ibvs",
        TARGET,
        CTO,
        CDTO,
        camera=CAMERA,
        robot=model(),
        eTc=ETC,
        joint_space=joint_space,
        gain=0.5,
        dt=1.0 / RATE,
        max_time=20.0,
    )
    robot, sensor = make_task(model())
    result = rt.run(
        make_servo(), sensor, robot, rate=RATE, max_time=20.0, joint_space=joint_space, cdTo=CDTO
    )
    assert sim.status == result.status == "converged"
    assert result.iterations == sim.iterations
    assert result.samples == sim.samples
    np.testing.assert_allclose(result.true_cTo, sim.cTo, rtol=0, atol=1e-12)
    np.testing.assert_allclose(result.q, sim.q, rtol=0, atol=1e-12)
    np.testing.assert_allclose(result.t, sim.t, rtol=0, atol=1e-12)
    twists = np.array(
        [c.twist if c.command_kind != "stop" else np.zeros(6) for c in result.history]
    )
    np.testing.assert_allclose(twists, sim.velocity, rtol=0, atol=1e-12)
    for key in ("path_length", "straight_distance", "time_to_converge", "final_translation_error"):
        assert result.metrics[key] == pytest.approx(sim.metrics[key], rel=1e-9, abs=1e-15)
    assert result.metrics["min_joint_limit_distance"] == sim.metrics["min_joint_limit_distance"]
    # From the measured pixels (exact projections here) of the cycles that updated the servo:
    # all of simulate's samples but the last (converged: no update).
    border = min(CAMERA.border_distance(p) for p in sim.pixels[:-1])
    assert result.metrics["min_border_distance"] == pytest.approx(border, abs=1e-9)
    assert_stopped(robot)


@pytest.mark.parametrize("joint_space", [True, False])
def test_eye_to_hand_run_matches_simulate(joint_space):
    # The arm carries the target at eTo; the camera is fixed where it sees it at CTO.
    eTo = vs.pose([0.0, 0.0, 0.1], [0.0, 0.0, 0.0])
    sim = vs.simulate(
        "ibvs",
        TARGET,
        CTO,
        CDTO,
        camera=CAMERA,
        robot=vs.Pa10Arm(),
        configuration="eye_to_hand",
        eTo=eTo,
        joint_space=joint_space,
        gain=0.5,
        dt=1.0 / RATE,
        max_time=20.0,
    )
    robot = rt.KinematicRobot(vs.Pa10Arm(), dt=1.0 / RATE)
    sensor = rt.ProjectionSensor(
        CAMERA,
        TARGET,
        robot,
        CTO,
        configuration="eye_to_hand",
        eTo=eTo,
        measurement="pixels_and_depths",
    )
    bTc = vs.Pa10Arm().bTe @ eTo @ vs.inverse(CTO)
    servo = vs.Servo(
        "ibvs", camera=CAMERA, target=TARGET, gain=0.5, configuration="eye_to_hand", bTc=bTc
    )
    servo.set_desired_pose(CDTO)
    result = rt.run(
        servo,
        sensor,
        robot,
        rate=RATE,
        max_time=20.0,
        joint_space=joint_space,
        configuration="eye_to_hand",
        cdTo=CDTO,
    )
    assert sim.status == result.status == "converged"
    assert result.iterations == sim.iterations
    np.testing.assert_allclose(result.true_cTo, sim.cTo, rtol=0, atol=1e-12)
    for key in ("path_length", "straight_distance", "final_translation_error"):
        assert result.metrics[key] == pytest.approx(sim.metrics[key], rel=1e-9, abs=1e-15)


def test_joint_limit_ends_the_run_where_simulate_ends_it():
    lower = vs.Pa10Arm.home() - 0.05
    upper = vs.Pa10Arm.home() + 0.05

    def arm():
        return vs.Pa10Arm(lower_limits=lower, upper_limits=upper)

    sim = vs.simulate(
        "ibvs",
        TARGET,
        CTO,
        CDTO,
        camera=CAMERA,
        robot=arm(),
        eTc=ETC,
        joint_space=True,
        gain=0.5,
        dt=1.0 / RATE,
        max_time=20.0,
    )
    robot, sensor = make_task(arm())
    result = rt.run(make_servo(), sensor, robot, rate=RATE, max_time=20.0, cdTo=CDTO)
    assert sim.status == result.status == "joint_limit"
    assert result.iterations == sim.iterations
    np.testing.assert_allclose(result.q, sim.q, rtol=0, atol=1e-12)
    assert_stopped(robot)


def test_left_field_of_view_ends_the_run_where_simulate_ends_it():
    # PBVS moves the camera on a straight line and lets the image go where it will: with a
    # narrow camera and a large rotation the target leaves the image.
    narrow = vs.Camera(600.0, 600.0, 160.0, 120.0, width=320, height=240)
    cTo = vs.pose([0.038, 0.022, 0.637], [0.415, 0.155, 0.668])
    cdTo = vs.pose([0.015, 0.0, 0.423], [-0.018, -0.459, -0.588])
    sim = vs.simulate(
        "pbvs",
        TARGET,
        cTo,
        cdTo,
        camera=narrow,
        robot=vs.FreeFlyingCamera(),
        gain=0.5,
        dt=1.0 / RATE,
        max_time=20.0,
    )
    robot = rt.KinematicRobot(vs.FreeFlyingCamera(), dt=1.0 / RATE)
    sensor = rt.ProjectionSensor(narrow, TARGET, robot, cTo, measurement="cTo")
    servo = vs.Servo("pbvs", camera=narrow, target=TARGET, gain=0.5)
    servo.set_desired_pose(cdTo)
    result = rt.run(servo, sensor, robot, rate=RATE, max_time=20.0, joint_space=False, cdTo=cdTo)
    assert sim.status == result.status == "left_field_of_view"
    assert result.iterations == sim.iterations
    assert not sensor.true_in_view()
    assert_stopped(robot)


def test_converges_on_the_error_norm_without_ground_truth():
    robot, sensor = make_task()
    blind = Wrapped(sensor, after=10**9, mode="none", truth=False)
    result = rt.run(make_servo(), blind, robot, rate=RATE, max_time=30.0, error_tolerance=1e-4)
    assert result.status == "converged"
    assert np.linalg.norm(result.history[-1].error) < 1e-4
    assert np.linalg.norm(result.history[-2].error) >= 1e-4
    assert result.history[-1].true_cTo is None
    assert result.metrics["final_translation_error"] is None
    # The error norm says converged: the true pose is close to the goal, too.
    dT = sensor.true_cTo() @ vs.inverse(CDTO)
    assert np.linalg.norm(dT[:3, 3]) < 1e-3


def test_the_robot_may_give_the_ground_truth():
    robot, sensor = make_task()
    robot.true_cTo = sensor.true_cTo  # a simulator whose robot knows the target
    blind = Wrapped(sensor, after=10**9, mode="none", truth=False)
    result = rt.run(make_servo(), blind, robot, rate=RATE, max_time=20.0, cdTo=CDTO)
    assert result.status == "converged" and result.iterations == 383  # as with the sensor's
    assert result.metrics["final_translation_error"] < 1e-4


# --- safety ----------------------------------------------------------------------------------


def test_joint_velocity_limit_scales_the_whole_command():
    limits = vs.Pa10Arm.default_limits()
    qdot_max = np.array([0.05, 0.05, 0.1, 0.1, 0.1, 0.1])
    robot, sensor = make_task()
    enforced = rt.JointLimits(
        q_min=np.asarray(limits.lower),
        q_max=np.asarray(limits.upper),
        qdot_max=qdot_max,
        qddot_max=np.full(6, np.inf),
    )
    result = rt.run(make_servo(gain=2.0), sensor, robot, rate=RATE, max_time=3.0, limits=enforced)
    driven = [c for c in result.history if c.command_kind == "joint"]
    scaled = [c for c in driven if c.scale < 1.0]
    assert len(scaled) > 10  # the servo asked for more than the limits
    for c in driven:
        assert np.all(np.abs(c.command) <= qdot_max * (1 + 1e-12))
        np.testing.assert_allclose(c.command, c.scale * c.qdot, rtol=1e-12, atol=1e-15)
    # Scaled, not clipped: the largest ratio reaches its limit exactly.
    for c in scaled:
        assert np.max(np.abs(c.command) / qdot_max) == pytest.approx(1.0, rel=1e-12)
    assert result.metrics["max_safety_scale_reduction"] > 0.5


def test_joint_acceleration_limit_bounds_every_change_of_command():
    qddot_max = np.full(6, 0.2)
    robot, sensor = make_task(qddot_max=qddot_max)
    result = rt.run(make_servo(gain=1.0), sensor, robot, rate=RATE, max_time=4.0)
    commands = [np.zeros(6)] + [c.command for c in result.history if c.command_kind == "joint"]
    changes = np.abs(np.diff(np.array(commands), axis=0)) * RATE
    assert changes.max() <= 0.2 * (1 + 1e-9)
    assert changes.max() == pytest.approx(0.2, rel=1e-9)  # the limit was active
    # The change keeps its direction: each command lies on the segment from the previous one to
    # the servo's request.
    previous = np.zeros(6)
    for c in (c for c in result.history if c.command_kind == "joint"):
        wanted = c.qdot - previous
        np.testing.assert_allclose(c.command - previous, c.scale * wanted, atol=1e-14)
        previous = c.command


def test_twist_speed_limit_keeps_the_screw_axis():
    robot, sensor = make_task(vs.FreeFlyingCamera())
    result = rt.run(
        make_servo(gain=2.0),
        sensor,
        robot,
        rate=RATE,
        max_time=3.0,
        joint_space=False,
        max_linear_speed=0.01,
        max_angular_speed=0.05,
    )
    driven = [c for c in result.history if c.command_kind == "twist"]
    assert sum(c.scale < 1 for c in driven) > 10
    for c in driven:
        assert np.linalg.norm(c.command[:3]) <= 0.01 * (1 + 1e-12)
        assert np.linalg.norm(c.command[3:]) <= 0.05 * (1 + 1e-12)
        np.testing.assert_allclose(c.command, c.scale * c.twist_e, rtol=1e-12, atol=1e-16)


def test_watchdog_stops_when_the_camera_stops_sending():
    robot, sensor = make_task()
    result = rt.run(make_servo(), Wrapped(sensor, after=10, mode="none"), robot, rate=RATE)
    assert result.status == "stale_measurement"
    # Frames 0..9 updated the servo; the next cycles held the command until the last frame was
    # older than the bound (1.5 periods by default), then the robot was stopped.
    statuses = [c.status for c in result.history]
    assert statuses[:10] == ["ok"] * 10
    assert statuses[10:] == ["no_frame", "stale_measurement"]
    assert result.history[-1].command_kind == "stop"
    assert result.metrics["max_measurement_age"] == pytest.approx(2 / RATE)
    assert_stopped(robot)


def test_watchdog_stops_on_frames_with_old_stamps():
    robot, sensor = make_task()
    old = Wrapped(sensor, after=5, mode="old", age=0.5)
    result = rt.run(make_servo(), old, robot, rate=RATE, max_measurement_age=0.2)
    assert result.status == "stale_measurement"
    assert len(result.history) == 6
    assert_stopped(robot)


def test_tracking_lost_stops_the_robot_and_keeps_the_history():
    imaging = pytest.importorskip("visualservo.imaging")
    robot = rt.KinematicRobot(vs.Pa10Arm(), dt=1.0 / RATE)
    dots = imaging.DotTarget(TARGET, 0.008)
    sensor = rt.ProjectionSensor(
        CAMERA, TARGET, robot, CTO, eTc=ETC, measurement="image", image_target=dots
    )
    first = CAMERA.project(vs.transform_points(CTO, TARGET))
    tracker = imaging.DotTracker(CAMERA, TARGET, initial_pixels=first)
    servo = make_servo(three_d="estimated", refine_pose=True)
    blank = Wrapped(sensor, after=20, mode="blank")
    result = rt.run(servo, blank, robot, detector=tracker, rate=RATE, cdTo=CDTO)
    assert result.status == "tracking_lost"
    assert len(result.history) == 21
    assert all(c.status == "ok" for c in result.history[:20])
    # The tracked dots were the target's: within a pixel of the true projections.
    for c in result.history[:20]:
        true_px = CAMERA.project(vs.transform_points(c.true_cTo, TARGET))
        assert np.abs(c.measurement - true_px).max() < 1.0
    assert result.message
    assert_stopped(robot)


def test_an_exception_in_the_detector_is_a_status(tmp_path):
    robot, sensor = make_task()
    calls = []

    def detector(frame):
        calls.append(1)
        if len(calls) == 8:
            raise RuntimeError("camera driver fell over")
        return frame

    path = tmp_path / "run.parquet"
    result = rt.run(make_servo(), sensor, robot, detector=detector, rate=RATE, record=path)
    assert result.status == "exception"
    assert "camera driver fell over" in result.message
    assert len(result.history) == 7
    assert_stopped(robot)
    # The recording up to the failure is kept, and says how the run ended.
    cycles, settings = rt.read_recording(path)
    assert [c.index for c in cycles] == list(range(7))
    if "summary" in settings:
        assert settings["summary"]["status"] == "exception"


class FailingArm:
    """A Robot whose driver raises on the `fail_at`-th command; it counts the stops."""

    def __init__(self, robot, fail_at):
        self.robot, self.fail_at, self.commands, self.stops = robot, fail_at, 0, 0
        self.limits = robot.limits
        self.state, self.command_twist = robot.state, robot.command_twist
        self.now, self.wait_until = robot.now, robot.wait_until

    def command_joint_velocities(self, qdot):
        self.commands += 1
        if self.commands == self.fail_at:
            raise OSError("lost the connection to the controller")
        self.robot.command_joint_velocities(qdot)

    def stop(self):
        self.stops += 1
        self.robot.stop()


def test_an_exception_in_the_driver_is_a_status_and_the_robot_is_stopped():
    robot, sensor = make_task()
    arm = FailingArm(robot, fail_at=12)
    result = rt.run(make_servo(), sensor, arm, rate=RATE)
    assert result.status == "exception"
    assert "OSError: lost the connection" in result.message
    assert len(result.history) == 11
    assert arm.stops >= 1
    assert_stopped(robot)


class NaNArm(FailingArm):
    """A Robot whose state reads NaN joint positions from the 6th reading on."""

    def __init__(self, robot):
        super().__init__(robot, fail_at=-1)
        del self.state  # this class's state(), not the wrapped robot's
        self.readings = 0

    def state(self):
        self.readings += 1
        state = self.robot.state()
        if self.readings > 6:  # the runtime reads the state once before the first cycle
            return rt.RobotState(state.t, np.full(6, np.nan), state.qdot, state.bTe, state.eJe)
        return state


def test_a_non_finite_robot_state_ends_the_run_naming_it():
    robot, sensor = make_task()
    arm = NaNArm(robot)
    result = rt.run(make_servo(), sensor, arm, rate=RATE)
    assert result.status == "exception"
    assert "robot.state().q: not finite" in result.message
    assert len(result.history) == 5
    assert arm.stops >= 1
    assert_stopped(robot)


def test_a_servo_status_other_than_ok_stops_the_run():
    robot, sensor = make_task()
    calls = []

    def collapse(frame):  # from the 6th frame on, all the dots on one pixel: L is singular
        calls.append(1)
        pixels, depths = frame
        return (np.full_like(pixels, 300.0), depths) if len(calls) > 5 else frame

    result = rt.run(make_servo(), sensor, robot, detector=collapse, rate=RATE)
    assert result.status == "singular"
    assert result.history[-1].status == "singular"
    assert result.history[-1].command_kind == "stop"
    assert len(result.history) == 6
    assert_stopped(robot)


def test_keyboard_interrupt_stops_the_robot_and_returns_the_result():
    robot, sensor = make_task()
    calls = []

    def detector(frame):
        calls.append(1)
        if len(calls) == 4:
            raise KeyboardInterrupt
        return frame

    result = rt.run(make_servo(), sensor, robot, detector=detector, rate=RATE)
    assert result.status == "stopped" and result.message == "KeyboardInterrupt"
    assert len(result.history) == 3
    assert_stopped(robot)


class WallTimeArm:
    """A robot that is not a clock (as a real one): it moves by the wall time elapsed between
    the runtime's calls, so the runtime paces it with WallClock."""

    def __init__(self):
        # The kinematic clock keeps the wall time (the sensor's stamps come from it).
        self.clock = rt.WallClock()
        self.last = self.clock.now()
        self.kinematic = rt.KinematicRobot(vs.Pa10Arm(), dt=1e-3, t0=self.last)
        self.limits = self.kinematic.limits
        self.command_joint_velocities = self.kinematic.command_joint_velocities
        self.command_twist = self.kinematic.command_twist
        self.stop = self.kinematic.stop

    def state(self):
        now = self.clock.now()
        self.kinematic.wait_until(self.kinematic.now() + (now - self.last))
        self.last = now
        return self.kinematic.state()


def test_a_robot_without_a_clock_runs_on_the_wall_clock():
    arm = WallTimeArm()
    sensor = rt.ProjectionSensor(CAMERA, TARGET, arm.kinematic, CTO, eTc=ETC)
    servo = make_servo(three_d="estimated")
    result = rt.run(servo, sensor, arm, rate=200.0, max_time=0.1)
    assert result.status == "max_time"
    # 20 periods: a cycle each, but for the periods an overrun skipped (on a loaded machine).
    assert result.iterations + result.metrics["missed_periods"] == 20
    # Each cycle starts no earlier than its deadline k / rate.
    assert np.all(result.t >= np.arange(result.samples) / 200.0 - 1e-12)
    assert np.all(np.diff(result.t) > 0)
    # The arm moved towards the goal: the error decreased.
    assert result.error_norm[-1] < result.error_norm[0]


def test_an_overrun_skips_the_missed_periods():
    import time

    arm = WallTimeArm()
    sensor = rt.ProjectionSensor(CAMERA, TARGET, arm.kinematic, CTO, eTc=ETC)
    calls = []

    def slow_once(frame):  # the 5th frame takes 4 periods of 5 ms
        calls.append(1)
        if len(calls) == 5:
            time.sleep(0.02)
        return frame

    servo = make_servo(three_d="estimated")
    result = rt.run(servo, sensor, arm, detector=slow_once, rate=200.0, max_time=0.1)
    assert result.status == "max_time"
    missed = result.metrics["missed_periods"]
    assert missed >= 3
    # The periods were skipped, not run: fewer commands than periods, the time limit kept.
    assert result.iterations == 20 - missed
    assert result.history[-1].t >= 0.1 - 1e-12


def test_stop_callback_ends_the_run():
    robot, sensor = make_task()
    result = rt.run(make_servo(), sensor, robot, rate=RATE, stop=lambda: robot.now() >= 0.4)
    assert result.status == "stopped"
    assert result.iterations == 10
    assert_stopped(robot)


# --- latency ---------------------------------------------------------------------------------


def test_latency_feeds_the_measurement_k_frames_old():
    robot, sensor = make_task()
    result = rt.run(make_servo(), sensor, robot, rate=RATE, max_time=2.0, latency=3)
    assert result.status == "max_time"
    for c in result.history[:-1]:
        assert c.stamp == pytest.approx(max(c.t - 3 / RATE, 0.0), abs=1e-12)
    # What it was fed is the true projection at the time of its stamp.
    c = result.history[20]
    source = result.history[17]
    np.testing.assert_array_equal(
        c.measurement[0], CAMERA.project(vs.transform_points(source.true_cTo, TARGET))
    )


def test_prediction_is_the_first_order_of_the_true_motion():
    # The camera moves by a small displacement (v, omega) dt: the predicted pixels and depths
    # against the exact projection after the move, with a distorted camera. The residual is of
    # second order: a quarter when the displacement halves.
    from visualservo.runtime._latency import predict

    camera = vs.Camera(
        500.0, 480.0, 330.0, 230.0, width=640, height=480, distortion=[-0.1, 0.02, 0.0, 0.0, 0.0]
    )
    residuals = []
    for scale in (1e-2, 5e-3):
        displacement = scale * np.array([0.3, -0.2, 0.5, 0.4, -0.3, 0.6])
        points_c = vs.transform_points(CTO, TARGET)
        moved = vs.transform_points(vs.inverse(vs.exp_twist(displacement, 1.0)) @ CTO, TARGET)
        pixels, depths = predict((camera.project(points_c), points_c[:, 2]), displacement, camera)
        error_px = np.abs(pixels - camera.project(moved)).max()
        error_z = np.abs(depths - moved[:, 2]).max()
        residuals.append((error_px, error_z))
        assert error_px < 0.05 and error_z < 1e-4
        # Against not predicting at all: the motion is far larger than the residual.
        assert np.abs(camera.project(points_c) - camera.project(moved)).max() > 20 * error_px
    assert residuals[1][0] == pytest.approx(residuals[0][0] / 4, rel=0.15)
    assert residuals[1][1] == pytest.approx(residuals[0][1] / 4, rel=0.15)
    # A pose is moved by the inverse displacement, exactly.
    displacement = np.array([0.01, 0.0, -0.02, 0.0, 0.03, 0.0])
    np.testing.assert_allclose(
        predict(CTO, displacement),
        vs.inverse(vs.exp_twist(displacement, 1.0)) @ CTO,
        atol=1e-15,
    )


def _latency_run(latency, compensate):
    robot, sensor = make_task(vs.FreeFlyingCamera())
    return rt.run(
        make_servo(gain=4.0),
        sensor,
        robot,
        rate=RATE,
        max_time=20.0,
        joint_space=False,
        cdTo=CDTO,
        latency=latency,
        compensate_latency=compensate,
        camera=CAMERA,
    )


def test_latency_compensation_restores_the_undelayed_behaviour():
    # A gain of 4 /s with 4 frames (160 ms) of latency oscillates: the error norm rises again
    # and again and the camera travels twice the path. Predicting the old pixels forward with
    # the twists sent since brings the run back to the undelayed one.
    ideal = _latency_run(0, False)
    late = _latency_run(4, False)
    compensated = _latency_run(4, True)
    assert ideal.status == late.status == compensated.status == "converged"
    rises = {
        name: int(np.sum(np.diff(r.error_norm) > 0))
        for name, r in [("ideal", ideal), ("late", late), ("compensated", compensated)]
    }
    assert rises["ideal"] == rises["compensated"] == 0 and rises["late"] > 10
    assert late.metrics["path_length"] > 1.5 * ideal.metrics["path_length"]
    assert compensated.metrics["path_length"] < 1.05 * ideal.metrics["path_length"]
    assert compensated.metrics["time_to_converge"] == pytest.approx(
        ideal.metrics["time_to_converge"], rel=0.05
    )


# --- recording and replay --------------------------------------------------------------------


def test_replay_reproduces_the_outputs_bit_for_bit(tmp_path):
    path = tmp_path / "run.parquet"
    robot, sensor = make_task()
    result = rt.run(make_servo(), sensor, robot, rate=RATE, max_time=4.0, cdTo=CDTO, record=path)
    outputs = rt.replay(path, make_servo())
    updated = [c for c in result.history if c.updated]
    assert len(outputs) == len(updated) == 100
    for c, out in zip(updated, outputs):
        assert out.status == c.status
        assert np.array_equal(out.error, c.error)
        assert np.array_equal(out.twist, c.twist)
        assert np.array_equal(out.twist_e, c.twist_e)
        assert np.array_equal(out.qdot, c.qdot)
    cycles, settings = rt.read_recording(path)
    assert settings["scheme"] == "ibvs" and settings["joint_space"] is True
    assert len(cycles) == len(result.history)
    for a, b in zip(cycles, result.history):
        assert np.array_equal(a.command, b.command)
        assert np.array_equal(a.true_cTo, b.true_cTo)
        assert np.array_equal(a.eJe, b.eJe)
    if "summary" in settings:
        assert settings["summary"]["status"] == result.status == "max_time"


def test_replay_of_an_eye_to_hand_cartesian_run_with_compensated_latency(tmp_path):
    # Eye-to-hand the servo is given bTe every cycle and estimates the 3D points by POSIT; with
    # the latency compensation (the second run) it is fed predicted pixels. The recording holds
    # what the servo was given, so the replay is exact in both.
    path = tmp_path / "e2h.parquet"
    eTo = vs.pose([0.0, 0.0, 0.1], [0.0, 0.0, 0.0])
    robot = rt.KinematicRobot(vs.Pa10Arm(), dt=1.0 / RATE)
    sensor = rt.ProjectionSensor(CAMERA, TARGET, robot, CTO, configuration="eye_to_hand", eTo=eTo)
    bTc = vs.Pa10Arm().bTe @ eTo @ vs.inverse(CTO)

    def servo():
        s = vs.Servo(
            "points3d",
            camera=CAMERA,
            target=TARGET,
            gain=0.5,
            three_d="estimated",
            configuration="eye_to_hand",
            bTc=bTc,
        )
        s.set_desired_pose(CDTO)
        return s

    result = rt.run(
        servo(),
        sensor,
        robot,
        rate=RATE,
        max_time=2.0,
        joint_space=False,
        configuration="eye_to_hand",
        record=path,
    )
    outputs = rt.replay(path, servo())
    updated = [c for c in result.history if c.updated]
    assert len(outputs) == len(updated) == 50
    assert all(np.array_equal(o.twist_e, c.twist_e) for o, c in zip(outputs, updated))
    assert all(o.qdot is None for o in outputs)

    path = tmp_path / "late.parquet"
    robot, sensor = make_task()
    result = rt.run(
        make_servo(gain=2.0),
        sensor,
        robot,
        rate=RATE,
        max_time=2.0,
        latency=3,
        compensate_latency=True,
        camera=CAMERA,
        record=path,
    )
    outputs = rt.replay(path, make_servo(gain=2.0))
    updated = [c for c in result.history if c.updated]
    assert all(np.array_equal(o.qdot, c.qdot) for o, c in zip(outputs, updated))
    # What was fed is the prediction, not the old frame.
    c = result.history[20]
    old = CAMERA.project(vs.transform_points(result.history[17].true_cTo, TARGET))
    assert not np.array_equal(c.measurement[0], old)


def test_replay_of_a_damaged_or_foreign_file_names_it(tmp_path):
    pa = pytest.importorskip("pyarrow")
    pq = pytest.importorskip("pyarrow.parquet")
    path = tmp_path / "run.parquet"
    robot, sensor = make_task()
    rt.run(make_servo(), sensor, robot, rate=RATE, max_time=1.0, record=path)
    data = path.read_bytes()
    damaged = tmp_path / "damaged.parquet"
    damaged.write_bytes(data[: len(data) // 2])
    with pytest.raises(ValueError, match="damaged.parquet"):
        rt.replay(damaged, make_servo())
    foreign = tmp_path / "foreign.parquet"
    pq.write_table(pa.table({"x": [1.0, 2.0]}), foreign)
    with pytest.raises(ValueError, match="foreign.parquet"):
        rt.replay(foreign, make_servo())
    with pytest.raises(ValueError, match="missing.parquet"):
        rt.replay(tmp_path / "missing.parquet", make_servo())


# --- bad input -------------------------------------------------------------------------------


def test_bad_arguments_raise_before_the_robot_moves():
    robot, sensor = make_task()
    q = robot.robot.q.copy()
    undesired = vs.Servo("ibvs", camera=CAMERA, target=TARGET)
    with pytest.raises(ValueError, match="servo"):
        rt.run(undesired, sensor, robot)
    with pytest.raises(TypeError, match="servo"):
        rt.run("ibvs", sensor, robot)
    with pytest.raises(TypeError, match="robot"):
        rt.run(make_servo(), sensor, vs.Pa10Arm())
    with pytest.raises(TypeError, match="sensor"):
        rt.run(make_servo(), object(), robot)
    with pytest.raises(ValueError, match="rate"):
        rt.run(make_servo(), sensor, robot, rate=0.0)
    with pytest.raises(ValueError, match="rate"):
        rt.run(make_servo(), sensor, robot, rate=math.nan)
    with pytest.raises(ValueError, match="latency"):
        rt.run(make_servo(), sensor, robot, latency=-1)
    with pytest.raises(ValueError, match="configuration"):
        rt.run(make_servo(), sensor, robot, configuration="hand")
    with pytest.raises(ValueError, match="cdTo"):
        rt.run(make_servo(), sensor, robot, cdTo=np.eye(3))
    np.testing.assert_array_equal(robot.robot.q, q)
    with pytest.raises(ValueError, match="cTo"):
        rt.ProjectionSensor(CAMERA, TARGET, robot, vs.pose([0, 0, -0.5], [0, 0, 0]))
    with pytest.raises(ValueError, match="measurement"):
        rt.ProjectionSensor(CAMERA, TARGET, robot, CTO, measurement="depth")
    with pytest.raises(TypeError, match="robot"):
        rt.KinematicRobot("pa10")
    with pytest.raises(ValueError, match="dt"):
        rt.KinematicRobot(vs.Pa10Arm(), dt=0.0)
    with pytest.raises(ValueError, match="qdot"):
        robot.command_joint_velocities([np.nan] * 6)
    with pytest.raises(ValueError, match="twist_e"):
        robot.command_twist(np.zeros(5))


def test_reprs_name_the_parts():
    robot, sensor = make_task()
    result = rt.run(make_servo(), sensor, robot, rate=RATE, max_time=0.2)
    assert "KinematicRobot(Pa10Arm" in repr(robot)
    assert "ProjectionSensor(4 points" in repr(sensor)
    assert "status='max_time'" in repr(result) and "iterations=5" in repr(result)
    assert repr(result.history[0]) == (
        "Cycle(index=0, t=0, status='ok', command_kind='joint', scale=1)"
    )
    assert repr(rt.WallClock()) == "WallClock()"
