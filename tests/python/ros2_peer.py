"""Two processes exchanging every ROS 2 message type over the loopback-only DDS configuration.

``python ros2_peer.py pair SEED`` starts ``publish SEED`` as a child and subscribes in this
process; it prints one line per type and exits 0 when every message arrived with its contents.
Both roles draw the same random messages from SEED. The test runs ``pair`` inside a network
namespace of its own (``unshare -n``) when it can.
"""

import subprocess
import sys
import time
import zlib

import numpy as np
from ros2_samples import plain, random_message
from rosbags import typesys

TOPICS = {
    "/vs_test/image": "sensor_msgs/msg/Image",
    "/vs_test/camera_info": "sensor_msgs/msg/CameraInfo",
    "/vs_test/joint_states": "sensor_msgs/msg/JointState",
    "/vs_test/command": "std_msgs/msg/Float64MultiArray",
    "/vs_test/twist": "geometry_msgs/msg/TwistStamped",
    "/tf": "tf2_msgs/msg/TFMessage",
    "/diagnostics": "diagnostic_msgs/msg/DiagnosticArray",
    "/robot_description": "std_msgs/msg/String",
}
COUNT = 3


def samples(seed):
    from visualservo.ros2 import MESSAGE_TYPES

    ts = typesys.get_typestore(typesys.Stores.ROS2_JAZZY)
    out = {}
    for topic, name in TOPICS.items():
        rng = np.random.default_rng(zlib.crc32(f"{seed} {topic}".encode()))
        lengths = [0, 3, 20000 if name == "sensor_msgs/msg/Image" else 50]
        out[topic] = [random_message(ts, name, MESSAGE_TYPES[name], rng, n)[1] for n in lengths]
    return out


def publish(seed):
    from visualservo import ros2

    ros2.use_loopback_only()
    node = ros2.Participant(0)
    messages = samples(seed)
    pubs = {t: node.publisher(t, type(ms[0]), "default") for t, ms in messages.items()}
    for pub in pubs.values():
        if not pub.wait_for_subscribers(1, timeout=20.0):
            print(f"publisher: no subscriber on {pub.topic}", flush=True)
            return 1
    time.sleep(0.3)  # the subscriber's side of the match
    for topic, ms in messages.items():
        for msg in ms:
            pubs[topic].write(msg)
    time.sleep(3.0)  # stay alive while reliable delivery completes
    return 0


def pair(seed):
    from visualservo import ros2

    ros2.use_loopback_only()
    node = ros2.Participant(0)
    expected = samples(seed)
    subs = {t: node.subscription(t, type(ms[0]), "default") for t, ms in expected.items()}
    child = subprocess.Popen([sys.executable, __file__, "publish", str(seed)])
    received = {t: [] for t in subs}
    deadline = time.monotonic() + 30.0
    while time.monotonic() < deadline and any(len(received[t]) < COUNT for t in subs):
        for topic, sub in subs.items():
            received[topic] += sub.take()
        time.sleep(0.01)
    child.wait(timeout=30)
    ok = True
    for topic, ms in expected.items():
        same = [plain(a) for a in received[topic]] == [plain(b) for b in ms]
        print(f"{topic} {TOPICS[topic]} received {len(received[topic])} equal={same}")
        ok &= same
    return 0 if ok and child.returncode == 0 else 1


if __name__ == "__main__":
    role, seed = sys.argv[1], int(sys.argv[2])
    sys.exit({"publish": publish, "pair": pair}[role](seed))
