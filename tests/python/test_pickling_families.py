"""pickle and copy.deepcopy of the feature families, the control law, the M-estimator, POSIT and
the result structs: each round-trips exactly (also through a process pool), a copy taken after
updates gives the same s, e, L (the law: the same twist) bit for bit as the original on the same
next measurement, and a state of another version, truncated or foreign is a clear ValueError
naming the class."""

import copy
import pickle
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pytest
import visualservo as vs

CAM = vs.Camera(500.0, 500.0, 320.0, 240.0, width=640, height=480)
RIG = vs.StereoRig(CAM, 0.1)
TETRA = vs.targets.tetrahedron(0.1)
PENTAGON = np.c_[0.08 * np.cos(np.arange(5) * 1.3), 0.06 * np.sin(np.arange(5) * 1.3), np.zeros(5)]
TD = vs.pose([0.0, 0.0, 0.45], [0.0, 0.1, 0.0])
LINES_O = vs.targets.square_lines(0.2)
CIRCLES_O = vs.targets.circle_pair(0.03, 0.12, 0.3)
PCAM = vs.Camera(200.0, 200.0, 39.5, 29.5, width=80, height=60)
PLANE = vs.TexturedPlane(
    np.add.outer(np.sin(np.arange(40.0) / 3), np.cos(np.arange(50.0) / 4)), 0.8, 0.6
)


def _cTo(k):
    """The k-th pose of a short run towards TD."""
    return vs.pose([0.02 - 2e-3 * k, -0.01, 0.5 - 5e-3 * k], [0.1, 0.2 - 0.01 * k, 0.3])


def _points(points_o):
    def measure(f, k):
        f.update_from_points(vs.transform_points(_cTo(k), points_o))

    return measure


def _stereo(f, k):
    f.update(*RIG.project(vs.transform_points(_cTo(k), TETRA)))


def _pose(f, k):
    f.update(_cTo(k))


def _lines(f, k):
    f.update_from_lines(vs.transform_lines(_cTo(k), LINES_O))


def _circles(f, k):
    f.update_from_circles(vs.transform_circles(_cTo(k), CIRCLES_O))


def _photometric(f, k):
    f.update(PLANE.render(PCAM, _cTo(k)), vs.TexturedPlane.inverse_depth_plane(_cTo(k)))


def _desired_points(points_o):
    return lambda f: f.set_desired_from_points(vs.transform_points(TD, points_o))


#: name: (constructor, desired (None: in the constructor), measurement of step k)
FAMILIES = {
    "ImagePointFeatures": (
        lambda: vs.ImagePointFeatures(CAM, "mean"),
        _desired_points(TETRA),
        _points(TETRA),
    ),
    "PointsWithDepthFeatures": (
        lambda: vs.PointsWithDepthFeatures(CAM),
        _desired_points(TETRA),
        _points(TETRA),
    ),
    "Points3DFeatures": (
        lambda: vs.Points3DFeatures(CAM),
        _desired_points(TETRA),
        _points(TETRA),
    ),
    "PolarPointFeatures": (
        lambda: vs.PolarPointFeatures(CAM, "desired"),
        _desired_points(TETRA),
        _points(TETRA),
    ),
    "PointMomentFeatures": (
        lambda: vs.PointMomentFeatures(CAM),
        _desired_points(PENTAGON),
        _points(PENTAGON),
    ),
    "PartitionedIbvsFeatures": (
        lambda: vs.PartitionedIbvsFeatures(CAM),
        _desired_points(PENTAGON),
        _points(PENTAGON),
    ),
    "LineFeatures": (
        lambda: vs.LineFeatures("mean"),
        lambda f: f.set_desired_from_lines(vs.transform_lines(TD, LINES_O)),
        _lines,
    ),
    "EllipseFeatures": (
        lambda: vs.EllipseFeatures(),
        lambda f: f.set_desired_from_circles(vs.transform_circles(TD, CIRCLES_O)),
        _circles,
    ),
    "PbvsCameraPoseFeatures": (lambda: vs.PbvsCameraPoseFeatures(TD), None, _pose),
    "PbvsObjectPoseFeatures": (lambda: vs.PbvsObjectPoseFeatures(TD), None, _pose),
    "PoseFpFeatures": (lambda: vs.PoseFpFeatures(TD), None, _pose),
    "TwoAndHalfDFeatures": (lambda: vs.TwoAndHalfDFeatures(TD, [0.01, 0.02, 0.0]), None, _pose),
    "StereoDisparityFeatures": (
        lambda: vs.StereoDisparityFeatures(RIG),
        lambda f: f.set_desired(*RIG.project(vs.transform_points(TD, TETRA))),
        _stereo,
    ),
    "StereoImagePointFeatures": (
        lambda: vs.StereoImagePointFeatures(RIG, "current"),
        lambda f: f.set_desired_from_points(vs.transform_points(TD, TETRA)),
        _stereo,
    ),
    "PhotometricFeatures": (
        lambda: vs.PhotometricFeatures(PCAM, 3, "mean"),
        lambda f: f.set_desired(PLANE.render(PCAM, TD), vs.TexturedPlane.inverse_depth_plane(TD)),
        _photometric,
    ),
}


def _family(name, updates=2):
    make, desired, measure = FAMILIES[name]
    f = make()
    if desired is not None:
        desired(f)
    for k in range(updates):
        measure(f, k)
    return f


def _law(kind):
    law = vs.ControlLaw(vs.AdaptiveGain.adaptive(2.0, 0.3, 20.0), 1e-5, 1e5)
    law.set_saturation(0.2, 0.7)
    law.eTc = vs.pose([0.0, 0.0, 0.1], [0.0, 0.0, 0.3])
    law.robust = vs.RobustWeights("huber", 1.5, 1e-5)
    for k in range(2):
        _compute(law, kind, k)
    return law


def _compute(law, kind, k):
    f = _family("ImagePointFeatures", 0)
    FAMILIES["ImagePointFeatures"][2](f, k + 1)
    L, e = f.interaction_matrix, f.error
    if kind == "compute":
        return law.compute(L, e)
    if kind == "compute_weighted":
        return law.compute_weighted(L, e, np.r_[1.0, 1.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0])
    if kind == "compute_with_inverse":
        g = vs.PbvsCameraPoseFeatures(TD)
        g.update(_cTo(k))
        return law.compute_with_inverse(g.interaction_matrix_inverse, g.error)
    p = _family("PartitionedIbvsFeatures", 0)
    FAMILIES["PartitionedIbvsFeatures"][2](p, k + 1)
    return law.compute_partitioned(p.control_matrix, p.control_error)


LAW_CALLS = ["compute", "compute_weighted", "compute_with_inverse", "compute_partitioned"]


def _robust():
    r = vs.RobustWeights("tukey", 0.0, 1e-4)
    r.compute(np.array([0.1, -0.2, 0.05, 3.0, 0.0, -0.1]), np.array([1, 1, 1, 1, 0, 1]))
    return r


def _structs():
    """One instance of each result struct, from the library's own calls."""
    posit = vs.Posit(TETRA)
    estimate = posit.estimate(CAM.project(vs.transform_points(_cTo(0), TETRA)), CAM, refine=True)
    flat = vs.Posit(PENTAGON).estimate(
        CAM.project(vs.transform_points(_cTo(0), PENTAGON)), CAM, refine=True
    )
    stereo = vs.stereo_pose(TETRA, *RIG.project(vs.transform_points(_cTo(0), TETRA)), RIG)
    arm = vs.Pa10Arm([0.1, -0.2, 1.2, 0.1, 0.4, -0.3])
    law = vs.ControlLaw(0.5)
    return {
        "ControlOutput": _compute(law, "compute", 0),
        "PoseEstimate": flat,
        "PoseCandidate": flat.candidates[0] if flat.candidates else estimate.candidates[0],
        "StereoPoseEstimate": stereo,
        "InverseKinematicsResult": arm.solve_inverse_kinematics(arm.bTe, arm.home()),
        "JointVelocities": arm.joint_velocities(np.array([0.01, 0.0, 0.02, 0.1, 0.0, -0.1])),
        "JointLimits": arm.limits,
        "StepResult": arm.step(np.full(6, 5.0), 1.0),
        "PhotometricResult": vs.simulate_photometric(
            PCAM, PLANE, vs.pose([0.01, 0.0, 0.5], [0, 0, 0.02]), TD, max_iterations=5
        ),
    }


def _samples():
    out = {name: _family(name) for name in FAMILIES}
    out["ControlLaw"] = _law("compute_weighted")
    out["RobustWeights"] = _robust()
    out["Posit"] = vs.Posit(TETRA)
    out.update(_structs())
    return out


SAMPLE_NAMES = [
    *FAMILIES,
    "ControlLaw",
    "RobustWeights",
    "Posit",
    "ControlOutput",
    "PoseEstimate",
    "PoseCandidate",
    "StereoPoseEstimate",
    "InverseKinematicsResult",
    "JointVelocities",
    "JointLimits",
    "StepResult",
    "PhotometricResult",
]


def _public_values(v):
    out = {}
    for attr in dir(v):
        if attr.startswith("_"):
            continue
        x = getattr(v, attr)
        if callable(x):
            continue
        out[attr] = x
    return out


def _same(a, b, name):
    assert type(a) is type(b), name
    assert pickle.dumps(a) == pickle.dumps(b), name
    assert repr(a) == repr(b), name
    va, vb = _public_values(a), _public_values(b)
    assert va.keys() == vb.keys()
    for attr, x in va.items():
        y = vb[attr]
        if isinstance(x, np.ndarray):
            np.testing.assert_array_equal(x, y, err_msg=f"{name}.{attr}")
        elif isinstance(x, (float, int, str, bool, type(None))):
            assert x == y or (x != x and y != y), f"{name}.{attr}: {x!r} != {y!r}"
        elif isinstance(x, (list, tuple)):
            assert repr(x) == repr(y), f"{name}.{attr}"


def test_every_sample_is_built():
    assert sorted(_samples()) == sorted(SAMPLE_NAMES)


@pytest.mark.parametrize("name", SAMPLE_NAMES)
def test_pickle_and_deepcopy_round_trip_exactly(name):
    value = _samples()[name]
    for back in (pickle.loads(pickle.dumps(value)), copy.deepcopy(value), copy.copy(value)):
        assert back is not value
        _same(value, back, name)


@pytest.mark.parametrize("name", list(FAMILIES))
@pytest.mark.parametrize("updates", [0, 2])
def test_a_family_continues_bit_for_bit(name, updates):
    f = _family(name, updates)
    assert f.has_value == (updates > 0) and f.has_desired
    copies = [pickle.loads(pickle.dumps(f)), copy.deepcopy(f)]
    for c in copies:
        for attr in ("value", "desired", "error", "interaction_matrix"):
            np.testing.assert_array_equal(getattr(c, attr), getattr(f, attr), err_msg=attr)
    measure = FAMILIES[name][2]
    for k in (updates, updates + 1):
        measure(f, k)
        for c in copies:
            measure(c, k)
            for attr in ("value", "error", "interaction_matrix"):
                np.testing.assert_array_equal(getattr(c, attr), getattr(f, attr), err_msg=attr)


def test_a_family_before_its_desired_value_travels_too():
    f = vs.ImagePointFeatures(CAM, "desired")
    back = pickle.loads(pickle.dumps(f))
    assert not back.has_desired and repr(back) == repr(f)
    for g in (f, back):
        FAMILIES["ImagePointFeatures"][1](g)
        FAMILIES["ImagePointFeatures"][2](g, 0)
    np.testing.assert_array_equal(back.interaction_matrix, f.interaction_matrix)


def test_a_failed_update_is_not_replayed():
    f = _family("ImagePointFeatures", 1)
    with pytest.raises(ValueError):
        f.update_from_points(np.full((4, 3), np.nan))
    back = pickle.loads(pickle.dumps(f))
    assert back.has_value == f.has_value
    np.testing.assert_array_equal(back.value, f.value)


@pytest.mark.parametrize("kind", LAW_CALLS)
def test_a_control_law_continues_bit_for_bit(kind):
    law = _law(kind)
    copies = [pickle.loads(pickle.dumps(law)), copy.deepcopy(law)]
    for c in copies:
        assert repr(c) == repr(law)
        np.testing.assert_array_equal(c.singular_values, law.singular_values)
        np.testing.assert_array_equal(c.weights, law.weights)
        np.testing.assert_array_equal(c.eTc, law.eTc)
        assert c.gain == law.gain and c.max_linear_speed == 0.2
    for k in (2, 3):
        out = _compute(law, kind, k)
        for c in copies:
            o = _compute(c, kind, k)
            np.testing.assert_array_equal(o.twist, out.twist)
            np.testing.assert_array_equal(o.twist_e, out.twist_e)
            assert repr(o) == repr(out)
            np.testing.assert_array_equal(c.weights, law.weights)


def test_the_estimators_continue_bit_for_bit():
    r = _robust()
    back = pickle.loads(pickle.dumps(r))
    assert back.scale == r.scale and back.median == r.median
    residuals = np.array([0.3, -0.1, 0.0, 2.0])
    np.testing.assert_array_equal(back.compute(residuals), r.compute(residuals))
    for points in (TETRA, PENTAGON):
        posit = vs.Posit(points)
        back = pickle.loads(pickle.dumps(posit))
        assert back.kind == posit.kind
        pixels = CAM.project(vs.transform_points(_cTo(1), points))
        np.testing.assert_array_equal(
            back.estimate(pixels, CAM, refine=True).cTo,
            posit.estimate(pixels, CAM, refine=True).cTo,
        )


def _round_trip(value):
    return value


def _continue(f_and_name):
    f, name = f_and_name
    FAMILIES[name][2](f, 5)
    return f.interaction_matrix, f


def test_values_travel_through_a_process_pool():
    samples = _samples()
    sent = {
        n: samples[n]
        for n in (
            "ImagePointFeatures",
            "LineFeatures",
            "ControlLaw",
            "PoseEstimate",
            "JointVelocities",
            "Posit",
        )
    }
    families = [(_family(n), n) for n in ("PhotometricFeatures", "StereoImagePointFeatures")]
    with ProcessPoolExecutor(max_workers=1) as pool:
        back = list(pool.map(_round_trip, sent.values()))
        continued = list(pool.map(_continue, families))
    for (name, value), b in zip(sent.items(), back):
        _same(value, b, name)
    for (f, name), (L, returned) in zip(families, continued):
        FAMILIES[name][2](f, 5)
        np.testing.assert_array_equal(L, f.interaction_matrix)
        _same(f, returned, name)


@pytest.mark.parametrize("name", SAMPLE_NAMES)
def test_a_state_of_another_version_or_damaged_is_a_clear_value_error(name):
    value = _samples()[name]
    rebuild, args = value.__reduce_ex__(2)[:2]
    if rebuild is vs._core._replay:  # rebuilt from its constructor's arguments and its calls
        label, state = args
        assert label == name and state[0] == 1
        ctor, settings, desired, update = state[1]
        bad_payloads = [
            state[1][:-1],  # truncated
            (ctor[:-1], settings, desired, update),
            (ctor, settings, ("__init__", ()), update),  # a call it does not replay
            (ctor, settings, desired, ("update", ("garbage",))),
            "garbage",
        ]
        with pytest.raises(ValueError, match=f"{name}: cannot unpickle a state of version 99"):
            rebuild(name, (99, state[1]))
        for bad in bad_payloads:
            with pytest.raises(ValueError, match=f"{name}: cannot unpickle this state"):
                rebuild(name, (1, bad))
        with pytest.raises(ValueError, match="Camera: cannot unpickle this state"):
            rebuild("Camera", state)
        return
    cls = type(value)
    state = value.__getstate__()
    assert state[0] == 1
    with pytest.raises(ValueError, match=f"{name}: cannot unpickle a state of version 99"):
        cls.__new__(cls).__setstate__((99, state[1]))
    for bad in ("garbage", state[1][:-1], tuple("x" for _ in state[1])):
        with pytest.raises(ValueError, match=f"{name}: cannot unpickle this state"):
            cls.__new__(cls).__setstate__((1, bad))
    if name == "JointLimits":  # read back through the constructor's checks
        lower, upper, velocity = state[1]
        with pytest.raises(ValueError, match="JointLimits: cannot unpickle this state: .*upper"):
            cls.__new__(cls).__setstate__((1, (upper, lower, velocity)))
    if name == "StepResult":
        with pytest.raises(ValueError, match="StepResult: cannot unpickle this state: .*joint"):
            cls.__new__(cls).__setstate__((1, (state[1][0], 9, *state[1][2:])))


class NamedImagePoints(vs.ImagePointFeatures):
    """A Python subclass of a family with state of its own."""

    def __init__(self, camera, label):
        super().__init__(camera, "current")
        self.label = label


def test_a_python_subclass_of_a_family_keeps_its_class_and_its_attributes():
    f = NamedImagePoints(CAM, ["a", 1])
    FAMILIES["ImagePointFeatures"][1](f)
    FAMILIES["ImagePointFeatures"][2](f, 0)
    for back in (pickle.loads(pickle.dumps(f)), copy.deepcopy(f), copy.copy(f)):
        assert type(back) is NamedImagePoints and back.label == ["a", 1]
        np.testing.assert_array_equal(back.interaction_matrix, f.interaction_matrix)
        FAMILIES["ImagePointFeatures"][2](back, 1)
    assert copy.deepcopy(f).label is not f.label and copy.copy(f).label is f.label
    with pytest.raises(ValueError, match="ImagePointFeatures: cannot unpickle this state: not a"):
        vs._core._replay("ImagePointFeatures", f.__reduce__()[1][1], vs.LineFeatures)
