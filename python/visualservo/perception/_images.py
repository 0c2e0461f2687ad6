"""Grey images at the boundary of the perception modules: uint8 for OpenCV."""

from __future__ import annotations

import numpy as np

from ..imaging.images import as_gray


def gray8(image, name: str = "image", camera=None) -> np.ndarray:
    """A uint8 (H, W) grey image from a uint8 grey/BGR/BGRA image or a real grey image in [0, 1]
    (what ``TexturedPlane.render`` returns).

    Raises
    ------
    TypeError
        Not a numpy array.
    ValueError
        A wrong dtype, shape or size (with `camera`), an empty image, NaN or inf, or a real image
        outside [0, 1]; the message names `name`.
    """
    if isinstance(image, np.ndarray) and image.dtype.kind == "f":
        if image.ndim != 2:
            raise ValueError(f"{name}: a real image must be grey (H, W), got shape {image.shape}")
        if image.size == 0:
            raise ValueError(f"{name}: empty image of shape {image.shape}")
        if not np.all(np.isfinite(image)):
            raise ValueError(f"{name}: contains NaN or inf")
        if image.min() < 0.0 or image.max() > 1.0:
            raise ValueError(f"{name}: a real image must lie in [0, 1]")
        image = np.round(image * 255.0).astype(np.uint8)
    return as_gray(image, name, camera)
