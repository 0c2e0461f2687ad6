"""Camera calibration files: OpenCV's FileStorage YAML/XML and ROS ``camera_info`` YAML.

OpenCV's files are those of its ``calibration.cpp`` sample (and of anything writing the same
keys with ``cv2.FileStorage``): ``camera_matrix`` (3, 3), ``distortion_coefficients`` (4, 5,
8, 12 or 14 values), ``image_width``, ``image_height``. ROS ``camera_info`` YAML (as written
by ``camera_calibration`` and read by ``camera_info_manager``) has the same key names with
matrices as ``{rows, cols, data}`` maps and a ``distortion_model`` (``plumb_bob`` or
``rational_polynomial``, or ``equidistant`` for OpenCV's fisheye model, 4 coefficients k1..k4);
its rectification and projection matrices are not used (a ``Camera`` is the raw, unrectified
camera). A fisheye camera's OpenCV file carries the same ``distortion_model: equidistant`` key
(``fisheye`` is read as a synonym); a file without the key is of the pinhole model.

>>> camera = read_camera("calib.yaml")  # doctest: +SKIP
>>> write_camera(camera, "camera_info.yaml", format="ros")  # doctest: +SKIP
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from ._core import Camera
from ._extras import require

__all__ = ["read_camera", "write_camera"]

_ROS_MODELS = {
    "plumb_bob": (4, 5),
    "rational_polynomial": (8, 12, 14),
    "equidistant": (4,),
    "fisheye": (4,),
}
_FISHEYE_MODELS = ("equidistant", "fisheye")


def _cv2():
    cv2 = require("cv2")

    return cv2


def _matrix(node, key: str, path) -> np.ndarray:
    """A matrix node: OpenCV's ``!!opencv-matrix`` or ROS's ``{rows, cols, data}`` map."""
    if node.empty():
        raise ValueError(f"path: {path} has no key '{key}'")
    if node.isMap() and not node.getNode("dt").empty():  # OpenCV's !!opencv-matrix
        m = node.mat()
        if m is None:
            raise ValueError(f"path: '{key}' of {path} is not a matrix")
        return np.asarray(m, dtype=np.float64)
    if node.isSeq():  # a plain list of numbers
        return np.array([node.at(i).real() for i in range(node.size())], dtype=np.float64)
    if node.isMap():
        data = node.getNode("data")
        if data.empty() or not data.isSeq():
            raise ValueError(f"path: {path} has no key '{key}.data'")
        values = np.array([data.at(i).real() for i in range(data.size())], dtype=np.float64)
        rows, cols = node.getNode("rows"), node.getNode("cols")
        if not rows.empty() and not cols.empty():
            shape = (int(rows.real()), int(cols.real()))
            if shape[0] * shape[1] != values.size:
                raise ValueError(
                    f"path: '{key}' of {path} has {values.size} values for {shape[0]} x {shape[1]}"
                )
            return values.reshape(shape)
        return values
    raise ValueError(f"path: '{key}' of {path} is not a matrix")


def _integer(node, key: str, path) -> int:
    if node.empty():
        raise ValueError(f"path: {path} has no key '{key}'")
    value = node.real()
    if not node.isInt() and not (node.isReal() and float(value).is_integer()):
        raise ValueError(f"path: '{key}' of {path} must be an integer")
    return int(value)


def read_camera(path: str | os.PathLike) -> Camera:
    """Read a camera from an OpenCV YAML/XML calibration file or a ROS camera_info YAML.

    Parameters
    ----------
    path : str or path-like
        ``.yaml``, ``.yml`` or ``.xml`` (OpenCV's FileStorage formats; ROS files are YAML).

    Returns
    -------
    Camera
        K, distortion in OpenCV's order, the image size and the lens model (``'fisheye'`` for a
        ``distortion_model`` ``equidistant``) of the file.

    Raises
    ------
    ValueError
        The file cannot be opened or parsed, a key is missing (the message names it), or a value
        has the wrong shape or an unsupported ROS ``distortion_model``.
    """
    cv2 = _cv2()
    path = Path(path)
    if not path.is_file():
        raise ValueError(f"path: no such file: {path}")
    try:
        fs = cv2.FileStorage(str(path), cv2.FILE_STORAGE_READ)
    except (cv2.error, SystemError) as exc:  # a parse error surfaces as either
        raise ValueError(
            f"path: {path} is not an OpenCV YAML/XML or ROS YAML file ({exc})"
        ) from None
    if not fs.isOpened():
        raise ValueError(f"path: cannot open {path} as an OpenCV YAML/XML or ROS YAML file")
    try:
        K = _matrix(fs.getNode("camera_matrix"), "camera_matrix", path)
        if K.size != 9:
            raise ValueError(f"path: 'camera_matrix' of {path} must be 3 x 3, got {K.size} values")
        K = K.reshape(3, 3)
        dist = _matrix(fs.getNode("distortion_coefficients"), "distortion_coefficients", path)
        dist = dist.ravel()
        width = _integer(fs.getNode("image_width"), "image_width", path)
        height = _integer(fs.getNode("image_height"), "image_height", path)
        model_node = fs.getNode("distortion_model")
        lens = "pinhole"
        if not model_node.empty():
            model = model_node.string()
            if model not in _ROS_MODELS:
                raise ValueError(
                    f"path: distortion_model '{model}' of {path} is not supported; valid: "
                    + ", ".join(f"'{m}'" for m in _ROS_MODELS)
                )
            if dist.size not in _ROS_MODELS[model] and dist.size != 0:
                raise ValueError(
                    f"path: distortion_model '{model}' of {path} has {dist.size} coefficients"
                    + (" (expected 4: k1, k2, k3, k4)" if model in _FISHEYE_MODELS else "")
                )
            if model in _FISHEYE_MODELS:
                lens = "fisheye"
    finally:
        fs.release()
    try:
        return Camera.from_opencv(K, dist if dist.size else None, (width, height), model=lens)
    except ValueError as exc:
        raise ValueError(f"path: {path}: {exc}") from None


def write_camera(camera: Camera, path: str | os.PathLike, format: str = "opencv") -> Path:
    """Write a camera as an OpenCV calibration file or a ROS camera_info YAML.

    Parameters
    ----------
    camera : Camera
    path : str or path-like
        For ``format="opencv"`` the extension chooses YAML (``.yaml``, ``.yml``) or XML
        (``.xml``), as in ``cv2.FileStorage``; ROS files are YAML.
    format : {'opencv', 'ros'}
        ``'ros'`` also writes the identity rectification and the projection matrix [K | 0].

    Returns
    -------
    pathlib.Path
        The file written. ``read_camera`` of it gives the same camera, bit for bit.

    Raises
    ------
    ValueError
        Unknown format or extension. TypeError if ``camera`` is not a Camera.
    """
    if not isinstance(camera, Camera):
        raise TypeError(f"camera: expected a Camera, got {type(camera).__name__}")
    path = Path(path)
    K, dist, (width, height) = camera.to_opencv()
    if format == "opencv":
        if path.suffix.lower() not in (".yaml", ".yml", ".xml"):
            raise ValueError(f"path: expected a .yaml, .yml or .xml file, got '{path.name}'")
        cv2 = _cv2()
        fs = cv2.FileStorage(str(path), cv2.FILE_STORAGE_WRITE)
        if not fs.isOpened():
            raise ValueError(f"path: cannot write {path}")
        fs.write("image_width", int(width))
        fs.write("image_height", int(height))
        fs.write("camera_matrix", K)
        fs.write("distortion_coefficients", dist.reshape(-1, 1))
        if camera.model == "fisheye":
            fs.write("distortion_model", "equidistant")
        fs.release()
    elif format == "ros":
        if path.suffix.lower() not in (".yaml", ".yml"):
            raise ValueError(f"path: a ROS camera_info file is .yaml or .yml, got '{path.name}'")
        if camera.model == "fisheye":
            model = "equidistant"
        else:
            model = "plumb_bob" if dist.size <= 5 else "rational_polynomial"
        P = np.hstack([K, np.zeros((3, 1))])

        def block(name, m):
            values = ", ".join(repr(float(v)) for v in np.ravel(m))
            return f"{name}:\n  rows: {m.shape[0]}\n  cols: {m.shape[1]}\n  data: [{values}]\n"

        text = (
            f"image_width: {width}\nimage_height: {height}\ncamera_name: camera\n"
            + block("camera_matrix", K)
            + f"distortion_model: {model}\n"
            + block("distortion_coefficients", dist.reshape(1, -1))
            + block("rectification_matrix", np.eye(3))
            + block("projection_matrix", P)
        )
        path.write_text(text)
    else:
        raise ValueError(f"format: unknown '{format}'; valid: 'opencv', 'ros'")
    return path
