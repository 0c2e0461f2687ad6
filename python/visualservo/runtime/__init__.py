"""One runtime for simulated and real robots: ``run(servo, sensor, robot, ...)``.

The loop (``run``) sees a robot, a sensor and a clock only through the small protocols of
``protocols`` (docs/runtime.md): the MuJoCo scenes, the library's kinematic robots
(``KinematicRobot``, ``ProjectionSensor``) and a real robot's driver implement them. Every
cycle can be recorded (a Parquet file, a ROS 2 bag ``.mcap`` or a Rerun ``.rrd``) and the first
two replayed (``replay``).
"""

from ._adapters import KinematicRobot, ProjectionSensor
from ._loop import run
from ._recording import read_recording, replay
from ._result import RUN_STATUSES, Cycle, RunResult
from .protocols import (
    INPUT_STATUSES,
    Clock,
    InputError,
    JointLimits,
    Robot,
    RobotState,
    Sensor,
    WallClock,
)

__all__ = [
    "INPUT_STATUSES",
    "RUN_STATUSES",
    "Clock",
    "InputError",
    "Cycle",
    "JointLimits",
    "KinematicRobot",
    "ProjectionSensor",
    "Robot",
    "RobotState",
    "RunResult",
    "Sensor",
    "WallClock",
    "read_recording",
    "replay",
    "run",
]
