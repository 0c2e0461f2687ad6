"""``sensor_msgs/CameraInfo`` to and from ``visualservo.Camera``.

ROS gives the raw (distorted) image's intrinsics in ``k`` (3 x 3, row-major) and the distortion
in ``d`` with ``distortion_model``: ``plumb_bob`` is OpenCV's (k1, k2, p1, p2, k3) and
``rational_polynomial`` its (k1, k2, p1, p2, k3, k4, k5, k6), the orders ``visualservo.Camera``
takes; ``equidistant`` is OpenCV's fisheye model (``cv2.fisheye``, Kannala-Brandt) with its four
(k1, k2, k3, k4), ``visualservo.Camera``'s ``model="fisheye"``.
A pinhole camera without distortion is written as ``plumb_bob`` with five zeros, as ROS's
calibrators do.
"""

import math

import numpy as np

__all__ = ["camera_from_camera_info", "camera_info_from_camera"]

_LENGTHS = {"plumb_bob": (5,), "rational_polynomial": (8,), "equidistant": (4,)}


def camera_from_camera_info(info):
    """The ``visualservo.Camera`` of a ``CameraInfo`` message.

    Parameters
    ----------
    info : visualservo.ros2.CameraInfo
        With ``k`` = [[fx, skew, cx], [0, fy, cy], [0, 0, 1]] (pixels), ``width``, ``height``
        (pixels), ``distortion_model`` and ``d``.

    Returns
    -------
    visualservo.Camera

    Raises
    ------
    ValueError
        Naming the field: an unknown ``distortion_model``; ``d`` of the wrong length, not
        finite, or fisheye (``equidistant``) coefficients whose image radius folds inside the
        image; ``k`` with a zero, negative or non-finite focal length or a last row other than
        (0, 0, 1); a zero ``width``/``height``; or ``binning_x``/``binning_y``/``roi`` other
        than the full image.
    """
    import visualservo as vs

    model = info.distortion_model
    d = np.asarray(list(info.d), dtype=np.float64)
    if model in ("", "none") and not d.any():
        distortion = None
    elif model in _LENGTHS:
        if d.size not in _LENGTHS[model]:
            raise ValueError(
                f"camera_info.d: {model} takes {_LENGTHS[model][0]} coefficients, got {d.size}"
            )
        distortion = d
    else:
        raise ValueError(
            f"camera_info.distortion_model: unknown model {model!r}, expected plumb_bob, "
            "rational_polynomial or equidistant"
        )
    if distortion is not None and not np.all(np.isfinite(distortion)):
        raise ValueError("camera_info.d: coefficients must be finite")
    k = np.asarray(list(info.k), dtype=np.float64)
    if k.size != 9 or not np.all(np.isfinite(k)):
        raise ValueError("camera_info.k: expected 9 finite numbers (3 x 3 row-major)")
    K = k.reshape(3, 3)
    if not (K[0, 0] > 0 and K[1, 1] > 0):
        raise ValueError(
            f"camera_info.k: focal lengths must be > 0, got fx={K[0, 0]}, fy={K[1, 1]}"
        )
    if K[1, 0] != 0 or K[2, 0] != 0 or K[2, 1] != 0 or K[2, 2] != 1:
        raise ValueError("camera_info.k: expected [[fx, s, cx], [0, fy, cy], [0, 0, 1]]")
    if info.width <= 0 or info.height <= 0:
        raise ValueError(
            "camera_info.width/height: the image size must be > 0, "
            f"got {info.width} x {info.height}"
        )
    if info.binning_x > 1 or info.binning_y > 1:
        raise ValueError("camera_info.binning_x/binning_y: binned images are not supported")
    roi = info.roi
    if roi.x_offset or roi.y_offset or roi.width or roi.height:
        full = roi.x_offset == 0 and roi.y_offset == 0
        full = full and roi.width == info.width and roi.height == info.height
        if not full:
            raise ValueError("camera_info.roi: a region of interest is not supported")
    intrinsics = (K[0, 0], K[1, 1], K[0, 2], K[1, 2], K[0, 1])
    size = {"width": int(info.width), "height": int(info.height)}
    if model != "equidistant":
        return vs.Camera(*intrinsics, **size, distortion=distortion)
    try:
        return vs.Camera(*intrinsics, **size, distortion=distortion, model="fisheye")
    except ValueError as error:
        # the camera names its own argument ("distortion"); the message's field is d
        raise ValueError(f"camera_info.d: equidistant coefficients refused: {error}") from None


def _pinhole_model(dist):
    """ROS's pinhole model name and its coefficients of OpenCV's first eight."""
    if dist.size > 5 and np.any(dist[5:] != 0):
        return "rational_polynomial", np.pad(dist, (0, 8 - dist.size))
    return "plumb_bob", np.pad(dist[:5], (0, 5 - min(dist.size, 5)))


def camera_info_from_camera(camera, *, stamp: float = 0.0, frame_id: str = ""):
    """The ``CameraInfo`` message of a ``visualservo.Camera``.

    Parameters
    ----------
    camera : visualservo.Camera
    stamp : float, default 0
        Header stamp (s).
    frame_id : str, default ""
        The camera's optical frame (z forward, x right, y down, as ``visualservo``'s camera).

    Returns
    -------
    visualservo.ros2.CameraInfo
        ``plumb_bob`` (5 coefficients, zeros without distortion), ``rational_polynomial``
        (8) or, for a fisheye camera, ``equidistant`` (k1, k2, k3, k4); ``r`` the identity
        and ``p`` = [K | 0] (a monocular camera).

    Raises
    ------
    ValueError
        If ``camera`` has thin-prism coefficients (s1..s4), which ROS's models cannot hold.
    """
    import visualservo as vs

    from ._messages import CameraInfo, Header, Time

    if not isinstance(camera, vs.Camera):
        raise TypeError(f"camera: expected visualservo.Camera, got {type(camera).__name__}")
    dist = np.asarray(camera.distortion, dtype=np.float64).ravel()
    if str(camera.model) == "fisheye":
        model, d = "equidistant", dist
    elif dist.size > 8 and np.any(dist[8:] != 0):
        raise ValueError(
            "camera: thin-prism/tilt coefficients (s1..s4) have no ROS distortion model"
        )
    else:
        model, d = _pinhole_model(dist[:8])
    K = np.asarray(camera.K, dtype=np.float64)
    P = np.hstack([K, np.zeros((3, 1))])
    if not math.isfinite(float(stamp)):
        raise ValueError("stamp: must be finite")
    return CameraInfo(
        header=Header(stamp=Time.from_sec(stamp), frame_id=frame_id),
        height=int(camera.height),
        width=int(camera.width),
        distortion_model=model,
        d=[float(x) for x in d],
        k=[float(x) for x in K.ravel()],
        r=[float(x) for x in np.eye(3).ravel()],
        p=[float(x) for x in P.ravel()],
    )
