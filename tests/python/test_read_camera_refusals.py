"""read_camera refuses what is not a calibration: only ValueError or OSError, naming key, line."""

from __future__ import annotations

import os

import numpy as np
import pytest
import visualservo as vs
from visualservo.calibration import read_camera, write_camera

pytest.importorskip("cv2", reason="read_camera needs opencv: pip install visualservo[opencv]")

ROS = """image_width: 640
image_height: 480
camera_name: narrow_stereo
camera_matrix:
  rows: 3
  cols: 3
  data: [612.1, 0, 318.5, 0, 608.2, 242.25, 0, 0, 1]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [-0.28, 0.09, 0.0012, -0.0008, -0.012]
"""

OPENCV = """%YAML:1.0
---
image_width: 640
image_height: 480
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 612.1, 0., 318.5, 0., 608.2, 242.25, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 5
   cols: 1
   dt: d
   data: [ -0.28, 0.09, 0.0012, -0.0008, -0.012 ]
"""

OPENCV_XML = """<?xml version="1.0"?>
<opencv_storage>
<image_width>640</image_width>
<image_height>480</image_height>
<camera_matrix type_id="opencv-matrix">
  <rows>3</rows>
  <cols>3</cols>
  <dt>d</dt>
  <data>612.1 0. 318.5 0. 608.2 242.25 0. 0. 1.</data></camera_matrix>
<distortion_coefficients type_id="opencv-matrix">
  <rows>5</rows>
  <cols>1</cols>
  <dt>d</dt>
  <data>-0.28 0.09 0.0012 -0.0008 -0.012</data></distortion_coefficients>
</opencv_storage>
"""


def _write(tmp_path, text, name="camera.yaml"):
    path = tmp_path / name
    path.write_text(text)
    return path


@pytest.mark.parametrize("text,name", [(ROS, "r.yaml"), (OPENCV, "o.yaml"), (OPENCV_XML, "o.xml")])
def test_the_good_files_read_the_same_camera(tmp_path, text, name):
    K, dist, size = read_camera(_write(tmp_path, text, name)).to_opencv()
    np.testing.assert_array_equal(K, [[612.1, 0, 318.5], [0, 608.2, 242.25], [0, 0, 1]])
    np.testing.assert_array_equal(dist.ravel(), [-0.28, 0.09, 0.0012, -0.0008, -0.012])
    assert tuple(size) == (640, 480)


@pytest.mark.parametrize(
    "text,name,old,new,line",
    [
        (ROS, "r.yaml", "608.2, 242.25", "608.2, abc", 7),
        (OPENCV, "o.yaml", "0., 608.2", "0., x", 9),
        (OPENCV_XML, "o.xml", "0. 608.2", "0. x", 9),
        (ROS, "r.yaml", "-0.28, 0.09", "-0.28, {a: 1}", 12),
        (ROS, "r.yaml", "-0.28, 0.09", "-0.28, [1]", 12),
    ],
)
def test_letters_in_a_matrix_are_refused_naming_key_and_line(tmp_path, text, name, old, new, line):
    path = _write(tmp_path, text.replace(old, new), name)
    with pytest.raises(ValueError, match=rf"'[a-z_]+\.data' of .*, line {line} must hold numbers"):
        read_camera(path)


HEAD = "   rows: 3\n   cols: 3\n   dt: d"
DIST = "   rows: 5\n   cols: 1"


@pytest.mark.parametrize(
    "old,new,what",
    [
        (HEAD, HEAD.replace("cols: 3", "cols: 2"), "9 values for 3 x 2"),
        (HEAD, HEAD.replace("dt: d", "dt: q"), "has dt 'q'"),
        (HEAD, HEAD.replace("dt: d", "dt: ff"), "has dt 'ff'"),
        (HEAD, HEAD.replace("   rows: 3\n", ""), "without 'rows'"),
        (DIST, "   rows: -5\n   cols: -1", "rows' of .*, line 11 must be an int"),
        (DIST, "   rows: 1e9\n   cols: 1", "rows' of .* must be an integer"),
    ],
)
def test_malformed_opencv_matrix_nodes_are_value_errors(tmp_path, old, new, what):
    assert old in OPENCV
    path = _write(tmp_path, OPENCV.replace(old, new, 1))
    with pytest.raises(ValueError, match=what):
        read_camera(path)


@pytest.mark.parametrize("rows", [".inf", "-.inf", ".nan", "3.5", "abc", "100000", "0"])
def test_ros_rows_that_are_not_a_small_positive_integer_are_value_errors(tmp_path, rows):
    path = _write(tmp_path, ROS.replace("  rows: 3\n", f"  rows: {rows}\n", 1))
    with pytest.raises(ValueError, match=r"'camera_matrix\.rows' of .*, line 5 must be an integer"):
        read_camera(path)


@pytest.mark.parametrize("value", ["abc", ".inf", ".nan", "640.5", "1e400"])
def test_a_bad_image_size_is_a_value_error_naming_its_line(tmp_path, value):
    path = _write(tmp_path, ROS.replace("image_width: 640", f"image_width: {value}"))
    with pytest.raises(ValueError, match=r"'image_width' of .*, line 1 must be an integer"):
        read_camera(path)


def test_a_parse_error_names_its_line(tmp_path):
    path = _write(tmp_path, "camera_matrix:\n  data: [1, 2\n  ::: {\n")
    with pytest.raises(ValueError, match=r"line \d+: "):
        read_camera(path)


def test_a_directory_is_an_os_error_saying_so(tmp_path):
    folder = tmp_path / "calib.yaml"
    folder.mkdir()
    with pytest.raises(IsADirectoryError, match="is a directory") as caught:
        read_camera(folder)
    assert caught.value.filename == str(folder)


@pytest.mark.skipif(os.geteuid() == 0, reason="root reads any file")
def test_an_unreadable_file_is_an_os_error_naming_path_and_why(tmp_path):
    path = _write(tmp_path, ROS)
    path.chmod(0)
    try:
        with pytest.raises(PermissionError, match="cannot be read") as caught:
            read_camera(path)
        assert caught.value.filename == str(path)
    finally:
        path.chmod(0o600)


def test_the_round_trip_still_holds(tmp_path):
    camera = vs.Camera.from_opencv(
        np.array([[612.1, 0, 318.5], [0, 608.2, 242.25], [0, 0, 1]]),
        np.array([-0.28, 0.09, 0.0012, -0.0008, -0.012, 0.001, 0.0, 0.0]),
        (640, 480),
    )
    for name, fmt in [("a.yaml", "opencv"), ("a.xml", "opencv"), ("b.yaml", "ros")]:
        back = read_camera(write_camera(camera, tmp_path / name, format=fmt))
        for got, want in zip(back.to_opencv()[:2], camera.to_opencv()[:2]):
            np.testing.assert_array_equal(got, want)


ALPHABET = "0123456789abcdefxyz.,:-+[]{}! \n\t'\"e"


def test_random_damage_only_ever_raises_value_or_os_error(tmp_path):
    rng = np.random.default_rng(7)
    for trial in range(300):
        text = list(ROS if trial % 2 else OPENCV)
        for _ in range(int(rng.integers(1, 6))):
            i = int(rng.integers(len(text)))
            text[i] = ALPHABET[int(rng.integers(len(ALPHABET)))]
        path = _write(tmp_path, "".join(text), f"t{trial}.yaml")
        try:
            camera = read_camera(path)
        except (ValueError, OSError):
            continue
        K, dist, _ = camera.to_opencv()
        assert np.all(np.isfinite(K)) and np.all(np.isfinite(dist))
        assert np.all(np.abs(K) < 1e300)
