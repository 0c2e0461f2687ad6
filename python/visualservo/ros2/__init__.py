"""ROS 2 without a ROS install: ROS 2 messages over Cyclone DDS, ROS 2 bags, Rerun recordings.

ROS 2 is DDS on the wire: this package speaks it with Cyclone DDS's Python binding (the extra
``pip install 'visualservo[ros2]'``), with ROS 2's type and topic names and QoS profiles, so a
ROS 2 camera driver, ``robot_state_publisher`` or a ros2_control velocity controller exchange
messages with it as with any ROS 2 node (docs/ros2.md).

The parts, each in its own private module and imported when first used:

- messages (``Image``, ``CameraInfo``, ``JointState``, ``Float64MultiArray``, ``TwistStamped``,
  ``TFMessage``, ``DiagnosticArray``, ...), their CDR equal to ROS 2's;
- ``qos_profile`` (``"default"``, ``"sensor_data"``, ``"latched"``);
- ``Participant`` / ``Publisher`` / ``Subscription`` and ``use_loopback_only``;
  ``reuse_freed_memory`` (the heap setting that takes page faults out of image latency);
- ``camera_from_camera_info`` / ``camera_info_from_camera`` and ``image_from_msg`` /
  ``msg_from_image``;
- ``UrdfChain`` (serial chains of a URDF: forward kinematics and Jacobians) and ``arm_urdf``;
- ``BagWriter`` / ``read_bag`` / ``BagCamera`` (ROS 2 bags, MCAP storage) and ``RerunSink``;
- ``Ros2Camera`` (a runtime Sensor), ``Ros2Robot`` (a runtime Robot), ``Ros2Clock``.

The nodes ``visualservo ros2 servo`` and ``visualservo ros2 sim-robot`` are in ``_node``.
"""

import importlib

_LAZY = {
    "_messages": [
        "CameraInfo",
        "DiagnosticArray",
        "DiagnosticStatus",
        "Float64MultiArray",
        "Header",
        "Image",
        "JointState",
        "KeyValue",
        "MESSAGE_TYPES",
        "MultiArrayDimension",
        "MultiArrayLayout",
        "Quaternion",
        "RegionOfInterest",
        "String",
        "TFMessage",
        "Time",
        "Transform",
        "TransformStamped",
        "Twist",
        "TwistStamped",
        "Vector3",
        "ros_type_name",
    ],
    "_qos": ["PROFILES", "qos_profile"],
    "_camera_info": ["camera_from_camera_info", "camera_info_from_camera"],
    "_images": ["ENCODINGS", "image_from_msg", "msg_from_image"],
    "_urdf": ["UrdfChain", "arm_urdf", "rpy_from_matrix"],
    "_bag": ["BagCamera", "BagMessage", "BagWriter", "read_bag"],
    "_rerun_sink": ["RerunSink"],
    "_memory": ["reuse_freed_memory"],
    "_devices": ["Ros2Camera", "Ros2Clock", "Ros2InputError", "Ros2Robot"],
    "_transport": [
        "LOOPBACK_CONFIG",
        "Participant",
        "Publisher",
        "Subscription",
        "dds_topic_name",
        "loopback_config",
        "use_loopback_only",
    ],
}
_WHERE = {name: module for module, names in _LAZY.items() for name in names}

__all__ = sorted(_WHERE)


def __getattr__(name):
    module = _WHERE.get(name)
    if module is None:
        raise AttributeError(f"module 'visualservo.ros2' has no attribute {name!r}")
    value = getattr(importlib.import_module(f"{__name__}.{module}"), name)
    globals()[name] = value
    return value


def __dir__():
    return sorted(set(globals()) | set(__all__))
