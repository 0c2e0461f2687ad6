"""URDF serial chains: forward kinematics and Jacobians against finite differences and MuJoCo."""

import math

import numpy as np
import pytest
from visualservo import ros2


def _random_urdf(rng, n, with_branch=True):
    """A chain of n moving joints of random types, axes and origins, fixed joints between."""
    lines = ['<robot name="random">', '<link name="l0"/>']
    parent, k = "l0", 0
    for i in range(n):
        kind = rng.choice(["revolute", "continuous", "prismatic"])
        xyz = " ".join(f"{float(v)!r}" for v in rng.uniform(-0.3, 0.3, 3))
        rpy = " ".join(f"{float(v)!r}" for v in rng.uniform(-math.pi, math.pi, 3))
        axis = " ".join(f"{float(v)!r}" for v in rng.normal(size=3))
        lines.append(f'<link name="l{i + 1}"/>')
        lines.append(
            f'<joint name="j{i + 1}" type="{kind}"><parent link="{parent}"/>'
            f'<child link="l{i + 1}"/><origin xyz="{xyz}" rpy="{rpy}"/><axis xyz="{axis}"/>'
            '<limit lower="-2" upper="2" velocity="1.5" effort="10"/></joint>'
        )
        parent = f"l{i + 1}"
        if rng.uniform() < 0.3:  # a fixed joint in the chain
            k += 1
            lines.append(f'<link name="f{k}"/>')
            lines.append(
                f'<joint name="fixed{k}" type="fixed"><parent link="{parent}"/>'
                f'<child link="f{k}"/><origin xyz="0.1 0 0.05" rpy="0.3 -0.2 1.0"/></joint>'
            )
            parent = f"f{k}"
    lines.append('<link name="tool"/>')
    lines.append(
        f'<joint name="tool_joint" type="fixed"><parent link="{parent}"/><child link="tool"/>'
        '<origin xyz="0.02 -0.01 0.12" rpy="0.1 0.2 0.3"/></joint>'
    )
    if with_branch:  # a finger off the first link: not on the chain
        lines.append('<link name="finger"/>')
        lines.append(
            '<joint name="finger_joint" type="prismatic"><parent link="l1"/>'
            '<child link="finger"/><limit lower="0" upper="0.04" velocity="0.1" effort="1"/>'
            "</joint>"
        )
    lines.append("</robot>")
    return "\n".join(lines)


@pytest.mark.parametrize("seed", range(8))
def test_jacobian_matches_finite_differences_of_the_kinematics(seed):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(1, 8))
    chain = ros2.UrdfChain(_random_urdf(rng, n), tip_link="tool")
    assert chain.n == n and chain.joint_names == [f"j{i + 1}" for i in range(n)]
    q = rng.uniform(-1.5, 1.5, n)
    for link in ["tool", f"l{max(n // 2, 1)}"]:
        J_base = chain.jacobian(q, link, frame="base")
        J_link = chain.jacobian(q, link)
        T = chain.forward_kinematics(q, link)
        h = 1e-6
        for k in range(n):
            dq = np.zeros(n)
            dq[k] = h
            Tp, Tm = chain.forward_kinematics(q + dq, link), chain.forward_kinematics(q - dq, link)
            v = (Tp[:3, 3] - Tm[:3, 3]) / (2 * h)
            dR = (Tp[:3, :3] - Tm[:3, :3]) / (2 * h) @ T[:3, :3].T  # [omega]x in the base frame
            omega = np.array([dR[2, 1], dR[0, 2], dR[1, 0]])
            np.testing.assert_allclose(J_base[:3, k], v, atol=1e-7)
            np.testing.assert_allclose(J_base[3:, k], omega, atol=1e-7)
        R = T[:3, :3]
        np.testing.assert_allclose(
            J_link, np.vstack([R.T @ J_base[:3], R.T @ J_base[3:]]), atol=1e-14
        )


def test_the_base_link_is_the_identity_with_a_zero_jacobian():
    rng = np.random.default_rng(11)
    chain = ros2.UrdfChain(_random_urdf(rng, 4), tip_link="tool")
    q = rng.uniform(-1.5, 1.5, 4)
    np.testing.assert_array_equal(chain.forward_kinematics(q, chain.base_link), np.eye(4))
    np.testing.assert_array_equal(chain.jacobian(q, chain.base_link), np.zeros((6, 4)))
    assert not np.allclose(chain.forward_kinematics(q), np.eye(4))


def test_rpy_round_trip_and_urdf_convention():
    rng = np.random.default_rng(1)
    for _ in range(50):
        rpy = rng.uniform([-math.pi, -math.pi / 2, -math.pi], [math.pi, math.pi / 2, math.pi])
        cr, sr, cp, sp, cy, sy = (f(a) for a in rpy for f in (math.cos, math.sin))
        Rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
        Ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
        Rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
        np.testing.assert_allclose(ros2.rpy_from_matrix(Rz @ Ry @ Rx), rpy, atol=1e-12)
        urdf = (
            '<robot name="r"><link name="a"/><link name="b"/><joint name="j" type="fixed">'
            '<parent link="a"/><child link="b"/>'
            f'<origin xyz="1 2 3" rpy="{" ".join(repr(float(a)) for a in rpy)}"/></joint></robot>'
        )
        T = ros2.UrdfChain(urdf).forward_kinematics(np.zeros(0))
        np.testing.assert_allclose(T[:3, :3], Rz @ Ry @ Rx, atol=1e-15)
        np.testing.assert_array_equal(T[:3, 3], [1, 2, 3])


def test_limits_come_from_the_urdf():
    chain = ros2.UrdfChain(_random_urdf(np.random.default_rng(2), 3, with_branch=False))
    limits = chain.limits()
    moving = [j for j in chain._joints if j.type != "fixed"]
    for i, joint in enumerate(moving):
        if joint.type == "continuous":
            assert limits.q_min[i] == -math.inf and limits.q_max[i] == math.inf
        else:
            assert (limits.q_min[i], limits.q_max[i]) == (-2.0, 2.0)
        assert limits.qdot_max[i] == 1.5


@pytest.mark.parametrize(
    ("urdf", "match"),
    [
        ("<robot", "urdf"),
        ("<model/>", "urdf"),
        ('<robot name="r"><link name="a"/><link name="b"/></robot>', "base_link"),
        (
            '<robot name="r"><link name="a"/><link name="b"/><joint name="j" type="ball">'
            '<parent link="a"/><child link="b"/></joint></robot>',
            "type",
        ),
        (
            '<robot name="r"><link name="a"/><link name="b"/><joint name="j" type="revolute">'
            '<parent link="a"/><child link="b"/></joint></robot>',
            "limit",
        ),
        (
            '<robot name="r"><link name="a"/><joint name="j" type="fixed">'
            '<parent link="a"/><child link="c"/></joint></robot>',
            "unknown link",
        ),
        (
            '<robot name="r"><link name="a"/><link name="b"/><joint name="j" type="fixed">'
            '<parent link="a"/><child link="b"/><origin xyz="1 nan 0"/></joint></robot>',
            "origin",
        ),
    ],
)
def test_bad_urdf_is_refused(urdf, match):
    with pytest.raises(ValueError, match=match):
        ros2.UrdfChain(urdf)


def test_bad_arguments_are_refused():
    chain = ros2.UrdfChain(_random_urdf(np.random.default_rng(3), 2), tip_link="tool")
    with pytest.raises(ValueError, match="q"):
        chain.forward_kinematics([0.0])
    with pytest.raises(ValueError, match="q"):
        chain.jacobian([0.0, np.nan])
    with pytest.raises(ValueError, match="link"):
        chain.jacobian([0.0, 0.0], link="finger")
    with pytest.raises(ValueError, match="frame"):
        chain.jacobian([0.0, 0.0], frame="world")
    with pytest.raises(ValueError, match="tip_link"):
        ros2.UrdfChain(_random_urdf(np.random.default_rng(3), 2))  # two leaves


def _mujoco_flange_jacobian(mujoco, model, q, body):
    data = mujoco.MjData(model)
    data.qpos[:] = q
    mujoco.mj_forward(model, data)
    jacp, jacr = np.zeros((3, model.nv)), np.zeros((3, model.nv))
    mujoco.mj_jacBody(model, data, jacp, jacr, body)
    R = data.xmat[body].reshape(3, 3)
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R, data.xpos[body]
    return T, np.vstack([R.T @ jacp, R.T @ jacr])


@pytest.mark.parametrize("arm_name", ["PANDA", "UR5E"])
def test_arm_urdf_matches_mujoco_on_the_same_arm(arm_name):
    mujoco = pytest.importorskip(
        "mujoco", reason="the arms' check needs pip install 'visualservo[mujoco]'"
    )
    from visualservo.sim import mujoco as sim

    arm = getattr(sim, arm_name)
    urdf = ros2.arm_urdf(arm)
    chain = ros2.UrdfChain(urdf)
    # MuJoCo's own URDF compiler, static bodies kept so that the flange is a body of its own
    model = mujoco.MjModel.from_xml_string(
        urdf.replace("</robot>", '<mujoco><compiler fusestatic="false"/></mujoco></robot>')
    )
    flange = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "flange")
    rng = np.random.default_rng(4)
    for _ in range(10):
        q = rng.uniform(arm.q_min, arm.q_max)
        bTe, eJe = _mujoco_flange_jacobian(mujoco, model, q, flange)
        np.testing.assert_allclose(chain.forward_kinematics(q), bTe, atol=1e-9)
        np.testing.assert_allclose(chain.jacobian(q), eJe, atol=1e-9)
        np.testing.assert_allclose(
            chain.forward_kinematics(q), arm.forward_kinematics(q), atol=1e-12
        )


@pytest.mark.parametrize("scene_name", ["PandaScene", "UR5eScene"])
def test_arm_urdf_matches_the_scenes_physics(scene_name):
    pytest.importorskip("mujoco", reason="the arm scenes need pip install 'visualservo[mujoco]'")
    import visualservo as vs
    from visualservo.imaging import DotTarget
    from visualservo.sim import mujoco as sim

    camera = vs.Camera(300.0, 290.0, 165.0, 115.0, width=320, height=240)
    square = [[-0.04, -0.04, 0], [0.04, -0.04, 0], [0.04, 0.04, 0], [-0.04, 0.04, 0]]
    scene = getattr(sim, scene_name)(camera, DotTarget(square, radius=0.006))
    arm = sim.PANDA if scene_name == "PandaScene" else sim.UR5E
    eTc = np.linalg.inv(scene.wTe()) @ scene.wTc()  # the scene's camera mount
    chain = ros2.UrdfChain(ros2.arm_urdf(arm, eTc))
    assert chain.tip_link == "camera_optical_frame"
    rng = np.random.default_rng(5)
    try:
        for _ in range(5):
            q = np.clip(arm.q_home + rng.normal(scale=0.3, size=arm.n), arm.q_min, arm.q_max)
            scene.reset(q)
            q = scene.q
            bTe = chain.forward_kinematics(q, "flange")
            np.testing.assert_allclose(bTe, scene.bTe(), atol=1e-9)
            np.testing.assert_allclose(chain.jacobian(q, "flange"), scene.eJe(), atol=1e-9)
            np.testing.assert_allclose(chain.jacobian(q), scene.camera_jacobian(), atol=1e-9)
    finally:
        scene.close()
