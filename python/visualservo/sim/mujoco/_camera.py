"""A library camera as a MuJoCo camera: intrinsics in pixels, OpenCV axes, lens distortion.

MuJoCo's camera looks along its -z axis with y up; the library's (OpenCV's) looks along +z with
x right and y down, so ``mRc = diag(1, -1, -1)`` maps OpenCV camera coordinates to MuJoCo's.
MuJoCo takes the focal lengths in pixels (``focalpixel``), the image size (``resolution``) and
the principal point as an offset ``principalpixel`` = (W/2 - 1/2 - c_x, H/2 - 1/2 - c_y)
(MuJoCo 4.2; measured on renders: a disc on the optical axis lands on pixel (c_x, c_y) in the
library's convention, pixel centres at integer coordinates). MuJoCo 3.3 took the vertical
offset with the other sign. So the offsets are checked on the frustum MuJoCo renders with
(``mjv_updateScene``, no OpenGL needed) and flipped where they disagree: ``match_intrinsics``.
``sensorsize`` only switches MuJoCo from the vertical field of view to these intrinsics; its
value cancels out.

MuJoCo renders a pinhole image. A camera with distortion gets it afterwards: each pixel of the
distorted image looks up, with ``cv2.remap``, the pinhole image at ``camera.undistort`` of that
pixel, so the distorted image is exact to the bilinear interpolation.
"""

from __future__ import annotations

import numpy as np

from ..._core import Camera

__all__ = [
    "MRC",
    "check_camera",
    "distortion_maps",
    "frustum_intrinsics",
    "match_intrinsics",
    "mujoco_intrinsics",
]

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


def frustum_intrinsics(mujoco, model, data, camera_id: int) -> np.ndarray:
    """(fx, fy, cx, cy), pixels in the library's convention, of the frustum MuJoCo renders
    camera ``camera_id`` with (``mjvGLCamera``, single precision: about 1e-5 px)."""
    scene = mujoco.MjvScene(model, maxgeom=1)
    view = mujoco.MjvCamera()
    view.type = mujoco.mjtCamera.mjCAMERA_FIXED
    view.fixedcamid = camera_id
    mujoco.mjv_updateScene(
        model,
        data,
        mujoco.MjvOption(),
        mujoco.MjvPerturb(),
        view,
        0,  # no geom category: the camera alone (no geom buffer to fill)
        scene,
    )
    gl = scene.camera[0]
    W, H = (int(v) for v in model.cam_resolution[camera_id])
    left, right = gl.frustum_center - gl.frustum_width, gl.frustum_center + gl.frustum_width
    bottom, top, near = gl.frustum_bottom, gl.frustum_top, gl.frustum_near
    return np.array(
        [
            W * near / (right - left),
            H * near / (top - bottom),
            W * -left / (right - left) - 0.5,
            H * top / (top - bottom) - 0.5,
        ]
    )


def match_intrinsics(mujoco, model, data, camera_id: int, camera: Camera) -> None:
    """Make MuJoCo render ``camera_id`` with ``camera``'s intrinsics: flip the sign of a
    principal-point offset the installed MuJoCo reads the other way; RuntimeError if they still
    differ by more than 1e-3 px."""
    wanted = np.array([camera.fx, camera.fy, camera.cx, camera.cy])
    for axis in (2, 3):
        if abs(frustum_intrinsics(mujoco, model, data, camera_id)[axis] - wanted[axis]) > 1e-3:
            model.cam_intrinsic[camera_id, axis] *= -1.0
    error = np.abs(frustum_intrinsics(mujoco, model, data, camera_id) - wanted).max()
    if error > 1e-3:
        raise RuntimeError(
            f"MuJoCo {mujoco.__version__} renders the camera {error:.3g} px away from its "
            f"intrinsics; this version's camera model is not supported"
        )
