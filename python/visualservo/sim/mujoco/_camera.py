"""A library camera as a MuJoCo camera: intrinsics in pixels, OpenCV axes, lens distortion.

MuJoCo's camera looks along its -z axis with y up; the library's (OpenCV's) looks along +z with
x right and y down, so ``mRc = diag(1, -1, -1)`` maps OpenCV camera coordinates to MuJoCo's.
MuJoCo takes the focal lengths in pixels (``focalpixel``), the image size (``resolution``) and
the principal point as an offset ``principalpixel`` = (W/2 - 1/2 - c_x, H/2 - 1/2 - c_y):
measured on renders (a disc on the optical axis lands on pixel (c_x, c_y) in the library's
convention, pixel centres at integer coordinates). ``sensorsize`` only switches MuJoCo from the
vertical field of view to these intrinsics; its value cancels out.

MuJoCo renders a pinhole image. A camera with distortion gets it afterwards: each pixel of the
distorted image looks up, with ``cv2.remap``, the pinhole image at ``camera.undistort`` of that
pixel, so the distorted image is exact to the bilinear interpolation.
"""

from __future__ import annotations

import numpy as np

from ..._core import Camera

__all__ = ["MRC", "check_camera", "distortion_maps", "mujoco_intrinsics"]

MRC = np.diag([1.0, -1.0, -1.0])  # OpenCV camera axes in MuJoCo's camera frame
_PIXEL_PITCH = 1e-5  # m: the nominal sensor pixel behind ``sensorsize``


def check_camera(camera, name: str = "camera") -> Camera:
    """The camera, or TypeError/ValueError naming ``name`` (skew cannot be rendered)."""
    if not isinstance(camera, Camera):
        raise TypeError(f"{name}: expected a visualservo.Camera, got {type(camera).__name__}")
    if camera.skew != 0.0:
        raise ValueError(f"{name}: MuJoCo cameras have no skew (got {camera.skew:g} px)")
    return camera


def mujoco_intrinsics(camera: Camera) -> dict:
    """``focal_pixel``, ``principal_pixel``, ``resolution``, ``sensor_size`` of an MjsCamera."""
    W, H = camera.width, camera.height
    return {
        "focal_pixel": [camera.fx, camera.fy],
        "principal_pixel": [0.5 * W - 0.5 - camera.cx, 0.5 * H - 0.5 - camera.cy],
        "resolution": [W, H],
        "sensor_size": [W * _PIXEL_PITCH, H * _PIXEL_PITCH],
    }


def distortion_maps(camera: Camera):
    """``cv2.remap`` maps (H, W) float32 from distorted pixels to pinhole pixels, or None."""
    if not camera.has_distortion:
        return None
    W, H = camera.width, camera.height
    u, v = np.meshgrid(np.arange(W, dtype=float), np.arange(H, dtype=float))
    try:
        pinhole = camera.undistort(np.column_stack([u.ravel(), v.ravel()]))
    except ValueError as error:
        raise ValueError(
            f"camera: its distortion cannot be inverted over the image ({error})"
        ) from None
    map_u = pinhole[:, 0].reshape(H, W).astype(np.float32)
    map_v = pinhole[:, 1].reshape(H, W).astype(np.float32)
    return map_u, map_v
