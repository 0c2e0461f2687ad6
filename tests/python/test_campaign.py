"""Campaigns (visualservo.campaign): specs, perturbations, backends, resume, statistics."""

import json
import math
import time
from pathlib import Path

import matplotlib
import numpy as np
import pandas as pd
import pytest
import visualservo as vs
from visualservo import campaign as C

matplotlib.use("Agg")

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "campaign.toml"


def small_spec(**campaign):
    head = {"name": "small", "seed": 7, "seeds": 6, "chunk_size": 4, "schemes": ["ibvs", "pbvs"]}
    head.update(campaign)
    return {
        "campaign": head,
        "options": {"max_time": 20.0, "tolerance_translation": 1e-3, "noise_px": 0.3},
        "tasks": {
            "near": {
                "kind": "random",
                "around": "table1",
                "angle_deg": [5.0, 30.0],
                "distance_m": [0.02, 0.1],
                "margin_px": 5.0,
            },
            "t1": {"kind": "benchmark", "benchmark": "table1", "robot": "gantry"},
        },
        "perturbations": {
            "focal": {"kind": "focal_length", "levels": [0.0, 0.2]},
            "pp": {"kind": "principal_point", "levels": [30.0]},
            "eTc": {"kind": "hand_eye_rotation", "levels": [3.0]},
        },
    }


def test_threads_and_a_two_process_local_cluster_give_equal_frames():
    distributed = pytest.importorskip("dask.distributed")
    campaign = C.Campaign(small_spec())
    threads = C.run_campaign(campaign, progress=False, workers=2)
    assert len(threads) == campaign.n_runs == 2 * 2 * 4 * 6
    start = time.monotonic()
    with (
        distributed.LocalCluster(
            n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0", timeout=60
        ) as cluster,
        distributed.Client(cluster, timeout=60) as client,
    ):
        dask = C.run_campaign(campaign, client=client, progress=False, chunk_size=5)
    assert time.monotonic() - start < 300  # bounded: the test cannot hang CI
    pd.testing.assert_frame_equal(threads, dask)


def test_results_do_not_depend_on_chunk_size_or_workers():
    campaign = C.Campaign(small_spec())
    a = C.run_campaign(campaign, progress=False, workers=1, chunk_size=1)
    b = C.run_campaign(campaign, progress=False, workers=2, chunk_size=100)
    pd.testing.assert_frame_equal(a, b)
    assert list(a.columns) == list(C.RESULT_COLUMNS)
    assert a["run"].tolist() == list(range(campaign.n_runs))
    # Common random numbers: a seed number starts every scheme and level at the same pose.
    near = a[a["task"] == "near"]
    per_seed = near.groupby("seed_index")["straight_distance"].nunique()
    assert (per_seed == 1).all()
    assert near["straight_distance"].nunique() == campaign.seeds


def test_a_run_equals_simulate_with_the_perturbed_model():
    campaign = C.Campaign(small_spec())
    frame = C.run_campaign(campaign, progress=False)
    task = campaign.tasks[0].base
    starts = campaign.initial_poses(0, np.arange(campaign.seeds))
    seeds = (C._keys(7, "noise", np.arange(campaign.seeds)) >> np.uint64(1)).tolist()
    cam = task.camera
    wrong = vs.Camera(
        1.2 * cam.fx, 1.2 * cam.fy, cam.cx, cam.cy, width=cam.width, height=cam.height
    )
    row = frame[
        (frame.scheme == "ibvs")
        & (frame.task == "near")
        & (frame.perturbation == "focal")
        & (frame.level == 0.2)
        & (frame.seed_index == 3)
    ].iloc[0]
    r = vs.simulate(
        "ibvs",
        task.target,
        starts[3],
        task.cdTo,
        camera=cam,
        controller_camera=wrong,
        noise=vs.PixelNoise.uniform(0.3, 0.3, seed=seeds[3]),
        max_time=20.0,
        tolerance_translation=1e-3,
        record_history=False,
    )
    assert row["status"] == r.status and row["iterations"] == r.iterations
    assert row["path_length"] == r.path_length  # bit-identical


def test_perturbation_sizes_are_the_levels():
    campaign = C.Campaign(small_spec())
    idx = np.arange(50)
    _, pp = campaign._perturbed("ibvs", campaign.tasks[0], campaign.perturbations[1], 30.0, idx)
    cam = campaign.tasks[0].base.camera
    shifts = [
        math.hypot(o["controller_camera"].cx - cam.cx, o["controller_camera"].cy - cam.cy)
        for o in pp
    ]
    np.testing.assert_allclose(shifts, 30.0, rtol=1e-12)
    _, he = campaign._perturbed("ibvs", campaign.tasks[1], campaign.perturbations[2], 3.0, idx)
    angles = [np.degrees(np.linalg.norm(vs.thetau(o["controller_eTc"][:3, :3]))) for o in he]
    np.testing.assert_allclose(angles, 3.0, rtol=1e-9)
    axes = np.array([vs.thetau(o["controller_eTc"][:3, :3]) for o in he])
    assert np.linalg.matrix_rank(axes) == 3  # random directions, not one fixed axis


def test_random_task_generator_respects_ranges_and_keeps_the_target_in_view():
    campaign = C.Campaign(small_spec())
    task = campaign.tasks[0].base
    poses = campaign.initial_poses(0, np.arange(300))
    for cTo in poses:
        dTc = task.cdTo @ vs.inverse(cTo)
        angle = np.degrees(np.linalg.norm(vs.thetau(dTc[:3, :3])))
        assert 5.0 - 1e-9 <= angle <= 30.0 + 1e-9
        assert 0.02 - 1e-12 <= np.linalg.norm(dTc[:3, 3]) <= 0.1 + 1e-12
        pixels = task.camera.project(vs.transform_points(cTo, task.target))
        assert task.camera.border_distance(pixels) >= 5.0
    # A function of the seed number alone: any subset gives the same poses.
    again = campaign.initial_poses(0, np.array([299, 7]))
    np.testing.assert_array_equal(again[0], poses[299])
    np.testing.assert_array_equal(again[1], poses[7])


def test_parquet_chunks_resume_without_recomputing(tmp_path, monkeypatch):
    campaign = C.Campaign(small_spec())
    first = C.run_campaign(campaign, tmp_path / "out", progress=False)
    files = sorted((tmp_path / "out" / "chunks").glob("runs-*.parquet"))
    assert len(files) == len(campaign.chunks())
    files[3].unlink()
    calls = []
    original = C.Campaign.run_chunk

    def counting(self, group, start, stop, threads=0):
        calls.append((group, start, stop))
        return original(self, group, start, stop, threads)

    monkeypatch.setattr(C.Campaign, "run_chunk", counting)
    again = C.run_campaign(campaign, tmp_path / "out", progress=False)
    assert len(calls) == 1
    pd.testing.assert_frame_equal(first, again)
    other = small_spec(seed=8)
    with pytest.raises(ValueError, match="^out: .* another campaign"):
        C.run_campaign(other, tmp_path / "out", progress=False)


def test_a_failed_run_is_a_row_with_its_status(monkeypatch):
    campaign = C.Campaign(small_spec(schemes=["ibvs"]))
    good = C.run_campaign(campaign, progress=False)
    original = C.Campaign.initial_poses

    def one_behind(self, t, seed_indices):
        poses = original(self, t, seed_indices)
        return [
            vs.pose([0, 0, -0.5], [0, 0, 0]) if j == 2 else p for j, p in zip(seed_indices, poses)
        ]

    monkeypatch.setattr(C.Campaign, "initial_poses", one_behind)
    frame = C.run_campaign(campaign, progress=False)
    bad = frame["seed_index"] == 2
    assert (frame.loc[bad, "status"] == "invalid_setup").all()
    assert frame.loc[bad, "error"].str.startswith("cTo:").all()
    # No metric applies to a run that could not be set up: <NA> in every metric column.
    assert all(frame[m].dtype == "Float64" for m in C.METRICS)
    assert frame.loc[bad, list(C.METRICS)].isna().all().all()
    assert frame.loc[~bad, "path_length"].notna().all()
    # time_to_converge is there exactly for the converged runs.
    assert (frame["time_to_converge"].notna() == frame["converged"]).all()
    pd.testing.assert_frame_equal(
        frame[~bad].reset_index(drop=True), good[~bad].reset_index(drop=True)
    )


def test_stereo_task_out_of_view_of_the_rig_gives_rows():
    spec = small_spec(schemes=["stereo_ibvs"], seeds=2)
    spec["tasks"] = {"t2": {"kind": "benchmark", "benchmark": "table2"}}
    spec["perturbations"] = {"b": {"kind": "stereo_baseline", "levels": [0.0, 0.1]}}
    frame = C.run_campaign(spec, progress=False)
    assert len(frame) == 4 and (frame["status"] == "invalid_setup").all()
    assert frame["error"].str.len().min() > 0


def spec_file(tmp_path, text):
    path = tmp_path / "spec.toml"
    path.write_text(text)
    return path


GOOD = """[campaign]
seed = 1
seeds = 2
schemes = ["ibvs"]

[tasks.a]
kind = "random"
around = "table1"
angle_deg = [5.0, 20.0]
distance_m = [0.01, 0.05]

[perturbations.f]
kind = "focal_length"
levels = [0.0, 0.1]
"""


@pytest.mark.parametrize(
    "old, new, key, line",
    [
        ('schemes = ["ibvs"]', 'schemes = ["ibvz"]', "campaign.schemes", 4),
        ('around = "table1"', 'around = "table9"', "tasks.a.around", 8),
        ('kind = "focal_length"', 'kind = "focal"', "perturbations.f.kind", 13),
        ("seeds = 2", "seeds = -3", "campaign.seeds", 3),
        ("angle_deg = [5.0, 20.0]", "angle_deg = [20.0, 5.0]", "tasks.a.angle_deg", 9),
        ("distance_m = [0.01, 0.05]", "distance = [0.01, 0.05]", "tasks.a.distance", 10),
        ("seed = 1", "sed = 1", "campaign.sed", 2),
        ('kind = "random"', 'kind = "randum"', "tasks.a.kind", 7),
        ("distance_m = [0.01, 0.05]", "distance_m = [0.05, 0.01]", "tasks.a.distance_m", 10),
        ("distance_m = [0.01, 0.05]", "distance_m = [-0.01, 0.05]", "tasks.a.distance_m", 10),
        ("levels = [0.0, 0.1]", "level = [0.0, 0.1]", "perturbations.f.level", 14),
        ("[campaign]", "[campaing]", "campaing", 1),
        ("seeds = 2", "seeds = 2\nchunk_size = 0", "campaign.chunk_size", 4),
        ("seeds = 2", "seeds = 2.5", "campaign.seeds", 3),
        ("levels = [0.0, 0.1]", "levels = [-1.0]", "perturbations.f.levels", 14),
        ('around = "table1"', 'around = "table1"\nrobot = "boat"', "tasks.a.robot", 9),
        ("[perturbations.f]", "[perturbations.f]\ncolour = 1", "perturbations.f.colour", 13),
    ],
)
def test_bad_spec_names_the_key_and_its_line(tmp_path, old, new, key, line):
    assert old in GOOD
    path = spec_file(tmp_path, GOOD.replace(old, new))
    with pytest.raises(ValueError) as info:
        C.Campaign.from_toml(path)
    message = str(info.value)
    assert message.startswith(f"{key}:")
    assert f"line {line})" in message and str(path) in message


def test_bad_option_is_named_with_its_line(tmp_path):
    path = spec_file(tmp_path, GOOD.replace("[tasks.a]", "[options]\ngain = -1.0\n\n[tasks.a]"))
    with pytest.raises(ValueError, match=r"^options.gain: .*line 7\)"):
        C.Campaign.from_toml(path)
    with pytest.raises(ValueError, match="^options.colour"):
        C.Campaign(dict(small_spec(), options={"colour": 1}))
    with pytest.raises(ValueError, match="hand-eye error needs a task with a robot"):
        spec = small_spec()
        spec["tasks"].pop("t1")
        C.Campaign(spec)
    with pytest.raises(ValueError, match="^workers:"):
        C.run_campaign(small_spec(), progress=False, workers=0)


def test_unreachable_scheduler_is_a_clear_error_within_the_timeout():
    pytest.importorskip("dask.distributed")
    start = time.monotonic()
    with pytest.raises(ConnectionError, match="^scheduler: could not reach .*127.0.0.1:9"):
        C.run_campaign(small_spec(), scheduler="tcp://127.0.0.1:9", timeout=2, progress=False)
    assert time.monotonic() - start < 60


def test_wilson_interval_solves_its_defining_equation():
    # The bounds are the p0 with |p - p0| = z sqrt(p0 (1 - p0) / n).
    z = 1.959963984540054
    for k, n in ((0, 10), (3, 10), (5, 10), (97, 100), (100, 100), (1, 1000)):
        p = k / n
        for bound in C.wilson_interval(k, n):
            assert abs(abs(p - bound) - z * math.sqrt(bound * (1 - bound) / n)) < 1e-12
        low, high = C.wilson_interval(k, n)
        assert low <= p <= high
    assert C.wilson_interval(5, 10) == pytest.approx((0.2366, 0.7634), abs=1e-4)
    assert C.wilson_interval(0, 0) == (0.0, 1.0)
    with pytest.raises(ValueError):
        C.wilson_interval(3, 2)


def test_bootstrap_median_interval_matches_the_asymptotic_width():
    rng = np.random.default_rng(5)
    x = rng.normal(2.0, 1.0, 400)
    median, low, high = C.bootstrap_median(x, resamples=4000, seed=1)
    assert median == np.median(x) and low < median < high
    # Asymptotic standard error of a normal median: sqrt(pi / 2) sigma / sqrt(n).
    expected = 2 * 1.96 * math.sqrt(math.pi / 2) / math.sqrt(400)
    assert (high - low) == pytest.approx(expected, rel=0.25)
    assert C.bootstrap_median(x, seed=1) == C.bootstrap_median(x, seed=1)
    # Missing values are left out; with none left the statistic is absent (None), never inf.
    assert C.bootstrap_median([None, math.inf]) == (None, None, None)
    with_missing = pd.array([*x, None], dtype="Float64")
    assert C.bootstrap_median(with_missing, seed=1) == C.bootstrap_median(x, seed=1)


def test_summary_figures_and_cli(tmp_path, capsys):
    from visualservo.cli import main

    path = spec_file(tmp_path, GOOD)
    assert main(["campaign", str(path), "--out", str(tmp_path / "o"), "--no-progress"]) == 0
    assert "4 runs" in capsys.readouterr().out
    summary = pd.read_csv(tmp_path / "o" / "summary.csv")
    assert len(summary) == 2 and set(summary["runs"]) == {2}
    for r in summary.itertuples():
        assert (r.rate_low, r.rate_high) == pytest.approx(C.wilson_interval(r.converged, r.runs))
    assert (tmp_path / "o" / "perturbation_f.png").stat().st_size > 0
    assert "Wilson" in (tmp_path / "o" / "report.md").read_text()
    bad = spec_file(tmp_path, GOOD.replace("seeds = 2", "seeds = 0"))
    assert main(["campaign", str(bad), "--out", str(tmp_path / "p")]) == 2
    assert "campaign.seeds" in capsys.readouterr().err


def test_example_spec_is_valid():
    campaign = C.Campaign.from_toml(EXAMPLE)
    assert campaign.n_runs == 4 * 2 * 8 * 40
    assert "Campaign(name='calibration-example'" in repr(campaign)
    # Its chunk_size (500) is more than a group's 40 seeds: the report says it is capped.
    assert C._chunk_note(campaign).startswith("Chunks of 40 runs: chunk_size = 500 is capped")


def test_simulate_many_overrides_are_per_task():
    task = vs.pose([0.01, 0.0, 0.6], [0.0, 0.0, 0.2])
    goal = vs.pose([0.0, 0.0, 0.6], [0.0, 0.0, 0.0])
    cam = vs.Camera(500.0, 500.0, 320.0, 240.0, width=640, height=480)
    wrong = vs.Camera(600.0, 600.0, 320.0, 240.0, width=640, height=480)
    target = vs.targets.tetrahedron(0.1)
    out = vs.simulate_many(
        "ibvs",
        target,
        [task, task, task],
        [goal],
        camera=cam,
        overrides=[{}, {"controller_camera": wrong}, {}],
    )
    alone = vs.simulate("ibvs", target, task, goal, camera=cam, controller_camera=wrong)
    assert out["path_length"][1] == alone.path_length
    assert out["path_length"][0] == out["path_length"][2] != out["path_length"][1]
    with pytest.raises(ValueError, match="^overrides:"):
        vs.simulate_many("ibvs", target, [task], [goal], camera=cam, overrides=[{}, {}])
    with pytest.raises(TypeError, match="^overrides:"):
        vs.simulate_many("ibvs", target, [task], [goal], camera=cam, overrides=[3])


def test_depth_scale_slows_or_speeds_the_centroid_by_its_factor_eq_11():
    # Points3d on a pure translation: e = k (p - p*) and L = [-I, [k p]x], so the centroid's
    # error shrinks by (1 - lambda k dt) per step (eq. 11 with lambda k), k the depth scale.
    target = vs.targets.tetrahedron(0.1)
    cTo = vs.pose([0.05, -0.03, 0.7], [0.0, 0.0, 0.0])
    cdTo = vs.pose([0.0, 0.0, 0.5], [0.0, 0.0, 0.0])
    cam = vs.Camera(500.0, 500.0, 320.0, 240.0, width=640, height=480)
    for k in (0.7, 1.0, 1.5):
        r = vs.simulate("points3d", target, cTo, cdTo, camera=cam, depth_scale=k, max_time=2.0)
        error = np.linalg.norm(np.asarray(r.cTo)[:, :3, 3] - cdTo[:3, 3], axis=1)
        np.testing.assert_allclose(error[1:20] / error[:19], 1 - 0.5 * k * 0.04, rtol=1e-9)
    with pytest.raises(ValueError, match="^depth_scale:"):
        vs.simulate("points3d", target, cTo, cdTo, camera=cam, depth_scale=0.0)


def test_a_scaled_target_model_is_a_depth_error_through_posit():
    # POSIT with a model scaled by k gives the same rotation and k times the translation, so a
    # scaled controller_target with estimated 3D matches depth_scale = k with true 3D.
    target = vs.targets.tetrahedron(0.1)
    cTo = vs.pose([0.03, -0.02, 0.6], [0.1, -0.2, 0.3])
    cdTo = vs.pose([0.0, 0.0, 0.5], [0.0, 0.0, 0.0])
    cam = vs.Camera(500.0, 500.0, 320.0, 240.0, width=640, height=480)
    common = dict(camera=cam, max_time=30.0, record_history=False)
    model = vs.simulate(
        "pose_fp", target, cTo, cdTo, three_d="estimated", controller_target=1.2 * target, **common
    )
    depth = vs.simulate("pose_fp", target, cTo, cdTo, depth_scale=1.2, **common)
    assert model.status == depth.status == "converged"
    assert model.path_length == pytest.approx(depth.path_length, rel=1e-6)
    with pytest.raises(ValueError, match="^controller_target:"):
        vs.simulate("pose_fp", target, cTo, cdTo, controller_target=target[:3], **common)


def test_target_model_and_depth_perturbations_in_a_campaign():
    spec = small_spec(schemes=["pose_fp"], seeds=3)
    spec["options"]["three_d"] = "estimated"
    spec["tasks"].pop("t1")
    spec["perturbations"] = {
        "model": {"kind": "target_model", "levels": [0.0, 0.005]},
        "depth": {"kind": "depth", "levels": [-0.2, 0.2]},
    }
    campaign = C.Campaign(spec)
    _, model = campaign._perturbed(
        "pose_fp", campaign.tasks[0], campaign.perturbations[0], 0.005, np.arange(3)
    )
    target = campaign.tasks[0].base.target
    for o in model:
        np.testing.assert_allclose(
            np.linalg.norm(o["controller_target"] - target, axis=1), 0.005, rtol=1e-12
        )
    frame = C.run_campaign(campaign, progress=False)
    assert len(frame) == 12 and set(frame["status"]) <= set(C.STATUSES)


def test_without_dask_the_error_says_how_to_get_it(monkeypatch):
    import sys

    monkeypatch.setitem(sys.modules, "dask", None)
    monkeypatch.setitem(sys.modules, "dask.distributed", None)
    frame = C.run_campaign(small_spec(seeds=1), progress=False)  # threads need no Dask
    assert len(frame) == 16
    with pytest.raises(ImportError, match=r"pip install 'visualservo\[cluster\]'"):
        C.run_campaign(small_spec(seeds=1), scheduler="tcp://127.0.0.1:9", progress=False)


def test_unmodelled_distortion_is_in_the_true_camera_only():
    spec = small_spec(schemes=["ibvs"], seeds=2)
    spec["tasks"].pop("t1")
    spec["perturbations"] = {"lens": {"kind": "distortion", "levels": [0.0, -0.2]}}
    campaign = C.Campaign(spec)
    kwargs, _ = campaign._perturbed("ibvs", campaign.tasks[0], campaign.perturbations[0], -0.2, [0])
    assert "distortion=[-0.2, 0, 0, 0, 0]" in repr(kwargs["camera"])
    assert "distortion" not in repr(kwargs["controller_camera"])
    frame = C.run_campaign(campaign, progress=False)
    task = campaign.tasks[0].base
    r = vs.simulate(
        "ibvs",
        task.target,
        campaign.initial_poses(0, [1])[0],
        task.cdTo,
        camera=kwargs["camera"],
        controller_camera=kwargs["controller_camera"],
        noise=vs.PixelNoise.uniform(
            0.3, 0.3, seed=int(C._keys(7, "noise", [1])[0] >> np.uint64(1))
        ),
        max_time=20.0,
        tolerance_translation=1e-3,
        record_history=False,
    )
    row = frame[(frame.level == -0.2) & (frame.seed_index == 1)].iloc[0]
    assert row["status"] == r.status and row["path_length"] == r.path_length


def test_runs_that_fail_during_the_run_are_rows_of_their_chunk():
    # Large displacements: some runs of the one chunk fail (a status), the others converge;
    # the chunk keeps every row, each the result of simulate on that run.
    spec = small_spec(schemes=["ibvs"], seeds=12, chunk_size=12)
    spec["tasks"] = {
        "far": {
            "kind": "random",
            "around": "table1",
            "angle_deg": [60.0, 150.0],
            "distance_m": [0.1, 0.3],
        }
    }
    spec["perturbations"] = {"none": {"kind": "none"}}
    campaign = C.Campaign(spec)
    frame = C.run_campaign(campaign, progress=False)
    assert list(frame["seed_index"]) == list(range(12))
    assert frame["converged"].any() and not frame["converged"].all()
    failed = frame[~frame["converged"]]
    assert failed["status"].isin(C.STATUSES).all() and (failed["status"] != "invalid_setup").all()
    assert (failed["iterations"] > 0).all() and (failed["error"] == "").all()
    starts = campaign.initial_poses(0, np.arange(12))
    kwargs, _ = campaign._perturbed("ibvs", campaign.tasks[0], campaign.perturbations[0], 0.0, [])
    seeds = (C._keys(campaign.seed, "noise", np.arange(12)) >> np.uint64(1)).tolist()
    for k in failed.index:
        r = vs.simulate(
            "ibvs",
            campaign.tasks[0].base.target,
            starts[k],
            campaign.tasks[0].base.cdTo,
            seed=seeds[k],
            record_history=False,
            **kwargs,
        )
        assert (r.status, r.iterations) == (frame.loc[k, "status"], frame.loc[k, "iterations"])


def test_summary_statuses_count_every_run_of_the_cell():
    frame = C.run_campaign(small_spec(seeds=5), progress=False)
    summary = C.summarize(frame, resamples=50)
    for row in summary.itertuples(index=False):
        cell = frame[
            (frame["scheme"] == row.scheme)
            & (frame["task"] == row.task)
            & (frame["perturbation"] == row.perturbation)
            & (frame["level"] == row.level)
        ]
        counts = dict(item.split(":") for item in row.statuses.split(", "))
        assert {s: int(n) for s, n in counts.items()} == cell["status"].value_counts().to_dict()
        assert list(counts) == list(dict.fromkeys(cell["status"]))  # order of first appearance


def tiny_spec():
    spec = small_spec(schemes=["ibvs"], seeds=4, chunk_size=2)
    spec["tasks"].pop("t1")
    spec["perturbations"] = {"focal": {"kind": "focal_length", "levels": [0.0, 0.2]}}
    return spec


def old_format_chunk(frame):
    """A chunk as the versions before CHUNK_FORMAT 2 wrote it (C.CHUNK_FORMAT's format 1): the
    same columns, every metric numpy float64 with +inf where it does not apply, no format mark,
    written by pandas' to_parquet."""
    old = frame.copy()
    for m in C.METRICS:
        old[m] = old[m].astype("float64").fillna(math.inf)
        assert old[m].dtype == np.float64
    return old


def test_resuming_a_folder_with_old_format_chunks_is_refused_not_mixed(tmp_path, monkeypatch):
    campaign = C.Campaign(tiny_spec())
    out = tmp_path / "out"
    first = C.run_campaign(campaign, out, progress=False)
    files = sorted((out / "chunks").glob("runs-*.parquet"))
    assert len(files) == 4
    # Each chunk written now carries its format; the folder's record says it too.
    assert {C._chunk_format(f) for f in files} == {C.CHUNK_FORMAT} == {2}
    assert json.loads((out / "campaign.json").read_text())["chunk_format"] == 2
    # The folder as an older version left it: one chunk in the old form (there are inf where
    # this run's frame has <NA>: time_to_converge of the runs that did not converge, at least
    # min_joint_limit_distance without a robot), one chunk not yet run.
    rows = first["run"].between(0, 1)
    old = old_format_chunk(first[rows].reset_index(drop=True))
    assert np.isinf(old["min_joint_limit_distance"]).all()
    old.to_parquet(files[0], index=False)
    assert C._chunk_format(files[0]) == 1
    assert pd.read_parquet(files[0])["path_length"].dtype == np.float64
    files[3].unlink()
    calls = []
    monkeypatch.setattr(C.Campaign, "run_chunk", lambda self, *a, **k: calls.append(a))
    with pytest.raises(ValueError, match="chunk format 1") as error:
        C.run_campaign(campaign, out, progress=False)
    message = str(error.value)
    assert message.startswith(f"out: {out} holds runs")
    assert "inf" in message and "new folder" in message and f"delete {out / 'chunks'}" in message
    assert files[0].name in message
    assert calls == [] and not files[3].exists()  # refused before running anything
    monkeypatch.undo()
    # Doing what the message says: the runs are recomputed, in the current format.
    import shutil

    shutil.rmtree(out / "chunks")
    again = C.run_campaign(campaign, out, progress=False)
    pd.testing.assert_frame_equal(first, again)
    assert all(again[m].dtype == "Float64" for m in C.METRICS)


def test_an_old_folder_record_and_chunks_of_a_newer_format_are_caught(tmp_path):
    import pyarrow.parquet as pq

    campaign = C.Campaign(tiny_spec())
    out = tmp_path / "out"
    frame = C.run_campaign(campaign, out, progress=False)
    # An older version's record (no chunk_format) over format-1 chunks only: refused.
    record = json.loads((out / "campaign.json").read_text())
    del record["chunk_format"]
    (out / "campaign.json").write_text(json.dumps(record))
    files = sorted((out / "chunks").glob("runs-*.parquet"))
    for f in files:
        old_format_chunk(pd.read_parquet(f)).to_parquet(f, index=False)
    with pytest.raises(ValueError, match=r"^out: .* chunk format 1 \(metrics float64"):
        C.run_campaign(campaign, out, progress=False)
    # The same record over chunks of this format (an old version began the folder and wrote
    # nothing): accepted, and the record gains the format.
    for f in files:
        f.unlink()
    assert C.run_campaign(campaign, out, progress=False).equals(frame)
    assert json.loads((out / "campaign.json").read_text())["chunk_format"] == C.CHUNK_FORMAT
    # A chunk marked with a format this version does not know (a newer one): refused too.
    table = pq.read_table(files[2])
    metadata = {**table.schema.metadata, b"visualservo.chunk_format": b"3"}
    pq.write_table(table.replace_schema_metadata(metadata), files[2])
    with pytest.raises(ValueError, match="chunk format 3 \\(written by a newer version"):
        C.run_campaign(campaign, out, progress=False)


def test_a_partial_chunk_left_by_an_interrupted_run_is_not_read(tmp_path, monkeypatch):
    import pyarrow.parquet as pq

    campaign = C.Campaign(tiny_spec())
    out = tmp_path / "out"
    first = C.run_campaign(campaign, out, progress=False)
    files = sorted((out / "chunks").glob("runs-*.parquet"))
    files[3].unlink()

    class Interrupted(Exception):
        pass

    def interrupted(table, where, **kwargs):  # the writer stops after a few bytes
        Path(where).write_bytes(b"PAR1")
        raise Interrupted

    monkeypatch.setattr(pq, "write_table", interrupted)
    with pytest.raises(Interrupted):
        C.run_campaign(campaign, out, progress=False)
    monkeypatch.undo()
    left = [f for f in (out / "chunks").iterdir() if f.name not in {g.name for g in files}]
    assert len(left) == 1 and left[0].read_bytes() == b"PAR1"
    # Reading the folder skips the partial file, and resuming removes it and writes the chunk.
    pd.testing.assert_frame_equal(
        pd.read_parquet(out / "chunks").sort_values("run").reset_index(drop=True),
        first[first["run"] < 6].reset_index(drop=True),  # chunk 3 holds runs 6 and 7
    )
    again = C.run_campaign(campaign, out, progress=False)
    pd.testing.assert_frame_equal(first, again)
    assert files[3].exists() and not left[0].exists()
