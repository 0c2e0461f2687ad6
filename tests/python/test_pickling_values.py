"""pickle and copy.deepcopy of the public value types beyond tests/python/test_pickling.py: a
walk of the public API finds every class, each value type round-trips exactly (also through a
process pool), a servo mid-run continues bit for bit after the trip, and a state of another
version or a damaged one is a clear ValueError."""

import copy
import enum
import importlib
import inspect
import pickle
import pkgutil
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pytest
import visualservo as vs

CAMERA = vs.Camera(800.0, 800.0, 320.0, 240.0, width=640, height=480)
TARGET = vs.targets.tetrahedron(0.1)
CDTO = vs.pose([0.0, 0.0, 0.5], [0.0, 0.0, 0.0])


def _measurement(k):
    points = vs.transform_points(vs.pose([0.02 + 1e-3 * k, 0.01, 0.6], [0.1, 0.0, 0.2]), TARGET)
    return CAMERA.project(points), points[:, 2]


class PyCentroidDepth(vs.TaskFeature):
    """ln Z of the centroid of the measured points, a Python subclass of the library's base."""

    def __init__(self):
        super().__init__("py_centroid_depth")
        self.calls = 0

    def update(self, measurement):
        self.calls += 1
        rays = np.c_[CAMERA.normalize(measurement["pixels"]), np.ones(len(TARGET))]
        g = (rays * measurement["depths"][:, None]).mean(axis=0)
        return np.log([g[2]]), np.array([[0.0, 0.0, -1.0, -g[1], g[0], 0.0]]) / g[2]


def _servo(kind):
    """A servo after three updates of `kind`: its state is what the trip must carry."""
    eJe = None
    if kind == "ibvs":
        servo = vs.Servo("ibvs", camera=CAMERA, target=TARGET)
    elif kind == "smooth_start":
        servo = vs.Servo("ibvs_depth", camera=CAMERA, target=TARGET, smooth_start=3.0)
    elif kind == "joint_norm":
        servo = vs.Servo("ibvs", camera=CAMERA, target=TARGET, projector="norm")
        eJe = vs.Pa10Arm().jacobian()
    elif kind == "estimated":
        servo = vs.Servo("pbvs", camera=CAMERA, target=vs.targets.square(0.1), three_d="estimated")
    elif kind == "dof":
        servo = vs.Servo("ibvs", camera=CAMERA, target=TARGET, dof=[1, 1, 0, 1, 1, 1])
    else:
        servo = vs.Servo(
            [vs.image_point_task_feature(), vs.CentroidDepthFeature()], camera=CAMERA, target=TARGET
        )
        servo.add_feature(PyCentroidDepth(), select=[True])
        servo.add_feature(vs.target_line_task_feature(0, 1))
    servo.set_desired_pose(CDTO)
    for k in range(3):
        servo.update(*_servo_input(servo, kind, k), eJe=eJe)
    return servo, eJe


def _servo_input(servo, kind, k):
    pixels, depths = _measurement(k)
    if kind == "estimated":
        target = vs.targets.square(0.1)
        points = vs.transform_points(vs.pose([0.02 + 1e-3 * k, 0.01, 0.6], [0.1, 0.0, 0.2]), target)
        return CAMERA.project(points), 0.1 * k
    return (pixels, depths), 0.1 * k


SERVO_KINDS = ["ibvs", "smooth_start", "joint_norm", "estimated", "dof", "stack"]


def _simulation_result():
    return vs.simulate(
        "ibvs", TARGET, vs.pose([0.02, 0.01, 0.6], [0.1, 0.0, 0.2]), CDTO, camera=CAMERA
    )


def _samples():
    """One instance of every public value type this file covers, by class name."""
    centroid = vs.CentroidDepthFeature()
    centroid.set_desired_from_points(vs.transform_points(CDTO, TARGET))
    centroid.update_from_points(vs.transform_points(vs.pose([0.01, 0.0, 0.7], [0, 0, 0.1]), TARGET))
    return {
        "Servo": _servo("smooth_start")[0],
        "SimulationResult": _simulation_result(),
        "FreeFlyingCamera": vs.FreeFlyingCamera(vs.pose([0.1, 0.2, 0.3], [0.1, 0.2, 0.3])),
        "CartesianGantry": vs.CartesianGantry([0.1, 0.0, 0.2, 0.0, 0.1, 0.0]),
        "Pa10Arm": vs.Pa10Arm([0.1, -0.2, 1.2, 0.1, 0.4, -0.3]),
        "EyeInHand": vs.EyeInHand(vs.pose([0.0, 0.0, 0.1], [0.0, 0.0, 0.5])),
        "TexturedPlane": vs.TexturedPlane(np.arange(12.0).reshape(3, 4), 0.4, 0.3, background=0.5),
        "CentroidDepthFeature": centroid,
        "TaskFeature": vs.target_line_task_feature(0, 2, interaction="mean"),
    }


# Public classes that are not values that travel: live resources (scenes, renderers, trackers,
# clocks, protocol classes), views into another object, or bases that are never instantiated.
NOT_VALUES = {
    "ArmScene",
    "PandaScene",
    "UR5eScene",
    "Renderer",
    "DotTracker",
    "KeypointTracker",
    "KltTracker",
    "KeypointMatcher",
    "MarkerDetector",
    "Clock",
    "WallClock",
    "Sensor",
    "Robot",
    "ProjectionSensor",
    "KinematicRobot",
    "FeatureBase",
    "PoseFeatureBase",
    "LinearPointFeatures",
    "ServoSimulation",
}
# Already covered by tests/python/test_pickling.py.
COVERED_ELSEWHERE = {
    "Camera",
    "StereoRig",
    "PixelNoise",
    "AdaptiveGain",
    "JointLimitAvoidance",
    "ServoOutput",
    "SchemeTraits",
    "CameraInfo",  # test_ros2_messages_round_trip below
    "RegionOfInterest",  # test_ros2_messages_round_trip below
    "ServoOptions",  # test_option_fields.py
    "SimulationOptions",  # test_option_fields.py
}


def _public_classes():
    """Every public class of the package and its public subpackages, by name."""
    names = ["visualservo"] + [
        m.name
        for m in pkgutil.walk_packages(vs.__path__, "visualservo.")
        if not any(part.startswith("_") for part in m.name.split("."))
    ]
    found = {}
    for name in names:
        try:
            module = importlib.import_module(name)
        except ImportError:  # an optional dependency's module
            continue
        for attr, obj in vars(module).items():
            if attr.startswith("_") or not inspect.isclass(obj):
                continue
            if not (obj.__module__ or "").startswith("visualservo"):
                continue
            if issubclass(obj, (BaseException, enum.Enum)):
                continue
            found.setdefault(obj.__name__, obj)
    return found


def test_every_public_class_is_accounted_for():
    from test_pickling_families import SAMPLE_NAMES
    from test_pickling_python import PYTHON_SAMPLES

    classes = _public_classes()
    accounted = set(_samples()) | NOT_VALUES | COVERED_ELSEWHERE | set(PYTHON_SAMPLES)
    accounted |= set(SAMPLE_NAMES)
    missing = sorted(set(classes) - accounted)
    assert not missing, f"public classes with no pickling test: {missing}"


def _state(value):
    return pickle.dumps(value)


def _same(a, b, name):
    """The same state: the copy pickles to the same bytes and shows the same public values."""
    assert type(a) is type(b)
    assert _state(a) == _state(b), name
    assert repr(a) == repr(b)
    for attr in dir(a):
        if attr.startswith("_"):
            continue
        x = getattr(a, attr)
        if callable(x):
            continue
        y = getattr(b, attr)
        if isinstance(x, np.ndarray):
            np.testing.assert_array_equal(x, y, err_msg=f"{name}.{attr}")
        elif isinstance(x, (float, int, str, bool, tuple, type(None))):
            assert x == y or (x != x and y != y), f"{name}.{attr}: {x!r} != {y!r}"


@pytest.mark.parametrize("name", list(_samples()))
def test_pickle_and_deepcopy_round_trip_exactly(name):
    value = _samples()[name]
    for make in (lambda v: pickle.loads(pickle.dumps(v)), copy.deepcopy):
        _same(value, make(value), name)


def test_robots_keep_their_kinematics_and_the_result_its_history():
    samples = _samples()
    for name in ("FreeFlyingCamera", "CartesianGantry", "Pa10Arm"):
        robot = samples[name]
        back = pickle.loads(pickle.dumps(robot))
        np.testing.assert_array_equal(back.q, robot.q)
        np.testing.assert_array_equal(back.bTe, robot.bTe)
        np.testing.assert_array_equal(back.jacobian(), robot.jacobian())
        np.testing.assert_array_equal(back.lower_limits, robot.lower_limits)
        step, step_back = robot.step(np.full(6, 0.01), 0.1), back.step(np.full(6, 0.01), 0.1)
        np.testing.assert_array_equal(back.q, robot.q)
        assert repr(step) == repr(step_back)
    result = samples["SimulationResult"]
    back = pickle.loads(pickle.dumps(result))
    assert back.status == result.status and back.iterations == result.iterations > 10
    for attr in ("t", "cTo", "wTc", "pixels", "features", "error", "velocity", "condition"):
        np.testing.assert_array_equal(getattr(back, attr), getattr(result, attr), err_msg=attr)
    assert back.metrics == result.metrics
    plane = samples["TexturedPlane"]
    back = pickle.loads(pickle.dumps(plane))
    cTo = vs.pose([0.0, 0.0, 1.0], [0.0, 0.0, 0.0])
    np.testing.assert_array_equal(back.render(CAMERA, cTo), plane.render(CAMERA, cTo))


@pytest.mark.parametrize("kind", SERVO_KINDS)
def test_a_servo_mid_run_continues_bit_for_bit(kind):
    servo, eJe = _servo(kind)
    copies = [pickle.loads(pickle.dumps(servo)), copy.deepcopy(servo)]
    for c in copies:
        np.testing.assert_array_equal(c.value, servo.value)
        np.testing.assert_array_equal(c.desired, servo.desired)
        assert repr(c) == repr(servo) and c.feature_names == servo.feature_names
    for k in range(3, 6):
        out = servo.update(*_servo_input(servo, kind, k), eJe=eJe)
        twist, error = out.twist.copy(), out.error.copy()
        qdot = None if out.qdot is None else out.qdot.copy()
        assert out.status == "ok"
        assert (qdot is not None) == (kind == "joint_norm")
        for c in copies:
            o = c.update(*_servo_input(c, kind, k), eJe=eJe)
            np.testing.assert_array_equal(o.twist, twist)
            np.testing.assert_array_equal(o.error, error)
            if qdot is not None:
                np.testing.assert_array_equal(o.qdot, qdot)
    if kind == "joint_norm":
        for c in copies:
            np.testing.assert_array_equal(c.projector(), servo.projector())
    if kind == "stack":  # the Python member travelled with its own state
        assert [c.feature_names for c in copies][0][2] == "py_centroid_depth"


def test_a_servo_before_its_desired_state_travels_too():
    servo = vs.Servo("ibvs", camera=CAMERA, target=TARGET, gain=(2.0, 0.3, 20.0))
    back = pickle.loads(pickle.dumps(servo))
    assert not back.has_desired and repr(back) == repr(servo)
    back.set_desired_pose(CDTO)
    servo.set_desired_pose(CDTO)
    np.testing.assert_array_equal(
        back.update(_measurement(0)).twist, servo.update(_measurement(0)).twist
    )


def _continue(servo_and_input):
    servo, measurement, t = servo_and_input
    return servo.update(measurement, t).twist, servo


def test_servos_and_values_travel_through_a_process_pool():
    samples = _samples()
    servos = [_servo(kind)[0] for kind in ("ibvs", "smooth_start")]
    inputs = [(s, *_servo_input(s, "ibvs", 4)) for s in servos]
    with ProcessPoolExecutor(max_workers=1) as pool:
        back = list(pool.map(_round_trip, samples.values()))
        continued = list(pool.map(_continue, inputs))
    for (name, value), b in zip(samples.items(), back):
        _same(value, b, name)
    for (servo, measurement, t), (twist, returned) in zip(inputs, continued):
        np.testing.assert_array_equal(twist, servo.update(measurement, t).twist)
        np.testing.assert_array_equal(returned.error, servo.error)


def _round_trip(value):
    return value


@pytest.mark.parametrize("name", list(_samples()))
def test_a_state_of_another_version_or_damaged_is_a_clear_value_error(name):
    value = _samples()[name]
    cls = type(value)
    reduced = value.__reduce_ex__(2)
    if name == "TaskFeature":  # rebuilt by its factory: the state is the factory's argument
        rebuild, (klass, state) = reduced[0], reduced[1]
        with pytest.raises(ValueError, match="TaskFeature: cannot unpickle a state of version 99"):
            rebuild(klass, (99, state[1]))
        with pytest.raises(ValueError, match="TaskFeature: cannot unpickle this state"):
            rebuild(klass, (1, ("os.system", (), "")))
        return
    state = value.__getstate__()
    assert state[0] == 1
    with pytest.raises(ValueError, match=f"{name}: cannot unpickle a state of version 99"):
        cls.__new__(cls).__setstate__((99, state[1]))
    with pytest.raises(ValueError, match=f"{name}: cannot unpickle this state"):
        cls.__new__(cls).__setstate__("garbage")
    damaged = state[1][:-1] if isinstance(state[1], tuple) else "garbage"
    with pytest.raises(ValueError, match=f"{name}: cannot unpickle this state"):
        cls.__new__(cls).__setstate__((1, damaged))


def test_a_damaged_servo_state_is_refused_naming_it():
    servo = _servo("ibvs")[0]
    version, (model, options, members, state) = servo.__getstate__()
    bad = list(state)
    bad[3] = np.zeros(3)  # s of another dimension than the task's
    with pytest.raises(ValueError, match="Servo: cannot unpickle this state: .*feature dimension"):
        vs.Servo.__new__(vs.Servo).__setstate__((1, (model, options, members, tuple(bad))))
    assert options == vs.ServoOptions("ibvs").__getstate__()[1]  # its options' own state
    with pytest.raises(ValueError, match="Servo: cannot unpickle this state: .*gain"):
        bad = {**options, "gain": -1.0}
        vs.Servo.__new__(vs.Servo).__setstate__((1, (model, bad, members, state)))
    with pytest.raises(ValueError, match="Servo: cannot unpickle this state: .*unknown keyword"):
        bad = {**options, "foreign": 1}
        vs.Servo.__new__(vs.Servo).__setstate__((1, (model, bad, members, state)))
    with pytest.raises(ValueError, match="Servo: cannot unpickle this state: .*bytes"):
        vs.Servo.__new__(vs.Servo).__setstate__((1, (model, b"\0" * 7, members, state)))
    bad = list(state)
    bad[6] = float("nan")  # the smooth start's time
    with pytest.raises(ValueError, match="Servo: cannot unpickle this state: .*non-finite"):
        vs.Servo.__new__(vs.Servo).__setstate__((1, (model, options, members, tuple(bad))))


# A Servo pickled by the release that wrote its options as the raw bytes of the C++ struct
# (ibvs, camera CAMERA, target TARGET, gain (2, 0.3, 20), max_linear_speed 0.2, desired CDTO,
# one update with _measurement(0) at t = 0), zlib-compressed and base64-encoded.
LEGACY_SERVO = (
    "eNprYJm6hpcBDHoEyzKLSxNzilOLyvL14pPzi1Kn9LAGg3hTJk/RbJzizaihkcHQw+acmJtalAgXc3fohBiAxCiBMf"
    "KgDAYo8G1g8n3A2COWV5pbUAmxRC+3NKckM7GoKLFySg9PfFFqcn5ecUlRaXIJ0IoeVrDKKT3seSkQJZOneDO0TnFm"
    "TJrSPiVoioY3ozdr65QMrh7WlJLKglSQFqY0iymdHRBZ5h5Gmyl+fn5e/4EATHgzlExJ6nTWYCASTAEqL5nSNiXJL4"
    "MzgwdkdwYfzGYWb+a2KRliHc4JXMn/AyWkFtmj0fvRaHsS+XBxkCuw2c8Csb8B4tYP9sT5ifrqQO7zZhjsLsR0H4gj"
    "1unMgE82wxgo6VcyxXkGmqEOxmBwGeoGE4fet1sXfD+2wQ7M7TjsMGsmCJyEyn+oB1P1mK6DqNsJVVfngMpncIBQnQ"
    "4w9cj2PASaN8VPo0MDW+AzQQLfwbOn93CQb7nDg5Uxud/PljsohC2exGFU4LC9uMhm7aYCqHyRg+MaN1XBlDSouiKH"
    "vOdPKqJS0x1wBA/EfEgAYbEeErYKht/kWxcqPrSfL3zg6549d+E0TBxX2qZW3iLX/oFNuQ/sCaRcbwZ8gQ/iCPcwZZ"
    "ogisIMcSwFIVh7yRRguc4NLur9S0sKSkvghTumwWyQWDWYsHvpggzOdvvEWxue+6rNsF/2tHL6sbb59m/u5F7QCFlk"
    "/4hJ50Dv2fL993ZYHbymtAmHL6hrGgfENIcDLmVyLn9kHBxu3pe/8V7GoUF20deiEiuHllA1Ect6F4cN1RXLZO7aOj"
    "DIHjdSDOc8cKPizpzVZ1wdFNRajk/5pYAjuXN4s4FThFMDIzDLxkfebO+ffAAWXfxfJiSHOE6D8yMYpGfxMiH4Th4l"
    "1XvOINTDsz6Z5hRuOpzypSHc4aWTVuLe+nAH6dOnhaLykx1adqpO89jkeEDD1+qjt4/3gd7CPxa+aZEOJdMOT2xz0D"
    "0QJyTx3rM/8MDNdsc/5txCDkubCiaJqHQ6zKw80KQQw3ig+bbg0s/MnQ5ab1c+uvWE8YDEDIWJPoqdDgaF7pvPJjyw"
    "38/ieWalcKfDFuOZvhIqnTBzDszcNvmNk0/nAag5DlZb4ubN5ew8ADXHIXMhi+sths4DUHP2F8RmKEzk8HN4oGW9QI"
    "7L78CHT7VrWR4aH3igd7vo15XQAwZ3d4R73vJxCFAK0o9isnc4ENH96oO224EDS+3/rSxXciBYYJMvWQIUADZdgnyn"
    "xD5ONXW3vwwp5t0dQi/cEM2cVuXN5m7/ARIb3oiWDZzR4c0Cai+04UugMansV5wPljus4+ZVETpY5LDj9LY5dqWVDo"
    "scA7LuN2c73L7LFXuLv8hhmfR3Lc/ZRQ6XmPg2OOUUO1zQjD3KXJoB9j3chZ1wq3HnLwYSAf7cSh3TkIK8k6zyjUxJ"
    "og32ZsDiLjZYKaDASGqRT25VMXT14UhGo0FIWhBqdIBByRQQBBYsegBsLYXP"
)


def test_a_servo_pickled_with_raw_options_still_reads_or_is_refused_clearly():
    import base64
    import zlib

    data = zlib.decompress(base64.b64decode(LEGACY_SERVO))
    try:
        back = pickle.loads(data)
    except ValueError as error:  # a build whose ServoOptions has another layout
        assert str(error).startswith("Servo: cannot unpickle this state") and "bytes" in str(error)
        return
    servo = vs.Servo(
        "ibvs", camera=CAMERA, target=TARGET, gain=(2.0, 0.3, 20.0), max_linear_speed=0.2
    )
    servo.set_desired_pose(CDTO)
    servo.update(_measurement(0), 0.0)
    assert back.options == servo.options
    assert isinstance(back.__getstate__()[1][1], dict)  # written again in the readable form
    for k in (1, 2):
        np.testing.assert_array_equal(
            back.update(_measurement(k), 0.1 * k).twist,
            servo.update(_measurement(k), 0.1 * k).twist,
        )


def test_ros2_messages_round_trip():
    pytest.importorskip(
        "cyclonedds", reason="the ROS 2 messages need cyclonedds (pip install .[ros2])"
    )
    from visualservo.ros2 import CameraInfo, RegionOfInterest

    roi = RegionOfInterest(x_offset=3, y_offset=4, height=100, width=200, do_rectify=True)
    info = CameraInfo(
        height=480,
        width=640,
        distortion_model="equidistant",
        d=[0.1, -0.02, 0.003, -0.0004],
        k=[500.0, 0.0, 320.5, 0.0, 501.0, 240.25, 0.0, 0.0, 1.0],
        roi=roi,
    )
    for message in (roi, info):
        for back in (pickle.loads(pickle.dumps(message)), copy.deepcopy(message)):
            assert back == message and back is not message
    assert pickle.loads(pickle.dumps(info)).roi.width == 200
