"""Property-based tests (hypothesis) of the library's numerical promises.

Each property holds for every input of its domain, edge cases included (values near 1e300 and
denormals): a finite result with the mathematical property, or a ValueError, never NaN or inf,
and the same inputs give the same bits.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import visualservo as vs
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

settings.register_profile(
    "visualservo",
    max_examples=60,
    deadline=None,
    derandomize=True,
    database=None,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.load_profile("visualservo")

# Any finite double, edge cases (0, denormals, 1e308) included.
ANY = st.floats(allow_nan=False, allow_infinity=False)
MODERATE = st.floats(-10.0, 10.0, allow_nan=False)
vec3_any = hnp.arrays(np.float64, 3, elements=ANY)
vec3_moderate = hnp.arrays(np.float64, 3, elements=MODERATE)
vec6_any = hnp.arrays(np.float64, 6, elements=ANY)

CAM = vs.Camera(500.0, 520.0, 320.0, 240.0, width=640, height=480)
TET = vs.targets.tetrahedron(0.1)
STATUSES = {"ok", "ill_conditioned", "singular", "overflow"}


def same_bits(a, b):
    return np.array_equal(np.asarray(a).view(np.uint64), np.asarray(b).view(np.uint64))


# ---------------------------------------------------------------------------------------------
# Geometry.
# ---------------------------------------------------------------------------------------------
def refused_for_a_norm_beyond_the_largest_double(f, w, name="thetau"):
    """f(w), or None when |w| exceeds the largest double (then f must refuse w, naming it)."""
    if math.isinf(math.hypot(*w)):
        with pytest.raises(ValueError, match=name):
            f(w)
        return None
    return f(w)


@given(vec3_any)
def test_rotation_of_any_finite_vector_is_a_rotation(w):
    R = refused_for_a_norm_beyond_the_largest_double(vs.rotation, w)
    if R is None:
        return
    assert np.isfinite(R).all()
    assert vs.is_rotation(R, 1e-12)
    assert same_bits(R, vs.rotation(w))


@given(vec3_any, vec3_any)
def test_pose_of_any_finite_input_is_a_pose(t, w):
    T = refused_for_a_norm_beyond_the_largest_double(lambda w: vs.pose(t, w), w)
    if T is None:
        return
    assert np.isfinite(T).all()
    assert np.array_equal(T[:3, 3], t)
    assert vs.is_rotation(T[:3, :3], 1e-12)


@given(vec3_moderate)
def test_thetau_inverts_rotation_below_pi(w):
    theta = np.linalg.norm(w)
    assume(theta < math.pi - 1e-3)
    np.testing.assert_allclose(vs.thetau(vs.rotation(w)), w, atol=1e-12)


@given(vec3_any, vec3_moderate)
def test_skew_is_the_cross_product_and_vee_its_inverse(a, b):
    assert np.array_equal(vs.vee(vs.skew(a)), a)
    small = a / max(1.0, np.abs(a).max())
    np.testing.assert_allclose(vs.skew(small) @ b, np.cross(small, b), atol=1e-12)


@given(ANY)
def test_sinc_is_finite_and_bounded(theta):
    s = vs.sinc(theta)
    assert -0.2173 <= s <= 1.0
    if abs(theta) > 1e-2:
        assert s == pytest.approx(math.sin(theta) / theta, rel=1e-12, abs=1e-300)


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_sinc_refuses_non_finite(bad):
    with pytest.raises(ValueError, match="theta"):
        vs.sinc(bad)


@given(vec6_any, st.floats(-1e6, 1e6, allow_nan=False))
def test_exp_twist_is_a_pose_or_refused(twist, dt):
    try:
        T = vs.exp_twist(twist, dt)
    except ValueError as error:
        assert "twist" in str(error) or "dt" in str(error)
        return
    assert np.isfinite(T).all()
    assert vs.is_rotation(T[:3, :3], 1e-12)


@given(hnp.arrays(np.float64, 6, elements=MODERATE), st.floats(0, 1), st.floats(0, 1))
def test_exp_twist_is_a_one_parameter_group(twist, a, b):
    both = vs.exp_twist(twist, a) @ vs.exp_twist(twist, b)
    np.testing.assert_allclose(both, vs.exp_twist(twist, a + b), atol=1e-9)


@given(vec3_any)
def test_l_omega_is_finite_or_refused(w):
    for f in (vs.l_omega, vs.l_omega_inverse):
        try:
            M = f(w)
        except ValueError as error:
            assert "thetau" in str(error)
            continue
        assert np.isfinite(M).all()


@given(vec3_moderate)
def test_l_omega_inverse_is_the_inverse_eq_79(w):
    assume(np.linalg.norm(w) < 3.0)
    np.testing.assert_allclose(vs.l_omega(w) @ vs.l_omega_inverse(w), np.eye(3), atol=1e-9)
    # eq. (81): L_omega^-1 u theta = u theta
    np.testing.assert_allclose(vs.l_omega_inverse(w) @ w, w, atol=1e-12)


@given(hnp.arrays(np.float64, (3, 3), elements=ANY), st.floats(0.0, 1.0))
def test_is_rotation_is_a_boolean_for_any_matrix(R, tolerance):
    assert vs.is_rotation(R, tolerance) in (True, False)


@pytest.mark.parametrize("bad", [math.nan, math.inf, -1.0])
def test_is_rotation_refuses_a_bad_tolerance(bad):
    with pytest.raises(ValueError, match="tolerance"):
        vs.is_rotation(np.eye(3), bad)


# ---------------------------------------------------------------------------------------------
# Camera.
# ---------------------------------------------------------------------------------------------
@given(hnp.arrays(np.float64, (4, 2), elements=st.floats(-1e4, 1e4)), st.integers(0, 7))
def test_border_distance_refuses_nan_whichever_coordinate_holds_it(pixels, index):
    d = CAM.border_distance(pixels)
    u, v = pixels[:, 0], pixels[:, 1]
    expected = np.minimum(np.minimum(u, 640 - u), np.minimum(v, 480 - v)).min()
    assert d == expected
    bad = pixels.copy()
    bad.flat[index] = np.nan
    with pytest.raises(ValueError, match="pixels"):
        CAM.border_distance(bad)
    with pytest.raises(ValueError, match="pixels: no pixels"):  # no distance (never +inf)
        CAM.border_distance(np.zeros((0, 2)))


@given(hnp.arrays(np.float64, (5, 2), elements=st.floats(-1e6, 1e6)))
def test_normalize_and_denormalize_are_inverse(pixels):
    np.testing.assert_allclose(CAM.denormalize(CAM.normalize(pixels)), pixels, atol=1e-6)


@given(
    hnp.arrays(np.float64, (3, 2), elements=ANY),
    st.floats(5e-324, 1e300, allow_nan=False),
)
def test_quantize_is_finite_and_idempotent(pixels, step):
    q = vs.quantize(pixels, step)
    assert np.isfinite(q).all()
    assert same_bits(vs.quantize(q, step), q)


# ---------------------------------------------------------------------------------------------
# Control.
# ---------------------------------------------------------------------------------------------
@given(
    st.integers(1, 12).flatmap(
        lambda m: st.tuples(
            hnp.arrays(np.float64, (m, 6), elements=ANY),
            hnp.arrays(np.float64, m, elements=ANY),
        )
    ),
    st.floats(1e-3, 1e3),
)
def test_control_law_ends_with_a_status_never_a_non_finite_twist(L_and_e, gain):
    L, e = L_and_e
    law = vs.ControlLaw(gain)
    try:
        out = law.compute(L, e)
    except ValueError as error:
        assert str(error).startswith("e:")  # only an error whose norm overflows is refused
        return
    assert out.status in STATUSES
    assert np.isfinite(out.twist).all() and np.isfinite(out.twist_e).all()
    assert math.isfinite(out.error_norm) and math.isfinite(out.gain)
    assert not math.isnan(out.condition_number)
    again = vs.ControlLaw(gain).compute(L, e)
    assert same_bits(out.twist, again.twist) and out.status == again.status


def test_control_law_on_a_denormal_matrix_is_singular_not_nan():
    out = vs.ControlLaw(0.5).compute(1e-310 * np.eye(6), 10 * np.ones(6))
    assert out.status in {"singular", "overflow"}
    assert np.isfinite(out.twist).all()


@given(
    hnp.arrays(np.float64, (8, 6), elements=st.floats(-1, 1)).filter(
        lambda L: 0.5 <= np.abs(L).max() < 1.0
    ),
    st.sampled_from([-1100, -600, 600, 1000]),
)
def test_pseudo_inverse_is_exactly_scale_covariant(L, k):
    # Entries beyond 2^400 or below 2^-400 are factorised as 2^j L (exact), so the
    # pseudo-inverse of 2^k L is that of L times 2^-k, bit for bit, when that is a normal number.
    P = vs.pseudo_inverse(L)
    scaled = np.ldexp(L, k)
    assume(np.all((scaled == 0) == (L == 0)))  # no entry underflowed to 0
    assume(np.array_equal(np.ldexp(scaled, -k), L))  # the scaling was exact
    expected = np.ldexp(P, -k)
    assume(np.isfinite(expected).all() and np.array_equal(np.ldexp(expected, k), P))
    assert same_bits(vs.pseudo_inverse(scaled), expected)


@given(st.floats(0.1, 10), st.floats(0.01, 0.1), st.floats(0.1, 100), st.floats(0, 1e308))
def test_adaptive_gain_stays_between_its_limits(l0, linf, slope, x):
    g = vs.AdaptiveGain.adaptive(l0, linf, slope)
    assert linf <= g(x) <= l0
    assert g(math.inf) == linf


@pytest.mark.parametrize("bad", [math.nan, -1.0, -math.inf])
def test_adaptive_gain_refuses_a_bad_norm(bad):
    with pytest.raises(ValueError, match="error_norm"):
        vs.AdaptiveGain.adaptive(2.0, 0.5, 3.0)(bad)


# ---------------------------------------------------------------------------------------------
# Features: zeros before the first update, the same bits on repeat, finite or refused.
# ---------------------------------------------------------------------------------------------
def _families(points_d):
    rig = vs.StereoRig(CAM, 0.12)
    pix, z = CAM.project(points_d), points_d[:, 2]
    left, right = rig.project(points_d)
    out = []
    for interaction in ("current", "desired", "mean"):
        f = vs.ImagePointFeatures(CAM, interaction)
        f.set_desired(pix, z)
        out.append(f)
        f = vs.StereoImagePointFeatures(rig, interaction)
        f.set_desired(left, right)
        out.append(f)
    for cls in (vs.PointsWithDepthFeatures, vs.Points3DFeatures):
        f = cls(CAM)
        f.set_desired(pix, z)
        out.append(f)
    f = vs.StereoDisparityFeatures(rig)
    f.set_desired(left, right)
    out.append(f)
    return out


poses = st.tuples(
    hnp.arrays(np.float64, 3, elements=st.floats(-0.05, 0.05)),
    hnp.arrays(np.float64, 3, elements=st.floats(-0.5, 0.5)),
    st.floats(0.4, 2.0),
)


@given(poses)
def test_features_hold_zeros_before_the_first_update(p):
    t, w, z = p
    points_d = vs.transform_points(vs.pose(t + [0, 0, z], w), TET)
    for f in _families(points_d):
        assert not f.has_value
        m = f.dimension
        assert same_bits(f.value, np.zeros(m)) and same_bits(f.error, np.zeros(m)), repr(f)
        assert same_bits(f.interaction_matrix, np.zeros((m, 6))), repr(f)


@given(poses, poses)
def test_features_are_finite_and_repeatable(pd, pc):
    cdTo = vs.pose(pd[0] + [0, 0, pd[2]], pd[1])
    cTo = vs.pose(pc[0] + [0, 0, pc[2]], pc[1])
    points_d, points_c = vs.transform_points(cdTo, TET), vs.transform_points(cTo, TET)
    for f, g in zip(_families(points_d), _families(points_d)):
        f.update_from_points(points_c)
        g.update_from_points(points_c)
        for a, b in [(f.value, g.value), (f.error, g.error)]:
            assert np.isfinite(a).all() and same_bits(a, b)
        assert same_bits(f.interaction_matrix, g.interaction_matrix)


@given(st.floats(5e-324, 1e-309), st.floats(1e250, 1e308))
def test_features_refuse_what_overflows_and_keep_no_value(tiny, huge):
    f = vs.ImagePointFeatures(CAM)
    f.set_desired_from_points(vs.transform_points(vs.pose([0, 0, 0.5], [0, 0, 0]), TET))
    pix = CAM.project(vs.transform_points(vs.pose([0, 0, 0.6], [0, 0, 0]), TET))
    with np.errstate(over="ignore"):  # pixels beyond the largest double (inf) are a case too
        far = pix * huge
    for pixels, depths in [(pix, np.full(4, tiny)), (far, np.full(4, 0.5))]:
        with pytest.raises(ValueError, match="pixels|depths"):
            f.update(pixels, depths)
        assert not f.has_value
        assert np.isfinite(f.error).all() and np.isfinite(f.interaction_matrix).all()


# ---------------------------------------------------------------------------------------------
# Robots.
# ---------------------------------------------------------------------------------------------
@given(vec6_any, st.sampled_from(["CartesianGantry", "Pa10Arm", "FreeFlyingCamera"]))
def test_velocity_scale_brings_any_finite_qdot_within_the_limits(qdot, name):
    robot = getattr(vs, name)(velocity_limits=np.full(6, 0.5))
    s = robot.velocity_scale(qdot)
    assert 0.0 <= s <= 1.0
    assert np.all(np.abs(s * qdot) <= 0.5 * (1 + 1e-12))


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_velocity_scale_refuses_non_finite(bad):
    qdot = np.zeros(6)
    qdot[2] = bad
    with pytest.raises(ValueError, match="qdot"):
        vs.CartesianGantry().velocity_scale(qdot)


@given(vec6_any)
def test_joint_velocities_are_finite_or_refused(twist):
    for robot in (vs.CartesianGantry(), vs.Pa10Arm(), vs.FreeFlyingCamera()):
        try:
            jv = robot.joint_velocities(twist)
        except ValueError as error:
            assert "e_twist" in str(error)
            continue
        assert np.isfinite(jv.qdot).all() and np.isfinite(jv.achieved_twist).all()
        assert 0.0 <= jv.velocity_scale <= 1.0


@given(vec6_any)
def test_free_flying_camera_accepts_any_finite_q(q):
    # Any finite q whose rotation angle is a double; beyond that, a refusal naming q.
    robot = vs.FreeFlyingCamera()
    scale = np.abs(q[3:]).max()
    if scale > 0 and not np.isfinite(scale * np.linalg.norm(q[3:] / scale)):  # no overflow
        with pytest.raises(ValueError, match="^q: "):
            robot.q = q
        return
    robot.q = q
    assert np.isfinite(robot.bTe).all() and np.isfinite(robot.q).all()


def test_a_run_that_stops_at_step_0_records_no_garbage():
    # The example: the target leaves the image at once; the history holds zeros, not
    # heap garbage, so two identical runs are bit-identical.
    cam = vs.Camera(500.0, 500.0, 320.0, 240.0, width=640, height=480)
    cdTo = vs.pose([0.0, 0.0, 0.5], [0.0, 0.0, 0.0])
    cTo = vs.pose([0.3, 0, 0.5], [0, 0, 0])
    a = vs.simulate("ibvs", TET, cTo, cdTo, camera=cam)
    b = vs.simulate("ibvs", TET, cTo, cdTo, camera=cam)
    assert same_bits(a.error, b.error) and same_bits(a.features, b.features)
    assert np.isfinite(a.error).all() and np.isfinite(a.velocity).all()


# ---------------------------------------------------------------------------------------------
# Runs: a metric is a finite number where it applies and None exactly where it does not
# (docs/conventions.md, "Missing measurements and metrics that do not apply").
# ---------------------------------------------------------------------------------------------
@settings(max_examples=40)
@given(
    hnp.arrays(np.float64, 3, elements=st.floats(-0.3, 0.3)),
    hnp.arrays(np.float64, 3, elements=st.floats(-2.0, 2.0)),
    st.floats(1e-3, 1e300),
    st.sampled_from(["ibvs", "pbvs", "points3d"]),
    st.booleans(),
)
def test_run_metrics_are_finite_or_none_by_the_rule(offset, thetau, gain, scheme, on_robot):
    cdTo = vs.pose([0.0, 0.0, 0.5], [0.0, 0.0, 0.0])
    cTo = vs.compose(vs.pose(offset * [1.0, 1.0, 0.5], thetau), cdTo)
    robot = vs.CartesianGantry() if on_robot else None
    try:
        r = vs.simulate(scheme, TET, cTo, cdTo, camera=CAM, gain=gain, max_time=0.4, robot=robot)
    except ValueError:
        return  # a start pose the run refuses (e.g. the target behind the camera)
    m = r.metrics
    for name, value in m.items():
        assert value is None or math.isfinite(value), (name, value)
    assert (m["time_to_converge"] is None) == (not r.converged)
    assert (m["min_joint_limit_distance"] is None) == (robot is None)
    moved = m["path_length"] > 0.0
    assert (m["path_ratio"] is None) == (m["straight_distance"] == 0.0 and moved)
    assert m["min_border_distance"] is not None  # the start is always sensed in front
    many = vs.simulate_many(
        scheme, TET, [cTo], [cdTo], camera=CAM, gain=gain, max_time=0.4, robot=robot
    )
    for name, value in m.items():  # the same run, flat: 0.0 and has_<name> False for None
        applies = bool(many.get(f"has_{name}", [True])[0])
        assert applies == (value is not None)
        assert many[name][0] == (value if applies else 0.0)
