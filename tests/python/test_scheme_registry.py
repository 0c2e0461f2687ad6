"""The scheme registry (visualservo.schemes): one table whose traits every list of the package
reads, checked against what simulate and Servo actually accept; every scheme in the benchmark
and in a campaign."""

import inspect
import pydoc

import pytest
import visualservo as vs
from visualservo import campaign as C
from visualservo import tasks as benchmarks
from visualservo.imaging import track

SCHEMES = vs.schemes()
SIMULATED = [t for t in SCHEMES if t.simulated]


def test_the_registry_lists_each_scheme_once_with_its_measurement():
    names = [t.name for t in SCHEMES]
    assert len(names) == len(set(names)) == 15
    for t in SCHEMES:
        assert vs.scheme(t.name) == t
        assert t.monocular or t.stereo
        assert (t.measurement == "pose") == t.pose
        assert t.measurement in ("pixels_and_depths", "stereo_pixels", "pose", "image_and_pose")
        assert (t.measurement == "stereo_pixels") == (t.stereo and not t.monocular)
        assert t.summary and repr(t).startswith(f"SchemeTraits(name='{t.name}'")
    with pytest.raises(ValueError, match="scheme: unknown scheme 'nope'; valid: 'ibvs'"):
        vs.scheme("nope")


def _task():
    target = vs.targets.tetrahedron(0.1)
    cTo = vs.pose([0.01, -0.01, 0.6], [0.05, -0.04, 0.1])
    cdTo = vs.pose([-0.01, 0.01, 0.55], [-0.03, 0.04, -0.05])
    camera = vs.Camera(800.0, 800.0, 320.0, 240.0, width=640, height=480)
    return target, cTo, cdTo, camera, vs.StereoRig(camera, 0.12)


@pytest.mark.parametrize("traits", SCHEMES, ids=lambda t: t.name)
def test_simulate_accepts_exactly_the_simulated_schemes_with_the_sensor_of_their_traits(traits):
    target, cTo, cdTo, camera, rig = _task()
    short = dict(dt=0.04, max_time=0.2, record_history=False)
    if not traits.simulated:
        with pytest.raises(ValueError, match="scheme"):
            vs.simulate(traits.name, target, cTo, cdTo, camera=camera, **short)
        return
    if traits.monocular:
        r = vs.simulate(traits.name, target, cTo, cdTo, camera=camera, **short)
        assert r.iterations == 5 and r.status == "max_time"
    else:
        with pytest.raises(ValueError, match="rig"):
            vs.simulate(traits.name, target, cTo, cdTo, camera=camera, **short)
    if traits.stereo:
        r = vs.simulate(traits.name, target, cTo, cdTo, rig=rig, **short)
        assert r.iterations == 5 and r.status == "max_time"
    elif traits.measurement == "pixels_and_depths":
        with pytest.raises(ValueError, match="camera"):
            vs.simulate(traits.name, target, cTo, cdTo, rig=rig, **short)
    if traits.interaction:
        sensor = {"camera": camera} if traits.monocular else {"rig": rig}
        r = vs.simulate(traits.name, target, cTo, cdTo, interaction="mean", **sensor, **short)
        assert r.status == "max_time"


def test_the_classic_suite_and_parse_scheme_read_the_registry():
    assert benchmarks.core_scheme_names() == tuple(t.name for t in SIMULATED)
    for t in SIMULATED:
        assert benchmarks.parse_scheme(t.name) == (t.name, {})
        if t.interaction:
            assert benchmarks.parse_scheme(t.name + ":desired") == (
                t.name,
                {"interaction": "desired"},
            )
        else:
            with pytest.raises(ValueError, match="scheme: .* take ':current'"):
                benchmarks.parse_scheme(t.name + ":desired")
    with pytest.raises(ValueError, match="unknown scheme 'photometric'"):
        benchmarks.parse_scheme("photometric")


def test_every_simulated_scheme_runs_in_the_benchmark():
    task = benchmarks.get_task("table1")
    names = benchmarks.core_scheme_names()
    rows = benchmarks.run(schemes=names, tasks=[task], platforms=["free"], max_time=0.4)
    assert [r["scheme"] for r in rows] == list(names)
    for r in rows:
        # A run that starts (no invalid setup) and follows the law for 10 steps at 25 Hz.
        assert r["status"] in ("max_time", "converged"), (r["scheme"], r.get("error"))


def test_every_simulated_scheme_runs_in_a_campaign():
    spec = {
        "campaign": {
            "name": "every_scheme",
            "seed": 3,
            "seeds": 1,
            "chunk_size": 8,
            "schemes": list(benchmarks.core_scheme_names()),
        },
        "options": {"max_time": 0.4},
        "tasks": {"t1": {"kind": "benchmark", "benchmark": "table1"}},
        "perturbations": {"none": {"kind": "pixel_noise", "levels": [0.0]}},
    }
    campaign = C.Campaign(spec)
    frame = C.run_campaign(campaign, progress=False, workers=1)
    assert list(frame["scheme"]) == [t.name for t in SIMULATED]
    assert set(frame["status"]) <= {"max_time", "converged"}, frame[["scheme", "status"]]


def test_track_and_the_image_loop_take_the_registry_schemes():
    monocular = track._monocular()
    expected = [
        t.name for t in SCHEMES if t.monocular and t.measurement in ("pixels_and_depths", "pose")
    ]
    assert list(monocular) == expected
    assert "2.5d" in monocular and "polar" in monocular and "photometric" not in monocular
    target, cTo, cdTo, camera, _ = _task()
    with pytest.raises(ValueError, match="scheme: 'photometric' does not sense target points"):
        vs.simulate("photometric", target, cTo, cdTo, camera=camera, sensing="image")


def test_the_docstrings_list_every_scheme_and_speak_python():
    simulate_doc = vs.simulate.__doc__
    servo_doc = vs.Servo.__doc__
    for t in SCHEMES:
        assert f"'{t.name}'" in servo_doc
        assert (f"'{t.name}':" in simulate_doc) == t.simulated
    text = pydoc.render_doc(vs.Servo, renderer=pydoc.plaintext)
    assert "::k" not in text
    assert "three_d='estimated'" in text and "configuration='eye_to_hand'" in text
    assert inspect.getdoc(vs.schemes)
