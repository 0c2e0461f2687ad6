"""``visualservo track``: detection, pose, error and commanded twist for every frame of a video.

For each frame of a video file (or a live ``cv2.VideoCapture(0)``), the target is detected
(an ArUco/AprilTag marker or dots), its pose estimated (POSIT with Levenberg-Marquardt
refinement on the undistorted pixels), and the scheme's task (``Servo``) gives the error and
the twist it would command to reach the desired pose. The results are written as a CSV file
and an annotated video (``cv2.VideoWriter``, Motion-JPEG AVI).

    visualservo track clip.avi --camera calib.yaml --target aruco:DICT_4X4_50:7:0.08 \\
        --scheme pbvs --desired desired.png --out tracked

A dot model that is symmetric (a square, a regular tetrahedron) fits several orders of its
dots equally, with different poses: give the first frame's pose or its dots' pixels with
``--prior`` (or the desired pose as a pose rather than an image), else its frames are
'ambiguous' and nothing is commanded::

    visualservo track clip.avi --camera calib.yaml --target dots:square.txt \\
        --scheme ibvs --desired desired.png --prior 0.02,-0.01,0.5,0.1,-0.1,0.4

From Python, ``track_video`` does the same; a live camera::

    import cv2
    rows = track_video(cv2.VideoCapture(0), read_camera("calib.yaml"),
                       "aruco:DICT_4X4_50:7:0.08", "ibvs", out="live", max_frames=300)
"""

from __future__ import annotations

import csv
import math
import numbers
import os
from pathlib import Path

import numpy as np

from .. import _checks
from .. import _core as core
from .._extras import require
from ..calibration import read_camera
from .dots import DotTracker
from .images import as_gray
from .markers import MarkerDetector

__all__ = ["parse_target", "track_video"]

_IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff", ".pgm", ".ppm")


def _monocular() -> tuple:
    """The schemes track can run: the registry's monocular ones measured from one camera's
    pixels (their 3D part estimated) or a pose."""
    return tuple(
        t.name
        for t in core.schemes()
        if t.monocular and t.measurement in ("pixels_and_depths", "pose")
    )


def parse_target(spec: str, camera):
    """A detector and its model points from ``aruco:DICT:ID:SIDE`` or ``dots:FILE``.

    ``aruco:DICT_4X4_50:7:0.08`` is marker 7 of OpenCV's dictionary DICT_4X4_50 (AprilTag
    dictionaries too: ``aruco:DICT_APRILTAG_36h11:0:0.1``), side 0.08 m. ``dots:FILE`` reads the
    dots' centres (n, 3) in metres from a text or CSV file, one point per line; dark dots on a
    light background, matched to the model at the first frame by POSIT over the permutations.

    Parameters
    ----------
    spec : str
        ``aruco:DICT:ID:SIDE`` or ``dots:FILE``.
    camera : Camera
        The camera of the images the detector will see.

    Returns
    -------
    (detector, model_points) : (MarkerDetector or DotTracker, numpy.ndarray (n, 3))
    """
    if not isinstance(spec, str) or ":" not in spec:
        raise ValueError(f"target: expected 'aruco:DICT:ID:SIDE' or 'dots:FILE', got {spec!r}")
    kind, rest = spec.split(":", 1)
    if kind == "aruco":
        parts = rest.split(":")
        if len(parts) != 3:
            raise ValueError(f"target: expected 'aruco:DICT:ID:SIDE', got {spec!r}")
        try:
            marker_id, side = int(parts[1]), float(parts[2])
        except ValueError:
            raise ValueError(
                f"target: ID must be an integer and SIDE a number in {spec!r}"
            ) from None
        detector = MarkerDetector(parts[0], marker_id, side, camera)
        return detector, detector.model_points
    if kind == "dots":
        path = Path(rest)
        if not path.is_file():
            raise ValueError(f"target: no such dots file: {path}")
        text = path.read_text().replace(",", " ")
        rows = [line.split() for line in text.splitlines() if line.strip() and line[0] != "#"]
        try:
            model = np.array([[float(v) for v in r[:3]] for r in rows], dtype=np.float64)
        except ValueError:
            raise ValueError(
                f"target: {path} must hold 3 numbers (x y z, metres) per line"
            ) from None
        if model.ndim != 2 or model.shape[1] != 3 or len(model) < 4:
            raise ValueError(f"target: {path} must hold at least 4 points (x y z per line)")
        return DotTracker(camera, model), model
    raise ValueError(f"target: unknown kind '{kind}'; valid: 'aruco', 'dots'")


def _detect(detector, frame):
    return detector.track(frame) if isinstance(detector, DotTracker) else detector.detect(frame)


def _pose(model, pixels, camera):
    """Pose cTo from the detected pixels: POSIT + refinement on the undistorted pixels."""
    estimate = core.posit(model, camera.undistort(pixels), camera.pinhole(), refine=True)
    if estimate.status not in ("converged", "max_iterations"):
        return None
    return estimate.cTo


def _is_image(desired) -> bool:
    """True if `desired` names an image file (by its suffix)."""
    return (
        not isinstance(desired, np.ndarray)
        and desired is not None
        and Path(str(desired)).suffix.lower() in _IMAGE_SUFFIXES
    )


def _desired_pose(desired, camera, detector, model, first_pose, prior_cTo=None):
    """cdTo from None (the first frame's pose), an image file, a .npy (4, 4) or 'x,y,z,rx,ry,rz'.

    The dots of a desired image are associated to the model as the video's are: among the
    orders a symmetric model fits equally, the one whose pose is nearest `prior_cTo` (the
    user's prior, else the video's first pose)."""
    if desired is None:
        return first_pose
    if isinstance(desired, np.ndarray):
        return np.asarray(desired, dtype=np.float64)  # validated by Servo.set_desired_pose
    text = str(desired)
    path = Path(text)
    if path.suffix.lower() in _IMAGE_SUFFIXES:
        cv2 = require("cv2")

        image = cv2.imread(str(path), cv2.IMREAD_GRAYSCALE) if path.is_file() else None
        if image is None:
            raise ValueError(f"desired: cannot read the image {path}")
        if isinstance(detector, DotTracker):
            found = DotTracker(
                camera,
                model,
                prior_cTo=prior_cTo,
                polarity=detector.polarity,
                threshold=detector.threshold,
                min_area=detector.min_area,
                max_area=detector.max_area,
                max_reprojection=detector.max_reprojection,
            ).track(image)
        else:
            found = detector.detect(image)
        if found.state == "ambiguous":
            raise ValueError(
                f"desired: the dot model is symmetric, so {path} fits several orders of its "
                "dots with different poses; pass a prior pose of the first frame (--prior "
                "'x,y,z,rx,ry,rz' or a .npy, or its dots' pixels), use an asymmetric model, "
                "or give the desired pose as 'x,y,z,rx,ry,rz' or a .npy"
            )
        if not found.valid:
            raise ValueError(f"desired: the target is not found in {path} ({found.state})")
        cdTo = _pose(model, found.pixels, camera)
        if cdTo is None:
            raise ValueError(f"desired: the pose estimate in {path} failed")
        return cdTo
    if path.suffix.lower() == ".npy":
        if not path.is_file():
            raise ValueError(f"desired: no such file: {path}")
        return np.load(path)
    try:
        values = [float(v) for v in text.split(",")]
    except ValueError:
        values = []
    if len(values) != 6:
        raise ValueError(
            "desired: expected an image file, a .npy pose (4, 4) or 'x,y,z,rx,ry,rz' (metres, "
            f"u theta radians), got {text!r}"
        )
    return core.pose(values[:3], values[3:])


def _prior(prior, n: int):
    """(prior_cTo, initial_pixels) from a pose (4, 4) or pixels (n, 2): an array, a .npy or
    text file of one of them, or 'x,y,z,rx,ry,rz' (metres, u theta radians)."""
    if prior is None:
        return None, None
    if isinstance(prior, (str, os.PathLike)):
        text = str(prior)
        path = Path(text)
        if path.suffix.lower() in (".npy", ".txt", ".csv") or path.is_file():
            if not path.is_file():
                raise ValueError(f"prior: no such file: {path}")
            try:
                if path.suffix.lower() == ".npy":
                    value = np.load(path, allow_pickle=False)
                else:
                    value = np.loadtxt(path, delimiter=None, ndmin=2, comments="#")
            except (ValueError, OSError) as error:
                raise ValueError(f"prior: {path} holds no array of numbers ({error})") from None
        else:
            try:
                values = [float(v) for v in text.split(",")]
            except ValueError:
                values = []
            if len(values) != 6 or not all(math.isfinite(v) for v in values):
                raise ValueError(
                    "prior: expected a pose ('x,y,z,rx,ry,rz', metres and u theta radians, or a "
                    f"(4, 4) .npy or text file) or the dots' pixels ((n, 2) file), got {text!r}"
                )
            return core.pose(values[:3], values[3:]), None
    else:
        value = prior
    try:
        value = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise TypeError(
            f"prior: expected a pose (4, 4) or pixels ({n}, 2), got {prior!r}"
        ) from None
    if value.shape == (4, 4):
        return _checks.pose(value, "prior"), None
    if value.shape == (n, 2):
        if not np.all(np.isfinite(value)):
            raise ValueError("prior: the pixels must be finite")
        return None, value
    raise ValueError(
        f"prior: expected a pose (4, 4) or the {n} dots' pixels ({n}, 2), got shape {value.shape}"
    )


def track_video(
    video,
    camera,
    target,
    scheme: str,
    desired=None,
    out=None,
    *,
    gain: float = 0.5,
    max_frames: int | None = None,
    fps: float | None = None,
    prior=None,
) -> list[dict]:
    """Detection, pose, error and the commanded twist for every frame of a video.

    Parameters
    ----------
    video : str, path-like, int or cv2.VideoCapture
        A video file, a camera index, or an opened capture.
    camera : Camera or str or path-like
        The calibrated camera, or its calibration file (see ``read_camera``).
    target : str or (detector, model_points)
        ``aruco:DICT:ID:SIDE`` or ``dots:FILE`` (see ``parse_target``).
    scheme : str
        A monocular scheme of the registry (`visualservo.schemes`, ``monocular``) measured
        from pixels or a pose: every one but 'photometric'.
    desired : None, str, path-like or array_like (4, 4)
        The desired pose cdTo: an image of the target at the goal, a ``.npy`` pose, a string
        'x,y,z,rx,ry,rz' (metres, u theta in radians), or None for the first detected pose.
    out : str or path-like, optional
        Folder for ``track.csv`` and ``annotated.avi`` (created); None writes nothing.
    gain : float
        lambda (1/s) of the task.
    max_frames : int, optional
        Stop after this many frames (needed for a live camera).
    fps : float, optional
        Frame rate of the annotated video and of the time column; default the video's (or 25).
    prior : None, str, path-like or array_like (4, 4) or (n, 2)
        For a dot model: what resolves the association of its dots at the first frame when
        the model is symmetric (a square, a regular tetrahedron fit several orders equally,
        with different poses). A prior pose cTo of the first frame (array, ``.npy`` or text
        file (4, 4), or 'x,y,z,rx,ry,rz'; the order whose pose is nearest it is taken), or the
        dots' pixels (n, 2) at the first frame in model order (array, ``.npy`` or text file).
        Without it, a desired pose given as a pose (not an image) is the prior. A desired
        image is associated with the prior pose, else with the first frame's pose, so both
        use the same order: of the goals that look alike, the one nearest the start (the
        least motion); give the desired pose as a pose for a goal farther than half a
        symmetry turn. A symmetric model with neither gives 'ambiguous' rows (no command).

    Returns
    -------
    list of dict
        One row per frame: frame, time, state, valid, the pixels u0, v0, ..., the pose (tx, ty,
        tz in m, rx, ry, rz u theta in rad), error_norm, the twist vx..wz (m/s, rad/s), and
        the task status. Frames where nothing is found have valid False and empty values.

    Raises
    ------
    ValueError
        A video that cannot be opened, an unknown dictionary or target, a stereo scheme, a
        calibration whose image size differs from the frames, a desired pose that cannot be
        read. A frame without the target is a row with valid False, not an error.
    """
    cv2 = require("cv2")

    monocular = _monocular()
    if scheme not in monocular:
        raise ValueError(
            f"scheme: track follows one camera; use one of {', '.join(monocular)}, got {scheme!r}"
        )
    if fps is not None and (
        isinstance(fps, bool) or not isinstance(fps, numbers.Real) or not (0 < fps < math.inf)
    ):
        raise ValueError(
            f"fps: must be a finite frame rate > 0 (or None: the video's), got {fps!r}"
        )
    if max_frames is not None and (
        isinstance(max_frames, bool)
        or not isinstance(max_frames, numbers.Integral)
        or max_frames < 0
    ):
        raise ValueError(
            f"max_frames: must be an integer >= 0 (or None: every frame), got {max_frames!r}"
        )
    if out is not None and Path(out).exists() and not Path(out).is_dir():
        raise ValueError(f"out: {out} exists and is not a folder")
    if isinstance(camera, (str, os.PathLike)):
        camera = read_camera(camera)
    if not isinstance(camera, core.Camera):
        raise TypeError(f"camera: expected a Camera or a calibration file, got {camera!r}")
    detector, model = parse_target(target, camera) if isinstance(target, str) else target
    prior_cTo, prior_pixels = _prior(prior, len(model))
    if prior is not None and not isinstance(detector, DotTracker):
        raise ValueError("prior: only a dot target needs one (a marker's corners are ordered)")
    if isinstance(detector, DotTracker):
        if prior_cTo is None and prior_pixels is None and desired is not None:
            if not _is_image(desired):
                # The desired pose resolves the first frame's order: the one nearest the goal.
                given = _desired_pose(desired, camera, detector, model, None)
                try:
                    prior_cTo = _checks.pose(given, "desired")
                except (TypeError, ValueError):
                    prior_cTo = None  # refused below, by Servo.set_desired_pose
        if prior_cTo is not None:
            detector.prior_cTo = prior_cTo
        if prior_pixels is not None:
            detector.reset(initial_pixels=prior_pixels)
    if isinstance(video, cv2.VideoCapture):
        capture, name = video, "capture"
    else:
        name = str(video)
        if not isinstance(video, int) and not Path(name).is_file():
            raise ValueError(f"video: no such file: {name}")
        capture = cv2.VideoCapture(video if isinstance(video, int) else name)
    if not capture.isOpened():
        raise ValueError(f"video: cannot open {name}")
    rate = fps or capture.get(cv2.CAP_PROP_FPS) or 25.0
    if not (rate > 0 and math.isfinite(rate)):
        rate = 25.0  # a video that does not know its rate (given fps was checked above)
    n = len(model)
    servo = None
    writer = None
    desired_pixels = None
    rows: list[dict] = []
    columns = (
        ["frame", "time", "state", "valid"]
        + [f"{c}{i}" for i in range(n) for c in ("u", "v")]
        + ["tx", "ty", "tz", "rx", "ry", "rz", "error_norm", "vx", "vy", "vz", "wx", "wy", "wz"]
        + ["status"]
    )
    table = None
    if out is not None:
        out = Path(out)
        out.mkdir(parents=True, exist_ok=True)
        # Streamed: each row is written and flushed with its frame, so a capture that fails
        # midway keeps every row before it.
        table = open(out / "track.csv", "w", newline="")  # closed below
        w = csv.DictWriter(table, fieldnames=columns)
        w.writeheader()
    try:
        k = 0
        while max_frames is None or k < max_frames:
            ok, frame = capture.read()
            if not ok or frame is None:
                break
            gray = as_gray(frame, "video", camera)
            found = _detect(detector, gray)
            row = {c: "" for c in columns}
            row.update(frame=k, time=k / rate, state=found.state, valid=found.valid)
            cTo = _pose(model, found.pixels, camera) if found.valid else None
            if found.valid:
                for i, (u, v) in enumerate(found.pixels):
                    row[f"u{i}"], row[f"v{i}"] = float(u), float(v)
            if cTo is not None:
                if servo is None:
                    cdTo = _desired_pose(
                        desired,
                        camera,
                        detector,
                        model,
                        cTo,
                        prior_cTo=cTo if prior_cTo is None else prior_cTo,
                    )
                    servo = core.Servo(
                        scheme,
                        camera=camera,
                        target=model,
                        three_d="estimated",
                        refine_pose=True,
                        gain=gain,
                    )
                    servo.set_desired_pose(cdTo)
                    desired_pixels = camera.project(core.transform_points(cdTo, model))
                vec = core.pose_vector(cTo)
                row.update(zip(("tx", "ty", "tz", "rx", "ry", "rz"), map(float, vec)))
                result = _command(servo, found.pixels)
                row["status"] = result.status
                row["error_norm"] = float(result.error_norm)
                row.update(zip(("vx", "vy", "vz", "wx", "wy", "wz"), map(float, result.twist)))
            rows.append(row)
            if table is not None:
                w.writerow(row)
                table.flush()
            if out is not None:
                if writer is None:
                    writer = cv2.VideoWriter(
                        str(out / "annotated.avi"),
                        cv2.VideoWriter_fourcc(*"MJPG"),
                        rate,
                        (gray.shape[1], gray.shape[0]),
                    )
                    if not writer.isOpened():
                        raise ValueError(f"out: cannot write a video in {out}")
                writer.write(_annotate(gray, found, desired_pixels, row))
            k += 1
    finally:
        if table is not None:
            table.close()
        if writer is not None:
            writer.release()
        if not isinstance(video, cv2.VideoCapture):
            capture.release()
    return rows


def _command(servo, pixels):
    """The twist the task commands from the detected pixels (image pixels; Servo undistorts
    them and estimates the 3D part by POSIT)."""
    return servo.update(pixels)


def _annotate(gray, found, desired_pixels, row):
    cv2 = require("cv2")

    image = cv2.cvtColor(gray, cv2.COLOR_GRAY2BGR)
    if desired_pixels is not None:
        for u, v in desired_pixels:
            cv2.drawMarker(
                image, (int(round(u)), int(round(v))), (0, 200, 0), cv2.MARKER_CROSS, 12, 1
            )
    if found.valid:
        for i, (u, v) in enumerate(found.pixels):
            cv2.circle(image, (int(round(u)), int(round(v))), 6, (0, 0, 255), 1, cv2.LINE_AA)
            cv2.putText(
                image,
                str(i),
                (int(u) + 6, int(v) - 6),
                cv2.FONT_HERSHEY_SIMPLEX,
                0.4,
                (0, 0, 255),
                1,
            )
    text = f"{row['frame']}: {row['state']}"
    if row["error_norm"] != "":
        text += (
            f"  |e| {row['error_norm']:.3g}  v ({row['vx']:+.3f} {row['vy']:+.3f} {row['vz']:+.3f})"
        )
    cv2.putText(image, text, (5, 15), cv2.FONT_HERSHEY_SIMPLEX, 0.4, (255, 0, 0), 1, cv2.LINE_AA)
    return image
