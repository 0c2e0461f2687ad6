"""POSIT, coplanar POSIT and refinement through the Python API: exact recovery, statuses,
bad input, OpenCV conventions."""

import numpy as np
import pytest
import visualservo as vs

CAMERA = vs.Camera(800.0, 790.0, 320.0, 240.0, width=640, height=480)


def image(P, cTo, camera=CAMERA):
    return camera.project(P @ cTo[:3, :3].T + cTo[:3, 3])


def test_exact_recovery_random_non_coplanar_targets(random_pose, pose_errors):
    rng = np.random.default_rng(0)
    for _ in range(100):
        P = rng.uniform(-0.1, 0.1, size=(rng.integers(6, 20), 3))
        cTo = random_pose(rng)
        r = vs.posit(P, image(P, cTo), CAMERA, tolerance=1e-12, max_iterations=1000)
        assert r.status == "converged" and r.converged and not r.coplanar
        assert max(pose_errors(r.cTo, cTo)) < 1e-9
        assert r.cTo.shape == (4, 4) and r.cTo.dtype == np.float64
        assert r.reprojection_rms == pytest.approx(
            vs.reprojection_rms(P, image(P, cTo), CAMERA, r.cTo), abs=1e-12
        )


@pytest.mark.parametrize("P", [vs.targets.tetrahedron(0.15), vs.targets.cube(0.1)])
def test_exact_recovery_tetrahedron_and_cube(random_pose, pose_errors, P):
    rng = np.random.default_rng(1)
    solver = vs.Posit(P)
    assert solver.kind == "non_coplanar"
    for _ in range(30):
        cTo = random_pose(rng)
        r = solver.estimate(image(P, cTo), CAMERA, tolerance=1e-12, max_iterations=1000)
        assert r.status == "converged"
        assert max(pose_errors(r.cTo, cTo)) < 1e-9


def test_exact_recovery_coplanar_squares_and_random_planar_targets(random_pose, pose_errors):
    rng = np.random.default_rng(2)
    for trial in range(100):
        if trial % 2:
            P = vs.targets.square(0.2, center=bool(trial % 4 == 1))
        else:
            n = rng.integers(4, 20)
            P = np.c_[rng.uniform(-0.1, 0.1, size=(n, 2)), np.zeros(n)]
        cTo = random_pose(rng, min_tilt_deg=20.0)
        r = vs.posit(P, image(P, cTo), CAMERA, tolerance=1e-12, max_iterations=1000)
        assert r.coplanar and r.status == "converged"
        assert max(pose_errors(r.cTo, cTo)) < 1e-9
        rms = [c.reprojection_rms for c in r.candidates]
        assert 1 <= len(rms) <= 2 and rms == sorted(rms)
        np.testing.assert_array_equal(r.candidates[0].cTo, r.cTo)


def test_coplanar_with_refinement_is_exact_even_fronto_parallel(pose_errors):
    P = vs.targets.square(0.11, center=True)
    for angle in np.linspace(0.0, 3.0, 7):
        cTo = vs.pose_from_rvec_tvec([0.0, 0.0, angle], [0.02, -0.01, 0.8])
        r = vs.posit(P, image(P, cTo), CAMERA, refine=True)
        assert r.status == "converged"
        assert max(pose_errors(r.cTo, cTo)) < 1e-9


def test_coplanar_second_candidate_is_the_mirrored_pose(pose_errors):
    P = vs.targets.square(0.2)
    cTo = vs.pose_from_rvec_tvec([0.5, 0.2, 0.3], [0.02, -0.01, 2.0])
    m = image(P, cTo)
    r = vs.posit(P, m, CAMERA, tolerance=1e-12)
    assert len(r.candidates) == 2
    other = r.candidates[1]
    assert pose_errors(other.cTo, cTo)[0] > 0.1
    assert np.all(vs.point_depths(P, other.cTo) > 0)
    assert other.reprojection_rms == pytest.approx(vs.reprojection_rms(P, m, CAMERA, other.cTo))
    assert other.reprojection_rms > r.candidates[0].reprojection_rms
    assert "PoseCandidate" in repr(other)


def test_refine_pose_recovers_exact_pose_from_a_perturbed_start(pose_errors):
    P = vs.targets.cube(0.1)
    cTo = vs.pose_from_rvec_tvec([0.2, -0.4, 0.9], [0.03, 0.02, 0.7])
    start = vs.exp_twist(np.array([0.01, -0.02, 0.03, 0.05, 0.02, -0.04]), 1.0) @ cTo
    r = vs.refine_pose(P, image(P, cTo), CAMERA, start)
    assert r.status == "converged" and r.iterations >= 2
    assert max(pose_errors(r.cTo, cTo)) < 1e-10


def test_matches_opencv_rodrigues_and_solvepnp_conventions():
    cv2 = pytest.importorskip("cv2")
    rvec, tvec = np.array([0.3, -1.1, 0.7]), np.array([0.05, -0.02, 0.9])
    cTo = vs.pose_from_rvec_tvec(rvec.reshape(3, 1), tvec.reshape(3, 1))
    np.testing.assert_allclose(cTo[:3, :3], cv2.Rodrigues(rvec)[0], atol=1e-14)
    r2, t2 = vs.pose_to_rvec_tvec(cTo)
    np.testing.assert_allclose(r2, rvec, atol=1e-12)
    np.testing.assert_allclose(t2, tvec)
    # cv2.solvePnP on the same data gives the same pose as posit (noise-free).
    P = vs.targets.cube(0.1)
    m = image(P, cTo)
    ok, rv, tv = cv2.solvePnP(P, m, CAMERA.K, None, flags=cv2.SOLVEPNP_SQPNP)
    assert ok
    r = vs.posit(P, m, CAMERA, tolerance=1e-12)
    np.testing.assert_allclose(r.cTo, vs.pose_from_rvec_tvec(rv, tv), atol=1e-7)
    with pytest.raises(ValueError, match="rvec"):
        vs.pose_from_rvec_tvec([1.0, 2.0], tvec)


def test_point_depths_are_camera_z():
    P = vs.targets.cube(0.2)
    cTo = vs.pose_from_rvec_tvec([0.1, 0.5, -0.2], [0.0, 0.1, 1.0])
    np.testing.assert_allclose(
        vs.point_depths(P, cTo), (P @ cTo[:3, :3].T + cTo[:3, 3])[:, 2], atol=1e-15
    )


def test_bad_input_raises_value_error():
    P = vs.targets.cube(0.1)
    cTo = vs.pose_from_rvec_tvec([0.1, 0.2, 0.3], [0.0, 0.0, 1.0])
    m = image(P, cTo)
    with pytest.raises(ValueError, match="at least 4"):
        vs.posit(P[:3], m[:3], CAMERA)
    with pytest.raises(ValueError, match="image_points"):
        vs.posit(P, m[:6], CAMERA)
    bad = m.copy()
    bad[0, 1] = np.nan
    with pytest.raises(ValueError, match="image_points"):
        vs.posit(P, bad, CAMERA)
    with pytest.raises(ValueError, match="object_points"):
        vs.posit(P[:, :2], m, CAMERA)
    line = np.outer(np.arange(5.0), [0.1, 0.2, -0.05])
    with pytest.raises(ValueError, match="collinear"):
        vs.posit(line, m[:5], CAMERA)
    with pytest.raises(ValueError, match="coplanar"):
        vs.posit(vs.targets.square(0.1), m[:4], CAMERA, method="non_coplanar")
    with pytest.raises(ValueError, match="not coplanar"):
        vs.Posit(P, method="coplanar")
    with pytest.raises(ValueError, match="method"):
        vs.Posit(P, method="magic")
    with pytest.raises(ValueError, match="max_iterations"):
        vs.posit(P, m, CAMERA, max_iterations=0)
    with pytest.raises(TypeError, match="camera"):
        vs.posit(P, m, CAMERA.K)
    with pytest.raises(ValueError, match="cTo_initial"):
        vs.refine_pose(P, m, CAMERA, np.eye(3))


def test_failures_are_statuses_with_finite_poses():
    P = vs.targets.cube(0.2)
    # Too close for POSIT's scaled orthographic start: the iteration does not settle.
    cTo = vs.pose_from_rvec_tvec([0.3, 0.5, 0.1], [0.02, 0.01, 0.16])
    r = vs.posit(P, image(P, cTo), CAMERA)
    assert r.status != "converged" and np.all(np.isfinite(r.cTo))
    # All pixels at one point: degenerate.
    r = vs.posit(P, np.full((8, 2), 100.0), CAMERA)
    assert r.status == "degenerate" and np.all(np.isfinite(r.cTo))
    # Refinement from a pose with points behind the camera.
    r = vs.refine_pose(
        P, np.full((8, 2), 100.0), CAMERA, vs.pose_from_rvec_tvec([0, 0, 0], [0, 0, 0.05])
    )
    assert r.status == "behind_camera" and np.all(np.isfinite(r.cTo))


def test_posit_object_is_reusable_and_deterministic(random_pose):
    rng = np.random.default_rng(5)
    P = rng.uniform(-0.1, 0.1, size=(10, 3))
    solver = vs.Posit(P)
    assert solver.size == 10 and "Posit(points=10" in repr(solver)
    m = image(P, random_pose(rng)) + rng.normal(scale=0.5, size=(10, 2))
    a = solver.estimate(m, CAMERA, refine=True)
    b = solver.estimate(m, CAMERA, refine=True)
    np.testing.assert_array_equal(a.cTo, b.cTo)
    assert a.refinement_iterations > 0 and "PoseEstimate(status='converged'" in repr(a)
    # Refinement lowers the reprojection error of POSIT's pose.
    assert a.reprojection_rms <= solver.estimate(m, CAMERA).reprojection_rms


def test_posit_binding_reports_spurious_fixed_point_and_nearly_coplanar_kind():
    # Exact data, coplanar POSIT stops 1.3 px off; the status says so.
    cam = vs.Camera(500.0, 500.0, 320.0, 240.0, width=640, height=480)
    obj = np.array([[-0.1, 0.072, 0], [0, -0.08, 0], [0.041, -0.035, 0], [0, 0, 0]])
    cTo = vs.pose([0.045, 0.004, 0.447], [-0.05, 0.053, 0.046])
    pixels = cam.project(vs.transform_points(cTo, obj))
    r = vs.posit(obj, pixels, cam)
    assert r.status == "spurious_fixed_point" and not r.converged
    refined = vs.posit(obj, pixels, cam, refine=True)
    assert refined.status == "converged"
    np.testing.assert_allclose(refined.cTo, cTo, atol=1e-9)
    lifted = vs.targets.square(0.1).copy()
    lifted[0, 2] += 0.002
    assert vs.Posit(lifted).kind == "nearly_coplanar"
