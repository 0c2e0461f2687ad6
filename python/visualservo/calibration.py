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
import re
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


# A calibration matrix is at most a few rows and columns (K is 3 x 3, distortion at most 14
# values); any larger declared shape is refused before anything is allocated or reshaped.
_MAX_DIM = 64
# The source text is scanned for line numbers only when it is plain and small; a calibration file
# is a few kB, anything larger (or gzip-compressed) is reported without a line.
_MAX_SCAN_BYTES = 1 << 20
_SINGLE_CHANNEL_TYPES = {"u", "c", "w", "s", "i", "f", "d", "h"}


#: YAML's booleans, unquoted (a quoted one is a string, refused as such).
_BOOLEAN = re.compile(r"(?<![\w.'\"])(true|false|True|False|TRUE|FALSE)(?![\w.'\"])")


class _Source:
    """The file being read: its path, and the line where a key appears (for messages)."""

    def __init__(self, path: Path):
        self.path = path
        self._lines: list[str] | None = None

    def _text_lines(self) -> list[str]:
        if self._lines is None:
            self._lines = []
            try:
                if (
                    self.path.suffix.lower() != ".gz"
                    and self.path.stat().st_size <= _MAX_SCAN_BYTES
                ):
                    text = self.path.read_text(encoding="utf-8", errors="replace")
                    self._lines = text.splitlines()
            except OSError:
                pass
        return self._lines

    def where(self, key: str) -> str:
        """``"{path}, line N"``: the line that defines ``key`` (``a.b``: ``b`` inside ``a``)."""
        lines = self._text_lines()
        start, number = 0, None
        for part in key.split("."):
            yaml_key = re.compile(rf"^\s*[\"']?{re.escape(part)}[\"']?\s*:")
            xml_key = re.compile(rf"<{re.escape(part)}[\s>/]")
            number = next(
                (
                    i
                    for i in range(start, len(lines))
                    if yaml_key.search(lines[i]) or xml_key.search(lines[i])
                ),
                None,
            )
            if number is None:
                break
            start = number
        return f"{self.path}" if number is None else f"{self.path}, line {number + 1}"

    def boolean_in(self, key: str) -> str | None:
        """A YAML boolean ('true', 'false') written in the value of ``key`` (its line and the
        more indented ones after it, comments left out), or None. OpenCV reads those as the
        integers 1 and 0; a calibration holds numbers only."""
        lines = self._text_lines()
        where = self.where(key)
        if not lines or ", line " not in where:
            return None
        start = int(where.rpartition(", line ")[2]) - 1
        indent = len(lines[start]) - len(lines[start].lstrip())
        text = [lines[start].partition(":")[2]]
        for line in lines[start + 1 :]:
            if line.strip() and len(line) - len(line.lstrip()) <= indent:
                break
            text.append(line)
        found = _BOOLEAN.search(" ".join(t.partition("#")[0] for t in text))
        return None if found is None else found.group(1)

    def refuse(self, key: str, why: str) -> ValueError:
        return ValueError(f"path: '{key}' of {self.where(key)} {why}")


def _number(node, key: str, index: int, src: _Source) -> float:
    """One element of a matrix's data: an integer or a real, nothing else."""
    if node.isInt() or node.isReal():
        return float(node.real())
    shown = node.string() if node.isString() else ("a map" if node.isMap() else "a list")
    if node.isString():
        shown = repr(shown)
    raise src.refuse(key, f"must hold numbers only; element {index} is {shown}")


def _numbers(seq, key: str, src: _Source) -> np.ndarray:
    if seq.size() > _MAX_DIM * _MAX_DIM:
        raise src.refuse(
            key, f"has {seq.size()} values; a calibration matrix has at most {_MAX_DIM * _MAX_DIM}"
        )
    values = np.array(
        [_number(seq.at(i), key, i, src) for i in range(seq.size())], dtype=np.float64
    )
    _no_boolean(key, src)
    return values


def _no_boolean(key: str, src: _Source) -> None:
    """Refuse a value of `key` written as a YAML boolean (OpenCV reads it as 1 or 0)."""
    word = src.boolean_in(key)
    if word is not None:
        raise src.refuse(key, f"must hold numbers only; it has the boolean {word!r}")


def _dimension(node, key: str, src: _Source) -> int:
    if not node.isInt():
        value = node.string() if node.isString() else node.real()
        raise src.refuse(key, f"must be an integer in [1, {_MAX_DIM}], got {value!r}")
    value = int(node.real())
    if not 1 <= value <= _MAX_DIM:
        raise src.refuse(key, f"must be an integer in [1, {_MAX_DIM}], got {value}")
    return value


def _matrix(node, key: str, src: _Source) -> np.ndarray:
    """A matrix node: OpenCV's ``!!opencv-matrix`` or ROS's ``{rows, cols, data}`` map."""
    if node.empty():
        raise ValueError(f"path: {src.path} has no key '{key}'")
    if node.isSeq():  # a plain list of numbers
        return _numbers(node, key, src)
    if not node.isMap():
        raise src.refuse(key, "is not a matrix")
    data = node.getNode("data")
    if data.empty() or not data.isSeq():
        raise ValueError(f"path: {src.path} has no key '{key}.data'")
    values = _numbers(data, f"{key}.data", src)
    rows, cols = node.getNode("rows"), node.getNode("cols")
    dt = node.getNode("dt")
    if not dt.empty():  # OpenCV's !!opencv-matrix: rows, cols and a one-channel type
        if rows.empty() or cols.empty():
            raise src.refuse(key, "is an !!opencv-matrix without 'rows' and 'cols'")
        kind = dt.string() if dt.isString() else ""
        if kind not in _SINGLE_CHANNEL_TYPES:
            raise src.refuse(
                key,
                f"has dt {kind or dt.real()!r}; expected one of "
                + ", ".join(sorted(_SINGLE_CHANNEL_TYPES)),
            )
    if not rows.empty() or not cols.empty():
        if rows.empty() or cols.empty():
            raise src.refuse(key, "gives only one of 'rows' and 'cols'")
        shape = (_dimension(rows, f"{key}.rows", src), _dimension(cols, f"{key}.cols", src))
        if shape[0] * shape[1] != values.size:
            raise src.refuse(key, f"has {values.size} values for {shape[0]} x {shape[1]}")
        return values.reshape(shape)
    return values


def _integer(node, key: str, src: _Source) -> int:
    if node.empty():
        raise ValueError(f"path: {src.path} has no key '{key}'")
    value = node.real()
    if not (node.isInt() or (node.isReal() and np.isfinite(value) and value.is_integer())):
        shown = repr(node.string()) if node.isString() else value
        raise src.refuse(key, f"must be an integer, got {shown}")
    _no_boolean(key, src)
    return int(value)


def _parse_error(exc: BaseException) -> str:
    """OpenCV's parse message, as ``line N: why`` when it names the line."""
    cause = exc.__cause__ or exc.__context__ or exc
    text = str(cause)
    found = re.search(r"'[^']*\((\d+)\):\s*([^']*)'", text)
    if found:
        return f"line {found.group(1)}: {found.group(2).strip()}"
    return text.strip().splitlines()[-1] if text.strip() else type(exc).__name__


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
        The file does not exist or cannot be parsed (the message gives OpenCV's line), a key is
        missing (the message names it), a value is not a number (matrices hold integers or reals
        only; the message names the key and its line), a declared ``rows``/``cols`` is not an
        integer in [1, 64], or a value has the wrong shape or an unsupported ROS
        ``distortion_model``.
    OSError
        The path exists but cannot be read (a directory, no permission); the message names the
        path and why. Nothing else escapes.
    """
    cv2 = _cv2()
    if isinstance(path, (str, os.PathLike)) and os.fspath(path) == "":
        raise ValueError("path: must not be empty")  # Path("") is the current directory
    path = Path(path)
    if path.is_dir():
        raise IsADirectoryError(21, "is a directory, not a calibration file", str(path))
    if not path.exists():
        raise ValueError(f"path: no such file: {path}")
    if not path.is_file():
        raise OSError(f"path: {path} is not a regular file")
    try:
        with open(path, "rb"):
            pass
    except OSError as exc:
        raise OSError(exc.errno, f"cannot be read ({exc.strerror})", str(path)) from None
    src = _Source(path)
    try:
        fs = cv2.FileStorage(str(path), cv2.FILE_STORAGE_READ)
    except (cv2.error, SystemError) as exc:  # a parse error surfaces as either
        raise ValueError(
            f"path: {path} is not an OpenCV YAML/XML or ROS YAML file ({_parse_error(exc)})"
        ) from None
    if not fs.isOpened():
        raise ValueError(f"path: cannot open {path} as an OpenCV YAML/XML or ROS YAML file")
    try:
        K = _matrix(fs.getNode("camera_matrix"), "camera_matrix", src)
        if K.size != 9:
            raise src.refuse("camera_matrix", f"must be 3 x 3, got {K.size} values")
        K = K.reshape(3, 3)
        dist = _matrix(fs.getNode("distortion_coefficients"), "distortion_coefficients", src)
        dist = dist.ravel()
        width = _integer(fs.getNode("image_width"), "image_width", src)
        height = _integer(fs.getNode("image_height"), "image_height", src)
        model_node = fs.getNode("distortion_model")
        lens = "pinhole"
        if not model_node.empty():
            model = model_node.string() if model_node.isString() else ""
            if model not in _ROS_MODELS:
                raise ValueError(
                    f"path: distortion_model '{model}' of {src.where('distortion_model')} is "
                    "not supported; valid: " + ", ".join(f"'{m}'" for m in _ROS_MODELS)
                )
            if dist.size not in _ROS_MODELS[model] and dist.size != 0:
                raise ValueError(
                    f"path: distortion_model '{model}' of {src.where('distortion_model')} has "
                    f"{dist.size} coefficients"
                    + (" (expected 4: k1, k2, k3, k4)" if model in _FISHEYE_MODELS else "")
                )
            if model in _FISHEYE_MODELS:
                lens = "fisheye"
    except cv2.error as exc:  # anything OpenCV still refuses is the file's fault
        raise ValueError(f"path: {path} cannot be read as a calibration ({exc})") from None
    finally:
        fs.release()
    try:
        return Camera.from_opencv(K, dist if dist.size else None, (width, height), model=lens)
    except (ValueError, OverflowError, TypeError) as exc:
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
