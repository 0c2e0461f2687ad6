"""vs.Servo: the servo task of a real loop, the same code path as simulate."""

import numpy as np
import pytest
import visualservo as vs
from visualservo import paper

TETRA = vs.targets.tetrahedron(0.1)
SQUARE = vs.targets.square(0.11, center=True)
CTO = vs.pose([0.02, -0.01, 0.55], [0.1, -0.15, 0.3])
CDTO = vs.pose([-0.03, 0.02, 0.45], [-0.05, 0.1, -0.1])


class SE3Like:
    """What spatialmath's SE3 exposes: the (4, 4) matrix as ``.A``."""

    def __init__(self, T):
        self.A = np.asarray(T)


def sensor(scheme, camera, rig, cTo, target):
    """The measurement a perfect sensor gives the scheme at cTo."""
    points = vs.transform_points(cTo, target)
    if scheme.startswith("stereo"):
        return rig.project(points)
    if scheme in ("pose_fp", "pbvs", "pbvs_object"):
        return SE3Like(cTo)
    return camera.project(points), points[:, 2]


@pytest.mark.parametrize(
    "scheme",
    ["ibvs", "ibvs_depth", "points3d", "pose_fp", "pbvs", "pbvs_object", "stereo_ibvs"],
)
def test_a_python_loop_on_servo_reproduces_simulate_bit_for_bit(scheme, servo_replays):
    stereo = scheme.startswith("stereo")
    camera = None if stereo else paper.monocular_camera()
    rig = paper.stereo_rig() if stereo else None
    target = SQUARE if stereo else TETRA
    cTo = vs.pose([0.0, 0.0, 0.6], [0, 0, 0]) if stereo else CTO
    cdTo = vs.pose([0.01, -0.01, 0.5], [0.15, -0.1, 0.3]) if stereo else CDTO
    dt, steps = (1 / 30 if stereo else 0.04), 40
    kwargs = {"rig": rig} if stereo else {"camera": camera}
    r = vs.simulate(scheme, target, cTo, cdTo, dt=dt, max_time=steps * dt, **kwargs)
    servo = vs.Servo(scheme, target=target, **kwargs)
    servo.set_desired_pose(SE3Like(cdTo))
    servo_replays(servo, r, cTo, steps, dt, lambda c: sensor(scheme, camera, rig, c, target))


def test_keywords_teaching_by_showing_and_estimated_3d():
    camera = paper.monocular_camera()
    goal = vs.transform_points(CDTO, TETRA)
    now = vs.transform_points(CTO, TETRA)
    taught = vs.Servo("ibvs_depth", camera=camera, gain=0.4)
    taught.set_desired_measurement(pixels=camera.project(goal), depths=goal[:, 2])
    out = taught.update(pixels=camera.project(now), depths=now[:, 2], t=0.0)
    posed = vs.Servo("ibvs_depth", camera=camera, target=TETRA, gain=0.4)
    posed.set_desired_pose(CDTO)
    np.testing.assert_array_equal(posed.update((camera.project(now), now[:, 2])).twist, out.twist)
    # Pixels alone: POSIT fills the 3D part; exact pixels give the true twist.
    est = vs.Servo("ibvs_depth", camera=camera, target=TETRA, gain=0.4, three_d="estimated")
    est.set_desired_measurement(camera.project(goal))
    out_est = est.update(camera.project(now))
    np.testing.assert_allclose(out_est.twist, out.twist, rtol=1e-6, atol=1e-9)
    assert out.interaction_matrix.shape == (12, 6) and out.error.shape == (12,)
    assert out.time == 0.0 and out.has_time
    assert out_est.time == 0.0 and not out_est.has_time
    assert "ServoOutput(status='ok'" in repr(out) and "Servo(scheme='ibvs_depth'" in repr(est)


def test_failure_is_a_status_with_zero_twist_and_the_servo_recovers():
    camera = paper.monocular_camera()
    servo = vs.Servo("pbvs", camera=camera, target=TETRA, three_d="estimated")
    servo.set_desired_pose(CDTO)
    collapsed = np.repeat(camera.project(vs.transform_points(CTO, TETRA))[:1], 4, axis=0)
    out = servo.update(collapsed)
    assert out.status == "estimation_failed" and not out.twist.any()
    assert servo.update(camera.project(vs.transform_points(CTO, TETRA))).status == "ok"


def test_bad_input_names_the_argument():
    camera = paper.monocular_camera()
    with pytest.raises(ValueError, match="scheme"):
        vs.Servo("nope", camera=camera)
    with pytest.raises(ValueError, match="rig"):
        vs.Servo("stereo_ibvs", camera=camera)
    with pytest.raises(ValueError, match="target"):
        vs.Servo("pbvs", camera=camera, three_d="estimated")
    with pytest.raises(ValueError, match="gain"):
        vs.Servo("ibvs", camera=camera, gain=-1.0)
    with pytest.raises(TypeError, match="camera"):
        vs.Servo("ibvs", camera="pinhole")
    servo = vs.Servo("ibvs", camera=camera, target=TETRA)
    now = vs.transform_points(CTO, TETRA)
    with pytest.raises(ValueError, match="update"):
        servo.update((camera.project(now), now[:, 2]))  # no desired state yet
    servo.set_desired_pose(CDTO)
    with pytest.raises(ValueError, match="depths"):
        servo.update(pixels=camera.project(now))
    with pytest.raises(ValueError, match="pixels"):
        servo.update((camera.project(now)[:3], now[:3, 2]))
    with pytest.raises(ValueError, match="depth"):
        servo.update((camera.project(now), -now[:, 2]))
    with pytest.raises(ValueError, match="cdTo"):
        servo.set_desired_pose(np.eye(3))
    with pytest.raises(ValueError, match="measurement"):
        servo.update(camera.project(now))  # ibvs with true 3D needs (pixels, depths)
    with pytest.raises(TypeError, match="t"):
        servo.update((camera.project(now), now[:, 2]), t="now")
    assert servo.update((camera.project(now), now[:, 2])).status == "ok"


def _outputs_equal(a, b):
    for name in ("twist", "twist_e", "error", "interaction_matrix"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name))
    assert (a.status, a.error_norm, a.condition_number, a.rank, a.time, a.has_time) == (
        b.status,
        b.error_norm,
        b.condition_number,
        b.rank,
        b.time,
        b.has_time,
    )


@pytest.mark.parametrize("three_d", ["true", "estimated"])
def test_every_form_of_a_measurement_and_of_t_gives_the_same_output(three_d):
    """update's common call (float64 arrays, positional, any strides) is read without the
    general conversion; every other form takes the general path: all agree bit for
    bit."""
    camera = paper.monocular_camera()
    now = vs.transform_points(CTO, TETRA)
    pixels, depths = camera.project(now), now[:, 2]  # depths: a strided view
    if three_d == "true":
        forms = [
            ((pixels, depths.copy()), {}),
            ((pixels, depths), {}),
            ((np.asfortranarray(pixels), depths), {}),
            ([pixels, depths], {}),
            ((pixels.tolist(), depths.tolist()), {}),
            ((), {"pixels": pixels, "depths": depths}),
        ]
    else:
        forms = [(pixels, {}), (np.asfortranarray(pixels), {}), (pixels.tolist(), {})]
        forms += [((), {"pixels": pixels})]
    outputs = []
    for measurement, keywords in forms:
        for t in ({"t": 0.5}, {"t": 1 / 2}, {"t": np.float64(0.5)}):
            servo = vs.Servo("ibvs", camera=camera, target=TETRA, three_d=three_d)
            servo.set_desired_pose(CDTO)
            if keywords:
                outputs.append(servo.update(**keywords, **t))
            else:
                outputs.append(servo.update(measurement, **t))
        servo = vs.Servo("ibvs", camera=camera, target=TETRA, three_d=three_d)
        servo.set_desired_pose(CDTO)
        if not keywords:
            outputs.append(servo.update(measurement, 0.5))  # t positional
    assert outputs[0].status == "ok" and outputs[0].time == 0.5
    for out in outputs[1:]:
        _outputs_equal(out, outputs[0])


def test_an_output_the_caller_keeps_is_never_changed_by_later_updates():
    """Servo.update recycles output objects nobody refers to; one kept (by a name, a list, a
    weak reference) keeps its values."""
    import weakref

    camera = paper.monocular_camera()
    servo = vs.Servo("ibvs", camera=camera, target=TETRA, gain=0.5)
    servo.set_desired_pose(CDTO)
    wTc = vs.inverse(CTO)
    kept, values, weak, weak_values = [], [], None, None
    for k in range(12):
        points = vs.transform_points(vs.inverse(wTc), TETRA)
        out = servo.update((camera.project(points), points[:, 2]), t=0.04 * k)
        snapshot = (out.twist, out.error, out.interaction_matrix, out.error_norm, out.time)
        if k % 3 == 0:
            kept.append(out)
            values.append(snapshot)
        if k == 4:
            weak, weak_values = weakref.ref(out), snapshot
        wTc = vs.compose(wTc, vs.exp_twist(out.twist, 0.04))
    del out
    assert len({id(o) for o in kept}) == len(kept)
    for out, (twist, error, L, norm, time) in zip(kept, values):
        np.testing.assert_array_equal(out.twist, twist)
        np.testing.assert_array_equal(out.error, error)
        np.testing.assert_array_equal(out.interaction_matrix, L)
        assert (out.error_norm, out.time) == (norm, time)
    assert not np.array_equal(kept[0].twist, kept[-1].twist)  # the outputs did change
    if weak() is not None:  # still alive: it must be the snapshot of step 4
        np.testing.assert_array_equal(weak().twist, weak_values[0])
        assert weak().time == weak_values[4]


@pytest.mark.parametrize("three_d", ["true", "estimated"])
def test_the_fast_update_creates_no_python_object_once_warm(three_d):
    """The common Servo.update calls ((pixels, depths) or pixels, t positional or keyword) read
    the arrays in place and return a pooled ServoOutput (bindings/bind_servo.cpp): after a
    warm-up, 2000 of them allocate nothing tracemalloc sees (their peak is that of an empty
    loop: no new output, array or other object, not even a transient one; objects that CPython
    takes from its free lists, floats, small tuples, dicts, are not seen) and leave no block
    behind (sys.getallocatedblocks)."""
    import itertools
    import sys
    import tracemalloc

    camera = paper.monocular_camera()
    servo = vs.Servo("ibvs", camera=camera, target=TETRA, gain=0.5, three_d=three_d)
    servo.set_desired_pose(CDTO)
    points = vs.transform_points(CTO, TETRA)
    pixels = camera.project(points)
    measurement = (pixels, points[:, 2]) if three_d == "true" else pixels
    t = 0.5

    def window(n):
        """(peak of the traced memory above its start, blocks left) over n pairs of calls."""
        for _ in range(50):  # warm: the pool filled, the free lists primed
            servo.update(measurement, t)
            servo.update(measurement, t=t)
        blocks = sys.getallocatedblocks()
        tracemalloc.reset_peak()
        start = tracemalloc.get_traced_memory()[0]
        for _ in itertools.repeat(None, n):
            servo.update(measurement, t)
            servo.update(measurement, t=t)
        peak = tracemalloc.get_traced_memory()[1] - start
        return peak, sys.getallocatedblocks() - blocks - 2  # the ints blocks and start

    tracing = tracemalloc.is_tracing()
    if not tracing:
        tracemalloc.start()
    try:
        for _ in range(3):  # another thread of the test process may allocate meanwhile: retry
            (empty, _), (full, left) = window(0), window(2000)
            if full == empty and left <= 0:
                break
    finally:
        if not tracing:
            tracemalloc.stop()
    assert full == empty and left <= 0, (empty, full, left)
    assert servo.update(measurement, t).status == "ok"
    assert len({id(servo.update(measurement, t)) for _ in range(10)}) == 1  # the pooled output


def test_update_arguments_positional_keyword_and_subclass():
    camera = paper.monocular_camera()
    now = vs.transform_points(CTO, TETRA)
    measurement = (camera.project(now), now[:, 2])
    servo = vs.Servo("ibvs", camera=camera, target=TETRA)
    servo.set_desired_pose(CDTO)
    with pytest.raises(TypeError, match="at most 5 positional"):
        servo.update(measurement, 0.0, None, None, None, None)
    with pytest.raises(TypeError, match="multiple values for argument 't'"):
        servo.update(measurement, 0.0, t=0.0)
    with pytest.raises(ValueError, match="colour"):
        servo.update(measurement, colour=1)
    with pytest.raises(ValueError, match="measurement"):
        servo.update(measurement, pixels=measurement[0])
    with pytest.raises(TypeError):
        vs.Servo.update(camera, measurement)  # not a Servo

    class MyServo(vs.Servo):
        pass

    mine = MyServo("ibvs", camera=camera, target=TETRA)
    mine.set_desired_pose(CDTO)
    _outputs_equal(mine.update(measurement, t=0.1), servo.update(measurement, t=0.1))
    _outputs_equal(
        servo.update(measurement, None, None, None, None), servo.update(measurement=measurement)
    )


def test_simulate_accepts_objects_exposing_a_pose():
    camera = paper.monocular_camera()
    a = vs.simulate("ibvs", TETRA, SE3Like(CTO), SE3Like(CDTO), camera=camera, max_time=2.0)
    b = vs.simulate("ibvs", TETRA, CTO, CDTO, camera=camera, max_time=2.0)
    np.testing.assert_array_equal(a.velocity, b.velocity)


def test_a_run_stopping_at_step_zero_is_repeatable():
    """No uninitialized features in the history of a run that ends at step 0."""
    camera = paper.monocular_camera()
    cTo = vs.pose([0.3, 0, 0.5], [0, 0, 0])
    a = vs.simulate("ibvs", TETRA, cTo, CDTO, camera=camera)
    b = vs.simulate("ibvs", TETRA, cTo, CDTO, camera=camera)
    assert a.status == "left_field_of_view" and a.samples == 1
    np.testing.assert_array_equal(a.error, b.error)
    assert not a.error.any() and not a.features.any()


def table1():
    return vs.inverse(paper.TABLE1_INITIAL_oTc), vs.inverse(paper.TABLE1_DESIRED_oTc)


def max_joint_acceleration(r, dt):
    """Largest |q_ddot| of a run, from rest: the velocity before the first step is zero."""
    qdot = np.vstack([np.zeros((1, 6)), np.diff(r.q, axis=0) / dt])
    return np.abs(np.diff(qdot, axis=0) / dt).max()


def test_smooth_start_first_twist_is_zero_and_joint_accelerations_drop_table1():
    """Mansard and Chaumette 2007 on the paper's Table 1 task (gantry, IBVS)."""
    cTo, cdTo = table1()
    camera, dt = paper.monocular_camera(), 0.04
    kwargs = dict(camera=camera, robot=vs.CartesianGantry(), dt=dt, gain=0.5)
    plain = vs.simulate("ibvs", TETRA, cTo, cdTo, **kwargs)
    smooth = vs.simulate("ibvs", TETRA, cTo, cdTo, smooth_start=2.0, **kwargs)
    assert plain.status == smooth.status == "converged"
    assert np.abs(smooth.velocity[0]).max() < 1e-12 < np.abs(plain.velocity[0]).max()
    a_plain, a_smooth = max_joint_acceleration(plain, dt), max_joint_acceleration(smooth, dt)
    assert a_smooth < 0.2 * a_plain, (a_plain, a_smooth)
    # The start costs little time: the correction decays as exp(-mu t).
    assert smooth.time_to_converge < plain.time_to_converge + 2.0 / 2.0


def test_joint_space_servo_with_a_user_jacobian_of_seven_joints():
    """A 7-joint Jacobian given by the user: q_dot = -lambda (L cVe eJe)^+ e, J P = 0."""
    camera = paper.monocular_camera()
    rng = np.random.default_rng(3)
    eJe = rng.uniform(-1, 1, size=(6, 7))
    servo = vs.Servo("ibvs", camera=camera, target=TETRA)
    servo.set_desired_pose(CDTO)
    points = vs.transform_points(CTO, TETRA)
    out = servo.update((camera.project(points), points[:, 2]), eJe=eJe)
    J = out.interaction_matrix @ eJe
    np.testing.assert_allclose(
        out.qdot, -0.5 * np.linalg.pinv(J, rcond=1e-10) @ out.error, rtol=1e-8
    )
    P = servo.projector()
    assert np.linalg.matrix_rank(P, tol=1e-9) == 1 and np.abs(J @ P).max() < 1e-9
    np.testing.assert_allclose(out.twist_e, eJe @ out.qdot, atol=1e-12)
    with pytest.raises(ValueError, match="eJe"):
        servo.update((camera.project(points), points[:, 2]), eJe=np.eye(5))
    with pytest.raises(ValueError, match="q"):
        servo.update((camera.project(points), points[:, 2]), eJe=eJe, q=np.zeros(3))


def test_simulate_joint_limit_avoidance_converges_where_the_plain_task_stops():
    """Table 1 on a gantry with short x and z strokes; the classical projector is zero on 6
    joints, so the avoidance uses the norm projector (Marey and Chaumette 2010)."""
    cTo, cdTo = table1()
    lower = np.r_[-0.26, -0.5, -0.2, np.radians([-170.0] * 3)]
    upper = np.r_[0.5, 0.5, 0.5, np.radians([170.0] * 3)]
    gantry = vs.CartesianGantry(lower_limits=lower, upper_limits=upper)
    kwargs = dict(camera=paper.monocular_camera(), robot=gantry)
    assert vs.simulate("ibvs", TETRA, cTo, cdTo, **kwargs).status == "joint_limit"
    assert (
        vs.simulate("ibvs", TETRA, cTo, cdTo, joint_limit_avoidance=True, **kwargs).status
        == "joint_limit"
    )  # classical projector: zero
    avoid = vs.JointLimitAvoidance(activation=0.1, gain=4.0)
    r = vs.simulate(
        "ibvs", TETRA, cTo, cdTo, projector="norm", joint_limit_avoidance=avoid, **kwargs
    )
    assert r.status == "converged" and r.min_joint_limit_distance > 0.03
    assert repr(avoid) == "JointLimitAvoidance(activation=0.1, gain=4)"
    with pytest.raises(ValueError, match="joint_limit_avoidance"):
        vs.simulate(
            "ibvs", TETRA, cTo, cdTo, camera=paper.monocular_camera(), joint_limit_avoidance=True
        )
    with pytest.raises(ValueError, match="activation"):
        vs.JointLimitAvoidance(activation=0.7)


def test_eye_to_hand_gantry_carries_the_target_to_the_goal():
    """The camera is fixed; the gantry carries the target at eTo and ends at wTc cdTo eTo^-1."""
    eTo = vs.pose([0.0, 0.0, 0.15], [np.pi, 0.0, 0.0])
    for scheme in ("ibvs", "pbvs", "points3d"):
        r = vs.simulate(
            scheme,
            TETRA,
            CTO,
            CDTO,
            camera=paper.monocular_camera(),
            robot=vs.CartesianGantry(),
            configuration="eye_to_hand",
            eTo=eTo,
        )
        assert r.status == "converged", (scheme, r.status)
        assert np.all(r.wTc == r.wTc[0])  # the camera never moves
        expected = r.wTc[0] @ CDTO @ vs.inverse(eTo)
        np.testing.assert_allclose(r.wTe[-1], expected, atol=2e-4)
        np.testing.assert_allclose(r.wTe[0] @ eTo, r.wTc[0] @ CTO, atol=1e-12)


def test_eye_to_hand_servo_twist_of_the_end_effector():
    """Servo eye-to-hand: v_e = -eVc v, so that the relative motion is that of the law."""
    camera = paper.monocular_camera()
    bTc = vs.pose([0.2, 0.0, 1.0], [np.pi, 0.0, 0.0])
    servo = vs.Servo("ibvs", camera=camera, target=TETRA, configuration="eye_to_hand", bTc=bTc)
    servo.set_desired_pose(CDTO)
    points = vs.transform_points(CTO, TETRA)
    bTe = bTc @ CTO  # eTo = identity
    with pytest.raises(ValueError, match="bTe"):
        servo.update((camera.project(points), points[:, 2]))
    out = servo.update((camera.project(points), points[:, 2]), bTe=bTe)
    eVc = vs.twist_transform(vs.inverse(bTe) @ bTc)
    np.testing.assert_allclose(out.twist_e, -eVc @ out.twist, atol=1e-12)


def _all_finite(r):
    history = [r.t, r.cTo, r.wTc, r.pixels, r.features, r.error, r.velocity, r.condition]
    # A metric that does not apply is None (docs/conventions.md), never NaN or inf.
    return all(np.all(np.isfinite(a)) for a in history) and all(
        v is None or np.isfinite(v) for v in r.metrics.values()
    )


@pytest.mark.parametrize(
    "kwargs",
    [
        dict(gain=1e300),
        dict(gain=1e300, robot=vs.CartesianGantry(), max_time=4.0),
        dict(quantization=5e-324),
    ],
)
def test_numerical_trouble_ends_the_run_with_a_status_never_a_non_finite_value(kwargs):
    """An enormous gain or a denormal quantization step (noise beyond 1e6 px is refused)."""
    r = vs.simulate("ibvs", TETRA, CTO, CDTO, camera=paper.monocular_camera(), **kwargs)
    # A denormal quantization step leaves the pixels as they are (quantize), so that run
    # converges; the others end with a failure status.
    expected = ("converged",) if "quantization" in kwargs else ("diverged", "max_time")
    assert r.status in expected
    assert _all_finite(r)
    assert np.all(np.isfinite(r.metrics["path_length"]))


def test_servo_update_with_overflowing_measurements_is_a_status():
    camera = paper.monocular_camera()
    servo = vs.Servo("ibvs", camera=camera, target=TETRA)
    servo.set_desired_pose(CDTO)
    points = vs.transform_points(CTO, TETRA)
    huge = camera.project(points) * 1e300
    out = servo.update((huge, points[:, 2]))
    assert out.status == "non_finite" and not out.twist.any()
    assert servo.update((camera.project(points), points[:, 2])).status == "ok"


def test_a_huge_history_is_refused_up_front_with_its_size():
    """1000 points over 1e7 steps would need ~480 GB: ValueError, not MemoryError."""
    cloud = np.random.default_rng(0).uniform(-0.05, 0.05, (1000, 3))
    with pytest.raises(ValueError, match=r"max_time: .* GB"):
        vs.simulate("ibvs", cloud, CTO, CDTO, camera=paper.monocular_camera(), max_time=4e5)
    # Without history the same run is accepted (checked here on a short one); the history of a
    # long run grows as it goes: a run that converges early allocates only what it records.
    r = vs.simulate("ibvs", TETRA, CTO, CDTO, camera=paper.monocular_camera(), max_time=1e5)
    assert r.converged and r.samples == r.iterations + 1
