"""Targets as MuJoCo geoms in the target's body (frame o of the object).

- ``imaging.DotTarget``: each dot a thin disc (a cylinder 0.2 mm thick, its axis along the
  dot's normal, its front face through the dot's centre) of the dot's grey level; coplanar dots
  facing -z get a white backing plate just behind them, so that they are dark on light
  whatever is behind the target.
- ``imaging.MarkerTarget``: the marker image drawn by ``cv2.aruco`` at run time (with its white
  quiet zone) as the texture of a plate.
- ``TexturedPlane`` (photometric servoing): its texture on a plate of its size.
- ``SegmentTarget`` (the line features): 3D segments as thin capsules; ``DiscTarget`` (the
  ellipse features): discs of their own centre, normal and radius, as ``shape_rendering`` takes
  them.
- ``perception.Board`` (camera and hand-eye calibration): ``Board.image`` (chessboard or
  ChArUco, one square of white margin) on a plate covering ``Board.extent``, so that the
  board's corner points (``Board.object_points``) lie where the texture draws them.

A plate is a plane geom (on a moving body, the hand: a thin box) facing -z of the object frame,
the side the library's targets face (a camera looking along +z of the object sees them); its
texture rows run along +y of the object and its columns along +x, as in ``TexturedPlane``.
Target geoms take no part in contacts.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from ... import _checks
from ..._core import TexturedPlane
from ...imaging.render import DotTarget, MarkerTarget
from ._mjcf import quaternion

__all__ = ["DiscTarget", "SegmentTarget", "add_target", "check_target", "target_points"]

# m: thin discs, their front face on the dot's plane. A 1-mm disc seen at 0.3 m under a tilt
# shows its rim on one side, which moved the centroid of a 4-px dot by about 0.1 px.
_DISC_HALF_THICKNESS = 0.0001
_PLATE_GAP = 0.0003  # m between a dot's plane and the front of its backing plate
_TEXELS_PER_BIT = 16  # marker texture resolution: each marker bit 16 x 16 texels


def _grey(value, name: str) -> float:
    return _checks.real_number(value, name, minimum=0.0, maximum=255.0) / 255.0


@dataclasses.dataclass(frozen=True)
class SegmentTarget:
    """3D line segments in the object frame, drawn as capsules of diameter ``width``.

    Parameters
    ----------
    segments : array_like, shape (n, 6)
        Each row (x1, y1, z1, x2, y2, z2): the ends of a segment, object frame, m (the layout of
        ``shape_rendering.render_lines``).
    width : float
        Diameter of the drawn segments, m (> 0).
    intensity : float
        Grey level of the segments, 0-255 (default 20: dark on the light table).
    """

    segments: np.ndarray
    width: float = 0.004
    intensity: float = 20.0

    def __post_init__(self):
        segments = _checks.real_array(self.segments, "segments", (None, 6))
        if len(segments) == 0:
            raise ValueError("segments: expected one or more segments")
        if np.any(np.linalg.norm(segments[:, 3:] - segments[:, :3], axis=1) < 1e-9):
            raise ValueError("segments: a segment has two equal ends")
        object.__setattr__(self, "segments", segments)
        object.__setattr__(
            self, "width", _checks.real_number(self.width, "width", minimum=0.0, strict=True)
        )
        _grey(self.intensity, "intensity")

    def __repr__(self) -> str:
        return f"SegmentTarget({len(self.segments)} segments, width={self.width:g} m)"

    @property
    def model_points(self) -> np.ndarray:
        """The segments' ends (2n, 3), object frame, m."""
        return self.segments.reshape(-1, 3)


@dataclasses.dataclass(frozen=True)
class DiscTarget:
    """Flat discs in the object frame, each its own centre, normal and radius.

    Parameters
    ----------
    discs : array_like, shape (n, 7)
        Each row (centre (3), normal (3), radius), object frame, m (the layout of
        ``shape_rendering.render_circles``); normals are normalised.
    intensity : float
        Grey level of the discs, 0-255 (default 20).
    """

    discs: np.ndarray
    intensity: float = 20.0

    def __post_init__(self):
        discs = _checks.real_array(self.discs, "discs", (None, 7)).copy()
        if len(discs) == 0:
            raise ValueError("discs: expected one or more discs")
        norms = np.linalg.norm(discs[:, 3:6], axis=1)
        if np.any(norms < 1e-12) or np.any(discs[:, 6] <= 0):
            raise ValueError("discs: normals must be non-zero and radii > 0")
        discs[:, 3:6] /= norms[:, None]
        object.__setattr__(self, "discs", discs)
        _grey(self.intensity, "intensity")

    def __repr__(self) -> str:
        return f"DiscTarget({len(self.discs)} discs)"

    @property
    def model_points(self) -> np.ndarray:
        """The discs' centres (n, 3), object frame, m."""
        return self.discs[:, :3]


_TARGETS = (DotTarget, MarkerTarget, TexturedPlane, SegmentTarget, DiscTarget)


_BOX_HALF_THICKNESS = 0.0005  # m: a plate on a moving body is a box this half-thick
_TEXELS_PER_SQUARE = 64  # board texture resolution: texels per square side


def _board_class():
    from ...perception._boards import Board

    return Board


def check_target(target, name: str = "target"):
    """The target, or TypeError naming ``name``."""
    if not isinstance(target, (*_TARGETS, _board_class())):
        raise TypeError(
            f"{name}: expected an imaging.DotTarget, imaging.MarkerTarget, TexturedPlane, "
            f"SegmentTarget, DiscTarget or perception.Board, got {type(target).__name__}"
        )
    return target


def target_points(target) -> np.ndarray:
    """Points (n, 3), object frame, m, that must be in view: dots, marker or plane corners, a
    board's corner points."""
    if isinstance(target, DotTarget):
        return target.points
    if isinstance(target, _board_class()):
        return target.object_points
    if isinstance(target, (MarkerTarget, SegmentTarget, DiscTarget)):
        return target.model_points
    hx, hy = 0.5 * target.width, 0.5 * target.height
    return np.array([[-hx, -hy, 0.0], [hx, -hy, 0.0], [hx, hy, 0.0], [-hx, hy, 0.0]])


def _z_to(normal: np.ndarray) -> np.ndarray:
    """A rotation taking +z to ``normal`` (unit)."""
    z = np.asarray(normal, float)
    helper = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = np.cross(helper, z)
    x /= np.linalg.norm(x)
    return np.column_stack([x, np.cross(z, x), z])


def _plate(
    mujoco,
    spec,
    body,
    name: str,
    grey: np.ndarray,
    half_x: float,
    half_y: float,
    centre=(0, 0),
    moving=False,
):
    """A textured plane geom of 2 half_x by 2 half_y facing -z of ``body``, centred on (x, y) =
    ``centre``: grey (rows, cols) uint8, row 0 at its -y edge, column 0 at its -x edge."""
    rows, cols = grey.shape
    # The plane geom faces its own +z: turned by pi about x, so its +y is the object's -y. Its
    # texture's first row lies at the geom's +y edge (measured on renders), the object's -y.
    rgb = np.repeat(np.ascontiguousarray(grey)[:, :, None], 3, axis=2)
    texture = spec.add_texture(
        name=f"{name}_texture",
        type=mujoco.mjtTexture.mjTEXTURE_2D,
        width=cols,
        height=rows,
        nchannel=3,
    )
    texture.data = rgb.tobytes()
    material = spec.add_material(name=f"{name}_material", texuniform=False, texrepeat=[1, 1])
    material.textures[mujoco.mjtTextureRole.mjTEXROLE_RGB] = f"{name}_texture"
    material.specular = 0.0
    material.shininess = 0.0
    if moving:
        # MuJoCo allows plane geoms in static bodies only: on a moving body a thin box, its
        # front face on z = 0 (a 2D texture covers each face of a box).
        body.add_geom(
            name=f"{name}_plate",
            type=mujoco.mjtGeom.mjGEOM_BOX,
            size=[half_x, half_y, _BOX_HALF_THICKNESS],
            pos=[float(centre[0]), float(centre[1]), _BOX_HALF_THICKNESS],
            quat=[0.0, 1.0, 0.0, 0.0],
            material=f"{name}_material",
            contype=0,
            conaffinity=0,
        )
        return
    body.add_geom(
        name=f"{name}_plate",
        type=mujoco.mjtGeom.mjGEOM_PLANE,
        size=[half_x, half_y, 0.01],
        pos=[float(centre[0]), float(centre[1]), 0.0],
        quat=[0.0, 1.0, 0.0, 0.0],
        material=f"{name}_material",
        contype=0,
        conaffinity=0,
    )


def add_target(mujoco, spec, body, target, name: str = "target", moving: bool = False) -> None:
    """Add the geoms of ``target`` to ``body`` (an MjsBody at frame o); module notes.
    ``moving``: the body rides on the arm (a board is then a thin box, not a plane)."""
    if isinstance(target, DotTarget):
        level = target.intensity / 255.0
        for k, (point, normal) in enumerate(zip(target.points, target.normals)):
            if target.shape == "sphere":
                body.add_geom(
                    name=f"{name}_dot{k}",
                    type=mujoco.mjtGeom.mjGEOM_SPHERE,
                    size=[target.radius, 0, 0],
                    pos=point,
                    rgba=[level, level, level, 1.0],
                    contype=0,
                    conaffinity=0,
                )
                continue
            body.add_geom(
                name=f"{name}_dot{k}",
                type=mujoco.mjtGeom.mjGEOM_CYLINDER,
                size=[target.radius, _DISC_HALF_THICKNESS, 0],
                pos=point - _DISC_HALF_THICKNESS * normal,
                quat=quaternion(_z_to(normal)),
                rgba=[level, level, level, 1.0],
                contype=0,
                conaffinity=0,
            )
        normals = target.normals
        flat = (
            np.allclose(normals, normals[0], atol=1e-9)
            and np.ptp(target.points @ normals[0]) < 1e-9
        )
        if flat and np.allclose(normals[0], [0.0, 0.0, -1.0], atol=1e-9):
            lo, hi = target.points.min(axis=0), target.points.max(axis=0)
            pad = 3.0 * target.radius
            half = 0.5 * (hi - lo) + pad
            centre = 0.5 * (hi + lo)
            body.add_geom(
                name=f"{name}_backing",
                type=mujoco.mjtGeom.mjGEOM_BOX,
                size=[half[0], half[1], 0.0005],
                pos=[centre[0], centre[1], centre[2] + _PLATE_GAP + 0.0005],
                rgba=[0.95, 0.95, 0.95, 1.0],
                contype=0,
                conaffinity=0,
            )
        return
    if isinstance(target, SegmentTarget):
        level = target.intensity / 255.0
        for k, segment in enumerate(target.segments):
            body.add_geom(
                name=f"{name}_segment{k}",
                type=mujoco.mjtGeom.mjGEOM_CAPSULE,
                size=[0.5 * target.width, 0, 0],
                fromto=segment,
                rgba=[level, level, level, 1.0],
                contype=0,
                conaffinity=0,
            )
        return
    if isinstance(target, DiscTarget):
        level = target.intensity / 255.0
        for k, disc in enumerate(target.discs):
            centre, normal, radius = disc[:3], disc[3:6], disc[6]
            body.add_geom(
                name=f"{name}_disc{k}",
                type=mujoco.mjtGeom.mjGEOM_CYLINDER,
                size=[radius, _DISC_HALF_THICKNESS, 0],
                pos=centre - _DISC_HALF_THICKNESS * normal,
                quat=quaternion(_z_to(normal)),
                rgba=[level, level, level, 1.0],
                contype=0,
                conaffinity=0,
            )
        return
    if isinstance(target, MarkerTarget):
        import cv2

        bits = target._bits
        marker = np.kron(target._texture, np.ones((_TEXELS_PER_BIT,) * 2, np.uint8))
        margin = int(round(target.margin * bits * _TEXELS_PER_BIT))
        grey = cv2.copyMakeBorder(marker, *(margin,) * 4, cv2.BORDER_CONSTANT, value=255)
        half = 0.5 * target.side * grey.shape[0] / marker.shape[0]
        _plate(mujoco, spec, body, name, grey, half, half, moving=moving)
        return
    if isinstance(target, _board_class()):
        x0, y0, x1, y1 = target.extent
        grey = target.image(_TEXELS_PER_SQUARE)
        centre = (0.5 * (x0 + x1), 0.5 * (y0 + y1))
        _plate(mujoco, spec, body, name, grey, 0.5 * (x1 - x0), 0.5 * (y1 - y0), centre, moving)
        return
    grey = np.clip(np.rint(np.asarray(target.texture) * 255.0), 0, 255).astype(np.uint8)
    _plate(mujoco, spec, body, name, grey, 0.5 * target.width, 0.5 * target.height, moving=moving)
