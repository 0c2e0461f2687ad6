"""The ROS 2 messages' CDR against rosbags' serializer of the ROS 2 definitions, both ways."""

import zlib

import numpy as np
import pytest

pytest.importorskip("cyclonedds", reason="the ROS 2 bridge needs pip install 'visualservo[ros2]'")
typesys = pytest.importorskip("rosbags.typesys", reason="needs pip install 'visualservo[ros2]'")

from ros2_samples import plain, random_rosbags  # noqa: E402
from visualservo.ros2 import _messages as m  # noqa: E402

STORES = [typesys.Stores.ROS2_HUMBLE, typesys.Stores.ROS2_JAZZY]
TOP_LEVEL = [
    "sensor_msgs/msg/Image",
    "sensor_msgs/msg/CameraInfo",
    "sensor_msgs/msg/JointState",
    "std_msgs/msg/Float64MultiArray",
    "std_msgs/msg/String",
    "geometry_msgs/msg/TwistStamped",
    "tf2_msgs/msg/TFMessage",
    "diagnostic_msgs/msg/DiagnosticArray",
]


def test_type_names_are_the_mangled_ros2_ones():
    for ros_name, cls in m.MESSAGE_TYPES.items():
        pkg, kind, short = ros_name.split("/")
        assert cls.__idl_typename__ == f"{pkg}::{kind}::dds_::{short}_"
        assert m.ros_type_name(cls) == ros_name
    with pytest.raises(ValueError, match="message_type"):
        m.ros_type_name(int)


@pytest.mark.parametrize("store", STORES, ids=lambda s: s.value)
@pytest.mark.parametrize("name", TOP_LEVEL)
@pytest.mark.parametrize("length", [0, 1, 7, 5000])
def test_cdr_bytes_equal_rosbags_both_ways(store, name, length):
    ts = typesys.get_typestore(store)
    ours = m.MESSAGE_TYPES[name]
    rng = np.random.default_rng(zlib.crc32(f"{store.value} {name} {length}".encode()))
    for _ in range(3):
        theirs = random_rosbags(ts, name, rng, length)
        their_bytes = bytes(ts.serialize_cdr(theirs, name))
        assert their_bytes[:4] == b"\x00\x01\x00\x00"  # CDR little endian encapsulation
        mine = ours.deserialize(their_bytes)
        assert plain(mine) == plain(theirs)
        my_bytes = mine.serialize()
        assert my_bytes == their_bytes
        # and a message built by us is read back by rosbags with the same contents
        back = ts.deserialize_cdr(my_bytes, name)
        assert plain(back) == plain(mine)


def test_defaults_match_ros2_defaults():
    ts = typesys.get_typestore(typesys.Stores.ROS2_JAZZY)
    q = ts.deserialize_cdr(m.Quaternion().serialize(), "geometry_msgs/msg/Quaternion")
    assert (q.x, q.y, q.z, q.w) == (0.0, 0.0, 0.0, 1.0)
    ci = ts.deserialize_cdr(m.CameraInfo().serialize(), "sensor_msgs/msg/CameraInfo")
    assert ci.k.shape == (9,) and ci.p.shape == (12,) and ci.d.shape == (0,)


@pytest.mark.parametrize("seconds", [0.0, 1.5, 1234567.000000001, 1e-9, 2.9999999999])
def test_time_from_seconds(seconds):
    stamp = m.Time.from_sec(seconds)
    assert 0 <= stamp.nanosec < 1_000_000_000
    assert abs(stamp.to_sec() - seconds) <= 1e-9 * max(1.0, seconds) * 2
