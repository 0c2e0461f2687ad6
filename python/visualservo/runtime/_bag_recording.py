"""Every cycle of a run in a ROS 2 bag (rosbag2, MCAP storage), and the cycles read back.

``run(..., record="run.mcap")`` writes the bag directory ``run/`` (``metadata.yaml``, what
``ros2 bag info run`` prints, and ``run/run.mcap``, which Foxglove opens alone) through
``visualservo.ros2.BagWriter``. The topics, each message logged at the cycle's time:

- ``/camera/image_raw`` (sensor_msgs/Image) and ``/camera/camera_info`` (sensor_msgs/CameraInfo):
  the frame, when the sensor gives an image, and the sensor's camera model with it;
- ``/joint_states`` (sensor_msgs/JointState): q and the measured qdot of every cycle;
- ``/visualservo/joint_command`` (std_msgs/Float64MultiArray, joint velocities) or
  ``/visualservo/twist_command`` (geometry_msgs/TwistStamped, the end effector's twist in e):
  what was sent, zeros for the stop;
- ``/visualservo/features`` (std_msgs/Float64MultiArray): the measurement fed to the servo, one
  layout dimension per array labelled ``kind/name/shape``;
- ``/visualservo/status`` (diagnostic_msgs/DiagnosticArray): status, ||e|| and the cycle;
- ``/tf`` (tf2_msgs/TFMessage): ``base`` -> ``end_effector`` (bTe) and, when the run knows the
  truth (a simulator), ``camera_optical_frame`` -> ``target`` (the true cTo);
- ``/visualservo/cycle`` (std_msgs/Float64MultiArray): the rest of the cycle as float64 values
  (time, stamp, scale, bTe, eJe, the servo's outputs), labelled, so that ``replay`` feeds a
  fresh servo the very same bits (a ROS stamp keeps nanoseconds, not a double's bits);
- ``/visualservo/run`` (std_msgs/String, JSON): the run's settings first, its summary last.
"""

from __future__ import annotations

import json
import math
import os
from pathlib import Path

import numpy as np

from ._result import Cycle

__all__ = ["BagRecorder", "bag_directory", "read_bag_recording"]

_FORMAT = 1
_CYCLE_FIELDS = ("index", "t", "stamp", "scale", "bTe", "eJe", "error", "twist", "twist_e", "qdot")
TOPICS = {
    "image": "/camera/image_raw",
    "camera_info": "/camera/camera_info",
    "joint_states": "/joint_states",
    "joint": "/visualservo/joint_command",
    "twist": "/visualservo/twist_command",
    "features": "/visualservo/features",
    "status": "/visualservo/status",
    "tf": "/tf",
    "cycle": "/visualservo/cycle",
    "run": "/visualservo/run",
}


def _ros2():
    try:
        from .. import ros2
        from ..ros2 import _messages  # noqa: F401  (Cyclone DDS and its types, or the extra)
        from ..ros2._bag import _rosbags

        _rosbags()
    except ImportError as error:
        raise ImportError(
            f"record/replay of a '.mcap' ROS 2 bag needs the ros2 extra: "
            f"pip install 'visualservo[ros2]' ({error})"
        ) from None
    return ros2


def bag_directory(path) -> Path:
    """The bag directory of ``record="dir/run.mcap"``: ``dir/run`` (holding ``run.mcap``)."""
    path = Path(os.fspath(path))
    return path.with_suffix("") if path.suffix == ".mcap" else path


def _layout(ros2, fields):
    """A Float64MultiArray of labelled fields [(label, array)]: one dimension each."""
    dims, data = [], []
    for label, value in fields:
        a = np.asarray(value, dtype=np.float64).ravel()
        dims.append(ros2.MultiArrayDimension(label=label, size=a.size, stride=a.size))
        data.append(a)
    flat = np.concatenate(data) if data else np.zeros(0)
    return ros2.Float64MultiArray(
        layout=ros2.MultiArrayLayout(dim=dims, data_offset=0), data=flat.tolist()
    )


def _fields(message) -> dict:
    """{label: float64 array} of a message written by ``_layout``."""
    out, at = {}, 0
    data = np.asarray(message.data, dtype=np.float64)
    for dim in message.layout.dim:
        out[dim.label] = data[at : at + dim.size]
        at += dim.size
    if at != data.size:
        raise ValueError("layout does not cover the data")
    return out


def _encode_measurement(measurement):
    if isinstance(measurement, dict):
        kind, items = "dict", list(measurement.items())
    elif isinstance(measurement, tuple):
        kind, items = "tuple", [(str(i), a) for i, a in enumerate(measurement)]
    else:
        kind, items = "array", [("measurement", measurement)]
    fields = []
    for name, a in items:
        a = np.asarray(a, dtype=np.float64)
        fields.append((f"{kind}/{name}/{'x'.join(str(d) for d in a.shape)}", a))
    return fields


def _decode_measurement(message):
    kind, names, arrays = None, [], []
    for label, values in _fields(message).items():
        kind, name, shape = label.split("/")
        dims = [int(d) for d in shape.split("x")] if shape else []
        arrays.append(values.reshape(dims))
        names.append(name)
    if kind == "dict":
        return dict(zip(names, arrays))
    if kind == "tuple":
        return tuple(arrays)
    if kind == "array" and len(arrays) == 1:
        return arrays[0]
    raise ValueError(f"unknown measurement kind {kind!r}")


def _transform(ros2, aTb, frame_id, child, stamp):
    from ..sim.mujoco._mjcf import quaternion

    w, x, y, z = (float(v) for v in quaternion(aTb[:3, :3]))
    transform = ros2.Transform(
        translation=ros2.Vector3(*(float(v) for v in aTb[:3, 3])),
        rotation=ros2.Quaternion(x, y, z, w),
    )
    header = ros2.Header(stamp=ros2.Time.from_sec(stamp), frame_id=frame_id)
    return ros2.TransformStamped(header, child, transform)


def _is_image(frame) -> bool:
    return (
        isinstance(frame, np.ndarray)
        and frame.dtype in (np.uint8, np.uint16)
        and (
            frame.ndim == 2 or (frame.ndim == 3 and frame.shape[2] == 3 and frame.dtype == np.uint8)
        )
    )


class BagRecorder:
    """Writes the cycles of a run to a ROS 2 bag (``run(..., record="run.mcap")``).

    Parameters
    ----------
    path : str or os.PathLike
        ``dir/run.mcap``: the bag directory ``dir/run`` (it must not exist) with ``run.mcap``.
    servo : Servo
        The run's servo (its scheme goes in the settings).
    rate : float
        The loop rate (Hz).
    joint_space : bool
    configuration : str
    camera : Camera, optional
        The sensor's camera model, written as the CameraInfo of every image.
    joint_names : sequence of str, optional
        The names in ``/joint_states``; default ``joint_1`` ... ``joint_n``.
    """

    def __init__(
        self, path, *, servo, rate, joint_space, configuration, camera=None, joint_names=None
    ):
        if not isinstance(path, (str, os.PathLike)):
            raise TypeError(f"record: expected a path, got {type(path).__name__}")
        self._ros2 = ros2 = _ros2()
        self.path = bag_directory(path)
        try:
            self._bag = ros2.BagWriter(self.path)
        except ValueError as error:
            raise ValueError(f"record: {error}") from None
        self.camera = camera
        self.joint_names = None if joint_names is None else [str(n) for n in joint_names]
        self._joint_space = bool(joint_space)
        settings = {
            "format": _FORMAT,
            "scheme": servo.scheme,
            "rate": rate,
            "joint_space": bool(joint_space),
            "configuration": configuration,
        }
        self._bag.write(TOPICS["run"], ros2.String(json.dumps({"settings": settings})), 0.0)
        self._t = 0.0

    def __repr__(self) -> str:
        return f"BagRecorder('{self.path}')"

    def append(self, cycle: Cycle, frame=None, frame_stamp=None) -> None:
        """Write one cycle (and the frame it grabbed, when it is an image)."""
        ros2, bag = self._ros2, self._bag
        t = max(float(cycle.t), 0.0)
        self._t = t
        stamp = t if frame_stamp is None or not math.isfinite(frame_stamp) else frame_stamp
        stamp = max(float(stamp), 0.0)
        header = ros2.Header(stamp=ros2.Time.from_sec(t))
        if _is_image(frame):
            bag.write(
                TOPICS["image"],
                ros2.msg_from_image(frame, stamp=stamp, frame_id="camera_optical_frame"),
                t,
            )
            if self.camera is not None:
                info = ros2.camera_info_from_camera(
                    self.camera, stamp=stamp, frame_id="camera_optical_frame"
                )
                bag.write(TOPICS["camera_info"], info, t)
        n = len(cycle.q)
        names = self.joint_names or [f"joint_{i + 1}" for i in range(n)]
        bag.write(
            TOPICS["joint_states"],
            ros2.JointState(
                header=header,
                name=names,
                position=np.asarray(cycle.q, dtype=np.float64).tolist(),
                velocity=np.asarray(cycle.qdot_measured, dtype=np.float64).tolist(),
            ),
            t,
        )
        kind = cycle.command_kind
        if kind == "stop":
            kind = "joint" if self._joint_space else "twist"
        command = np.asarray(cycle.command, dtype=np.float64)
        if kind == "joint":
            bag.write(TOPICS["joint"], _layout(ros2, [("qdot", command)]), t)
        else:
            v = [float(x) for x in command]
            twist = ros2.Twist(linear=ros2.Vector3(*v[:3]), angular=ros2.Vector3(*v[3:]))
            bag.write(
                TOPICS["twist"],
                ros2.TwistStamped(
                    header=ros2.Header(stamp=header.stamp, frame_id="end_effector"), twist=twist
                ),
                t,
            )
        if cycle.measurement is not None:
            bag.write(TOPICS["features"], _layout(ros2, _encode_measurement(cycle.measurement)), t)
        norm = "" if cycle.error is None else repr(float(np.linalg.norm(cycle.error)))
        level = 0 if cycle.status in ("ok", "converged", "no_frame") else 2
        diagnostic = ros2.DiagnosticStatus(
            level=level,
            name="visualservo",
            message=cycle.status,
            values=[
                ros2.KeyValue("status", cycle.status),
                ros2.KeyValue("error_norm", norm),
                ros2.KeyValue("iteration", str(cycle.index)),
                ros2.KeyValue("command_kind", cycle.command_kind),
            ],
        )
        bag.write(TOPICS["status"], ros2.DiagnosticArray(header=header, status=[diagnostic]), t)
        transforms = [_transform(ros2, cycle.bTe, "base", "end_effector", t)]
        if cycle.true_cTo is not None:
            transforms.append(_transform(ros2, cycle.true_cTo, "camera_optical_frame", "target", t))
        bag.write(TOPICS["tf"], ros2.TFMessage(transforms=transforms), t)
        values = {
            "index": cycle.index,
            "t": cycle.t,
            "stamp": math.nan if cycle.stamp is None else cycle.stamp,
            "scale": cycle.scale,
            "bTe": cycle.bTe,
            "eJe": cycle.eJe,
        }
        for name in ("error", "twist", "twist_e", "qdot", "true_cTo"):
            value = getattr(cycle, name)
            if value is not None:
                values[name] = value
        fields = [(name, value) for name, value in values.items()]
        fields.append((f"status:{cycle.status}", np.zeros(0)))
        fields.append((f"command_kind:{cycle.command_kind}", np.zeros(0)))
        bag.write(TOPICS["cycle"], _layout(ros2, fields), t)

    def close(self, *, status, message="", metrics=None) -> None:
        """Write the run's summary and the bag's metadata."""
        try:
            summary = {"status": status, "message": message, "metrics": metrics or {}}
            self._bag.write(
                TOPICS["run"],
                self._ros2.String(json.dumps({"summary": summary}, default=float)),
                self._t,
            )
        finally:
            self._bag.close()


def read_bag_recording(path) -> tuple[list[Cycle], dict]:
    """The cycles and settings of a bag written by ``run(..., record="run.mcap")``.

    Parameters
    ----------
    path : str or os.PathLike
        ``run.mcap`` as given to ``run`` (or the bag directory, or its storage file).

    Returns
    -------
    cycles : list of Cycle
    settings : dict
        scheme, rate, joint_space, configuration, and 'summary' when the run closed the bag.

    Raises
    ------
    ValueError
        ``path`` is not such a bag, naming it.
    """
    ros2 = _ros2()
    name = os.fspath(path)
    candidate = Path(name)
    if not candidate.exists():
        candidate = bag_directory(candidate)
    if not candidate.exists():
        raise ValueError(f"path: '{name}' does not exist (nor its bag directory '{candidate}')")
    try:
        messages = ros2.read_bag(candidate)
    except ValueError as error:
        raise ValueError(f"path: '{name}' is not a readable ROS 2 bag ({error})") from None
    settings, summary, cycles = None, None, []
    by_topic: dict[str, list] = {}
    for m in messages:
        by_topic.setdefault(m.topic, []).append(m.message)
    for m in by_topic.get(TOPICS["run"], []):
        try:
            content = json.loads(m.data)
        except ValueError:
            raise ValueError(f"path: '{name}' has damaged run settings") from None
        settings = content.get("settings", settings)
        summary = content.get("summary", summary)
    if not isinstance(settings, dict) or settings.get("format") != _FORMAT:
        raise ValueError(f"path: '{name}' is not a visualservo runtime recording")
    if summary is not None:
        settings["summary"] = summary
    features = iter(by_topic.get(TOPICS["features"], []))
    joints = by_topic.get(TOPICS["joint_states"], [])
    commands = {
        "joint": iter(by_topic.get(TOPICS["joint"], [])),
        "twist": iter(by_topic.get(TOPICS["twist"], [])),
    }
    default_kind = "joint" if settings["joint_space"] else "twist"
    try:
        for k, message in enumerate(by_topic.get(TOPICS["cycle"], [])):
            f = _fields(message)
            labels = [d.label for d in message.layout.dim]
            status = next(s.split(":", 1)[1] for s in labels if s.startswith("status:"))
            command_kind = next(s.split(":", 1)[1] for s in labels if s.startswith("command_kind:"))
            n = f["eJe"].size // 6
            measurement = (
                _decode_measurement(next(features))
                if "stamp" in f and not math.isnan(f["stamp"][0])
                else None
            )
            sent = next(commands[default_kind if command_kind == "stop" else command_kind])
            if isinstance(sent, ros2.TwistStamped):
                tw = sent.twist
                command = np.array(
                    [
                        tw.linear.x,
                        tw.linear.y,
                        tw.linear.z,
                        tw.angular.x,
                        tw.angular.y,
                        tw.angular.z,
                    ]
                )
            else:
                command = _fields(sent)["qdot"].copy()
            js = joints[k]
            stamp = float(f["stamp"][0])
            cycles.append(
                Cycle(
                    index=int(f["index"][0]),
                    t=float(f["t"][0]),
                    stamp=None if math.isnan(stamp) else stamp,
                    measurement=measurement,
                    status=status,
                    error=f["error"].copy() if "error" in f else None,
                    twist=f["twist"].copy() if "twist" in f else None,
                    twist_e=f["twist_e"].copy() if "twist_e" in f else None,
                    qdot=f["qdot"].copy() if "qdot" in f else None,
                    command_kind=command_kind,
                    command=command,
                    scale=float(f["scale"][0]),
                    q=np.array(js.position, dtype=np.float64),
                    qdot_measured=np.array(js.velocity, dtype=np.float64),
                    bTe=f["bTe"].reshape(4, 4).copy(),
                    eJe=f["eJe"].reshape(6, n).copy(),
                    true_cTo=f["true_cTo"].reshape(4, 4).copy() if "true_cTo" in f else None,
                )
            )
    except (StopIteration, KeyError, IndexError, ValueError) as error:
        raise ValueError(f"path: '{name}' has a damaged cycle ({error!r})") from None
    return cycles, settings
