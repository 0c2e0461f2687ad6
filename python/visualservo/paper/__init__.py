"""The setups of the paper's Section 4 (Cervera et al., IJRR 2003), in SI units.

Tables 1 and 2 give camera poses in the object frame (translation in mm, rotation u theta in
degrees); this module converts them once, here (docs/conventions.md). Values the paper does not
give (monocular intrinsics, target size) are documented defaults, not readings of the paper.
"""

from __future__ import annotations

import numpy as np

from .. import _core as core


def camera_pose_in_object(translation_mm, thetau_deg) -> np.ndarray:
    """Pose oTc (4, 4) from a row of Table 1 or 2.

    Parameters
    ----------
    translation_mm : array_like, shape (3,)
        Camera position in the object frame, millimetres.
    thetau_deg : array_like, shape (3,)
        u theta of oRc, degrees.

    Returns
    -------
    numpy.ndarray, shape (4, 4)
        oTc, metres.
    """
    return core.pose(np.asarray(translation_mm, float) / 1000.0, np.deg2rad(thetau_deg))


#: Table 1 (pixels and depth): initial and desired oTc.
TABLE1_INITIAL_oTc = camera_pose_in_object([0, 0, -500], [0, 0, 0])
TABLE1_DESIRED_oTc = camera_pose_in_object([-225, 249, -408], [7, 37, -70])
#: Table 2 (object pose): initial and desired oTc ("-626-50" read as (-6, 26, -50) deg).
TABLE2_INITIAL_oTc = camera_pose_in_object([0, 0, -500], [0, 0, 0])
TABLE2_DESIRED_oTc = camera_pose_in_object([-304, 251, -366], [-6, 26, -50])

#: Documented default for the monocular experiments (the paper gives none): a 640 x 480 camera
#: with 500 px focal length (horizontal field of view 65 deg) and a 10 cm regular tetrahedron.
MONOCULAR_FOCAL_PX = 500.0
MONOCULAR_IMAGE_SIZE = (640, 480)
TETRAHEDRON_EDGE_M = 0.10

#: Section 4.2: a_u = 300, a_v = 450 px, b = 118 mm, 200 x 200 images, an 11 cm square plus its
#: centre, uniform pixel noise +-1 px on u and +-2 px on v, 30 Hz.
STEREO_FU, STEREO_FV = 300.0, 450.0
STEREO_BASELINE_M = 0.118
STEREO_IMAGE_SIZE = (200, 200)
STEREO_SQUARE_SIDE_M = 0.11
STEREO_NOISE_PX = (1.0, 2.0)
STEREO_RATE_HZ = 30.0


def monocular_camera(focal_px: float = MONOCULAR_FOCAL_PX, image_size=MONOCULAR_IMAGE_SIZE):
    """The default monocular camera, principal point at the image centre.

    Parameters
    ----------
    focal_px : float, default 500.0
        Focal length in pixels, both axes (fu = fv).
    image_size : (int, int), default (640, 480)
        (width, height), pixels.
    """
    width, height = image_size
    return core.Camera(focal_px, focal_px, width / 2.0, height / 2.0, width=width, height=height)


def stereo_rig() -> core.StereoRig:
    """The stereo rig of Section 4.2, principal point at the image centre."""
    width, height = STEREO_IMAGE_SIZE
    camera = core.Camera(
        STEREO_FU, STEREO_FV, width / 2.0, height / 2.0, width=width, height=height
    )
    return core.StereoRig(camera, STEREO_BASELINE_M)
