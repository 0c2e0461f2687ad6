"""The classic problem tasks (visualservo.tasks): known outcomes and scoreboard metrics."""

import math

import matplotlib
import numpy as np
import pytest
import visualservo as vs
from visualservo import tasks as benchmarks

matplotlib.use("Agg")


def test_chaumette_180_ibvs_current_L_retreats_along_the_axis_and_fails():
    # Chaumette 1998: at 180 deg about the optical axis the image points move on straight lines
    # through the centre, so the IBVS twist (eq. 2, current L) is a pure backward translation.
    task = benchmarks.chaumette_rotation_180()
    r = task.simulate("ibvs")
    assert r.status == "diverged"
    v = np.asarray(r.velocity)[:-1]  # the last sample has no twist
    assert np.max(np.abs(v[:, 3:])) < 1e-9  # no rotation at all
    assert np.max(np.abs(v[:, :2])) < 1e-9  # no lateral motion
    # Closed form: x = x0 Z0 / Z and x* = -x0, so e = x0 (1 + Z0 / Z) and the least-squares
    # v_z of eq. (2) is -lambda Z (1 + Z / Z0): always backwards, faster as the camera goes.
    depth = np.asarray(r.cTo)[:, 2, 3]
    z0 = depth[0]
    np.testing.assert_allclose(v[:, 2], -0.5 * depth[:-1] * (1 + depth[:-1] / z0), rtol=1e-9)
    np.testing.assert_allclose(depth[1:], depth[:-1] - 0.04 * v[:, 2], rtol=1e-12)
    assert depth[-1] > 9.0 * z0  # the divergence factor of simulate (10)
    row = benchmarks.score(r, task)
    assert row["max_retreat_m"] == pytest.approx(np.max(depth) - depth[0])


def test_chaumette_180_points3d_does_not_rotate_section_2_3_2():
    # Section 2.3.2: with 3D points the rotation speed vanishes at theta = pi exactly; the
    # target is symmetric about the axis, so nothing moves and the run times out.
    task = benchmarks.chaumette_rotation_180()
    r = task.simulate("points3d")
    assert r.status == "max_time"
    # Only rounding noise rotates it (1e-16 rad/s at start; the 180 deg pose is an unstable
    # equilibrium, so it grows, to about 1e-10 rad/s after 30 s).
    omega = np.linalg.norm(np.asarray(r.velocity)[:, 3:], axis=1)
    assert omega[0] < 1e-15 and np.max(omega) < 1e-8
    assert r.final_rotation_error == pytest.approx(math.pi, abs=1e-6)
    # One degree less and the same features rotate and converge.
    near = benchmarks.BenchmarkTask(
        "near",
        "test",
        "179 deg",
        task.target,
        vs.pose([0, 0, 0.6], [0, 0, math.radians(179.0)]),
        task.cdTo,
        task.camera,
    )
    assert near.simulate("points3d").status == "converged"


def test_chaumette_180_pose_fp_converges_about_the_fixed_axis_eq_31():
    task = benchmarks.chaumette_rotation_180()
    r = task.simulate("pose_fp")
    assert r.status == "converged"
    omega = np.asarray(r.velocity)[:, 3:]
    moving = np.linalg.norm(omega, axis=1) > 1e-9
    # eq. (27): the rotation axis is fixed, here the optical axis.
    assert np.max(np.abs(omega[moving, :2])) < 1e-9
    assert np.max(np.linalg.norm(np.asarray(r.wTc)[:, :3, 3] - r.wTc[0][:3, 3], axis=1)) < 1e-9


def test_pbvs_loses_the_target_where_pose_fp_keeps_it():
    task = benchmarks.chaumette_pbvs_field_of_view()
    assert task.simulate("pbvs").status == "left_field_of_view"
    assert task.simulate("pose_fp").status == "converged"


@pytest.mark.parametrize("name", sorted(benchmarks.TASKS))
def test_known_outcomes_and_every_task_starts_in_view(name):
    task = benchmarks.get_task(name)
    for pose in (task.cTo, task.cdTo):
        pixels = task.camera.project(vs.transform_points(pose, task.target))
        assert task.camera.border_distance(pixels) > 0.0
    for scheme, status in task.expected.items():
        assert task.simulate(scheme).status == status, scheme


def test_score_against_closed_forms_on_the_optical_axis_translation():
    # PBVS on a pure translation along the axis: a straight path, first twist -lambda * error.
    task = benchmarks.gans_optical_axis_translation(initial_depth_m=1.2, desired_depth_m=0.5)
    row = benchmarks.score(task.simulate("pbvs"), task)
    assert row["converged"]
    assert row["path_ratio"] == pytest.approx(1.0, abs=1e-3)
    assert row["max_camera_excursion_m"] == pytest.approx(0.7, abs=1e-3)
    assert row["max_retreat_m"] == 0.0
    assert row["peak_linear_speed_m_s"] == pytest.approx(0.5 * 0.7, rel=1e-9)
    assert row["peak_angular_speed_deg_s"] < 1e-9
    # The corners move radially: image path = f * r * (1 / Z* - 1 / Z) per point.
    radius = 0.1 * math.sqrt(2.0)
    expected = task.camera.fx * radius * (1 / 0.5 - 1 / 1.2)
    assert row["image_path_px"] == pytest.approx(expected, abs=0.05)
    assert row["max_feature_excursion_px"] == pytest.approx(task.camera.fx * radius / 0.5, abs=0.05)
    # Without a robot the joint figures do not apply: None, never inf.
    assert row["max_joint_excursion"] is None and row["min_joint_limit_distance"] is None
    # On the gantry the z joint sweeps 0.7 m of its 2 m range.
    gantry = benchmarks.score(task.simulate("pbvs", "gantry"), task)
    assert gantry["max_joint_excursion"] == pytest.approx(0.35, abs=1e-3)


def test_run_and_report(tmp_path):
    rows = benchmarks.run(
        schemes=("ibvs", "pose_fp", "stereo_ibvs"),
        tasks=["chaumette_rotation_180", "table2"],
        platforms=("free",),
    )
    assert len(rows) == 6
    by = {(r["task"], r["scheme"]): r for r in rows}
    assert by[("chaumette_rotation_180", "ibvs")]["status"] == "diverged"
    assert by[("chaumette_rotation_180", "pose_fp")]["converged"]
    # The target is not in view of the rig at the Table 2 goal: a row, not an exception.
    assert by[("table2", "stereo_ibvs")]["status"] == "invalid_setup"
    files = benchmarks.write_report(rows, tmp_path)
    assert all((tmp_path / f).stat().st_size > 0 for f in files)
    report = (tmp_path / "benchmark.md").read_text()
    assert "chaumette_rotation_180" in report and "solved by pose_fp" in report


def test_bad_input_names_the_argument():
    with pytest.raises(ValueError, match="^task: unknown task 'nope'"):
        benchmarks.get_task("nope")
    with pytest.raises(ValueError, match="^scheme:"):
        benchmarks.parse_scheme("ibvs:sideways")
    with pytest.raises(ValueError, match="^scheme:"):
        benchmarks.parse_scheme("ibvz")
    with pytest.raises(ValueError, match="^platform:"):
        benchmarks.run(schemes=("ibvs",), platforms=("boat",))
    with pytest.raises(ValueError, match="^result:"):
        benchmarks.score(benchmarks.table1().simulate("ibvs", record_history=False))


def test_cli_benchmark(tmp_path, capsys):
    from visualservo.cli import main

    out = tmp_path / "b"
    args = ["benchmark", "--schemes", "ibvs", "pose_fp", "--tasks", "chaumette_rotation_180"]
    assert main([*args, "--platforms", "free", "--out", str(out)]) == 0
    assert (out / "scoreboard.png").exists() and (out / "benchmark.md").exists()
    assert "1 of 2 runs converged" in capsys.readouterr().out


def _interaction_matrix(x, depth):
    """L of eq. (3) for normalized points x (n, 2) at depths Z (n,), written out here."""
    u, v = x[:, 0], x[:, 1]
    L = np.zeros((2 * len(depth), 6))
    L[0::2] = np.stack([-1 / depth, 0 * u, u / depth, u * v, -(1 + u * u), v], axis=1)
    L[1::2] = np.stack([0 * u, -1 / depth, v / depth, 1 + v * v, -u * v, -u], axis=1)
    return L


def test_chaumette_local_minimum_ibvs_stops_with_e_in_the_kernel_of_L_eq_2():
    # Chaumette 1998: v = -lambda L^+ e (eq. 2) vanishes where e != 0 lies in Ker L^+ = Ker L^T.
    task = benchmarks.chaumette_local_minimum()
    r = task.simulate("ibvs")
    assert r.status == "max_time"
    desired = task.camera.project(vs.transform_points(task.cdTo, task.target))
    pixels = np.asarray(r.pixels)
    error = np.linalg.norm((pixels - desired).reshape(len(pixels), -1), axis=1)
    speed = np.linalg.norm(np.asarray(r.velocity)[:-1], axis=1)
    # The error stops decreasing at a nonzero value while the camera stops.
    assert error[-1] > 5.0 and error[-1] > 0.1 * error[0]
    tail = int(10.0 / 0.04)  # the last 10 s
    assert np.ptp(error[-tail:]) < 1e-3 * error[-1]
    assert speed[-1] < 1e-5 * speed[0]
    # Far from the goal.
    assert r.final_translation_error > 0.2 and np.degrees(r.final_rotation_error) > 30.0
    # At the final pose, e (normalized coordinates) is in the kernel of L^T, computed here.
    cTo = np.asarray(r.cTo)[-1]
    points = vs.transform_points(cTo, task.target)
    x = points[:, :2] / points[:, 2:]
    goal = vs.transform_points(task.cdTo, task.target)
    e = (x - goal[:, :2] / goal[:, 2:]).ravel()
    L = _interaction_matrix(x, points[:, 2])
    assert np.linalg.norm(L.T @ e) < 1e-6 * np.linalg.norm(L) * np.linalg.norm(e)
    # An attractive minimum, not a saddle: runs from nearby poses come back to the same error.
    rng = np.random.default_rng(4)
    starts = [cTo @ vs.pose(rng.normal(0, 0.01, 3), rng.normal(0, 0.03, 3)) for _ in range(6)]
    near = vs.simulate_many(
        "ibvs", task.target, starts, [task.cdTo], camera=task.camera, gain=0.5, dt=0.04
    )
    assert list(near["status"]) == ["max_time"] * 6
    np.testing.assert_allclose(
        near["final_translation_error"], r.final_translation_error, rtol=1e-3
    )


def test_chaumette_local_minimum_is_scale_invariant_and_the_other_schemes_escape():
    # Scaling the target and every translation leaves the images, hence IBVS, unchanged.
    small, large = benchmarks.chaumette_local_minimum(0.1), benchmarks.chaumette_local_minimum(0.2)
    a, b = small.simulate("ibvs"), large.simulate("ibvs")
    np.testing.assert_allclose(np.asarray(a.pixels), np.asarray(b.pixels), atol=1e-6)
    assert b.final_translation_error == pytest.approx(2 * a.final_translation_error, rel=1e-6)
    # The schemes that escape it, free-flying and on both robots.
    for platform in benchmarks.PLATFORMS:
        for scheme in ("ibvs:desired", "ibvs:mean", "ibvs_depth", "points3d", "pose_fp", "pbvs"):
            assert small.simulate(scheme, platform).status == "converged", (scheme, platform)
        assert small.simulate("ibvs", platform).status == "max_time"


def test_pa10_starts_centred_so_the_table_tasks_stay_within_reach():
    # From home the Table 1 / Table 2 goals put the wrist centre beyond a2 + d4: the elbow
    # straightened (q3 -> 0) and every scheme ended robot_singular. Centred, both ends are in
    # reach and the outcomes are the free-flying ones.
    arm = vs.Pa10Arm()
    reach = arm.a2 + arm.d4
    for name in ("table1", "table2"):
        task = benchmarks.get_task(name)
        robot = task.robot("pa10")
        wTc0 = np.asarray(robot.bTe)
        for wTc in (wTc0, wTc0 @ np.asarray(task.cTo) @ vs.inverse(task.cdTo)):
            wrist = wTc[:3, 3] - arm.d6 * wTc[:3, 2]
            assert np.linalg.norm(wrist - [0, 0, arm.d1]) < reach - 0.05
        home = np.asarray(vs.Pa10Arm().bTe) @ np.asarray(task.cTo) @ vs.inverse(task.cdTo)
        wrist = home[:3, 3] - arm.d6 * home[:3, 2]
        assert np.linalg.norm(wrist - [0, 0, arm.d1]) > reach  # why home failed
        for scheme in ("ibvs", "ibvs_depth", "points3d", "pose_fp", "pbvs"):
            assert task.simulate(scheme, "pa10").status == task.simulate(scheme).status, scheme


def test_paper_tasks_on_the_robots_agree_with_the_reproduction():
    from visualservo.paper import experiments

    # Tables 1 and 2 with the reproduction's sensing: the suite's gantry run is the
    # reproduction's run (same robot, same start), and the PA-10 reaches the same outcome.
    setup = experiments.MonocularSetup()
    sensing = {k: v for k, v in setup.kwargs().items() if k not in ("camera", "robot")}
    for name, experiment in (("table1", "pixels_and_depth"), ("table2", "object_pose")):
        task = benchmarks.get_task(name)
        reproduced = getattr(experiments, experiment)(setup)
        for scheme, expected in reproduced.items():
            gantry = task.simulate(scheme, "gantry", **sensing)
            assert (gantry.status, gantry.iterations) == (expected.status, expected.iterations)
            np.testing.assert_array_equal(np.asarray(gantry.q), np.asarray(expected.q))
            assert task.simulate(scheme, "pa10", **sensing).status == expected.status, scheme
    # The stereo task on the PA-10 with the reproduction's options is the reproduction's run.
    task = benchmarks.stereo_experiment()
    stereo = experiments.StereoSetup()
    reproduced = experiments.stereo(stereo)
    for label, scheme, gain in experiments.STEREO_RUNS:
        options = {k: v for k, v in stereo.kwargs(gain).items() if k not in ("rig", "robot")}
        options.pop("eTc")
        r = task.simulate(scheme, "pa10", **options)
        assert (r.status, r.iterations) == (reproduced[label].status, reproduced[label].iterations)
        np.testing.assert_array_equal(np.asarray(r.q), np.asarray(reproduced[label].q))


def test_stereo_task_docstring_gives_the_square_it_builds():
    import re

    task = benchmarks.stereo_experiment()
    side_cm = float(re.search(r"the (\d+) cm\s+square", benchmarks.stereo_experiment.__doc__)[1])
    extent = np.ptp(task.target[:, :2], axis=0)  # the corners' spread in the square's plane
    np.testing.assert_allclose(extent, [side_cm / 100, side_cm / 100], rtol=1e-12)


def test_literature_column_and_the_reason_of_each_disagreement(tmp_path):
    from visualservo import _task_literature as literature

    rows = benchmarks.run(
        schemes=["ibvs", "pbvs"],
        tasks=["chaumette_local_minimum", "table2"],
        platforms=["free", "gantry"],
    )
    for r in rows:
        entry = literature.expected(r["task"], r["scheme"], r["platform"])
        if entry is None:
            assert r["literature"] is None and r["agrees_with_literature"] is None
            continue
        assert entry[2] in r["literature"]
        # Agreement from the statuses, independently of `agrees`.
        outcome = entry[0]
        wanted = {"converges": "converged", "local_minimum": "max_time"}.get(outcome, outcome)
        assert r["agrees_with_literature"] == (r["status"] == wanted)
    benchmarks.write_report(rows, tmp_path)
    md = (tmp_path / "benchmark.md").read_text()
    section = md[md.index("## Against the literature") :]
    listed = [r for r in rows if r["literature"]]
    assert (
        f"{sum(r['agrees_with_literature'] for r in listed)} of {len(listed)} runs agree" in section
    )
    for r in listed:
        line = next(
            x
            for x in section.splitlines()
            if x.startswith(f"| {r['task']} | {r['platform']} | {r['scheme']} |")
        )
        if r["agrees_with_literature"]:
            assert line.endswith("| yes |  |")
        else:
            # The reason quotes the run's own metrics.
            assert f"ends {r['status']}" in line
            if r["status"] == "converged" and r["literature"].startswith("loses the target"):
                assert f"{r['min_border_distance_px']:.0f} px inside the image" in line
    with pytest.raises(ValueError, match="outcome"):
        literature.agrees("wins", "converged")
    html = (tmp_path / "scoreboard.html").read_text()
    assert ("disagrees with the literature" in html) == any(
        r["agrees_with_literature"] is False for r in rows
    )
