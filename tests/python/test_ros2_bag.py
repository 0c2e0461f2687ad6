"""ROS 2 bags: written with MCAP storage, read by rosbags and by read_bag, cut short, foreign."""

import os

import numpy as np
import pytest

pytest.importorskip("cyclonedds", reason="the ROS 2 bridge needs pip install 'visualservo[ros2]'")
rosbag2 = pytest.importorskip("rosbags.rosbag2", reason="needs pip install 'visualservo[ros2]'")
typesys = pytest.importorskip("rosbags.typesys", reason="needs pip install 'visualservo[ros2]'")

from ros2_samples import plain  # noqa: E402
from visualservo import ros2  # noqa: E402

N = 30


def _run_messages():
    """What a servo run records: per cycle an image, camera info, joints, command, status, tf."""
    import visualservo as vs

    camera = vs.Camera(300.0, 290.0, 160.0, 120.0, width=320, height=240)
    rng = np.random.default_rng(0)
    for i in range(N):
        t = 0.1 + i / 30.0
        image = rng.integers(0, 256, (240, 320, 3), dtype=np.uint8)
        stamp = ros2.Time.from_sec(t)
        yield "/camera/image_raw", ros2.msg_from_image(image, "bgr8", stamp=t), t
        yield "/camera/camera_info", ros2.camera_info_from_camera(camera, stamp=t), t
        q = rng.normal(size=7)
        yield (
            "/joint_states",
            ros2.JointState(
                header=ros2.Header(stamp=stamp),
                name=[f"joint{k}" for k in range(1, 8)],
                position=list(q),
                velocity=list(q * 0.1),
            ),
            t,
        )
        yield "/velocity_controller/commands", ros2.Float64MultiArray(data=list(q * 0.01)), t
        status = ros2.DiagnosticStatus(
            level=0,
            name="visualservo",
            message="ok",
            values=[ros2.KeyValue("error_norm", repr(float(rng.uniform())))],
        )
        yield (
            "/diagnostics",
            ros2.DiagnosticArray(header=ros2.Header(stamp=stamp), status=[status]),
            t,
        )
        tf = ros2.TransformStamped(
            header=ros2.Header(stamp=stamp, frame_id="world"), child_frame_id="camera"
        )
        tf.transform.translation.x = float(i)
        yield "/tf", ros2.TFMessage(transforms=[tf]), t


def _write(path):
    written = []
    with ros2.BagWriter(path) as bag:
        for topic, msg, t in _run_messages():
            bag.write(topic, msg, t)
            written.append((topic, t, msg))
    return written


def test_bag_opens_with_rosbags_with_the_expected_topics_types_and_counts(tmp_path):
    path = tmp_path / "run"
    written = _write(path)
    assert (path / "metadata.yaml").exists() and list(path.glob("*.mcap"))
    expected_types = {
        "/camera/image_raw": "sensor_msgs/msg/Image",
        "/camera/camera_info": "sensor_msgs/msg/CameraInfo",
        "/joint_states": "sensor_msgs/msg/JointState",
        "/velocity_controller/commands": "std_msgs/msg/Float64MultiArray",
        "/diagnostics": "diagnostic_msgs/msg/DiagnosticArray",
        "/tf": "tf2_msgs/msg/TFMessage",
    }
    ts = typesys.get_typestore(typesys.Stores.ROS2_JAZZY)
    with rosbag2.Reader(path) as reader:
        assert {c.topic: c.msgtype for c in reader.connections} == expected_types
        assert {c.topic: c.msgcount for c in reader.connections} == dict.fromkeys(expected_types, N)
        assert reader.message_count == 6 * N
        assert reader.duration == round((N - 1) / 30.0 * 1e9) + 1
        theirs = [
            (c.topic, t, ts.deserialize_cdr(raw, c.msgtype)) for c, t, raw in reader.messages()
        ]
    mine = sorted(written, key=lambda w: w[1])
    assert [(a, round(b * 1e9)) for a, b, _ in mine] == [(a, b) for a, b, _ in theirs]
    assert all(plain(x[2]) == plain(y[2]) for x, y in zip(mine, theirs))


def test_read_bag_replays_what_was_written(tmp_path):
    written = _write(tmp_path / "run")
    back = ros2.read_bag(tmp_path / "run")
    assert len(back) == len(written)
    for (topic, t, msg), got in zip(sorted(written, key=lambda w: w[1]), back):
        assert got.topic == topic and abs(got.t - t) < 1e-9
        assert got.message.serialize() == msg.serialize()  # bit for bit
    joints = ros2.read_bag(tmp_path / "run", topics=["/joint_states"])
    assert len(joints) == N and all(m.topic == "/joint_states" for m in joints)


def test_a_bag_cut_short_is_read_to_its_last_complete_message(tmp_path):
    path = tmp_path / "run"
    written = sorted(_write(path), key=lambda w: w[1])
    (file,) = path.glob("*.mcap")
    data = file.read_bytes()
    file.write_bytes(data[: int(len(data) * 0.6)])
    with pytest.warns(UserWarning, match=str(file)):
        back = ros2.read_bag(path)
    assert 0 < len(back) < len(written)
    for got, (topic, _, msg) in zip(back, written):
        assert got.topic == topic and got.message.serialize() == msg.serialize()
    # everything whose bytes lie wholly before the cut is there
    assert len(back) >= len(written) * 0.55


def test_foreign_topics_are_skipped_with_a_warning(tmp_path):
    path = tmp_path / "foreign"
    ts = typesys.get_typestore(typesys.Stores.ROS2_JAZZY)
    writer = rosbag2.Writer(path, version=9, storage_plugin=rosbag2.StoragePlugin.MCAP)
    writer.open()
    imu = writer.add_connection("/imu", "sensor_msgs/msg/Imu", typestore=ts)
    joints = writer.add_connection("/joint_states", "sensor_msgs/msg/JointState", typestore=ts)
    Imu = ts.types["sensor_msgs/msg/Imu"]
    for i in range(5):
        writer.write(imu, i * 10, bytes(ts.serialize_cdr(_default(ts, Imu), "sensor_msgs/msg/Imu")))
        writer.write(
            joints, i * 10 + 1, ros2.JointState(name=["a"], position=[float(i)]).serialize()
        )
    writer.close()
    with pytest.warns(UserWarning, match=rf"{path}.*/imu \(sensor_msgs/msg/Imu\)"):
        back = ros2.read_bag(path)
    assert [m.message.position for m in back] == [[float(i)] for i in range(5)]


def _default(ts, cls):
    """A message of rosbags' class with zero contents (nested messages built the same way)."""
    fields = {}
    for name, (node, detail) in ts.fielddefs[cls.__msgtype__][1]:
        kind = int(node)
        if kind == 2:
            fields[name] = _default(ts, ts.types[detail])
        elif kind == 3:
            fields[name] = np.zeros(detail[1])
        elif kind == 4:
            fields[name] = np.zeros(0)
        else:
            fields[name] = "" if detail[0] == "string" else 0
    return cls(**fields)


def test_bad_writes_are_refused(tmp_path):
    with ros2.BagWriter(tmp_path / "b") as bag:
        with pytest.raises(ValueError, match="t: expected a finite time"):
            bag.write("/x", ros2.String("a"), -1.0)
        with pytest.raises(ValueError, match="topic"):
            bag.write("bad topic", ros2.String("a"), 0.0)
        bag.write("/x", ros2.String("a"), 0.0)
        with pytest.raises(ValueError, match="topic"):
            bag.write("/x", ros2.JointState(), 0.1)
        with pytest.raises(ValueError, match="message_type"):
            bag.write("/y", object(), 0.1)
    with pytest.raises(ValueError, match="path"):
        ros2.BagWriter(tmp_path / "b")
    with pytest.raises(ValueError, match="path"):
        ros2.read_bag(tmp_path)
    assert os.path.isdir(tmp_path / "b")


def test_bag_camera_replays_the_recorded_images_in_order(tmp_path):
    import visualservo as vs

    written = _write(tmp_path / "run")
    sensor = ros2.BagCamera(tmp_path / "run", rgb=False)
    assert len(sensor) == N
    np.testing.assert_array_equal(
        sensor.camera.K, vs.Camera(300.0, 290.0, 160.0, 120.0, width=320, height=240).K
    )
    images = [(msg, t) for topic, t, msg in written if topic == "/camera/image_raw"]
    for msg, t in images:
        frame, stamp = sensor.grab()
        np.testing.assert_array_equal(frame, ros2.image_from_msg(msg, rgb=False))
        assert stamp == pytest.approx(t, abs=1e-9)
    assert sensor.grab()[0] is None
    with pytest.raises(ValueError, match="image_topic"):
        ros2.BagCamera(tmp_path / "run", "/nothing")
