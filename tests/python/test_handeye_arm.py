"""Hand-eye calibration on the simulated Panda's own views, and a servo run with its result.

A chessboard (``perception.Board`` as a MuJoCo target) lies on the table (eye-in-hand) or rides
on the flange (eye-to-hand). The arm is driven by its physics through 15 poses spread by
``board_poses`` (reached by inverse kinematics, then held still); at each the camera's image is
rendered, the board detected, 0.2 px of noise added to its corners, and the target pose located
by ``solvePnP``. The robot poses are the physics' forward kinematics ``bTe()``; the truth the
estimate is judged against is the scene's own ``wTe^-1 wTc`` (or ``wTb^-1 wTc``).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from visualservo.sim.mujoco import _gl

_gl.choose_backend()  # MUJOCO_GL must be set before MuJoCo is imported
pytest.importorskip("mujoco", reason='MuJoCo is not installed (pip install "visualservo[mujoco]")')
cv2 = pytest.importorskip("cv2", reason='OpenCV is not installed (pip install "visualservo[cv]")')

import visualservo as vs  # noqa: E402
from visualservo import perception as P  # noqa: E402
from visualservo import runtime  # noqa: E402
from visualservo.sim import mujoco as vsm  # noqa: E402


@pytest.fixture(autouse=True, scope="module")
def renders():
    """Every test renders: skip where no headless OpenGL starts (the message says what to
    install)."""
    error = _gl.renderer_error()
    if error:
        pytest.skip(error)


# 640 x 480: at 320 x 240 the rendered corners' biases (residuals of 0.08 px RMS without noise)
# alone leave eTc 0.5 mm off; at 640 x 480 they leave 0.09 mm.
CAMERA = vs.Camera(600.0, 600.0, 319.5, 239.5, width=640, height=480)
BOARD = P.Board("chessboard", 9, 6, 0.02)
CENTRE = BOARD.object_points.mean(axis=0)
# The camera on the flange, off its axis and turned: an eTc the calibration must find.
ETC = vs.pose([0.02, -0.015, 0.07], [0.06, -0.08, 0.35])
NOISE_PX = 0.2
# The servo runs stop within these of the true desired pose (as the arm's closed-loop tests).
TOLERANCE = dict(tolerance_translation=1.5e-3, tolerance_rotation=math.radians(0.4))


def _error(A, B):
    D = A @ vs.inverse(B)
    return float(np.linalg.norm(D[:3, 3])), float(np.linalg.norm(vs.thetau(D[:3, :3])))


def _board_on_table(wTc):
    """The board flat on the table (facing up), its centre where the optical axis meets it."""
    z_axis, origin = wTc[:3, 2], wTc[:3, 3]
    hit = origin + (0.002 - origin[2]) / z_axis[2] * z_axis
    wTo = vs.pose([0.0, 0.0, 0.0], [0.0, 0.0, 0.3]) @ vs.pose([0.0, 0.0, 0.0], [math.pi, 0, 0])
    wTo[:3, 3] = hit - wTo[:3, :3] @ CENTRE
    return wTo


def _ik(q, bTe_goal, iterations=60):
    """Joint positions (7,) whose forward kinematics is bTe_goal (damped least squares on the
    published kinematics, finite-difference Jacobian), within the joint range; None if unreached."""
    arm = vsm.PANDA
    q = np.array(q, float)
    for _ in range(iterations):
        E = vs.inverse(arm.forward_kinematics(q)) @ bTe_goal
        err = np.concatenate([E[:3, 3], vs.thetau(E[:3, :3])])
        if np.linalg.norm(err[:3]) < 1e-6 and np.linalg.norm(err[3:]) < 1e-6:
            return q
        J = np.empty((6, 7))
        T0 = arm.forward_kinematics(q)
        for k in range(7):
            dq = np.zeros(7)
            dq[k] = 1e-6
            D = vs.inverse(T0) @ arm.forward_kinematics(q + dq)
            J[:, k] = np.concatenate([D[:3, 3], vs.thetau(D[:3, :3])]) / 1e-6
        step = J.T @ np.linalg.solve(J @ J.T + 1e-4 * np.eye(6), err)
        q = np.clip(q + step, arm.q_min + 0.05, arm.q_max - 0.05)
    return None


def _move_to(scene, q_goal, duration=0.8, settle=0.2):
    """Drive the arm through its physics to q_goal (a constant joint velocity), then hold."""
    scene.step((q_goal - scene.q) / duration, duration)
    scene.stop()
    scene.wait_until(scene.now() + settle)


def _collect(scene, cTo_goals, bTe_of_view, rng):
    """Move, render, detect, add noise, locate: (bTe, cTo, pixels) of the views seen."""
    bTe, cTo, pixels = [], [], []
    q = scene.q
    for cTo_goal in cTo_goals:
        q_goal = _ik(q, bTe_of_view(cTo_goal))
        if q_goal is None:
            continue
        _move_to(scene, q_goal)
        assert scene.collision() is None
        found = BOARD.detect(scene.render())
        if found is None:
            continue
        ids, p = found
        p = p + rng.normal(0.0, NOISE_PX, p.shape)
        _, rvec, tvec = cv2.solvePnP(BOARD.object_points[ids], p, CAMERA.K, CAMERA.distortion)
        bTe.append(scene.bTe())
        cTo.append(vs.pose_from_rvec_tvec(rvec.ravel(), tvec.ravel()))
        pixels.append(p)
        q = scene.q
        if len(bTe) == 15:
            break
    return bTe, cTo, pixels


def _calibrate(scene, setup, bTe_of_view, distance):
    goals = P.board_poses(BOARD, CAMERA, 30, seed=3, distance=distance, max_tilt=0.5)
    bTe, cTo, pixels = _collect(scene, goals, bTe_of_view, np.random.default_rng(0))
    he = P.calibrate_hand_eye(
        bTe,
        cTo,
        setup=setup,
        method="park",
        object_points=BOARD.object_points,
        pixels=pixels,
        camera=CAMERA,
    )
    scene.reset()
    return he


@pytest.fixture(scope="module")
def eye_in_hand():
    # The library's arms stand at the world origin: wTc at home from the published kinematics.
    wTo = _board_on_table(vsm.PANDA.forward_kinematics(vsm.PANDA.q_home) @ ETC)
    scene = vsm.PandaScene(CAMERA, BOARD, eTc=ETC, wTo=wTo)
    true_eTc = vs.inverse(scene.wTe()) @ scene.wTc()
    bTo = vs.inverse(scene.wTb()) @ scene.wTo()
    he = _calibrate(
        scene,
        "eye_in_hand",
        lambda cTo: bTo @ vs.inverse(cTo) @ vs.inverse(true_eTc),
        (0.28, 0.4),
    )
    return scene, true_eTc, he


def test_eye_in_hand_calibration_on_the_arm_finds_the_true_eTc(eye_in_hand):
    scene, true_eTc, he = eye_in_hand
    assert np.allclose(true_eTc, ETC, atol=1e-9)  # the scene mounts the camera as asked
    assert len(he.per_view_rms_px) == 15
    t, r = _error(he.eTc, true_eTc)
    print(f"eTc: {1e3 * t:.3f} mm, {math.degrees(r):.4f} deg (linear park "
          f"{1e3 * _error(he.X_linear, true_eTc)[0]:.3f} mm)")  # fmt: skip
    assert t < 1e-3 and r < math.radians(0.1)
    # The uncertainty the residuals give covers the true error (3 sigma as campaign levels).
    levels = he.campaign_levels(3.0)
    print(f"3-sigma levels: {1e3 * levels['hand_eye_translation']:.3f} mm, "
          f"{levels['hand_eye_rotation']:.4f} deg")  # fmt: skip
    D = vs.inverse(he.eTc) @ true_eTc
    assert np.linalg.norm(D[:3, 3]) < levels["hand_eye_translation"]
    assert math.degrees(np.linalg.norm(vs.thetau(D[:3, :3]))) < levels["hand_eye_rotation"]
    # Every view is explained to the noise: 0.2 px per coordinate is 0.28 px RMS.
    assert np.all(he.per_view_rms_px < 0.5)


def _detect_corners(image):
    found = BOARD.detect(image)
    return None if found is None else found[1]


def _servo_run(scene, eTc, cdTo, max_time=8.0):
    scene.reset()
    servo = vs.Servo(
        "ibvs",
        camera=CAMERA,
        target=BOARD.object_points,
        eTc=eTc,
        gain=2.0,
        three_d="estimated",
        refine_pose=True,
    )
    servo.set_desired_pose(cdTo)
    return runtime.run(servo, scene, scene, _detect_corners, rate=25.0, max_time=max_time,
                       cdTo=cdTo, **TOLERANCE)  # fmt: skip


def _pixels(result):
    return [c.measurement for c in result.history if c.measurement is not None]


def test_a_servo_with_the_calibrated_eTc_drives_the_arm_as_with_the_true_one(eye_in_hand):
    """IBVS on the board's 54 corners in joint space (runtime.run on the scene): with the
    calibrated eTc the run converges as with the true one, on an image trajectory within a
    fraction of a pixel of the true one's; an eTc 3 deg off (a campaign's hand-eye level)
    moves the image trajectory by pixels."""
    scene, true_eTc, he = eye_in_hand
    R = vs.rotation([0.1, -0.06, 0.2])
    cdTo = vs.pose([0.01, -0.01, 0.3] - R @ CENTRE, [0.1, -0.06, 0.2])
    runs = {}
    for label, eTc in (("true", true_eTc), ("calibrated", he.eTc)):
        result = _servo_run(scene, eTc, cdTo)
        dTc = cdTo @ vs.inverse(scene.true_cTo())
        t_err = float(np.linalg.norm(dTc[:3, 3]))
        r_err = math.degrees(float(np.linalg.norm(vs.thetau(dTc[:3, :3]))))
        assert result.status == "converged", (label, result.status, result.message)
        assert t_err < TOLERANCE["tolerance_translation"], (label, t_err)
        assert r_err < math.degrees(TOLERANCE["tolerance_rotation"]), (label, r_err)
        assert scene.collision() is None
        runs[label] = result
    assert abs(runs["true"].iterations - runs["calibrated"].iterations) <= 2
    true_px, cal_px = _pixels(runs["true"]), _pixels(runs["calibrated"])
    n = min(len(true_px), len(cal_px))
    gap = max(float(np.max(np.abs(a - b))) for a, b in zip(true_px[:n], cal_px[:n]))
    # Against an eTc rotated by 3 deg: the first 20 cycles (0.8 s) of its run.
    off = true_eTc @ vs.pose([0.0, 0.0, 0.0], math.radians(3.0) * np.array([0.6, 0.0, 0.8]))
    off_px = _pixels(_servo_run(scene, off, cdTo, max_time=0.8))
    m = min(len(true_px), len(off_px))
    off_gap = max(float(np.max(np.abs(a - b))) for a, b in zip(true_px[:m], off_px[:m]))
    its = (runs["true"].iterations, runs["calibrated"].iterations)
    print(f"iterations {its}; image gap {gap:.3f} px (calibrated), {off_gap:.2f} px (3 deg off)")
    assert gap < 0.5
    assert off_gap > 4.0 * gap


def test_eye_to_hand_calibration_on_the_arm_finds_the_true_bTc():
    """The board on the flange (facing away from it, its centre on the flange's axis) and the
    camera fixed 0.35 m in front of it at home, looking up at it."""
    eTo = np.diag([1.0, -1.0, -1.0, 1.0])
    eTo[:3, 3] = [0.0, 0.0, 0.06] - eTo[:3, :3] @ CENTRE
    wTe0 = vsm.PANDA.forward_kinematics(vsm.PANDA.q_home)
    wTc = wTe0 @ eTo @ _translation(CENTRE) @ _translation([0.0, 0.0, -0.35])
    scene = vsm.PandaScene(CAMERA, BOARD, configuration="eye_to_hand", eTo=eTo, wTc=wTc)
    true_bTc = vs.inverse(scene.wTb()) @ scene.wTc()
    he = _calibrate(scene, "eye_to_hand", lambda cTo: true_bTc @ cTo @ vs.inverse(eTo), (0.3, 0.42))
    assert len(he.per_view_rms_px) == 15
    t, r = _error(he.bTc, true_bTc)
    print(f"bTc: {1e3 * t:.3f} mm, {math.degrees(r):.4f} deg")
    assert t < 1e-3 and r < math.radians(0.1)
    assert _error(he.Y, eTo)[0] < 1e-3  # the board on the flange, too
    assert np.all(he.per_view_rms_px < 0.5)


def _translation(t):
    T = np.eye(4)
    T[:3, 3] = t
    return T
