"""The MuJoCo arm scenes: kinematics, camera model and bad input against independent models.

The forward kinematics is checked against the published DH tables, recomputed here in numpy;
the Jacobians against finite differences of the poses MuJoCo computes; the camera against
``Camera.project`` of the rendered geometry (rendered images are compared with tolerances,
never bit for bit: a GPU's EGL and llvmpipe rasterise differently).
"""

from __future__ import annotations

import math
import os
import sys

import numpy as np
import pytest
from visualservo.sim.mujoco import _gl

_gl.choose_backend()  # MUJOCO_GL must be set before MuJoCo is imported
mujoco = pytest.importorskip(
    "mujoco", reason='MuJoCo is not installed (pip install "visualservo[mujoco]")'
)

import visualservo as vs  # noqa: E402
from visualservo.imaging import DotTarget, MarkerDetector, MarkerTarget, detect_blobs  # noqa: E402
from visualservo.imaging.render import dot_outline_centroids  # noqa: E402
from visualservo.sim import mujoco as vsm  # noqa: E402


@pytest.fixture(scope="module")
def renders():
    """Skip a test that renders where no headless OpenGL starts (the message says what to
    install); kinematics and bad-input tests still run."""
    error = _gl.renderer_error()
    if error:
        pytest.skip(error)


CAMERA = vs.Camera(310.0, 290.0, 171.0, 108.5, width=320, height=240)  # fx != fy, off centre
SQUARE = DotTarget(
    [[-0.04, -0.04, 0.0], [0.04, -0.04, 0.0], [0.04, 0.04, 0.0], [-0.04, 0.04, 0.0]],
    radius=0.006,
)


def _rx(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]])


def _rz(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def _t(x, y, z):
    T = np.eye(4)
    T[:3, 3] = (x, y, z)
    return T


def panda_fk(q):
    """Franka's published modified-DH model: T_i = Rx(alpha) Tx(a) Rz(q) Tz(d), flange 0.107."""
    table = [  # a, d, alpha
        (0.0, 0.333, 0.0),
        (0.0, 0.0, -math.pi / 2),
        (0.0, 0.316, math.pi / 2),
        (0.0825, 0.0, math.pi / 2),
        (-0.0825, 0.384, -math.pi / 2),
        (0.0, 0.0, math.pi / 2),
        (0.088, 0.0, math.pi / 2),
    ]
    T = np.eye(4)
    for (a, d, alpha), qi in zip(table, q):
        T = T @ _rx(alpha) @ _t(a, 0, 0) @ _rz(qi) @ _t(0, 0, d)
    return T @ _t(0, 0, 0.107)


def ur5e_fk(q):
    """Universal Robots' published standard-DH model: T_i = Rz(q) Tz(d) Tx(a) Rx(alpha)."""
    a = [0.0, -0.425, -0.3922, 0.0, 0.0, 0.0]
    d = [0.1625, 0.0, 0.0, 0.1333, 0.0997, 0.0996]
    alpha = [math.pi / 2, 0.0, 0.0, math.pi / 2, -math.pi / 2, 0.0]
    T = np.eye(4)
    for i, qi in enumerate(q):
        T = T @ _rz(qi) @ _t(0, 0, d[i]) @ _t(a[i], 0, 0) @ _rx(alpha[i])
    return T


@pytest.fixture(scope="module")
def panda():
    return vsm.PandaScene(CAMERA, SQUARE)


@pytest.fixture(scope="module")
def ur5e():
    return vsm.UR5eScene(CAMERA, SQUARE)


def _random_q(scene, rng):
    lo, hi = scene.limits.q_min, scene.limits.q_max
    lo, hi = np.maximum(lo, -3.0), np.minimum(hi, 3.0)
    return rng.uniform(lo + 0.05, hi - 0.05)


@pytest.mark.parametrize("arm, fk", [("panda", panda_fk), ("ur5e", ur5e_fk)])
def test_forward_kinematics_is_the_published_dh_model(arm, fk, request):
    scene = request.getfixturevalue(arm)
    rng = np.random.default_rng(7)
    try:
        for _ in range(6):
            q = _random_q(scene, rng)
            scene.reset(q)
            np.testing.assert_allclose(scene.q, q, atol=1e-15)
            np.testing.assert_allclose(scene.bTe(), fk(q), atol=1e-12)
            np.testing.assert_allclose(scene.state().bTe, fk(q), atol=1e-12)
    finally:
        scene.reset()


def _wTs(scene, q, which):
    scene.reset(q)
    return scene.wTc() if which == "camera" else scene.wTe()


@pytest.mark.parametrize("arm", ["panda", "ur5e"])
@pytest.mark.parametrize("which", ["camera", "end_effector"])
def test_site_jacobians_are_finite_differences_of_the_pose(arm, which, request):
    """J qdot = (v, omega) of the site in its own frame: central differences of wTs(q)."""
    scene = request.getfixturevalue(arm)
    rng = np.random.default_rng(11)
    h = 1e-6
    try:
        for _ in range(3):
            q = _random_q(scene, rng)
            scene.reset(q)
            J = scene.camera_jacobian() if which == "camera" else scene.eJe()
            T0 = _wTs(scene, q, which)
            R0 = T0[:3, :3]
            numeric = np.zeros_like(J)
            for i in range(scene.n):
                dq = np.zeros(scene.n)
                dq[i] = h
                Tp, Tm = _wTs(scene, q + dq, which), _wTs(scene, q - dq, which)
                numeric[:3, i] = R0.T @ (Tp[:3, 3] - Tm[:3, 3]) / (2 * h)
                W = R0.T @ (Tp[:3, :3] - Tm[:3, :3]) / (2 * h)  # [omega]x in the site frame
                numeric[3:, i] = [W[2, 1], W[0, 2], W[1, 0]]
            np.testing.assert_allclose(J, numeric, atol=1e-7)
    finally:
        scene.reset()


def test_mujoco_camera_pose_is_the_opencv_camera_turned_about_x(panda):
    """MuJoCo's camera looks along its -z with y up: its frame is wTc diag(1, -1, -1)."""
    m, d = panda.model, panda.data
    cam = m.camera("vs_camera").id
    wTc = panda.wTc()
    np.testing.assert_allclose(d.cam_xpos[cam], wTc[:3, 3], atol=1e-12)
    np.testing.assert_allclose(
        d.cam_xmat[cam].reshape(3, 3), wTc[:3, :3] @ np.diag([1.0, -1.0, -1.0]), atol=1e-12
    )
    # The optical axis (OpenCV +z) points down at the target below the hand.
    assert wTc[2, 2] < -0.99
    np.testing.assert_allclose(panda.true_cTo()[:2, 3], 0.0, atol=1e-12)


def test_mujoco_renders_with_the_library_intrinsics(panda):
    """The frustum MuJoCo renders with (no OpenGL needed) is the camera's K."""
    from visualservo.sim.mujoco import _camera

    K = _camera.frustum_intrinsics(mujoco, panda.model, panda.data, panda._camera_id)
    np.testing.assert_allclose(K, [CAMERA.fx, CAMERA.fy, CAMERA.cx, CAMERA.cy], atol=1e-3)


def _dots_at(points_c, radius=0.006):
    """A flat target of discs facing the camera at cTo = I, dots at ``points_c`` (n, 3)."""
    return DotTarget(points_c, radius=radius)


def _blob_centroids(image, expected):
    blobs, _ = detect_blobs(image, polarity="dark")
    order = [int(np.argmin(np.linalg.norm(blobs - p, axis=1))) for p in expected]
    return blobs[order]


def _dot_scene(camera, points_o, radius=0.01):
    """A Panda looking down at discs at points_o on a plane tilted by 0.2 rad: cTo known.

    Multisampled: the blob centroids of binary-rasterised 7-px discs scatter by 0.1-0.15 px,
    of antialiased ones by about 0.05 px."""
    target = _dots_at(points_o, radius)
    base = vsm.PandaScene(camera, SQUARE)
    wTo = base.wTc() @ vs.pose([0.01, -0.015, 0.42], [0.2, -0.1, 0.05])
    return vsm.PandaScene(camera, target, wTo=wTo, multisample=True), target


POINTS_O = np.array(
    [[-0.09, -0.06, 0.0], [0.08, -0.07, 0.0], [0.1, 0.07, 0.0], [-0.07, 0.06, 0.0], [0.0, 0.0, 0.0]]
)


def test_intrinsics_and_axes_to_a_tenth_of_a_pixel(renders):
    """Blob centroids of rendered discs against camera.project of their centres (fx != fy,
    principal point off centre), and against the exact centroids of their outlines."""
    scene, target = _dot_scene(CAMERA, POINTS_O)
    image = scene.render()
    assert image.shape == (240, 320, 3) and image.dtype == np.uint8
    cTo = scene.true_cTo()
    projected = CAMERA.project(vs.transform_points(cTo, target.points))
    outline = dot_outline_centroids(CAMERA, cTo, target)
    found = _blob_centroids(image, projected)
    assert np.abs(found - outline).max() < 0.1, found - outline
    assert np.abs(found - projected).max() < 0.1, found - projected
    # A principal point mirrored by mistake would move the points by tens of pixels.
    assert np.ptp(projected[:, 0]) > 100 and np.ptp(projected[:, 1]) > 70


def test_distortion_is_applied_to_the_rendered_frames(renders):
    """With lens distortion the discs land where the distorted model projects them."""
    camera = vs.Camera(
        310.0,
        290.0,
        171.0,
        108.5,
        width=320,
        height=240,
        distortion=[-0.4, 0.15, 0.001, -0.002, 0.0],
    )
    scene, target = _dot_scene(camera, POINTS_O)
    image = scene.render()
    cTo = scene.true_cTo()
    distorted = camera.project(vs.transform_points(cTo, target.points))
    pinhole = camera.pinhole().project(vs.transform_points(cTo, target.points))
    found = _blob_centroids(image, distorted)
    assert np.abs(found - distorted).max() < 0.15, found - distorted
    assert np.abs(distorted - pinhole).max() > 2.0  # the distortion is there to be seen
    np.testing.assert_allclose(camera.undistort(found), pinhole, atol=0.15)


def test_marker_texture_is_detected_at_its_projected_corners(renders):
    marker = MarkerTarget("DICT_4X4_50", 7, 0.08)
    scene = vsm.PandaScene(CAMERA, marker)
    detection = MarkerDetector("DICT_4X4_50", 7, 0.08, camera=CAMERA).detect(scene.render())
    assert detection.valid
    corners = CAMERA.project(vs.transform_points(scene.true_cTo(), marker.model_points))
    assert np.abs(detection.pixels - corners).max() < 0.15


def test_eye_to_hand_the_target_rides_on_the_hand():
    scene = vsm.PandaScene(CAMERA, SQUARE, configuration="eye_to_hand")
    eTo = vs.inverse(scene.wTe()) @ scene.wTo()
    wTc = scene.wTc()
    np.testing.assert_allclose(scene.camera_jacobian(), 0.0, atol=1e-15)
    scene.step(np.full(7, 0.1), 0.2)
    np.testing.assert_allclose(vs.inverse(scene.wTe()) @ scene.wTo(), eTo, atol=1e-12)
    np.testing.assert_allclose(scene.wTc(), wTc, atol=1e-15)
    np.testing.assert_allclose(scene.true_cTo(), vs.inverse(wTc) @ scene.wTe() @ eTo, atol=1e-12)


def test_position_interface_follows_a_velocity_command():
    """Constant joint velocities for 0.4 s: q follows q0 + qdot t (feed-forward, no lag)."""
    scene = vsm.PandaScene(CAMERA, SQUARE)
    qdot = np.array([0.2, -0.15, 0.1, 0.2, -0.25, 0.2, 0.3])
    q0 = scene.q
    for _ in range(10):
        scene.step(qdot, 0.04)
    assert abs(scene.now() - 0.4) < 1e-9
    np.testing.assert_allclose(scene.q, q0 + 0.4 * qdot, atol=3e-3)
    np.testing.assert_allclose(scene.qdot, qdot, atol=2e-2)
    scene.stop()
    scene.wait_until(0.8)
    np.testing.assert_allclose(scene.qdot, 0.0, atol=2e-2)
    state = scene.state()
    np.testing.assert_allclose(state.eJe @ state.qdot, scene.eJe() @ scene.qdot)


def test_hand_driven_into_the_table_is_reported():
    scene = vsm.PandaScene(CAMERA, SQUARE)
    assert scene.collision() is None
    report = None
    for _ in range(100):  # lower the hand by opening the shoulder
        scene.step(np.array([0.0, 1.2, 0.0, 0.6, 0.0, 0.0, 0.0]), 0.02)
        report = scene.collision()
        if report:
            break
    assert report is not None and "table" in report, report
    assert min(scene.wTc()[2, 3], scene.wTe()[2, 3]) < 0.07


def test_user_mjcf_gives_the_same_scene():
    xml = vsm.arm_xml(vsm.PANDA)
    own = vsm.PandaScene(CAMERA, SQUARE)
    user = vsm.ArmScene.from_mjcf(
        xml,
        CAMERA,
        SQUARE,
        joint_names=[f"joint{i}" for i in range(1, 8)],
        camera_site="flange",
        eTc=vs.pose([0.0, 0.0, 0.06], [0.0, 0.0, 0.0]),
        q0=vsm.PANDA.q_home,
        qdot_max=vsm.PANDA.qdot_max,
    )
    np.testing.assert_allclose(user.true_cTo(), own.true_cTo(), atol=1e-12)
    np.testing.assert_allclose(user.eJe(), own.eJe(), atol=1e-12)
    np.testing.assert_array_equal(user.limits.q_max, vsm.PANDA.q_max)
    assert np.all(np.isinf(user.limits.qddot_max))
    assert "ArmScene(camera=320x240" in repr(user)


# -- bad input ------------------------------------------------------------------------------
def test_unknown_joint_names_or_camera_site_in_a_user_mjcf():
    xml = vsm.arm_xml(vsm.PANDA)
    joints = [f"joint{i}" for i in range(1, 8)]
    with pytest.raises(ValueError, match="joint_names"):
        vsm.ArmScene.from_mjcf(
            xml, CAMERA, SQUARE, joint_names=joints[:6] + ["elbow"], camera_site="flange"
        )
    with pytest.raises(ValueError, match="camera_site"):
        vsm.ArmScene.from_mjcf(xml, CAMERA, SQUARE, joint_names=joints, camera_site="wrist_cam")
    with pytest.raises(ValueError, match="mjcf"):
        vsm.ArmScene.from_mjcf("/no/such/arm.xml", CAMERA, SQUARE, joint_names=joints,
                               camera_site="flange")  # fmt: skip


def test_camera_larger_than_the_offscreen_buffer():
    xml = vsm.arm_xml(vsm.PANDA).replace(
        "<visual>", '<visual><global offwidth="160" offheight="120"/>'
    )
    with pytest.raises(ValueError, match="camera.*offscreen"):
        vsm.ArmScene.from_mjcf(
            xml,
            CAMERA,
            SQUARE,
            joint_names=[f"joint{i}" for i in range(1, 8)],
            camera_site="flange",
            q0=vsm.PANDA.q_home,
            eTc=vs.pose([0.0, 0.0, 0.06], [0.0, 0.0, 0.0]),
        )


def test_camera_inside_the_hand():
    with pytest.raises(ValueError, match="eTc.*inside the hand"):
        vsm.PandaScene(CAMERA, SQUARE, eTc=vs.pose([0.0, 0.02, 0.03], [0.0, 0.0, 0.0]))


def test_target_outside_the_view_at_the_start():
    base = vsm.PandaScene(CAMERA, SQUARE)
    with pytest.raises(ValueError, match="target.*outside the camera's view"):
        vsm.PandaScene(CAMERA, SQUARE, wTo=vs.pose([0.3, 0.0, 0.0], [0, 0, 0]) @ base.wTo())


def test_other_bad_input():
    skewed = vs.Camera(300.0, 300.0, 160.0, 120.0, 2.0, width=320, height=240)
    with pytest.raises(ValueError, match="camera.*skew"):
        vsm.PandaScene(skewed, SQUARE)
    with pytest.raises(TypeError, match="camera"):
        vsm.PandaScene("camera", SQUARE)
    with pytest.raises(TypeError, match="target"):
        vsm.PandaScene(CAMERA, np.zeros((4, 3)))
    with pytest.raises(ValueError, match="configuration"):
        vsm.PandaScene(CAMERA, SQUARE, configuration="eye_on_hand")
    with pytest.raises(ValueError, match="interface"):
        vsm.PandaScene(CAMERA, SQUARE, interface="torque")
    with pytest.raises(ValueError, match="q0"):
        vsm.PandaScene(CAMERA, SQUARE, q0=np.zeros(7))  # joint 4 range is below zero
    scene = vsm.PandaScene(CAMERA, SQUARE)
    with pytest.raises(ValueError, match="qdot"):
        scene.command_joint_velocities(np.full(7, np.nan))
    with pytest.raises(ValueError, match="qdot"):
        scene.command_joint_velocities(np.zeros(6))


def test_renderer_that_cannot_start_says_what_to_install(monkeypatch):
    from visualservo.sim.mujoco import _gl

    def broken(*args, **kwargs):
        raise mujoco.FatalError("gladLoadGL error")

    monkeypatch.setattr(mujoco, "Renderer", broken)
    scene = vsm.PandaScene(CAMERA, SQUARE)
    with pytest.raises(RuntimeError, match="apt-get install libosmesa6"):
        scene.render()
    assert _gl.choose_backend()  # MUJOCO_GL is set by now


def test_reprs():
    scene = vsm.PandaScene(CAMERA, SQUARE)
    assert repr(scene).startswith("PandaScene(camera=320x240, target=DotTarget")
    assert repr(vsm.PANDA) == "ArmDescription(name='panda', joints=7, modified DH)"
    assert repr(vsm.UR5E) == "ArmDescription(name='ur5e', joints=6, standard DH)"


def test_the_default_interface_tracks_the_commanded_motion_better():
    """A sinusoidal joint-velocity command held per 40-ms period for 1 s: the position servos
    with velocity feed-forward (the default) stay nearer the command's integral than MuJoCo's
    velocity actuators, which drift with no position feedback."""
    rng = np.random.default_rng(0)
    amplitude, frequency = rng.uniform(0.15, 0.3, 7), rng.uniform(0.3, 1.0, 7)
    errors = {}
    for interface in ("position", "velocity"):
        scene = vsm.PandaScene(CAMERA, SQUARE, interface=interface)
        ideal = scene.q
        worst = 0.0
        for k in range(25):
            qdot = amplitude * np.sin(2 * np.pi * frequency * 0.04 * k)
            scene.step(qdot, 0.04)
            ideal = ideal + 0.04 * qdot
            worst = max(worst, np.abs(scene.q - ideal).max())
        errors[interface] = worst
    assert vsm.PandaScene(CAMERA, SQUARE).interface == "position"
    assert errors["position"] < 0.5 * errors["velocity"], errors
    assert errors["position"] < 3e-3, errors


def test_command_twist_moves_the_end_effector_by_that_twist():
    scene = vsm.PandaScene(CAMERA, SQUARE)
    twist_e = np.array([0.02, -0.01, 0.03, 0.05, -0.04, 0.1])
    scene.command_twist(twist_e)
    np.testing.assert_allclose(scene.eJe() @ scene.commanded, twist_e, atol=1e-12)
    wTe0 = scene.wTe()
    scene.wait_until(0.3)
    scene.wait_until(0.3)  # nothing left to do: the time is reached
    assert abs(scene.now() - 0.3) < 1e-9
    wTe1 = scene.wTe()
    # A short move: the displacement in e is about 0.3 s of the twist (lag and curvature 10 %).
    moved = wTe0[:3, :3].T @ (wTe1[:3, 3] - wTe0[:3, 3])
    np.testing.assert_allclose(moved, 0.3 * twist_e[:3], atol=0.1 * 0.3 * 0.04)


def test_overview_render_shows_the_arm(renders):
    scene = vsm.PandaScene(CAMERA, SQUARE)
    view = scene.render_view(160, 120)
    assert view.shape == (120, 160, 3) and view.dtype == np.uint8
    assert view.std() > 10.0  # arm and table, not a blank image
    with pytest.raises(ValueError, match="width, height"):
        scene.render_view(4000, 3000)
    scene.close()
    assert scene.render().shape == (240, 320, 3)  # renders again after close


def test_a_scene_is_a_sensor_a_robot_and_a_clock(panda, renders):
    from visualservo import runtime

    assert isinstance(panda, runtime.Sensor)
    assert isinstance(panda, runtime.Robot)
    assert isinstance(panda, runtime.Clock)
    image, stamp = panda.grab()
    assert image.shape == (240, 320, 3) and stamp == panda.now()
    limits = panda.limits
    np.testing.assert_array_equal(limits.qdot_max, vsm.PANDA.qdot_max)
    np.testing.assert_array_equal(limits.qddot_max, vsm.PANDA.qddot_max)
    state = panda.state()
    assert state.eJe.shape == (6, 7) and state.bTe.shape == (4, 4) and state.t == panda.now()
    assert panda.true_in_view()


def test_user_mjcf_from_a_file(tmp_path):
    path = tmp_path / "ur5e.xml"
    path.write_text(vsm.arm_xml(vsm.UR5E))
    joints = [f"joint{i}" for i in range(1, 7)]
    scene = vsm.ArmScene.from_mjcf(
        path,
        CAMERA,
        SQUARE,
        joint_names=joints,
        camera_site="flange",
        eTc=vs.pose([0.0, 0.0, 0.06], [0.0, 0.0, 0.0]),
        q0=vsm.UR5E.q_home,
        table_z=0.5,
    )
    np.testing.assert_allclose(scene.bTe(), ur5e_fk(vsm.UR5E.q_home), atol=1e-12)
    assert "below the table top" in scene.collision()  # the flange is at z = 0.465
    scene.step(np.full(6, 0.1), 0.2)
    np.testing.assert_allclose(scene.q, vsm.UR5E.q_home + 0.02, atol=2e-3)


def test_an_arm_folded_onto_its_base_is_reported():
    """Elbow folded back (joint 4 at -3 rad): by the published kinematics the flange comes down
    beside the base column, 7 cm from its axis and below the shoulder (0.333 m); the base's
    capsule has a radius of 7 cm and the hand a half-width of 9 cm."""
    scene = vsm.PandaScene(CAMERA, SQUARE)
    assert scene.collision() is None
    q = np.array([0.0, 0.3, 0.0, -3.0, 0.0, 0.5, 0.0])
    flange = panda_fk(q)[:3, 3]
    assert np.hypot(flange[0], flange[1]) < 0.08 and flange[2] < 0.333
    scene.reset(q)
    report = scene.collision()
    assert report is not None and "folded on itself" in report and "base" in report, report


def test_user_mjcf_keeps_its_other_actuators_and_drops_the_arms():
    """A gripper actuator with an activation ahead of the scene's: commands still reach the
    arm's joints, the user's own actuator on joint 1 is replaced."""
    xml = vsm.arm_xml(vsm.PANDA).replace(
        '<body name="hand"',
        '<body name="finger" pos="0 0 0.107"><joint name="finger_joint" type="slide" '
        'axis="0 1 0" range="0 0.04"/><geom type="box" size="0.01 0.01 0.01" pos="0 0.05 0.06" '
        'contype="0" conaffinity="0"/></body><body name="hand"',
    )
    xml = xml.replace(
        "</worldbody></mujoco>",
        '</worldbody><actuator><intvelocity name="grip" joint="finger_joint" kp="100" '
        'actrange="0 0.04"/><position name="old" joint="joint1" kp="10"/></actuator></mujoco>',
    )
    scene = vsm.ArmScene.from_mjcf(
        xml,
        CAMERA,
        SQUARE,
        joint_names=[f"joint{i}" for i in range(1, 8)],
        camera_site="flange",
        eTc=vs.pose([0.0, 0.0, 0.06], [0.0, 0.0, 0.0]),
        q0=vsm.PANDA.q_home,
    )
    names = [scene.model.actuator(a).name for a in range(scene.model.nu)]
    assert "grip" in names and "old" not in names and names[0] == "grip"
    qdot = np.array([0.2, -0.1, 0.1, 0.2, -0.2, 0.2, 0.3])
    for _ in range(5):
        scene.step(qdot, 0.04)
    np.testing.assert_allclose(scene.q, vsm.PANDA.q_home + 0.2 * qdot, atol=3e-3)
    finger = scene.model.joint("finger_joint").qposadr[0]
    assert abs(scene.data.qpos[finger]) < 1e-3  # the gripper's command stayed zero


def test_headless_backend_falls_back_to_osmesa(monkeypatch):
    """MUJOCO_GL unset and MuJoCo not yet imported: egl when an EGL device starts, else
    osmesa when its library is there; a MUJOCO_GL the user set is kept."""
    monkeypatch.delitem(sys.modules, "mujoco")
    monkeypatch.delenv("MUJOCO_GL", raising=False)
    monkeypatch.delenv("PYOPENGL_PLATFORM", raising=False)
    monkeypatch.setattr(_gl, "_egl_starts", lambda: False)
    monkeypatch.setattr(_gl, "_osmesa_installed", lambda: True)
    assert _gl.choose_backend() == "osmesa"
    assert os.environ["MUJOCO_GL"] == "osmesa" and os.environ["PYOPENGL_PLATFORM"] == "osmesa"
    monkeypatch.delenv("MUJOCO_GL")
    monkeypatch.setattr(_gl, "_egl_starts", lambda: True)
    assert _gl.choose_backend() == "egl"
    monkeypatch.setenv("MUJOCO_GL", "glfw")
    assert _gl.choose_backend() == "glfw"


def test_segments_are_drawn_where_they_project(renders):
    """Dark capsules along three segments: the pixels on their projections are dark, those
    8 px to the side are the light table."""
    segments = np.array(
        [
            [-0.08, -0.05, 0.0, 0.04, -0.05, 0.0],
            [0.06, -0.07, 0.0, 0.06, 0.07, 0.0],
            [-0.07, 0.065, 0.0, -0.01, 0.01, 0.0],
        ]
    )
    target = vsm.SegmentTarget(segments, width=0.004)
    scene = vsm.PandaScene(CAMERA, target)
    grey = scene.render().mean(axis=2)
    cTo = scene.true_cTo()
    for segment in segments:
        t = np.linspace(0.15, 0.85, 15)[:, None]
        points = segment[:3] + t * (segment[3:] - segment[:3])
        on = CAMERA.project(vs.transform_points(cTo, points))
        direction = on[-1] - on[0]
        side = np.array([-direction[1], direction[0]]) / np.linalg.norm(direction)
        off = on + 8.0 * side
        assert grey[np.rint(on[:, 1]).astype(int), np.rint(on[:, 0]).astype(int)].max() < 100
        assert grey[np.rint(off[:, 1]).astype(int), np.rint(off[:, 0]).astype(int)].min() > 180
    assert repr(target) == "SegmentTarget(3 segments, width=0.004 m)"
    with pytest.raises(ValueError, match="segments"):
        vsm.SegmentTarget(np.zeros((1, 6)))


def test_discs_land_at_their_outline_centroids(renders):
    discs = np.array(
        [
            [-0.06, -0.04, 0.0, 0.0, 0.0, -1.0, 0.012],
            [0.05, -0.03, 0.0, 0.1, 0.0, -1.0, 0.008],
            [0.0, 0.05, 0.0, 0.0, -0.2, -1.0, 0.015],
        ]
    )
    target = vsm.DiscTarget(discs)
    # 3 cm above the table, which would cut the tilted discs' lower edges.
    above = vs.pose([0.0, 0.0, 0.03], [0.0, 0.0, 0.0]) @ vsm.PandaScene(CAMERA, SQUARE).wTo()
    scene = vsm.PandaScene(CAMERA, target, wTo=above, multisample=True)
    cTo = scene.true_cTo()
    exact = np.vstack(
        [
            dot_outline_centroids(
                CAMERA, cTo, DotTarget([d[:3]], radius=d[6], normals=target.discs[k, 3:6])
            )
            for k, d in enumerate(discs)
        ]
    )
    found = _blob_centroids(scene.render(), exact)
    assert np.abs(found - exact).max() < 0.1, found - exact
    with pytest.raises(ValueError, match="discs"):
        vsm.DiscTarget([[0, 0, 0, 0, 0, 0, 0.01]])
