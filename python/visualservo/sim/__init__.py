"""Simulators that render what a camera on a robot sees (optional extras).

``visualservo.sim.mujoco`` (``pip install "visualservo[mujoco]"``): MuJoCo physics and
rendering of a Franka Emika Panda or a UR5e carrying (or watching) a target, a sensor, robot
and clock of ``visualservo.runtime``. The subpackage imports MuJoCo only when it is used.
"""

__all__ = ["mujoco"]


def __getattr__(name):
    if name == "mujoco":
        import importlib

        return importlib.import_module(".mujoco", __name__)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
