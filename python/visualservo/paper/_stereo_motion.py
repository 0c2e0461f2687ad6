"""Our reading of the stereo motion of Section 4.2: a seeded search over rotation axes and
translation directions of the paper's size (80.6 deg, 250 mm)."""

from __future__ import annotations

import math

import numpy as np

from .. import _core as core
from .. import paper, targets
from ._setups import StereoSetup


def _rpy(phi_deg, theta_deg, psi_deg) -> np.ndarray:
    """Rz(psi) Ry(theta) Rx(phi)."""
    a, b, c = np.radians([phi_deg, theta_deg, psi_deg])
    return core.rotation([0, 0, c]) @ core.rotation([0, b, 0]) @ core.rotation([a, 0, 0])


#: Angle (rad) of the paper's stereo rotation read as roll-pitch-yaw: 80.6 deg.
STEREO_ROTATION_ANGLE = float(np.linalg.norm(core.thetau(_rpy(72.0, 57.0, 50.0))))
STEREO_TRANSLATION_M = 0.25


def _stereo_border(rig, target, cTo) -> float | None:
    """Border distance (px) of the target in both images; None when a point is within 5 cm of
    the rig's plane or behind it (no usable image; docs/conventions.md)."""
    points = core.transform_points(cTo, target)
    if np.any(points[:, 2] <= 0.05):
        return None
    left, right = rig.project(points)
    return float(min(rig.camera.border_distance(left), rig.camera.border_distance(right)))


def stereo_candidates(setup: StereoSetup | None = None) -> list:
    """The seeded search behind `stereo_motion`: candidates sorted by decreasing border distance.

    Each candidate is (border_px, axis, direction, cTo) (border_px None when the square is
    at or behind the rig, last in the order): a rotation of STEREO_ROTATION_ANGLE
    about the unit `axis` and a translation of 0.25 m along the unit `direction`, both
    expressed in the desired cyclopean frame (dTc), drawn uniformly on the sphere.
    """
    setup = setup or StereoSetup()
    rig = paper.stereo_rig()
    square = targets.square(paper.STEREO_SQUARE_SIDE_M, center=True)
    cdTo = core.pose([0.0, 0.0, setup.desired_depth_m], [0.0, 0.0, 0.0])
    rng = np.random.default_rng(setup.motion_seed)
    out = []
    for _ in range(setup.motion_samples):
        axis = rng.normal(size=3)
        axis /= np.linalg.norm(axis)
        direction = rng.normal(size=3)
        direction /= np.linalg.norm(direction)
        dTc = core.pose(STEREO_TRANSLATION_M * direction, STEREO_ROTATION_ANGLE * axis)
        cTo = core.inverse(dTc) @ cdTo
        out.append((_stereo_border(rig, square, cTo), axis, direction, cTo))
    out.sort(key=lambda c: math.inf if c[0] is None else -c[0])
    return out


def stereo_motion(setup: StereoSetup | None = None) -> dict:
    """Our reading of the stereo motion of Section 4.2 (the paper gives only its size).

    Read as roll-pitch-yaw, (72, 57, 50) deg is a rotation of 80.6 deg about an axis far from
    the optical axis; with the rig's narrow view (+-18 x +-12.5 deg) such a tilt with a 250 mm
    translation cannot keep the 11 cm square in both images at both ends. We keep the size of
    the motion (80.6 deg total, 250 mm) and choose its axis and direction: the desired pose
    has the square facing the rig, centred, `desired_depth_m` ahead; among
    `motion_samples` seeded draws of rotation axis and translation direction we take the one
    whose initial view keeps the target farthest from the borders of both images.

    Returns
    -------
    dict
        cTo, cdTo (4, 4), axis and direction (3,) in the desired frame, rotation_deg,
        translation_m, border_px (initial view), tilt_deg (angle between the rotation axis and
        the optical axis).
    """
    setup = setup or StereoSetup()
    border, axis, direction, cTo = stereo_candidates(setup)[0]
    return dict(
        cTo=cTo,
        cdTo=core.pose([0.0, 0.0, setup.desired_depth_m], [0.0, 0.0, 0.0]),
        axis=axis,
        direction=direction,
        rotation_deg=math.degrees(STEREO_ROTATION_ANGLE),
        translation_m=STEREO_TRANSLATION_M,
        border_px=border,
        tilt_deg=math.degrees(math.acos(min(1.0, abs(axis[2])))),
    )
