"""The Section 4 reproduction: files written, default outcomes, the paper's qualitative claims."""

import csv
import json
import math
import re

import numpy as np
import pytest
import visualservo as vs
from visualservo import cli, paper
from visualservo.paper import experiments


@pytest.fixture(scope="module")
def quick(tmp_path_factory):
    out = tmp_path_factory.mktemp("reproduction")
    calls = []
    result = experiments.reproduce(out, quick=True, progress=lambda *a: calls.append(a))
    return out, result, calls


def rows_by_key(summary):
    return {(r["experiment"], r["scheme"]): r for r in summary}


def segment_deviation(points):
    """Largest distance of points to the segment from the first to the last one (brute force)."""
    a, b = points[0], points[-1]
    worst = 0.0
    for p in points:
        s = np.linspace(0.0, 1.0, 2001)
        worst = max(worst, np.min(np.linalg.norm(a + np.outer(s, b - a) - p, axis=1)))
    return worst


def test_quick_reproduction_writes_every_file(quick):
    out, result, calls = quick
    for name in ("summary.csv", "summary.json", "report.md"):
        assert (out / name).stat().st_size > 0
    figures = [
        "pixels_and_depth_image",
        "pixels_and_depth_camera_3d",
        "object_pose_image",
        "object_pose_camera_3d",
        "object_pose_fov_case_image",
        "stereo_end_effector_3d",
    ]
    figures += [f"stereo_{label}" for label, _, _ in experiments.STEREO_RUNS]
    for e in experiments.MONOCULAR_SCHEMES:
        for p in experiments.SWEEP_VALUES:
            figures.append(f"sweep_{e}_{p}")
            assert (out / f"sweep_{e}_{p}.csv").stat().st_size > 0
    for name in figures:
        png = (out / f"{name}.png").read_bytes()
        assert png[:8] == b"\x89PNG\r\n\x1a\n"
        assert b"<svg" in (out / f"{name}.svg").read_bytes()[:2000]
    assert (out / "sweep_stereo_motion.csv").stat().st_size > 0
    assert (out / "robustness.csv").stat().st_size > 0
    assert "## 5. Calibration errors" in (out / "report.md").read_text()
    for p in ("focal_px", "edge_m"):  # the Table 1 border statement
        assert (out / f"border_{p}.csv").stat().st_size > 0
    assert (out / "border_table1.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    for e in ("pixels_and_depth", "object_pose", "stereo"):  # one animated run each
        assert (out / f"{e}_animation.gif").read_bytes()[:6] == b"GIF89a"
    for name in result["files"]:
        assert (out / name).exists(), name
    # The progress display: monotone, one call per step, ending at total.
    done = [c[0] for c in calls]
    assert done == sorted(done) and calls[-1][0] == calls[-1][1] == len(calls) - 1


def test_summary_files_hold_every_experiment_and_scheme(quick):
    out, result, _ = quick
    data = json.loads((out / "summary.json").read_text())  # strict JSON: no NaN / Infinity
    with (out / "summary.csv").open() as f:
        table = list(csv.DictReader(f))
    assert tuple(table[0].keys()) == experiments.SUMMARY_FIELDS
    expected = [(e, s) for e, schemes in experiments.MONOCULAR_SCHEMES.items() for s in schemes]
    expected += [("pixels_and_depth", "2.5d"), ("object_pose", "2.5d")]  # Malis et al. 1999
    expected += [("object_pose_fov_case", s) for s in experiments.MONOCULAR_SCHEMES["object_pose"]]
    expected += [
        (e, label)
        for e in ("stereo", "stereo_noise_free", "stereo_exact_pixels", "stereo_image")
        for label, _, _ in experiments.STEREO_RUNS
    ]
    expected += [  # the same experiments with image sensing
        (f"{e}_image", s) for e, schemes in experiments.MONOCULAR_SCHEMES.items() for s in schemes
    ]
    assert sorted((r["experiment"], r["scheme"]) for r in table) == sorted(expected)
    assert sorted((r["experiment"], r["scheme"]) for r in data["summary"]) == sorted(expected)
    for row, csv_row in zip(data["summary"], table):
        assert row["status"] == csv_row["status"]
        assert row["iterations"] == int(csv_row["iterations"])
        assert row["path_ratio"] == pytest.approx(row["path_length_m"] / row["straight_distance_m"])
        # Against the start-to-end distance the ratio is at least 1 (triangle inequality), so
        # a path ratio below 1 means the run stopped short of the goal.
        assert row["path_ratio_to_end"] >= 1.0 - 1e-9
        if row["path_ratio"] < 1.0:
            assert row["end_distance_m"] < row["straight_distance_m"]
        assert row["final_translation_error_m"] >= 0.0
    assert data["monocular_setup"]["focal_px"] == paper.MONOCULAR_FOCAL_PX
    assert data["quick"] is True


def test_default_outcomes(quick):
    _, result, _ = quick
    by = rows_by_key(result["summary"])
    setup = experiments.MonocularSetup()
    for e, schemes in experiments.MONOCULAR_SCHEMES.items():
        for s in schemes:
            row = by[(e, s)]
            # Converged within the documented tolerances, the target always in view.
            assert row["status"] == "converged", (e, s)
            assert row["final_translation_error_m"] < setup.tolerance_translation
            assert row["final_rotation_error_deg"] < setup.tolerance_rotation_deg
            assert row["min_border_distance_px"] > 0
            assert row["min_joint_limit_distance"] > 0
    # Table 2 with the defaults: neither of the paper's failures; IBVS drives the gantry farthest.
    t2 = {s: by[("object_pose", s)] for s in experiments.MONOCULAR_SCHEMES["object_pose"]}
    assert t2["ibvs"]["max_translation_joint_m"] > t2["pose_fp"]["max_translation_joint_m"]
    assert t2["ibvs"]["max_translation_joint_m"] > t2["pbvs"]["max_translation_joint_m"]
    # The supplementary task: PBVS leaves the field of view, the others converge.
    fov = {s: by[("object_pose_fov_case", s)] for s in experiments.MONOCULAR_SCHEMES["object_pose"]}
    assert fov["pbvs"]["status"] == "left_field_of_view"
    assert fov["pbvs"]["min_border_distance_px"] < 0
    assert fov["ibvs"]["status"] == fov["pose_fp"]["status"] == "converged"
    # Stereo: every run converges (as in the paper), 3D points on the straightest path.
    stereo = {label: by[("stereo", label)] for label, _, _ in experiments.STEREO_RUNS}
    assert all(r["status"] == "converged" for r in stereo.values())
    assert stereo["points3d"]["path_ratio"] < stereo["stereo_ibvs"]["path_ratio"]
    assert stereo["points3d"]["path_ratio"] < stereo["stereo_disparity"]["path_ratio"]
    # lambda = 0.1 takes longer to converge on a similar path.
    assert stereo["stereo_ibvs_lambda0.1"]["time_s"] > 3 * stereo["stereo_ibvs"]["time_s"]
    assert stereo["stereo_ibvs_lambda0.1"]["path_ratio"] == pytest.approx(
        stereo["stereo_ibvs"]["path_ratio"], rel=0.2
    )


def test_3d_features_give_a_straighter_camera_path_on_table1():
    runs = experiments.pixels_and_depth()
    ratio = {}
    for s, r in runs.items():
        positions = np.asarray(r.wTc)[:, :3, 3]
        length = np.linalg.norm(np.diff(positions, axis=0), axis=1).sum()
        ratio[s] = length / np.linalg.norm(positions[-1] - positions[0])
        assert ratio[s] == pytest.approx(r.path_ratio, rel=0.02)  # metric vs the history
    assert ratio["ibvs_depth"] < 0.75 * ratio["ibvs"]
    assert ratio["points3d"] < 0.75 * ratio["ibvs"]
    # ... and the gantry travels less: the paper's 'better kept from its joint limits'.
    reach = {s: np.abs(np.asarray(r.q)[:, :3]).max() for s, r in runs.items()}
    assert reach["points3d"] < reach["ibvs"] and reach["ibvs_depth"] < reach["ibvs"]


def test_pose_fp_keeps_the_object_origin_on_a_straight_path():
    runs = experiments.object_pose()
    camera = experiments.MonocularSetup().camera()
    deviation = {}
    for s in ("pose_fp", "ibvs"):
        origin = np.asarray(runs[s].cTo)[:, :3, 3]
        deviation[s] = (segment_deviation(origin), segment_deviation(camera.project(origin)))
    # Straight within the noise of POSIT on 1-px pixels, in space and in the image ...
    assert deviation["pose_fp"][0] < 6e-3
    assert deviation["pose_fp"][1] < 5.0
    # ... while image points bend the origin's 3D path by centimetres.
    assert deviation["ibvs"][0] > 5 * deviation["pose_fp"][0]
    line_mm, image_px = experiments.origin_deviations(runs["pose_fp"], camera)
    assert line_mm == pytest.approx(deviation["pose_fp"][0] * 1000, abs=1e-3)
    assert image_px == pytest.approx(deviation["pose_fp"][1], abs=1e-2)


def test_where_the_paper_outcomes_hold_in_the_table2_sweeps(quick):
    _, result, _ = quick
    sweeps = result["sweeps"]["object_pose"]
    # Nowhere in the swept space does PBVS leave the field of view on the Table 2 task.
    for rows in sweeps.values():
        assert not any(r["scheme"] == "pbvs" and r["status"] == "left_field_of_view" for r in rows)
    # Only a band of gantry travel has IBVS at a joint limit while pose_fp converges.
    travel = {(r["scheme"], r["value"]): r for r in sweeps["travel_m"]}
    values = sorted({v for _, v in travel})
    band = [
        v
        for v in values
        if travel[("ibvs", v)]["status"] == "joint_limit"
        and travel[("pose_fp", v)]["converged"] == 1.0
    ]
    assert band and min(values) < min(band) and max(band) < max(values)
    assert travel[("pose_fp", min(values))]["status"] == "joint_limit"
    assert travel[("ibvs", max(values))]["status"] == "converged"
    # Past 500 px (640 x 480) the desired view no longer holds the target: infeasible cells.
    cTo, cdTo = experiments.TASKS["object_pose"]
    for r in sweeps["focal_px"]:
        camera = paper.monocular_camera(r["value"])
        points = vs.transform_points(cdTo, vs.targets.tetrahedron(0.1))
        inside = camera.border_distance(camera.project(points))
        assert r["desired_border_px"] == pytest.approx(inside)
        assert (r["status"] == experiments.INFEASIBLE) == (inside < 0)
    assert any(r["status"] == experiments.INFEASIBLE for r in sweeps["focal_px"])


def test_sweep_matches_single_runs():
    rows = experiments.sweep("object_pose", "travel_m", [0.3, 1.0], seeds=(5, 6), schemes=["ibvs"])
    assert [r["value"] for r in rows] == [0.3, 1.0]
    for r in rows:
        setup = experiments.MonocularSetup(travel_m=r["value"])
        cTo, cdTo = experiments.TASKS["object_pose"]
        runs = [
            vs.simulate("ibvs", setup.target(), cTo, cdTo, **setup.kwargs(seed=s)) for s in (5, 6)
        ]
        assert r["converged"] == np.mean([x.converged for x in runs])
        # Metrics are over the converged seeds only (None when none converged, never NaN).
        ok = [x.path_ratio for x in runs if x.converged]
        if ok:
            assert r["path_ratio"] == pytest.approx(np.median(ok))
        else:
            assert r["path_ratio"] is None and r["time_s"] is None
        assert r["status"] in {x.status for x in runs}
    assert rows[0]["status"] == "joint_limit" and rows[1]["status"] == "converged"


def test_stereo_motion_reading():
    motion = experiments.stereo_motion()
    cTo, cdTo = motion["cTo"], motion["cdTo"]
    dTc = cdTo @ vs.inverse(cTo)
    # The paper's size: the angle of RPY (72, 57, 50) deg, and 250 mm.
    R = (
        vs.rotation([0, 0, math.radians(50)])
        @ vs.rotation([0, math.radians(57), 0])
        @ vs.rotation([math.radians(72), 0, 0])
    )
    angle = np.linalg.norm(vs.thetau(R))
    assert np.degrees(angle) == pytest.approx(80.56, abs=0.01)
    assert np.linalg.norm(vs.thetau(dTc[:3, :3])) == pytest.approx(angle, abs=1e-9)
    assert np.linalg.norm(dTc[:3, 3]) == pytest.approx(0.25, abs=1e-9)
    # The square in both images at both ends.
    rig = paper.stereo_rig()
    square = vs.targets.square(0.11, center=True)
    for pose in (cTo, cdTo):
        left, right = rig.project(vs.transform_points(pose, square))
        assert rig.camera.border_distance(left) > 0 and rig.camera.border_distance(right) > 0
    assert motion["border_px"] > 20
    # The literal RPY tilt would not do: the chosen axis is near the optical axis.
    assert motion["tilt_deg"] < 30
    np.testing.assert_array_equal(experiments.stereo_motion()["cTo"], cTo)  # seeded


def test_report_embeds_the_figures_and_states_partial_outcomes(quick):
    out, result, _ = quick
    report = (out / "report.md").read_text()
    for name in result["files"]:
        if name.endswith(".png"):
            assert f"({name})" in report, name
    for heading in (
        "## 1. Pixels and depth",
        "## 2. Pixels and stereo disparity",
        "## 3. Object pose",
    ):
        assert heading in report
    # Where PBVS loses the target in the Table 2 sweeps, computed from the sweep rows: the
    # report names the cells, or says it happens nowhere, accordingly.
    lost = [
        (p, r["value"])
        for p, rows in result["sweeps"]["object_pose"].items()
        for r in rows
        if r["scheme"] == "pbvs" and r["status"] == "left_field_of_view"
    ]
    assert ("holds nowhere in the swept space" in report) == (not lost)
    for p, v in lost:
        assert f"{experiments.SWEEP_LABELS[p]} = {v:g}" in report
    travel = {(r["scheme"], r["value"]): r for r in result["sweeps"]["object_pose"]["travel_m"]}
    band = [
        v
        for (s, v), r in travel.items()
        if s == "ibvs" and r["status"] == "joint_limit" and travel[("pose_fp", v)]["converged"] == 1
    ]
    assert ("holds only for a gantry travel of" in report) == bool(band)
    assert re.search(r"\bnan\b", report, re.IGNORECASE) is None
    # The sweep tables show each median with its interquartile range, as in the CSV files.
    with (out / "sweep_pixels_and_depth_focal_px.csv").open() as f:
        first = next(csv.DictReader(f))
    median, q25, q75 = (float(first[k]) for k in ("path_ratio", "path_ratio_q25", "path_ratio_q75"))
    assert f"{median:.2f} [{q25:.2f}, {q75:.2f}]" in report
    # Section 5 (calibration errors) is linked from the introduction and precedes the files.
    assert report.index("section 5 measures") < report.index("## 5. Calibration errors")
    assert report.index("## 5. Calibration errors") < report.index("## Files")


def test_runs_are_deterministic():
    a = experiments.run_monocular("object_pose", "pose_fp")
    b = experiments.run_monocular("object_pose", "pose_fp")
    np.testing.assert_array_equal(a.cTo, b.cTo)
    np.testing.assert_array_equal(a.pixels, b.pixels)


def test_cli_reproduce_wiring_and_progress(monkeypatch, tmp_path, capsys):
    seen = {}

    def fake(out_dir, quick=False, progress=None):
        seen.update(out_dir=out_dir, quick=quick)
        progress(0, 2, "first")
        progress(2, 2, "done")
        return {
            "summary": [
                {"experiment": "e", "scheme": "s", "status": "converged", "path_ratio": 1.5}
            ],
            "files": ["a"],
            "elapsed_s": 0.1,
        }

    monkeypatch.setattr(experiments, "reproduce", fake)
    assert cli.main(["reproduce", "--out", str(tmp_path), "--quick"]) == 0
    assert seen == {"out_dir": str(tmp_path), "quick": True}
    captured = capsys.readouterr()
    assert "2/2 done" in captured.err and "0/2 first" in captured.err
    assert "report.md" in captured.out
    with pytest.raises(SystemExit):
        cli.main(["reproduce", "--bogus"])


def test_report_opens_with_a_summary_table_computed_from_the_runs(quick):
    out, result, _ = quick
    report = (out / "report.md").read_text()
    head = report[: report.index("## 1. Pixels and depth")]
    assert "## Summary" in head
    table = [line for line in head.splitlines() if line.startswith("| ")]
    assert table[0] == "| claim | paper | reproduced | verdict |"
    verdicts = {line.split(" | ")[0][2:]: line.rstrip(" |").split(" | ")[-1] for line in table[1:]}
    by = rows_by_key(result["summary"])
    # Table 1, straighter with 3D information: on the task and in every swept cell where the
    # three schemes converge (an independent count over the sweep rows).
    t1 = {s: by[("pixels_and_depth", s)]["path_ratio"] for s in ("ibvs", "ibvs_depth", "points3d")}
    on_task = max(t1["ibvs_depth"], t1["points3d"]) < t1["ibvs"]
    cells = []
    for rows in result["sweeps"]["pixels_and_depth"].values():
        for value in {r["value"] for r in rows}:
            g = {r["scheme"]: r for r in rows if r["value"] == value}
            if all(g[s]["converged"] == 1.0 for s in t1):
                cells.append(
                    max(g["ibvs_depth"]["path_ratio"], g["points3d"]["path_ratio"])
                    < g["ibvs"]["path_ratio"]
                )
    expected = (
        "holds"
        if on_task and all(cells)
        else ("holds in part" if on_task or any(cells) else "does not hold")
    )
    assert (
        verdicts["Table 1: camera path straighter with depth and with 3D points (Fig. 3)"]
        == expected
    )
    # Table 2, PBVS loses the target: on the task, or on part of the seeded search's tasks.
    pbvs_lost = by[("object_pose", "pbvs")]["status"] == "left_field_of_view"
    searched = result["fov_search"]["pbvs_lost"] > 0
    assert verdicts["Table 2: PBVS loses the target (Fig. 9)"] == (
        "holds"
        if pbvs_lost and searched
        else "holds in part"
        if pbvs_lost or searched
        else "does not hold"
    )
    # Stereo, always converging: over every motion of the sweep.
    rows = result["stereo_motion_sweep"]
    always = all(r["converged"] == 1.0 for r in rows)
    assert verdicts["Stereo: convergence is always achieved"] == (
        "holds" if always else "holds in part"
    )
    # The count line adds up.
    n = len(table) - 1
    assert f"{n} claims: " in head


def test_stereo_paired_counts_and_seeds_are_stated_from_the_sweep(quick):
    out, result, _ = quick
    report = (out / "report.md").read_text()
    with (out / "sweep_stereo_motion.csv").open() as f:
        rows = list(csv.DictReader(f))
    cell = {(r["scheme"], r["value"]): r for r in rows}
    paired = straighter = nearer = 0
    for (scheme, value), r in cell.items():
        if scheme != "stereo_ibvs":
            continue
        d = cell[("stereo_disparity", value)]
        if float(r["converged"]) == 1.0 and float(d["converged"]) == 1.0:
            paired += 1
            straighter += float(d["path_ratio"]) < float(r["path_ratio"])
            nearer += float(d["min_joint_limit_distance"]) < float(r["min_joint_limit_distance"])
    motions = len({r["value"] for r in rows})
    seeds = sorted({r["runs"] for r in rows})
    assert f"Each motion runs with {' and '.join(seeds)} noise seed(s)" in report
    assert (
        f"On the {paired} of {motions} motions where stereo image points and disparity both "
        f"converge, disparity's path is the straighter on {straighter} and comes nearer a PA-10 "
        f"joint limit (smaller `min_joint_limit_distance`) on {nearer}"
    ) in report


def test_image_sensing_rows_beside_the_geometric_ones(quick):
    out, result, _ = quick
    by = rows_by_key(result["summary"])
    report = (out / "report.md").read_text()
    for e in ("pixels_and_depth", "object_pose", "stereo"):
        image = {s: r for (x, s), r in by.items() if x == f"{e}_image"}
        points = {s for (x, s) in by if x == e}
        assert set(image) and set(image) <= points
        assert f"rows `{e}_image` of `summary.csv`" in report
        same = sum(by[(e, s)]["status"] == r["status"] for s, r in image.items())
        assert f"The outcome is the same for {same} of {len(image)} schemes." in report


def test_delay_sweep_and_its_sentence_from_the_rows(quick):
    out, result, _ = quick
    report = (out / "report.md").read_text()
    for e in experiments.MONOCULAR_SCHEMES:
        rows = result["sweeps"][e]["delay"]
        assert {r["value"] for r in rows} == {0.0, 1.0}
        assert (out / f"sweep_{e}_delay.csv").stat().st_size > 0
    assert report.count("**Loop delay.** With the pixels one control step (0.04 s) late") == 2
    with pytest.raises(ValueError, match="delay"):
        experiments.MonocularSetup(delay=2).kwargs()


def test_a_one_step_delay_feeds_the_law_the_previous_pixels():
    # Noise-free, unquantized pixels: without delay the measured pixels at step k are the
    # projection of the target at the pose of step k; with the setup's delay = 1, at the pose
    # of step k - 1 (an independent projection of the recorded poses).
    from dataclasses import replace

    setup = experiments.MonocularSetup(noise_px=0.0, quantization=0.0, max_time=0.4)
    cTo, cdTo = experiments.TASKS["pixels_and_depth"]
    camera, target = setup.camera(), setup.target()
    for delay, lag in ((0.0, 0), (1.0, 1)):
        run = vs.simulate("ibvs", target, cTo, cdTo, **replace(setup, delay=delay).kwargs())
        poses, pixels = np.asarray(run.cTo), np.asarray(run.pixels)
        assert len(poses) > 5
        for k in range(1, len(poses)):
            expected = camera.project(vs.transform_points(poses[k - lag], target))
            np.testing.assert_allclose(pixels[k], expected, atol=1e-9)


def test_image_sensing_runs_track_the_rendered_dots():
    from visualservo.paper.experiments import _image_sensing

    runs = _image_sensing.monocular_image_runs("object_pose")
    assert set(runs) == set(experiments.MONOCULAR_SCHEMES["object_pose"])
    for run in runs.values():
        detected, true = np.asarray(run.pixels), np.asarray(run.true_pixels)
        assert detected.shape == true.shape and len(detected) > 10
        # The dot centroids against the projection of the true vertices, every sample.
        assert np.abs(detected - true).max() < 1.0
        assert run.status in ("converged", "max_time", "joint_limit", "left_field_of_view")
