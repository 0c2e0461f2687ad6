"""Closed loops on the MuJoCo arms: rendered camera, detector, Servo in joint space, physics.

Each run drives a simulated Panda (or UR5e) through ``runtime.run`` at 25 Hz with images of
320 x 240 and judges the end on the physics' own ground truth (``true_cTo``): within 2 mm and
0.5 deg of the desired pose. The images are never compared bit for bit.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from visualservo.sim.mujoco import _gl

_gl.choose_backend()  # MUJOCO_GL must be set before MuJoCo is imported
pytest.importorskip("mujoco", reason='MuJoCo is not installed (pip install "visualservo[mujoco]")')

import visualservo as vs  # noqa: E402
from visualservo import runtime  # noqa: E402
from visualservo.imaging import DotTarget, DotTracker, MarkerDetector, MarkerTarget  # noqa: E402
from visualservo.sim import mujoco as vsm  # noqa: E402


@pytest.fixture(autouse=True, scope="module")
def renders():
    """Every run renders: skip where no headless OpenGL starts (the message says what to
    install)."""
    error = _gl.renderer_error()
    if error:
        pytest.skip(error)


CAMERA = vs.Camera(300.0, 290.0, 163.0, 118.0, width=320, height=240)
# An irregular quadrilateral: its dots are told apart by POSIT without a hint.
DOTS = DotTarget(
    [[-0.05, -0.04, 0.0], [0.045, -0.035, 0.0], [0.04, 0.05, 0.0], [-0.035, 0.03, 0.0]],
    radius=0.008,
)
MARKER = MarkerTarget("DICT_4X4_50", 5, 0.08)
# The run stops within 1.5 mm / 0.4 deg; rendered 8-mm dots leave a floor of about 0.5-1 mm
# (centroid biases of a few hundredths of a pixel at 0.3 m), markers about 0.2 mm.
TOLERANCE = dict(tolerance_translation=1.5e-3, tolerance_rotation=math.radians(0.4))


def _pose_error(scene, cdTo):
    cTo = scene.true_cTo()
    dTc = cdTo @ vs.inverse(cTo)
    return np.linalg.norm(dTc[:3, 3]), math.degrees(np.linalg.norm(vs.thetau(dTc[:3, :3])))


def _servo(scene, points, scheme="ibvs", **kwargs):
    eTc = vs.inverse(scene.wTe()) @ scene.wTc()
    return vs.Servo(
        scheme,
        camera=scene.camera,
        target=points,
        eTc=eTc,
        gain=1.0,
        three_d="estimated",
        refine_pose=True,
        **kwargs,
    )


def _assert_converged(result, scene, cdTo):
    t_err, r_err = _pose_error(scene, cdTo)
    assert result.status == "converged", (result.status, result.message, t_err, r_err)
    assert t_err < 2e-3 and r_err < 0.5, (t_err, r_err)
    assert scene.collision() is None


CDTO = vs.pose([0.015, -0.01, 0.3], [0.08, -0.06, 0.25])


def test_dots_eye_in_hand_panda_converges_on_the_true_pose():
    scene = vsm.PandaScene(CAMERA, DOTS)
    servo = _servo(scene, DOTS.points)
    servo.set_desired_pose(CDTO)
    tracker = DotTracker(CAMERA, DOTS.points)
    result = runtime.run(servo, scene, scene, tracker, rate=25.0, max_time=12.0, cdTo=CDTO,
                         **TOLERANCE)  # fmt: skip
    _assert_converged(result, scene, CDTO)
    assert result.iterations < 250


def test_dots_through_a_distorted_lens_converge_on_the_true_pose():
    """Frames remapped by the lens model (k1 = -0.3: about 1 px at the dots, 19 px at the
    image's corners): the tracker and the servo undistort the pixels with the same camera."""
    camera = vs.Camera(
        300.0, 290.0, 163.0, 118.0, width=320, height=240, distortion=[-0.3, 0.1, 0.0, 0.0, 0.0]
    )
    scene = vsm.PandaScene(camera, DOTS)
    servo = _servo(scene, DOTS.points)
    servo.set_desired_pose(CDTO)
    result = runtime.run(servo, scene, scene, DotTracker(camera, DOTS.points), rate=25.0,
                         max_time=12.0, cdTo=CDTO, **TOLERANCE)  # fmt: skip
    _assert_converged(result, scene, CDTO)


def test_marker_eye_in_hand_ur5e_converges_on_the_true_pose():
    scene = vsm.UR5eScene(CAMERA, MARKER)
    servo = _servo(scene, MARKER.model_points)
    servo.set_desired_pose(CDTO)
    detector = MarkerDetector("DICT_4X4_50", 5, 0.08, camera=CAMERA)
    result = runtime.run(servo, scene, scene, detector, rate=25.0, max_time=12.0, cdTo=CDTO,
                         **TOLERANCE)  # fmt: skip
    _assert_converged(result, scene, CDTO)


def test_eye_to_hand_panda_carries_the_dots_to_the_goal():
    scene = vsm.PandaScene(CAMERA, DOTS, configuration="eye_to_hand")
    bTc = vs.inverse(scene.wTb()) @ scene.wTc()
    servo = vs.Servo(
        "ibvs",
        camera=CAMERA,
        target=DOTS.points,
        configuration="eye_to_hand",
        bTc=bTc,
        gain=1.0,
        three_d="estimated",
        refine_pose=True,
    )
    cdTo = vs.pose([-0.01, 0.015, 0.3], [0.1, 0.05, -0.2])
    servo.set_desired_pose(cdTo)
    result = runtime.run(
        servo,
        scene,
        scene,
        DotTracker(CAMERA, DOTS.points),
        rate=25.0,
        max_time=12.0,
        configuration="eye_to_hand",
        cdTo=cdTo,
        **TOLERANCE,
    )
    _assert_converged(result, scene, cdTo)


def test_a_joint_driven_to_its_limit_stops_the_run_there():
    """The wrist starts 0.25 rad below its upper limit; the goal turns the camera by 0.8 rad
    about its axis, which the wrist joint (joint 7) takes most of: the run ends 'joint_limit'
    with the arm stopped and the joint at its datasheet limit."""
    q0 = vsm.PANDA.q_home.copy()
    q0[6] = vsm.PANDA.q_max[6] - 0.25
    scene = vsm.PandaScene(CAMERA, MARKER, q0=q0)
    servo = _servo(scene, MARKER.model_points, scheme="pbvs")
    cdTo = vs.pose([0.0, 0.0, 0.4], [0.0, 0.0, -0.8])
    servo.set_desired_pose(cdTo)
    detector = MarkerDetector("DICT_4X4_50", 5, 0.08, camera=CAMERA)
    result = runtime.run(servo, scene, scene, detector, rate=25.0, max_time=10.0, cdTo=cdTo,
                         **TOLERANCE)  # fmt: skip
    assert result.status == "joint_limit", (result.status, result.message)
    assert scene.q[6] >= vsm.PANDA.q_max[6] - 1e-9
    assert np.all(scene.q[:6] < vsm.PANDA.q_max[:6]) and np.all(scene.q > vsm.PANDA.q_min)
    np.testing.assert_array_equal(scene.commanded, 0.0)  # the runtime stopped the arm
    assert _pose_error(scene, cdTo)[1] > 5.0


def test_latency_with_compensation_converges():
    """Frames 3 periods old (120 ms) fed to the servo, predicted forward with L (depths taken
    as 0.35 m) and the twists commanded since: the run still converges on the true pose."""
    scene = vsm.PandaScene(CAMERA, DOTS)
    servo = _servo(scene, DOTS.points)
    servo.set_desired_pose(CDTO)
    result = runtime.run(
        servo,
        scene,
        scene,
        DotTracker(CAMERA, DOTS.points),
        rate=25.0,
        max_time=15.0,
        cdTo=CDTO,
        latency=3,
        compensate_latency=True,
        camera=CAMERA,
        latency_depth=0.35,  # between the start (0.45 m) and the goal (0.3 m)
        **TOLERANCE,
    )
    _assert_converged(result, scene, CDTO)
