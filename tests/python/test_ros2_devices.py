"""The ROS 2 robot and camera: joint states by name, commands in the controller's order, images."""

import math

import numpy as np
import pytest

pytest.importorskip("cyclonedds", reason="the ROS 2 bridge needs pip install 'visualservo[ros2]'")

from ros2_isolation import loopback_namespace
from visualservo import ros2

URDF = """<robot name="three">
<link name="base"/><link name="a"/><link name="b"/><link name="tool"/>
<joint name="shoulder" type="revolute"><parent link="base"/><child link="a"/>
 <origin xyz="0 0 0.3" rpy="0 0 0"/><axis xyz="0 0 1"/>
 <limit lower="-3" upper="3" velocity="2" effort="10"/></joint>
<joint name="elbow" type="revolute"><parent link="a"/><child link="b"/>
 <origin xyz="0.4 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
 <limit lower="-2" upper="2" velocity="2" effort="10"/></joint>
<joint name="slide" type="prismatic"><parent link="b"/><child link="tool"/>
 <origin xyz="0.3 0 0" rpy="0 0.2 0"/><axis xyz="1 0 0"/>
 <limit lower="0" upper="0.2" velocity="0.5" effort="10"/></joint>
</robot>"""


@pytest.fixture(scope="module")
def node():
    with loopback_namespace():  # as root: a network namespace with only loopback up
        ros2.use_loopback_only()
        yield ros2.Participant(0)


class FakeTime:
    def __init__(self, t=1000.0):
        self.t = t

    def __call__(self):
        return self.t


def _states(node, topic):
    pub = node.publisher(topic, ros2.JointState)
    return pub


def _send(pub, names, position, stamp, velocity=None):
    pub.write(
        ros2.JointState(
            header=ros2.Header(stamp=ros2.Time.from_sec(stamp)),
            name=names,
            position=list(position),
            velocity=list(velocity) if velocity is not None else [],
        )
    )


def _drain(robot):
    """Read what arrived (state() reads it; errors of earlier samples are what we test)."""
    robot._states.wait(2.0)


def test_joint_states_are_mapped_by_name_and_the_kinematics_come_from_the_urdf(node):
    chain = ros2.UrdfChain(URDF)
    clock = FakeTime()
    robot = ros2.Ros2Robot(
        node,
        chain,
        joint_states_topic="/t1/joint_states",
        command_topic="/t1/cmd",
        twist_topic="/t1/twist",
        clock=ros2.Ros2Clock(clock),
    )
    pub = _states(node, "/t1/joint_states")
    assert pub.wait_for_subscribers(1, 5.0)
    # any order, an extra joint (a gripper) ignored
    _send(
        pub,
        ["finger", "slide", "shoulder", "elbow"],
        [0.04, 0.1, 0.5, -0.7],
        clock.t,
        [9, 0.01, 0.2, 0.3],
    )
    assert robot.wait_for_state(5.0)
    state = robot.state()
    np.testing.assert_array_equal(state.q, [0.5, -0.7, 0.1])
    np.testing.assert_array_equal(state.qdot, [0.2, 0.3, 0.01])
    np.testing.assert_array_equal(state.bTe, chain.forward_kinematics([0.5, -0.7, 0.1]))
    np.testing.assert_array_equal(state.eJe, chain.jacobian([0.5, -0.7, 0.1]))
    assert state.t == pytest.approx(clock.t, abs=1e-9)
    limits = robot.limits
    np.testing.assert_array_equal(limits.q_max, [3, 2, 0.2])
    np.testing.assert_array_equal(limits.qdot_max, [2, 2, 0.5])


def _rz(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])


def _rx(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1.0, 0, 0], [0, c, -s], [0, s, c]])


def _ry(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1.0, 0], [-s, 0, c]])


def test_the_arm_is_drawn_through_the_urdf_links(node):
    q1, q2, q3 = 0.5, -0.7, 0.1
    # the URDF's chain by hand: base, a (0.3 up), b (0.4 along a's x), tool (0.3 + q3 along b's x)
    o_a = np.array([0, 0, 0.3])
    o_b = o_a + _rz(q1) @ [0.4, 0, 0]
    R_b = _rz(q1) @ _rx(math.pi / 2) @ _rz(q2)
    o_tool = o_b + R_b @ [0.3, 0, 0] + R_b @ _ry(0.2) @ [q3, 0, 0]
    chain = ros2.UrdfChain(URDF)
    robot = ros2.Ros2Robot(node, chain, joint_states_topic="/t9/js", command_topic="/t9/cmd")
    np.testing.assert_allclose(
        robot.link_origins([q1, q2, q3]), [np.zeros(3), o_a, o_b, o_tool], atol=1e-12
    )
    elbow = ros2.Ros2Robot(
        node, chain, joint_states_topic="/t9/js", command_topic="/t9/cmd2", ee_link="b"
    )
    np.testing.assert_allclose(
        elbow.link_origins([q1, q2, q3]), [np.zeros(3), o_a, o_b], atol=1e-12
    )
    with pytest.raises(ValueError, match="q"):
        robot.link_origins([q1, math.nan, q3])


@pytest.mark.parametrize(
    ("names", "position", "dt", "status"),
    [
        (["shoulder", "slide"], [0.1, 0.0], 0.0, "missing_joint"),
        (["shoulder", "elbow", "slide"], [0.1, math.nan, 0.0], 0.0, "bad_joint_state"),
        (["shoulder", "elbow", "slide"], [0.1, 0.2], 0.0, "bad_joint_state"),
        (["shoulder", "elbow", "slide"], [0.1, 0.2, 0.0], -0.5, "stale_joint_state"),
    ],
)
def test_bad_joint_states_name_their_status(node, names, position, dt, status):
    topic = f"/t2_{status}_{len(position)}/joint_states"
    clock = FakeTime()
    robot = ros2.Ros2Robot(
        node,
        ros2.UrdfChain(URDF),
        joint_states_topic=topic,
        command_topic="/t2/cmd",
        twist_topic="/t2/twist",
        clock=ros2.Ros2Clock(clock),
    )
    pub = _states(node, topic)
    assert pub.wait_for_subscribers(1, 5.0)
    _send(pub, ["shoulder", "elbow", "slide"], [0, 0, 0], clock.t)
    assert robot.wait_for_state(5.0)
    _send(pub, names, position, clock.t + dt)
    _drain(robot)
    with pytest.raises(ros2.Ros2InputError, match=status) as info:
        robot.state()
    assert info.value.status == status


def test_an_old_state_is_stale_when_read(node):
    clock = FakeTime()
    robot = ros2.Ros2Robot(
        node,
        ros2.UrdfChain(URDF),
        joint_states_topic="/t3/joint_states",
        command_topic="/t3/cmd",
        twist_topic="/t3/twist",
        clock=ros2.Ros2Clock(clock),
        max_state_age=0.1,
    )
    with pytest.raises(ros2.Ros2InputError, match="no_joint_state"):
        robot.state()
    pub = _states(node, "/t3/joint_states")
    assert pub.wait_for_subscribers(1, 5.0)
    _send(pub, ["shoulder", "elbow", "slide"], [0, 0, 0], clock.t)
    assert robot.wait_for_state(5.0)
    robot.state()
    clock.t += 0.2
    with pytest.raises(ros2.Ros2InputError, match="stale_joint_state"):
        robot.state()


def test_commands_go_out_in_the_controllers_order_and_stop_is_zero(node):
    chain = ros2.UrdfChain(URDF)
    robot = ros2.Ros2Robot(
        node,
        chain,
        joint_states_topic="/t4/joint_states",
        command_topic="/t4/cmd",
        twist_topic="/t4/twist",
        controller_joints=["slide", "shoulder", "elbow"],
    )
    commands = node.subscription("/t4/cmd", ros2.Float64MultiArray)
    twists = node.subscription("/t4/twist", ros2.TwistStamped)
    assert commands.wait_for_publishers(1, 5.0) and twists.wait_for_publishers(1, 5.0)
    robot.command_joint_velocities(np.array([0.1, 0.2, 0.03]))
    assert commands.wait(5.0)
    (msg,) = commands.take()
    assert msg.data == [0.03, 0.1, 0.2]
    assert msg.layout.dim[0].size == 3
    robot.stop()
    assert commands.wait(5.0)
    assert commands.take()[-1].data == [0.0, 0.0, 0.0]
    robot.command_twist([0.01, 0.02, 0.03, 0.1, 0.2, 0.3])
    assert twists.wait(5.0)
    twist = twists.take()[-1]
    assert twist.header.frame_id == "tool"
    assert (twist.twist.linear.x, twist.twist.angular.z) == (0.01, 0.3)
    robot.stop()  # the interface used last
    assert twists.wait(5.0)
    zero = twists.take()[-1].twist
    assert (zero.linear.x, zero.linear.y, zero.linear.z, zero.angular.x) == (0, 0, 0, 0)
    with pytest.raises(ValueError, match="qdot"):
        robot.command_joint_velocities([0.0, math.nan, 0.0])
    with pytest.raises(ValueError, match="controller_joints"):
        ros2.Ros2Robot(node, chain, controller_joints=["slide", "shoulder"])


def test_camera_gives_the_newest_image_its_stamp_and_model(node):
    import visualservo as vs

    camera = ros2.Ros2Camera(node, "/t5/image", "/t5/camera_info")
    images = node.publisher("/t5/image", ros2.Image, "sensor_data")
    infos = node.publisher("/t5/camera_info", ros2.CameraInfo, "sensor_data")
    assert images.wait_for_subscribers(1, 5.0) and infos.wait_for_subscribers(1, 5.0)
    frame, _ = camera.grab()
    assert frame is None
    model = vs.Camera(300.0, 300.0, 16.0, 12.0, width=32, height=24)
    infos.write(ros2.camera_info_from_camera(model))
    rng = np.random.default_rng(0)
    sent = [rng.integers(0, 256, (24, 32, 3), dtype=np.uint8) for _ in range(3)]
    for k, image in enumerate(sent):
        images.write(ros2.msg_from_image(image, "bgr8", stamp=10.0 + k, frame_id="cam"))
    assert camera.wait_for_image(5.0)
    import time

    time.sleep(0.3)
    frame, stamp = camera.grab()
    np.testing.assert_array_equal(frame, sent[-1])  # bgr8 given back in RGB order
    assert stamp == pytest.approx(12.0)
    np.testing.assert_array_equal(camera.camera.K, model.K)
    bad = ros2.msg_from_image(sent[0], "rgb8")
    bad.encoding = "yuv422"
    images.write(bad)
    assert camera.wait_for_image(5.0)
    with pytest.raises(ros2.Ros2InputError, match="bad_image.*encoding"):
        camera.grab()


@pytest.mark.parametrize("points", [np.zeros((3, 3)), np.zeros((4, 2)), np.full((4, 3), np.nan)])
def test_the_servo_node_refuses_a_bad_target_before_it_starts(points):
    from visualservo.ros2._node import run_servo

    with pytest.raises(ValueError, match="target_points"):
        run_servo(cdTo=np.eye(4), target_points=points)


class FakeCamera:
    """An image stream on a fake clock: images at the times of ``arrivals`` (s)."""

    def __init__(self, clock, arrivals):
        self.clock, self.arrivals, self.timeouts = clock, sorted(arrivals), []

    def wait_for_image(self, timeout):
        assert timeout >= 0
        self.timeouts.append(timeout)
        pending = [a for a in self.arrivals if a <= self.clock.t + timeout]
        if pending:
            self.clock.t = max(self.clock.t, pending[0])
            return True
        self.clock.t += timeout
        return False


@pytest.mark.parametrize(
    ("arrivals", "woken"),
    [
        ([0.7], 0.7),  # an image inside the window starts the cycle on its arrival
        ([1.4], 1.4),  # after the deadline too, within the window
        ([0.3], 0.5),  # one that came before the window: the window's start, not earlier
        ([], 1.5),  # none: the window's end
        ([1.6], 1.5),  # one after the window: the window's end
    ],
)
def test_the_clock_wakes_on_an_image_within_its_window(monkeypatch, arrivals, woken):
    from visualservo.ros2 import _devices

    clock = FakeTime(0.2)
    camera = FakeCamera(clock, arrivals)

    def sleep(seconds):
        assert seconds >= 0
        clock.t += seconds

    monkeypatch.setattr(_devices.time, "sleep", sleep)
    locked = ros2.Ros2Clock(clock, trigger=camera.wait_for_image, window=0.5)
    locked.wait_until(1.0)
    assert clock.t == pytest.approx(woken, abs=1e-12)
    assert all(timeout <= 1.0 + 1e-12 for timeout in camera.timeouts)  # never past the window
    plain = ros2.Ros2Clock(clock)
    plain.wait_until(clock.t + 0.25)
    assert clock.t == pytest.approx(woken + 0.25, abs=1e-12)
    assert "window=0.5" in repr(locked) and "window" not in repr(plain)


def test_the_clock_refuses_a_bad_trigger_or_window():
    with pytest.raises(TypeError, match="trigger"):
        ros2.Ros2Clock(trigger=3)
    for window in (-0.1, math.nan, math.inf):
        with pytest.raises(ValueError, match="window"):
            ros2.Ros2Clock(trigger=lambda timeout: False, window=window)


def test_reuse_freed_memory_sets_glibcs_heap_or_says_it_cannot():
    import ctypes.util

    is_glibc = False
    try:
        ctypes.CDLL(ctypes.util.find_library("c")).gnu_get_libc_version  # noqa: B018
        is_glibc = True
    except (OSError, AttributeError, TypeError):
        pass
    assert ros2.reuse_freed_memory() is is_glibc
    if is_glibc:
        import resource

        def one_message():  # the copies of a 640 x 480 rgb8 image alive at once, then freed
            blocks = [np.ones(640 * 480 * 3 // 8) for _ in range(3)]
            del blocks

        one_message()
        before = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
        for _ in range(10):
            one_message()
        faults = resource.getrusage(resource.RUSAGE_SELF).ru_minflt - before
        # glibc's default heap faults some 4400 pages in here (the blocks' memory given back
        # and mapped anew); reused memory none
        assert faults < 500, faults
    with pytest.raises(ValueError, match="mmap_threshold"):
        ros2.reuse_freed_memory(mmap_threshold=1024)
    with pytest.raises(ValueError, match="mmap_threshold"):
        ros2.reuse_freed_memory(mmap_threshold=64 << 20)
    with pytest.raises(ValueError, match="trim_threshold"):
        ros2.reuse_freed_memory(mmap_threshold=1 << 20, trim_threshold=1 << 19)
    with pytest.raises(TypeError, match="mmap_threshold"):
        ros2.reuse_freed_memory(mmap_threshold=1.5e6)
