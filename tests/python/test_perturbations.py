"""Perturbed classic tasks (visualservo.perturbations) and the scoreboard's semantics
(look-alike poses, late convergence, the gantry's wrist range, the report files)."""

import math

import numpy as np
import pytest
import visualservo as vs
from visualservo import perturbations, tasks
from visualservo._statuses import status_counts


def test_unknown_or_bad_perturbation_keys_are_refused_by_name():
    with pytest.raises(ValueError, match="unknown key 'target_ofset_m'.*target_offset_m"):
        perturbations.check_perturbation({"target_ofset_m": 0.001})
    with pytest.raises(ValueError, match=r"perturbation\['pixel_noise_px'\]: must be >= 0"):
        perturbations.check_perturbation({"pixel_noise_px": -1.0})
    with pytest.raises(ValueError, match="depth_error"):
        perturbations.check_perturbation({"depth_error": math.nan})
    with pytest.raises(TypeError, match="perturbation: expected a mapping"):
        perturbations.check_perturbation([("depth_error", 0.1)])
    with pytest.raises(ValueError, match="unknown key 'nope'"):
        perturbations.run_perturbed(["ibvs"], ["table1"], {"nope": 1.0}, seeds=1)
    with pytest.raises(ValueError, match="^seeds:"):
        perturbations.run_perturbed(["ibvs"], ["table1"], seeds=0)


def test_perturbed_cases_have_the_sizes_of_the_spec_and_depend_on_the_seed():
    task = tasks.gans_general()
    spec = {"target_offset_m": 0.003, "camera_offset_m": 0.02, "camera_rotation_deg": 2.0}
    target, cTo, cdTo, options = perturbations.perturbed_case(task, spec, seed=5)
    shift = target - task.target
    np.testing.assert_allclose(shift, np.broadcast_to(shift[0], shift.shape), atol=1e-15)
    assert np.linalg.norm(shift[0]) == pytest.approx(0.003, rel=1e-12)
    # The initial camera moved by the spec's distance and angle (camera frame c0 -> c0').
    move = np.asarray(cTo) @ np.linalg.inv(task.cTo)  # c'To oTc = c'Tc
    assert np.linalg.norm(move[:3, 3]) == pytest.approx(0.02, rel=1e-9)
    assert np.linalg.norm(vs.thetau(move[:3, :3])) == pytest.approx(math.radians(2.0), rel=1e-9)
    np.testing.assert_array_equal(cdTo, task.cdTo)
    assert options == {}
    again = perturbations.perturbed_case(task, spec, seed=5)
    np.testing.assert_array_equal(again[0], target)
    np.testing.assert_array_equal(again[1], cTo)
    other = perturbations.perturbed_case(task, spec, seed=6)
    assert np.linalg.norm(other[0][0] - target[0]) > 1e-4
    # One key's draw does not depend on the others present.
    alone = perturbations.perturbed_case(task, {"target_offset_m": 0.003}, seed=5)
    np.testing.assert_array_equal(alone[0], target)
    np.testing.assert_array_equal(alone[1], task.cTo)


def test_noise_and_depth_error_set_the_simulate_options():
    task = tasks.table1()
    *_, options = perturbations.perturbed_case(
        task, {"pixel_noise_px": 0.5, "depth_error": 0.2}, seed=3
    )
    assert options["depth_scale"] == pytest.approx(1.2)
    assert (
        options["tolerance_translation"] == perturbations.NOISY_TOLERANCES["tolerance_translation"]
    )
    assert isinstance(options["noise"], vs.PixelNoise)


def _wilson(k, n, z=1.959963984540054):
    # Written out from Wilson (1927), independently of the package's helper.
    p = k / n
    a = p + z * z / (2 * n)
    b = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return (a - b) / (1 + z * z / n), (a + b) / (1 + z * z / n)


def test_run_perturbed_counts_the_seeded_runs_and_their_wilson_interval():
    spec = {"target_offset_m": 0.001}
    rows = perturbations.run_perturbed(
        ["partitioned", "pose_fp"], ["gans_optical_axis_rotation"], spec, seeds=4
    )
    assert [r["scheme"] for r in rows] == ["partitioned", "pose_fp"]
    task = tasks.gans_optical_axis_rotation()
    for r in rows:
        statuses = []
        for seed in range(4):
            target, cTo, cdTo, extra = perturbations.perturbed_case(task, spec, seed)
            kwargs = task.kwargs(r["scheme"], **extra)
            statuses.append(vs.simulate(r["scheme"], target, cTo, cdTo, **kwargs).status)
        assert r["converged"] == statuses.count("converged") and r["runs"] == 4
        counts = status_counts(statuses)
        assert r["statuses"] == "|".join(f"{s}:{n}" for s, n in counts.items())
        low, high = _wilson(r["converged"], 4)
        assert (r["wilson_low"], r["wilson_high"]) == (
            pytest.approx(max(0.0, low), abs=1e-12),
            pytest.approx(min(1.0, high), abs=1e-12),
        )
    by = {r["scheme"]: r for r in rows}
    assert by["pose_fp"]["converged"] == 4  # the pose in F_p does not care where the target is
    assert by["partitioned"]["converged"] < 4  # the partitioned law does


def _partitioned_loop(task, target, gain=0.5, dt=0.04, steps=400):
    """The partitioned law written out: features, v = -lambda A^+ b, the exact SE(3) step."""
    camera = task.camera
    f = vs.PartitionedIbvsFeatures(camera)
    f.set_desired_from_points(vs.transform_points(task.cdTo, target))
    cTo = np.array(task.cTo)
    positions = [np.zeros(3)]
    wTc = np.eye(4)
    for _ in range(steps):
        f.update_from_points(vs.transform_points(cTo, target))
        A, b = f.control_matrix, f.control_error
        twist = -gain * np.linalg.pinv(A) @ b
        step = vs.exp_twist(twist, dt)
        cTo = np.linalg.inv(step) @ cTo
        wTc = wTc @ step
        positions.append(wTc[:3, 3].copy())
    return np.array(positions)


def test_partitioned_swings_sideways_with_the_target_off_axis_as_the_law_written_out():
    rows = perturbations.partitioned_lateral_offset(angles_deg=(60.0, 150.0), offset_m=0.001)
    at60, at150 = rows
    assert at60["centred_status"] == "converged" and at60["centred_sideways_m"] < 1e-6
    assert at60["offset_status"] == "converged"
    assert at150["offset_status"] == "max_time"
    # The same law in numpy (features, pinv, the exact step) swings as far sideways.
    task = tasks.gans_optical_axis_rotation(angle_deg=60.0)
    positions = _partitioned_loop(task, task.target + [0.001, 0.0, 0.0], steps=750)
    sideways = np.max(np.linalg.norm(positions[:, :2], axis=1))  # optical axis = z at the start
    assert sideways == pytest.approx(at60["offset_sideways_m"], rel=1e-3)
    assert sideways > 0.2  # two hundred times the offset


def test_lookalike_is_the_goal_up_to_a_symmetry_of_the_target():
    task = tasks.gans_combined()
    quarter = vs.pose([0, 0, 0], [0, 0, math.pi / 2])
    assert tasks.lookalike(task.cdTo @ quarter, task)
    assert not tasks.lookalike(task.cdTo, task)  # the goal itself
    assert not tasks.lookalike(task.cdTo @ vs.pose([0, 0, 0], [0, 0, math.pi / 4]), task)
    assert not tasks.lookalike(task.cdTo @ vs.pose([0.01, 0, 0], [0, 0, math.pi / 2]), task)
    # The tetrahedron has no quarter-turn symmetry.
    assert not tasks.lookalike(tasks.table1().cdTo @ quarter, tasks.table1())


def test_scoreboard_statuses_lookalike_late_and_the_gantry_wrist():
    rows = tasks.run(
        schemes=("moments", "points3d", "ibvs_depth"),
        tasks=["chaumette_rotation_180", "gans_combined"],
        platforms=("free", "gantry"),
    )
    by = {(r["task"], r["scheme"], r["platform"]): r for r in rows}
    # moments: e = 0 at a quarter turn of the square (the simulate status is max_time).
    assert by[("gans_combined", "moments", "free")]["status"] == tasks.LOOKALIKE_STATUS
    # points3d at the half turn: max_time with e != 0, so not a look-alike.
    assert by[("chaumette_rotation_180", "points3d", "free")]["status"] == "max_time"
    # ibvs_depth at the half turn converges with a longer budget: its time is that run's.
    task = tasks.chaumette_rotation_180()
    late = task.simulate("ibvs_depth", max_time=tasks.LATE_BUDGET_FACTOR * 30.0)
    assert late.converged
    row = by[("chaumette_rotation_180", "ibvs_depth", "free")]
    assert row["status"] == "max_time" and row["time_to_converge_s"] is None
    assert row["converged_late_s"] == pytest.approx(late.metrics["time_to_converge"])
    # The gantry cannot reach the half turn: a yaw of 180 deg against its +-170 deg wrist.
    q, reachable = tasks.gantry_goal_joints(task)
    assert not reachable and abs(math.degrees(q[3])) == pytest.approx(180.0, abs=1e-6)
    assert "yaw 180 deg" in by[("chaumette_rotation_180", "points3d", "gantry")]["note"]
    assert tasks.gantry_goal_joints(tasks.gans_combined())[1]


def test_report_files_with_the_perturbed_section(tmp_path):
    rows = tasks.run(schemes=("ibvs", "moments"), tasks=["gans_combined"], platforms=("free",))
    perturbed = perturbations.run_perturbed(
        ("ibvs", "moments"), ["gans_combined"], {"pixel_noise_px": 0.5}, seeds=2
    )
    partitioned = perturbations.partitioned_lateral_offset(angles_deg=(60.0,))
    files = tasks.write_report(rows, tmp_path, perturbed=perturbed, partitioned=partitioned)
    for name in ("scoreboard.png", "scoreboard.svg", "scoreboard.html", "perturbed.csv"):
        assert name in files and (tmp_path / name).stat().st_size > 0
    html = (tmp_path / "scoreboard.html").read_text()
    assert html.count("<tr>") == 4 and "converged lookalike" in html  # board, perturbed
    moments = next(r for r in perturbed if r["scheme"] == "moments")
    assert f"{moments['converged']}/2<br>[{moments['wilson_low']:.2f}," in html
    report = (tmp_path / "benchmark.md").read_text()
    assert "## Perturbed tasks" in report and "pixel_noise_px = 0.5" in report
    assert "| 60 | 1 | converged |" in report
    assert "Onset: the swing exceeds 100 times the offset from 60 deg." in report
    assert "- free, gans_combined: moments: e = 0 at a pose that looks like the goal" in report


def test_cli_benchmark_seeds(tmp_path, capsys):
    from visualservo.cli import main

    out = tmp_path / "b"
    args = ["benchmark", "--schemes", "ibvs", "--tasks", "table1", "--platforms", "free"]
    assert main([*args, "--seeds", "2", "--out", str(out)]) == 0
    assert (out / "perturbed.csv").exists()
    with pytest.raises(SystemExit):
        main([*args, "--seeds", "-1", "--out", str(out)])
    assert "--seeds: must be >= 0" in capsys.readouterr().err


def test_failed_runs_have_no_path_ratio_and_unmoved_runs_no_motion_metrics():
    task = tasks.chaumette_rotation_180()
    stopped = task.simulate("ellipses")  # the square's circles coincide: singular at once
    assert stopped.status == "singular" and len(stopped.t) == 1
    row = tasks.score(stopped, task)
    assert row["path_ratio"] is None and row["image_path_px"] is None
    assert row["peak_linear_speed_m_s"] is None and row["max_camera_excursion_m"] is None
    # Measured, not motion: the camera is at the goal's position, half a turn away.
    assert row["final_translation_error_m"] == pytest.approx(0.0, abs=1e-12)
    assert row["final_rotation_error_deg"] == pytest.approx(180.0, abs=1e-9)
    diverged = tasks.score(task.simulate("ibvs"), task)
    assert diverged["status"] == "diverged" and diverged["path_ratio"] is None
    assert diverged["max_retreat_m"] > 1.0  # the camera retreats along its axis
    approach = tasks.gans_optical_axis_translation()  # a straight 0.7 m approach
    converged = tasks.score(approach.simulate("pose_fp"), approach)
    assert converged["path_ratio"] == pytest.approx(1.0, abs=1e-3)
