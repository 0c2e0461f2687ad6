"""The robust law v = -lambda (W L)^+ W e (M-estimator weights, scale by the median absolute
deviation) against an independent numpy IRLS step, in a closed loop with 20 % gross outliers,
and a Servo measuring a varying subset of matched points (ids)."""

import numpy as np
import pytest
import visualservo as vs

CAMERA = vs.Camera(500.0, 500.0, 320.0, 240.0, width=640, height=480)
CTO = vs.pose([0.02, -0.01, 0.55], [0.1, -0.15, 0.3])
CDTO = vs.pose([-0.03, 0.02, 0.45], [-0.05, 0.1, -0.1])


def grid_target(n=10, seed=3):
    rng = np.random.default_rng(seed)
    return np.column_stack(
        [rng.uniform(-0.1, 0.1, n), rng.uniform(-0.08, 0.08, n), rng.uniform(-0.02, 0.02, n)]
    )


def numpy_weights(r, kind, c=None):
    """IRLS weights written from the M-estimators' definitions (not from the library)."""
    med = np.median(r)
    sigma = max(1.4826 * np.median(np.abs(r - med)), 1e-6)
    u = np.abs(r - med) / sigma
    if kind == "huber":
        c = 1.345 if c is None else c
        return np.where(u <= c, 1.0, c / np.maximum(u, 1e-300))
    c = 4.6851 if c is None else c
    return np.where(u < c, (1 - (u / c) ** 2) ** 2, 0.0)


def project(cTo, target):
    points = vs.transform_points(cTo, target)
    return CAMERA.project(points), points[:, 2]


@pytest.mark.parametrize("kind", ["huber", "tukey"])
def test_weights_and_one_update_agree_with_a_numpy_irls_step(kind):
    rng = np.random.default_rng(11)
    r = np.concatenate([rng.normal(0, 2.0, 38), [40.0, -55.0]])
    np.testing.assert_allclose(
        vs.RobustWeights(kind).compute(r), numpy_weights(r, kind), rtol=0, atol=1e-15
    )
    np.testing.assert_allclose(
        vs.RobustWeights(kind, 2.0).compute(r), numpy_weights(r, kind, 2.0), atol=1e-15
    )
    target = grid_target(20)
    servo = vs.Servo("ibvs", camera=CAMERA, target=target, robust=kind)
    servo.set_desired_pose(CDTO)
    pixels, depths = project(CTO, target)
    pixels[3] += [60.0, -40.0]  # a gross outlier
    out = servo.update((pixels, depths))
    L, e = out.interaction_matrix, out.error
    # IRLS from the plain fit: five times x = (W L)^+ W e, w = weights(e - L x).
    w = np.ones_like(e)
    for _ in range(5):
        x = np.linalg.pinv(w[:, None] * L) @ (w * e)
        w = numpy_weights(e - L @ x, kind)
    np.testing.assert_allclose(out.weights, w, atol=1e-9)
    v = -0.5 * np.linalg.pinv(w[:, None] * L) @ (w * e)
    np.testing.assert_allclose(out.twist, v, rtol=1e-9, atol=1e-12)
    assert out.error_norm == pytest.approx(np.linalg.norm(w * e), rel=1e-12)
    # At the goal only the outlier has an error: its rows get (almost) no weight.
    pixels, depths = project(CDTO, target)
    pixels[3] += [60.0, -40.0]
    w = servo.update((pixels, depths)).weights
    assert w[6] < 1e-3 and w[7] < 1e-3
    np.testing.assert_array_equal(np.delete(w, [6, 7]), 1.0)


def run_loop(servo, target, outliers, offsets, steps=600, dt=0.04):
    cTo = CTO.copy()
    for _ in range(steps):
        pixels, depths = project(cTo, target)
        pixels[outliers] += offsets  # wrong matches, moving with the scene
        out = servo.update((pixels, depths))
        if out.status != "ok":  # the run has failed: report where it stopped
            break
        cTo = vs.inverse(vs.exp_twist(out.twist, dt)) @ cTo
    delta = vs.inverse(CDTO) @ cTo
    angle = np.arccos(np.clip((np.trace(delta[:3, :3]) - 1) / 2, -1, 1))
    return np.linalg.norm(delta[:3, 3]), angle


def test_with_twenty_percent_gross_outliers_the_robust_law_converges_where_the_plain_does_not():
    target = grid_target(30)
    rng = np.random.default_rng(2)
    outliers = rng.choice(30, 6, replace=False)  # 20 %
    offsets = rng.uniform(60, 120, (6, 2)) * rng.choice([-1, 1], (6, 2))  # pixels
    results = {}
    for kind in ("none", "huber", "tukey"):
        servo = vs.Servo("ibvs", camera=CAMERA, target=target, robust=kind)
        servo.set_desired_pose(CDTO)
        results[kind] = run_loop(servo, target, outliers, offsets)
    translation, angle = results["none"]
    assert translation > 0.05 or angle > np.radians(5.0)  # the plain law is led astray
    for kind in ("huber", "tukey"):
        translation, angle = results[kind]
        assert translation < 1e-4 and angle < 1e-3, kind  # the true goal


def test_matched_points_give_the_servo_of_those_points():
    target = grid_target(12)
    ids = np.array([9, 0, 4, 7, 2])
    reference = vs.Servo("ibvs", camera=CAMERA, target=target[ids])
    reference.set_desired_pose(CDTO)
    servo = vs.Servo("ibvs", camera=CAMERA, target=target)
    servo.set_desired_pose(CDTO)
    pixels, depths = project(CTO, target[ids])
    expected = reference.update((pixels, depths)).twist
    out = servo.update(pixels=pixels, depths=depths, ids=ids)
    assert out.status == "ok" and out.matched_points == 5
    np.testing.assert_allclose(out.twist, expected, rtol=1e-10, atol=1e-14)
    assert out.weights.shape == (24,) and out.weights.sum() == 10
    # The desired depths when none are given (kDesired interaction needs none either).
    assert servo.update(pixels=pixels, ids=ids).status == "ok"
    # Too few points: a status with a zero twist; bad ids: ValueError naming them.
    out = servo.update(pixels=pixels[:2], ids=ids[:2])
    assert out.status == "too_few_points" and not out.twist.any()
    for bad in ([9, 9, 1], [0, 1, 12], [-1, 0, 1]):
        with pytest.raises(ValueError, match="ids"):
            servo.update(pixels=pixels[:3], ids=np.array(bad))
    with pytest.raises(TypeError, match="ids"):
        servo.update(pixels=pixels[:3], ids=np.array([0.0, 1.0, 2.0]))
    with pytest.raises(ValueError, match="pixels"):
        servo.update(pixels=pixels[:2], ids=ids[:3])


def test_a_varying_matched_subset_converges():
    # Each update matches a different 80 % of 30 points (the robust law on, no outliers).
    target = grid_target(30)
    rng = np.random.default_rng(2)
    servo = vs.Servo("ibvs", camera=CAMERA, target=target, robust="tukey")
    servo.set_desired_pose(CDTO)
    cTo = CTO.copy()
    for _ in range(600):
        ids = np.sort(rng.choice(30, 24, replace=False))
        pixels, depths = project(cTo, target[ids])
        out = servo.update(pixels=pixels, depths=depths, ids=ids)
        assert out.status == "ok" and out.matched_points == 24
        cTo = vs.inverse(vs.exp_twist(out.twist, 0.04)) @ cTo
    delta = vs.inverse(CDTO) @ cTo
    assert np.linalg.norm(delta[:3, 3]) < 1e-5
