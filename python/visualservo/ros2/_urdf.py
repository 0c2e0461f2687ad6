"""Serial chains of a URDF: forward kinematics and the Jacobian of a link.

URDF (ROS's robot description) gives each joint an ``origin`` (``xyz``, m, and ``rpy``, rad: the
rotation Rz(yaw) Ry(pitch) Rx(roll) about the parent's fixed axes), an ``axis`` (a unit vector in
the joint frame, default (1, 0, 0)), a type (``revolute``, ``continuous``, ``prismatic``,
``fixed``) and ``limit`` (``lower``, ``upper``, ``velocity``). The child link's frame is then
``parent_T_child = origin(xyz, rpy) @ motion(axis, q)``. :class:`UrdfChain` walks the unique
path from a base link to a tip link and ignores every other branch (fingers, sensors).

:func:`arm_urdf` writes the URDF of an arm described as fixed transforms and revolute joints
about z (``visualservo.sim.mujoco.ArmDescription``: the Panda and the UR5e), with the camera as a
fixed child of the flange.
"""

import math
import xml.etree.ElementTree as ET

import numpy as np

__all__ = ["UrdfChain", "arm_urdf", "rpy_from_matrix"]

_MOVING = ("revolute", "continuous", "prismatic")
_TYPES = _MOVING + ("fixed",)


def _rotation_rpy(roll: float, pitch: float, yaw: float) -> np.ndarray:
    cr, sr = math.cos(roll), math.sin(roll)
    cp, sp = math.cos(pitch), math.sin(pitch)
    cy, sy = math.cos(yaw), math.sin(yaw)
    return np.array(
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    )


def rpy_from_matrix(R) -> np.ndarray:
    """URDF's (roll, pitch, yaw) (rad) of a rotation matrix R = Rz(yaw) Ry(pitch) Rx(roll).

    Parameters
    ----------
    R : array_like, shape (3, 3)
        A rotation matrix.

    Returns
    -------
    numpy.ndarray, shape (3,)
        pitch in [-pi/2, pi/2]; at pitch = +-pi/2 the roll is set to 0.
    """
    R = np.asarray(R, dtype=np.float64)
    pitch = math.atan2(-R[2, 0], math.hypot(R[0, 0], R[1, 0]))
    if math.hypot(R[0, 0], R[1, 0]) < 1e-12:
        return np.array([0.0, pitch, math.atan2(-R[0, 1], R[1, 1])])
    return np.array([math.atan2(R[2, 1], R[2, 2]), pitch, math.atan2(R[1, 0], R[0, 0])])


def _skew_exp(axis: np.ndarray, angle: float) -> np.ndarray:
    x, y, z = axis
    c, s = math.cos(angle), math.sin(angle)
    C = 1.0 - c
    return np.array(
        [
            [c + x * x * C, x * y * C - z * s, x * z * C + y * s],
            [y * x * C + z * s, c + y * y * C, y * z * C - x * s],
            [z * x * C - y * s, z * y * C + x * s, c + z * z * C],
        ]
    )


def _floats(text: str | None, default, what: str) -> np.ndarray:
    if text is None:
        return np.array(default, dtype=np.float64)
    try:
        values = np.array([float(v) for v in text.split()], dtype=np.float64)
    except ValueError:
        raise ValueError(f"urdf: {what} {text!r} is not numbers") from None
    if values.shape != np.shape(default) or not np.all(np.isfinite(values)):
        raise ValueError(f"urdf: {what} {text!r} must be {len(default)} finite numbers")
    return values


class _Joint:
    def __init__(self, element):
        self.name = element.get("name")
        self.type = element.get("type")
        if not self.name:
            raise ValueError("urdf: a joint without a name")
        if self.type not in _TYPES:
            raise ValueError(f"urdf: joint {self.name!r} has type {self.type!r}, expected {_TYPES}")
        parent, child = element.find("parent"), element.find("child")
        if parent is None or child is None or not parent.get("link") or not child.get("link"):
            raise ValueError(f"urdf: joint {self.name!r} needs <parent link> and <child link>")
        self.parent, self.child = parent.get("link"), child.get("link")
        origin = element.find("origin")
        xyz = _floats(None if origin is None else origin.get("xyz"), [0.0] * 3, "origin xyz")
        rpy = _floats(None if origin is None else origin.get("rpy"), [0.0] * 3, "origin rpy")
        self.origin = np.eye(4)
        self.origin[:3, :3] = _rotation_rpy(*rpy)
        self.origin[:3, 3] = xyz
        axis_element = element.find("axis")
        axis = _floats(
            None if axis_element is None else axis_element.get("xyz"), [1.0, 0.0, 0.0], "axis"
        )
        norm = np.linalg.norm(axis)
        if self.type in _MOVING and norm == 0:
            raise ValueError(f"urdf: joint {self.name!r} has a zero axis")
        self.axis = axis / norm if norm else axis
        limit = element.find("limit")
        get = (lambda k, d: float(limit.get(k, d))) if limit is not None else (lambda k, d: d)
        if self.type == "revolute" or self.type == "prismatic":
            if limit is None:
                raise ValueError(f"urdf: {self.type} joint {self.name!r} needs a <limit>")
            self.lower, self.upper = get("lower", 0.0), get("upper", 0.0)
        else:
            self.lower, self.upper = -math.inf, math.inf
        velocity = get("velocity", math.inf)
        self.velocity = velocity if velocity > 0 else math.inf

    def motion(self, q: float) -> np.ndarray:
        T = np.eye(4)
        if self.type in ("revolute", "continuous"):
            T[:3, :3] = _skew_exp(self.axis, q)
        elif self.type == "prismatic":
            T[:3, 3] = self.axis * q
        return T


class UrdfChain:
    """The serial chain from ``base_link`` to ``tip_link`` of a URDF.

    Parameters
    ----------
    urdf : str
        The URDF's XML text (``UrdfChain.from_file`` reads a file).
    base_link : str, optional
        Default: the root link (the one that is no joint's child).
    tip_link : str, optional
        Default: the only leaf link; required when the tree has several.

    Attributes
    ----------
    joint_names : list of str
        The moving joints from base to tip (the order of q).
    n : int
        Their number.

    Raises
    ------
    ValueError
        If the XML is not a URDF, a joint is malformed, a link is unknown, or no path leads
        from ``base_link`` to ``tip_link``.
    """

    def __init__(self, urdf: str, base_link: str | None = None, tip_link: str | None = None):
        if not isinstance(urdf, str):
            raise TypeError(f"urdf: expected the XML as str, got {type(urdf).__name__}")
        try:
            root = ET.fromstring(urdf)
        except ET.ParseError as exc:
            raise ValueError(f"urdf: not XML ({exc})") from None
        if root.tag != "robot":
            raise ValueError(f"urdf: the root element is <{root.tag}>, expected <robot>")
        self.robot_name = root.get("name", "")
        links = [link.get("name") for link in root.findall("link")]
        joints = [_Joint(j) for j in root.findall("joint")]
        by_child = {}
        for joint in joints:
            for link in (joint.parent, joint.child):
                if link not in links:
                    raise ValueError(f"urdf: joint {joint.name!r} names an unknown link {link!r}")
            if joint.child in by_child:
                raise ValueError(f"urdf: link {joint.child!r} has two parent joints")
            by_child[joint.child] = joint
        parents = {j.parent for j in joints}
        if base_link is None:
            roots = [link for link in links if link not in by_child]
            if len(roots) != 1:
                raise ValueError(f"base_link: the URDF has {len(roots)} root links, name one")
            base_link = roots[0]
        if tip_link is None:
            leaves = [link for link in links if link not in parents and link != base_link]
            if len(leaves) != 1:
                raise ValueError(f"tip_link: the URDF has {len(leaves)} leaf links, name one")
            tip_link = leaves[0]
        for name, link in (("base_link", base_link), ("tip_link", tip_link)):
            if link not in links:
                raise ValueError(f"{name}: no link {link!r} in the URDF")
        path, link = [], tip_link
        while link != base_link:
            if link not in by_child:
                raise ValueError(f"tip_link: {tip_link!r} does not descend from {base_link!r}")
            path.append(by_child[link])
            link = by_child[link].parent
        self._joints = path[::-1]
        self.base_link, self.tip_link = base_link, tip_link
        self.joint_names = [j.name for j in self._joints if j.type in _MOVING]
        self.n = len(self.joint_names)
        self.links = [base_link] + [j.child for j in self._joints]

    @classmethod
    def from_file(cls, path, base_link: str | None = None, tip_link: str | None = None):
        """The chain of the URDF file at ``path`` (see the class)."""
        with open(path, encoding="utf-8") as f:
            return cls(f.read(), base_link, tip_link)

    def __repr__(self) -> str:
        return (
            f"UrdfChain({self.robot_name!r}, {self.base_link!r} -> {self.tip_link!r}, "
            f"joints={self.joint_names})"
        )

    def _q(self, q) -> np.ndarray:
        q = np.asarray(q, dtype=np.float64)
        if q.shape != (self.n,) or not np.all(np.isfinite(q)):
            raise ValueError(f"q: expected ({self.n},) finite joint positions, got {q.shape}")
        return q

    def _walk(self, q, link):
        """Poses of every frame up to ``link`` and the moving joints' axes/origins (base)."""
        if link is None:
            link = self.tip_link
        if link not in self.links:
            raise ValueError(f"link: {link!r} is not on the chain {self.links}")
        q = self._q(q)
        T, k, moving = np.eye(4), 0, []
        if link == self.base_link:  # no joint has the base as its child: the walk would not end
            return T, moving
        for joint in self._joints:
            T = T @ joint.origin
            if joint.type in _MOVING:
                moving.append((joint, T.copy(), k))
                T = T @ joint.motion(q[k])
                k += 1
            if joint.child == link:
                break
        return T, moving

    def forward_kinematics(self, q, link: str | None = None) -> np.ndarray:
        """Pose of ``link`` (default the tip) in the base frame, (4, 4), at joint positions q.

        Parameters
        ----------
        q : array_like, shape (n,)
            Joint positions (rad or m), in ``joint_names``' order.
        link : str, optional
            A link of the chain.
        """
        return self._walk(q, link)[0]

    def jacobian(self, q, link: str | None = None, frame: str = "link") -> np.ndarray:
        """Jacobian (6, n) of the twist (v, omega) of ``link``'s origin with respect to qdot.

        Parameters
        ----------
        q : array_like, shape (n,)
            Joint positions (rad or m).
        link : str, optional
            A link of the chain (default the tip); joints after it have zero columns.
        frame : {"link", "base"}
            Express the twist in the link's frame (``eJe`` for the tip) or in the base's.

        Returns
        -------
        numpy.ndarray, shape (6, n)
            Rows v (m/s per joint unit) then omega (rad/s per joint unit).
        """
        if frame not in ("link", "base"):
            raise ValueError(f"frame: expected 'link' or 'base', got {frame!r}")
        bTl, moving = self._walk(q, link)
        J = np.zeros((6, self.n))
        p = bTl[:3, 3]
        for joint, bTj, k in moving:
            axis = bTj[:3, :3] @ joint.axis
            if joint.type == "prismatic":
                J[:3, k] = axis
            else:
                J[:3, k] = np.cross(axis, p - bTj[:3, 3])
                J[3:, k] = axis
        if frame == "link":
            lRb = bTl[:3, :3].T
            J = np.vstack([lRb @ J[:3], lRb @ J[3:]])
        return J

    def limits(self):
        """The chain's ``JointLimits`` (position range and speed; accelerations unknown: inf)."""
        from ..runtime.protocols import JointLimits

        moving = [j for j in self._joints if j.type in _MOVING]
        return JointLimits(
            q_min=np.array([j.lower for j in moving]),
            q_max=np.array([j.upper for j in moving]),
            qdot_max=np.array([j.velocity for j in moving]),
            qddot_max=np.full(len(moving), math.inf),
        )


def _origin(T: np.ndarray) -> str:
    xyz = " ".join(repr(float(v)) for v in T[:3, 3])
    rpy = " ".join(repr(float(v)) for v in rpy_from_matrix(T[:3, :3]))
    return f'<origin xyz="{xyz}" rpy="{rpy}"/>'


def arm_urdf(arm, eTc=None, *, camera_link: str = "camera_optical_frame", effort=87.0) -> str:
    """The URDF of a revolute arm ``bTe(q) = P_1 Rz(q_1) ... P_n Rz(q_n) F``.

    Parameters
    ----------
    arm : visualservo.sim.mujoco.ArmDescription
        Anything with ``name``, ``n``, ``joint_transforms() -> (P list of (4, 4), F (4, 4))``,
        ``q_min``, ``q_max`` (rad) and ``qdot_max`` (rad/s).
    eTc : array_like, shape (4, 4), optional
        The camera in the flange frame (m); with it, ``camera_link`` is a fixed child of the
        flange (the tip of the chain), else the flange is the tip.
    camera_link : str, default "camera_optical_frame"
    effort : float, default 87
        Joint effort limit written in ``<limit>`` (N m; URDF requires one).

    Returns
    -------
    str
        Links ``base_link``, ``link1`` .. ``link<n>``, ``flange`` [, camera_link]; joints
        ``joint1`` .. ``joint<n>`` (revolute about z); a unit mass in each moving link so that
        MuJoCo's compiler accepts the file.
    """
    P, F = arm.joint_transforms()
    inertial = (
        '<inertial><mass value="1"/><origin xyz="0 0 0"/>'
        '<inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>'
    )
    lines = [f'<robot name="{arm.name}">', '  <link name="base_link"/>']
    parent = "base_link"
    for i, Pi in enumerate(P, start=1):
        lines.append(f'  <link name="link{i}">{inertial}</link>')
        lines.append(
            f'  <joint name="joint{i}" type="revolute"><parent link="{parent}"/>'
            f'<child link="link{i}"/>{_origin(Pi)}<axis xyz="0 0 1"/>'
            f'<limit lower="{float(arm.q_min[i - 1])!r}" upper="{float(arm.q_max[i - 1])!r}" '
            f'velocity="{float(arm.qdot_max[i - 1])!r}" effort="{float(effort)!r}"/></joint>'
        )
        parent = f"link{i}"
    lines.append(f'  <link name="flange">{inertial}</link>')
    lines.append(
        f'  <joint name="flange_joint" type="fixed"><parent link="{parent}"/>'
        f'<child link="flange"/>{_origin(np.asarray(F))}</joint>'
    )
    if eTc is not None:
        eTc = np.asarray(eTc, dtype=np.float64)
        if eTc.shape != (4, 4) or not np.all(np.isfinite(eTc)):
            raise ValueError("eTc: expected a finite (4, 4) pose")
        lines.append(f'  <link name="{camera_link}">{inertial}</link>')
        lines.append(
            f'  <joint name="camera_joint" type="fixed"><parent link="flange"/>'
            f'<child link="{camera_link}"/>{_origin(eTc)}</joint>'
        )
    lines.append("</robot>")
    return "\n".join(lines) + "\n"
