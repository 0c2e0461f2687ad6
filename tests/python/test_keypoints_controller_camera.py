"""The keypoint loop with the servo's own camera model: render through one, control with another."""

import numpy as np
import pytest

pytest.importorskip("cv2", reason="keypoints need OpenCV (pip install '.[perception]')")

import visualservo as vs
from visualservo import perception as P


def _start():
    cdTo = P.keypoint_desired_pose()
    cTo = vs.compose(vs.inverse(vs.pose([0.12, 0.0, 0.0], [0.0, 0.0, 0.05])), cdTo)
    return cTo, cdTo


def test_the_camera_itself_as_model_changes_nothing():
    lens = P.keypoint_camera()
    cTo, cdTo = _start()
    a = P.simulate_keypoints(cTo, cdTo, camera=lens, max_time=0.5)
    b = P.simulate_keypoints(cTo, cdTo, camera=lens, controller_camera=lens, max_time=0.5)
    np.testing.assert_array_equal(a.velocity, b.velocity)
    np.testing.assert_array_equal(a.cTo, b.cTo)


def test_a_wrong_model_is_the_one_the_law_uses():
    lens = P.keypoint_camera()
    K = np.asarray(lens.K)
    wrong = vs.Camera(1.1 * K[0, 0], 1.1 * K[1, 1], K[0, 2], K[1, 2], width=320, height=240)
    cTo, cdTo = _start()
    a = P.simulate_keypoints(cTo, cdTo, camera=lens, max_time=0.3)
    b = P.simulate_keypoints(cTo, cdTo, camera=lens, controller_camera=wrong, max_time=0.3)
    # The first step's twist: IBVS with a 10 % longer focal length sees the pixel errors as
    # smaller normalised errors, so the translation it commands differs.
    assert not np.allclose(a.velocity[0], b.velocity[0], rtol=1e-3, atol=0)
    # The matching (rendered with the true lens) is the same on the first frame.
    assert a.matches[0] == b.matches[0] and a.inliers[0] == b.inliers[0]


def test_calibrate_then_servo_on_texture():
    lens = P.keypoint_camera()
    board = P.parse_board("chessboard:9x6:0.025")
    shots = [P.render_board(board, lens, cTo) for cTo in P.board_poses(board, lens, 15)]
    calibrated = P.calibrate_camera(shots, board).camera
    K, Kc = np.asarray(lens.K), np.asarray(calibrated.K)
    assert abs(Kc[0, 0] / K[0, 0] - 1) < 5e-3 and abs(Kc[1, 1] / K[1, 1] - 1) < 5e-3
    cdTo = P.keypoint_desired_pose()
    cTo = vs.compose(vs.inverse(vs.pose([0.32, 0, 0], [0, 0, 0.05])), cdTo)  # half overlap
    run = vs.simulate(
        "ibvs",
        P.keypoint_plane(),
        cTo,
        cdTo,
        sensing="keypoints",
        camera=lens,
        controller_camera=calibrated,
    )
    assert run.status == "converged"
    assert run.final_translation_error < 3e-3 and run.final_rotation_error < np.radians(0.5)


def test_bad_controller_camera_is_named():
    lens = P.keypoint_camera()
    cTo, cdTo = _start()
    with pytest.raises(TypeError, match="controller_camera"):
        P.simulate_keypoints(cTo, cdTo, camera=lens, controller_camera="camera.yaml")
    small = vs.Camera(150.0, 150.0, 79.5, 59.5, width=160, height=120)
    with pytest.raises(ValueError, match="controller_camera.*160 x 120"):
        P.simulate_keypoints(cTo, cdTo, camera=lens, controller_camera=small)
