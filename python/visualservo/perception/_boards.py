"""Calibration boards: chessboards and ChArUco boards, their detection and their rendering.

A board lies in the plane z = 0 of its frame o, x along its columns and y along its rows,
metres. ``Board.object_points`` are its inner chessboard corners (row by row), the points whose
pixels the detector returns with their ids (the row index into ``object_points``).

The board specification of the command line:

- ``chessboard:COLSxROWS:SQUARE``: COLS x ROWS *inner* corners (OpenCV's pattern size), squares
  of SQUARE metres; corner (i, j) at (i SQUARE, j SQUARE, 0).
- ``charuco:COLSxROWS:SQUARE:MARKER[:DICT]``: COLS x ROWS *squares*, markers of MARKER metres
  from the ArUco dictionary DICT (default DICT_5X5_100); OpenCV's corner coordinates
  (``CharucoBoard.getChessboardCorners``: origin at the board's outer corner).

``render_board`` draws a board through a camera with its lens distortion: each output pixel is
supersampled, its sub-pixels undistorted (``Camera.normalize``), their rays cut with the board
plane and the board image sampled there (``cv2.remap``); the sub-pixels are then averaged. The
corners' true pixels are ``Camera.project`` of the object points.
"""

from __future__ import annotations

import numpy as np

from .. import _checks, _core

__all__ = ["Board", "board_poses", "parse_board", "render_board"]

KINDS = ("chessboard", "charuco")


class Board:
    """A calibration board.

    Parameters
    ----------
    kind : {'chessboard', 'charuco'}
    columns, rows : int
        Chessboard: inner corners per row and per column (>= 2). ChArUco: squares (>= 3).
    square : float
        Side of a square, metres.
    marker : float, optional
        ChArUco: side of a marker, metres (< square).
    dictionary : str, default 'DICT_5X5_100'
        ChArUco: the ArUco dictionary's OpenCV name.
    """

    def __init__(self, kind, columns, rows, square, marker=None, dictionary="DICT_5X5_100"):
        if kind not in KINDS:
            raise ValueError(f"board: unknown kind '{kind}'; valid: " + ", ".join(KINDS))
        low = 2 if kind == "chessboard" else 3
        self.kind = kind
        self.columns = _checks.integer(columns, "columns", minimum=low, maximum=1000)
        self.rows = _checks.integer(rows, "rows", minimum=low, maximum=1000)
        self.square = _checks.real_number(square, "square", minimum=0.0, strict=True)
        self.marker = None
        self.dictionary = dictionary
        self._charuco = None
        self._texture = None  # the board image render_board samples, made once
        if kind == "charuco":
            if marker is None:
                raise ValueError("marker: a ChArUco board needs the marker side")
            self.marker = _checks.real_number(marker, "marker", minimum=0.0, strict=True)
            if self.marker >= self.square:
                raise ValueError(f"marker: {self.marker} m is not smaller than the square")
            import cv2

            from ..imaging import aruco_dictionary

            self._charuco = cv2.aruco.CharucoBoard(
                (self.columns, self.rows), self.square, self.marker, aruco_dictionary(dictionary)
            )

    def __getstate__(self):
        # The OpenCV board does not pickle: it is rebuilt from the fields that made it.
        state = dict(self.__dict__)
        state["_charuco"] = None
        return state

    def __setstate__(self, state):
        self.__dict__.update(state)
        if self.kind == "charuco":
            import cv2

            from ..imaging import aruco_dictionary

            self._charuco = cv2.aruco.CharucoBoard(
                (self.columns, self.rows),
                self.square,
                self.marker,
                aruco_dictionary(self.dictionary),
            )

    @property
    def object_points(self) -> np.ndarray:
        """Inner corners (n, 3) in the board frame, metres (z = 0), row by row."""
        if self._charuco is not None:
            return np.asarray(self._charuco.getChessboardCorners(), dtype=np.float64).reshape(-1, 3)
        j, i = np.mgrid[0 : self.rows, 0 : self.columns]
        return np.column_stack([i.ravel(), j.ravel(), np.zeros(i.size)]) * self.square

    @property
    def extent(self):
        """(x_min, y_min, x_max, y_max) of the board image (one square of white margin), m."""
        s = self.square
        if self.kind == "chessboard":
            return (-2 * s, -2 * s, (self.columns + 1) * s, (self.rows + 1) * s)
        return (-s, -s, (self.columns + 1) * s, (self.rows + 1) * s)

    def image(self, texels_per_square=100) -> np.ndarray:
        """The board as a uint8 grey image covering `extent` (black squares, white margin).

        Parameters
        ----------
        texels_per_square : int, default 100
            Image pixels along one square's side, in [8, 1000].
        """
        n = _checks.integer(texels_per_square, "texels_per_square", minimum=8, maximum=1000)
        x0, y0, x1, y1 = self.extent
        width = int(round((x1 - x0) / self.square * n))
        height = int(round((y1 - y0) / self.square * n))
        if self._charuco is not None:
            inner = self._charuco.generateImage((self.columns * n, self.rows * n), marginSize=0)
            out = np.full((height, width), 255, np.uint8)
            out[n : n + inner.shape[0], n : n + inner.shape[1]] = inner
            return out
        r, c = np.mgrid[0:height, 0:width]
        a = c // n - 1  # square column index: x in [(a - 1) s, a s)
        b = r // n - 1
        black = ((a + b) % 2 == 0) & (a >= 0) & (a <= self.columns) & (b >= 0) & (b <= self.rows)
        return np.where(black, 0, 255).astype(np.uint8)

    def detect(self, gray):
        """Corner ids (k,) and pixels (k, 2) of the board in an image, or None.

        A chessboard is found whole (``cv2.findChessboardCornersSB``, sub-pixel) or not at all;
        a ChArUco board may be partly seen (at least 6 corners kept).

        Parameters
        ----------
        gray : numpy.ndarray, shape (h, w) or (h, w, 3)
            uint8 grey or BGR image, or float grey in [0, 1].
        """
        import cv2

        from ._images import gray8

        gray = gray8(gray, "gray")
        if self._charuco is None:
            flags = cv2.CALIB_CB_NORMALIZE_IMAGE | cv2.CALIB_CB_ACCURACY
            found, corners = cv2.findChessboardCornersSB(gray, (self.columns, self.rows), flags)
            if not found:
                return None
            pixels = corners.reshape(-1, 2).astype(np.float64)
            # The detector may start from either end of the board. The model's square outside
            # corner 0 (diagonally away from corners 1 and COLS) is black, the one outside the
            # last corner white: sample the first and reverse the order if it is the lighter.
            if self._outer_square_level(gray, pixels, 0) > self._outer_square_level(
                gray, pixels[::-1], 0
            ):
                pixels = pixels[::-1].copy()
            return np.arange(len(pixels)), pixels
        detector = cv2.aruco.CharucoDetector(self._charuco)
        corners, ids, _, _ = detector.detectBoard(gray)
        if ids is None or len(ids) < 6:
            return None
        # A final sub-pixel refinement on a small window (the detector's own is coarser).
        corners = cv2.cornerSubPix(
            gray,
            np.ascontiguousarray(corners, dtype=np.float32).reshape(-1, 1, 2),
            (4, 4),
            (-1, -1),
            (cv2.TERM_CRITERIA_EPS | cv2.TERM_CRITERIA_COUNT, 100, 1e-4),
        )
        return ids.ravel().astype(np.int64), corners.reshape(-1, 2).astype(np.float64)

    def _outer_square_level(self, gray, pixels, k):
        """Grey level at the centre of the square diagonally outside corner k of `pixels`."""
        c = self.columns
        p = pixels[k] - 0.5 * (pixels[k + 1] - pixels[k]) - 0.5 * (pixels[k + c] - pixels[k])
        u = int(np.clip(round(p[0]), 0, gray.shape[1] - 1))
        v = int(np.clip(round(p[1]), 0, gray.shape[0] - 1))
        return float(gray[v, u])

    def __repr__(self) -> str:
        extra = f", marker={self.marker}, dictionary='{self.dictionary}'" if self.marker else ""
        return (
            f"Board(kind='{self.kind}', columns={self.columns}, rows={self.rows}, "
            f"square={self.square}{extra})"
        )


def parse_board(text: str) -> Board:
    """A Board from ``chessboard:COLSxROWS:SQUARE`` or ``charuco:COLSxROWS:SQUARE:MARKER[:DICT]``
    (see the module notes). ValueError naming 'board' for anything else.

    Parameters
    ----------
    text : str
        The board spec: COLSxROWS inner corners (chessboard) or squares (ChArUco), SQUARE and
        MARKER side lengths in m, DICT an ArUco dictionary name.
    """
    if not isinstance(text, str):
        raise TypeError(f"board: expected a str, got {type(text).__name__}")
    parts = text.split(":")
    usage = "chessboard:COLSxROWS:SQUARE or charuco:COLSxROWS:SQUARE:MARKER[:DICT]"
    try:
        kind = parts[0]
        cols, rows = (int(k) for k in parts[1].lower().split("x"))
        square = float(parts[2])
        if kind == "chessboard" and len(parts) == 3:
            return Board("chessboard", cols, rows, square)
        if kind == "charuco" and len(parts) in (4, 5):
            marker = float(parts[3])
            return Board("charuco", cols, rows, square, marker, *parts[4:5])
    except (IndexError, ValueError) as exc:
        raise ValueError(f"board: '{text}' is not {usage} ({exc})") from None
    raise ValueError(f"board: '{text}' is not {usage}")


_MAP_CACHE = {}


def _sub_pixel_rays(camera, supersample):
    """Undistorted normalized coordinates (H s, W s, 2) of the camera's sub-pixel centres."""
    K, dist, size = camera.to_opencv()
    key = (K.tobytes(), dist.tobytes(), size, supersample)
    if key not in _MAP_CACHE:
        s = supersample
        u = (np.arange(camera.width * s) + 0.5) / s - 0.5
        v = (np.arange(camera.height * s) + 0.5) / s - 0.5
        uu, vv = np.meshgrid(u, v)
        m = np.asarray(camera.normalize(np.column_stack([uu.ravel(), vv.ravel()])))
        _MAP_CACHE.clear()  # one camera at a time: the map is large
        _MAP_CACHE[key] = m.reshape(len(v), len(u), 2)
    return _MAP_CACHE[key]


def render_board(board, camera, cTo, *, supersample=2, noise=1.0, seed=0, background=128):
    """An image (H, W) uint8 of `board` at pose cTo through `camera` (its distortion included).

    Parameters
    ----------
    board : Board
    camera : Camera
    cTo : array_like, shape (4, 4)
        The board frame in the camera frame (m).
    supersample : int, default 2
        Sub-pixels per pixel side (averaged).
    noise : float, default 1.0
        Standard deviation of Gaussian grey-level noise (0-255 scale).
    seed : int, default 0
    background : int, default 128
        Grey level where no board is seen.
    """
    import cv2

    if not isinstance(board, Board):
        raise TypeError(f"board: expected a Board, got {type(board).__name__}")
    if not isinstance(camera, _core.Camera):
        raise TypeError(f"camera: expected a Camera, got {type(camera).__name__}")
    cTo = _checks.pose(cTo, "cTo")
    s = _checks.integer(supersample, "supersample", minimum=1, maximum=8)
    noise = _checks.real_number(noise, "noise", minimum=0.0)
    m = _sub_pixel_rays(camera, s)
    texels = 100
    if getattr(board, "_texture", None) is None:
        board._texture = board.image(texels).astype(np.float32)
    texture = board._texture
    x0, y0, _, _ = board.extent
    # Board coordinates (X, Y, 1) ~ [r1 r2 t]^-1 (x, y, 1) of each ray.
    G = np.linalg.inv(cTo[:3, [0, 1, 3]])
    x, y = m[..., 0], m[..., 1]
    w = G[2, 0] * x + G[2, 1] * y + G[2, 2]
    # The ray meets the plane in front of the camera where its depth lambda = 1 / w > 0.
    front = w > 1e-12
    per_m = texels / board.square
    scale = np.where(front, per_m / np.where(front, w, 1.0), 0.0)
    map_x = (G[0, 0] * x + G[0, 1] * y + G[0, 2]) * scale - (x0 * per_m + 0.5)
    map_y = (G[1, 0] * x + G[1, 1] * y + G[1, 2]) * scale - (y0 * per_m + 0.5)
    map_x = np.where(front, map_x, -10.0).astype(np.float32)
    map_y = np.where(front, map_y, -10.0).astype(np.float32)
    big = cv2.remap(
        texture,
        map_x,
        map_y,
        cv2.INTER_LINEAR,
        borderMode=cv2.BORDER_CONSTANT,
        borderValue=float(background),
    )
    image = cv2.resize(big, (camera.width, camera.height), interpolation=cv2.INTER_AREA)
    if noise > 0.0:
        image = image + np.random.default_rng(seed).normal(0.0, noise, image.shape)
    return np.clip(np.round(image), 0, 255).astype(np.uint8)


def board_poses(board, camera, n=15, *, seed=0, distance=(0.3, 0.5), max_tilt=0.7, margin=8.0):
    """Poses cTo (n, 4, 4) of a board that see it whole and together cover the image.

    Candidate poses are drawn (the board's centre on a uniformly drawn pixel at a depth drawn
    in `distance`, m, rotated by up to `max_tilt` rad about x and y and 0.5 rad about z) and
    kept when every corner projects at least `margin` pixels inside the image; of 400
    candidates, n are chosen greedily, each covering the most cells of an 8 x 6 grid of the
    image not yet covered (the grid starts afresh once covered).

    Parameters
    ----------
    board : Board
        The calibration board (frame o: its corner model ``object_points``).
    camera : Camera
        The camera whose image the poses cover.
    n : int, default 15
        Number of poses, in [1, 400].
    seed : int, default 0
        Non-negative seed of the candidate draws.
    distance : (float, float), default (0.3, 0.5)
        Range (near, far) of the board centre's depth, m, both positive.
    max_tilt : float, default 0.7
        Largest rotation about the camera's x and y axes, rad, in [0, 1.4].
    margin : float, default 8.0
        Pixels every corner projects inside the image border.

    Returns
    -------
    numpy.ndarray, shape (n, 4, 4)
    """
    if not isinstance(board, Board):
        raise TypeError(f"board: expected a Board, got {type(board).__name__}")
    if not isinstance(camera, _core.Camera):
        raise TypeError(f"camera: expected a Camera, got {type(camera).__name__}")
    n = _checks.integer(n, "n", minimum=1, maximum=400)
    rng = np.random.default_rng(_checks.integer(seed, "seed", minimum=0))
    near, far = (_checks.real_number(d, "distance", minimum=0.0, strict=True) for d in distance)
    max_tilt = _checks.real_number(max_tilt, "max_tilt", minimum=0.0, maximum=1.4)
    points = board.object_points
    centre = points.mean(axis=0)
    pinhole = camera.pinhole()
    cell = np.array([camera.width / 8.0, camera.height / 6.0])
    candidates, cells = [], []
    for _ in range(200_000):
        if len(candidates) == 400:
            break
        z = rng.uniform(near, far)
        m = np.asarray(
            pinhole.normalize([rng.uniform(0.1, 0.9, 2) * [camera.width, camera.height]])
        )
        R = _core.rotation(
            [
                rng.uniform(-max_tilt, max_tilt),
                rng.uniform(-max_tilt, max_tilt),
                rng.uniform(-0.5, 0.5),
            ]
        )
        t = np.array([m[0, 0] * z, m[0, 1] * z, z]) - R @ centre
        points_c = points @ R.T + t
        if np.any(points_c[:, 2] <= 0.05 * near):
            continue
        pixels = np.asarray(camera.project(points_c))
        if not camera.all_in_view(pixels, margin):
            continue
        T = np.eye(4)
        T[:3, :3], T[:3, 3] = R, t
        candidates.append(T)
        cells.append(set(map(tuple, np.floor(pixels / cell).astype(int))))
    if len(candidates) < n:
        raise ValueError(
            f"distance: only {len(candidates)} poses see the whole board; bring it nearer or "
            "farther, or lower the margin"
        )
    chosen, covered = [], set()
    for _ in range(n):
        best = max(
            (i for i in range(len(candidates)) if i not in chosen),
            key=lambda i: len(cells[i] - covered) + 0.01 * len(cells[i]),
        )
        chosen.append(best)
        covered |= cells[best]
        if len(covered) >= 48:
            covered = set()
    return np.array([candidates[i] for i in chosen])
