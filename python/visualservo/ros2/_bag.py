"""ROS 2 bags (rosbag2, MCAP storage) of the bridge's messages: a writer and a reader.

A rosbag2 bag is a directory: ``metadata.yaml`` (what ``ros2 bag info`` prints: topics, types,
counts, duration) and the storage file, here ``<name>.mcap`` (which Foxglove and ``mcap`` open
alone). Messages are stored as their CDR, the bytes ``msg.serialize()`` gives and ROS 2 writes,
so rosbags, ``ros2 bag play`` and Foxglove read them with ROS 2's definitions.

:func:`read_bag` reads a bag back. Topics whose type is not one of this package's messages are
skipped, and a storage file cut short (a crashed run) is read up to its last complete message;
both with a ``UserWarning`` that names the file.
"""

import dataclasses
import os
import struct
import warnings
from pathlib import Path

__all__ = ["BagCamera", "BagMessage", "BagWriter", "read_bag"]


def _rosbags():
    try:
        from rosbags.rosbag2 import Reader, StoragePlugin, Writer
        from rosbags.typesys import Stores, get_typestore
    except ImportError as exc:  # pragma: no cover - depends on the environment
        raise ImportError(
            "ROS 2 bags need the rosbags package: pip install 'visualservo[ros2]'"
        ) from exc
    return Reader, Writer, StoragePlugin, get_typestore(Stores.ROS2_JAZZY)


@dataclasses.dataclass(frozen=True)
class BagMessage:
    """One message of a bag.

    Attributes
    ----------
    topic : str
        ROS 2 topic name (``/joint_states``).
    t : float
        Time the message was recorded (s, the bag's log time).
    message : object
        The message, an instance of a ``visualservo.ros2`` message class.
    """

    topic: str
    t: float
    message: object


class BagWriter:
    """Writes a ROS 2 bag (rosbag2 version 9, MCAP storage) of ``visualservo.ros2`` messages.

    Parameters
    ----------
    path : str or os.PathLike
        The bag's directory, which must not exist yet.

    Examples
    --------
    >>> with BagWriter("run") as bag:  # doctest: +SKIP
    ...     bag.write("/joint_states", JointState(name=["j1"], position=[0.1]), t=0.033)
    """

    def __init__(self, path):
        _, Writer, StoragePlugin, self._typestore = _rosbags()
        self.path = Path(os.fspath(path))
        if self.path.exists():
            raise ValueError(f"path: {self.path} exists already; a bag is a new directory")
        self._writer = Writer(self.path, version=9, storage_plugin=StoragePlugin.MCAP)
        self._writer.open()
        self._connections = {}
        self.counts: dict[str, int] = {}

    def __repr__(self) -> str:
        return f"BagWriter({str(self.path)!r}, topics={self.counts})"

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def declare(self, topic: str, message_type: type) -> None:
        """Add ``topic`` of ``message_type`` to the bag now (its first write is then quick).

        Raises
        ------
        ValueError
            If ``topic`` is not a ROS 2 topic name, ``message_type`` not a message class of
            ``visualservo.ros2``, or the topic holds another type.
        """
        from ._messages import ros_type_name
        from ._transport import dds_topic_name

        if self._writer is None:
            raise ValueError("bag: closed")
        dds_topic_name(topic)
        msgtype = ros_type_name(message_type)
        key = topic if topic.startswith("/") else "/" + topic
        if key not in self._connections:
            self._connections[key] = (
                self._writer.add_connection(key, msgtype, typestore=self._typestore),
                msgtype,
            )
            self.counts[key] = 0
        elif self._connections[key][1] != msgtype:
            raise ValueError(f"topic: {key} holds {self._connections[key][1]}, not {msgtype}")

    def write(self, topic: str, message, t: float) -> None:
        """Append ``message`` on ``topic`` at time ``t`` (s, >= 0; the bag's log time).

        Raises
        ------
        ValueError
            If ``topic`` is not a ROS 2 topic name, ``t`` is negative or not finite, or the topic
            was written before with another message type.
        """
        t = float(t)
        if not (t >= 0 and t < 1e11):
            raise ValueError(f"t: expected a finite time >= 0 s, got {t}")
        self.declare(topic, type(message))
        key = topic if topic.startswith("/") else "/" + topic
        connection, _ = self._connections[key]
        self._writer.write(connection, round(t * 1e9), message.serialize())
        self.counts[key] += 1

    def close(self) -> None:
        """Write the metadata and close (idempotent)."""
        if self._writer is not None:
            self._writer.close()
            self._writer = None


def _mcap_files(path: Path) -> list[Path]:
    if path.is_file():
        return [path]
    return sorted(path.glob("*.mcap"))


def _scan_mcap(file: Path):
    """(topic, schema name, log time ns, data) of every complete message of an MCAP file, in
    file order, reading records one after the other (no index, so a file cut short reads up to
    its last complete record). Returns the messages and whether the file was complete."""
    data = file.read_bytes()
    if data[:8] != b"\x89MCAP0\r\n":
        raise ValueError(f"{file}: not an MCAP file")
    schemas, channels, out = {}, {}, []
    complete = [False]

    def string(buf, at):
        (n,) = struct.unpack_from("<I", buf, at)
        return bytes(buf[at + 4 : at + 4 + n]).decode("utf-8"), at + 4 + n

    def records(buf, at, end, top):
        while at + 9 <= end:
            op = buf[at]
            (length,) = struct.unpack_from("<Q", buf, at + 1)
            body, at = at + 9, at + 9 + length
            if op == 0x06 and body + 40 <= end:  # chunk: parse what there is of it
                compression, inner = string(buf, body + 28)
                (size,) = struct.unpack_from("<Q", buf, inner)
                if compression:
                    raise ValueError(f"{file}: compressed ({compression}) chunks are not read")
                records(buf, inner + 8, min(inner + 8 + size, end), False)
            if at > end:
                return
            if op == 0x03:
                (sid,) = struct.unpack_from("<H", buf, body)
                schemas[sid], _ = string(buf, body + 2)
            elif op == 0x04:
                cid, sid = struct.unpack_from("<HH", buf, body)
                channels[cid] = (string(buf, body + 4)[0], sid)
            elif op == 0x05:
                cid, _, log_time = struct.unpack_from("<HIQ", buf, body)
                topic, sid = channels[cid]
                out.append((topic, schemas.get(sid, ""), log_time, bytes(buf[body + 22 : at])))
            elif op == 0x02 and top:  # footer
                complete[0] = True

    records(memoryview(data), 8, len(data), True)
    return out, complete[0] and data[-8:] == b"\x89MCAP0\r\n"


def read_bag(path, topics=None):
    """The messages of a ROS 2 bag, in time order.

    Parameters
    ----------
    path : str or os.PathLike
        The bag's directory (or its ``.mcap`` file).
    topics : iterable of str, optional
        Keep only these topics.

    Returns
    -------
    list of BagMessage
        Messages of the types of ``visualservo.ros2`` (others are skipped with a warning).

    Raises
    ------
    ValueError
        If ``path`` holds no MCAP storage file.
    """
    from ._messages import MESSAGE_TYPES

    path = Path(os.fspath(path))
    files = _mcap_files(path)
    if not files:
        raise ValueError(f"path: {path} holds no .mcap file")
    wanted = None if topics is None else {t if t.startswith("/") else "/" + t for t in topics}
    out, foreign = [], set()
    for file in files:
        messages, complete = _scan_mcap(file)
        if not complete:
            warnings.warn(
                f"{file}: the file is cut short; read up to its last complete message "
                f"({len(messages)} messages)",
                UserWarning,
                stacklevel=2,
            )
        for topic, schema, log_time, raw in messages:
            if wanted is not None and topic not in wanted:
                continue
            cls = MESSAGE_TYPES.get(schema)
            if cls is None:
                foreign.add(f"{topic} ({schema})")
                continue
            out.append(BagMessage(topic, log_time * 1e-9, cls.deserialize(raw)))
    if foreign:
        warnings.warn(
            f"{path}: skipped topics of types visualservo.ros2 does not define: "
            f"{', '.join(sorted(foreign))}",
            UserWarning,
            stacklevel=2,
        )
    out.sort(key=lambda m: m.t)
    return out


class BagCamera:
    """The images of a bag as a runtime Sensor: each ``grab()`` gives the next one.

    Replays what a camera recorded (``ros2 servo --record``, ``ros2 bag record``) through a
    detector and a servo offline, in the recorded order and with the recorded stamps.

    Parameters
    ----------
    path : str or os.PathLike
        The bag (see :func:`read_bag`).
    image_topic : str, default "/camera/image_raw"
    camera_info_topic : str or None, default "/camera/camera_info"
        ``camera`` is the model of the first CameraInfo when there is one.
    rgb : bool, default True
        As in ``image_from_msg``.

    Raises
    ------
    ValueError
        If the bag holds no image on ``image_topic``.
    """

    def __init__(
        self,
        path,
        image_topic: str = "/camera/image_raw",
        camera_info_topic: str | None = "/camera/camera_info",
        *,
        rgb: bool = True,
    ):
        from ._camera_info import camera_from_camera_info

        topics = [image_topic] + ([camera_info_topic] if camera_info_topic else [])
        messages = read_bag(path, topics=topics)
        key = image_topic if image_topic.startswith("/") else "/" + image_topic
        self._images = [m.message for m in messages if m.topic == key]
        if not self._images:
            raise ValueError(f"image_topic: no {key} images in {path}")
        infos = [m.message for m in messages if m.topic != key]
        self.camera = camera_from_camera_info(infos[0]) if infos else None
        self.path = os.fspath(path)
        self._rgb = rgb
        self._next = 0

    def __repr__(self) -> str:
        return f"BagCamera({self.path!r}, images={len(self._images)}, next={self._next})"

    def __len__(self) -> int:
        return len(self._images)

    def grab(self):
        """The next image (numpy, as ``image_from_msg``) and its stamp (s); ``(None, t)`` at
        the end, t the last stamp."""
        from ._images import image_from_msg

        if self._next >= len(self._images):
            return None, self._images[-1].header.stamp.to_sec()
        msg = self._images[self._next]
        self._next += 1
        return image_from_msg(msg, rgb=self._rgb), msg.header.stamp.to_sec()
