"""One runtime for simulated and real robots: the sensor, robot and clock protocols."""

from .protocols import Clock, JointLimits, Robot, RobotState, Sensor, WallClock

__all__ = ["Clock", "JointLimits", "Robot", "RobotState", "Sensor", "WallClock"]
