"""Every cycle of a run in a Parquet file, and its replay through a fresh servo.

One row per cycle: the time, the measurement fed to the servo (float64 values with their
shapes, so the replay feeds the very same bits), the servo's outputs, the command sent, the
robot state the servo was given and the ground truth when known. The schema's metadata key
``visualservo.runtime`` (JSON) marks the file as a recording and holds the run's settings.
Rows are written in row groups as the run goes, so a long run does not hold them all.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np

from ._measurement import update_servo
from ._result import Cycle

__all__ = ["Recorder", "open_recorder", "read_recording", "replay"]

_KEY = b"visualservo.runtime"
_FORMAT = 1
_ROWS_PER_GROUP = 64


def _schema(metadata: dict):
    import pyarrow as pa

    values = pa.list_(pa.float64())
    return pa.schema(
        [
            ("cycle", pa.int64()),
            ("t", pa.float64()),
            ("stamp", pa.float64()),
            ("status", pa.string()),
            ("measurement_kind", pa.string()),
            ("measurement_names", pa.list_(pa.string())),
            ("measurement_shapes", pa.list_(pa.list_(pa.int64()))),
            ("measurement_values", pa.list_(values)),
            ("error", values),
            ("twist", values),
            ("twist_e", values),
            ("qdot", values),
            ("command_kind", pa.string()),
            ("command", values),
            ("scale", pa.float64()),
            ("q", values),
            ("qdot_measured", values),
            ("bTe", values),
            ("eJe", values),
            ("true_cTo", values),
        ],
        metadata={_KEY: json.dumps(metadata).encode()},
    )


def _flat(a):
    return None if a is None else np.asarray(a, dtype=np.float64).ravel()


def _encode(measurement):
    """(kind, names, shapes, flat values) of a measurement (array, tuple or dict of arrays)."""
    if measurement is None:
        return None, None, None, None
    if isinstance(measurement, dict):
        names, arrays = list(measurement), list(measurement.values())
        kind = "dict"
    elif isinstance(measurement, tuple):
        names, arrays = [str(i) for i in range(len(measurement))], list(measurement)
        kind = "tuple"
    else:
        names, arrays, kind = ["measurement"], [measurement], "array"
    arrays = [np.asarray(a, dtype=np.float64) for a in arrays]
    return kind, names, [list(a.shape) for a in arrays], [a.ravel() for a in arrays]


def _decode(kind, names, shapes, values):
    arrays = [
        np.asarray(v, dtype=np.float64).reshape([int(d) for d in s]) for s, v in zip(shapes, values)
    ]
    if kind == "dict":
        return dict(zip(names, arrays))
    if kind == "tuple":
        return tuple(arrays)
    if kind == "array" and len(arrays) == 1:
        return arrays[0]
    raise ValueError(f"unknown measurement kind {kind!r}")


class Recorder:
    """Writes the cycles of a run to a Parquet file (``run(..., record=path)``).

    Parameters
    ----------
    path : str or os.PathLike
        The file (overwritten).
    servo : Servo
        The run's servo (its scheme goes in the metadata).
    rate : float
    joint_space : bool
    configuration : str
    """

    def __init__(self, path, *, servo, rate, joint_space, configuration):
        if not isinstance(path, (str, os.PathLike)):
            raise TypeError(f"record: expected a path, got {type(path).__name__}")
        import pyarrow.parquet as pq

        self.path = os.fspath(path)
        self._metadata = {
            "format": _FORMAT,
            "scheme": servo.scheme,
            "rate": rate,
            "joint_space": bool(joint_space),
            "configuration": configuration,
        }
        self._schema = _schema(self._metadata)
        try:
            self._writer = pq.ParquetWriter(self.path, self._schema)
        except OSError as error:
            raise ValueError(f"record: cannot write '{self.path}': {error}") from None
        self._rows: list[dict] = []

    def __repr__(self) -> str:
        return f"Recorder('{self.path}')"

    def append(self, cycle: Cycle, frame=None, frame_stamp=None) -> None:
        """Write one cycle (the frame is not kept: the measurement is)."""
        kind, names, shapes, values = _encode(cycle.measurement)
        self._rows.append(
            {
                "cycle": cycle.index,
                "t": cycle.t,
                "stamp": cycle.stamp,
                "status": cycle.status,
                "measurement_kind": kind,
                "measurement_names": names,
                "measurement_shapes": shapes,
                "measurement_values": values,
                "error": _flat(cycle.error),
                "twist": _flat(cycle.twist),
                "twist_e": _flat(cycle.twist_e),
                "qdot": _flat(cycle.qdot),
                "command_kind": cycle.command_kind,
                "command": _flat(cycle.command),
                "scale": cycle.scale,
                "q": _flat(cycle.q),
                "qdot_measured": _flat(cycle.qdot_measured),
                "bTe": _flat(cycle.bTe),
                "eJe": _flat(cycle.eJe),
                "true_cTo": _flat(cycle.true_cTo),
            }
        )
        if len(self._rows) >= _ROWS_PER_GROUP:
            self._flush()

    def _flush(self) -> None:
        import pyarrow as pa

        if self._rows:
            self._writer.write_table(pa.Table.from_pylist(self._rows, schema=self._schema))
            self._rows = []

    def close(self, *, status, message="", metrics=None) -> None:
        """Write the last rows and the footer (with the run's status, when pyarrow can)."""
        try:
            self._flush()
            if hasattr(self._writer, "add_key_value_metadata"):
                summary = {"status": status, "message": message, "metrics": metrics or {}}
                self._writer.add_key_value_metadata(
                    {b"visualservo.runtime.summary": json.dumps(summary).encode()}
                )
        finally:
            self._writer.close()


def _suffix(path) -> str:
    return os.path.splitext(os.fspath(path))[1].lower()


def open_recorder(path, *, servo, rate, joint_space, configuration, sensor=None, robot=None):
    """The recorder of ``run(..., record=path)``, by the suffix of `path`.

    ``.mcap``: a ROS 2 bag (the ros2 extra); ``.rrd``: a Rerun recording (rerun-sdk, in the
    ros2 extra); any other (``.parquet``): the Parquet recording. The sensor's ``camera`` and
    the robot's ``joint_names``, when they have them, go in the bag and the Rerun file, and the
    robot's ``link_origins(q)`` draws the arm in the Rerun file.
    """
    if not isinstance(path, (str, os.PathLike)):
        raise TypeError(f"record: expected a path, got {type(path).__name__}")
    from .. import _core as core

    camera = getattr(sensor, "camera", None)
    camera = camera if isinstance(camera, core.Camera) else None
    suffix = _suffix(path)
    if suffix == ".mcap":
        from ._bag_recording import BagRecorder

        return BagRecorder(
            path,
            servo=servo,
            rate=rate,
            joint_space=joint_space,
            configuration=configuration,
            camera=camera,
            joint_names=getattr(robot, "joint_names", None),
        )
    if suffix == ".rrd":
        from ._rerun_recording import RerunRecorder

        limits = getattr(robot, "limits", None)
        return RerunRecorder(
            path,
            eTc=None if configuration == "eye_to_hand" else np.asarray(servo.law.eTc),
            camera=camera,
            qdot_max=getattr(limits, "qdot_max", None),
            link_origins=getattr(robot, "link_origins", None),
        )
    return Recorder(
        path, servo=servo, rate=rate, joint_space=joint_space, configuration=configuration
    )


def _read(path):
    """The table and settings of a recording; ValueError naming `path` otherwise."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    if not isinstance(path, (str, os.PathLike)):
        raise TypeError(f"path: expected a path, got {type(path).__name__}")
    name = os.fspath(path)
    try:
        table = pq.read_table(name)
    except (OSError, pa.ArrowException) as error:
        raise ValueError(f"path: '{name}' is not a readable Parquet file ({error})") from None
    metadata = table.schema.metadata or {}
    if _KEY not in metadata:
        raise ValueError(f"path: '{name}' is not a visualservo runtime recording")
    try:
        settings = json.loads(metadata[_KEY])
    except ValueError:
        raise ValueError(f"path: '{name}' has damaged recording metadata") from None
    if not isinstance(settings, dict) or settings.get("format") != _FORMAT:
        raise ValueError(f"path: '{name}' is a recording of an unknown format")
    expected = _schema(settings)
    if table.schema.remove_metadata() != expected.remove_metadata():
        raise ValueError(f"path: '{name}' does not have the columns of a recording")
    return name, table, settings


def _array(values, shape=None):
    if values is None:
        return None
    a = np.asarray(values, dtype=np.float64)
    return a.reshape(shape) if shape is not None else a


def read_recording(path) -> tuple[list[Cycle], dict]:
    """The cycles of a recording and its settings.

    Parameters
    ----------
    path : str or os.PathLike
        A file written by ``run(..., record=path)``: ``.parquet`` or ``.mcap`` (the ROS 2 bag,
        read through the ros2 extra; its directory, ``run`` for ``run.mcap``, too).

    Returns
    -------
    cycles : list of Cycle
        As in ``RunResult.history``.
    settings : dict
        scheme, rate (Hz), joint_space, configuration (and, when pyarrow could write it, the
        run's status, message and metrics under 'summary').

    Raises
    ------
    ValueError
        `path` is not a readable recording (a damaged or foreign file), naming it.
    """
    is_bag = isinstance(path, (str, os.PathLike)) and (
        _suffix(path) in (".mcap", ".rrd")
        or (os.path.isdir(path) and any(Path(path).glob("*.mcap")))  # a bag's directory
    )
    if is_bag:
        if _suffix(path) == ".rrd":
            raise ValueError(
                f"path: '{os.fspath(path)}' is a Rerun recording, for viewing (rerun "
                f"{os.fspath(path)}); record to '.parquet' or '.mcap' to replay"
            )
        from ._bag_recording import read_bag_recording

        return read_bag_recording(path)
    import pyarrow.parquet as pq

    name, table, settings = _read(path)
    summary = (pq.read_schema(name).metadata or {}).get(b"visualservo.runtime.summary")
    if summary is not None:
        try:
            settings["summary"] = json.loads(summary)
        except ValueError:
            pass
    cycles = []
    try:
        for row in table.to_pylist():
            measurement = None
            if row["measurement_kind"] is not None:
                measurement = _decode(
                    row["measurement_kind"],
                    row["measurement_names"],
                    row["measurement_shapes"],
                    row["measurement_values"],
                )
            n = len(row["q"])
            cycles.append(
                Cycle(
                    index=row["cycle"],
                    t=row["t"],
                    stamp=row["stamp"],
                    measurement=measurement,
                    status=row["status"],
                    error=_array(row["error"]),
                    twist=_array(row["twist"]),
                    twist_e=_array(row["twist_e"]),
                    qdot=_array(row["qdot"]),
                    command_kind=row["command_kind"],
                    command=_array(row["command"]),
                    scale=row["scale"],
                    q=_array(row["q"]),
                    qdot_measured=_array(row["qdot_measured"]),
                    bTe=_array(row["bTe"], (4, 4)),
                    eJe=_array(row["eJe"], (6, n)),
                    true_cTo=_array(row["true_cTo"], (4, 4)),
                )
            )
    except (TypeError, ValueError) as error:
        raise ValueError(f"path: '{name}' has a damaged row ({error})") from None
    return cycles, settings


def replay(path, servo) -> list:
    """Feed the recorded measurements of a run to a fresh servo and return its outputs.

    Each cycle of the recording that updated the servo is replayed with the same measurement,
    time and robot state (eJe and q in joint space, bTe eye-to-hand), so a servo built and
    taught like the run's gives the run's outputs bit for bit.

    Parameters
    ----------
    path : str or os.PathLike
        A file written by ``run(..., record=path)``: ``.parquet`` or ``.mcap``.
    servo : Servo
        A fresh servo, built and given its desired state as the run's was.

    Returns
    -------
    list of ServoOutput
        One per updated cycle, in order (``Cycle.updated``).

    Raises
    ------
    ValueError
        `path` is not a readable recording, naming it.
    """
    from .. import _core as core

    if not isinstance(servo, core.Servo):
        raise TypeError(f"servo: expected a visualservo Servo, got {type(servo).__name__}")
    cycles, settings = read_recording(path)
    joint_space = settings.get("joint_space", True)
    eye_to_hand = settings.get("configuration") == "eye_to_hand"
    outputs = []
    for cycle in cycles:
        if cycle.measurement is None:
            continue
        outputs.append(
            update_servo(
                servo,
                cycle.measurement,
                cycle.t,
                eJe=cycle.eJe if joint_space else None,
                q=cycle.q,
                bTe=cycle.bTe if eye_to_hand else None,
            )
        )
    return outputs
