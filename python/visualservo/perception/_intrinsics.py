"""Camera intrinsics from images of a board (``cv2.calibrateCamera``), and its coverage figure.

Every image is searched for the board; one where it is not found is reported (its name in
``not_found``) and the others are used. OpenCV's plumb-bob model (k1, k2, p1, p2, k3) is
estimated unless told otherwise; the result is a ``Camera`` that ``write_camera`` saves as the
OpenCV YAML ``read_camera`` reads.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from .. import _core
from ._boards import Board, parse_board
from ._images import gray8

__all__ = ["IntrinsicsCalibration", "calibrate_camera", "plot_coverage"]


class IntrinsicsCalibration:
    """The outcome of `calibrate_camera`.

    Attributes
    ----------
    camera : Camera
        The calibrated camera (K, distortion, image size).
    rms_px : float
        RMS reprojection error over every corner used, pixels.
    names : list of str
        The images' names (paths, or 'image k' for arrays), in input order.
    per_image_rms_px : dict
        {name: RMS reprojection error of that image's corners, px} for the images used.
    not_found : list of str
        Names of the images where the board was not found (not used).
    cTo : dict
        {name: (4, 4) pose of the board in the camera} for the images used.
    pixels : dict
        {name: (k, 2) detected corners} for the images used.
    ids : dict
        {name: (k,) corner ids (rows of ``board.object_points``)}.
    board : Board
    """

    def __init__(self, **fields):
        self.__dict__.update(fields)

    def __repr__(self) -> str:
        return (
            f"IntrinsicsCalibration(camera={self.camera!r}, rms_px={self.rms_px:.4g}, "
            f"used={len(self.per_image_rms_px)}, not_found={len(self.not_found)})"
        )


def _load(image, k):
    """(name, uint8 grey) of a path or an array."""
    if isinstance(image, (str, os.PathLike)):
        import cv2

        path = Path(image)
        gray = cv2.imread(str(path), cv2.IMREAD_GRAYSCALE)
        if gray is None:
            raise ValueError(f"images: cannot read '{path}' as an image")
        return str(path), gray
    return f"image {k}", gray8(image, f"images[{k}]")


def calibrate_camera(images, board, *, model="plumb_bob", fix_principal_point=False):
    """Intrinsics and distortion from images of a calibration board.

    Parameters
    ----------
    images : sequence of numpy.ndarray or path
        Grey or BGR uint8 images (or float grey in [0, 1]), or image files, all of one size.
    board : Board or str
        A `Board`, or its specification ``chessboard:COLSxROWS:SQUARE`` /
        ``charuco:COLSxROWS:SQUARE:MARKER[:DICT]``.
    model : {'plumb_bob', 'radial2', 'rational'}, default 'plumb_bob'
        Distortion estimated: (k1, k2, p1, p2, k3), (k1, k2, p1, p2) with k3 = 0, or OpenCV's
        rational model (8 coefficients).
    fix_principal_point : bool, default False

    Returns
    -------
    IntrinsicsCalibration

    Raises
    ------
    ValueError
        Fewer than 3 images in which the board is found (the message lists the others), images
        of different sizes, an unreadable file or a bad image (named by its index), a bad board
        specification.
    """
    import cv2

    if isinstance(board, str):
        board = parse_board(board)
    if not isinstance(board, Board):
        raise TypeError(f"board: expected a Board or a str, got {type(board).__name__}")
    if isinstance(images, (str, os.PathLike, np.ndarray)):
        images = [images]
    images = list(images)
    if not images:
        raise ValueError("images: empty")
    flags = {
        "plumb_bob": 0,
        "radial2": cv2.CALIB_FIX_K3,
        "rational": cv2.CALIB_RATIONAL_MODEL,
    }.get(model)
    if flags is None:
        raise ValueError(f"model: unknown '{model}'; valid: 'plumb_bob', 'radial2', 'rational'")
    if fix_principal_point:
        flags |= cv2.CALIB_FIX_PRINCIPAL_POINT
    names, object_points, image_points, found_ids, not_found = [], [], [], [], []
    all_names = []
    size = None
    model_points = board.object_points
    for k, image in enumerate(images):
        name, gray = _load(image, k)
        all_names.append(name)
        if size is None:
            size = gray.shape[::-1]
        elif gray.shape[::-1] != size:
            raise ValueError(
                f"images: '{name}' is {gray.shape[1]} x {gray.shape[0]} pixels, the first "
                f"{size[0]} x {size[1]}"
            )
        detection = board.detect(gray)
        if detection is None:
            not_found.append(name)
            continue
        ids, pixels = detection
        names.append(name)
        found_ids.append(ids)
        object_points.append(model_points[ids].astype(np.float32))
        image_points.append(pixels.astype(np.float32).reshape(-1, 1, 2))
    if len(names) < 3:
        raise ValueError(
            f"images: the board was found in {len(names)} image(s), at least 3 are needed "
            f"(not found in: {', '.join(not_found) or 'none'})"
        )
    criteria = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 200, 1e-12)
    rms, K, dist, rvecs, tvecs = cv2.calibrateCamera(
        object_points, image_points, size, None, None, flags=flags, criteria=criteria
    )
    dist = np.asarray(dist, dtype=np.float64).ravel()
    if dist.size > 5 and not np.any(dist[5:]):
        dist = dist[:5]
    camera = _core.Camera.from_opencv(np.asarray(K, dtype=np.float64), dist, size)
    per_image, poses, pixels_of, ids_of = {}, {}, {}, {}
    for name, op, ip, ids, rv, tv in zip(
        names, object_points, image_points, found_ids, rvecs, tvecs
    ):
        projected, _ = cv2.projectPoints(op, rv, tv, K, dist)
        residual = projected.reshape(-1, 2) - ip.reshape(-1, 2)
        per_image[name] = float(np.sqrt(np.mean(np.sum(residual**2, axis=1))))
        poses[name] = _core.pose_from_rvec_tvec(np.ravel(rv), np.ravel(tv))
        pixels_of[name] = ip.reshape(-1, 2).astype(np.float64)
        ids_of[name] = ids
    return IntrinsicsCalibration(
        camera=camera,
        rms_px=float(rms),
        names=all_names,
        per_image_rms_px=per_image,
        not_found=not_found,
        cTo=poses,
        pixels=pixels_of,
        ids=ids_of,
        board=board,
    )


def plot_coverage(calibration, path=None):
    """The coverage figure: every detected corner over the image, and per-image RMS errors.

    Parameters
    ----------
    calibration : IntrinsicsCalibration
    path : str or path-like, optional
        Written as ``path`` with the suffixes .png and .svg (the suffix given, if any, is
        replaced).

    Returns
    -------
    (matplotlib.figure.Figure, list of pathlib.Path)
    """
    import matplotlib.patches

    if not isinstance(calibration, IntrinsicsCalibration):
        raise TypeError(
            f"calibration: expected an IntrinsicsCalibration, got {type(calibration).__name__}"
        )
    from matplotlib.figure import Figure

    cam = calibration.camera
    fig = Figure(figsize=(11, 4.2))
    ax, bx = fig.subplots(1, 2, gridspec_kw={"width_ratios": [1.35, 1]})
    for k, (name, px) in enumerate(calibration.pixels.items()):
        ax.plot(px[:, 0], px[:, 1], ".", ms=3, color=f"C{k % 10}", label=name)
    ax.add_patch(
        matplotlib.patches.Rectangle((0, 0), cam.width, cam.height, fill=False, color="k", lw=1)
    )
    ax.set_xlim(-0.02 * cam.width, 1.02 * cam.width)
    ax.set_ylim(1.02 * cam.height, -0.02 * cam.height)  # v down, as in the image
    ax.set_aspect("equal")
    ax.set_xlabel("u [px]")
    ax.set_ylabel("v [px]")
    ax.set_title(f"Corner coverage: {len(calibration.pixels)} images")
    names = list(calibration.per_image_rms_px)
    bx.bar(range(len(names)), [calibration.per_image_rms_px[n] for n in names], color="C0")
    bx.axhline(
        calibration.rms_px, color="k", ls="--", lw=1, label=f"all: {calibration.rms_px:.3f} px"
    )
    bx.set_xlabel("image (used, in input order)")
    bx.set_ylabel("RMS reprojection error [px]")
    title = "Per-image reprojection error"
    if calibration.not_found:
        title += f" ({len(calibration.not_found)} without the board)"
    bx.set_title(title)
    bx.legend()
    fig.tight_layout()
    written = []
    if path is not None:
        stem = Path(path)
        stem = stem.with_suffix("") if stem.suffix in (".png", ".svg") else stem
        stem.parent.mkdir(parents=True, exist_ok=True)
        for ext in ("png", "svg"):
            out = stem.with_name(stem.name + "." + ext)
            fig.savefig(out, dpi=110 if ext == "png" else None)
            written.append(out)
    return fig, written
