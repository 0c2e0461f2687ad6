"""A Rerun recording (``.rrd``) of a servo run, for Rerun's viewer.

Entities (time line ``time``, seconds since the start of the run):

- ``camera/image``: the camera's image, with ``camera/image/current`` (red) and
  ``camera/image/desired`` (green) the current and desired image points drawn on it;
- ``world/camera``: the camera's pose ``wTc`` and its frustum (a pinhole of the camera's
  intrinsics), ``world/camera_path`` the path of its origin;
- ``world/arm``: the arm in 3D, a line strip through its links' origins from the base to the
  end effector, with ``world/arm/joints`` the origins as points and ``world/arm/end_effector``
  the end effector's origin (the strip's last point);
- ``error/<i>`` and ``error/norm``: the task error e = s - s* and ||e||;
- ``joints/qdot/<i>`` and ``joints/qdot_max/<i>``: the commanded joint velocities and their
  limits (rad/s);
- ``status``: a text log of the status whenever it changes.

``rerun.chunk.RrdReader`` (or ``rerun run.rrd``) reads the file back.
"""

import os

import numpy as np

__all__ = ["RerunSink"]


def _rerun():
    try:
        import rerun as rr
    except ImportError as exc:  # pragma: no cover - depends on the environment
        raise ImportError(
            "Rerun recordings need rerun-sdk: pip install 'visualservo[ros2]'"
        ) from exc
    return rr


class RerunSink:
    """Writes a run, cycle by cycle, to a Rerun ``.rrd`` file.

    Parameters
    ----------
    path : str or os.PathLike
        The ``.rrd`` file (overwritten).
    camera : visualservo.Camera, optional
        Draws the camera's frustum (its intrinsics and image size).
    application_id : str, default "visualservo"
        Rerun's application id of the recording.
    """

    def __init__(self, path, camera=None, *, application_id: str = "visualservo"):
        rr = _rerun()
        self._rr = rr
        self.path = os.fspath(path)
        self.camera = camera
        self._stream = rr.RecordingStream(application_id)
        self._stream.save(self.path)
        self._path_points = []
        self._status = None
        self.cycles = 0
        if camera is not None:
            self._stream.log(
                "world/camera",
                rr.Pinhole(
                    image_from_camera=np.asarray(camera.K),
                    width=camera.width,
                    height=camera.height,
                ),
                static=True,
            )

    def __repr__(self) -> str:
        return f"RerunSink({self.path!r}, cycles={self.cycles})"

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def log_cycle(
        self,
        t: float,
        *,
        image=None,
        current=None,
        desired=None,
        wTc=None,
        arm=None,
        error=None,
        qdot=None,
        qdot_max=None,
        status: str | None = None,
    ) -> None:
        """Log one cycle at time ``t`` (s); every other argument is optional.

        Parameters
        ----------
        t : float
            Time since the start of the run (s).
        image : numpy.ndarray, optional
            (H, W, 3) uint8 RGB or (H, W) grey image.
        current, desired : array_like, shape (k, 2), optional
            Image points (pixels) of the current and desired features.
        wTc : array_like, shape (4, 4), optional
            The camera's pose in the world (m).
        arm : array_like, shape (k, 3), optional
            The arm's link origins in the world (m), from its base to its end effector
            (``Ros2Robot.link_origins``, ``ArmScene.link_origins``), k >= 2.
        error : array_like, shape (m,), optional
            The task error e = s - s*.
        qdot, qdot_max : array_like, shape (n,), optional
            Commanded joint velocities and their limits (rad/s or m/s).
        status : str, optional
            Logged as text when it changes.

        Raises
        ------
        ValueError
            Naming the argument, before anything of the cycle is logged: a non-finite ``t``,
            ``wTc`` not (4, 4), ``arm`` not (k, 3) with k >= 2 or not finite.
        """
        rr, s = self._rr, self._stream
        t = float(t)
        if not np.isfinite(t):
            raise ValueError(f"t: must be finite, got {t}")
        if wTc is not None:
            wTc = np.asarray(wTc, dtype=np.float64)
            if wTc.shape != (4, 4):
                raise ValueError(f"wTc: expected (4, 4), got {wTc.shape}")
        if arm is not None:
            arm = np.asarray(arm, dtype=np.float64)
            if arm.ndim != 2 or arm.shape[1] != 3 or arm.shape[0] < 2:
                raise ValueError(f"arm: expected (k, 3) points with k >= 2, got {arm.shape}")
            if not np.all(np.isfinite(arm)):
                raise ValueError("arm: the link origins must be finite")
        s.set_time("time", duration=t)
        if image is not None:
            s.log("camera/image", rr.Image(np.asarray(image)))
        for name, points, colour in (
            ("current", current, (230, 40, 40)),
            ("desired", desired, (40, 200, 40)),
        ):
            if points is not None:
                p = np.asarray(points, dtype=np.float64).reshape(-1, 2)
                s.log(f"camera/image/{name}", rr.Points2D(p, colors=[colour], radii=3.0))
        if wTc is not None:
            s.log("world/camera", rr.Transform3D(translation=wTc[:3, 3], mat3x3=wTc[:3, :3]))
            self._path_points.append(wTc[:3, 3].copy())
            s.log("world/camera_path", rr.LineStrips3D([np.array(self._path_points)]))
        if arm is not None:
            s.log("world/arm", rr.LineStrips3D([arm], radii=0.02, colors=[(200, 160, 60)]))
            s.log("world/arm/joints", rr.Points3D(arm[:-1], radii=0.03))
            s.log(
                "world/arm/end_effector",
                rr.Points3D(arm[-1:], radii=0.025, colors=[(230, 40, 40)]),
            )
        if error is not None:
            e = np.asarray(error, dtype=np.float64).ravel()
            for i, value in enumerate(e):
                s.log(f"error/{i}", rr.Scalars(float(value)))
            s.log("error/norm", rr.Scalars(float(np.linalg.norm(e))))
        if qdot is not None:
            for i, value in enumerate(np.asarray(qdot, dtype=np.float64).ravel()):
                s.log(f"joints/qdot/{i}", rr.Scalars(float(value)))
        if qdot_max is not None:
            for i, value in enumerate(np.asarray(qdot_max, dtype=np.float64).ravel()):
                if np.isfinite(value):
                    s.log(f"joints/qdot_max/{i}", rr.Scalars(float(value)))
        if status is not None and status != self._status:
            s.log("status", rr.TextLog(str(status)))
            self._status = status
        self.cycles += 1

    def log_run(self, result, *, wTc=None, arm=None, qdot_max=None) -> None:
        """Log every cycle of a ``visualservo.runtime.RunResult`` (errors, commands, status).

        Parameters
        ----------
        result : visualservo.runtime.RunResult
        wTc : callable, optional
            ``wTc(cycle) -> (4, 4)``: the camera pose of a cycle (e.g. from the robot's
            kinematics and ``cycle.q``).
        arm : callable, optional
            ``arm(cycle) -> (k, 3)``: the arm's link origins of a cycle (e.g.
            ``robot.link_origins(cycle.q)``).
        qdot_max : array_like, shape (n,), optional
            The joint speed limits drawn beside joint-velocity commands.
        """
        for cycle in result.history:
            self.log_cycle(
                cycle.t,
                error=cycle.error,
                qdot=cycle.command if cycle.command_kind == "joint" else None,
                qdot_max=qdot_max,
                wTc=None if wTc is None else wTc(cycle),
                arm=None if arm is None else arm(cycle),
                status=cycle.status,
            )

    def close(self) -> None:
        """Flush and close the file (idempotent)."""
        if self._stream is not None:
            self._stream.flush()
            self._stream.disconnect()
            self._stream = None
