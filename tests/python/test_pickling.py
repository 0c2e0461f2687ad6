"""pickle and copy.deepcopy of the value types: exact round trips, also through a process pool,
and a clear ValueError for a state of another version."""

import copy
import pickle
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pytest
import visualservo as vs

CAMERA = vs.Camera(
    800.0,
    790.0,
    320.5,
    241.0,
    0.5,
    width=640,
    height=480,
    distortion=[0.1, -0.02, 1e-3, 2e-4, 0.01],
)


def _output():
    target = vs.targets.tetrahedron(0.1)
    servo = vs.Servo("ibvs", camera=CAMERA, target=target)
    servo.set_desired_pose(vs.pose([0.0, 0.0, 0.5], [0.0, 0.0, 0.0]))
    p = vs.transform_points(vs.pose([0.02, 0.01, 0.6], [0.1, 0.0, 0.2]), target)
    return servo.update((CAMERA.project(p), p[:, 2]), 0.5, eJe=np.eye(6))


def _values():
    noise = vs.PixelNoise.gaussian(0.5, 1.0, seed=3)
    noise.apply(np.zeros((5, 2)))  # a generator that has drawn: its state must travel too
    return {
        "Camera": CAMERA,
        "StereoRig": vs.StereoRig(
            vs.Camera(300.0, 450.0, 100.0, 100.0, width=200, height=200), 0.118
        ),
        "PixelNoise": noise,
        "AdaptiveGain": vs.AdaptiveGain.adaptive(2.0, 0.4, 30.0),
        "JointLimitAvoidance": vs.JointLimitAvoidance(0.2, 3.0),
        "ServoOutput": _output(),
        "SchemeTraits": vs.scheme("stereo_disparity"),
        "ServoOptions": vs.ServoOptions("pbvs", gain=(2.0, 0.4, 30.0), robust="huber"),
        "SimulationOptions": vs.SimulationOptions(
            "ibvs", joint_limit_avoidance=vs.JointLimitAvoidance(0.2, 3.0), seed=7
        ),
    }


def _same(a, b, name):
    """Every public attribute equal (arrays bit for bit), and for the noise the same draws."""
    assert type(a) is type(b)
    if name == "PixelNoise":
        np.testing.assert_array_equal(a.apply(np.zeros((4, 2))), b.apply(np.zeros((4, 2))))
    for attr in dir(a):
        if attr.startswith("_"):
            continue
        x = getattr(a, attr)
        if callable(x):
            continue
        y = getattr(b, attr)
        if isinstance(x, np.ndarray):
            np.testing.assert_array_equal(x, y, err_msg=f"{name}.{attr}")
        elif isinstance(x, (vs.Camera,)):
            _same(x, y, "Camera")
        else:
            assert x == y or (x != x and y != y), f"{name}.{attr}: {x!r} != {y!r}"
    assert repr(a) == repr(b)


@pytest.mark.parametrize("name", list(_values()))
def test_pickle_and_deepcopy_round_trip_exactly(name):
    value = _values()[name]
    for make in (lambda v: pickle.loads(pickle.dumps(v)), copy.deepcopy, copy.copy):
        _same(value, make(value), name)


def _round_trip(value):
    return value


def test_values_travel_through_a_process_pool():
    values = _values()
    with ProcessPoolExecutor(max_workers=1) as pool:
        back = dict(zip(values, pool.map(_round_trip, values.values())))
    for name, value in values.items():
        _same(value, back[name], name)


@pytest.mark.parametrize("name", ["Camera", "StereoRig", "PixelNoise", "ServoOutput"])
def test_a_state_of_another_version_is_a_clear_value_error(name):
    value = _values()[name]
    state = value.__getstate__()
    assert state[0] == 1
    cls = type(value)
    with pytest.raises(ValueError, match=f"{name}: cannot unpickle a state of version 99"):
        cls.__new__(cls).__setstate__((99, state[1]))
    with pytest.raises(ValueError, match=f"{name}: cannot unpickle this state"):
        cls.__new__(cls).__setstate__("garbage")
    with pytest.raises(ValueError, match=f"{name}: cannot unpickle"):
        pickle.loads(pickle.dumps(value).replace(b"K\x01", b"K\x63", 1))
