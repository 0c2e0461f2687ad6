"""Hand-eye calibration (visualservo.perception.calibrate_hand_eye) on synthetic views with
pixel noise, against the ground truth eTc / bTc."""

import math
import warnings

import cv2
import numpy as np
import pytest
import visualservo as vs
from visualservo import perception as P

CAMERA = vs.Camera(
    600.0, 600.0, 320.0, 240.0, width=640, height=480, distortion=[-0.1, 0.02, 0.0, 0.0, 0.0]
)
POINTS = P.Board("chessboard", 9, 6, 0.025).object_points
POINTS = POINTS - POINTS.mean(axis=0)
TRUE_ETC = vs.pose([0.03, -0.05, 0.08], [0.1, -0.2, 1.5])
TRUE_BTC = vs.pose([1.0, 0.2, 0.6], [2.0, 0.3, 0.2])
BTO = vs.pose([0.6, 0.1, 0.0], [0.0, 0.0, 0.4])
ETO = vs.pose([0.0, 0.02, 0.1], [0.2, 0.1, -0.5])


def _views(setup, n=15, seed=0, noise=0.2):
    """Robot poses, target poses from solvePnP on noisy pixels, and the pixels."""
    rng = np.random.default_rng(seed)
    bTe, cTo, pixels = [], [], []
    while len(bTe) < n:
        c = vs.pose(
            [rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05), rng.uniform(0.35, 0.55)],
            rng.uniform(-0.5, 0.5, 3),
        )
        p = np.asarray(CAMERA.project(POINTS @ c[:3, :3].T + c[:3, 3]))
        if not CAMERA.all_in_view(p, 5.0):
            continue
        if setup == "eye_in_hand":
            bTe.append(BTO @ vs.inverse(c) @ vs.inverse(TRUE_ETC))
        else:
            bTe.append(TRUE_BTC @ c @ vs.inverse(ETO))
        p = p + rng.normal(0.0, noise, p.shape)
        _, rvec, tvec = cv2.solvePnP(POINTS, p, CAMERA.K, CAMERA.distortion)
        cTo.append(vs.pose_from_rvec_tvec(rvec.ravel(), tvec.ravel()))
        pixels.append(p)
    return bTe, cTo, pixels


def _error(A, B):
    D = A @ vs.inverse(B)
    return float(np.linalg.norm(D[:3, 3])), float(np.linalg.norm(vs.thetau(D[:3, :3])))


@pytest.fixture(scope="module", params=["eye_in_hand", "eye_to_hand"])
def data(request):
    return request.param, _views(request.param)


@pytest.mark.parametrize("method", P.HAND_EYE_METHODS)
def test_every_method_refines_to_a_millimetre_and_a_tenth_of_a_degree(data, method):
    setup, (bTe, cTo, pixels) = data
    truth = TRUE_ETC if setup == "eye_in_hand" else TRUE_BTC
    with warnings.catch_warnings():
        warnings.simplefilter("error", P.DegenerateMotionWarning)  # good motions: no warning
        r = P.calibrate_hand_eye(
            bTe, cTo, setup=setup, method=method, object_points=POINTS, pixels=pixels, camera=CAMERA
        )
    t_lin, r_lin = _error(r.X_linear, truth)
    assert t_lin < 5e-3 and r_lin < math.radians(0.5)
    t, rot = _error(r.X, truth)
    assert r.refined and t < 1e-3 and rot < math.radians(0.1)
    assert t <= t_lin  # the refinement improves on the linear estimate
    target = BTO if setup == "eye_in_hand" else ETO
    assert _error(r.Y, target)[0] < 2e-3
    # Per-view residuals: the pixel noise (0.2 px per coordinate gives 0.28 px RMS).
    assert r.per_view_rms_px.shape == (15,)
    assert 0.15 < float(np.sqrt(np.mean(r.per_view_rms_px**2))) < 0.4
    assert np.all(r.per_view_translation_m < 5e-3)
    assert (r.eTc if setup == "eye_in_hand" else r.bTc) is r.X
    assert setup in repr(r)


def test_without_pixels_the_linear_estimate_is_returned():
    bTe, cTo, _ = _views("eye_in_hand", n=8, seed=2)
    r = P.calibrate_hand_eye(bTe, cTo, method="park")
    assert not r.refined and r.per_view_rms_px is None
    assert np.array_equal(r.X, r.X_linear)
    assert _error(r.eTc, TRUE_ETC)[0] < 5e-3
    with pytest.raises(ValueError, match="setup"):
        _ = r.bTc


def test_parallel_rotation_axes_are_warned():
    bTe, cTo = [], []
    for k in range(6):  # every motion rotates the hand about its own z axis
        B = vs.pose([0.5 + 0.02 * k, 0.01 * k, 0.3], [0.0, 0.0, 0.3 * k])
        bTe.append(B)
        cTo.append(vs.inverse(TRUE_ETC) @ vs.inverse(B) @ BTO)
    with pytest.warns(P.DegenerateMotionWarning, match="parallel"):
        r = P.calibrate_hand_eye(bTe, cTo)
    assert r.degenerate


def test_bad_inputs_are_refused_by_name():
    bTe, cTo, pixels = _views("eye_in_hand", n=4, seed=3)
    with pytest.raises(ValueError, match="bTe: 2 poses, at least 3"):
        P.calibrate_hand_eye(bTe[:2], cTo[:2])
    with pytest.raises(ValueError, match="cTo"):
        P.calibrate_hand_eye(bTe, cTo[:3])
    bad = [T.copy() for T in bTe]
    bad[1][0, 0] = np.nan
    with pytest.raises(ValueError, match=r"bTe\[1\]"):
        P.calibrate_hand_eye(bad, cTo)
    with pytest.raises(ValueError, match="method"):
        P.calibrate_hand_eye(bTe, cTo, method="magic")
    with pytest.raises(ValueError, match="setup"):
        P.calibrate_hand_eye(bTe, cTo, setup="eye_on_hand")
    with pytest.raises(ValueError, match="pixels"):
        P.calibrate_hand_eye(bTe, cTo, pixels=pixels)
    with pytest.raises(ValueError, match=r"pixels\[0\]"):
        P.calibrate_hand_eye(
            bTe, cTo, object_points=POINTS, pixels=[p[:5] for p in pixels], camera=CAMERA
        )
    with pytest.raises(TypeError, match="bTe"):
        P.calibrate_hand_eye(3, cTo)


def test_calibrate_camera_then_hand_eye_from_rendered_images():
    """The whole chain on images: intrinsics from 12 rendered chessboards, then eTc from 15
    arm poses whose corners are detected in rendered images and located by solvePnP through
    the calibrated camera."""
    lens = vs.Camera(
        600.0, 605.0, 318.0, 243.0, width=640, height=480, distortion=[-0.25, 0.08, 1e-3, -5e-4, 0]
    )
    board = P.parse_board("chessboard:9x6:0.025")
    shots = [
        P.render_board(board, lens, T, seed=k)
        for k, T in enumerate(P.board_poses(board, lens, 12, seed=1))
    ]
    camera = P.calibrate_camera(shots, board).camera
    bTe, cTo, pixels, points = [], [], [], []
    for k, c in enumerate(P.board_poses(board, lens, 15, seed=5)):
        ids, p = board.detect(P.render_board(board, lens, c, seed=100 + k))
        _, rvec, tvec = cv2.solvePnP(board.object_points[ids], p, camera.K, camera.distortion)
        bTe.append(BTO @ vs.inverse(c) @ vs.inverse(TRUE_ETC))
        cTo.append(vs.pose_from_rvec_tvec(rvec.ravel(), tvec.ravel()))
        pixels.append(p)
        points.append(board.object_points[ids])
    r = P.calibrate_hand_eye(
        bTe, cTo, method="park", object_points=points, pixels=pixels, camera=camera
    )
    t, rot = _error(r.eTc, TRUE_ETC)
    assert t < 1e-3 and rot < math.radians(0.1)
    assert np.all(r.per_view_rms_px < 0.3)
