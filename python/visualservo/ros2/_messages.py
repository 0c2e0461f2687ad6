"""ROS 2 messages as Cyclone DDS types, under the names a ROS 2 node uses on the wire.

ROS 2 (rmw_cyclonedds, rmw_fastrtps) maps a message ``pkg/msg/Type`` to the DDS type
``pkg::msg::dds_::Type_`` and a topic ``/name`` to the DDS topic ``rt/name``. The fields, their
order and their IDL types below follow the ROS 2 message definitions (Humble to Jazzy, which agree
on every type here), so that the plain CDR (XCDR1, little endian) of a sample is the same byte
string a ROS 2 node writes: ``msg.serialize()`` returns it with its 4-byte encapsulation header
(``00 01 00 00``), which is also what ``rosbags`` and ROS 2 bags store, and
``Type.deserialize(data)`` reads it back.

The annotations are evaluated eagerly (no ``from __future__ import annotations``): Cyclone DDS
reads them as IDL types when it builds a type's serializer.

``uint8[]`` fields (``Image.data``) are declared ``sequence<uint8>`` (the type Cyclone announces
in discovery, as ROS 2 does) but read and written as ``bytes`` (:func:`_as_octets`): the same CDR,
a uint32 length then the octets, without a Python integer per byte.
"""

import struct
from dataclasses import dataclass, field

try:
    from cyclonedds.idl import IdlStruct
    from cyclonedds.idl import types as t
    from cyclonedds.idl._support import Endianness
except ImportError as exc:  # pragma: no cover - depends on the environment
    raise ImportError(
        "visualservo.ros2 needs Cyclone DDS's Python binding: pip install 'visualservo[ros2]'"
    ) from exc

__all__ = [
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
]


def _dds(ros_type: str) -> str:
    """``pkg/msg/Type`` -> ``pkg::msg::dds_::Type_`` (ROS 2's DDS type name)."""
    pkg, kind, name = ros_type.split("/")
    return f"{pkg}::{kind}::dds_::{name}_"


@dataclass
class Time(IdlStruct, typename=_dds("builtin_interfaces/msg/Time")):
    """``builtin_interfaces/msg/Time``: seconds and nanoseconds since the clock's epoch."""

    sec: t.int32 = 0
    nanosec: t.uint32 = 0

    @classmethod
    def from_sec(cls, seconds: float) -> "Time":
        """The stamp of a time in seconds (float), nanoseconds rounded, kept in [0, 1e9)."""
        total = round(float(seconds) * 1e9)
        sec, nanosec = divmod(total, 1_000_000_000)
        return cls(sec=int(sec), nanosec=int(nanosec))

    def to_sec(self) -> float:
        """The stamp in seconds (float)."""
        return self.sec + self.nanosec * 1e-9


@dataclass
class Header(IdlStruct, typename=_dds("std_msgs/msg/Header")):
    """``std_msgs/msg/Header``: the stamp and the frame the data is expressed in."""

    stamp: Time = field(default_factory=Time)
    frame_id: str = ""


@dataclass
class String(IdlStruct, typename=_dds("std_msgs/msg/String")):
    """``std_msgs/msg/String`` (the URDF on ``/robot_description``)."""

    data: str = ""


@dataclass
class Image(IdlStruct, typename=_dds("sensor_msgs/msg/Image")):
    """``sensor_msgs/msg/Image``: ``step`` bytes a row, ``height`` rows in ``data``."""

    header: Header = field(default_factory=Header)
    height: t.uint32 = 0
    width: t.uint32 = 0
    encoding: str = ""
    is_bigendian: t.uint8 = 0
    step: t.uint32 = 0
    data: t.sequence[t.uint8] = b""


@dataclass
class RegionOfInterest(IdlStruct, typename=_dds("sensor_msgs/msg/RegionOfInterest")):
    """``sensor_msgs/msg/RegionOfInterest`` (all zero: the full image)."""

    x_offset: t.uint32 = 0
    y_offset: t.uint32 = 0
    height: t.uint32 = 0
    width: t.uint32 = 0
    do_rectify: bool = False


def _zeros(n: int):
    return field(default_factory=lambda: [0.0] * n)


@dataclass
class CameraInfo(IdlStruct, typename=_dds("sensor_msgs/msg/CameraInfo")):
    """``sensor_msgs/msg/CameraInfo``: K (3x3), R (3x3), P (3x4) row-major, distortion d."""

    header: Header = field(default_factory=Header)
    height: t.uint32 = 0
    width: t.uint32 = 0
    distortion_model: str = ""
    d: t.sequence[t.float64] = field(default_factory=list)
    k: t.array[t.float64, 9] = _zeros(9)
    r: t.array[t.float64, 9] = _zeros(9)
    p: t.array[t.float64, 12] = _zeros(12)
    binning_x: t.uint32 = 0
    binning_y: t.uint32 = 0
    roi: RegionOfInterest = field(default_factory=RegionOfInterest)


@dataclass
class JointState(IdlStruct, typename=_dds("sensor_msgs/msg/JointState")):
    """``sensor_msgs/msg/JointState``: per joint name, position (rad or m), velocity, effort."""

    header: Header = field(default_factory=Header)
    name: t.sequence[str] = field(default_factory=list)
    position: t.sequence[t.float64] = field(default_factory=list)
    velocity: t.sequence[t.float64] = field(default_factory=list)
    effort: t.sequence[t.float64] = field(default_factory=list)


@dataclass
class MultiArrayDimension(IdlStruct, typename=_dds("std_msgs/msg/MultiArrayDimension")):
    """``std_msgs/msg/MultiArrayDimension``: label, size and stride of one dimension."""

    label: str = ""
    size: t.uint32 = 0
    stride: t.uint32 = 0


@dataclass
class MultiArrayLayout(IdlStruct, typename=_dds("std_msgs/msg/MultiArrayLayout")):
    """``std_msgs/msg/MultiArrayLayout``: the dimensions and the offset of the first element."""

    dim: t.sequence[MultiArrayDimension] = field(default_factory=list)
    data_offset: t.uint32 = 0


@dataclass
class Float64MultiArray(IdlStruct, typename=_dds("std_msgs/msg/Float64MultiArray")):
    """``std_msgs/msg/Float64MultiArray``: the command of ros2_control's group controllers."""

    layout: MultiArrayLayout = field(default_factory=MultiArrayLayout)
    data: t.sequence[t.float64] = field(default_factory=list)


@dataclass
class Vector3(IdlStruct, typename=_dds("geometry_msgs/msg/Vector3")):
    """``geometry_msgs/msg/Vector3``."""

    x: t.float64 = 0.0
    y: t.float64 = 0.0
    z: t.float64 = 0.0


@dataclass
class Quaternion(IdlStruct, typename=_dds("geometry_msgs/msg/Quaternion")):
    """``geometry_msgs/msg/Quaternion`` (x, y, z, w), identity by default as in ROS 2."""

    x: t.float64 = 0.0
    y: t.float64 = 0.0
    z: t.float64 = 0.0
    w: t.float64 = 1.0


@dataclass
class Twist(IdlStruct, typename=_dds("geometry_msgs/msg/Twist")):
    """``geometry_msgs/msg/Twist``: linear (m/s) and angular (rad/s) velocity."""

    linear: Vector3 = field(default_factory=Vector3)
    angular: Vector3 = field(default_factory=Vector3)


@dataclass
class TwistStamped(IdlStruct, typename=_dds("geometry_msgs/msg/TwistStamped")):
    """``geometry_msgs/msg/TwistStamped``: a twist in ``header.frame_id`` (MoveIt Servo's input)."""

    header: Header = field(default_factory=Header)
    twist: Twist = field(default_factory=Twist)


@dataclass
class Transform(IdlStruct, typename=_dds("geometry_msgs/msg/Transform")):
    """``geometry_msgs/msg/Transform``: translation (m) and rotation of the child in the parent."""

    translation: Vector3 = field(default_factory=Vector3)
    rotation: Quaternion = field(default_factory=Quaternion)


@dataclass
class TransformStamped(IdlStruct, typename=_dds("geometry_msgs/msg/TransformStamped")):
    """``geometry_msgs/msg/TransformStamped``: pose of ``child_frame_id`` in ``header.frame_id``."""

    header: Header = field(default_factory=Header)
    child_frame_id: str = ""
    transform: Transform = field(default_factory=Transform)


@dataclass
class TFMessage(IdlStruct, typename=_dds("tf2_msgs/msg/TFMessage")):
    """``tf2_msgs/msg/TFMessage`` (the ``/tf`` topic)."""

    transforms: t.sequence[TransformStamped] = field(default_factory=list)


@dataclass
class KeyValue(IdlStruct, typename=_dds("diagnostic_msgs/msg/KeyValue")):
    """``diagnostic_msgs/msg/KeyValue``."""

    key: str = ""
    value: str = ""


@dataclass
class DiagnosticStatus(IdlStruct, typename=_dds("diagnostic_msgs/msg/DiagnosticStatus")):
    """``diagnostic_msgs/msg/DiagnosticStatus``: level OK=0, WARN=1, ERROR=2, STALE=3."""

    level: t.uint8 = 0  # ROS 2 `byte` is an octet: the same CDR as uint8
    name: str = ""
    message: str = ""
    hardware_id: str = ""
    values: t.sequence[KeyValue] = field(default_factory=list)


@dataclass
class DiagnosticArray(IdlStruct, typename=_dds("diagnostic_msgs/msg/DiagnosticArray")):
    """``diagnostic_msgs/msg/DiagnosticArray``: the servo's status (see ``visualservo.ros2``)."""

    header: Header = field(default_factory=Header)
    status: t.sequence[DiagnosticStatus] = field(default_factory=list)


def _as_octets(cls, name: str) -> None:
    """Read and write the ``sequence<uint8>`` member ``name`` of ``cls`` as ``bytes``.

    Cyclone's Python binding serializes a sequence of uint8 one integer at a time (about 0.2 s
    for a 640 x 480 rgb8 image); its machine for ``bytes`` writes the same CDR in one copy. A
    binding whose internals differ keeps its own machine: the contents are the same, as a list.
    """
    from cyclonedds.idl._machinery import BytesMachine, StructMachine

    idl = cls.__idl__
    idl.populate()
    for machine in (idl.v1_machine, idl.v2_machine):
        if isinstance(machine, StructMachine) and name in machine.members_machines:
            machine.members_machines[name] = BytesMachine()


_as_octets(Image, "data")

_CDR_LE = b"\x00\x01\x00\x00"  # XCDR1, little endian: what ROS 2 writes


def _cdr_string(text: str) -> bytes:
    """A CDR string at a 4-aligned offset: uint32 length (with the NUL), the UTF-8, the NUL."""
    raw = text.encode("utf-8") + b"\0"
    return struct.pack("<I", len(raw)) + raw


def _image_serialize(self, buffer=None, endianness=None, use_version_2=None) -> bytes:
    """The CDR of an Image in one copy of its pixels (the generic machine makes five).

    The byte string is the generic machine's (and ROS 2's): the header's stamp and frame_id,
    height, width, encoding, is_bigendian, step, then data's length and octets, each field at
    its CDR alignment from the start of the payload. Other endiannesses, XCDR2 and a given
    buffer go to the generic machine.
    """
    if buffer is not None or use_version_2 or endianness not in (None, Endianness.Little):
        return IdlStruct.serialize(self, buffer, endianness, use_version_2)
    head = [
        struct.pack("<iI", self.header.stamp.sec, self.header.stamp.nanosec),
        _cdr_string(self.header.frame_id),
    ]
    at = sum(len(b) for b in head)
    head.append(b"\0" * (-at % 4))
    head.append(struct.pack("<II", self.height, self.width))
    head.append(_cdr_string(self.encoding))
    head.append(struct.pack("<B", self.is_bigendian))  # an octet: no alignment
    at = sum(len(b) for b in head)
    head.append(b"\0" * (-at % 4))
    data = self.data if isinstance(self.data, (bytes, bytearray, memoryview)) else bytes(self.data)
    head.append(struct.pack("<II", self.step, len(data)))
    return b"".join([_CDR_LE, *head, data])


def _image_deserialize(cls, data, has_header: bool = True, use_version_2=None):
    """An Image of its CDR (little endian XCDR1) with one copy of the pixels; other encodings go
    to the generic machine."""
    if not has_header or use_version_2 or bytes(data[:4]) != _CDR_LE:
        return IdlStruct.deserialize.__func__(cls, data, has_header, use_version_2)
    view = memoryview(data)[4:]

    def string(at):
        at += -at % 4
        (n,) = struct.unpack_from("<I", view, at)
        if n == 0 or at + 4 + n > len(view):
            raise ValueError("Image: a string runs past the data")
        return bytes(view[at + 4 : at + 3 + n]).decode("utf-8"), at + 4 + n

    sec, nanosec = struct.unpack_from("<iI", view, 0)
    frame_id, at = string(8)
    at += -at % 4
    height, width = struct.unpack_from("<II", view, at)
    encoding, at = string(at + 8)
    (is_bigendian,) = struct.unpack_from("<B", view, at)
    at += 1
    at += -at % 4
    step, n = struct.unpack_from("<II", view, at)
    at += 8
    if at + n > len(view):
        raise ValueError(f"Image: data of {n} bytes runs past the message")
    return cls(
        header=Header(stamp=Time(sec=sec, nanosec=nanosec), frame_id=frame_id),
        height=height,
        width=width,
        encoding=encoding,
        is_bigendian=is_bigendian,
        step=step,
        data=bytes(view[at : at + n]),
    )


Image.serialize = _image_serialize
Image.deserialize = classmethod(_image_deserialize)

#: ROS 2 type name (``pkg/msg/Type``) of every message class above.
MESSAGE_TYPES: dict[str, type] = {
    "builtin_interfaces/msg/Time": Time,
    "std_msgs/msg/Header": Header,
    "std_msgs/msg/String": String,
    "sensor_msgs/msg/Image": Image,
    "sensor_msgs/msg/RegionOfInterest": RegionOfInterest,
    "sensor_msgs/msg/CameraInfo": CameraInfo,
    "sensor_msgs/msg/JointState": JointState,
    "std_msgs/msg/MultiArrayDimension": MultiArrayDimension,
    "std_msgs/msg/MultiArrayLayout": MultiArrayLayout,
    "std_msgs/msg/Float64MultiArray": Float64MultiArray,
    "geometry_msgs/msg/Vector3": Vector3,
    "geometry_msgs/msg/Quaternion": Quaternion,
    "geometry_msgs/msg/Twist": Twist,
    "geometry_msgs/msg/TwistStamped": TwistStamped,
    "geometry_msgs/msg/Transform": Transform,
    "geometry_msgs/msg/TransformStamped": TransformStamped,
    "tf2_msgs/msg/TFMessage": TFMessage,
    "diagnostic_msgs/msg/KeyValue": KeyValue,
    "diagnostic_msgs/msg/DiagnosticStatus": DiagnosticStatus,
    "diagnostic_msgs/msg/DiagnosticArray": DiagnosticArray,
}

_ROS_NAME = {cls: name for name, cls in MESSAGE_TYPES.items()}


def ros_type_name(message_type: type) -> str:
    """The ROS 2 name ``pkg/msg/Type`` of one of the message classes here.

    Raises
    ------
    ValueError
        If ``message_type`` is not one of them.
    """
    try:
        return _ROS_NAME[message_type]
    except (KeyError, TypeError):
        raise ValueError(
            f"message_type: {message_type!r} is not a visualservo.ros2 message"
        ) from None
