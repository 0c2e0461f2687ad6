"""pickle and copy.deepcopy of the package's Python value types (targets, setups, campaign
specs, calibration and run results): exact round trips, also through a process pool."""

import copy
import dataclasses
import pickle
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pytest
import visualservo as vs
from visualservo import campaign, imaging, perception, runtime, tasks
from visualservo.paper import experiments
from visualservo.sim import arm_demo

CAMERA = vs.Camera(800.0, 800.0, 320.0, 240.0, width=640, height=480)
RNG = np.random.default_rng(5)


def _campaign():
    return campaign.Campaign(
        {
            "campaign": {"name": "small", "seed": 7, "seeds": 2, "schemes": ["ibvs", "pbvs"]},
            "options": {"max_time": 20.0},
            "tasks": {"t1": {"kind": "benchmark", "benchmark": "table1", "robot": "gantry"}},
        }
    )


def _output():
    servo = vs.Servo("ibvs", camera=CAMERA, target=vs.targets.square(0.1))
    servo.set_desired_pose(vs.pose([0.0, 0.0, 0.5], [0.0, 0.0, 0.0]))
    p = vs.transform_points(vs.pose([0.01, 0.0, 0.6], [0.0, 0.0, 0.1]), vs.targets.square(0.1))
    return servo.update((CAMERA.project(p), p[:, 2]))


def _arm_description():
    from visualservo.sim.mujoco import ArmDescription

    a = RNG.normal(size=6)
    return ArmDescription("arm", "dh", RNG.normal(size=(6, 4)), np.eye(4), -a, a, a, a, a * 0, a)


def _mujoco_targets():
    from visualservo.sim.mujoco import DiscTarget, SegmentTarget

    discs = np.c_[RNG.normal(size=(4, 3)), np.tile([0.0, 0.0, 1.0, 0.01], (4, 1))]
    return DiscTarget(discs), SegmentTarget(RNG.normal(size=(2, 6)))


def _samples():
    pose = vs.pose([0.1, 0.0, 0.6], [0.0, 0.1, 0.2])
    fields = dict(
        status="converged",
        scheme="ibvs",
        t=np.arange(3.0),
        cTo=np.stack([pose] * 3),
        pixels=RNG.normal(size=(3, 4, 2)),
        metrics={"path_ratio": 1.2},
        final_translation_error=1e-4,
        final_rotation_error=1e-5,
    )
    samples = {
        "BenchmarkTask": tasks.get_task("table1"),
        "Campaign": _campaign(),
        "Board": perception.Board("chessboard", 5, 4, 0.03),
        "DotTarget": imaging.DotTarget(vs.targets.square(0.1), 0.01),
        "DotDetection": imaging.DotDetection(RNG.normal(size=(4, 2)), True, "tracking", np.ones(4)),
        "MarkerDetection": imaging.MarkerDetection(RNG.normal(size=(4, 2)), True, "tracking"),
        "ImageSimulationResult": imaging.ImageSimulationResult(**fields),
        "KeypointSimulationResult": perception.KeypointSimulationResult(**fields),
        "HandEyeCalibration": perception.HandEyeCalibration(
            setup="eye_in_hand",
            method="tsai",
            refined=True,
            X=pose,
            per_view_rms_px=np.ones(3),
            per_view_translation_m=np.zeros(3),
        ),
        "IntrinsicsCalibration": perception.IntrinsicsCalibration(
            camera=CAMERA, rms_px=0.2, per_image_rms_px=np.ones(2), not_found=[]
        ),
        "KeypointMatch": perception.KeypointMatch(
            np.arange(4),
            RNG.normal(size=(4, 2)),
            RNG.normal(size=(4, 2)),
            np.ones(4, bool),
            np.eye(3),
        ),
        "MatchedStep": perception.MatchedStep(
            _output(), np.arange(4), np.ones(4), np.ones(4), np.ones(8)
        ),
        "MonocularSetup": experiments.MonocularSetup(),
        "StereoSetup": experiments.StereoSetup(noise_px=(0.5, 1.0)),
        "RobotState": runtime.RobotState(0.1, np.ones(6), np.zeros(6), pose, np.eye(6)),
        "JointLimits": runtime.JointLimits(-np.ones(6), np.ones(6), np.ones(6), np.ones(6)),
        "RunResult": runtime.RunResult("converged", [], {"iterations": 3}, 50.0),
        "ArmRun": arm_demo.ArmRun(
            "ibvs",
            "square",
            "ur5e",
            "eye_in_hand",
            CAMERA,
            vs.targets.square(0.1),
            pose,
            pose,
            0.5,
            50.0,
            (1e-3, 1e-2),
            runtime.RunResult("converged", [], {"iterations": 0}, 50.0),
            None,
            [],
            None,
        ),
    }
    samples["Cycle"] = runtime.Cycle(
        0,
        0.0,
        None,
        (np.ones((4, 2)), np.ones(4)),
        "ok",
        np.ones(8),
        np.ones(6),
        np.ones(6),
        None,
        "twist",
        np.ones(6),
        1.0,
        np.zeros(6),
        np.zeros(6),
        pose,
        np.eye(6),
        None,
    )
    return samples


OPTIONAL = {
    "ArmDescription": _arm_description,
    "DiscTarget": lambda: _mujoco_targets()[0],
    "SegmentTarget": lambda: _mujoco_targets()[1],
    "MarkerTarget": lambda: imaging.MarkerTarget("DICT_4X4_50", 3, 0.1),
}
# The names test_pickling_values.py counts as covered here.
PYTHON_SAMPLES = set(_samples()) | set(OPTIONAL)


def _optional(name):
    if name == "MarkerTarget":
        pytest.importorskip("cv2", reason="a marker target needs opencv (pip install .[vision])")
    else:
        pytest.importorskip("mujoco", reason="the arm scenes need mujoco (pip install .[mujoco])")
    return OPTIONAL[name]()


def _equal(a, b, where):
    """a and b hold the same values (arrays bit for bit, nested containers and objects)."""
    assert type(a) is type(b), where
    if isinstance(a, np.ndarray):
        assert a.dtype == b.dtype, where
        np.testing.assert_array_equal(a, b, err_msg=where)
    elif isinstance(a, dict):
        assert a.keys() == b.keys(), where
        for k in a:
            _equal(a[k], b[k], f"{where}[{k!r}]")
    elif isinstance(a, (list, tuple)):
        assert len(a) == len(b), where
        for i, (x, y) in enumerate(zip(a, b)):
            _equal(x, y, f"{where}[{i}]")
    elif type(a).__module__ == "visualservo._core":  # its state, as its own pickling gives it
        assert pickle.dumps(a) == pickle.dumps(b), where
    elif dataclasses.is_dataclass(a) or hasattr(a, "__dict__") and not isinstance(a, type):
        _equal(vars(a), vars(b), where)
    elif isinstance(a, float) and a != a:
        assert b != b, where
    else:
        assert a == b, where


@pytest.mark.parametrize("name", sorted(PYTHON_SAMPLES))
def test_pickle_and_deepcopy_round_trip_exactly(name):
    value = _samples()[name] if name not in OPTIONAL else _optional(name)
    for make in (lambda v: pickle.loads(pickle.dumps(v)), copy.deepcopy):
        back = make(value)
        _equal(value, back, name)
        assert repr(back) == repr(value)


def _round_trip(value):
    return value


def test_python_values_travel_through_a_process_pool():
    samples = _samples()
    with ProcessPoolExecutor(max_workers=1) as pool:
        back = list(pool.map(_round_trip, samples.values()))
    for (name, value), b in zip(samples.items(), back):
        _equal(value, b, name)


def test_a_charuco_board_rebuilds_its_opencv_board():
    pytest.importorskip("cv2", reason="a ChArUco board needs opencv (pip install .[vision])")
    board = perception.Board("charuco", 5, 5, 0.03, 0.02)
    for back in (pickle.loads(pickle.dumps(board)), copy.deepcopy(board)):
        np.testing.assert_array_equal(back.object_points, board.object_points)
        assert repr(back) == repr(board)


def test_a_campaign_spec_rebuilt_elsewhere_plans_the_same_runs():
    c = _campaign()
    back = pickle.loads(pickle.dumps(c))
    assert back.spec == c.spec and back.name == c.name and back.seeds == c.seeds
