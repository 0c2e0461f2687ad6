"""ArUco and AprilTag marker detection (``cv2.aruco.ArucoDetector``) in model order."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import _checks
from .._core import Camera
from .._extras import require
from .images import as_gray

__all__ = ["MarkerDetection", "MarkerDetector", "aruco_dictionary", "dictionary_names"]


def dictionary_names() -> list[str]:
    """The names of OpenCV's predefined ArUco/AprilTag dictionaries ('DICT_4X4_50', ...)."""
    cv2 = require("cv2")

    return sorted(
        n
        for n in dir(cv2.aruco)
        if n.startswith("DICT_") and isinstance(getattr(cv2.aruco, n), int)
    )


def aruco_dictionary(name: str):
    """OpenCV's predefined dictionary `name` ('DICT_4X4_50', 'DICT_APRILTAG_36h11', ...).

    Parameters
    ----------
    name : str
        The name of a ``cv2.aruco`` predefined dictionary.

    Raises
    ------
    ValueError
        Unknown name (the message lists the valid ones).
    """
    return _dictionary(name, "name")


def _dictionary(name, argument: str):
    """aruco_dictionary(name), its errors naming `argument` (as the caller wrote it)."""
    cv2 = require("cv2")

    if not isinstance(name, str):
        raise TypeError(f"{argument}: expected a str, got {type(name).__name__}")
    key = name if name.startswith("DICT_") else "DICT_" + name
    names = dictionary_names()
    if key not in names:
        raise ValueError(f"{argument}: unknown '{name}'; valid: {', '.join(names)}")
    return cv2.aruco.getPredefinedDictionary(getattr(cv2.aruco, key))


@dataclass(frozen=True)
class MarkerDetection:
    """One frame's result: the marker's four corners in model order, or nothing.

    Attributes
    ----------
    pixels : numpy.ndarray, shape (4, 2), or None
        Corners (u, v) in pixels (top-left, top-right, bottom-right, bottom-left: the order of
        ``MarkerDetector.model_points``); None when not found (a missing measurement is
        absent, never NaN: docs/conventions.md, "Missing measurements").
    valid : bool
        True if the marker was found.
    state : str
        'tracking' (found) or 'not_found'.
    """

    pixels: np.ndarray | None
    valid: bool
    state: str


class MarkerDetector:
    """Finds one ArUco/AprilTag marker by id and returns its corners in model order.

    Parameters
    ----------
    dictionary : str
        OpenCV predefined dictionary ('DICT_4X4_50', 'DICT_APRILTAG_36h11', ...).
    marker_id : int
        The marker to report (others are ignored).
    side : float
        Side of the black square, metres (> 0): the model points are its corners.
    camera : Camera, optional
        If given, images must have its size.
    refinement : {'edges', 'subpix', 'contour', 'apriltag', 'none'}
        'edges' (default): OpenCV's sub-pixel corner search, then each side of the marker is
        located to sub-pixel accuracy along its normal at 1-px steps (the integral of the
        normalised intensity profile across the edge, insensitive to a symmetric blur), a line
        is fitted to each side in undistorted pixels, and the corners are the intersections
        of adjacent sides (distorted back). The other names are OpenCV's refinements alone;
        ``cv2.cornerSubPix`` leaves an inward bias of about 0.13 px on the marker's L-shaped
        corners, the edge fit about 0.02 px.

    Notes
    -----
    The model points are those of ``imaging.MarkerTarget``: the marker on the plane z = 0
    of its object frame, corners (-s/2, -s/2, 0), (s/2, -s/2, 0), (s/2, s/2, 0), (-s/2, s/2, 0),
    the marker facing -z. Works on frames from ``cv2.VideoCapture`` (BGR) as well as grey images.
    """

    def __init__(
        self,
        dictionary: str,
        marker_id: int,
        side: float,
        camera: Camera | None = None,
        refinement: str = "edges",
    ):
        cv2 = require("cv2")

        self.dictionary_name = dictionary
        self._dictionary = _dictionary(dictionary, "dictionary")
        count = self._dictionary.bytesList.shape[0]
        if not 0 <= _checks.integer(marker_id, "marker_id") < count:
            raise ValueError(f"marker_id: {marker_id} is not in {dictionary} (0-{count - 1})")
        side = _checks.real_number(side, "side", minimum=0.0, strict=True)
        if camera is not None and not isinstance(camera, Camera):
            raise TypeError(f"camera: expected a Camera, got {type(camera).__name__}")
        methods = {
            "edges": cv2.aruco.CORNER_REFINE_SUBPIX,
            "subpix": cv2.aruco.CORNER_REFINE_SUBPIX,
            "contour": cv2.aruco.CORNER_REFINE_CONTOUR,
            "apriltag": cv2.aruco.CORNER_REFINE_APRILTAG,
            "none": cv2.aruco.CORNER_REFINE_NONE,
        }
        if refinement not in methods:
            raise ValueError(
                f"refinement: unknown '{refinement}'; valid: {', '.join(repr(m) for m in methods)}"
            )
        self.marker_id = int(marker_id)
        self.side = float(side)
        self.camera = camera
        self.refinement = refinement
        parameters = cv2.aruco.DetectorParameters()
        parameters.cornerRefinementMethod = methods[refinement]
        parameters.cornerRefinementWinSize = 4
        parameters.cornerRefinementMinAccuracy = 0.001
        parameters.cornerRefinementMaxIterations = 100
        self._detector = cv2.aruco.ArucoDetector(self._dictionary, parameters)

    def __repr__(self) -> str:
        return (
            f"MarkerDetector(dictionary='{self.dictionary_name}', marker_id={self.marker_id}, "
            f"side={self.side}, refinement='{self.refinement}')"
        )

    @property
    def model_points(self) -> np.ndarray:
        """Corners (4, 3) in the marker's object frame, metres, in the detection order."""
        h = 0.5 * self.side
        return np.array([[-h, -h, 0.0], [h, -h, 0.0], [h, h, 0.0], [-h, h, 0.0]])

    def detect(self, image) -> MarkerDetection:
        """The corners of the marker in `image` (uint8 grey, BGR or BGRA).

        Parameters
        ----------
        image : numpy.ndarray of uint8, shape (H, W), (H, W, 1), (H, W, 3) or (H, W, 4)
            The frame, the camera's width x height.

        Raises
        ------
        ValueError
            Wrong dtype, shape or channel count, an empty image, or a size that differs from
            the camera's. A frame without the marker is the state 'not_found', not an error.
        """
        gray = as_gray(image, "image", self.camera)
        corners, ids, _ = self._detector.detectMarkers(gray)
        if ids is not None:
            for c, i in zip(corners, ids.ravel()):
                if int(i) == self.marker_id:
                    pixels = np.asarray(c, dtype=np.float64).reshape(4, 2)
                    if self.refinement == "edges":
                        pixels = self._refine_edges(gray, pixels)
                    return MarkerDetection(pixels, True, "tracking")
        return MarkerDetection(None, False, "not_found")

    def _refine_edges(self, gray: np.ndarray, corners: np.ndarray) -> np.ndarray:
        """Corners as intersections of lines fitted to sub-pixel edge points of the 4 sides."""
        cv2 = require("cv2")

        bits = self._dictionary.markerSize + 2
        side_px = np.mean(np.linalg.norm(corners - np.roll(corners, 1, axis=0), axis=1))
        reach = float(np.clip(0.45 * side_px / bits, 1.0, 4.0))  # stay within the border bit
        # Samples from -reach to +reach, both ends included, at most 0.25 px apart: the step's
        # position below assumes the profile is integrated over exactly [-reach, reach] (a grid
        # that stopped short of +reach moved every side outward by the shortfall, up to 0.25 px).
        offsets = np.linspace(-reach, reach, int(np.ceil(2.0 * reach / 0.25)) + 1)
        image = gray.astype(np.float32)
        centre = corners.mean(axis=0)
        lines = []
        for j in range(4):
            a, b = corners[j], corners[(j + 1) % 4]
            length = np.linalg.norm(b - a)
            if length < 8:
                return corners
            direction = (b - a) / length
            normal = np.array([direction[1], -direction[0]])
            if normal @ (0.5 * (a + b) - centre) < 0:
                normal = -normal  # outward, from the black border to the white quiet zone
            t = np.arange(0.15 * length, 0.85 * length, 1.0)
            base = a + np.outer(t, direction)
            samples = base[:, None, :] + offsets[None, :, None] * normal
            profile = cv2.remap(
                image,
                samples[..., 0].astype(np.float32),
                samples[..., 1].astype(np.float32),
                cv2.INTER_LINEAR,
                borderMode=cv2.BORDER_REPLICATE,
            )
            inside, outside = profile[:, :2].mean(axis=1), profile[:, -2:].mean(axis=1)
            contrast = outside - inside
            ok = contrast > 20.0
            if ok.sum() < 4:
                return corners
            # Step at s0: the normalised profile integrates to (reach - s0) over [-reach, reach].
            w = np.clip((profile[ok] - inside[ok, None]) / contrast[ok, None], 0.0, 1.0)
            s0 = reach - np.trapezoid(w, offsets, axis=1)
            points = base[ok] + s0[:, None] * normal
            if self.camera is not None and self.camera.has_distortion:
                try:
                    points = self.camera.undistort(points)
                except ValueError:
                    return corners
            mean = points.mean(axis=0)
            _, _, vt = np.linalg.svd(points - mean)
            n = vt[1]  # the line n . x = n . mean
            lines.append((n, n @ mean))
        refined = np.empty_like(corners)
        for j in range(4):
            (n1, d1), (n2, d2) = lines[(j - 1) % 4], lines[j]  # the sides meeting at corner j
            M = np.array([n1, n2])
            if abs(np.linalg.det(M)) < 1e-9:
                return corners
            refined[j] = np.linalg.solve(M, [d1, d2])
        if self.camera is not None and self.camera.has_distortion:
            try:
                refined = self.camera.distort(refined)
            except ValueError:
                return corners
        if np.max(np.linalg.norm(refined - corners, axis=1)) > 2.0:
            return corners  # the fit disagrees with OpenCV's corners: keep those
        return refined
