"""The robust law's iteratively reweighted least squares (ControlLaw.compute_weighted and a
Servo of matched points with an M-estimator) against an IRLS written here in numpy from its
definition: weights from the residuals of the weighted fit, median and MAD scale, five
reweightings from the plain fit, a truncated-SVD pseudo-inverse for every fit. Well-conditioned
matrices (the normal equations' path), rank-deficient and ill-conditioned ones (the
pseudo-inverse's), fewer than 6 active rows, entries beyond 2^400 and no active row at all."""

import numpy as np
import pytest
import visualservo as vs

THRESHOLD = 1e-6  # the law's relative singular-value threshold (its default)


def numpy_weights(r, kind):
    """M-estimator weights of residuals r, written from the estimators' definitions."""
    med = np.median(r)
    sigma = max(1.4826 * np.median(np.abs(r - med)), 1e-6)
    u = np.abs(r - med) / sigma
    if kind == "huber":
        return np.where(u <= 1.345, 1.0, 1.345 / np.maximum(u, 1e-300))
    return np.where(u < 4.6851, (1 - (u / 4.6851) ** 2) ** 2, 0.0)


def pinv(M):
    """Pseudo-inverse by the SVD, singular values <= THRESHOLD * largest dropped."""
    U, s, Vt = np.linalg.svd(M, full_matrices=False)
    keep = s > THRESHOLD * s[0] if s.size and s[0] > 0 else np.zeros_like(s, dtype=bool)
    inverse = np.zeros_like(s)
    inverse[keep] = 1.0 / s[keep]
    return (Vt.T * inverse) @ U.T


def numpy_irls(L, e, active, kind, gain=0.5):
    """Twist, weights (m,), ||W e|| and rank of v = -gain (W L)^+ W e after 5 reweightings."""
    rows = active != 0
    La, ea = L[rows], e[rows]
    w = np.ones(rows.sum())
    for _ in range(5):
        x = pinv(w[:, None] * La) @ (w * ea)
        w = numpy_weights(ea - La @ x, kind)
    weights = np.zeros(len(e))
    weights[rows] = w
    WL = w[:, None] * La
    twist = -gain * pinv(WL) @ (w * ea)
    s = np.linalg.svd(WL, compute_uv=False)
    rank = int(np.sum(s > THRESHOLD * s[0]))
    return twist, weights, np.linalg.norm(w * ea), rank, s


def problem(m=500, active_fraction=0.8, outliers=0.2, seed=5):
    """L (m, 6), e = L x + noise with gross outliers, and an active mask (pairs of rows)."""
    rng = np.random.default_rng(seed)
    L = rng.normal(size=(m, 6))
    x = rng.normal(size=6)
    e = L @ x + rng.normal(0.0, 0.01, m)
    bad = rng.choice(m, int(outliers * m), replace=False)
    e[bad] += rng.uniform(-20.0, 20.0, bad.size)
    points = rng.random(m // 2) < active_fraction
    active = np.repeat(points, 2).astype(float)
    return L, e, active


@pytest.mark.parametrize("kind", ["huber", "tukey"])
def test_well_conditioned_irls_equals_numpy(kind):
    L, e, active = problem()
    law = vs.ControlLaw()
    law.robust = vs.RobustWeights(kind)
    out = law.compute_weighted(L, e, active)
    twist, weights, norm, rank, s = numpy_irls(L, e, active, kind)
    assert out.status == "ok" and out.rank == 6 and not out.used_svd
    np.testing.assert_allclose(out.twist, twist, rtol=0, atol=1e-10 * np.linalg.norm(twist))
    np.testing.assert_allclose(law.weights, weights, rtol=0, atol=1e-10)
    assert out.error_norm == pytest.approx(norm, rel=1e-12)
    # kappa_F of the fast path: between the 2-norm condition number and 6 times it.
    kappa = s[0] / s[-1]
    assert kappa * (1 - 1e-12) <= out.condition_number <= 6 * kappa
    # The gross outliers lose their weight (Tukey: all of it).
    if kind == "tukey":
        assert np.count_nonzero(law.weights[active != 0] == 0.0) > 0.1 * active.sum()


@pytest.mark.parametrize("kind", ["huber", "tukey"])
def test_rank_deficient_irls_takes_the_truncated_pseudo_inverse(kind):
    L, e, active = problem(m=120, seed=7)
    L[:, 4] = 2.0 * L[:, 1]  # rank 5: every fit goes to the SVD
    law = vs.ControlLaw()
    law.robust = vs.RobustWeights(kind)
    out = law.compute_weighted(L, e, active)
    twist, weights, norm, rank, _ = numpy_irls(L, e, active, kind)
    assert rank == 5 and out.rank == 5 and out.status == "singular" and out.used_svd
    np.testing.assert_allclose(out.twist, twist, rtol=0, atol=1e-10 * np.linalg.norm(twist))
    np.testing.assert_allclose(law.weights, weights, rtol=0, atol=1e-10)
    assert out.error_norm == pytest.approx(norm, rel=1e-12)


def test_ill_conditioned_irls_takes_the_exact_svd():
    L, e, active = problem(m=200, seed=9)
    L[:, 5] = L[:, 2] + 2e-4 * L[:, 5]  # kappa_2 ~ 1e4: beyond the fast path's limit
    law = vs.ControlLaw(0.5, THRESHOLD, 1e8)
    law.robust = vs.RobustWeights("huber")
    out = law.compute_weighted(L, e, active)
    twist, weights, norm, rank, s = numpy_irls(L, e, active, "huber")
    assert rank == 6 and out.rank == 6 and out.used_svd
    assert out.condition_number == pytest.approx(s[0] / s[-1], rel=1e-8)
    # The solution's sensitivity is kappa^2 eps ~ 1e-8 here, in both computations.
    np.testing.assert_allclose(out.twist, twist, rtol=0, atol=1e-7 * np.linalg.norm(twist))
    np.testing.assert_allclose(law.weights, weights, rtol=0, atol=1e-7)


def test_fewer_than_six_active_rows_and_none():
    L, e, active = problem(m=40, seed=3)
    active[:] = 0.0
    active[[3, 8, 11, 20, 31]] = 1.0
    law = vs.ControlLaw()
    law.robust = vs.RobustWeights("tukey")
    out = law.compute_weighted(L, e, active)
    twist, weights, _, rank, _ = numpy_irls(L, e, active, "tukey")
    assert out.status == "singular" and out.rank == rank == 5
    np.testing.assert_allclose(out.twist, twist, rtol=0, atol=1e-10 * np.linalg.norm(twist))
    np.testing.assert_allclose(law.weights, weights, rtol=0, atol=1e-10)
    out = law.compute_weighted(L, e, np.zeros(40))
    assert out.status == "singular" and not out.twist.any() and not law.weights.any()


def test_entries_beyond_two_to_the_400_are_scaled_exactly():
    L, e, active = problem(m=60, seed=4)
    scale = 2.0**450
    law = vs.ControlLaw()
    law.robust = vs.RobustWeights("huber")
    big = law.compute_weighted(L * scale, e, active)
    twist, weights, _, _, _ = numpy_irls(L, e, active, "huber")
    assert big.status == "ok"
    np.testing.assert_allclose(big.twist * scale, twist, rtol=0, atol=1e-10 * np.linalg.norm(twist))
    np.testing.assert_allclose(law.weights, weights, rtol=0, atol=1e-10)


@pytest.mark.parametrize("kind", ["huber", "tukey"])
def test_a_servo_of_200_matched_points_with_outliers_equals_numpy(kind):
    # The benchmark's case: 200 of 250 desired points matched, 20 % of them gross mismatches.
    rng = np.random.default_rng(1)
    camera = vs.Camera(500.0, 500.0, 320.0, 240.0, width=640, height=480)
    target = np.column_stack(
        [rng.uniform(-0.2, 0.2, 250), rng.uniform(-0.15, 0.15, 250), rng.uniform(-0.02, 0.02, 250)]
    )
    points = vs.transform_points(vs.pose([0.02, -0.01, 0.55], [0.1, -0.15, 0.3]), target)
    pixels, depths = camera.project(points), points[:, 2]
    servo = vs.Servo("ibvs", camera=camera, target=target, robust=kind)
    servo.set_desired_pose(vs.pose([-0.03, 0.02, 0.45], [-0.05, 0.1, -0.1]))
    ids = np.sort(rng.choice(250, 200, replace=False))
    p = pixels[ids].copy()
    bad = rng.choice(200, 40, replace=False)
    p[bad] += rng.uniform(-80, 80, (40, 2))
    out = servo.update(pixels=p, depths=depths[ids], ids=ids)
    active = np.zeros(500)
    active[2 * ids] = active[2 * ids + 1] = 1.0
    twist, weights, norm, _, _ = numpy_irls(out.interaction_matrix, out.error, active, kind)
    assert out.status == "ok" and out.matched_points == 200
    np.testing.assert_allclose(out.twist, twist, rtol=0, atol=1e-10 * np.linalg.norm(twist))
    np.testing.assert_allclose(out.weights, weights, rtol=0, atol=1e-10)
    assert out.error_norm == pytest.approx(norm, rel=1e-12)
