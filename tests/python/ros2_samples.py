"""Random ROS 2 messages from rosbags' definitions, and a plain form to compare contents.

Shared by the ROS 2 tests and their peer process (ros2_peer.py).
"""

import dataclasses

import numpy as np

UNICODE = ["", "camera_optical_frame", "kamera_é", "相机", "🤖/tool0", "a" * 300]
INT_RANGE = {
    "int8": (-128, 127),
    "uint8": (0, 255),
    # ROS 2's `byte` is an octet; rosbags packs it as a signed char, so both agree on 0..127
    # (the diagnostic levels are 0..3).
    "byte": (0, 127),
    "int32": (-(2**31), 2**31 - 1),
    "uint32": (0, 2**32 - 1),
}


def random_rosbags(ts, name, rng, length):
    """A rosbags message of type ``name`` with random contents read from rosbags' definitions."""
    fields = {}
    for field_name, (node, detail) in ts.fielddefs[name][1]:
        fields[field_name] = random_value(ts, node, detail, rng, length)
    return ts.types[name](**fields)


def random_value(ts, node, detail, rng, length):
    kind = int(node)  # rosbags' Nodetype: 1 base, 2 message, 3 array, 4 sequence
    if kind == 1:  # base
        base = detail[0]
        if base == "string":
            return str(rng.choice(UNICODE))
        if base == "bool":
            return bool(rng.integers(2))
        if base in ("float64", "float32"):
            return float(rng.normal() * 10.0 ** rng.integers(-5, 6))
        lo, hi = INT_RANGE[base]
        return int(rng.integers(lo, hi, endpoint=True))
    if kind == 2:  # a nested message
        return random_rosbags(ts, detail, rng, length)
    (sub_node, sub_detail), count = detail
    n = count if kind == 3 else length
    if int(sub_node) == 1 and sub_detail[0] != "string":
        base = sub_detail[0]
        if base in ("float64", "float32"):
            return rng.normal(size=n) * 1e3
        lo, hi = INT_RANGE[base]
        return rng.integers(lo, hi, size=n, endpoint=True).astype(base.replace("byte", "uint8"))
    if int(sub_node) == 2:  # a sequence of messages: long ones are the primitives' business
        n = min(n, 40)
    return [random_value(ts, sub_node, sub_detail, rng, min(length, 5)) for _ in range(n)]


def plain(value):
    """Nested lists and dicts of a message (ours or rosbags'), for comparing contents."""
    if isinstance(value, (bytes, bytearray)):
        return [int(b) for b in value]
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, (list, tuple)):
        return [plain(v) for v in value]
    if dataclasses.is_dataclass(value):
        # ROS field names are lower case; rosbags adds the constants (upper case) and __msgtype__
        names = [f.name for f in dataclasses.fields(value) if f.name[0].islower()]
        return {k: plain(getattr(value, k)) for k in names}
    return value


def random_message(ts, name, message_type, rng, length):
    """A random rosbags message and ours of the same contents (read from rosbags' CDR)."""
    theirs = random_rosbags(ts, name, rng, length)
    return theirs, message_type.deserialize(bytes(ts.serialize_cdr(theirs, name)))
