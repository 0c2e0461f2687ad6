"""The options' field lists: one list per options struct gives the keywords, their defaults and
docs, the signatures and the reprs of simulate, simulate_many, ServoSimulation and Servo."""

import inspect
import math
import pickle
import re
from pathlib import Path

import numpy as np
import pytest
import visualservo as vs

CAMERA = vs.Camera(500.0, 500.0, 320.0, 240.0, width=640, height=480)
TETRA = vs.targets.tetrahedron(0.1)
CTO = vs.pose([0.02, -0.01, 0.55], [0.1, -0.15, 0.3])
CDTO = vs.pose([-0.03, 0.02, 0.45], [-0.05, 0.1, -0.1])
STUBS = Path(__file__).absolute().parents[2] / "python" / "visualservo" / "_core" / "__init__.pyi"

SERVO_FIELDS = vs.ServoOptions.fields()
SIMULATION_FIELDS = vs.SimulationOptions.fields()


def _same(a, b):
    return a == b or (isinstance(a, float) and isinstance(b, float) and math.isnan(a) and b != b)


def test_the_simulation_options_hold_the_servo_options_once():
    servo = [name for name, _, _ in SERVO_FIELDS]
    simulation = [name for name, _, _ in SIMULATION_FIELDS]
    assert simulation[: len(servo)] == servo  # composed: the servo's fields, then its own
    assert len(set(simulation)) == len(simulation)
    assert SIMULATION_FIELDS[: len(servo)] == SERVO_FIELDS
    for name, default, doc in SIMULATION_FIELDS:
        assert re.fullmatch(r"[a-z][a-z0-9_]*", name)
        assert doc and doc.endswith("."), name
        assert default is not None, name


@pytest.mark.parametrize(
    "call, fields",
    [
        (vs.simulate, SIMULATION_FIELDS),
        (vs.simulate_many, SIMULATION_FIELDS),
        (vs.ServoSimulation, SIMULATION_FIELDS),
        (vs.Servo, SERVO_FIELDS),
        (vs.ServoOptions, SERVO_FIELDS),
        (vs.SimulationOptions, SIMULATION_FIELDS),
    ],
    ids=lambda x: getattr(x, "__name__", ""),
)
def test_signatures_show_every_keyword_with_the_field_lists_default(call, fields):
    parameters = inspect.signature(call).parameters
    kinds = {p.kind for p in parameters.values()}
    assert (
        inspect.Parameter.VAR_KEYWORD not in kinds and inspect.Parameter.VAR_POSITIONAL not in kinds
    )
    for name, default, _ in fields:
        assert name in parameters, name
        p = parameters[name]
        assert p.kind is inspect.Parameter.KEYWORD_ONLY, name
        expected = False if (call is vs.simulate_many and name == "record_history") else default
        assert _same(p.default, expected), (name, p.default, expected)


def test_the_stubs_show_the_same_keywords_and_defaults():
    stubs = STUBS.read_text()

    def block(header):
        start = stubs.index(header)
        return stubs[start : stubs.index(") ->", start)]

    for header, fields in [
        ("def simulate(", SIMULATION_FIELDS),
        ("def simulate_many(", SIMULATION_FIELDS),
        ("class ServoSimulation:", SIMULATION_FIELDS),
        ("class Servo:", SERVO_FIELDS),
    ]:
        text = block(header) if header.startswith("def") else None
        if text is None:
            start = stubs.index(header)
            text = stubs[start : stubs.index(") -> None", stubs.index("def __init__", start))]
        assert "**kwargs" not in text, header
        for name, default, _ in fields:
            match = re.search(rf"\b{name}: [^=\n]+= ([^\n]+?),?\n", text)
            assert match, (header, name)
            if isinstance(default, float) and math.isinf(default):
                assert match.group(1) in ("...", "math.inf"), (header, name)
            elif not (header == "def simulate_many(" and name == "record_history"):
                assert match.group(1) == repr(default).replace("'", '"'), (header, name)


def _shown(default):
    return repr(default) if isinstance(default, str) else str(default)


def test_the_docstrings_document_every_field_with_its_default():
    for call, fields in [(vs.simulate, SIMULATION_FIELDS), (vs.Servo, SERVO_FIELDS)]:
        for name, default, _ in fields:
            assert re.search(
                rf"^{name} : .*default {re.escape(_shown(default))}$", call.__doc__, re.M
            ), (
                call.__name__,
                name,
            )


def test_giving_every_default_explicitly_changes_nothing():
    defaults = {name: default for name, default, _ in SIMULATION_FIELDS}
    a = vs.simulate("ibvs", TETRA, CTO, CDTO, camera=CAMERA, max_time=4.0)
    b = vs.simulate("ibvs", TETRA, CTO, CDTO, camera=CAMERA, **{**defaults, "max_time": 4.0})
    assert a.status == b.status and a.iterations == b.iterations
    np.testing.assert_array_equal(a.cTo, b.cTo)
    np.testing.assert_array_equal(a.velocity, b.velocity)


def test_a_servo_loop_with_the_options_of_a_run_reproduces_it_exactly():
    """The Servo keywords of a run's options (its ServoOptions part) drive a hand-written loop
    to the same twists as the run: the composed options reach the controller unchanged."""
    keywords = dict(gain=(1.2, 0.3, 20.0), max_linear_speed=0.05, condition_limit=1e5)
    sim = vs.ServoSimulation("ibvs", TETRA, CTO, CDTO, camera=CAMERA, dt=0.04, **keywords)
    options = sim.options
    servo_keywords = {name: getattr(options, name) for name, _, _ in SERVO_FIELDS}
    servo = vs.Servo("ibvs", camera=CAMERA, target=TETRA, **servo_keywords)
    assert servo.options.max_linear_speed == 0.05
    servo.set_desired_pose(CDTO)
    for _ in range(20):
        p = vs.transform_points(sim.cTo, TETRA)
        out = servo.update((CAMERA.project(p), p[:, 2]))
        sim.step()
        np.testing.assert_allclose(out.twist, sim.twist, rtol=0, atol=1e-12)
    assert out.saturation_scale < 1.0  # the saturation of the run's options acted


@pytest.mark.parametrize("name", [n for n, d, _ in SIMULATION_FIELDS if isinstance(d, float)])
def test_every_number_field_refuses_nan_naming_itself(name):
    with pytest.raises(ValueError, match=name):
        vs.SimulationOptions(**{name: math.nan})
    with pytest.raises(ValueError, match=name):
        vs.simulate("ibvs", TETRA, CTO, CDTO, camera=CAMERA, **{name: math.nan})
    if name in {n for n, _, _ in SERVO_FIELDS}:
        with pytest.raises(ValueError, match=name):
            vs.Servo("ibvs", camera=CAMERA, **{name: math.nan})


def test_options_values_reprs_and_pickles():
    o = vs.SimulationOptions("pbvs", gain=0.7, dt=0.02, three_d="estimated", seed=5)
    assert (o.scheme, o.gain, o.dt, o.three_d, o.seed) == ("pbvs", 0.7, 0.02, "estimated", 5)
    assert repr(o).startswith("SimulationOptions(scheme='pbvs', gain=0.7,")
    for name, default, _ in SIMULATION_FIELDS:
        assert f"{name}=" in repr(o)
        if name not in ("gain", "dt", "three_d", "seed"):
            assert _same(getattr(o, name), default), name
    back = pickle.loads(pickle.dumps(o))
    assert repr(back) == repr(o)
    with pytest.raises(ValueError, match="bogus"):
        vs.ServoOptions(bogus=1)
    with pytest.raises(ValueError, match="scheme"):
        vs.ServoOptions("no_such_scheme")
    with pytest.raises(TypeError, match="interaction"):
        vs.ServoOptions(interaction=3)


@pytest.mark.parametrize(
    "options",
    [
        vs.ServoOptions(),
        vs.SimulationOptions(),
        vs.ServoOptions(
            "pbvs",
            gain=(2.0, 0.3, 20.0),
            max_linear_speed=0.1 / 3.0,
            joint_limit_avoidance=vs.JointLimitAvoidance(0.15, 1.0 / 3.0),
        ),
        vs.SimulationOptions("ibvs_depth", gain=0.1 + 0.2, max_angular_speed=math.inf, seed=7),
    ],
)
def test_an_options_repr_evaluates_to_equal_options(options):
    text = repr(options)
    assert "=inf" not in text  # a bare inf is not a Python expression
    back = eval(text, dict(vars(vs)))
    assert type(back) is type(options) and back == options and repr(back) == text
    if options.max_linear_speed == math.inf:
        assert "max_linear_speed=float('inf')" in text


def test_unknown_keywords_are_refused_with_the_list_of_valid_ones():
    with pytest.raises(ValueError, match="bogus.*valid: .*gain.*dt"):
        vs.simulate("ibvs", TETRA, CTO, CDTO, camera=CAMERA, bogus=1)
    with pytest.raises(ValueError, match="bogus.*valid: .*camera.*gain"):
        vs.Servo("ibvs", camera=CAMERA, bogus=1)


def test_defaults_agree_across_simulate_servo_the_image_loop_and_the_campaign():
    from visualservo.campaign import _spec
    from visualservo.imaging import simulate_images

    fields = {name: default for name, default, _ in SIMULATION_FIELDS}
    simulate = inspect.signature(vs.simulate).parameters
    servo = inspect.signature(vs.Servo).parameters
    for name, default in fields.items():
        assert _same(simulate[name].default, default), name
    for name, _, _ in SERVO_FIELDS:
        assert _same(servo[name].default, fields[name]), name
    # The image loop: the field list's defaults, but image sensing estimates the 3D data.
    image = inspect.signature(simulate_images).parameters
    shared = [n for n in image if n in fields]
    assert {"gain", "dt", "max_time", "interaction", "seed", "max_linear_speed"} <= set(shared)
    for name in shared:
        expected = {"three_d": "estimated", "refine_pose": True}.get(name, fields[name])
        assert _same(image[name].default, expected), name
    # The campaign's [options] keys: every field but those the campaign sets, and noise_px.
    owned = {"seed", "record_history", "configuration"}
    assert set(_spec._OPTION_KEYS) == (set(fields) - owned) | {"noise_px"}
