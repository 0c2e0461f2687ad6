"""Camera calibration from boards rendered through a known camera with distortion
(visualservo.perception.calibrate_camera and ``visualservo calibrate``)."""

import json

import cv2
import numpy as np
import pytest
import visualservo as vs
from visualservo import perception as P
from visualservo.cli import main

TRUE = vs.Camera(
    600.0, 605.0, 318.0, 243.0, width=640, height=480, distortion=[-0.25, 0.08, 0.001, -5e-4, 0.0]
)


def _views(spec, n=15, seed=0):
    board = P.parse_board(spec)
    poses = P.board_poses(board, TRUE, n, seed=seed)
    images = [P.render_board(board, TRUE, T, seed=k) for k, T in enumerate(poses)]
    return board, poses, images


@pytest.fixture(scope="module")
def chessboard():
    return _views("chessboard:9x6:0.025")


@pytest.fixture(scope="module")
def charuco():
    return _views("charuco:9x7:0.03:0.022:DICT_5X5_100")


def _grid(step=10.0):
    u, v = np.meshgrid(np.arange(0, 640 + 1e-9, step), np.arange(0, 480 + 1e-9, step))
    return np.column_stack([u.ravel(), v.ravel()])


def _distortion_effect(camera, m):
    """Pixel displacement the distortion gives the undistorted normalized points m (k, 2)."""
    ideal = np.column_stack([m, np.ones(len(m))]) @ np.asarray(camera.K).T
    return np.asarray(camera.denormalize(m)) - ideal[:, :2]


def _effect_error(result, only_covered):
    grid = _grid()
    if only_covered:
        hull = cv2.convexHull(np.vstack(list(result.pixels.values())).astype(np.float32))
        inside = [cv2.pointPolygonTest(hull, (float(u), float(v)), False) >= 0 for u, v in grid]
        grid = grid[np.array(inside)]
    m = np.asarray(TRUE.normalize(grid))
    d = _distortion_effect(TRUE, m) - _distortion_effect(result.camera, m)
    return float(np.max(np.linalg.norm(d, axis=1))), len(grid)


def _relative_intrinsics_error(camera):
    return max(abs(getattr(camera, a) / getattr(TRUE, a) - 1.0) for a in ("fx", "fy", "cx", "cy"))


@pytest.mark.parametrize("board_fixture", ["chessboard", "charuco"])
def test_detected_corners_are_the_true_projections(board_fixture, request):
    board, poses, images = request.getfixturevalue(board_fixture)
    for T, image in list(zip(poses, images))[:4]:
        ids, pixels = board.detect(image)
        truth = np.asarray(TRUE.project(board.object_points[ids] @ T[:3, :3].T + T[:3, 3]))
        d = np.linalg.norm(pixels - truth, axis=1)
        assert len(ids) >= 0.8 * len(board.object_points)
        assert np.mean(d) < 0.1 and np.max(d) < 0.4


def test_chessboard_calibration_recovers_the_camera(chessboard):
    board, poses, images = chessboard
    blank = np.full((480, 640), 128, np.uint8)
    result = P.calibrate_camera([*images[:7], blank, *images[7:]], board)
    assert result.not_found == ["image 7"]  # reported, the others used
    assert len(result.per_image_rms_px) == 15 and "image 7" not in result.per_image_rms_px
    assert _relative_intrinsics_error(result.camera) < 0.005
    error, points = _effect_error(result, only_covered=True)
    assert points > 0.7 * len(_grid())  # the boards covered most of the image
    assert error < 0.2
    assert result.rms_px < 0.2 and max(result.per_image_rms_px.values()) < 0.3
    # The board poses of the calibration are the rendered ones.
    for k, T in enumerate(poses[:7]):
        dT = result.cTo[f"image {k}"] @ vs.inverse(T)
        assert np.linalg.norm(dT[:3, 3]) < 2e-3
        assert np.linalg.norm(vs.thetau(dT[:3, :3])) < np.radians(0.2)
    # With the true model's family (k3 = 0), the distortion holds over the whole image.
    radial = P.calibrate_camera(images, board, model="radial2")
    assert _relative_intrinsics_error(radial.camera) < 0.005
    assert _effect_error(radial, only_covered=False)[0] < 0.2


def test_charuco_calibration_recovers_the_camera(charuco):
    board, _, images = charuco
    result = P.calibrate_camera(images, board)
    assert result.not_found == []
    assert _relative_intrinsics_error(result.camera) < 0.005
    assert _effect_error(result, only_covered=True)[0] < 0.2


def test_the_command_writes_what_read_camera_reads(chessboard, tmp_path, capsys):
    board, _, images = chessboard
    files = []
    for k, image in enumerate([*images[:8], np.zeros((480, 640), np.uint8)]):
        files.append(tmp_path / f"view{k:02d}.png")
        cv2.imwrite(str(files[-1]), image)
    out = tmp_path / "out"
    assert (
        main(["calibrate", *map(str, files), "--board", "chessboard:9x6:0.025", "--out", str(out)])
        == 0
    )
    camera = vs.read_camera(out / "camera.yaml")
    direct = P.calibrate_camera(files, board).camera
    np.testing.assert_allclose(camera.K, direct.K, rtol=1e-12)
    np.testing.assert_allclose(camera.distortion, direct.distortion, rtol=1e-9, atol=1e-15)
    assert _relative_intrinsics_error(camera) < 0.01
    summary = json.loads((out / "calibration.json").read_text())
    assert summary["not_found"] == [str(files[-1])]
    assert len(summary["per_image_rms_px"]) == 8
    assert (out / "coverage.png").stat().st_size > 1000 and (out / "coverage.svg").is_file()
    text = capsys.readouterr().out
    assert "board not found" in text and "view08.png" in text


def test_refusals_name_their_argument(chessboard, tmp_path, capsys):
    board, _, images = chessboard
    blank = np.full((480, 640), 128, np.uint8)
    with pytest.raises(ValueError, match="images: the board was found in 2"):
        P.calibrate_camera([images[0], blank, images[1]], board)
    with pytest.raises(ValueError, match="images"):
        P.calibrate_camera([images[0], images[1][:200]], board)
    with pytest.raises(ValueError, match="images"):
        P.calibrate_camera([tmp_path / "missing.png"], board)
    with pytest.raises(ValueError, match="images"):
        P.calibrate_camera([], board)
    for spec in ("chessboard:9:0.025", "square:9x6:0.025", "charuco:5x5:0.03", "chessboard:9x6:-1"):
        with pytest.raises(ValueError, match="board|square"):
            P.parse_board(spec)
    with pytest.raises(ValueError, match="marker"):
        P.Board("charuco", 5, 5, 0.03, 0.04)
    with pytest.raises(ValueError, match="model"):
        P.calibrate_camera(images, board, model="fisheye9")
    path = tmp_path / "one.png"
    cv2.imwrite(str(path), images[0])
    assert (
        main(["calibrate", str(path), "--board", "chessboard:9x6:0.025", "--out", str(tmp_path)])
        == 2
    )
    assert "at least 3" in capsys.readouterr().err
    assert "Board(kind='chessboard'" in repr(board)


def test_a_charuco_board_partly_out_of_view_gives_its_visible_corners(charuco):
    board = charuco[0]
    # The board's centre near the left border: part of it falls outside the image.
    cTo = vs.pose([-0.2, 0.0, 0.45], [0.0, 0.2, 0.05])
    cTo[:3, 3] -= cTo[:3, :3] @ board.object_points.mean(axis=0)
    points_c = board.object_points @ cTo[:3, :3].T + cTo[:3, 3]
    truth = np.asarray(TRUE.project(points_c))
    visible = np.asarray(TRUE.in_view(truth, 0.0)).ravel()
    assert 0.2 < visible.mean() < 0.9
    ids, pixels = board.detect(P.render_board(board, TRUE, cTo))
    assert set(ids) <= set(np.flatnonzero(visible))
    assert len(ids) >= 0.6 * visible.sum()
    assert np.max(np.linalg.norm(pixels - truth[ids], axis=1)) < 0.4
