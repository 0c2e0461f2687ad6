"""What a runtime run returns: its status, the record of every cycle and summary metrics."""

from __future__ import annotations

import dataclasses

import numpy as np

from .protocols import INPUT_STATUSES

__all__ = ["Cycle", "RunResult", "RUN_STATUSES"]

# The statuses of ``simulate`` that a runtime run can end with, and its own.
RUN_STATUSES = (
    "converged",
    "left_field_of_view",
    "tracking_lost",
    "joint_limit",
    "singular",
    "robot_singular",
    "estimation_failed",
    "diverged",
    "max_time",
    "stale_measurement",
    "stopped",
    "exception",
) + INPUT_STATUSES


@dataclasses.dataclass(repr=False)
class Cycle:
    """One cycle of the loop: what was measured, what the servo said, what was sent.

    Attributes
    ----------
    index : int
        Cycle number k (0, 1, ...).
    t : float
        Time of the cycle since the start of the run (s); the time given to ``Servo.update``.
    stamp : float or None
        Time stamp (s, since the start of the run) of the measurement fed to the servo; None
        when the servo was not updated in this cycle.
    measurement : object or None
        What was fed to ``Servo.update`` (after the latency model and its compensation): an
        array, a tuple of arrays or a dict of arrays; None when the servo was not updated.
    status : str
        The servo output's status ('ok', 'singular', ...) or, for a cycle without an update,
        the loop's status of that cycle ('converged', 'no_frame', ...).
    error : numpy.ndarray (m,) or None
        e = s - s* of the update.
    twist, twist_e : numpy.ndarray (6,) or None
        The servo's twist of the controlled frame (in that frame) and of the end effector (in
        e), m/s and rad/s, before the runtime's safety scaling.
    qdot : numpy.ndarray (n,) or None
        The servo's joint velocities (joint-space control), before the safety scaling.
    command_kind : str
        'joint' (joint velocities sent), 'twist' (end-effector twist sent) or 'stop'.
    command : numpy.ndarray
        What was sent: (n,) joint velocities or (6,) twist, after the safety scaling; zeros for
        a stop.
    scale : float
        The safety's common scale factor of this command, in [0, 1] (1: unchanged).
    q, qdot_measured : numpy.ndarray, shape (n,)
        The robot's joint positions and velocities read in this cycle.
    bTe : numpy.ndarray, shape (4, 4)
        The end effector's pose in the base frame read in this cycle.
    eJe : numpy.ndarray, shape (6, n)
        The robot Jacobian read in this cycle (given to the servo in joint space).
    true_cTo : numpy.ndarray (4, 4) or None
        The true pose of the target in the camera frame, when the sensor or robot knows it.
    """

    index: int
    t: float
    stamp: float | None
    measurement: object
    status: str
    error: np.ndarray | None
    twist: np.ndarray | None
    twist_e: np.ndarray | None
    qdot: np.ndarray | None
    command_kind: str
    command: np.ndarray
    scale: float
    q: np.ndarray
    qdot_measured: np.ndarray
    bTe: np.ndarray
    eJe: np.ndarray
    true_cTo: np.ndarray | None

    @property
    def updated(self) -> bool:
        """True if the servo was updated in this cycle."""
        return self.measurement is not None

    def __repr__(self) -> str:
        return (
            f"Cycle(index={self.index}, t={self.t:.6g}, status='{self.status}', "
            f"command_kind='{self.command_kind}', scale={self.scale:.4g})"
        )


class RunResult:
    """The outcome of ``visualservo.runtime.run``.

    Attributes
    ----------
    status : str
        Why the run ended: one of ``RUN_STATUSES`` (the names of ``simulation_statuses()``
        plus 'stale_measurement', 'stopped' and 'exception', and the named bad inputs of
        ``INPUT_STATUSES``).
    iterations : int
        Commands sent that were not a stop (cycles in which the robot was driven).
    history : list of Cycle
        Every cycle, the last one included (the cycle that ended the run, with its stop).
    metrics : dict
        path_length (m), straight_distance (m, None without a desired pose and ground truth),
        path_ratio, time_to_converge (s), final_translation_error (m),
        final_rotation_error (rad), min_joint_limit_distance (fraction of the range),
        min_border_distance (px: the measured pixels' nearest approach to the image border,
        when the camera is known: ``run(camera=)`` or ``sensor.camera``), max_measurement_age
        (s), max_safety_scale_reduction (1 - the smallest safety scale), missed_periods
        (periods skipped after overruns).
        A metric that does not apply is None, never NaN.
    message : str
        What happened, for a run that ended on an exception or a stop ('' otherwise).
    rate : float
        The loop's rate (Hz).
    """

    def __init__(self, status, history, metrics, rate, message=""):
        """Parameters
        ----------
        status : str
            Why the run ended (the `status` attribute).
        history : list of Cycle
            Every cycle of the run.
        metrics : dict
            The run's metrics (the `metrics` attribute; None for one that does not apply).
        rate : float
            The loop's rate, Hz.
        message : str, default ''
            What happened, for a run that ended on an exception or a stop.
        """
        self.status = status
        self.history = history
        self.metrics = metrics
        self.rate = rate
        self.message = message

    @property
    def converged(self) -> bool:
        return self.status == "converged"

    @property
    def iterations(self) -> int:
        return sum(1 for c in self.history if c.command_kind != "stop")

    @property
    def samples(self) -> int:
        return len(self.history)

    @property
    def t(self) -> np.ndarray:
        """(N,) time of each cycle (s)."""
        return np.array([c.t for c in self.history], dtype=np.float64)

    @property
    def q(self) -> np.ndarray:
        """(N, n) joint positions read at each cycle."""
        return np.array([c.q for c in self.history], dtype=np.float64)

    @property
    def bTe(self) -> np.ndarray:
        """(N, 4, 4) end-effector poses read at each cycle."""
        return np.array([c.bTe for c in self.history], dtype=np.float64)

    @property
    def true_cTo(self) -> np.ndarray | None:
        """(N, 4, 4) true target poses, or None when the run had no ground truth."""
        if not self.history or any(c.true_cTo is None for c in self.history):
            return None
        return np.array([c.true_cTo for c in self.history], dtype=np.float64)

    @property
    def commands(self) -> np.ndarray:
        """(N, n or 6) commands sent (zeros for the stops)."""
        return np.array([c.command for c in self.history], dtype=np.float64)

    @property
    def error_norm(self) -> np.ndarray:
        """(U,) ||e|| of each cycle that updated the servo."""
        return np.array(
            [float(np.linalg.norm(c.error)) for c in self.history if c.error is not None]
        )

    def __repr__(self) -> str:
        ratio = self.metrics.get("path_ratio")
        ratio = "None" if ratio is None else f"{ratio:.4g}"
        return (
            f"RunResult(status='{self.status}', iterations={self.iterations}, "
            f"samples={self.samples}, path_ratio={ratio})"
        )
