"""Polar image points, partitioned IBVS and discrete point moments from
Python: interaction matrices against central finite differences of the measured features,
the partitioned law against its explicit form, the 180-degree rotation, degenerate input."""

import numpy as np
import pytest
import visualservo as vs

CAMERA = vs.Camera(800.0, 780.0, 320.0, 240.0, 2.0, width=640, height=480)
SQUARE_PIXELS = vs.Camera(800.0, 800.0, 320.0, 240.0, width=640, height=480)
H = 1e-6


def random_pose(rng, max_angle=1.0):
    axis = rng.normal(size=3)
    axis /= np.linalg.norm(axis)
    t = np.array([rng.uniform(-0.08, 0.08), rng.uniform(-0.08, 0.08), rng.uniform(0.5, 0.9)])
    return vs.pose(t, axis * rng.uniform(0, max_angle))


def moved(cTo, xi, h):
    return np.linalg.inv(vs.exp_twist(xi, h)) @ cTo


def planar_target():
    p = np.array([[-0.05, -0.03, 0], [0.07, -0.03, 0], [0.04, 0.04, 0], [-0.02, 0.05, 0]])
    return p - p.mean(axis=0)


def pentagon(radius=0.1):
    """A regular pentagon (z = 0): c_20 = c_30 = c_40 = 0 seen fronto-parallel."""
    t = 2 * np.pi * np.arange(5) / 5
    return np.c_[radius * np.cos(t), radius * np.sin(t), np.zeros(5)]


FAMILIES = {
    "polar": lambda: vs.PolarPointFeatures(CAMERA),
    "partitioned": lambda: vs.PartitionedIbvsFeatures(CAMERA),
    "moments": lambda: vs.PointMomentFeatures(CAMERA),
}


@pytest.mark.parametrize("name", sorted(FAMILIES))
def test_interaction_matrices_match_finite_differences(name):
    rng = np.random.default_rng(11)
    for model in (vs.targets.cube(0.1), planar_target()):
        for _ in range(6):
            cTo, dTo = random_pose(rng), random_pose(rng)
            pd = vs.transform_points(dTo, model)

            def e_of(T, pd=pd, model=model):
                g = FAMILIES[name]()
                g.set_desired_from_points(pd)
                p = vs.transform_points(T, model)
                g.update(CAMERA.project(p), p[:, 2])
                return g.error

            f = FAMILIES[name]()
            f.set_desired_from_points(pd)
            p = vs.transform_points(cTo, model)
            f.update(CAMERA.project(p), p[:, 2])
            L = f.interaction_matrix
            assert L.shape == (f.dimension, 6)
            for _ in range(3):
                xi = rng.uniform(-1, 1, size=6)
                fd = (e_of(moved(cTo, xi, H)) - e_of(moved(cTo, xi, -H))) / (2 * H)
                assert np.max(np.abs(fd - L @ xi)) <= 1e-5 * (1 + np.max(np.abs(L @ xi)))


def test_polar_values_and_interaction():
    cTo = vs.pose([0.02, -0.01, 0.6], [0.1, 0.2, 0.3])
    p = vs.transform_points(cTo, vs.targets.cube(0.1))
    f = vs.PolarPointFeatures(CAMERA, "mean")
    f.set_desired_from_points(p)
    f.update_from_points(p)
    xy = CAMERA.normalize(CAMERA.project(p))
    np.testing.assert_allclose(f.value[0::2], np.hypot(xy[:, 0], xy[:, 1]), atol=1e-12)
    np.testing.assert_allclose(f.value[1::2], np.arctan2(xy[:, 1], xy[:, 0]), atol=1e-12)
    L0 = vs.polar_point_interaction(f.value[0], f.value[1], p[0, 2])
    np.testing.assert_allclose(f.interaction_matrix[:2], L0, atol=1e-12)
    assert f.interaction == "mean" and "PolarPointFeatures" in repr(f)
    assert vs.PolarPointFeatures.minimum_radius > 0


def test_polar_half_turn_is_a_pure_rotation():
    model = vs.targets.square(0.2)
    cdTo = vs.pose([0, 0, 0.6], [0, 0, 0])
    cTo = vs.pose([0, 0, 0.6], [0, 0, np.pi])
    f = vs.PolarPointFeatures(SQUARE_PIXELS)
    f.set_desired_from_points(vs.transform_points(cdTo, model))
    law = vs.ControlLaw(0.5)
    for _ in range(400):
        f.update_from_points(vs.transform_points(cTo, model))
        twist = law.compute(f.interaction_matrix, f.error).twist
        assert np.max(np.abs(twist[:5])) < 1e-9
        cTo = np.linalg.inv(vs.exp_twist(twist, 0.04)) @ cTo
    np.testing.assert_allclose(cTo[:3, 3], [0, 0, 0.6], atol=1e-9)
    assert np.linalg.norm(vs.thetau(cTo[:3, :3])) < 1e-3  # exp(-8) of pi


def test_partitioned_law_is_the_explicit_partition():
    rng = np.random.default_rng(12)
    model = vs.targets.cube(0.1)
    pd = vs.transform_points(random_pose(rng), model)
    pc = vs.transform_points(random_pose(rng), model)
    f = vs.PartitionedIbvsFeatures(CAMERA)
    f.set_desired_from_points(pd)
    f.update_from_points(pc)
    at_goal = vs.PartitionedIbvsFeatures(CAMERA)
    at_goal.set_desired_from_points(pd)
    at_goal.update_from_points(pd)
    lam, n2 = 0.5, 16
    Ld, L, e = at_goal.interaction_matrix, f.interaction_matrix, f.error
    wz = -lam * e[n2] / Ld[n2, 5]
    vz = -lam * e[n2 + 1] / Ld[n2 + 1, 2]
    Jxy = L[:n2][:, [0, 1, 3, 4]]
    rxy = np.linalg.lstsq(Jxy, -lam * e[:n2] - L[:n2, 2] * vz - L[:n2, 5] * wz, rcond=None)[0]
    expected = np.array([rxy[0], rxy[1], vz, rxy[2], rxy[3], wz])
    twist = vs.ControlLaw(lam).compute(f.control_matrix, f.control_error).twist
    np.testing.assert_allclose(twist, expected, atol=1e-9)
    # The law's fast path on A's block form (the Servo's): the same output.
    law, fast = vs.ControlLaw(lam), vs.ControlLaw(lam)
    plain = law.compute(f.control_matrix, f.control_error)
    out = fast.compute_partitioned(f.control_matrix, f.control_error)
    np.testing.assert_allclose(out.twist, plain.twist, rtol=0, atol=1e-15 * np.abs(twist).max())
    assert (out.status, out.rank, out.used_svd) == (plain.status, plain.rank, plain.used_svd)
    assert out.condition_number == pytest.approx(plain.condition_number, rel=1e-13)
    assert f.control_matrix.shape == (18, 6) and f.control_error.shape == (18,)
    i, j = f.segment
    assert 0 <= i < j < 8 and f.hull_size >= 3 and f.area > 0 and f.desired_area > 0


def test_moments_parallel_plane_block_triangular():
    cdTo = vs.pose([0.03, -0.02, 0.6], [0, 0, 0.4])
    pd = vs.transform_points(cdTo, planar_target())
    f = vs.PointMomentFeatures(CAMERA)
    f.set_desired_from_points(pd)
    f.update_with_plane(CAMERA.project(pd), vs.plane_inverse_depth(cdTo[:3, 3], cdTo[:3, 2]))
    L = f.interaction_matrix
    expected = np.zeros((6, 3))
    expected[:3] = -np.eye(3)
    np.testing.assert_allclose(L[:, :3], expected, atol=1e-12)
    np.testing.assert_allclose(L[:, 5], [f.value[1], -f.value[0], 0, 0, 0, -1], atol=1e-12)
    assert abs(np.linalg.det(L)) > 1e-9
    assert f.desired_depth == pytest.approx(0.6)
    assert f.second_order_moments.shape == (3,) and f.centroid.shape == (2,)


@pytest.mark.parametrize("name", ["square", "tetrahedron"])
def test_moments_of_symmetric_targets_choose_their_invariants(name):
    # The invariants for symmetric objects (Tahri and Chaumette 2005): chosen from the desired
    # points; at the desired pose S = 0 and L's omega_x, omega_y block C of (S_x, S_y) is
    # symmetric with a small diagonal. The square is coplanar and parallel to the image: C is
    # c [[0, 1], [1, 0]] and translations do not move S. The tetrahedron's depths differ: v_x,
    # v_y move S (parallax) about 28 times more than omega_x, omega_y.
    target = vs.targets.square(0.2) if name == "square" else vs.targets.tetrahedron(0.1)
    cdTo = vs.pose([0, 0, 0.6], [0, 0, 0])
    pd = vs.transform_points(cdTo, target)
    f = vs.PointMomentFeatures(SQUARE_PIXELS)
    f.set_desired_from_points(pd)
    f.update_from_points(pd)
    assert (f.orientation, f.invariants, f.full_turn) == ("fourth", "symmetric", False)
    assert f.alpha_period == pytest.approx(np.pi / 2)
    assert "orientation='fourth'" in repr(f)
    np.testing.assert_allclose(f.value[3:5], 0.0, atol=1e-15)
    L = f.interaction_matrix
    C = L[3:5, 3:5]
    assert C[0, 1] == pytest.approx(C[1, 0], rel=1e-9) and abs(C[0, 1]) > 0.05
    translation = np.max(np.abs(L[3:5, :3]))
    if name == "square":
        np.testing.assert_allclose(np.diag(C), 0.0, atol=1e-12)
        assert translation < 1e-12
    else:
        assert np.max(np.abs(np.diag(C))) < 0.2 * abs(C[0, 1])
        assert translation > 20 * abs(C[0, 1])


def test_moments_converge_on_the_paper_tasks():
    # Table 1 and Table 2 (tetrahedron, the paper's camera) and the square from a tilt.
    from visualservo import paper

    camera = paper.monocular_camera()
    tetrahedron = vs.targets.tetrahedron(paper.TETRAHEDRON_EDGE_M)
    for initial, desired in (
        (paper.TABLE1_INITIAL_oTc, paper.TABLE1_DESIRED_oTc),
        (paper.TABLE2_INITIAL_oTc, paper.TABLE2_DESIRED_oTc),
    ):
        r = vs.simulate(
            "moments", tetrahedron, vs.inverse(initial), vs.inverse(desired), camera=camera
        )
        assert r.status == "converged"
    cTo, cdTo = vs.pose([0.03, -0.02, 0.6], [0.1, -0.08, 0.5]), vs.pose([0, 0, 0.5], [0, 0, 0])
    r = vs.simulate("moments", vs.targets.square(0.1), cTo, cdTo, camera=camera)
    assert r.status == "converged"


def test_moments_half_turn_of_an_asymmetric_target_converges():
    # A full-turn alpha (the target has no central symmetry): the half turn is seen and the
    # camera turns in place; a symmetric square turned by 90 degrees looks the same (e = 0).
    cTo, cdTo = HALF_TURN
    r = vs.simulate("moments", planar_target(), cTo, cdTo, camera=CAMERA, max_time=40.0)
    assert r.status == "converged"
    assert np.max(r.cTo[:, 2, 3]) - 0.6 < 1e-6  # no retreat
    square = vs.targets.square(0.2)
    quarter = vs.pose([0, 0, 0.6], [0, 0, np.pi / 2])
    r = vs.simulate("moments", square, quarter, cdTo, camera=SQUARE_PIXELS, max_time=1.0)
    assert r.status == "max_time" and np.max(np.abs(r.error)) < 1e-12


def test_degenerate_configurations_raise_value_error():
    on_axis = vs.transform_points(vs.pose([0, 0, 0.5], [0, 0, 0]), vs.targets.square(0.1, True))
    with pytest.raises(vs.DegenerateFeature, match="principal point"):
        vs.PolarPointFeatures(SQUARE_PIXELS).set_desired_from_points(on_axis)
    assert issubclass(vs.DegenerateFeature, ValueError)
    line = np.array([[0.0, 0.0, 0.5], [0.05, 0.0, 0.6], [0.1, 0.0, 0.7]])
    with pytest.raises(ValueError, match="collinear"):
        vs.PartitionedIbvsFeatures(CAMERA).set_desired_from_points(line)
    square = vs.transform_points(vs.pose([0, 0, 0.5], [0, 0, 0]), vs.targets.square(0.1))
    with pytest.raises(ValueError, match="alpha"):
        vs.PointMomentFeatures(SQUARE_PIXELS, "second").set_desired_from_points(square)
    with pytest.raises(ValueError, match="orientation: unknown orientation 'fifth'"):
        vs.PointMomentFeatures(SQUARE_PIXELS, "fifth")
    with pytest.raises(ValueError, match="invariants: unknown invariants 'none'"):
        vs.PointMomentFeatures(SQUARE_PIXELS, invariants="none")
    with pytest.raises(vs.DegenerateFeature, match="no orientation"):
        vs.PointMomentFeatures(SQUARE_PIXELS).set_desired_from_points(
            vs.transform_points(vs.pose([0, 0, 0.5], [0, 0, 0]), pentagon())
        )
    f = vs.PointMomentFeatures(CAMERA)
    with pytest.raises(ValueError, match="set_desired"):
        f.update(CAMERA.project(square), square[:, 2])
    f.set_desired_from_points(vs.transform_points(vs.pose([0, 0, 0.5], [0, 0, 0]), planar_target()))
    with pytest.raises(ValueError, match="pixels"):
        f.update(np.zeros((3, 2)), np.ones(3))
    with pytest.raises(ValueError, match="plane"):
        f.update_with_plane(CAMERA.project(square), [0.0, 0.0, -1.0])
    with pytest.raises(ValueError, match="p_c"):
        vs.plane_inverse_depth([1.0, 0, 0], [0, 0, 1.0])
    with pytest.raises(ValueError, match="rho"):
        vs.polar_point_interaction(0.0, 0.1, 1.0)
    with pytest.raises(ValueError, match="depths"):
        vs.PolarPointFeatures(CAMERA).set_desired(CAMERA.project(square), -np.ones(4))


# --- the schemes of simulate and Servo -------------------------------------------------------

HALF_TURN = vs.pose([0, 0, 0.6], [0, 0, np.pi]), vs.pose([0, 0, 0.6], [0, 0, 0])


@pytest.mark.parametrize("scheme", ["polar", "partitioned"])
def test_simulate_half_turn_without_retreat(scheme):
    cTo, cdTo = HALF_TURN
    square = vs.targets.square(0.2)
    r = vs.simulate(scheme, square, cTo, cdTo, camera=SQUARE_PIXELS, max_time=40.0)
    ibvs = vs.simulate("ibvs", square, cTo, cdTo, camera=SQUARE_PIXELS, max_time=40.0)
    assert r.status == "converged"
    assert ibvs.status != "converged"  # classic IBVS retreats without bound
    retreat = np.max(r.cTo[:, 2, 3]) - 0.6
    assert retreat < (1e-9 if scheme == "polar" else 5e-4)
    assert np.max(ibvs.cTo[:, 2, 3]) - 0.6 > 1.0
    assert r.error.shape[1] == (8 if scheme == "polar" else 10)


def test_simulate_moments_on_a_planar_target():
    cdTo = vs.pose([0.0, 0.0, 0.6], [0, 0, 0])
    cTo = vs.pose([0.03, -0.02, 0.7], [0.1, -0.08, 0.5])
    r = vs.simulate("moments", planar_target(), cTo, cdTo, camera=CAMERA)
    assert r.status == "converged" and r.error.shape[1] == 6
    assert np.all(np.isfinite(r.error))


@pytest.mark.parametrize("scheme", ["polar", "partitioned", "moments"])
def test_a_python_loop_on_servo_reproduces_simulate(scheme, servo_replays):
    target = planar_target() if scheme == "moments" else vs.targets.tetrahedron(0.1)
    cTo, cdTo = vs.pose([0.02, -0.01, 0.6], [0.1, -0.1, 0.4]), vs.pose([0, 0, 0.55], [0, 0, 0])
    steps, dt = 30, 0.04
    r = vs.simulate(scheme, target, cTo, cdTo, camera=CAMERA, dt=dt, max_time=steps * dt)
    servo = vs.Servo(scheme, camera=CAMERA, target=target)
    servo.set_desired_pose(cdTo)

    def measure(cTo_k):
        p = vs.transform_points(cTo_k, target)
        return CAMERA.project(p), p[:, 2]

    servo_replays(servo, r, cTo, steps, dt, measure)


def test_degenerate_feature_in_a_run_is_the_status_singular():
    # The centre point of the square starts on the optical axis: no polar angle.
    target = vs.targets.square(0.1, True)
    cTo, cdTo = vs.pose([0, 0, 0.5], [0, 0, 0.3]), vs.pose([0.02, 0.01, 0.5], [0, 0, 0])
    r = vs.simulate("polar", target, cTo, cdTo, camera=SQUARE_PIXELS)
    assert r.status == "singular" and r.iterations == 0
    assert np.all(np.isfinite(r.velocity)) and np.all(np.isfinite(r.error))
    servo = vs.Servo("polar", camera=SQUARE_PIXELS, target=target)
    servo.set_desired_pose(cdTo)
    p = vs.transform_points(cTo, target)
    out = servo.update((SQUARE_PIXELS.project(p), p[:, 2]))
    assert out.status == "singular" and np.all(out.twist == 0)
    # ... and the desired state itself: a clear ValueError.
    with pytest.raises(ValueError, match="principal point"):
        vs.simulate("polar", target, cdTo, cTo, camera=SQUARE_PIXELS)
    with pytest.raises(ValueError, match="no orientation"):
        vs.simulate("moments", pentagon(), cdTo, cTo, camera=SQUARE_PIXELS)
