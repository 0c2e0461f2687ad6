"""``sensor_msgs/Image`` to and from numpy images, ``step`` padding included.

Encodings: ``rgb8`` and ``bgr8`` (H, W, 3) uint8, ``mono8`` (H, W) uint8, ``mono16`` (H, W)
uint16 (either byte order, ``is_bigendian``). A row holds ``step`` bytes, at least
``width * bytes per pixel``: the padding at the end of each row is dropped when reading and
written as zeros when asked for.
"""

import numpy as np

__all__ = ["ENCODINGS", "image_from_msg", "msg_from_image"]

#: encoding -> (channels, dtype)
ENCODINGS = {
    "rgb8": (3, np.uint8),
    "bgr8": (3, np.uint8),
    "mono8": (1, np.uint8),
    "mono16": (1, np.uint16),
}


def image_from_msg(msg, *, rgb: bool = True) -> np.ndarray:
    """The pixels of an ``Image`` message as a numpy array (a copy, without row padding).

    Parameters
    ----------
    msg : visualservo.ros2.Image
    rgb : bool, default True
        Give colour images in RGB order (``bgr8`` reversed); False keeps the message's order.

    Returns
    -------
    numpy.ndarray
        (H, W, 3) uint8 for ``rgb8``/``bgr8``, (H, W) uint8 for ``mono8``, (H, W) uint16 (native
        byte order) for ``mono16``.

    Raises
    ------
    ValueError
        Naming the field: an unknown ``encoding``, a zero ``height``/``width``, a ``step``
        shorter than a row, or ``data`` whose length is not ``step * height``.
    """
    if msg.encoding not in ENCODINGS:
        raise ValueError(
            f"image.encoding: unknown encoding {msg.encoding!r}, "
            f"expected one of {sorted(ENCODINGS)}"
        )
    channels, dtype = ENCODINGS[msg.encoding]
    height, width, step = int(msg.height), int(msg.width), int(msg.step)
    if height <= 0 or width <= 0:
        raise ValueError(f"image.height/width: the size must be > 0, got {width} x {height}")
    row = width * channels * np.dtype(dtype).itemsize
    if step < row:
        raise ValueError(f"image.step: {step} bytes is shorter than a row of {row} bytes")
    data = msg.data if isinstance(msg.data, (bytes, bytearray)) else bytes(msg.data)
    if len(data) != step * height:
        raise ValueError(
            f"image.data: {len(data)} bytes, expected step * height = "
            f"{step} * {height} = {step * height}"
        )
    rows = np.frombuffer(data, dtype=np.uint8).reshape(height, step)[:, :row]
    order = ">" if msg.is_bigendian else "<"
    pixels = np.ascontiguousarray(rows).view(np.dtype(dtype).newbyteorder(order))
    pixels = pixels.reshape((height, width, channels) if channels > 1 else (height, width))
    pixels = pixels.astype(dtype, copy=True)  # native byte order, owning its memory
    if msg.encoding == "bgr8" and rgb:
        pixels = np.ascontiguousarray(pixels[:, :, ::-1])
    return pixels


def msg_from_image(
    image: np.ndarray,
    encoding: str | None = None,
    *,
    stamp: float = 0.0,
    frame_id: str = "",
    step: int | None = None,
):
    """An ``Image`` message of a numpy image.

    Parameters
    ----------
    image : numpy.ndarray
        (H, W, 3) uint8 in RGB order, (H, W) uint8 or (H, W) uint16.
    encoding : str, optional
        ``rgb8`` (default for colour), ``bgr8`` (the channels are reversed on the way), ``mono8``
        or ``mono16`` (defaults for uint8 and uint16 grey images).
    stamp : float, default 0
        Header stamp (s).
    frame_id : str, default ""
        The camera's optical frame.
    step : int, optional
        Bytes a row (>= the row's size, padded with zeros); default the row's size.

    Returns
    -------
    visualservo.ros2.Image
        Little endian.

    Raises
    ------
    ValueError
        If ``encoding`` is unknown or does not fit the image's shape and dtype, or ``step`` is
        shorter than a row.
    TypeError
        If ``image`` is not a numpy array.
    """
    from ._messages import Header, Image, Time

    if not isinstance(image, np.ndarray):
        raise TypeError(f"image: expected a numpy array, got {type(image).__name__}")
    if encoding is None:
        encoding = "rgb8" if image.ndim == 3 else "mono16" if image.dtype == np.uint16 else "mono8"
    if encoding not in ENCODINGS:
        raise ValueError(
            f"encoding: unknown encoding {encoding!r}, expected one of {sorted(ENCODINGS)}"
        )
    channels, dtype = ENCODINGS[encoding]
    shape_ok = image.ndim == 3 and image.shape[2] == 3 if channels == 3 else image.ndim == 2
    if not shape_ok or image.dtype != dtype or image.size == 0:
        raise ValueError(
            f"image: {encoding} takes a non-empty {'(H, W, 3)' if channels == 3 else '(H, W)'} "
            f"{np.dtype(dtype).name} array, got {image.shape} {image.dtype}"
        )
    if encoding == "bgr8":
        image = image[:, :, ::-1]
    height, width = image.shape[:2]
    pixels = np.ascontiguousarray(image, dtype=np.dtype(dtype).newbyteorder("<"))
    row = width * channels * np.dtype(dtype).itemsize
    step = row if step is None else int(step)
    if step < row:
        raise ValueError(f"step: {step} bytes is shorter than a row of {row} bytes")
    raw = pixels.view(np.uint8).reshape(height, row)
    if step > row:
        padded = np.zeros((height, step), dtype=np.uint8)
        padded[:, :row] = raw
        raw = padded
    return Image(
        header=Header(stamp=Time.from_sec(stamp), frame_id=frame_id),
        height=height,
        width=width,
        encoding=encoding,
        is_bigendian=0,
        step=step,
        data=raw.tobytes(),
    )
