"""Matched points in the stereo schemes: ``Servo.update(pixels=left, right=right, ids=...)``
for 'stereo_ibvs' and 'stereo_disparity', ``update(points=..., ids=...)`` for 'points3d' on a
rig, with the 3D data given or triangulated: the law on k of n points equals that of a servo
built on those k points alone (Cartesian, joint space, robust), a closed loop on a varying
subset converges, too few points is a status and bad ids, pixels or points are refused by
name."""

import numpy as np
import pytest
import visualservo as vs

CAMERA = vs.Camera(500.0, 500.0, 320.0, 240.0, width=640, height=480)
RIG = vs.StereoRig(CAMERA, 0.12)
CTO = vs.pose([0.02, -0.01, 0.55], [0.1, -0.15, 0.3])
CDTO = vs.pose([-0.03, 0.02, 0.45], [-0.05, 0.1, -0.1])
ETC = vs.pose([0.0, 0.05, 0.1], [0.0, 0.0, 0.3])
CASES = [
    ("stereo_ibvs", "true"),
    ("stereo_ibvs", "estimated"),
    ("stereo_disparity", "true"),
    ("stereo_disparity", "estimated"),
    ("points3d", "true"),
    ("points3d", "estimated"),
]


def target(n=12, seed=3):
    rng = np.random.default_rng(seed)
    return np.column_stack(
        [rng.uniform(-0.1, 0.1, n), rng.uniform(-0.08, 0.08, n), rng.uniform(-0.02, 0.02, n)]
    )


def servo(scheme, three_d, points_o, **options):
    s = vs.Servo(scheme, rig=RIG, target=points_o, three_d=three_d, eTc=ETC, **options)
    s.set_desired_pose(CDTO)
    return s


def full(scheme, three_d, points_c):
    """The measurement of every point, as the scheme reads it positionally."""
    if scheme == "points3d" and three_d == "true":
        return points_c
    return RIG.project(points_c)


def matched(scheme, three_d, points_c, ids):
    """What a stereo matcher gives for the points ids: their left and right pixels (or, for
    points3d with true 3D data, their points), as keywords."""
    if scheme == "points3d" and three_d == "true":
        return {"points": points_c, "ids": ids}
    left, right = RIG.project(points_c)
    return {"pixels": left, "right": right, "ids": ids}


@pytest.mark.parametrize(("scheme", "three_d"), CASES)
def test_law_of_matched_points_is_that_of_those_points_alone(scheme, three_d):
    points_o = target()
    ids = np.array([9, 0, 4, 7, 2, 11])  # any order
    rows = np.sort(ids)  # the reference's points in the order the law sums them
    reference = servo(scheme, three_d, points_o[rows])
    s = servo(scheme, three_d, points_o)
    expected = reference.update(full(scheme, three_d, vs.transform_points(CTO, points_o[rows])))
    out = s.update(**matched(scheme, three_d, vs.transform_points(CTO, points_o[ids]), ids))
    assert expected.status == out.status == "ok" and out.matched_points == 6
    scale = np.abs(expected.twist).max()
    np.testing.assert_allclose(out.twist, expected.twist, rtol=0, atol=1e-12 * scale)
    # Each matched point's rows (stereo_ibvs: its left and its right ones) active.
    weights = out.weights.reshape(len(points_o), -1)
    assert np.all(weights[ids] == 1.0) and np.all(np.delete(weights, ids, axis=0) == 0.0)
    assert weights.shape[1] == {"stereo_ibvs": 4}.get(scheme, 3)


@pytest.mark.parametrize(("scheme", "three_d"), CASES)
def test_joint_space_law_of_matched_points_is_that_of_those_points_alone(scheme, three_d):
    points_o = target(10, seed=5)
    ids = np.array([8, 1, 5, 3, 6])
    rows = np.sort(ids)
    eJe = np.random.default_rng(7).uniform(-1, 1, (6, 7))
    q = np.zeros(7)
    reference = servo(scheme, three_d, points_o[rows])
    s = servo(scheme, three_d, points_o)
    measurement = full(scheme, three_d, vs.transform_points(CTO, points_o[rows]))
    expected = reference.update(measurement, eJe=eJe, q=q)
    points_c = vs.transform_points(CTO, points_o[ids])
    out = s.update(**matched(scheme, three_d, points_c, ids), eJe=eJe, q=q)
    assert expected.status == out.status == "ok" and out.rank == expected.rank
    # Two backward-stable SVDs of the same rows agree to about eps kappa(J).
    tolerance = max(1e-12, 1e-15 * out.condition_number)
    scale = np.abs(expected.qdot).max()
    np.testing.assert_allclose(out.qdot, expected.qdot, rtol=0, atol=tolerance * scale)
    np.testing.assert_allclose(out.twist_e, eJe @ out.qdot, rtol=0, atol=1e-12 * scale)


@pytest.mark.parametrize("scheme", ["stereo_ibvs", "stereo_disparity", "points3d"])
def test_robust_law_of_matched_points_is_that_of_those_points_alone(scheme):
    # Tukey weights by IRLS on the matched rows: one gross mismatch (its right pixel 40 px off
    # the epipolar partner) loses its weight in both servos alike.
    points_o = target(16, seed=11)
    ids = np.array([14, 2, 9, 5, 0, 11, 7, 3, 12])
    rows = np.sort(ids)
    reference = servo(scheme, "estimated", points_o[rows], robust="tukey")
    s = servo(scheme, "estimated", points_o, robust="tukey")
    left, right = RIG.project(vs.transform_points(CTO, points_o[ids]))
    right[3, 0] -= 40.0  # point 5
    order = np.argsort(ids)
    expected = reference.update((left[order], right[order]))
    out = s.update(pixels=left, right=right, ids=ids)
    assert expected.status == out.status == "ok"
    scale = np.abs(expected.twist).max()
    np.testing.assert_allclose(out.twist, expected.twist, rtol=0, atol=1e-12 * scale)
    weights = out.weights.reshape(16, -1)
    np.testing.assert_allclose(weights[rows].ravel(), expected.weights, rtol=0, atol=1e-12)
    assert not np.delete(weights, ids, axis=0).any()


@pytest.mark.parametrize(("scheme", "three_d"), CASES)
def test_closed_loop_on_a_varying_subset_converges(scheme, three_d):
    # Each frame a different 6 to 12 of the 16 points is matched (a matcher's varying set); the
    # rig moves by the exact exponential of the commanded twist, cTo <- exp(dt v)^-1 cTo.
    points_o = target(16, seed=2)
    s = servo(scheme, three_d, points_o, gain=1.0)
    rng = np.random.default_rng(4)
    cTo, dt = CTO.copy(), 0.1
    for _ in range(120):
        ids = rng.choice(16, rng.integers(6, 13), replace=False)
        out = s.update(**matched(scheme, three_d, vs.transform_points(cTo, points_o[ids]), ids))
        assert out.status == "ok" and out.matched_points == len(ids)
        cTo = np.linalg.inv(vs.exp_twist(out.twist, dt)) @ cTo
    np.testing.assert_allclose(cTo[:3, 3], CDTO[:3, 3], atol=1e-5)
    np.testing.assert_allclose(cTo[:3, :3], CDTO[:3, :3], atol=1e-5)


@pytest.mark.parametrize(("scheme", "three_d"), CASES)
def test_too_few_matched_points_is_a_status(scheme, three_d):
    points_o = target()
    s = servo(scheme, three_d, points_o)
    ids = np.array([3, 8])  # two points leave the rotation about their line free
    out = s.update(**matched(scheme, three_d, vs.transform_points(CTO, points_o[ids]), ids))
    assert out.status == "too_few_points" and out.matched_points == 2
    assert not out.twist.any() and not out.twist_e.any()
    ids = np.array([3, 8, 5])
    out = s.update(**matched(scheme, three_d, vs.transform_points(CTO, points_o[ids]), ids))
    assert out.status == "ok"


@pytest.mark.parametrize(("scheme", "three_d"), CASES)
def test_bad_matched_points_are_refused_by_name(scheme, three_d):
    points_o = target(8)
    s = servo(scheme, three_d, points_o)
    ids = np.array([0, 2, 4, 6])
    good = matched(scheme, three_d, vs.transform_points(CTO, points_o[ids]), ids)
    for bad_ids in ([0, 2, 2, 6], [0, 2, 4, 8], [-1, 2, 4, 6]):
        with pytest.raises(ValueError, match="ids"):
            s.update(**{**good, "ids": np.array(bad_ids)})
    with pytest.raises(TypeError, match="ids"):
        s.update(**{**good, "ids": np.array([0.0, 2.0, 4.0, 6.0])})
    for name in [key for key in good if key != "ids"]:
        with pytest.raises(ValueError, match=name):
            s.update(**{**good, name: good[name][:3]})
    if "right" in good:
        with pytest.raises(ValueError, match="right"):
            s.update(pixels=good["pixels"], ids=ids)
        nan = good["right"].copy()
        nan[1, 0] = np.nan
        if three_d == "true":
            with pytest.raises(ValueError, match="right"):
                s.update(**{**good, "right": nan})
        else:  # as for a full measurement: the triangulation fails, a status
            out = s.update(**{**good, "right": nan})
            assert out.status == "estimation_failed" and not out.twist.any()
    assert s.update(**good).status == "ok"  # still runs
