"""runtime.run(record=...) to a ROS 2 bag (.mcap) and a Rerun file (.rrd), and named bad input."""

import numpy as np
import pytest
import visualservo as vs
from visualservo import runtime as rt

CAMERA = vs.Camera(200.0, 200.0, 80.0, 60.0, width=160, height=120)
TARGET = vs.targets.tetrahedron(0.1)
CTO = vs.pose([0.02, -0.01, 0.55], [0.1, -0.15, 0.3])
CDTO = vs.pose([-0.03, 0.02, 0.45], [-0.05, 0.1, -0.1])
ETC = vs.pose([0.0, 0.0, 0.05], [0.0, 0.0, 0.0])
RATE = 25.0


def make_servo():
    servo = vs.Servo("ibvs", camera=CAMERA, target=TARGET, eTc=ETC, gain=0.5)
    servo.set_desired_pose(CDTO)
    return servo


class ImageSensor:
    """The projection of the target as a frame: an RGB image with the points drawn (a pixel
    each, their index as colour), and what the detector finds in it: the projected pixels and
    depths (the detector is the projection's, so the run is the kinematic one)."""

    def __init__(self, robot, fail_after=None):
        self.projection = rt.ProjectionSensor(
            CAMERA, TARGET, robot, CTO, eTc=ETC, measurement="pixels_and_depths"
        )
        self.camera = CAMERA
        self.true_cTo = self.projection.true_cTo
        self.frames = []
        self.fail_after = fail_after

    def grab(self):
        if self.fail_after is not None and len(self.frames) >= self.fail_after:
            raise rt.InputError("bad_image", "image: encoding 'yuv422' is unknown")
        measurement, t = self.projection.grab()
        image = np.zeros((CAMERA.height, CAMERA.width, 3), np.uint8)
        pixels = np.clip(np.round(measurement[0]).astype(int), 0, [CAMERA.width - 1, 119])
        for i, (u, v) in enumerate(pixels):
            image[v, u] = (255, 40 * (i + 1), 7)
        self.frames.append((image, measurement))
        return image, t

    def detect(self, image):
        return next(m for f, m in reversed(self.frames) if f is image)


def _run(tmp_path, name, joint_space=True, max_time=2.0):
    robot = rt.KinematicRobot(vs.Pa10Arm(), dt=1.0 / RATE)
    sensor = ImageSensor(robot)
    path = tmp_path / name
    result = rt.run(
        make_servo(),
        sensor,
        robot,
        detector=sensor.detect,
        rate=RATE,
        max_time=max_time,
        cdTo=CDTO,
        joint_space=joint_space,
        record=path,
    )
    return path, result, sensor


def _assert_replays(path, result):
    outputs = rt.replay(path, make_servo())
    updated = [c for c in result.history if c.updated]
    assert len(outputs) == len(updated) > 10
    for c, out in zip(updated, outputs):
        assert out.status == c.status
        for name in ("error", "twist", "twist_e", "qdot"):
            a, b = getattr(out, name), getattr(c, name)
            assert (a is None and b is None) or np.array_equal(a, b), name
    cycles, settings = rt.read_recording(path)
    assert settings["summary"]["status"] == result.status
    assert len(cycles) == len(result.history)
    for a, b in zip(cycles, result.history):
        assert (a.index, a.t, a.stamp, a.status, a.command_kind, a.scale) == (
            b.index,
            b.t,
            b.stamp,
            b.status,
            b.command_kind,
            b.scale,
        )
        for name in ("command", "q", "qdot_measured", "bTe", "eJe", "true_cTo"):
            assert np.array_equal(getattr(a, name), getattr(b, name)), name


@pytest.mark.parametrize("joint_space", [True, False])
def test_a_run_recorded_to_mcap_opens_with_rosbags_and_replays_bit_for_bit(tmp_path, joint_space):
    pytest.importorskip("cyclonedds", reason="ROS 2 bags need pip install 'visualservo[ros2]'")
    rosbag2 = pytest.importorskip("rosbags.rosbag2", reason="needs 'visualservo[ros2]'")
    typesys = pytest.importorskip("rosbags.typesys", reason="needs 'visualservo[ros2]'")
    from visualservo.ros2._node import pose_from_tf

    path, result, sensor = _run(tmp_path, "run.mcap", joint_space)
    assert result.status == "max_time"
    bag = tmp_path / "run"
    assert (bag / "metadata.yaml").is_file() and (bag / "run.mcap").is_file()
    n, frames = len(result.history), len(sensor.frames)
    updated = sum(c.updated for c in result.history)
    command = "/visualservo/joint_command" if joint_space else "/visualservo/twist_command"
    expected = {
        "/camera/image_raw": ("sensor_msgs/msg/Image", frames),
        "/camera/camera_info": ("sensor_msgs/msg/CameraInfo", frames),
        "/joint_states": ("sensor_msgs/msg/JointState", n),
        command: (
            "std_msgs/msg/Float64MultiArray" if joint_space else "geometry_msgs/msg/TwistStamped",
            n,
        ),
        "/visualservo/features": ("std_msgs/msg/Float64MultiArray", updated),
        "/visualservo/status": ("diagnostic_msgs/msg/DiagnosticArray", n),
        "/tf": ("tf2_msgs/msg/TFMessage", n),
        "/visualservo/cycle": ("std_msgs/msg/Float64MultiArray", n),
        "/visualservo/run": ("std_msgs/msg/String", 2),
    }
    store = typesys.get_typestore(typesys.Stores.ROS2_JAZZY)
    with rosbag2.Reader(bag) as reader:
        found = {c.topic: (c.msgtype, c.msgcount) for c in reader.connections}
        assert found == expected
        seen = {}
        for connection, log_time, raw in reader.messages():
            msg = store.deserialize_cdr(raw, connection.msgtype)
            k = seen.get(connection.topic, 0)
            seen[connection.topic] = k + 1
            if connection.topic == "/camera/image_raw":
                assert msg.encoding == "rgb8" and (msg.height, msg.width) == (120, 160)
                image = np.frombuffer(msg.data, np.uint8).reshape(120, 160, 3)
                assert np.array_equal(image, sensor.frames[k][0])
            elif connection.topic == "/camera/camera_info":
                np.testing.assert_array_equal(np.reshape(msg.k, (3, 3)), CAMERA.K)
            elif connection.topic == "/joint_states":
                assert np.array_equal(msg.position, result.history[k].q)
                assert log_time == round(result.history[k].t * 1e9)
            elif connection.topic == "/tf":
                frames_ids = [(t.header.frame_id, t.child_frame_id) for t in msg.transforms]
                assert frames_ids == [("base", "end_effector"), ("camera_optical_frame", "target")]
    # The true pose in /tf, read back by our reader, is the history's to rounding.
    from visualservo import ros2

    tf = [m.message for m in ros2.read_bag(bag, topics=["/tf"])]
    for message, cycle in zip(tf, result.history):
        message.transforms = message.transforms[1:]
        np.testing.assert_allclose(pose_from_tf(message), cycle.true_cTo, atol=1e-12)
    _assert_replays(path, result)


def test_a_bag_cut_short_replays_up_to_its_last_complete_cycle_with_a_warning(tmp_path):
    pytest.importorskip("cyclonedds", reason="ROS 2 bags need pip install 'visualservo[ros2]'")
    pytest.importorskip("rosbags", reason="needs 'visualservo[ros2]'")
    path, result, _ = _run(tmp_path, "run.mcap")
    storage = tmp_path / "run" / "run.mcap"
    data = storage.read_bytes()
    storage.write_bytes(data[: len(data) * 6 // 10])  # a crash part way
    with pytest.warns(UserWarning, match="run.mcap: the file is cut short"):
        outputs = rt.replay(path, make_servo())
    updated = [c for c in result.history if c.updated]
    assert 5 < len(outputs) < len(updated)
    for c, out in zip(updated, outputs):
        assert np.array_equal(out.qdot, c.qdot)


def test_a_run_bag_with_foreign_topics_replays_with_a_warning_naming_it(tmp_path):
    pytest.importorskip("cyclonedds", reason="ROS 2 bags need pip install 'visualservo[ros2]'")
    rosbag2 = pytest.importorskip("rosbags.rosbag2", reason="needs 'visualservo[ros2]'")
    typesys = pytest.importorskip("rosbags.typesys", reason="needs 'visualservo[ros2]'")
    path, result, _ = _run(tmp_path, "run.mcap")
    # the run's bag, copied message for message by rosbags, with an IMU's topic among them
    store = typesys.get_typestore(typesys.Stores.ROS2_JAZZY)
    foreign = tmp_path / "with_imu"  # the bag directory of record="with_imu.mcap"
    writer = rosbag2.Writer(foreign, version=9, storage_plugin=rosbag2.StoragePlugin.MCAP)
    writer.open()
    imu = writer.add_connection("/imu", "sensor_msgs/msg/Imu", typestore=store)
    Imu = store.types["sensor_msgs/msg/Imu"]
    Header, Time = store.types["std_msgs/msg/Header"], store.types["builtin_interfaces/msg/Time"]
    Vector3 = store.types["geometry_msgs/msg/Vector3"]
    Quaternion = store.types["geometry_msgs/msg/Quaternion"]
    zero = np.zeros(9)
    reading = Imu(
        Header(Time(0, 0), "imu"), Quaternion(0.0, 0.0, 0.0, 1.0), zero, Vector3(0.0, 0.0, 0.0),
        zero, Vector3(0.0, 0.0, 9.81), zero,
    )  # fmt: skip
    raw_imu = bytes(store.serialize_cdr(reading, "sensor_msgs/msg/Imu"))
    with rosbag2.Reader(tmp_path / "run") as reader:
        copies = {
            c.id: writer.add_connection(c.topic, c.msgtype, typestore=store)
            for c in reader.connections
        }
        for connection, log_time, raw in reader.messages():
            writer.write(copies[connection.id], log_time, raw)
            writer.write(imu, log_time, raw_imu)
    writer.close()
    with pytest.warns(UserWarning, match=r"with_imu.*/imu \(sensor_msgs/msg/Imu\)"):
        outputs = rt.replay(foreign, make_servo())  # the directory, as ros2 bag tools name it
    updated = [c for c in result.history if c.updated]
    assert len(outputs) == len(updated) > 10
    for c, out in zip(updated, outputs):
        assert out.status == c.status
        for name in ("error", "twist", "twist_e", "qdot"):
            a, b = getattr(out, name), getattr(c, name)
            assert (a is None and b is None) or np.array_equal(a, b), name


def test_an_existing_bag_is_refused_before_the_robot_moves(tmp_path):
    pytest.importorskip("cyclonedds", reason="ROS 2 bags need pip install 'visualservo[ros2]'")
    pytest.importorskip("rosbags", reason="needs 'visualservo[ros2]'")
    (tmp_path / "run").mkdir()
    robot = rt.KinematicRobot(vs.Pa10Arm(), dt=1.0 / RATE)
    q = robot.robot.q.copy()
    sensor = ImageSensor(robot)
    with pytest.raises(ValueError, match="record: .*exists"):
        rt.run(make_servo(), sensor, robot, detector=sensor.detect, record=tmp_path / "run.mcap")
    np.testing.assert_array_equal(robot.robot.q, q)
    with pytest.raises(ValueError, match="nope.mcap"):
        rt.replay(tmp_path / "nope.mcap", make_servo())


def test_a_run_recorded_to_rrd_is_written_and_reopens(tmp_path):
    rr = pytest.importorskip("rerun", reason="Rerun files need pip install 'visualservo[ros2]'")
    if not hasattr(rr, "chunk") or not hasattr(rr.chunk, "RrdReader"):
        pytest.skip("this rerun-sdk has no RrdReader")
    path, result, sensor = _run(tmp_path, "run.rrd", max_time=1.0)
    assert path.read_bytes()[:4] == b"RRF2"
    chunks = list(rr.chunk.RrdReader(path).stream())
    entities = {c.entity_path for c in chunks}
    assert {"/camera/image", "/camera/image/current", "/world/camera", "/error/norm"} <= entities
    assert "/joints/qdot/5" in entities  # the Pa10 six joint velocities sent
    norms, images = [], 0
    for chunk in chunks:
        batch = chunk.to_record_batch().to_pydict()
        if chunk.entity_path == "/error/norm":
            norms += [v[0] for v in batch["Scalars:scalars"]]
        elif chunk.entity_path == "/camera/image":
            images += chunk.num_rows
    expected = [float(np.linalg.norm(c.error)) for c in result.history if c.error is not None]
    np.testing.assert_allclose(sorted(norms), sorted(expected), rtol=1e-12)
    assert images == len(sensor.frames)
    with pytest.raises(ValueError, match="run.rrd.*Rerun recording"):
        rt.replay(path, make_servo())


# --- named bad input ------------------------------------------------------------------------


def test_an_input_error_of_the_sensor_ends_the_run_with_its_status_and_a_zero_command(tmp_path):
    robot = rt.KinematicRobot(vs.Pa10Arm(), dt=1.0 / RATE)
    sensor = ImageSensor(robot, fail_after=10)
    path = tmp_path / "bad.parquet"
    result = rt.run(
        make_servo(), sensor, robot, detector=sensor.detect, rate=RATE, cdTo=CDTO, record=path
    )
    assert result.status == "bad_image" and result.status in rt.RUN_STATUSES
    assert "yuv422" in result.message
    assert len(result.history) == 10  # the cycles before it are kept
    assert np.any(result.history[-1].command != 0)  # it was moving...
    q = robot.robot.q.copy()
    robot.wait_until(robot.now() + 0.2)  # ...and is stopped
    np.testing.assert_array_equal(robot.robot.q, q)
    np.testing.assert_array_equal(robot.state().qdot, 0.0)
    assert len(rt.read_recording(path)[0]) == 10  # and recorded


def test_an_input_error_of_the_robot_ends_the_run_with_its_status():
    class Robot(rt.KinematicRobot):
        def state(self):
            if self.now() > 0.1:
                raise rt.InputError("missing_joint", "joint_states lacks joint 'j3'")
            return super().state()

    robot = Robot(vs.Pa10Arm(), dt=1.0 / RATE)
    sensor = ImageSensor(robot)
    result = rt.run(make_servo(), sensor, robot, detector=sensor.detect, rate=RATE)
    assert result.status == "missing_joint" and "'j3'" in result.message
    np.testing.assert_array_equal(super(Robot, robot).state().qdot, 0.0)


def test_input_error_names_only_known_statuses():
    assert set(rt.INPUT_STATUSES) <= set(rt.RUN_STATUSES)
    with pytest.raises(ValueError, match="status: unknown 'weird'"):
        rt.InputError("weird", "x")
    error = rt.InputError("bad_camera_info", "k: zero focal length")
    assert isinstance(error, ValueError) and error.status == "bad_camera_info"
    assert repr(error) == "InputError('bad_camera_info', 'bad_camera_info: k: zero focal length')"
