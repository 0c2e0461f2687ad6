"""Numbers that must not lie: decompositions at extreme scales, round-off path ratios, and one
conditioning rule (singular / ill_conditioned) across ControlLaw, Servo and simulate."""

import inspect

import numpy as np
import pytest
import visualservo as vs
from visualservo import paper
from visualservo import tasks as benchmarks

RNG = np.random.default_rng(22)
MODEL = RNG.normal(size=(6, 3))
TRUE = vs.pose([0.3, -0.2, 0.5], [0.4, -0.3, 0.2])


@pytest.mark.parametrize("scale", [1e-300, 1e-200, 1e-100, 1e-30, 1.0, 1e30, 1e99])
def test_fit_rigid_pose_is_exact_at_every_scale(scale):
    # The rotation does not depend on the unit; the translation scales with it.
    model = MODEL * scale
    measured = model @ TRUE[:3, :3].T + TRUE[:3, 3] * scale
    fits = [vs.fit_rigid_pose(model, measured) for _ in range(3)]
    for fit in fits:
        assert np.all(np.isfinite(fit))
        np.testing.assert_allclose(fit[:3, :3], TRUE[:3, :3], atol=1e-12)
        np.testing.assert_allclose(fit[:3, 3] / scale, TRUE[:3, 3], atol=1e-12)
    # Three identical calls, three identical answers.
    np.testing.assert_array_equal(fits[0], fits[1])
    np.testing.assert_array_equal(fits[1], fits[2])


def test_fit_rigid_pose_units_of_each_cloud_are_independent():
    # A model in metres, measured points in 1e-200 m units of it: the rotation is the same.
    measured = (MODEL @ TRUE[:3, :3].T + TRUE[:3, 3]) * 1e-200
    fit = vs.fit_rigid_pose(MODEL, measured)
    assert np.all(np.isfinite(fit))
    np.testing.assert_allclose(fit[:3, :3] @ fit[:3, :3].T, np.eye(3), atol=1e-12)


@pytest.mark.parametrize("scale", [1e101, 1e200, 1e300])
def test_fit_rigid_pose_beyond_the_coordinate_bound_is_refused_every_time(scale):
    # Coordinates are bounded by 1e100 (docs/conventions.md): beyond, the same clear error on
    # every call (it was ValueError, a NaN pose, ValueError on three identical calls).
    model = MODEL * scale
    measured = model @ TRUE[:3, :3].T
    for _ in range(3):
        with pytest.raises(ValueError, match="model_points_o: has coordinates above 1e100"):
            vs.fit_rigid_pose(model, measured)
    with pytest.raises(ValueError, match="measured_points_c: has coordinates above 1e100"):
        vs.fit_rigid_pose(MODEL, measured)


def test_path_ratio_does_not_apply_below_round_off_of_the_poses():
    # The camera rotates about its own centre: start and goal are the same place, computed
    # through the target's pose with round-off (about 3e-17 m).
    task = benchmarks.get_task("gans_rotation_parallel_to_image")
    start_goal = np.linalg.inv(task.cTo)[:3, 3] - np.linalg.inv(task.cdTo)[:3, 3]
    assert np.linalg.norm(start_goal) < 1e-15
    r = vs.simulate("moments", task.target, task.cTo, task.cdTo, camera=task.camera)
    assert r.metrics["path_length"] > 1e-3  # it moved sideways and came back
    assert r.metrics["straight_distance"] == 0.0
    assert r.metrics["path_ratio"] is None


def test_path_ratio_still_applies_to_a_short_real_move():
    cdTo = vs.pose([0.0, 0.0, 0.5], [0.0, 0.0, 0.0])
    cTo = vs.pose([5e-4, 0.0, 0.5], [0.0, 0.0, 0.0])
    r = vs.simulate("pbvs", vs.targets.tetrahedron(0.1), cTo, cdTo, camera=paper.monocular_camera())
    assert r.status == "converged"
    np.testing.assert_allclose(r.metrics["straight_distance"], 5e-4, rtol=1e-9)
    ratio = r.metrics["path_length"] / r.metrics["straight_distance"]
    assert r.metrics["path_ratio"] == pytest.approx(ratio, rel=1e-12)
    assert 0.5 < ratio <= 1.0 + 1e-9  # a straight line, stopped within the tolerance


def diagonal_L(condition):
    """A 6 x 6 L whose singular values run from 1 down to 1 / condition."""
    return np.diag(np.geomspace(1.0, 1.0 / condition, 6))


def test_one_default_across_control_law_servo_and_simulate():
    law = vs.ControlLaw()
    assert law.condition_limit == 1e4 and law.singular_threshold == 1e-6
    assert "condition_limit : float, default 1e4" in vs.ControlLaw.__doc__
    for call in (vs.Servo, vs.simulate):
        parameters = inspect.signature(call).parameters
        assert parameters["condition_limit"].default == 1e4
        assert parameters["singular_threshold"].default == 1e-6
        assert "condition_limit : float, default 10000.0" in call.__doc__


@pytest.mark.parametrize(
    "condition, status",
    [
        (10.0, "ok"),
        (3e3, "ok"),
        (3e4, "ill_conditioned"),
        (3e5, "ill_conditioned"),
        (1e8, "singular"),
    ],
)
def test_control_law_default_statuses(condition, status):
    L = diagonal_L(condition)
    e = np.ones(6)
    out = vs.ControlLaw(0.5).compute(L, e)
    assert out.status == status
    if status != "singular":
        # Still the full law: the twist -lambda L^-1 e, large because L is nearly singular.
        np.testing.assert_allclose(out.twist, -0.5 * np.linalg.solve(L, e), rtol=1e-9)
        if out.used_svd:
            np.testing.assert_allclose(out.condition_number, condition, rtol=1e-6)
        else:  # the Frobenius bound, kappa_2 <= kappa_F <= 6 kappa_2
            assert condition * (1 - 1e-9) <= out.condition_number <= 6 * condition


def squeezed_square(f):
    """A 0.1 m square squashed to a 0.1 x 0.1 f rectangle: L nearly singular as f -> 0."""
    return np.array(
        [[-0.05, -0.05 * f, 0], [0.05, -0.05 * f, 0], [0.05, 0.05 * f, 0], [-0.05, 0.05 * f, 0]]
    )


def test_servo_flags_an_ill_conditioned_twist_and_stops_only_when_singular():
    camera = paper.monocular_camera()
    statuses = []
    for f in [1.0, 0.1, 0.01, 1e-3, 1e-4, 1e-6]:
        target = squeezed_square(f)
        servo = vs.Servo("ibvs", camera=camera, target=target)
        servo.set_desired_pose(vs.pose([0.0, 0.0, 0.5], [0.0, 0.0, 0.0]))
        cTo = vs.pose([0.01, -0.01, 0.55], [0.02, -0.01, 0.05])
        points = vs.transform_points(cTo, target)
        out = servo.update((camera.project(points), points[:, 2]))
        L, e = out.interaction_matrix, out.error
        sigma = np.linalg.svd(L, compute_uv=False)
        condition = sigma[0] / sigma[-1]
        if condition > 1e4:  # exact (SVD); below, the Frobenius bound kappa_F >= kappa_2
            np.testing.assert_allclose(out.condition_number, condition, rtol=1e-3)
        else:
            assert condition * (1 - 1e-9) <= out.condition_number <= 6 * condition
        if condition > 1e6:
            assert out.status == "singular" and not np.any(out.twist)
        else:
            assert out.status == "ok"
            expected = "ill_conditioned" if condition > 1e4 else "ok"
            assert out.control_status == expected, (f, condition)
            np.testing.assert_allclose(
                out.twist, -0.5 * np.linalg.pinv(L) @ e, rtol=1e-6, atol=1e-12
            )
        statuses.append(out.control_status)
    # Every state of the rule is met along the way.
    assert {"ok", "ill_conditioned", "singular"} <= set(statuses)
