"""The figures, rendered and checked for what can be checked: every data axis labelled with a
unit, no text box overlapping another, legends outside the axes or off every data point, an
SVG beside every PNG, one colour per scheme across figures."""

import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.figure
import numpy as np
import pandas as pd
import pytest
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.text import Text
from visualservo import campaign, palette, tasks
from visualservo.paper.experiments import _figures

UNIT = re.compile(r"\(.+\)")


@pytest.fixture
def saved(monkeypatch):
    """The figures saved while the test runs: {file name: figure}."""
    figures = {}
    original = matplotlib.figure.Figure.savefig

    def record(self, fname, *args, **kwargs):
        figures[str(fname).rsplit("/", 1)[-1]] = self
        return original(self, fname, *args, **kwargs)

    monkeypatch.setattr(matplotlib.figure.Figure, "savefig", record)
    return figures


def _undrawn_tick_labels(fig):
    """Tick labels at locations outside the view limits (matplotlib makes them, never draws)."""
    out = set()
    for ax in fig.axes:
        pairs = [(ax.xaxis, ax.get_xbound()), (ax.yaxis, ax.get_ybound())]
        if hasattr(ax, "zaxis"):
            pairs.append((ax.zaxis, ax.get_zbound()))
        for axis, bound in pairs:
            low, high = min(bound), max(bound)
            pad = 1e-9 * max(1.0, abs(high - low))
            for tick in axis.get_major_ticks() + axis.get_minor_ticks():
                loc = tick.get_loc()
                if loc is None or not (low - pad <= loc <= high + pad):
                    out.update({id(tick.label1), id(tick.label2)})
    return out


def _texts(fig, renderer):
    undrawn = _undrawn_tick_labels(fig)
    out = []
    for t in fig.findobj(Text):
        if not t.get_visible() or not t.get_text().strip() or id(t) in undrawn:
            continue
        if t.axes is not None and not t.axes.get_visible():
            continue
        box = t.get_window_extent(renderer)
        if box.width > 0 and box.height > 0:
            out.append((t, box))
    return out


def _overlaps(a, b, slack=1.0):
    return min(a.x1, b.x1) - max(a.x0, b.x0) > slack and min(a.y1, b.y1) - max(a.y0, b.y0) > slack


def check_figure(fig, cell_texts=False):
    """Asserts the checkable properties of a rendered figure."""
    canvas = FigureCanvasAgg(fig)  # a closed figure keeps no canvas of its own
    canvas.draw()
    renderer = canvas.get_renderer()
    width, height = fig.bbox.width, fig.bbox.height
    texts = _texts(fig, renderer)
    for t, box in texts:  # nothing clipped at the figure's edge
        assert box.x0 >= -1 and box.y0 >= -1, t.get_text()
        assert box.x1 <= width + 1 and box.y1 <= height + 1, t.get_text()
    boxes = [
        (t, b) for t, b in texts if not (cell_texts and t.axes is not None and t in t.axes.texts)
    ]
    for i, (t, a) in enumerate(boxes):
        for u, b in boxes[i + 1 :]:
            assert not _overlaps(a, b), f"'{t.get_text()}' overlaps '{u.get_text()}'"
    data_axes = [ax for ax in fig.axes if ax.get_visible() and (ax.lines or ax.collections)]
    for ax in data_axes:
        if ax.get_xticklabels() and any(tl.get_text() for tl in ax.get_xticklabels()):
            assert UNIT.search(ax.get_xlabel()), f"x label without unit: '{ax.get_xlabel()}'"
        assert (
            UNIT.search(ax.get_ylabel())
            or not ax.get_yticklabels()[0].get_text()
            or any(
                UNIT.search(other.get_ylabel()) for other in fig.axes if other.bbox.y0 == ax.bbox.y0
            )
        ), f"y label without unit: '{ax.get_ylabel()}'"
    legends = list(fig.legends) + [ax.get_legend() for ax in fig.axes if ax.get_legend()]
    for legend in legends:
        box = legend.get_window_extent(renderer)
        for ax in data_axes:
            if legend in fig.legends:
                assert not _overlaps(box, ax.bbox), "a figure legend over an axes"
                continue
            if legend.axes is not ax:
                continue
            for line in ax.lines:
                xy = ax.transData.transform(np.asarray(line.get_xydata(), dtype=float))
                xy = xy[np.all(np.isfinite(xy), axis=1)]
                inside = (
                    (xy[:, 0] > box.x0)
                    & (xy[:, 0] < box.x1)
                    & (xy[:, 1] > box.y0)
                    & (xy[:, 1] < box.y1)
                )
                assert not inside.any(), f"the legend covers data of '{line.get_label()}'"


def _svg_beside_every_png(files):
    pngs = {f[:-4] for f in files if f.endswith(".png")}
    svgs = {f[:-4] for f in files if f.endswith(".svg")}
    assert pngs and pngs <= svgs, pngs - svgs


def test_scoreboard_figure(tmp_path, saved):
    rows = tasks.run(
        schemes=("ibvs", "moments", "pose_fp"),
        tasks=["chaumette_rotation_180", "gans_combined"],
        platforms=("free", "gantry"),
    )
    files = tasks.write_report(rows, tmp_path)
    _svg_beside_every_png(files)
    fig = saved["scoreboard.png"]
    check_figure(fig, cell_texts=True)
    cells = [t.get_text() for ax in fig.axes for t in ax.texts]
    assert "converged\nlookalike" in cells and "diverged" in cells  # full names, no cuts
    assert min(t.get_fontsize() for ax in fig.axes for t in ax.texts) >= 6.5


def _summary():
    rows = []
    for task in ("table1", "around_table1"):
        for scheme in ("ibvs", "points3d", "pose_fp"):
            for level in (0.0, 0.1, 0.2, 0.3):
                rate = 1.0 if scheme != "ibvs" else 1.0 - level
                rows.append(
                    {
                        "scheme": scheme,
                        "task": task,
                        "perturbation": "focal",
                        "level": level,
                        "rate": rate,
                        "rate_low": max(0.0, rate - 0.1),
                        "rate_high": min(1.0, rate + 0.05),
                        "time_to_converge_median": 13.0 + 5 * level,
                        "time_to_converge_low": 12.5 + 5 * level,
                        "time_to_converge_high": 13.5 + 5 * level,
                    }
                )
    return pd.DataFrame(rows)


def test_campaign_figure(tmp_path, saved):
    files = campaign.plot(_summary(), tmp_path, units={"focal": "relative"})
    _svg_beside_every_png(files)
    fig = saved["perturbation_focal.png"]
    check_figure(fig)
    lines = [line for ax in fig.axes for line in ax.lines if line.get_label() == "pose_fp"]
    assert lines and lines[0].get_color() == palette.scheme_color("pose_fp")
    # Equal curves (points3d and pose_fp at 1.0) are offset sideways, so both stay visible.
    first = fig.axes[0].lines
    xs = {line.get_label(): line.get_xdata()[0] for line in first}
    assert xs["points3d"] != xs["pose_fp"]


def test_sweep_figure(tmp_path, saved):
    rows = []
    for scheme in ("ibvs", "points3d", "pose_fp"):
        for value in (300.0, 500.0, 800.0):
            rows.append(
                {
                    "scheme": scheme,
                    "value": value,
                    "converged": 1.0 if scheme != "ibvs" else value / 800.0,
                    "converged_low": 0.8,
                    "converged_high": 1.0,
                    "status": "converged",
                    "min_border_distance_px": 40.0 + value / 20,
                    "min_joint_limit_distance": 0.3,
                    "path_ratio": 1.1,
                    "desired_border_px": 50.0,
                }
            )
    files = _figures._figure_sweep(rows, "table1", "focal_px", tmp_path, "sweep_focal")
    _svg_beside_every_png(files)
    fig = saved["sweep_focal.png"]
    check_figure(fig)
    colours = {line.get_label(): line.get_color() for line in fig.axes[0].lines}
    assert colours["pose_fp"] == palette.scheme_color("pose_fp")


def test_palette_is_one_colour_per_scheme():
    names = [n for n in palette.SCHEME_COLORS if ":" not in n]
    assert len({palette.scheme_color(n) for n in names}) == len(names)
    assert palette.scheme_color("pose_fp (converged)") == palette.scheme_color("pose_fp")
    assert palette.scheme_color("a_new_scheme") == palette.scheme_color("a_new_scheme")
    with pytest.raises(TypeError, match="^name:"):
        palette.scheme_color(3)


def test_analytic_predicted_paths_figure(tmp_path, saved):
    from visualservo.paper._setups import TASKS, MonocularSetup
    from visualservo.paper.experiments import _analytic

    paths = _analytic.predicted_paths(
        MonocularSetup(), TASKS["pixels_and_depth"], schemes=("ibvs_depth", "pose_fp")
    )
    files = _analytic.figure_predicted_paths(paths, tmp_path, "analytic_predicted_paths")
    _svg_beside_every_png(files)
    fig = saved["analytic_predicted_paths.png"]
    check_figure(fig)
    for ax in fig.axes:  # 3D axes: a unit on each of the three
        assert all(UNIT.search(label) for label in (ax.get_xlabel(), ax.get_ylabel()))
        assert UNIT.search(ax.get_zlabel())
    assert len(fig.legends) == 2  # one per panel, below them (check_figure: off the axes)
    widths = [line.get_linewidth() for line in fig.axes[0].lines[:2]]
    assert widths[0] > widths[1]  # coinciding paths: the first drawn wider, visible beneath


def _robustness_summary():
    rows = []
    for pert, levels in (("focal_length", (0.0, 0.2, 0.4)), ("pixel_noise", (1.0, 2.0, 4.0))):
        for scheme in ("stereo_ibvs", "points3d", "stereo_disparity"):
            for level in levels:
                # Two schemes at 1.0 everywhere: their curves coincide unless offset.
                rate = 1.0 if scheme != "stereo_disparity" else max(0.0, 1.0 - level / 4)
                n = 20
                rows.append(
                    {
                        "scheme": scheme,
                        "task": "stereo_motion",
                        "perturbation": pert,
                        "level": level,
                        "runs": n,
                        "converged": int(rate * n),
                        "rate": rate,
                        "rate_low": max(0.0, rate - 0.15),
                        "rate_high": min(1.0, rate + 0.05),
                        "time_to_converge_count": int(rate * n),
                        "time_to_converge_median": 12.0 + level,
                        "time_to_converge_low": 11.0 + level,
                        "time_to_converge_high": 13.0 + level,
                        "statuses": f"converged:{int(rate * n)}",
                    }
                )
    return pd.DataFrame(rows)


def test_robustness_figures_have_readable_labels_with_units(tmp_path, saved):
    from visualservo.paper.experiments import _robustness

    summary = _robustness_summary()
    files, lines = _robustness.write(tmp_path, {"stereo": (None, summary)})
    _svg_beside_every_png(files)
    fig = saved["robustness_stereo_pixel_noise.png"]
    check_figure(fig)
    xlabels = [ax.get_xlabel() for ax in fig.axes if ax.get_xlabel()]
    assert xlabels == ["pixel noise (px)"]  # words and the unit, no raw identifier
    assert "_" not in fig._suptitle.get_text()
    # Curves at 1.0 stay apart: stereo_ibvs and points3d are offset sideways.
    top = {line.get_label(): line.get_xdata() for line in fig.axes[0].lines}
    assert not np.allclose(top["stereo_ibvs"], top["points3d"])
    assert saved["robustness_stereo_focal_length.png"].axes[1].get_xlabel() == (
        "focal length (relative)"
    )


def _table1_runs():
    import visualservo as vs
    from visualservo import paper

    cTo = vs.inverse(paper.TABLE1_INITIAL_oTc)
    cdTo = vs.inverse(paper.TABLE1_DESIRED_oTc)
    camera = paper.monocular_camera()
    target = vs.targets.tetrahedron(0.1)
    runs = {
        s: vs.simulate(s, target, cTo, cdTo, camera=camera) for s in ("ibvs", "points3d", "pose_fp")
    }
    return runs, target, cTo, cdTo, camera


def test_3d_trajectories_legends_below_the_panels_palette_colours(tmp_path, saved):
    import visualservo as vs

    runs, target, cTo, cdTo, _ = _table1_runs()
    wTo = np.asarray(runs["ibvs"].wTc[0]) @ cTo
    files = _figures._figure_trajectories(
        runs, "table1", tmp_path, "traj", target, wTo, goal=wTo @ vs.inverse(cdTo)
    )
    _svg_beside_every_png(files)
    fig = saved["traj.png"]
    check_figure(fig)
    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    renderer = canvas.get_renderer()
    for ax in fig.axes:
        legend = ax.get_legend()
        box = legend.get_window_extent(renderer)
        # Below the panel's 3D box: off its ticks and paths.
        assert box.y1 <= ax.get_window_extent(renderer).y0 + 0.25 * ax.bbox.height
        for t in ax.get_xticklabels() + ax.get_yticklabels() + ax.zaxis.get_ticklabels():
            if t.get_text():
                assert not _overlaps(box, t.get_window_extent(renderer)), t.get_text()
        for line in ax.lines:
            name = line.get_label().split(" ")[0]
            if name in runs:
                assert line.get_color() == palette.scheme_color(name)
    # Overlaid paths: each drawn narrower than the one before it, so none hides another.
    widths = [
        line.get_linewidth() for line in fig.axes[0].lines if line.get_label().split(" ")[0] in runs
    ]
    assert widths == sorted(widths, reverse=True) and len(set(widths)) == len(runs)


def test_zoom_inset_keeps_off_the_main_axis_ticks():
    import matplotlib.pyplot as plt
    import visualservo as vs
    from visualservo import paper, plotting

    # A small motion: the image paths fill little of the image, so the inset zooms on them.
    camera = paper.monocular_camera()
    target = vs.targets.tetrahedron(0.1)
    cTo = vs.pose([0.05, 0.03, 0.6], [0.0, 0.0, 0.0])
    cdTo = vs.pose([0.06, 0.02, 0.58], [0.0, 0.0, 0.05])
    runs = {"ibvs": vs.simulate("ibvs", target, cTo, cdTo, camera=camera)}
    desired = camera.project(vs.transform_points(cdTo, target))
    fig, ax = plt.subplots()
    plotting.plot_image_trajectories(runs["ibvs"], ax, desired=desired)
    fig.tight_layout()  # as the reproduction's figures: room for the legend beside the image
    check_figure(fig)
    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    renderer = canvas.get_renderer()
    (inset,) = ax.child_axes
    box = inset.get_tightbbox(renderer)
    for t in ax.get_xticklabels() + ax.get_yticklabels():
        if t.get_text():
            assert not _overlaps(box, t.get_window_extent(renderer)), t.get_text()
    # Nor over the trajectories' own region of the image: the corner away from them.
    pixels = np.asarray(runs["ibvs"].pixels).reshape(-1, 2)
    centre = ax.transData.transform(pixels.mean(axis=0))
    assert not (box.x0 < centre[0] < box.x1 and box.y0 < centre[1] < box.y1)
    plt.close(fig)


def test_sweep_figure_of_a_few_levels_ticks_at_the_levels(tmp_path, saved):
    rows = [
        {
            "scheme": scheme,
            "value": value,
            "converged": 1.0,
            "converged_low": 0.7,
            "converged_high": 1.0,
            "status": "converged",
            "min_border_distance_px": 9.0,
            "min_joint_limit_distance": 0.34,
            "path_ratio": 1.1 + 0.02 * value,
            "desired_border_px": 7.9,
        }
        for scheme in ("pbvs", "ibvs", "pose_fp")
        for value in (0.0, 1.0)
    ]
    _figures._figure_sweep(rows, "object_pose", "delay", tmp_path, "sweep_delay")
    fig = saved["sweep_delay.png"]
    check_figure(fig)
    for ax in fig.axes:
        assert list(ax.get_xticks()) == [0.0, 1.0]
        assert ax.get_xlabel() == "measurement delay (control steps of 0.04 s)"
