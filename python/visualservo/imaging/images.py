"""Checks of images at the library boundary (dtype, shape, channels, size)."""

from __future__ import annotations

import numpy as np

from .._core import Camera
from .._extras import require

__all__ = ["as_gray"]


def as_gray(image, name: str = "image", camera=None) -> np.ndarray:
    """A uint8 (H, W) grey view or conversion of a uint8 grey, BGR or BGRA image.

    Parameters
    ----------
    image : numpy.ndarray of uint8, shape (H, W), (H, W, 1), (H, W, 3) or (H, W, 4)
        The image.
    name : str, default "image"
        Argument name the errors give.
    camera : Camera, optional
        When given, the image must be its width x height.

    Raises
    ------
    ValueError
        Not a uint8 array, not (H, W), (H, W, 1), (H, W, 3) or (H, W, 4), empty, or (with
        `camera`) a size other than the camera's width x height. TypeError if not an array.
    """
    if not isinstance(image, np.ndarray):
        raise TypeError(f"{name}: expected a numpy.ndarray, got {type(image).__name__}")
    if image.dtype != np.uint8:
        raise ValueError(f"{name}: expected dtype uint8, got {image.dtype}")
    if image.ndim not in (2, 3) or (image.ndim == 3 and image.shape[2] not in (1, 3, 4)):
        raise ValueError(
            f"{name}: expected shape (H, W) or (H, W, C) with C = 1, 3 or 4, got {image.shape}"
        )
    if image.size == 0:
        raise ValueError(f"{name}: empty image of shape {image.shape}")
    h, w = image.shape[:2]
    if camera is not None and not isinstance(camera, Camera):
        raise TypeError(f"camera: expected a Camera or None, got {type(camera).__name__}")
    if camera is not None and (w, h) != (camera.width, camera.height):
        raise ValueError(
            f"{name}: {w} x {h} pixels but the camera's image is {camera.width} x {camera.height}"
        )
    if image.ndim == 2:
        return image
    if image.shape[2] == 1:
        return image[:, :, 0]
    cv2 = require("cv2")

    code = cv2.COLOR_BGR2GRAY if image.shape[2] == 3 else cv2.COLOR_BGRA2GRAY
    return cv2.cvtColor(np.ascontiguousarray(image), code)
