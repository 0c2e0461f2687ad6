"""The textured scene of the keypoint examples: a photograph mosaic on the library's plane."""

from __future__ import annotations

import numpy as np

from .. import _core

# Photographs bundled with scikit-image (no download), in the mosaic's reading order.
_PHOTOS = ("camera", "astronaut", "coffee", "rocket", "chelsea", "immunohistochemistry")


def photo_texture(tile: int = 512) -> np.ndarray:
    """A 2 x 3 mosaic of the photographs scikit-image ships, grey float64 in [0, 1].

    Parameters
    ----------
    tile : int, default 512
        Side of each photograph's square tile, texels.

    Returns
    -------
    numpy.ndarray, shape (2 tile, 3 tile)
        Grey levels in [0, 1]. Without scikit-image, a seeded procedural texture (blobs and
        edges at several scales) of the same shape.
    """
    import cv2

    from .._checks import integer

    tile = integer(tile, "tile", minimum=32, maximum=4096)
    tiles = []
    try:
        import skimage.data as data

        for name in _PHOTOS:
            image = np.asarray(getattr(data, name)())
            if image.ndim == 3:
                image = cv2.cvtColor(np.ascontiguousarray(image[:, :, :3]), cv2.COLOR_RGB2GRAY)
            tiles.append(cv2.resize(image, (tile, tile), interpolation=cv2.INTER_AREA) / 255.0)
    except ImportError:
        rng = np.random.default_rng(0)
        for _ in _PHOTOS:
            t = np.zeros((tile, tile))
            for sigma in (2.0, 6.0, 18.0):
                noise = rng.uniform(0.0, 1.0, (tile, tile))
                t += cv2.GaussianBlur(noise, (0, 0), sigma) * sigma
            t = (t - t.min()) / (t.max() - t.min())
            tiles.append(t)
    rows = [np.hstack(tiles[i : i + 3]) for i in (0, 3)]
    return np.clip(np.vstack(rows), 0.0, 1.0)


def keypoint_camera() -> _core.Camera:
    """The 320 x 240 pinhole camera of the keypoint examples (a_u = a_v = 300 px)."""
    return _core.Camera(300.0, 300.0, 159.5, 119.5, width=320, height=240)


def keypoint_plane() -> _core.TexturedPlane:
    """A 1.5 x 1.0 m plane carrying ``photo_texture()`` (background 0.5)."""
    return _core.TexturedPlane(photo_texture(), 1.5, 1.0, 0.5)


def keypoint_desired_pose() -> np.ndarray:
    """cdTo: the plane 0.6 m ahead, slightly tilted (its centre on the optical axis)."""
    return _core.pose([0.0, 0.0, 0.6], [0.04, -0.03, 0.05])
