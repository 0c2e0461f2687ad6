"""DDS transport of the ROS 2 bridge: names, QoS, the loopback-only configuration, two processes."""

import os
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("cyclonedds", reason="the ROS 2 bridge needs pip install 'visualservo[ros2]'")
pytest.importorskip("rosbags", reason="the ROS 2 bridge needs pip install 'visualservo[ros2]'")

from ros2_isolation import interface_names, loopback_namespace
from visualservo import ros2

HERE = Path(__file__).resolve().parent


def _env():
    env = dict(os.environ)
    root = str(Path(ros2.__file__).absolute().parents[2])  # not resolved: a dev build links
    env["PYTHONPATH"] = os.pathsep.join([root, str(HERE), env.get("PYTHONPATH", "")])
    env.pop("CYCLONEDDS_URI", None)
    return env


def _isolated(command):
    """``command`` inside a network namespace with only loopback up, where that is possible."""
    if hasattr(os, "geteuid") and os.geteuid() == 0 and shutil.which("unshare"):
        probe = subprocess.run(["unshare", "-n", "true"], capture_output=True)
        if probe.returncode == 0:
            return ["unshare", "-n", "sh", "-c", f"ip link set lo up && exec {shlex.join(command)}"]
    return command


@pytest.mark.parametrize(
    ("topic", "dds"),
    [
        ("/joint_states", "rt/joint_states"),
        ("camera/image_raw", "rt/camera/image_raw"),
        ("/tf", "rt/tf"),
    ],
)
def test_topic_names_are_mangled_as_ros2_does(topic, dds):
    assert ros2.dds_topic_name(topic) == dds


@pytest.mark.parametrize("topic", ["", "/", "//a", "/1abc", "/a b", "/a/", 3])
def test_bad_topic_names_are_refused(topic):
    with pytest.raises(ValueError, match="topic"):
        ros2.dds_topic_name(topic)


def test_qos_profiles_equal_ros2s():
    from cyclonedds.core import Policy

    default = ros2.qos_profile("default")
    assert default[Policy.Reliability].__class__ is Policy.Reliability.Reliable
    assert default[Policy.Durability] == Policy.Durability.Volatile
    assert default[Policy.History] == Policy.History.KeepLast(10)
    sensor = ros2.qos_profile("sensor_data")
    assert sensor[Policy.Reliability] == Policy.Reliability.BestEffort
    assert sensor[Policy.Durability] == Policy.Durability.Volatile
    assert sensor[Policy.History] == Policy.History.KeepLast(5)
    latched = ros2.qos_profile("latched")
    assert latched[Policy.Durability] == Policy.Durability.TransientLocal
    assert latched[Policy.History] == Policy.History.KeepLast(1)
    with pytest.raises(ValueError, match="qos"):
        ros2.qos_profile("reliable")


def test_loopback_configuration_is_in_force_before_a_participant_starts(tmp_path):
    """Cyclone's own trace of its effective configuration, written as the participant starts."""
    trace = tmp_path / "cyclone.log"
    code = f"""
import os
from visualservo import ros2
from visualservo.ros2 import _transport
assert "CYCLONEDDS_URI" not in os.environ
config = ros2.use_loopback_only({str(trace)!r})
assert os.environ["CYCLONEDDS_URI"] == config and not _transport._started
node = ros2.Participant(0)
print(repr(node))
try:
    ros2.use_loopback_only()
except RuntimeError as exc:
    print("refused:", exc)
"""
    out = subprocess.run(
        _isolated([sys.executable, "-c", code]),
        env=_env(),
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert out.returncode == 0, out.stderr
    assert "loopback_only=True" in out.stdout
    assert "refused: use_loopback_only" in out.stdout
    log = trace.read_text()
    assert "config: Domain/General/Interfaces/NetworkInterface[@name]: lo {" in log
    assert "config: Domain/General/Interfaces/NetworkInterface[@multicast]: false {" in log
    assert "config: Domain/General/AllowMulticast/#text: false {" in log
    assert "config: Domain/Discovery/Peers/Peer[@Address]: 127.0.0.1 {" in log
    assert "selected interfaces: lo (" in log  # and no other


def test_participant_arguments_are_checked():
    with pytest.raises(ValueError, match="domain_id"):
        ros2.Participant(233)
    with pytest.raises(TypeError, match="domain_id"):
        ros2.Participant(1.0)


def test_every_message_type_crosses_between_two_processes():
    out = subprocess.run(
        _isolated([sys.executable, str(HERE / "ros2_peer.py"), "pair", "7"]),
        env=_env(),
        capture_output=True,
        text=True,
        timeout=90,
    )
    assert out.returncode == 0, out.stdout + out.stderr
    assert out.stdout.count("received 3 equal=True") == 8, out.stdout


def test_in_process_dds_tests_run_where_only_loopback_exists():
    import threading

    before = interface_names()
    with loopback_namespace() as isolated:
        if not isolated:
            pytest.skip("not root: the loopback-only configuration is the only guard here")
        assert interface_names() == ["lo"]
        seen = []  # a thread started inside (as Cyclone's are) is in the namespace too
        thread = threading.Thread(target=lambda: seen.append(interface_names()))
        thread.start()
        thread.join()
        assert seen == [["lo"]]
    assert interface_names() == before
