"""ROS 2's QoS profiles as Cyclone DDS QoS, so that a ROS 2 node's endpoints match ours.

The profiles of rmw (``rmw/qos_profiles.h``), which rclpy and rclcpp use by default:

=============== =========== ============== ========
profile         reliability durability     history
=============== =========== ============== ========
``default``     reliable    volatile       keep last 10
``sensor_data`` best effort volatile       keep last 5
``latched``     reliable    transient local keep last 1
=============== =========== ============== ========

``latched`` is what robot_state_publisher gives ``/robot_description``. A best-effort reader
matches a reliable writer; a reliable reader does not match a best-effort writer (DDS's
request/offer rule), as in ROS 2.
"""

__all__ = ["PROFILES", "qos_profile"]

#: name -> (reliable, transient_local, depth)
PROFILES = {
    "default": (True, False, 10),
    "sensor_data": (False, False, 5),
    "latched": (True, True, 1),
}


def qos_profile(name: str):
    """The Cyclone DDS ``Qos`` of a ROS 2 profile.

    Parameters
    ----------
    name : {"default", "sensor_data", "latched"}
        The profile (see the module's table).

    Returns
    -------
    cyclonedds.qos.Qos
        Reliability, durability and history as in ROS 2.

    Raises
    ------
    ValueError
        If ``name`` is not one of the profiles.
    """
    if name not in PROFILES:
        raise ValueError(f"qos: unknown profile {name!r}, expected one of {sorted(PROFILES)}")
    from cyclonedds.core import Policy
    from cyclonedds.qos import Qos
    from cyclonedds.util import duration

    reliable, transient_local, depth = PROFILES[name]
    return Qos(
        # rmw_cyclonedds blocks a reliable writer at most 100 ms on a full history.
        Policy.Reliability.Reliable(max_blocking_time=duration(milliseconds=100))
        if reliable
        else Policy.Reliability.BestEffort,
        Policy.Durability.TransientLocal if transient_local else Policy.Durability.Volatile,
        Policy.History.KeepLast(depth),
    )
