"""The arm scenes: an arm, a camera and a target in MuJoCo; a sensor, robot and clock.

A scene holds one MuJoCo model and its data. It is the runtime's *sensor* (``grab`` renders
the camera), *robot* (``state``, ``limits``, ``command_joint_velocities``, ``command_twist``,
``stop``) and *clock* (``now``, ``wait_until`` steps the physics with the last command held), and
it knows the ground truth (``true_cTo``, ``q``, ``qdot``, ``collision``).

Joint velocity interface (``interface``):

- ``'position'``: per joint a position servo whose reference integrates the commanded velocity
  (MuJoCo's ``intvelocity`` actuator, its reference clamped to the joint range) plus a velocity
  servo on the same command, i.e. the torque ``kp (q_ref - q) + kv (qdot_cmd - qdot)``: a
  position servo with velocity feed-forward, which follows a velocity ramp without the lag
  ``kv/kp qdot`` of a plain position servo.
- ``'velocity'``: MuJoCo velocity actuators alone, ``kv (qdot_cmd - qdot)``.

Both act on an arm whose gravity is compensated. Gains are scaled by the diagonal of the
joint-space inertia at the start configuration (``kp = w^2 M_ii``, ``kv = 2 w M_ii``, w =
``bandwidth``), so the same bandwidth holds for every joint and every arm;
docs/arm_in_the_loop.md gives the measured tracking of both interfaces.
"""

from __future__ import annotations

import math
import os

import numpy as np

from ... import _checks
from ..._core import Camera, inverse
from ...runtime.protocols import JointLimits, RobotState
from . import _camera, _gl, _targets
from ._arms import PANDA, UR5E, ArmDescription
from ._mjcf import arm_xml, quaternion

__all__ = ["ArmScene", "PandaScene", "UR5eScene"]

_INTERFACES = ("position", "velocity")
_CONFIGURATIONS = ("eye_in_hand", "eye_to_hand")
_LIMIT_OVERSHOOT = 0.02  # rad (m): how far past a joint's range its position reference may go
_SELF_LINKS = 4  # bodies this far apart in the chain are checked against each other
_INSIDE_MARGIN = 0.002  # m: a camera closer than this to the inside of a hand geom is in it


def _pose_of(xpos, xmat) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3] = np.asarray(xmat).reshape(3, 3)
    T[:3, 3] = xpos
    return T


def _inside(point, geom_type, size, aabb, mujoco) -> bool:
    """Is ``point`` (3,) (geom frame) inside the geom, within _INSIDE_MARGIN?"""
    g, p, m = mujoco.mjtGeom, np.asarray(point), _INSIDE_MARGIN
    geom_type = g(int(geom_type))
    if geom_type == g.mjGEOM_SPHERE:
        return np.linalg.norm(p) < size[0] + m
    if geom_type == g.mjGEOM_CAPSULE:
        axial = np.array([0.0, 0.0, np.clip(p[2], -size[1], size[1])])
        return np.linalg.norm(p - axial) < size[0] + m
    if geom_type == g.mjGEOM_CYLINDER:
        return abs(p[2]) < size[1] + m and np.hypot(p[0], p[1]) < size[0] + m
    if geom_type == g.mjGEOM_BOX:
        return bool(np.all(np.abs(p) < np.asarray(size) + m))
    if geom_type == g.mjGEOM_ELLIPSOID:
        return float(np.sum((p / (np.asarray(size) + m)) ** 2)) < 1.0
    if geom_type == g.mjGEOM_PLANE:
        return False
    centre, half = aabb[:3], aabb[3:]  # meshes and others: their bounding box
    return bool(np.all(np.abs(p - centre) < half + m))


class ArmScene:
    """A MuJoCo arm with a camera and a target: sensor, robot, clock and ground truth.

    Build one with ``PandaScene``, ``UR5eScene`` or ``ArmScene.from_mjcf`` (a user's model).
    Frames (docs/conventions.md): w the world, b the arm's base, e the end effector (the
    ``flange`` site of the library's arms), c the camera (OpenCV axes), o the target.

    Attributes
    ----------
    camera : Camera
    target : DotTarget, MarkerTarget, TexturedPlane, SegmentTarget or DiscTarget
    configuration : {'eye_in_hand', 'eye_to_hand'}
    interface : {'position', 'velocity'}
        The joint-velocity interface (module notes).
    model, data : mujoco.MjModel, mujoco.MjData
        The simulation, for anything the scene does not wrap.
    """

    def __init__(self, *args, **kwargs):
        raise TypeError("use PandaScene, UR5eScene or ArmScene.from_mjcf to build a scene")

    # -- construction ------------------------------------------------------------------------
    @classmethod
    def from_mjcf(
        cls,
        mjcf,
        camera: Camera,
        target,
        *,
        joint_names,
        camera_site: str,
        eTc=None,
        configuration: str = "eye_in_hand",
        q0=None,
        wTo=None,
        eTo=None,
        wTc=None,
        qdot_max=None,
        qddot_max=None,
        interface: str = "position",
        bandwidth: float = 50.0,
        shadows: bool = False,
        multisample: bool = False,
        table_z: float | None = None,
    ) -> ArmScene:
        """A scene from a user's MJCF (a file path or an XML string), e.g. a MuJoCo Menagerie arm.

        Parameters
        ----------
        mjcf : str or os.PathLike
            Path of an MJCF file (its meshes and includes found from its directory), or the
            XML itself (a string starting with '<').
        camera : Camera
            The camera (no skew); the model's offscreen buffer (``<visual><global offwidth
            offheight>``) must hold its image.
        target : imaging.DotTarget, imaging.MarkerTarget, TexturedPlane, SegmentTarget or DiscTarget
        joint_names : sequence of str
            The arm's hinge or slide joints, base to tip (their actuators are replaced by the
            scene's velocity interface; gravity is compensated on the bodies they move).
        camera_site : str
            The site of the end effector, frame e: the camera is mounted at ``eTc`` from it
            (eye-in-hand), or the target at ``eTo`` (eye-to-hand). The base frame b is the
            parent body of the first joint's body.
        eTc, wTo, eTo, wTc, q0, interface, bandwidth, shadows, multisample :
            As in ``PandaScene``; eTc defaults to the identity (the site's axes as the camera's
            OpenCV axes) and q0 to the model's qpos0.
        qdot_max, qddot_max : array_like, shape (n,), optional
            Joint speed (rad/s) and acceleration (rad/s^2) limits; default no limit (inf).
        table_z : float, optional
            Height (m, world z) of a table or floor the end effector and the camera must stay
            above (``collision``); default none. Contacts with the model's static geoms are
            reported either way.

        Raises
        ------
        ValueError
            Unknown ``joint_names`` or ``camera_site``, a ``camera`` larger than the offscreen
            buffer, and the errors of ``PandaScene``.
        """
        mujoco = _gl.import_mujoco()
        if isinstance(mjcf, (str, os.PathLike)) and not str(mjcf).lstrip().startswith("<"):
            if not os.path.isfile(mjcf):
                raise ValueError(f"mjcf: no such file {str(mjcf)!r}")
            spec = mujoco.MjSpec.from_file(os.fspath(mjcf))
        elif isinstance(mjcf, str):
            spec = mujoco.MjSpec.from_string(mjcf)
        else:
            raise TypeError(f"mjcf: expected a path or an XML string, got {type(mjcf).__name__}")
        if isinstance(joint_names, str):
            raise TypeError("joint_names: expected a sequence of joint names, got one string")
        joint_names = [str(name) for name in joint_names]
        if not joint_names:
            raise ValueError("joint_names: expected one or more joints")
        n = len(joint_names)
        limits = {}
        for key, value in (("qdot_max", qdot_max), ("qddot_max", qddot_max)):
            limits[key] = (
                np.full(n, np.inf)
                if value is None
                else _checks.real_array(value, key, (n,), finite=False)
            )
            if np.any(np.isnan(limits[key])) or np.any(limits[key] <= 0):
                raise ValueError(f"{key}: expected {n} limits > 0 (inf for none)")
        self = object.__new__(cls)
        if table_z is not None:
            self._table_z = _checks.real_number(table_z, "table_z")
        self._build(
            mujoco,
            spec,
            camera,
            target,
            joint_names=joint_names,
            camera_site=camera_site,
            eTc=np.eye(4) if eTc is None else eTc,
            configuration=configuration,
            q0=q0,
            wTo=wTo,
            eTo=eTo,
            wTc=wTc,
            qdot_max=limits["qdot_max"],
            qddot_max=limits["qddot_max"],
            interface=interface,
            bandwidth=bandwidth,
            shadows=shadows,
            multisample=multisample,
            own_model=False,
            name="ArmScene",
        )
        return self

    def _build(
        self,
        mujoco,
        spec,
        camera,
        target,
        *,
        joint_names,
        camera_site,
        eTc,
        configuration,
        q0,
        wTo,
        eTo,
        wTc,
        qdot_max,
        qddot_max,
        interface,
        bandwidth,
        shadows,
        multisample,
        own_model,
        name,
    ):
        self._mujoco = mujoco
        self._name = name
        self.camera = _camera.check_camera(camera)
        self.target = _targets.check_target(target)
        if configuration not in _CONFIGURATIONS:
            raise ValueError(f"configuration: unknown {configuration!r}; valid: {_CONFIGURATIONS}")
        if interface not in _INTERFACES:
            raise ValueError(f"interface: unknown {interface!r}; valid: {_INTERFACES}")
        self.configuration, self.interface = configuration, interface
        self._bandwidth = _checks.real_number(bandwidth, "bandwidth", minimum=0.0, strict=True)
        W, H = camera.width, camera.height

        # The user's model alone: names, the site's pose in its body, the base.
        try:
            bare = spec.compile()
        except Exception as error:
            raise ValueError(f"mjcf: MuJoCo cannot compile it ({error})") from None
        known = [bare.joint(j).name for j in range(bare.njnt)]
        missing = [j for j in joint_names if j not in known]
        if missing:
            raise ValueError(f"joint_names: {missing} not in the model (its joints: {known})")
        joint_ids = [bare.joint(j).id for j in joint_names]
        bad = [
            j
            for j, k in zip(joint_names, joint_ids)
            if int(bare.jnt_type[k])
            not in (int(mujoco.mjtJoint.mjJNT_HINGE), int(mujoco.mjtJoint.mjJNT_SLIDE))
        ]
        if bad:
            raise ValueError(f"joint_names: {bad} are not hinge or slide joints")
        sites = [bare.site(s).name for s in range(bare.nsite)]
        if not isinstance(camera_site, str) or camera_site not in sites:
            raise ValueError(f"camera_site: {camera_site!r} not in the model (its sites: {sites})")
        site_id = bare.site(camera_site).id
        site_body = int(bare.site_bodyid[site_id])
        body_T_e = np.eye(4)
        body_T_e[:3, 3] = bare.site_pos[site_id]
        R = np.zeros(9)
        mujoco.mju_quat2Mat(R, bare.site_quat[site_id])
        body_T_e[:3, :3] = R.reshape(3, 3)
        first_body = int(bare.jnt_bodyid[joint_ids[0]])
        base_body = int(bare.body_parentid[first_body])
        offscreen = (bare.vis.global_.offwidth, bare.vis.global_.offheight)
        if not own_model and (W > offscreen[0] or H > offscreen[1]):
            raise ValueError(
                f"camera: its {W} x {H} image does not fit the model's offscreen buffer "
                f'{offscreen[0]} x {offscreen[1]}: set <visual><global offwidth="{W}" '
                f'offheight="{H}"/> in the MJCF'
            )
        q_min = np.array(
            [bare.jnt_range[k, 0] if bare.jnt_limited[k] else -np.inf for k in joint_ids]
        )
        q_max = np.array(
            [bare.jnt_range[k, 1] if bare.jnt_limited[k] else np.inf for k in joint_ids]
        )
        self._limits = JointLimits(q_min, q_max, np.asarray(qdot_max), np.asarray(qddot_max))
        q0 = (
            bare.qpos0[bare.jnt_qposadr[joint_ids]].copy()
            if q0 is None
            else _checks.real_array(q0, "q0", (len(joint_ids),))
        )
        if np.any(q0 < q_min) or np.any(q0 > q_max):
            raise ValueError("q0: outside the joint range")
        self._q0 = q0

        # What the scene adds: the velocity interface, gravity compensation, camera, target.
        spec_body = {b.name: b for b in spec.bodies}
        body_names = [bare.body(b).name for b in range(bare.nbody)]
        arm_bodies = [b for b in range(bare.nbody) if self._descends(bare, b, first_body)]
        needed = {body_names[b] for b in arm_bodies + [base_body, site_body]}
        if "" in needed or len(set(body_names)) != len(body_names):
            raise ValueError("mjcf: the arm's bodies must have names, each its own")
        for b in arm_bodies:
            spec_body[body_names[b]].gravcomp = 1.0
        for actuator in list(spec.actuators):
            if actuator.target in joint_names:
                if hasattr(spec, "delete"):
                    spec.delete(actuator)
                else:  # MuJoCo 3.3
                    actuator.delete()
        spec.visual.global_.offwidth = max(offscreen[0], W)
        spec.visual.global_.offheight = max(offscreen[1], H)
        spec.visual.quality.shadowsize = 4096 if shadows else 0
        spec.visual.quality.offsamples = 4 if multisample else 0
        self._shadows = bool(shadows)
        eTc = _checks.pose(eTc, "eTc")
        if configuration == "eye_in_hand":
            if eTo is not None or wTc is not None:
                raise ValueError("eTo, wTc: only for configuration='eye_to_hand'")
            mount, mount_T_c = spec_body[body_names[site_body]], body_T_e @ eTc
        else:
            if wTo is not None:
                raise ValueError("wTo: only for configuration='eye_in_hand' (give eTo and wTc)")
            mount, mount_T_c = spec.worldbody, None  # placed below, once the hand is known
        intrinsics = _camera.mujoco_intrinsics(camera)

        # Gains are set once the model is compiled (_set_gains): they scale with its inertia.
        if interface == "position":
            for joint, jid in zip(joint_names, joint_ids):
                servo = spec.add_actuator(name=f"vs_position_{joint}", target=joint)
                servo.trntype = mujoco.mjtTrn.mjTRN_JOINT
                servo.dyntype = mujoco.mjtDyn.mjDYN_INTEGRATOR  # reference = integral of ctrl
                servo.gaintype = mujoco.mjtGain.mjGAIN_FIXED
                servo.biastype = mujoco.mjtBias.mjBIAS_AFFINE
                if bare.jnt_limited[jid]:
                    # The reference may pass the range by a little, so that a joint driven to
                    # its limit presses on it (MuJoCo's soft stop) and is seen there.
                    servo.actlimited = mujoco.mjtLimited.mjLIMITED_TRUE
                    servo.actrange = list(
                        bare.jnt_range[jid] + [-_LIMIT_OVERSHOOT, _LIMIT_OVERSHOOT]
                    )
                else:
                    servo.actlimited = mujoco.mjtLimited.mjLIMITED_FALSE
        for joint in joint_names:
            servo = spec.add_actuator(name=f"vs_velocity_{joint}", target=joint)
            servo.trntype = mujoco.mjtTrn.mjTRN_JOINT
            servo.gaintype = mujoco.mjtGain.mjGAIN_FIXED
            servo.biastype = mujoco.mjtBias.mjBIAS_AFFINE

        # eye_to_hand: the target on the hand; wTc from the target at q0 when not given.
        if configuration == "eye_to_hand":
            eTo = _default_eTo(own_model) if eTo is None else _checks.pose(eTo, "eTo")
            target_parent, parent_T_o = spec_body[body_names[site_body]], body_T_e @ eTo
        else:
            target_parent, parent_T_o = spec.worldbody, None

        # A first compile with the camera and the target deferred gives the poses at q0.
        model, data = self._compile(mujoco, spec, joint_names, q0)
        wTe0 = _pose_of(data.site_xpos[site_id], data.site_xmat[site_id])
        if configuration == "eye_in_hand":
            wTc0 = _pose_of(data.xpos[site_body], data.xmat[site_body]) @ mount_T_c
            wTo = _default_wTo(wTc0, self.target) if wTo is None else _checks.pose(wTo, "wTo")
            parent_T_o = wTo
        else:
            wTo0 = wTe0 @ eTo
            if wTc is None:
                wTc = wTo0 @ inverse(_translation_z(0.35))
            mount_T_c = _checks.pose(wTc, "wTc")
        site_c = mount.add_site(
            name="vs_camera", pos=mount_T_c[:3, 3], quat=quaternion(mount_T_c[:3, :3])
        )
        site_c.size = [0.004, 0, 0]
        cam = mount.add_camera(
            name="vs_camera",
            pos=mount_T_c[:3, 3],
            quat=quaternion(mount_T_c[:3, :3] @ _camera.MRC),
        )
        for key, value in intrinsics.items():
            setattr(cam, key, value)
        body_o = target_parent.add_body(
            name="vs_target", pos=parent_T_o[:3, 3], quat=quaternion(parent_T_o[:3, :3])
        )
        _targets.add_target(
            mujoco, spec, body_o, self.target, moving=configuration == "eye_to_hand"
        )
        self._spec = spec
        self.model, self.data = self._compile(mujoco, spec, joint_names, q0)
        m = self.model
        # Ids by name: the added camera site and target body may renumber the model's.
        self._site_e = m.site(camera_site).id
        self._site_c = m.site("vs_camera").id
        self._camera_id = m.camera("vs_camera").id
        _camera.match_intrinsics(mujoco, m, self.data, self._camera_id, self.camera)
        self._target_body = m.body("vs_target").id
        self._base_body = m.body(body_names[base_body]).id
        self._site_body = m.body(body_names[site_body]).id
        self._arm_bodies = {m.body(body_names[b]).id for b in arm_bodies}
        joint_ids = [m.joint(j).id for j in joint_names]
        self._qadr = m.jnt_qposadr[joint_ids]
        self._dadr = m.jnt_dofadr[joint_ids]
        self._n = len(joint_ids)
        self._position_ids, self._velocity_ids = _actuator_ids(m, joint_names, interface)
        self._set_gains()
        self._qdot_cmd = np.zeros(self._n)
        self._renderer = None
        self._fk_data = None  # link_origins' copy of the state, made when first asked
        self._maps = _camera.distortion_maps(self.camera)

        self._self_pairs = self._self_collision_pairs()
        if configuration == "eye_in_hand":
            self._check_camera_outside_hand(eTc)
        self._check_target_in_view()

    @staticmethod
    def _descends(model, body: int, ancestor: int) -> bool:
        while body > 0:
            if body == ancestor:
                return True
            body = int(model.body_parentid[body])
        return ancestor == 0

    def _compile(self, mujoco, spec, joint_names, q0):
        model = spec.compile()
        data = mujoco.MjData(model)
        qadr = model.jnt_qposadr[[model.joint(j).id for j in joint_names]]
        data.qpos[qadr] = q0
        position, _ = _actuator_ids(model, joint_names, self.interface)
        if position:
            data.act[model.actuator_actadr[position]] = q0
        mujoco.mj_forward(model, data)
        return model, data

    def _set_gains(self) -> None:
        mujoco, m, d = self._mujoco, self.model, self.data
        M = np.zeros((m.nv, m.nv))
        try:
            mujoco.mj_fullM(m, d, M)
        except TypeError:  # MuJoCo 3.x: mj_fullM(m, dst, qM)
            mujoco.mj_fullM(m, M, d.qM)
        inertia = np.diag(M)[self._dadr]
        w = self._bandwidth
        kp, kv = w * w * inertia, 2.0 * w * inertia
        position, velocity = self._position_ids, self._velocity_ids
        if position:
            m.actuator_gainprm[position, 0] = kp
            m.actuator_biasprm[position, 1] = -kp
            m.actuator_biasprm[position, 2] = 0.0
        m.actuator_gainprm[velocity, 0] = kv
        m.actuator_biasprm[velocity, 1] = 0.0
        m.actuator_biasprm[velocity, 2] = -kv
        self._kp, self._kv = kp, kv

    def _self_collision_pairs(self) -> list[tuple[int, int]]:
        """Pairs of colliding geoms (contype or conaffinity set) of the arm and its base, on
        bodies at least _SELF_LINKS apart in the chain and apart at the start: neighbouring
        links overlap at their joints by design, distant ones only when the arm folds on itself."""
        m, d, mujoco = self.model, self.data, self._mujoco
        bodies = self._arm_bodies | {self._base_body}
        bodies.discard(self._target_body)

        def depth(b):
            k = 0
            while b > 0:
                b, k = int(m.body_parentid[b]), k + 1
            return k

        geoms = [
            g
            for g in range(m.ngeom)
            if int(m.geom_bodyid[g]) in bodies and (m.geom_contype[g] or m.geom_conaffinity[g])
        ]
        fromto = np.zeros(6)
        pairs = []
        for i, g1 in enumerate(geoms):
            for g2 in geoms[i + 1 :]:
                b1, b2 = int(m.geom_bodyid[g1]), int(m.geom_bodyid[g2])
                if abs(depth(b1) - depth(b2)) < _SELF_LINKS:
                    continue
                if mujoco.mj_geomDistance(m, d, g1, g2, 0.01, fromto) > 0.0:
                    pairs.append((g1, g2))
        return pairs

    def _check_camera_outside_hand(self, eTc) -> None:
        m, d, mujoco = self.model, self.data, self._mujoco
        p_w = d.site_xpos[self._site_c]
        for g in range(m.ngeom):
            body = int(m.geom_bodyid[g])
            if body != self._site_body and not self._descends(m, body, self._site_body):
                continue
            if body == self._target_body:
                continue
            p = d.geom_xmat[g].reshape(3, 3).T @ (p_w - d.geom_xpos[g])
            if _inside(p, m.geom_type[g], m.geom_size[g], m.geom_aabb[g], mujoco):
                raise ValueError(
                    f"eTc: puts the camera inside the hand (geom {m.geom(g).name or g!r}); "
                    f"move it out along the flange's z axis"
                )

    def _check_target_in_view(self) -> None:
        points_c = _apply(self.true_cTo(), _targets.target_points(self.target))
        if np.any(points_c[:, 2] <= 1e-6):
            raise ValueError("target: behind the camera at the start (check wTo/eTo, q0, eTc)")
        pixels = self.camera.project(points_c)
        W, H = self.camera.width, self.camera.height
        out = (
            (pixels[:, 0] < 0)
            | (pixels[:, 0] > W - 1)
            | (pixels[:, 1] < 0)
            | (pixels[:, 1] > H - 1)
        )
        if np.any(out):
            raise ValueError(
                f"target: {int(out.sum())} of {len(out)} of its points are outside the camera's "
                f"view at the start (check wTo/eTo, q0, eTc)"
            )

    def true_in_view(self) -> bool:
        """Ground truth: are all the target's points in front of the camera and in its image?"""
        points_c = _apply(self.true_cTo(), _targets.target_points(self.target))
        if np.any(points_c[:, 2] <= 1e-6):
            return False
        pixels = self.camera.project(points_c)
        W, H = self.camera.width, self.camera.height
        return bool(
            np.all((pixels[:, 0] >= 0) & (pixels[:, 0] <= W - 1))
            and np.all((pixels[:, 1] >= 0) & (pixels[:, 1] <= H - 1))
        )

    def __repr__(self) -> str:
        target = type(self.target).__name__
        return (
            f"{self._name}(camera={self.camera.width}x{self.camera.height}, target={target}, "
            f"configuration={self.configuration!r}, interface={self.interface!r}, "
            f"joints={self._n}, t={self.now():.3f} s)"
        )

    # -- ground truth ------------------------------------------------------------------------
    @property
    def n(self) -> int:
        """Number of joints the scene drives."""
        return self._n

    @property
    def q(self) -> np.ndarray:
        """Joint positions (n,), rad (or m for slide joints)."""
        return self.data.qpos[self._qadr].copy()

    @property
    def qdot(self) -> np.ndarray:
        """Joint velocities (n,), rad/s."""
        return self.data.qvel[self._dadr].copy()

    def wTc(self) -> np.ndarray:
        """Pose of the camera (OpenCV axes) in the world, (4, 4), from the physics."""
        return _pose_of(self.data.site_xpos[self._site_c], self.data.site_xmat[self._site_c])

    def wTe(self) -> np.ndarray:
        """Pose of the end effector (frame e) in the world, (4, 4)."""
        return _pose_of(self.data.site_xpos[self._site_e], self.data.site_xmat[self._site_e])

    def wTo(self) -> np.ndarray:
        """Pose of the target in the world, (4, 4)."""
        b = self._target_body
        return _pose_of(self.data.xpos[b], self.data.xmat[b])

    def wTb(self) -> np.ndarray:
        """Pose of the arm's base (frame b) in the world, (4, 4)."""
        b = self._base_body
        return _pose_of(self.data.xpos[b], self.data.xmat[b])

    def true_cTo(self) -> np.ndarray:
        """Pose of the target in the camera frame (4, 4), from the physics."""
        return inverse(self.wTc()) @ self.wTo()

    def bTe(self) -> np.ndarray:
        """Forward kinematics: the end effector in the base frame (4, 4)."""
        return inverse(self.wTb()) @ self.wTe()

    def link_origins(self, q=None) -> np.ndarray:
        """The arm drawn as a polyline: its bodies' origins from the base to the end effector.

        MuJoCo's own forward kinematics (``mj_kinematics``) of the arm at ``q``, on a copy of
        the simulation's state, so that the physics is untouched.

        Parameters
        ----------
        q : array_like, shape (n,), optional
            Joint positions (rad or m); default the physics' ``q`` now.

        Returns
        -------
        numpy.ndarray, shape (k, 3)
            In the base frame b (m): the base body's origin, every body of the chain to the
            end effector's body, then the end effector's origin (the last row: ``bTe(q)``'s
            translation).
        """
        mujoco, m = self._mujoco, self.model
        if self._fk_data is None:
            chain, body = [], self._site_body
            while body != self._base_body and body > 0:
                chain.append(body)
                body = int(m.body_parentid[body])
            self._fk_chain = [self._base_body] + chain[::-1]
            self._fk_data = mujoco.MjData(m)
        scratch = self._fk_data
        scratch.qpos[:] = self.data.qpos
        if q is not None:
            scratch.qpos[self._qadr] = _checks.real_array(q, "q", (self._n,))
        mujoco.mj_kinematics(m, scratch)
        b = self._base_body
        bRw = scratch.xmat[b].reshape(3, 3).T
        w_points = np.vstack([scratch.xpos[self._fk_chain], scratch.site_xpos[self._site_e]])
        return (w_points - scratch.xpos[b]) @ bRw.T

    def _site_jacobian(self, site: int) -> np.ndarray:
        mujoco, m, d = self._mujoco, self.model, self.data
        jacp, jacr = np.zeros((3, m.nv)), np.zeros((3, m.nv))
        mujoco.mj_jacSite(m, d, jacp, jacr, site)
        sRw = d.site_xmat[site].reshape(3, 3).T
        return np.vstack([sRw @ jacp[:, self._dadr], sRw @ jacr[:, self._dadr]])

    def eJe(self) -> np.ndarray:
        """Jacobian (6, n) of the end effector's twist (v, omega) in frame e: twist_e = eJe qdot."""
        return self._site_jacobian(self._site_e)

    def camera_jacobian(self) -> np.ndarray:
        """Jacobian (6, n) of the camera's twist (v, omega) in the camera frame (OpenCV axes).

        From ``mj_jacSite`` at the camera's site, rotated into the camera frame. Eye-to-hand the
        camera does not move and the Jacobian is zero.
        """
        return self._site_jacobian(self._site_c)

    def collision(self) -> str | None:
        """None while the arm touches nothing, else what it touches (a sentence).

        Reported: a contact between a moving body of the arm and a static geom of the scene
        (the table, a floor) other than the arm's own base; two links at least four bodies
        apart in the chain (or a link and the base) that touch, when they were apart at the
        start (``mj_geomDistance``; neighbouring links overlap at their joints by design); and
        the end effector or the camera below the table top (z = 0 of the world for the
        library's arms).
        """
        m, d = self.model, self.data
        for contact in d.contact[: d.ncon]:
            b1, b2 = int(m.geom_bodyid[contact.geom1]), int(m.geom_bodyid[contact.geom2])
            for arm, other, g in ((b1, b2, contact.geom2), (b2, b1, contact.geom1)):
                if (
                    arm in self._arm_bodies
                    and m.body_weldid[other] == 0
                    and other != self._base_body
                    and contact.dist < 0
                ):
                    return f"{m.body(arm).name} touches {m.geom(g).name or 'a static geom'}"
        fromto = np.zeros(6)
        for g1, g2 in self._self_pairs:
            if self._mujoco.mj_geomDistance(m, d, g1, g2, 0.01, fromto) < 0.0:
                b1, b2 = m.body(int(m.geom_bodyid[g1])).name, m.body(int(m.geom_bodyid[g2])).name
                return f"{b1} touches {b2} (the arm folded on itself)"
        for label, site in (("end effector", self._site_e), ("camera", self._site_c)):
            if d.site_xpos[site][2] < self._table_z:
                return f"the {label} is below the table top"
        return None

    _table_z = -np.inf  # the library's arms stand on a table at z = 0 (set by their scenes)

    # -- robot -------------------------------------------------------------------------------
    @property
    def limits(self) -> JointLimits:
        """Joint range, speed and acceleration limits (JointLimits of (n,) arrays)."""
        return self._limits

    def state(self) -> RobotState:
        """The joint state, bTe and eJe now (RobotState)."""
        return RobotState(self.now(), self.q, self.qdot, self.bTe(), self.eJe())

    def command_joint_velocities(self, qdot) -> None:
        """Hold the joint velocities ``qdot`` (n,), rad/s, until the next command."""
        self._qdot_cmd = _checks.real_array(qdot, "qdot", (self._n,)).copy()

    def command_twist(self, twist_e) -> None:
        """Hold the end-effector twist ``twist_e`` (6,) (v, omega) in frame e: the joint
        velocities of least norm that give it, ``pinv(eJe) twist_e``."""
        twist_e = _checks.real_array(twist_e, "twist_e", (6,))
        self._qdot_cmd = np.linalg.pinv(self.eJe(), rcond=1e-6) @ twist_e

    def stop(self) -> None:
        """Command zero joint velocities (the position interface holds the pose)."""
        self._qdot_cmd = np.zeros(self._n)

    @property
    def commanded(self) -> np.ndarray:
        """The joint velocities (n,) being held, rad/s."""
        return self._qdot_cmd.copy()

    # -- clock -------------------------------------------------------------------------------
    @property
    def timestep(self) -> float:
        """Physics time step, s."""
        return float(self.model.opt.timestep)

    def now(self) -> float:
        """Simulated time, s."""
        return float(self.data.time)

    def wait_until(self, t) -> None:
        """Step the physics, the last command held, until the time reaches ``t`` (s)."""
        t = _checks.real_number(t, "t")
        steps = math.ceil((t - self.data.time) / self.model.opt.timestep - 1e-9)
        if steps <= 0:
            return
        ctrl = self.data.ctrl
        if self._position_ids:
            ctrl[self._position_ids] = self._qdot_cmd  # integrated into the position reference
        ctrl[self._velocity_ids] = self._qdot_cmd
        self._mujoco.mj_step(self.model, self.data, steps)
        # mj_step leaves poses and Jacobians of the state before its last integration.
        self._mujoco.mj_forward(self.model, self.data)

    def step(self, qdot, dt) -> None:
        """Hold ``qdot`` (n,), rad/s, for ``dt`` s of physics."""
        dt = _checks.real_number(dt, "dt", minimum=0.0)
        self.command_joint_velocities(qdot)
        self.wait_until(self.now() + dt)

    def reset(self, q0=None) -> None:
        """Back to time 0 at ``q0`` (n,) (default the start configuration), at rest."""
        q0 = self._q0 if q0 is None else _checks.real_array(q0, "q0", (self._n,))
        self._mujoco.mj_resetData(self.model, self.data)
        self.data.qpos[self._qadr] = q0
        if self._position_ids:
            self.data.act[self.model.actuator_actadr[self._position_ids]] = q0
        self._qdot_cmd = np.zeros(self._n)
        self._mujoco.mj_forward(self.model, self.data)

    # -- sensor ------------------------------------------------------------------------------
    def render(self) -> np.ndarray:
        """The camera's image now: uint8 (H, W, 3), BGR (OpenCV's order), distorted by the
        camera's lens model when it has one."""
        if self._renderer is None:
            self._renderer = _gl.make_renderer(
                self._mujoco, self.model, self.camera.height, self.camera.width
            )
            flags = self._renderer.scene.flags
            flags[self._mujoco.mjtRndFlag.mjRND_SHADOW] = self._shadows
            self._rgb = np.empty((self.camera.height, self.camera.width, 3), np.uint8)
        import cv2

        self._renderer.update_scene(self.data, camera=self._camera_id)
        rgb = self._renderer.render(out=self._rgb)
        if self._maps is not None:
            rgb = cv2.remap(
                rgb, self._maps[0], self._maps[1], cv2.INTER_LINEAR, cv2.BORDER_REPLICATE
            )
        # A new array every frame (the caller may keep it); cvtColor costs 0.04 ms where a
        # reversed-stride copy took 1.8 ms.
        return cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR)

    def render_view(
        self,
        width: int = 320,
        height: int = 240,
        *,
        lookat=None,
        distance: float = 1.8,
        azimuth: float = 135.0,
        elevation: float = -20.0,
    ) -> np.ndarray:
        """A view of the whole scene (arm, target, camera) from a free camera, for figures.

        Parameters
        ----------
        width, height : int
            Image size, pixels (at most the model's offscreen buffer).
        lookat : array_like, shape (3,), optional
            The point looked at, world frame, m; default 0.1 m above the centroid of the base,
            the target and the end effector.
        distance : float
            From ``lookat``, m.
        azimuth, elevation : float
            Viewing direction, degrees (MuJoCo's free camera).

        Returns
        -------
        numpy.ndarray, uint8, shape (height, width, 3)
            BGR, never distorted.
        """
        mujoco = self._mujoco
        width = _checks.integer(width, "width", minimum=1)
        height = _checks.integer(height, "height", minimum=1)
        buffer = (self.model.vis.global_.offwidth, self.model.vis.global_.offheight)
        if width > buffer[0] or height > buffer[1]:
            raise ValueError(
                f"width, height: {width} x {height} exceeds the offscreen buffer "
                f"{buffer[0]} x {buffer[1]}"
            )
        key = (width, height)
        views = self.__dict__.setdefault("_views", {})
        if key not in views:
            views[key] = _gl.make_renderer(mujoco, self.model, height, width)
            views[key].scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = self._shadows
        free = mujoco.MjvCamera()
        free.type = mujoco.mjtCamera.mjCAMERA_FREE
        free.lookat[:] = (
            (self.wTb()[:3, 3] + self.wTo()[:3, 3] + self.wTe()[:3, 3]) / 3.0 + [0, 0, 0.1]
            if lookat is None
            else _checks.real_array(lookat, "lookat", (3,))
        )
        free.distance = _checks.real_number(distance, "distance", minimum=0.0, strict=True)
        free.azimuth = _checks.real_number(azimuth, "azimuth")
        free.elevation = _checks.real_number(elevation, "elevation")
        views[key].update_scene(self.data, camera=free)
        import cv2

        return cv2.cvtColor(views[key].render(), cv2.COLOR_RGB2BGR)

    def grab(self) -> tuple[np.ndarray, float]:
        """Sensor: the rendered image (``render``) and the simulated time it was taken, s."""
        return self.render(), self.now()

    def close(self) -> None:
        """Free the renderer's GL context (the scene can render again later)."""
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
        for view in self.__dict__.pop("_views", {}).values():
            view.close()

    def __del__(self):
        try:
            self.close()
        except Exception:
            pass


def _actuator_ids(model, joint_names, interface) -> tuple[list[int], list[int]]:
    """Ids of the scene's position-reference and velocity actuators, in joint order."""
    position = (
        [model.actuator(f"vs_position_{j}").id for j in joint_names]
        if interface == "position"
        else []
    )
    return position, [model.actuator(f"vs_velocity_{j}").id for j in joint_names]


def _apply(T: np.ndarray, points: np.ndarray) -> np.ndarray:
    return points @ T[:3, :3].T + T[:3, 3]


def _translation_z(z: float) -> np.ndarray:
    T = np.eye(4)
    T[2, 3] = z
    return T


def _default_wTo(wTc: np.ndarray, target) -> np.ndarray:
    """The target on the table where the optical axis meets it, cRo = I, raised so that its
    lowest point (a dot's radius included) is 1 mm above the table top."""
    z_axis, origin = wTc[:3, 2], wTc[:3, 3]
    if z_axis[2] > -1e-3:
        raise ValueError("wTo: the camera does not look down at the table at q0; give wTo")
    heights = _targets.target_points(target) @ wTc[:3, :3].T[:, 2]
    extent = getattr(target, "radius", 0.0)
    height = 0.001 + max(0.0, -float(heights.min()) + extent)
    s = (height - origin[2]) / z_axis[2]
    T = wTc.copy()
    T[:3, 3] = origin + s * z_axis
    return T


def _default_eTo(own_model: bool) -> np.ndarray:
    """The target just beyond the hand, facing away from it (o's -z along e's +z)."""
    T = np.diag([1.0, -1.0, -1.0, 1.0])
    T[2, 3] = 0.06 if own_model else 0.02
    return T


def _own(
    cls,
    self,
    arm: ArmDescription,
    camera,
    target,
    eTc,
    configuration,
    q0,
    wTo,
    eTo,
    wTc,
    interface,
    bandwidth,
    shadows,
    multisample,
    timestep,
):
    mujoco = _gl.import_mujoco()
    timestep = _checks.real_number(timestep, "timestep", minimum=0.0, strict=True)
    spec = mujoco.MjSpec.from_string(arm_xml(arm, timestep=timestep))
    if eTc is None:
        eTc = _translation_z(0.06)
    self._table_z = 0.0
    self._build(
        mujoco,
        spec,
        camera,
        target,
        joint_names=[f"joint{i + 1}" for i in range(arm.n)],
        camera_site="flange",
        eTc=eTc,
        configuration=configuration,
        q0=arm.q_home if q0 is None else q0,
        wTo=wTo,
        eTo=eTo,
        wTc=wTc,
        qdot_max=arm.qdot_max,
        qddot_max=arm.qddot_max,
        interface=interface,
        bandwidth=bandwidth,
        shadows=shadows,
        multisample=multisample,
        own_model=True,
        name=cls.__name__,
    )
    self.arm = arm


class PandaScene(ArmScene):
    """A Franka Emika Panda on a table with a camera and a target (``ArmScene``).

    The arm of ``PANDA``: Franka's modified-DH kinematics, joint ranges, speed and acceleration
    limits; capsule links, a box hand, gravity compensated.

    Parameters
    ----------
    camera : Camera
        Intrinsics and size of the rendered images (fx != fy and any principal point; no skew);
        a camera with lens distortion gets distorted images.
    target : imaging.DotTarget, imaging.MarkerTarget, TexturedPlane, SegmentTarget or DiscTarget
    eTc : array_like, shape (4, 4), optional
        Eye-in-hand: the camera (OpenCV axes) on the flange; default 6 cm along the flange's z,
        just beyond the hand, looking where the flange points.
    configuration : {'eye_in_hand', 'eye_to_hand'}
    q0 : array_like, shape (7,), optional
        Start configuration, rad; default ``PANDA.q_home`` (the hand pointing down).
    wTo : array_like, shape (4, 4), optional
        Eye-in-hand: the target in the world; default on the table where the camera's optical
        axis meets it at q0, with cRo = I, its lowest point 1 mm above the table.
    eTo : array_like, shape (4, 4), optional
        Eye-to-hand: the target on the flange; default 6 cm beyond the flange, facing away.
    wTc : array_like, shape (4, 4), optional
        Eye-to-hand: the fixed camera in the world; default 0.35 m in front of the target at q0,
        looking at it.
    interface : {'position', 'velocity'}
        The joint-velocity interface (module notes of ``visualservo.sim.mujoco._scene``).
    bandwidth : float
        Servo bandwidth w, rad/s: kp = w^2 M_ii, kv = 2 w M_ii.
    shadows, multisample : bool
        Render shadows and 4x multisampling (off: several times faster on a CPU renderer).
    timestep : float
        Physics time step, s.

    Raises
    ------
    ValueError
        A camera with skew, an eTc that puts the camera inside the hand, a target not wholly in
        the camera's view at the start, a q0 outside the joint range, bad poses (each naming
        the argument). RuntimeError from ``render`` when no headless OpenGL starts.
    """

    def __init__(
        self,
        camera: Camera,
        target,
        eTc=None,
        configuration: str = "eye_in_hand",
        q0=None,
        *,
        wTo=None,
        eTo=None,
        wTc=None,
        interface: str = "position",
        bandwidth: float = 50.0,
        shadows: bool = False,
        multisample: bool = False,
        timestep: float = 0.002,
    ):
        _own(
            PandaScene, self, PANDA, camera, target, eTc, configuration, q0, wTo, eTo, wTc,
            interface, bandwidth, shadows, multisample, timestep,
        )  # fmt: skip


class UR5eScene(ArmScene):
    """A Universal Robots UR5e on a table with a camera and a target (``ArmScene``).

    The arm of ``UR5E``: UR's standard-DH kinematics, +-360 deg joints, 180 deg/s. Parameters
    as ``PandaScene`` (q0 of 6 joints, default ``UR5E.q_home``).
    """

    def __init__(
        self,
        camera: Camera,
        target,
        eTc=None,
        configuration: str = "eye_in_hand",
        q0=None,
        *,
        wTo=None,
        eTo=None,
        wTc=None,
        interface: str = "position",
        bandwidth: float = 50.0,
        shadows: bool = False,
        multisample: bool = False,
        timestep: float = 0.002,
    ):
        _own(
            UR5eScene, self, UR5E, camera, target, eTc, configuration, q0, wTo, eTo, wTc,
            interface, bandwidth, shadows, multisample, timestep,
        )  # fmt: skip
