"""CameraInfo <-> visualservo.Camera and Image <-> numpy (encodings, step padding, bad input)."""

import numpy as np
import pytest

pytest.importorskip("cyclonedds", reason="the ROS 2 bridge needs pip install 'visualservo[ros2]'")

import visualservo as vs
from visualservo import ros2


def _info(model="plumb_bob", d=(0.1, -0.05, 0.001, 0.002, 0.01), k=None, **fields):
    k = k if k is not None else [600.0, 0.5, 321.0, 0.0, 610.0, 239.0, 0.0, 0.0, 1.0]
    info = ros2.CameraInfo(width=640, height=480, distortion_model=model, d=list(d), k=list(k))
    for name, value in fields.items():
        setattr(info, name, value)
    return info


@pytest.mark.parametrize(
    ("model", "d"),
    [
        ("plumb_bob", (0.1, -0.05, 0.001, 0.002, 0.01)),
        ("plumb_bob", (0.0,) * 5),
        ("rational_polynomial", (0.1, -0.05, 0.001, 0.002, 0.01, 0.02, -0.01, 0.003)),
    ],
)
def test_camera_projects_as_opencv_with_the_camera_info(model, d):
    cv2 = pytest.importorskip("cv2", reason="OpenCV is the independent projection")
    # cv2.projectPoints ignores K's skew: the independent projection needs a zero one
    info = _info(model, d, k=[600.0, 0.0, 321.0, 0.0, 610.0, 239.0, 0.0, 0.0, 1.0])
    camera = ros2.camera_from_camera_info(info)
    rng = np.random.default_rng(3)
    points = np.column_stack([rng.uniform(-0.3, 0.3, (40, 2)), rng.uniform(0.8, 2.0, 40)])
    K = np.array(info.k).reshape(3, 3)
    expected, _ = cv2.projectPoints(points, np.zeros(3), np.zeros(3), K, np.array(d))
    np.testing.assert_allclose(camera.project(points), expected.reshape(-1, 2), atol=1e-9)
    assert (camera.width, camera.height) == (640, 480)


@pytest.mark.parametrize(
    "d", [(0.0, 0.0, 0.0, 0.0), (0.08, -0.02, 0.004, -0.0007), (-0.05, 0.01, 0.0, 0.0)]
)
def test_equidistant_camera_projects_as_cv2_fisheye(d):
    cv2 = pytest.importorskip("cv2", reason="OpenCV's fisheye is the independent projection")
    info = _info("equidistant", d)
    camera = ros2.camera_from_camera_info(info)
    assert camera.model == "fisheye"
    np.testing.assert_array_equal(camera.distortion, d)
    rng = np.random.default_rng(7)
    # rays up to ~60 deg off axis: a fisheye's reach beyond the pinhole's field
    points = np.column_stack([rng.uniform(-1.2, 1.2, (60, 2)), rng.uniform(0.7, 2.0, 60)])
    K = np.array(info.k).reshape(3, 3)
    expected, _ = cv2.fisheye.projectPoints(
        points.reshape(-1, 1, 3), np.zeros(3), np.zeros(3), K, np.array(d), alpha=K[0, 1] / K[0, 0]
    )
    np.testing.assert_allclose(camera.project(points), expected.reshape(-1, 2), atol=1e-7)


@pytest.mark.parametrize("skew", [0.0, 0.75])
def test_equidistant_camera_info_round_trip_is_exact(skew):
    info = _info(
        "equidistant",
        (0.0831, -0.0213, 0.00417, -0.000713),
        k=[612.25, skew, 319.5, 0.0, 611.75, 241.125, 0.0, 0.0, 1.0],
    )
    camera = ros2.camera_from_camera_info(info)
    back = ros2.camera_info_from_camera(camera)
    assert back.distortion_model == "equidistant"
    assert list(back.d) == list(info.d)
    assert list(back.k) == list(info.k)
    assert (back.width, back.height) == (info.width, info.height)
    # and the other way: Camera -> CameraInfo (through its CDR bytes) -> Camera
    again = ros2.camera_from_camera_info(ros2.CameraInfo.deserialize(back.serialize()))
    assert again.model == "fisheye"
    np.testing.assert_array_equal(again.K, camera.K)
    np.testing.assert_array_equal(again.distortion, camera.distortion)


@pytest.mark.parametrize(
    "dist", [None, [0.1, -0.05, 0.001, 0.002], [0.1, 0, 0, 0, 0.2, 0.3, 0.1, 0.05]]
)
def test_camera_info_round_trip(dist):
    camera = vs.Camera(500.0, 510.0, 300.5, 250.25, 0.1, width=600, height=500, distortion=dist)
    info = ros2.camera_info_from_camera(camera, stamp=12.5, frame_id="camera_optical_frame")
    assert info.distortion_model == (
        "rational_polynomial" if dist and len(dist) == 8 else "plumb_bob"
    )
    assert len(info.d) == (8 if dist and len(dist) == 8 else 5)
    np.testing.assert_array_equal(np.array(info.p).reshape(3, 4)[:, :3], camera.K)
    np.testing.assert_array_equal(np.array(info.r), np.eye(3).ravel())
    back = ros2.camera_from_camera_info(ros2.CameraInfo.deserialize(info.serialize()))
    np.testing.assert_array_equal(back.K, camera.K)
    padded = np.zeros(len(info.d))
    padded[: len(dist or [])] = dist or []
    np.testing.assert_array_equal(np.asarray(back.distortion).ravel()[: len(padded)], padded)
    assert info.header.stamp.sec == 12 and info.header.stamp.nanosec == 500_000_000


@pytest.mark.parametrize(
    ("info", "field"),
    [
        (_info("equidistant", (0.1, 0.0, 0.0)), "camera_info.d"),
        (_info("equidistant", (0.1, 0.0, 0.0, 0.0, 0.0)), "camera_info.d"),
        (_info("equidistant", (0.1, np.inf, 0.0, 0.0)), "camera_info.d"),
        # theta_d stops growing at 47 deg, before the image's corners: the model folds
        (_info("equidistant", (-0.5, 0.0, 0.0, 0.0)), "camera_info.d"),
        (_info("kannala_brandt"), "distortion_model"),
        (_info("plumb_bob", (0.1, 0.2)), "camera_info.d"),
        (_info("plumb_bob", (0.1, np.nan, 0, 0, 0)), "camera_info.d"),
        (_info(k=[0.0, 0, 320, 0, 600, 240, 0, 0, 1]), "camera_info.k"),
        (_info(k=[600.0, 0, 320, 0, -600, 240, 0, 0, 1]), "camera_info.k"),
        (_info(k=[600.0, 0, 320, 0, 600, 240, 0, 0, 2]), "camera_info.k"),
        (_info(k=[np.inf, 0, 320, 0, 600, 240, 0, 0, 1]), "camera_info.k"),
        (_info(width=0), "width"),
        (_info(binning_x=2), "binning"),
        (_info(roi=ros2.RegionOfInterest(x_offset=10, width=100, height=100)), "roi"),
    ],
)
def test_bad_camera_info_names_the_field(info, field):
    with pytest.raises(ValueError, match=field):
        ros2.camera_from_camera_info(info)


def test_thin_prism_camera_is_refused():
    camera = vs.Camera(
        500,
        500,
        320,
        240,
        width=640,
        height=480,
        distortion=[0.1, 0, 0, 0, 0, 0, 0, 0, 0.01, 0, 0, 0],
    )
    with pytest.raises(ValueError, match="camera"):
        ros2.camera_info_from_camera(camera)


@pytest.mark.parametrize("encoding", ["rgb8", "bgr8", "mono8", "mono16"])
@pytest.mark.parametrize("pad", [0, 3, 64])
def test_image_round_trip_and_byte_layout(encoding, pad):
    rng = np.random.default_rng(5)
    channels, dtype = ros2.ENCODINGS[encoding]
    shape = (7, 11, 3) if channels == 3 else (7, 11)
    image = rng.integers(0, np.iinfo(dtype).max, size=shape, endpoint=True).astype(dtype)
    row = 11 * channels * np.dtype(dtype).itemsize
    msg = ros2.msg_from_image(image, encoding, stamp=1.25, frame_id="cam", step=row + pad)
    assert (msg.height, msg.width, msg.step, msg.encoding) == (7, 11, row + pad, encoding)
    assert len(msg.data) == (row + pad) * 7
    # the bytes where ROS puts them: row r at r * step, little endian, bgr8 reversed
    r, c = 5, 9
    at = r * msg.step + c * channels * np.dtype(dtype).itemsize
    if encoding == "mono16":
        assert int.from_bytes(msg.data[at : at + 2], "little") == image[r, c]
    elif encoding == "bgr8":
        assert list(msg.data[at : at + 3]) == list(image[r, c, ::-1])
    else:
        assert list(msg.data[at : at + channels]) == list(np.atleast_1d(image[r, c]))
    back = ros2.image_from_msg(ros2.Image.deserialize(msg.serialize()))
    assert back.dtype == dtype
    np.testing.assert_array_equal(back, image)


def test_big_endian_mono16_and_bgr8_kept_in_order():
    values = np.array([[1, 258], [65535, 4096]], dtype=">u2")
    msg = ros2.Image(
        height=2, width=2, encoding="mono16", is_bigendian=1, step=4, data=values.tobytes()
    )
    np.testing.assert_array_equal(ros2.image_from_msg(msg), values.astype(np.uint16))
    bgr = np.arange(12, dtype=np.uint8).reshape(2, 2, 3)
    msg = ros2.Image(height=2, width=2, encoding="bgr8", step=6, data=bgr.tobytes())
    np.testing.assert_array_equal(ros2.image_from_msg(msg, rgb=False), bgr)
    np.testing.assert_array_equal(ros2.image_from_msg(msg), bgr[:, :, ::-1])


@pytest.mark.parametrize(
    ("fields", "name"),
    [
        ({"encoding": "yuv422"}, "image.encoding"),
        ({"encoding": ""}, "image.encoding"),
        ({"step": 5}, "image.step"),
        ({"data": bytes(17)}, "image.data"),
        ({"step": 7}, "image.data"),
        ({"height": 0, "data": b""}, "image.height"),
    ],
)
def test_bad_images_name_the_field(fields, name):
    msg = ros2.Image(height=3, width=2, encoding="rgb8", step=6, data=bytes(18))
    for key, value in fields.items():
        setattr(msg, key, value)
    with pytest.raises(ValueError, match=name):
        ros2.image_from_msg(msg)


def test_msg_from_image_refuses_bad_arrays():
    with pytest.raises(ValueError, match="image"):
        ros2.msg_from_image(np.zeros((4, 4), np.float64))
    with pytest.raises(ValueError, match="image"):
        ros2.msg_from_image(np.zeros((4, 4), np.uint8), "rgb8")
    with pytest.raises(ValueError, match="encoding"):
        ros2.msg_from_image(np.zeros((4, 4), np.uint8), "yuv422")
    with pytest.raises(ValueError, match="step"):
        ros2.msg_from_image(np.zeros((4, 4), np.uint8), step=3)
    with pytest.raises(TypeError, match="image"):
        ros2.msg_from_image([[0]])
