"""Bad-input matrix over the Python-level public API outside ``_core``.

The same promise and the same derived bad values as ``test_bad_inputs.py`` (whose machinery this
module reuses): ``visualservo.imaging`` (render, Renderer, DotTarget, MarkerTarget, DotTracker,
MarkerDetector, detect_blobs, as_gray, dot_outline_centroids), ``visualservo.homography``,
``visualservo.photometric``, ``visualservo.campaign``'s statistics and spec loading, and
``visualservo.plotting``. Each call replaces one argument by a bad value and must raise
ValueError/TypeError naming the argument, or return finite numbers only.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest
import visualservo as vs
from test_bad_inputs import CAM, CDTO, CTO, PIXD, TET, Entry, cases, fn, method, non_finite_parts
from test_bad_inputs import test_bad_input as _check
from test_campaign import small_spec as _spec
from visualservo import campaign, homography, imaging, photometric, plotting

# A small camera keeps rendering fast; the dots are the tetrahedron's vertices.
SCAM = vs.Camera(300.0, 300.0, 79.5, 59.5, width=160, height=120)
DOTS = imaging.DotTarget(TET, 0.01)
MARKER = imaging.MarkerTarget("DICT_4X4_50", 3, 0.08)
IMG = imaging.render(SCAM, CTO, DOTS)
MARKER_IMG = imaging.render(SCAM, CTO, MARKER)
SPIX = SCAM.project(vs.transform_points(CTO, TET))
SQUARE = vs.targets.square(0.1)
SQ_PIX = CAM.project(vs.transform_points(CTO, SQUARE))
SQ_PIXD = CAM.project(vs.transform_points(CDTO, SQUARE))
RESULT = vs.simulate("ibvs", TET, CTO, CDTO, camera=CAM, max_time=0.2)


def _tracker():
    return imaging.DotTracker(SCAM, TET, initial_pixels=SPIX)


def _tracking():
    """A tracker that has the dots (the next frame's failures are losses of a track)."""
    tracker = _tracker()
    assert tracker.track(IMG).valid
    return tracker


# Failing detections: a dot gone (3 of the 4 drawn), no marker in the image.
IMG_THREE = imaging.render(SCAM, CTO, imaging.DotTarget(TET[:3], 0.01))


ENTRIES: list[Entry] = [
    # imaging
    fn(
        "imaging.DotTarget",
        imaging.DotTarget,
        points=TET,
        radius=0.01,
        shape="sphere",
        normals=np.array([0.0, 0.0, -1.0]),
        intensity=20,
    ),
    fn(
        "imaging.MarkerTarget",
        imaging.MarkerTarget,
        dictionary="DICT_4X4_50",
        marker_id=3,
        side=0.08,
        margin=0.25,
    ),
    fn("imaging.render[dots]", imaging.render, camera=SCAM, cTo=CTO, target=DOTS),
    fn("imaging.render[marker]", imaging.render, camera=SCAM, cTo=CTO, target=MARKER),
    fn(
        "imaging.render_stereo",
        imaging.render_stereo,
        rig=vs.StereoRig(SCAM, 0.1),
        cTo=CTO,
        target=DOTS,
    ),
    method(
        "imaging.Renderer.render",
        lambda: imaging.Renderer(SCAM),
        "render",
        cTo=CTO,
        target=DOTS,
        background=200.0,
        channels=1,
        blur=0.5,
        noise=1.0,
        gradient=np.array([0.1, -0.1]),
        clutter=2,
        seed=3,
    ),
    fn("imaging.Renderer", imaging.Renderer, camera=SCAM),
    fn(
        "imaging.dot_outline_centroids",
        imaging.dot_outline_centroids,
        camera=SCAM,
        cTo=CTO,
        target=DOTS,
    ),
    fn(
        "imaging.detect_blobs",
        imaging.detect_blobs,
        image=IMG,
        polarity="dark",
        threshold=120.0,
        min_area=4,
        max_area=500,
    ),
    Entry(  # its argument `name` is the name reported in its errors
        "imaging.as_gray",
        lambda _obj, **kw: imaging.as_gray(**kw),
        {"image": IMG, "name": "image", "camera": SCAM},
        fixed=("name",),
    ),
    Entry(
        "imaging.aruco_dictionary",
        lambda _obj, **kw: imaging.aruco_dictionary(**kw),
        {"name": "DICT_4X4_50"},
    ),
    fn(
        "imaging.DotTracker",
        imaging.DotTracker,
        camera=SCAM,
        model_points=TET,
        initial_pixels=SPIX,
        prior_cTo=CTO,
        polarity="dark",
        threshold=120.0,
        min_area=4,
        max_area=500,
        gate=5.0,
        max_reprojection=2.0,
    ),
    method("imaging.DotTracker.track", _tracker, "track", image=IMG),
    method("imaging.DotTracker.track[lost dot]", _tracking, "track", image=IMG_THREE),
    method("imaging.DotTracker.reset", _tracker, "reset", initial_pixels=SPIX),
    fn(
        "imaging.MarkerDetector",
        imaging.MarkerDetector,
        dictionary="DICT_4X4_50",
        marker_id=3,
        side=0.08,
        camera=SCAM,
        refinement="edges",
    ),
    method(
        "imaging.MarkerDetector.detect",
        lambda: imaging.MarkerDetector("DICT_4X4_50", 3, 0.08, camera=SCAM),
        "detect",
        image=MARKER_IMG,
    ),
    method(
        "imaging.MarkerDetector.detect[not found]",
        lambda: imaging.MarkerDetector("DICT_4X4_50", 3, 0.08, camera=SCAM),
        "detect",
        image=IMG,
    ),
    # homography
    fn(
        "homography.two_and_half_d_terms",
        homography.two_and_half_d_terms,
        pixels=SQ_PIX,
        desired_pixels=SQ_PIXD,
        camera=CAM,
        reference=0,
        normal_hint=np.array([0.0, 0.0, 1.0]),
    ),
    # photometric
    fn("photometric.smooth_texture", photometric.smooth_texture, shape=(30, 40), seed=1, blur=2.0),
    fn("photometric.plane", photometric.plane, seed=1),
    fn(
        "photometric.displaced",
        photometric.displaced,
        cdTo=CDTO,
        translation=np.array([0.01, 0.0, 0.0]),
        rotation=np.array([0.0, 0.0, 0.05]),
    ),
    # campaign statistics
    fn("campaign.wilson_interval", campaign.wilson_interval, successes=7, n=10, z=1.96),
    # Missing and non-finite values are left out (documented); with none left the result is
    # (None, None, None): absent, never inf.
    Entry(
        "campaign.bootstrap_median",
        lambda _obj, **kw: campaign.bootstrap_median(**kw),
        {"values": np.array([1.0, 2.0, 3.5, 4.0]), "resamples": 50, "level": 0.9, "seed": 1},
        nan_ok=("values",),
        inf_ok=("values",),
    ),
]


def _plot(f):
    def call(**kw):
        fig, ax = plt.subplots()
        try:
            f(ax=ax, **kw)
        finally:
            plt.close(fig)

    return call


ENTRIES += [
    fn(
        "plotting.plot_image_trajectories",
        _plot(plotting.plot_image_trajectories),
        result=RESULT,
        image_size=(640, 480),
        desired=PIXD,
    ),
    fn(
        "plotting.plot_pixel_errors", _plot(plotting.plot_pixel_errors), result=RESULT, desired=PIXD
    ),
    fn("plotting.plot_feature_errors", _plot(plotting.plot_feature_errors), result=RESULT),
    fn("plotting.plot_velocity", _plot(plotting.plot_velocity), result=RESULT),
]


@pytest.mark.parametrize(("entry", "arg", "bad"), list(cases(ENTRIES)))
def test_bad_python_input(entry: Entry, arg, bad):
    _check(entry, arg, bad)


def test_every_public_python_name_is_covered():
    listed = {e.name.split("[")[0] for e in ENTRIES}
    listed |= {n.rsplit(".", 1)[0] for n in listed}
    # Covered by their own tests: whole runs, video files, figures of a campaign, data classes.
    elsewhere = {
        "imaging.simulate_images",  # simulate(sensing="image"): tests/python/test_image_servo.py
        "imaging.track_video",  # tests/python/test_track.py
        "imaging.parse_target",  # tests/python/test_track.py
        "imaging.dictionary_names",  # no arguments
        "imaging.DotDetection",  # result types
        "imaging.MarkerDetection",
        "imaging.ImageSimulationResult",
        "photometric.camera",  # no arguments
        "photometric.desired_pose",
        "photometric.convergence_domain",  # runs of simulate_photometric (covered in the matrix)
        "campaign.Campaign",  # specs: test_campaign.py's spec validation
        "campaign.load_spec",
        "campaign.run_campaign",
        "campaign.run_chunk",
        "campaign.summarize",
        "campaign.plot",
        "campaign.write_report",
        "plotting.plot_camera_trajectories",
        "plotting.plot_joint_positions",
        "plotting.set_equal_aspect_3d",
        "plotting.animate",  # tests/python/test_animate.py
    }
    missing = set()
    for mod in (imaging, homography, photometric, campaign, plotting):
        short = mod.__name__.split(".")[-1]
        names = getattr(mod, "__all__", None) or [
            n
            for n in dir(mod)
            if not n.startswith("_") and getattr(getattr(mod, n), "__module__", "") == mod.__name__
        ]
        for n in names:
            obj = getattr(mod, n)
            if not callable(obj) or not getattr(obj, "__module__", "").startswith("visualservo"):
                continue
            full = f"{short}.{n}"
            if full not in listed and full not in elsewhere:
                missing.add(full)
    assert not missing, f"add an Entry for: {sorted(missing)}"


# ---------------------------------------------------------------------------------------------
# Campaign specs: every leaf of a valid spec (test_campaign.py's small one) replaced by bad values.
# ---------------------------------------------------------------------------------------------
def _leaves(node, path=()):
    if isinstance(node, dict):
        for k, v in node.items():
            yield from _leaves(v, (*path, k))
    elif isinstance(node, list) and node and all(isinstance(v, (int, float)) for v in node):
        for i, v in enumerate(node):
            yield (*path, i), v
    else:
        yield path, node


_SPEC_BAD = [
    ("nan", float("nan")),
    ("inf", float("inf")),
    ("-inf", -float("inf")),
    ("1e300", 1e300),
    ("minus_one", -1),
    ("zero", 0),
    ("huge_int", 2**70),
    ("str", "abc"),
    ("none", None),
    ("list", [1, 2]),
    ("complex", 1j),
]


def _spec_cases():
    for path, _value in _leaves(_spec()):
        for label, bad in _SPEC_BAD:
            yield pytest.param(path, bad, id=f"{'.'.join(map(str, path))}-{label}")


@pytest.mark.parametrize(("path", "bad"), list(_spec_cases()))
def test_bad_campaign_spec(path, bad):
    spec = _spec()
    node = spec
    for k in path[:-1]:
        node = node[k]
    node[path[-1]] = bad
    key = next(str(k) for k in reversed(path) if isinstance(k, str))
    try:
        c = campaign.Campaign(spec)
    except (ValueError, TypeError) as error:
        if isinstance(error, ValueError):
            assert key in str(error), (
                f"the ValueError for {path}={bad!r} does not name {key}: {error}"
            )
        return
    # Accepted (a value in range, e.g. seed 0): the campaign is usable and its numbers finite.
    assert c.n_runs >= 0
    assert np.isfinite(float(c.n_runs))


# ---------------------------------------------------------------------------------------------
# Failing cases: every output of a detection or a run that fails is finite; what is missing is
# None or flagged (docs/conventions.md, "Missing measurements and metrics that do not apply").
# ---------------------------------------------------------------------------------------------
FAR = vs.pose([0.0, 0.0, 4.0], [0.1, -0.1, 0.2])  # the dots and the marker too small to detect


def _lost_dots():
    r = vs.simulate(
        "ibvs", TET, FAR, CDTO, camera=SCAM, sensing="image", image_target=DOTS, max_time=1.0
    )
    assert r.status == "tracking_lost" and not r.detected.any()
    assert r.metrics["time_to_converge"] is None and r.metrics["max_detection_error"] is None
    return r


def _lost_marker():
    r = vs.simulate(
        "ibvs",
        MARKER.model_points,
        FAR,
        CDTO,
        camera=SCAM,
        sensing="image",
        image_target=MARKER,
        max_time=1.0,
    )
    assert r.status == "tracking_lost" and not r.detected.any()
    return r


def _failed_detections():
    dots = _tracking().track(IMG_THREE)
    marker = imaging.MarkerDetector("DICT_4X4_50", 3, 0.08, camera=SCAM).detect(IMG)
    assert not dots.valid and dots.pixels is None and dots.areas is None
    assert not marker.valid and marker.pixels is None
    return [dots, marker]


def _short_runs():
    """Runs that end without converging (max_time, left_field_of_view), on a robot and not,
    and one already at the goal whose camera moves (straight distance 0: no path ratio)."""
    cam = vs.Camera(500.0, 500.0, 320.0, 240.0, width=640, height=480)
    short = vs.simulate("ibvs", TET, CTO, CDTO, camera=cam, max_time=0.2)
    assert short.status == "max_time"
    assert short.time_to_converge is None and short.min_joint_limit_distance is None
    # pbvs turning 150 deg about an axis parallel to the image: the target leaves the view.
    away = vs.pose([0.0, 0.0, 0.5], [0.0, 2.6, 0.0])
    lost = vs.simulate("pbvs", TET, CDTO, away, camera=cam)
    assert lost.status == "left_field_of_view" and lost.metrics["time_to_converge"] is None
    turn = vs.simulate("ibvs", TET, CDTO, vs.pose([0.0, 0.0, 0.5], [0.0, 0.0, 1.2]), camera=cam)
    assert turn.metrics["straight_distance"] == 0.0 and turn.metrics["path_ratio"] is None
    gantry = vs.simulate(
        "ibvs", TET, CTO, CDTO, camera=cam, robot=vs.CartesianGantry(), max_time=0.2
    )
    assert gantry.min_joint_limit_distance is not None and gantry.time_to_converge is None
    return [short, lost, turn, gantry, short.metrics, lost.metrics, turn.metrics, gantry.metrics]


def _many():
    """simulate_many with failures: 0.0 where a metric does not apply, has_<metric> False."""
    cam = vs.Camera(500.0, 500.0, 320.0, 240.0, width=640, height=480)
    out = vs.simulate_many("ibvs", TET, [CTO, CDTO], [CDTO], camera=cam, max_time=0.4)
    assert list(out["status"]) == ["max_time", "converged"]
    assert list(out["has_time_to_converge"]) == [False, True]
    assert out["time_to_converge"][0] == 0.0 and not out["has_min_joint_limit_distance"].any()
    return out


def _campaign_with_failures():
    """A campaign where every run of one group fails and another cannot be set up: the frame
    holds <NA> (no NaN or inf), the summary leaves the failed runs out and says how many."""
    spec = _spec(seeds=2, schemes=["ibvs"])
    spec["options"]["max_time"] = 0.2  # nothing converges
    spec["perturbations"] = {"focal": {"kind": "focal_length", "levels": [0.0]}}
    frame = campaign.run_campaign(spec, progress=False)
    assert not frame["converged"].any() and frame["time_to_converge"].isna().all()
    summary = campaign.summarize(frame, resamples=20)
    assert (summary["time_to_converge_count"] == 0).all()
    assert summary["time_to_converge_median"].isna().all()
    return [_columns(frame), _columns(summary)]


def _columns(frame) -> dict:
    """The columns of a DataFrame as numpy arrays; a nullable column as objects, <NA> as None
    (so that a NaN stored in it is still seen)."""
    return {
        c: frame[c].to_numpy(dtype=object, na_value=None)
        if str(frame[c].dtype) == "Float64"
        else frame[c].to_numpy()
        for c in frame.columns
    }


def _tables():
    """Report rows of failing runs: the scoreboard row of a run that did not converge (no
    robot: no joint figures), a sweep cell where no seed converged, the border sweep's
    infeasible cell and one whose seed left the view."""
    from visualservo import tasks as benchmarks
    from visualservo.paper import experiments
    from visualservo.paper.experiments import _border

    cam = vs.Camera(500.0, 500.0, 320.0, 240.0, width=640, height=480)
    short = vs.simulate("ibvs", TET, CTO, CDTO, camera=cam, max_time=0.2, record_history=True)
    row = benchmarks.score(short)
    assert row["time_to_converge_s"] is None and row["max_joint_excursion"] is None
    summary = experiments.summary_row("short", "ibvs", short)
    cell = experiments.sweep("object_pose", "travel_m", [0.3], seeds=(5,), schemes=["ibvs"])
    assert cell[0]["status"] == "joint_limit" and cell[0]["time_s"] is None
    border = _border.border_sweep("focal_px", [1400.0, 2000.0], seeds=(1,), schemes=["pbvs"])
    assert [r["status"] for r in border] == ["left_field_of_view", "infeasible"]
    assert border[0]["closest_px"] is None and border[0]["failed_closest_px"] < 0
    return [row, summary, cell, border, _border.first_crossing(border, "ibvs")]


FAILING = {
    "detections": _failed_detections,
    "image run, dots lost": _lost_dots,
    "image run, marker lost": _lost_marker,
    "runs that do not converge": _short_runs,
    "simulate_many with failures": _many,
    "campaign with failures": _campaign_with_failures,
    "report tables of failing runs": _tables,
}


@pytest.mark.parametrize("name", list(FAILING))
def test_failing_cases_return_finite_values(name):
    result = FAILING[name]()
    parts = non_finite_parts(result)
    if isinstance(result, imaging.ImageSimulationResult):
        parts += non_finite_parts(vars(result), "result")
    assert not parts, f"{name}: non-finite values {parts}"
