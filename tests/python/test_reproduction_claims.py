"""The reproduction's statements about the paper's analytic results, and its figures.

Each test checks a property against an independent computation (lambda sin(theta), a
straight segment, the closed forms of eqs. 26 and 35, textbook Wilson intervals), not the
report's wording.
"""

import math

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest
import visualservo as vs
from visualservo import paper, plotting
from visualservo.paper import _setups, experiments
from visualservo.paper.experiments import _analytic, _sweeps


def test_eq20_rotation_speed_is_lambda_sin_theta_for_the_tetrahedron_section_2_3_2():
    rows = _analytic.rotation_speed_rows(gain=0.7)
    tet = [r for r in rows if r["target"] == "tetrahedron"]
    for r in tet:
        assert r["omega_rad_s"] == pytest.approx(0.7 * math.sin(math.radians(r["theta_deg"])),
                                                 abs=1e-12)  # fmt: skip
    half_turn = next(r for r in tet if r["theta_deg"] == 180.0)
    assert half_turn["omega_rad_s"] < 1e-12  # no rotation at theta = pi


def test_eq20_is_not_exact_for_the_square_at_the_half_turn():
    rows = _analytic.rotation_speed_rows(gain=0.5)
    square = {r["theta_deg"]: r for r in rows if r["target"] == "square"}
    assert square[180.0]["omega_rad_s"] > 0.1
    assert square[5.0]["relative_error"] < 1e-3  # close for small rotations (eq. 10)


def test_eq11_centroid_straight_and_eqs26_35_closed_forms_on_the_table1_task():
    paths = _analytic.predicted_paths(
        _setups.MonocularSetup(),
        _setups.TASKS["pixels_and_depth"],
        schemes=("ibvs", "ibvs_depth", "points3d", "pose_fp"),
    )
    for scheme in ("ibvs_depth", "points3d", "pose_fp"):
        assert paths[scheme]["result"].status == "converged"
        assert paths[scheme]["line_deviation_mm"] < 1.0
    assert paths["ibvs"]["line_deviation_mm"] > 50.0
    # Independent check of the straightness: every centroid sample on the start-goal line.
    c = paths["points3d"]["centroid_c"]
    span = c[-1] - c[0]
    offsets = c - c[0]
    perp = offsets - np.outer(offsets @ span / (span @ span), span)
    assert np.linalg.norm(perp, axis=1).max() < 1e-3
    assert paths["pose_fp"]["max_position_error_mm"] < 1.0
    assert paths["pose_fp"]["max_camera_error_mm"] < 3.0


@pytest.mark.parametrize(
    ("k", "n", "low", "high"),
    # Textbook values (Wilson 1927; Newcombe 1998, table I, method 3).
    [(5, 10, 0.2366, 0.7634), (0, 8, 0.0, 0.3244), (8, 8, 0.6756, 1.0), (81, 263, 0.2553, 0.3662)],
)
def test_wilson_interval_matches_published_values(k, n, low, high):
    lo, hi = _sweeps.wilson_interval(k, n)
    assert lo == pytest.approx(low, abs=1e-4)
    assert hi == pytest.approx(high, abs=1e-4)


@pytest.fixture(scope="module")
def table1_runs():
    cTo = vs.inverse(paper.TABLE1_INITIAL_oTc)
    cdTo = vs.inverse(paper.TABLE1_DESIRED_oTc)
    camera = paper.monocular_camera()
    target = vs.targets.tetrahedron(0.1)
    runs = [vs.simulate(s, target, cTo, cdTo, camera=camera) for s in ("ibvs", "points3d")]
    desired = camera.project(vs.transform_points(cdTo, target))
    return runs, desired, target, cTo, cdTo


def test_image_figure_has_legend_units_desired_marks_and_zoom(table1_runs):
    runs, desired, *_ = table1_runs
    fig, ax = plt.subplots()
    plotting.plot_image_trajectories(runs[0], ax, desired=desired, zoom=True)
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert {"start", "end of run", "desired"} <= set(labels)
    assert "(px)" in ax.get_xlabel() and "(px)" in ax.get_ylabel()
    assert any(t.get_text() == "P1" for t in ax.texts)
    assert len(ax.child_axes) == 1  # the zoom inset
    plt.close(fig)


def test_3d_figure_has_equal_aspect_start_goal_and_straight_line(table1_runs):
    runs, _, target, cTo, cdTo = table1_runs
    wTo = np.asarray(runs[0].wTc[0]) @ cTo
    fig = plt.figure()
    ax = fig.add_subplot(111, projection="3d")
    plotting.plot_camera_trajectories(runs, ax, target=target, wTo=wTo, goal=wTo @ vs.inverse(cdTo))
    spans = [np.ptp(ax.get_xlim()), np.ptp(ax.get_ylim()), np.ptp(ax.get_zlim())]
    assert max(spans) == pytest.approx(min(spans), rel=1e-9)
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert {"start", "goal", "straight line"} <= set(labels)
    for label in (ax.get_xlabel(), ax.get_ylabel(), ax.get_zlabel()):
        assert "(m)" in label
    plt.close(fig)


def test_velocity_and_error_axes_carry_units_and_spikes_are_reported(table1_runs):
    runs, desired, *_ = table1_runs
    fig, axes = plt.subplots(3)
    a = plotting.plot_velocity(runs[0], axes[0])
    assert a.get_ylabel() == "v (mm/s)"
    assert any("deg/s" in other.get_ylabel() for other in fig.axes if other is not a)
    plotting.plot_feature_errors(runs[0], axes[1])
    assert "(px)" in axes[1].get_ylabel()
    plotting.plot_pixel_errors(runs[1], desired, axes[2])
    assert axes[2].get_ylabel() == "pixel error (px)"
    plt.close(fig)
    # A run with one huge sample: the scale is set by the others and the spike is counted.
    fig, ax = plt.subplots()
    values = np.r_[np.linspace(-1.0, 1.0, 400), 1e4]
    ax.set_ylabel("v (mm/s)")
    plotting._robust_limits(values, ax)
    assert ax.get_ylim()[1] < 10.0
    assert any("off scale" in t.get_text() for t in ax.texts)
    plt.close(fig)


def test_plots_refuse_a_run_without_history():
    cTo = vs.inverse(paper.TABLE1_INITIAL_oTc)
    cdTo = vs.inverse(paper.TABLE1_DESIRED_oTc)
    r = vs.simulate(
        "ibvs", vs.targets.tetrahedron(0.1), cTo, cdTo, camera=paper.monocular_camera(),
        record_history=False,
    )  # fmt: skip
    for plot in (plotting.plot_velocity, plotting.plot_feature_errors):
        with pytest.raises(ValueError, match="record_history"):
            plot(r)


def test_stereo_findings_feasibility_literal_reading_and_diagnosis():
    from visualservo.paper.experiments import _stereo_findings as sf

    setup = _setups.StereoSetup(motion_samples=3000)
    feas = sf.feasibility_by_tilt(setup)
    assert sum(r["candidates"] for r in feas) == 3000
    assert all(r["feasible"] <= r["candidates"] for r in feas)
    # The literal roll-pitch-yaw reading: its axis is 85.9 deg off the optical axis (independent
    # computation from the rotation matrix), and it never keeps the square in view.
    lit = sf.literal_reading(setup, directions=300)
    R = (
        vs.rotation([0, 0, math.radians(50)])
        @ vs.rotation([0, math.radians(57), 0])
        @ vs.rotation([math.radians(72), 0, 0])
    )
    axis = vs.thetau(R) / np.linalg.norm(vs.thetau(R))
    assert lit["tilt_deg"] == pytest.approx(math.degrees(math.acos(abs(axis[2]))), abs=1e-9)
    assert lit["best_border_px"] < 0
    d = sf.disparity_diagnosis(setup, count=2)
    for s in d["summary"]:
        sel = [r for r in d["rows"] if r["variant"] == s["variant"] and r["scheme"] == s["scheme"]]
        assert s["converged"] == sum(r["status"] == "converged" for r in sel)
    sat = [r for r in d["rows"] if r["variant"] == "noisy, saturated twist"]
    assert max(r["peak_speed_m_s"] for r in sat) <= 0.25 + 1e-9


def _border_of_history(result, camera, target):
    """Closest approach of the true image of the target to the border over a run, projected
    from the pose history (the recorded pixels are the noisy, quantized measurements)."""
    return min(
        camera.border_distance(camera.project(vs.transform_points(cTo, target)))
        for cTo in np.asarray(result.cTo)
    )


def test_border_sweep_against_the_run_history_and_the_views():
    from visualservo.paper.experiments import _border

    setup = _setups.MonocularSetup()
    cTo, cdTo = _setups.TASKS["pixels_and_depth"]
    rows = _border.border_sweep("focal_px", [500.0, 1400.0], seeds=(3,), schemes=("ibvs", "pbvs"))
    for r in rows:
        cell = _setups.MonocularSetup(focal_px=r["value"])
        camera = cell.camera()
        run = vs.simulate(r["scheme"], cell.target(), cTo, cdTo, **cell.kwargs(seed=3))
        # The views: the target's image border distance at the start and at the goal.
        for key, T in (("start_border_px", cTo), ("desired_border_px", cdTo)):
            image = camera.project(vs.transform_points(T, cell.target()))
            assert r[key] == pytest.approx(camera.border_distance(image))
        closest = _border_of_history(run, camera, cell.target())
        if run.converged:
            assert r["closest_px"] == pytest.approx(closest, abs=1e-9)
            assert r["towards_border_px"] == pytest.approx(
                min(r["start_border_px"], r["desired_border_px"]) - closest
            )
            assert r["failed_closest_px"] is None
        else:  # failed runs kept apart
            assert r["closest_px"] is None
            assert r["failed_closest_px"] == pytest.approx(run.metrics["min_border_distance"])
        assert r["left_view"] == int(run.status == "left_field_of_view")
    # The centroid's angle off the optical axis, independently.
    g = _border.view_geometry(setup.target(), cdTo, setup.camera())
    c = vs.transform_points(cdTo, setup.target()).mean(axis=0)
    assert g["off_axis_deg"] == pytest.approx(
        math.degrees(math.acos(c[2] / np.linalg.norm(c))), abs=1e-9
    )


def test_table1_border_statement_holds_for_pbvs_not_for_the_paper_schemes():
    """Report section 1: with the defaults the paper's schemes keep the target within 10 % of the
    views' margin while PBVS brings it much nearer, and PBVS leaves the view at a focal length
    where the desired view still holds the target."""
    from visualservo.paper.experiments import _border

    rows = _border.border_sweep("focal_px", [500.0, 1400.0], seeds=(1, 2))
    at = {(r["scheme"], r["value"]): r for r in rows}
    margin = min(at[("ibvs", 500.0)]["start_border_px"], at[("ibvs", 500.0)]["desired_border_px"])
    for scheme in _setups.MONOCULAR_SCHEMES["pixels_and_depth"]:
        assert at[(scheme, 500.0)]["towards_border_px"] < 0.1 * margin
        assert at[(scheme, 1400.0)]["left_view"] == 0
    assert at[("pbvs", 500.0)]["towards_border_px"] > 0.2 * margin
    assert at[("pbvs", 1400.0)]["left_view"] == 2
    assert at[("pbvs", 1400.0)]["desired_border_px"] > 0
    assert _border.first_crossing(rows, "pbvs") == (1400.0, 1.0)
    assert _border.first_crossing(rows, "ibvs")[0] is None


def test_stereo_3d_point_path_ratio_is_mostly_measurement_noise():
    """Report section 2: the 3D-point rig path is straight with exact pixels; noise lengthens it."""
    from visualservo.paper.experiments import _runs

    setup = _setups.StereoSetup()
    noisy = _runs.stereo(setup)["points3d"]
    exact = _runs.stereo(setup, noise=False, quantized=False)["points3d"]
    assert noisy.converged and exact.converged
    # Independent path length from the history.
    positions = np.asarray(exact.wTc)[:, :3, 3]
    length = np.linalg.norm(np.diff(positions, axis=0), axis=1).sum()
    assert length / exact.metrics["straight_distance"] == pytest.approx(exact.path_ratio, rel=1e-6)
    assert abs(exact.path_ratio - 1.0) < 0.02
    assert noisy.path_ratio > exact.path_ratio + 0.2


def test_pose_noise_explains_the_tolerances():
    """Report introduction: POSIT from 1-px pixels misses the pose by millimetres (so 0.1 mm
    could never be met); with exact pixels it is exact."""
    from visualservo.paper.experiments import _pose_noise

    cdTo = _setups.TASKS["pixels_and_depth"][1]
    noisy = _pose_noise.pose_noise(cdTo, draws=50)
    assert noisy["translation_median_mm"] > 10 * 0.1
    assert noisy["translation_p95_mm"] >= noisy["translation_median_mm"]
    exact = _pose_noise.pose_noise(
        cdTo, _setups.MonocularSetup(noise_px=0.0, quantization=0.0), draws=3
    )
    assert exact["translation_p95_mm"] < 1e-6
    assert exact["rotation_p95_deg"] < 1e-6


def test_table2_origin_image_path_ibvs_straighter_than_pose_fp():
    """Report section 3: in space pose_fp keeps the object origin on the straighter path, in the
    image IBVS does (brute-force distance to the segment, independent of origin_deviations)."""
    from visualservo.paper.experiments import _runs

    setup = _setups.MonocularSetup()
    camera = setup.camera()
    dev = {}
    for s in ("ibvs", "pose_fp"):
        origin = np.asarray(_runs.run_monocular("object_pose", s, setup).cTo)[:, :3, 3]
        image = camera.project(origin)
        a, b = image[0], image[-1]
        t = np.linspace(0.0, 1.0, 4001)
        segment = a + np.outer(t, b - a)
        dev[s] = max(np.min(np.linalg.norm(segment - p, axis=1)) for p in image)
    assert dev["ibvs"] < dev["pose_fp"]


def test_border_figure_has_legend_units_views_and_failed_runs_apart(monkeypatch, tmp_path):
    from visualservo.paper.experiments import _border

    captured = {}

    def keep(fig, out, name):
        captured["fig"] = fig
        return [f"{name}.png"]

    monkeypatch.setattr(_border, "_save", keep)  # _border imports it from _figures
    rows = _border.border_sweep("focal_px", [500.0, 1400.0], seeds=(1,), schemes=("ibvs", "pbvs"))
    _border.figure_border({"focal_px": rows}, tmp_path, "border")
    ax = captured["fig"].axes[0]
    labels = {t.get_text() for t in ax.get_legend().get_texts()}
    assert {"start view", "desired view", "image border", "pbvs: left the view"} <= labels
    assert "(px)" in ax.get_ylabel() and "(px)" in ax.get_xlabel()
    # The converged curve of PBVS has no point where it left the view (kept apart).
    line = next(li for li in ax.get_lines() if li.get_label() == "pbvs (converged)")
    assert np.isnan(np.asarray(line.get_ydata(), dtype=float)[1])
    plt.close(captured["fig"])


def test_library_tolerances_are_simulates_defaults():
    """The report quotes simulate's default tolerances: a noise-free run with the defaults stops
    as soon as both errors are within them (an exponential decay at lambda dt = 0.02 per step:
    the error that stops the run is within a few % of its tolerance)."""
    cTo, cdTo = _setups.TASKS["pixels_and_depth"]
    s = _setups.MonocularSetup()
    r = vs.simulate("points3d", s.target(), cTo, cdTo, camera=s.camera())
    tol = _setups.LIBRARY_TOLERANCES
    t_err, r_err = r.metrics["final_translation_error"], r.metrics["final_rotation_error"]
    assert r.converged and t_err < tol["tolerance_translation"]
    assert r_err < tol["tolerance_rotation"]
    ratio = max(t_err / tol["tolerance_translation"], r_err / tol["tolerance_rotation"])
    assert ratio > 0.9


def test_table1_image_paths_more_curved_with_3d_features_fig2():
    """Report section 1 (the paper's Fig. 2): the largest distance of an image point from its
    straight start-goal image segment is larger with depth and with 3D points than with image
    points; computed here from the true poses, independently of the run's metric."""
    from visualservo.paper.experiments import _runs

    setup = _setups.MonocularSetup()
    camera, target = setup.camera(), setup.target()
    cTo, cdTo = _setups.TASKS["pixels_and_depth"]
    goal = camera.project(vs.transform_points(cdTo, target))
    bulge = {}
    for s in _setups.MONOCULAR_SCHEMES["pixels_and_depth"]:
        r = _runs.run_monocular("pixels_and_depth", s, setup)
        images = np.stack([camera.project(vs.transform_points(T, target)) for T in r.cTo])
        start = images[0]
        worst = 0.0
        for i in range(len(target)):
            span = goal[i] - start[i]
            off = images[:, i] - start[i]
            t = np.clip(off @ span / (span @ span), 0.0, 1.0)
            worst = max(worst, np.linalg.norm(off - np.outer(t, span), axis=1).max())
        bulge[s] = worst
        assert r.metrics["max_pixel_excursion"] == pytest.approx(worst, rel=0.05, abs=0.5)
    assert bulge["ibvs_depth"] > bulge["ibvs"] and bulge["points3d"] > bulge["ibvs"]


def test_fov_search_counts_and_criterion():
    """Report section 3: the seeded search's counts are consistent (PBVS-lost cases among the
    admissible tasks, the full Fig. 9 outcome among those) and carry Wilson intervals."""
    from visualservo.paper.experiments import _fov_search

    out = _fov_search.fov_search(count=12)
    assert out["count"] == 12 and 0 < out["admissible"] <= 12
    assert out["fov_cases"] <= out["pbvs_lost"] <= out["admissible"]
    assert out["pbvs_lost_interval"] == pytest.approx(
        _sweeps.wilson_interval(out["pbvs_lost"], out["admissible"])
    )
    # Deterministic for a seed.
    assert _fov_search.fov_search(count=12) == out
    # FOV_CASE_TASK meets the criterion's margin.
    setup = _setups.MonocularSetup(focal_px=_setups.FOV_CASE_FOCAL_PX)
    border = _setups.desired_border_distance(
        setup.target(), _setups.FOV_CASE_TASK[1], setup.camera()
    )
    assert border >= _fov_search.FOV_SEARCH_MARGIN_PX


def test_noise_free_slow_stereo_run_stalls_in_a_quantization_dead_zone():
    from visualservo.paper.experiments import _stereo_findings as sf

    setup = _setups.StereoSetup()
    motion = experiments.stereo_motion(setup)
    runs = experiments.stereo(setup, noise=False)
    run = runs["stereo_ibvs_lambda0.1"]
    s = sf.stall(run, motion["cdTo"])
    assert s["status"] == run.status
    t, e = np.asarray(run.t), np.linalg.norm(np.asarray(run.error), axis=1)
    after = t >= s["constant_since_s"]
    # The error norm is the same from then on, and it changed just before.
    np.testing.assert_allclose(e[after], e[-1], rtol=1e-9)
    assert abs(e[~after][-1] - e[-1]) > 1e-9 * e[-1]
    final = np.asarray(motion["cdTo"]) @ vs.inverse(np.asarray(run.cTo)[-1])
    assert s["translation_error_mm"] == pytest.approx(1000 * np.linalg.norm(final[:3, 3]))
    if run.status == "max_time":
        # Stalled outside the tolerance, with a budget long enough for lambda = 0.1.
        assert s["translation_error_mm"] > 1000 * setup.tolerance_translation
        assert t[-1] - s["constant_since_s"] > 10.0


def test_literal_reading_is_infeasible_at_every_desired_depth_tried():
    from visualservo.paper.experiments import _stereo_findings as sf

    lit = sf.literal_reading(directions=200)
    assert lit["desired_depth_m"] == 0.5
    assert set(lit["by_depth"]) == set(sf.LITERAL_DEPTHS_M)
    assert lit["by_depth"][0.5] == lit["best_border_px"]
    # Independently: the rig's border distance of both images for one direction at each depth
    # is never above the reported best (the best over the seeded directions).
    rig = paper.stereo_rig()
    square = vs.targets.square(paper.STEREO_SQUARE_SIDE_M, center=True)
    R = (
        vs.rotation([0, 0, math.radians(50)])
        @ vs.rotation([0, math.radians(57), 0])
        @ vs.rotation([math.radians(72), 0, 0])
    )
    for depth, best in lit["by_depth"].items():
        cdTo = vs.pose([0.0, 0.0, depth], [0.0, 0.0, 0.0])
        for d in np.eye(3):
            dTc = np.eye(4)
            dTc[:3, :3], dTc[:3, 3] = R, 0.25 * d
            points = vs.transform_points(vs.inverse(dTc) @ cdTo, square)
            if np.any(points[:, 2] <= 0):
                continue
            left, right = rig.project(points)
            border = min(rig.camera.border_distance(left), rig.camera.border_distance(right))
            assert border <= best + 1e-9 or best is None
        assert best is None or best < 0
