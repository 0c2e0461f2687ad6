"""Participants, publishers and subscriptions on ROS 2 topics, and the loopback-only configuration.

A ROS 2 topic ``/a/b`` is the DDS topic ``rt/a/b``; the message types carry their DDS names
(``_messages``). Cyclone DDS reads its configuration (``CYCLONEDDS_URI``) once, when the first
domain of a process starts: :func:`use_loopback_only` therefore sets it before any participant
of this module exists and refuses to change it afterwards.
"""

import os
import re
import time

__all__ = [
    "LOOPBACK_CONFIG",
    "Participant",
    "Publisher",
    "Subscription",
    "dds_topic_name",
    "loopback_config",
    "use_loopback_only",
]

_TOPIC = re.compile(r"^/?[A-Za-z][A-Za-z0-9_]*(/[A-Za-z][A-Za-z0-9_]*)*$")
_started = False  # a participant of this module exists in this process


def dds_topic_name(topic: str) -> str:
    """The DDS name of a ROS 2 topic: ``/joint_states`` -> ``rt/joint_states``.

    Raises
    ------
    ValueError
        If ``topic`` is not a ROS 2 topic name (letters, digits, ``_``, ``/`` separated tokens,
        each starting with a letter; a leading ``/`` is optional).
    """
    if not isinstance(topic, str) or not _TOPIC.match(topic):
        raise ValueError(f"topic: {topic!r} is not a ROS 2 topic name such as '/joint_states'")
    return "rt/" + topic.lstrip("/")


def loopback_config(trace_file: str | None = None) -> str:
    """Cyclone DDS's configuration limited to the loopback interface, multicast off.

    Discovery then goes by unicast to the peer 127.0.0.1 only (on the ports of participant
    indices 0 to 30), and no packet leaves the machine.

    Loopback's MTU is 64 KiB: messages and fragments of up to 65000 / 64000 bytes (Cyclone's
    defaults, 14720 / 1344, are an Ethernet's) cut a 640 x 480 rgb8 image in 15 datagrams
    instead of about 700, which takes the reassembly out of its latency.

    Parameters
    ----------
    trace_file : str, optional
        A file to which Cyclone writes its effective configuration as it starts (verbosity
        ``config``): a way to check that the configuration is in force.

    Returns
    -------
    str
        The XML, for ``CYCLONEDDS_URI``.
    """
    tracing = ""
    if trace_file is not None:
        tracing = (
            "<Tracing><Verbosity>config</Verbosity>"
            f"<OutputFile>{os.fspath(trace_file)}</OutputFile></Tracing>"
        )
    return (
        '<CycloneDDS xmlns="https://cdds.io/config"><Domain Id="any">'
        "<General><Interfaces>"
        '<NetworkInterface name="lo" multicast="false"/>'
        "</Interfaces><AllowMulticast>false</AllowMulticast>"
        "<MaxMessageSize>65000B</MaxMessageSize><FragmentSize>64000B</FragmentSize></General>"
        "<Discovery><ParticipantIndex>auto</ParticipantIndex>"
        "<MaxAutoParticipantIndex>30</MaxAutoParticipantIndex>"
        '<Peers><Peer address="127.0.0.1"/></Peers></Discovery>'
        f"{tracing}</Domain></CycloneDDS>"
    )


#: The loopback configuration without tracing.
LOOPBACK_CONFIG = loopback_config()
_LOOPBACK_PREFIX = LOOPBACK_CONFIG.split("</Discovery>")[0]


def use_loopback_only(trace_file: str | None = None) -> str:
    """Set ``CYCLONEDDS_URI`` to :func:`loopback_config` for every later participant.

    Parameters
    ----------
    trace_file : str, optional
        See :func:`loopback_config`.

    Returns
    -------
    str
        The configuration set.

    Raises
    ------
    RuntimeError
        If a participant already exists in this process with another configuration (Cyclone
        would keep the one it started with).
    """
    config = loopback_config(trace_file)
    if _started and os.environ.get("CYCLONEDDS_URI") != config:
        raise RuntimeError(
            "use_loopback_only: a DDS participant already runs in this process; Cyclone DDS "
            "reads CYCLONEDDS_URI once, so set it before the first participant"
        )
    os.environ["CYCLONEDDS_URI"] = config
    return config


def _require_cyclonedds():
    try:
        import cyclonedds.domain  # noqa: F401
    except ImportError as exc:  # pragma: no cover - depends on the environment
        raise ImportError(
            "visualservo.ros2 needs Cyclone DDS's Python binding: pip install 'visualservo[ros2]'"
        ) from exc


class Participant:
    """A DDS participant in a ROS 2 domain: the factory of publishers and subscriptions.

    Parameters
    ----------
    domain_id : int, default 0
        The ROS 2 domain (``ROS_DOMAIN_ID``), 0 to 232.
    loopback_only : bool, default False
        Call :func:`use_loopback_only` first (tests, and a robot on the same machine).
    """

    def __init__(self, domain_id: int = 0, *, loopback_only: bool = False):
        global _started
        if isinstance(domain_id, bool) or not isinstance(domain_id, int):
            raise TypeError(f"domain_id: expected an int, got {type(domain_id).__name__}")
        if not 0 <= domain_id <= 232:
            raise ValueError(f"domain_id: {domain_id} is outside ROS 2's range 0..232")
        _require_cyclonedds()
        if loopback_only:
            use_loopback_only()
        from cyclonedds.domain import DomainParticipant

        self.domain_id = domain_id
        self.config = os.environ.get("CYCLONEDDS_URI")
        self._dp = DomainParticipant(domain_id)
        _started = True
        self._topics = {}

    def __repr__(self) -> str:
        loopback = self.config is not None and self.config.startswith(_LOOPBACK_PREFIX)
        return f"Participant(domain_id={self.domain_id}, loopback_only={loopback})"

    def _topic(self, topic: str, message_type: type):
        from cyclonedds.topic import Topic

        name = dds_topic_name(topic)
        key = (name, message_type)
        if key not in self._topics:
            self._topics[key] = Topic(self._dp, name, message_type)
        return self._topics[key]

    def publisher(self, topic: str, message_type: type, qos: str = "default") -> "Publisher":
        """A writer of ``message_type`` samples on the ROS 2 ``topic`` with a ROS 2 QoS profile."""
        return Publisher(self, topic, message_type, qos)

    def subscription(self, topic: str, message_type: type, qos: str = "default") -> "Subscription":
        """A reader of ``message_type`` samples on the ROS 2 ``topic`` with a ROS 2 QoS profile."""
        return Subscription(self, topic, message_type, qos)


def _wait(predicate, timeout: float) -> bool:
    deadline = time.monotonic() + timeout
    while not predicate():
        if time.monotonic() >= deadline:
            return False
        time.sleep(0.005)
    return True


class Publisher:
    """Writes messages on a ROS 2 topic (see :meth:`Participant.publisher`).

    Parameters
    ----------
    participant : Participant
    topic : str
        ROS 2 topic name (``/joint_states``).
    message_type : type
        One of ``visualservo.ros2`` message classes.
    qos : str, default "default"
        A profile of ``visualservo.ros2.qos_profile``.
    """

    def __init__(
        self, participant: Participant, topic: str, message_type: type, qos: str = "default"
    ):
        from cyclonedds.pub import DataWriter

        from ._qos import qos_profile

        self.topic = topic
        self.message_type = message_type
        self.qos = qos
        self._writer = DataWriter(
            participant._dp, participant._topic(topic, message_type), qos_profile(qos)
        )

    def __repr__(self) -> str:
        return f"Publisher({self.topic!r}, {self.message_type.__name__}, qos={self.qos!r})"

    def write(self, message) -> None:
        """Publish one message (an instance of ``message_type``)."""
        if not isinstance(message, self.message_type):
            raise TypeError(
                f"message: expected {self.message_type.__name__}, got {type(message).__name__}"
            )
        self._writer.write(message)

    def matched(self) -> int:
        """Number of subscriptions matched (any process)."""
        return len(self._writer.get_matched_subscriptions())

    def wait_for_subscribers(self, count: int = 1, timeout: float = 5.0) -> bool:
        """Wait until ``count`` subscriptions match; False on timeout (s)."""
        return _wait(lambda: self.matched() >= count, timeout)


class Subscription:
    """Reads messages from a ROS 2 topic (see :meth:`Participant.subscription`).

    Parameters
    ----------
    participant : Participant
    topic : str
        ROS 2 topic name.
    message_type : type
        One of ``visualservo.ros2`` message classes.
    qos : str, default "default"
        A profile of ``visualservo.ros2.qos_profile``.
    """

    def __init__(
        self, participant: Participant, topic: str, message_type: type, qos: str = "default"
    ):
        from cyclonedds.core import InstanceState, ReadCondition, SampleState, ViewState, WaitSet
        from cyclonedds.sub import DataReader

        from ._qos import PROFILES, qos_profile

        self.topic = topic
        self.message_type = message_type
        self.qos = qos
        self._depth = PROFILES[qos][2]
        self._reader = DataReader(
            participant._dp, participant._topic(topic, message_type), qos_profile(qos)
        )
        self._condition = ReadCondition(
            self._reader, SampleState.NotRead | ViewState.Any | InstanceState.Any
        )
        self._waitset = WaitSet(participant._dp)
        self._waitset.attach(self._condition)

    def __repr__(self) -> str:
        return f"Subscription({self.topic!r}, {self.message_type.__name__}, qos={self.qos!r})"

    def take(self) -> list:
        """The messages received since the last take, oldest first (at most the QoS depth)."""
        # state changes (a writer gone) come as samples without data: not messages
        samples = self._reader.take(N=max(self._depth, 1))
        return [s for s in samples if isinstance(s, self.message_type)]

    def latest(self):
        """The newest message received since the last call, or None."""
        samples = self.take()
        return samples[-1] if samples else None

    def wait(self, timeout: float) -> bool:
        """Block until a message is available or ``timeout`` (s) passes; True if one is."""
        from cyclonedds.util import duration

        return self._waitset.wait(duration(seconds=max(float(timeout), 0.0))) > 0

    def matched(self) -> int:
        """Number of publishers matched (any process)."""
        return len(self._reader.get_matched_publications())

    def wait_for_publishers(self, count: int = 1, timeout: float = 5.0) -> bool:
        """Wait until ``count`` publishers match; False on timeout (s)."""
        return _wait(lambda: self.matched() >= count, timeout)
