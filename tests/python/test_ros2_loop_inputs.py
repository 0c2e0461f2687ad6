"""Bad ROS 2 input inside runtime.run: a named status and a zero command, never 'exception'."""

import math
import time

import numpy as np
import pytest

pytest.importorskip("cyclonedds", reason="the ROS 2 bridge needs pip install 'visualservo[ros2]'")

import visualservo as vs
from ros2_isolation import loopback_namespace
from visualservo import ros2
from visualservo import runtime as rt

URDF = """<robot name="two">
<link name="base"/><link name="a"/><link name="tool"/>
<joint name="shoulder" type="revolute"><parent link="base"/><child link="a"/>
 <origin xyz="0 0 0.3" rpy="0 0 0"/><axis xyz="0 0 1"/>
 <limit lower="-3" upper="3" velocity="2" effort="10"/></joint>
<joint name="elbow" type="revolute"><parent link="a"/><child link="tool"/>
 <origin xyz="0.4 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
 <limit lower="-2" upper="2" velocity="2" effort="10"/></joint>
</robot>"""
MODEL = vs.Camera(300.0, 300.0, 16.0, 12.0, width=32, height=24)
GOOD_JOINTS = (["elbow", "shoulder"], [0.2, 0.1])
CASES = {
    # status: (joint states sent [(names, positions, stamp offset)], image kwargs, camera info)
    "bad_image": ([GOOD_JOINTS + (0.0,)], {"encoding": "yuv422"}, "good"),
    "bad_image/step": ([GOOD_JOINTS + (0.0,)], {"step": 10}, "good"),
    "bad_image/data": ([GOOD_JOINTS + (0.0,)], {"cut": 1}, "good"),
    "bad_camera_info": ([GOOD_JOINTS + (0.0,)], {}, "zero_focal"),
    "bad_camera_info/model": ([GOOD_JOINTS + (0.0,)], {}, "unknown_model"),
    "missing_joint": ([(["shoulder"], [0.1], 0.0)], {}, "good"),
    "bad_joint_state": ([(["shoulder", "elbow"], [0.1, math.nan], 0.0)], {}, "good"),
    "stale_joint_state": ([GOOD_JOINTS + (0.0,), GOOD_JOINTS + (-0.5,)], {}, "good"),
    # stamped in the past: a minute old, beyond the robot's max_state_age of 30 s
    "stale_joint_state/old": ([GOOD_JOINTS + (-60.0,)], {}, "good"),
}


@pytest.fixture(scope="module")
def node():
    with loopback_namespace():  # as root: a network namespace with only loopback up
        ros2.use_loopback_only()
        yield ros2.Participant(0)


def _image(encoding=None, step=None, cut=0):
    msg = ros2.msg_from_image(np.zeros((24, 32, 3), np.uint8), "rgb8", stamp=time.time())
    if encoding is not None:
        msg.encoding = encoding
    if step is not None:
        msg.step = step  # shorter than a row of 32 rgb8 pixels
    if cut:
        msg.data = msg.data[:-cut]  # not step * height bytes
    return msg


def _info(kind):
    info = ros2.camera_info_from_camera(MODEL, stamp=time.time())
    if kind == "zero_focal":
        info.k = [0.0] + list(info.k[1:])
    elif kind == "unknown_model":
        info.distortion_model = "fisheye_of_the_future"
    return info


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_input_in_the_loop_ends_with_its_status_and_a_zero_command(node, case):
    status = case.split("/")[0]
    joints, image_kwargs, info_kind = CASES[case]
    prefix = "/bad_" + case.replace("/", "_")
    robot = ros2.Ros2Robot(
        node,
        ros2.UrdfChain(URDF),
        joint_states_topic=prefix + "/joint_states",
        command_topic=prefix + "/cmd",
        twist_topic=prefix + "/twist",
        max_state_age=30.0,
    )
    camera = ros2.Ros2Camera(node, prefix + "/image", prefix + "/camera_info")
    states = node.publisher(prefix + "/joint_states", ros2.JointState)
    images = node.publisher(prefix + "/image", ros2.Image, "sensor_data")
    infos = node.publisher(prefix + "/camera_info", ros2.CameraInfo, "sensor_data")
    commands = node.subscription(prefix + "/cmd", ros2.Float64MultiArray)
    assert states.wait_for_subscribers(1, 5.0) and images.wait_for_subscribers(1, 5.0)
    assert infos.wait_for_subscribers(1, 5.0) and commands.wait_for_publishers(1, 5.0)
    now = time.time()
    for k, (names, position, dt) in enumerate(joints):
        states.write(
            ros2.JointState(
                header=ros2.Header(stamp=ros2.Time.from_sec(now + dt)),
                name=names,
                position=position,
            )
        )
        if k < len(joints) - 1:
            assert robot.wait_for_state(5.0)  # taken and accepted: the next one is the bad one
    infos.write(_info(info_kind))
    images.write(_image(**image_kwargs))
    # everything sent has arrived, nothing taken yet
    assert robot._states.wait(5.0) and camera._infos.wait(5.0) and camera.wait_for_image(5.0)
    servo = vs.Servo("ibvs", camera=MODEL, target=vs.targets.square(0.05), gain=0.5)
    servo.set_desired_pose(vs.pose([0.0, 0.0, 0.4], [0.0, 0.0, 0.0]))
    result = rt.run(
        servo,
        camera,
        robot,
        detector=lambda image: None,  # were the input accepted: 'tracking_lost'
        rate=25.0,
        max_time=1.0,
        clock=ros2.Ros2Clock(),
        robot_singular_threshold=0.0,
    )
    assert result.status == status, result.message
    assert result.message.startswith(status + ":")
    assert commands.wait(5.0)
    assert commands.take()[-1].data == [0.0, 0.0]  # the stop
