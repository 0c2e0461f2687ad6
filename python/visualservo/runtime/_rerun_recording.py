"""Every cycle of a run in a Rerun recording (``run(..., record="run.rrd")``), for Rerun's viewer.

The entities are those of ``visualservo.ros2.RerunSink``: the camera image (when the sensor
gives one) with the measured image points drawn on it, the camera's pose ``bTc = bTe eTc`` and
path (eye-in-hand; the end effector's eye-to-hand), the arm in 3D when the robot draws itself
(its ``link_origins(q) -> (k, 3)``, the links' origins in the base frame from base to end
effector: the MuJoCo scenes' and ``ros2.Ros2Robot``'s), the task error and its norm, the joint
velocities sent against their limits, and the status. A Rerun file is for viewing: ``replay``
reads the Parquet and ``.mcap`` recordings.
"""

from __future__ import annotations

import os

import numpy as np

from ._measurement import measured_pixels
from ._result import Cycle

__all__ = ["RerunRecorder"]


class RerunRecorder:
    """Writes the cycles of a run to a Rerun ``.rrd`` file.

    Parameters
    ----------
    path : str or os.PathLike
        The ``.rrd`` file (overwritten).
    eTc : array_like, shape (4, 4), optional
        The camera's pose on the end effector (eye-in-hand): the camera is drawn at bTe eTc.
    camera : Camera, optional
        Draws the camera's frustum.
    qdot_max : array_like, shape (n,), optional
        The joint speed limits drawn beside the joint velocities (rad/s or m/s).
    link_origins : callable, optional
        ``link_origins(q) -> (k, 3)``: the arm's link origins in the base frame (m) at the
        joint positions q, base to end effector; the arm is drawn each cycle at ``cycle.q``.
    """

    def __init__(self, path, *, eTc=None, camera=None, qdot_max=None, link_origins=None):
        if not isinstance(path, (str, os.PathLike)):
            raise TypeError(f"record: expected a path, got {type(path).__name__}")
        try:
            from ..ros2._rerun_sink import RerunSink

            self._sink = RerunSink(path, camera)
        except ImportError as error:
            raise ImportError(
                f"record='...rrd' needs rerun-sdk, in the ros2 extra: "
                f"pip install 'visualservo[ros2]' ({error})"
            ) from None
        self.path = os.fspath(path)
        self._eTc = None if eTc is None else np.asarray(eTc, dtype=np.float64)
        self._qdot_max = None if qdot_max is None else np.asarray(qdot_max, dtype=np.float64)
        self._link_origins = link_origins
        self._t = 0.0

    def __repr__(self) -> str:
        return f"RerunRecorder('{self.path}')"

    def append(self, cycle: Cycle, frame=None, frame_stamp=None) -> None:
        """Log one cycle (and the frame it grabbed, when it is an image)."""
        from ._bag_recording import _is_image

        self._t = float(cycle.t)
        wTc = cycle.bTe if self._eTc is None else cycle.bTe @ self._eTc
        joint = cycle.command_kind == "joint"
        self._sink.log_cycle(
            cycle.t,
            image=frame if _is_image(frame) else None,
            current=measured_pixels(cycle.measurement),
            wTc=wTc,
            arm=None if self._link_origins is None else self._link_origins(cycle.q),
            error=cycle.error,
            qdot=cycle.command if joint else None,
            qdot_max=self._qdot_max if joint else None,
            status=cycle.status,
        )

    def close(self, *, status, message="", metrics=None) -> None:
        """Log the final status and close the file."""
        try:
            self._sink.log_cycle(self._t, status=f"{status} {message}".strip())
        finally:
            self._sink.close()
