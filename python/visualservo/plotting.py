"""Plots of servo runs (matplotlib). Every function takes ``ax=`` and returns it; none shows.

They read the history of a `SimulationResult` (see ``visualservo.simulate``): pixels (N, n, 2),
error (N, m), velocity (N, 6), wTc/wTe (N, 4, 4), q (N, 6), in SI units; plots show mm, deg and
pixels where a reader of the paper expects them. A run without history (``record_history=False``)
is refused with a ValueError.
"""

from __future__ import annotations

import numpy as np

from . import _checks, imaging
from . import _core as core
from ._extras import require
from .palette import scheme_color

__all__ = [
    "ERROR_UNITS",
    "animate",
    "plot_camera_trajectories",
    "plot_feature_errors",
    "plot_image_trajectories",
    "plot_joint_positions",
    "plot_pixel_errors",
    "plot_velocity",
    "set_equal_aspect_3d",
]


def _require_history(result, name="result"):
    """Refuse a run simulated without its history (every plot reads the per-sample history)."""
    if getattr(result, "t", None) is None:
        raise ValueError(
            f"{name}: this run has no history to plot; simulate it with record_history=True"
        )


def _history(values, name="result"):
    """The recorded history as an array; ValueError when the run kept none."""
    a = np.asarray(values) if values is not None else np.zeros((0,))
    if a.ndim < 2 or a.shape[0] == 0:
        raise ValueError(f"{name}: no history (run with record_history=True)")
    return a


def _axes(ax, projection=None):
    if ax is not None:
        return ax
    plt = require("matplotlib.pyplot")

    fig = plt.figure()
    return fig.add_subplot(111, projection=projection)


def _image_history(result, desired, right: bool):
    """The pixel history (T, n, 2) of a run's left (or right) image and its desired pixels."""
    _require_history(result)
    pixels = result.pixels_right if right else result.pixels
    if pixels is None:
        raise ValueError("right: this result has no right image (not a stereo run)")
    return _history(pixels), _desired_pixels(result, desired, right)


def _desired_pixels(result, desired, right):
    if desired is None:
        return None
    d = _checks.real_array(desired, "desired")
    if d.ndim == 3:  # (2, n, 2): left and right
        d = d[1 if right else 0]
    if d.shape != (result.n_points, 2):
        raise ValueError(
            f"desired: expected ({result.n_points}, 2) pixels (or (2, n, 2) for a stereo run), "
            f"got {d.shape}"
        )
    return d


def plot_image_trajectories(
    result, ax=None, right=False, image_size=None, title=None, desired=None, zoom="auto"
):
    """Image trajectories of the points with start (o), end (x) and desired (+) positions.

    Each point is labelled (P1, P2, ...) at its start; the legend says what the markers mean
    and the image border is drawn. When the trajectories cover a small part of the image
    (under a quarter of its width and height), an inset zooms on them so that differences of a
    few pixels stay visible.

    Parameters
    ----------
    result : SimulationResult
    ax : matplotlib.axes.Axes, optional
    right : bool
        Plot the right image of a stereo run instead of the left one.
    image_size : (int, int), optional
        (width, height) in pixels; default: the result's camera.
    title : str, optional
    desired : array_like (n, 2) or (2, n, 2), optional
        The desired pixels (left and right for a stereo run), drawn as +. Without it only the
        run's own start and end are marked: the end is where the run stopped, which is not the
        goal when it failed.
    zoom : {"auto", True, False}
        Draw the inset zoom: when the trajectories are small ("auto"), always, or never.

    Returns
    -------
    matplotlib.axes.Axes
    """
    pixels, d = _image_history(result, desired, right)
    ax = _axes(ax)
    if image_size is None:
        width, height = result.image_size
    else:
        size = _checks.real_array(image_size, "image_size", (2,))
        if not np.all(size >= 1):
            raise ValueError(f"image_size: expected (width, height) >= 1 pixel, got {image_size}")
        width, height = (float(k) for k in size)

    def draw(a, label_points):
        a.plot([0, width, width, 0, 0], [0, 0, height, height, 0], color="0.3", lw=1.0)
        for i in range(pixels.shape[1]):
            line = a.plot(pixels[:, i, 0], pixels[:, i, 1], lw=1.0)[0]
            c = line.get_color()
            first = i == 0 and label_points
            a.plot(*pixels[0, i], "o", color=c, mfc="none", label="start" if first else None)
            a.plot(*pixels[-1, i], "x", color=c, label="end of run" if first else None)
            if d is not None:
                a.plot(*d[i], "+", color="k", ms=9, mew=1.2, label="desired" if first else None)
            if label_points:
                a.annotate(
                    f"P{i + 1}",
                    pixels[0, i],
                    textcoords="offset points",
                    xytext=(4, 4),
                    fontsize=7,
                    color=c,
                )

    draw(ax, True)
    ax.set_xlim(-0.05 * width, 1.05 * width)
    ax.set_ylim(1.05 * height, -0.05 * height)
    ax.set_aspect("equal")
    ax.set_xlabel("u (px)")
    ax.set_ylabel("v (px)")
    # Outside the axes: inside, it would hide a corner of the image and the paths there.
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
    ax.set_title(title or f"{result.scheme}: {'right' if right else 'image'} ({result.status})")
    every = pixels.reshape(-1, 2) if d is None else np.vstack([pixels.reshape(-1, 2), d])
    every = every[np.isfinite(every).all(axis=1)]
    lo, hi = every.min(axis=0), every.max(axis=0)
    small = (hi - lo)[0] < 0.25 * width and (hi - lo)[1] < 0.25 * height
    if zoom is True or (zoom == "auto" and small):
        margin = 0.08 * max(float((hi - lo).max()), 2.0)
        # In the corner of the image away from the trajectories, its tick labels on the sides
        # that face the middle of the axes, off the main axis's own ticks.
        centre = 0.5 * (lo + hi)
        left, top = centre[0] > 0.5 * width, centre[1] > 0.5 * height  # v grows downwards
        inset = ax.inset_axes([0.1 if left else 0.5, 0.5 if top else 0.1, 0.4, 0.4])
        draw(inset, False)
        inset.set_xlim(lo[0] - margin, hi[0] + margin)
        inset.set_ylim(hi[1] + margin, lo[1] - margin)
        inset.set_aspect("equal")
        inset.tick_params(labelsize=6)
        inset.locator_params(nbins=3)  # a narrow panel: few ticks, no colliding labels
        if left:
            inset.yaxis.tick_right()
        if not top:
            inset.xaxis.tick_top()
            inset.set_xlabel("zoom (px)", fontsize=6)
        else:
            inset.set_title("zoom (px)", fontsize=6)
        ax.indicate_inset_zoom(inset, edgecolor="0.5")
    return ax


def plot_pixel_errors(result, desired, ax=None, right=False, title=None):
    """Pixel errors of every point, u - u* and v - v* (px), against time.

    The errors the paper plots for all its schemes (Figs. 4-6), whatever features the scheme
    servoes on, so that schemes can be compared on one scale.

    Parameters
    ----------
    result : SimulationResult
    desired : array_like (n, 2) or (2, n, 2)
        Desired pixels (left and right for a stereo run).
    ax : matplotlib.axes.Axes, optional
    right : bool
        The right image of a stereo run.
    title : str, optional

    Returns
    -------
    matplotlib.axes.Axes
    """
    pixels, d = _image_history(result, desired, right)
    ax = _axes(ax)
    for i in range(pixels.shape[1]):
        line = ax.plot(result.t, pixels[:, i, 0] - d[i, 0], lw=1.0, label=f"u{i + 1} - u{i + 1}*")
        ax.plot(
            result.t,
            pixels[:, i, 1] - d[i, 1],
            "--",
            lw=1.0,
            color=line[0].get_color(),
            label=f"v{i + 1} - v{i + 1}*",
        )
    ax.axhline(0.0, color="0.5", lw=0.5)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("pixel error (px)")
    ax.legend(fontsize=6, ncol=4)
    ax.set_title(title or f"{result.scheme}: pixel errors")
    return ax


#: Units of each scheme's error vector e = s - s*, for axis labels (see the feature classes).
ERROR_UNITS = {
    "ibvs": "px",
    "stereo_ibvs": "px",
    "ibvs_depth": "px m and m",
    "stereo_disparity": "px/px and 1/px",
    "points3d": "m",
    "pose_fp": "m and rad",
    "pbvs": "m and rad",
    "pbvs_object": "m and rad",
}


def plot_feature_errors(result, ax=None, title=None, unit=None):
    """Feature errors e = s - s* against time, one line per coordinate.

    Parameters
    ----------
    result : SimulationResult
    ax : matplotlib.axes.Axes, optional
    title : str, optional
    unit : str, optional
        The unit of the errors for the axis label (default: from ERROR_UNITS by scheme).

    Returns
    -------
    matplotlib.axes.Axes
    """
    _require_history(result)
    ax = _axes(ax)
    ax.plot(result.t, _history(result.error), lw=1.0)
    ax.axhline(0.0, color="0.5", lw=0.5)
    ax.set_xlabel("t (s)")
    unit = unit or ERROR_UNITS.get(result.scheme, "feature units")
    ax.set_ylabel(f"e = s - s* ({unit})")
    ax.set_title(title or f"{result.scheme}: feature errors")
    return ax


def _robust_limits(values, ax, row=0):
    """Y limits that a single spike does not set: the 0.5-99.5 % range of the samples, widened
    by 20 %, unless the spikes are only a few samples; the spikes are then annotated."""
    finite = values[np.isfinite(values)]
    if finite.size == 0:
        return
    lo, hi = np.percentile(finite, [0.5, 99.5])
    span = max(hi - lo, 1e-12)
    lo, hi = lo - 0.2 * span, hi + 0.2 * span
    outside = (finite < lo) | (finite > hi)
    if outside.any():
        ax.set_ylim(lo, hi)
        peak = finite[np.argmax(np.abs(finite))]
        ax.text(
            0.99,
            0.97 - 0.07 * row,
            f"{ax.get_ylabel() or 'values'}: {int(outside.sum())} sample(s) off scale, "
            f"peak {peak:.3g}",
            transform=ax.transAxes,
            ha="right",
            va="top",
            fontsize=7,
            color="r",
        )


def plot_velocity(result, ax=None, title=None):
    """The commanded velocity screw: v (mm/s, left axis) and omega (deg/s, right axis).

    Each axis keeps its own unit. A spike of a few samples does not set the scale: the axes span
    the 0.5-99.5 % range of the samples and the samples off scale are counted on the plot.

    Parameters
    ----------
    result : SimulationResult
    ax : matplotlib.axes.Axes, optional
    title : str, optional

    Returns
    -------
    matplotlib.axes.Axes
        The left (translation) axes; the rotation axes is its twin.
    """
    _require_history(result)
    ax = _axes(ax)
    v = _history(result.velocity)
    twin = ax.twinx()
    handles = []
    for k, name in enumerate(("vx", "vy", "vz")):
        handles += ax.plot(result.t, v[:, k] * 1000.0, lw=1.0, label=f"{name} (mm/s)")
    for k, name in enumerate(("wx", "wy", "wz")):
        handles += twin.plot(
            result.t,
            np.degrees(v[:, 3 + k]),
            "--",
            lw=1.0,
            color=f"C{3 + k}",
            label=f"{name} (deg/s)",
        )
    ax.axhline(0.0, color="0.5", lw=0.5)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("v (mm/s)")
    twin.set_ylabel("omega (deg/s)")
    _robust_limits(v[:, :3].ravel() * 1000.0, ax, row=0)
    _robust_limits(np.degrees(v[:, 3:]).ravel(), twin, row=1)
    ax.legend(handles=handles, fontsize=7, ncol=2)
    ax.set_title(title or f"{result.scheme}: velocity screw")
    return ax


def _frustum(ax, wTc, size, color, ls="-", lw=0.8, label=None):
    """A small camera pyramid at wTc (optical axis +z)."""
    corners_c = size * np.array(
        [[-1, -0.75, 1.5], [1, -0.75, 1.5], [1, 0.75, 1.5], [-1, 0.75, 1.5]]
    )
    centre = wTc[:3, 3]
    corners = corners_c @ wTc[:3, :3].T + centre
    for c in corners:
        ax.plot(*np.c_[centre, c], color=color, lw=lw, ls=ls)
    loop = np.vstack([corners, corners[:1]])
    ax.plot(loop[:, 0], loop[:, 1], loop[:, 2], color=color, lw=lw, ls=ls, label=label)


def set_equal_aspect_3d(ax, points):
    """Equal scale on the three axes of a 3D plot: a cube around `points` (k, 3), metres."""
    points = np.asarray(points, dtype=float).reshape(-1, 3)
    points = points[np.isfinite(points).all(axis=1)]
    centre = 0.5 * (points.min(axis=0) + points.max(axis=0))
    half = 0.5 * max(float(np.ptp(points, axis=0).max()), 1e-3) * 1.05
    ax.set_xlim(centre[0] - half, centre[0] + half)
    ax.set_ylim(centre[1] - half, centre[1] + half)
    ax.set_zlim(centre[2] - half, centre[2] + half)
    ax.set_box_aspect((1.0, 1.0, 1.0))


def plot_camera_trajectories(
    results,
    ax=None,
    labels=None,
    target=None,
    wTo=None,
    end_effector=False,
    frustum_size=None,
    title=None,
    goal=None,
):
    """3D trajectories of the camera (or end effector) of one or several runs, overlaid.

    The start of the first run is drawn as a grey dashed frustum, the goal as a black frustum,
    the end of each run as a small frustum in its colour, the straight line from the start to
    the goal dotted, and the target's points. The three axes have equal scale.

    Parameters
    ----------
    results : SimulationResult or sequence of SimulationResult
    ax : mpl_toolkits.mplot3d.Axes3D, optional
    labels : sequence of str, optional
        Legend labels (default: the schemes' names and statuses).
    target : array_like (n, 3), optional
        Target points in the object frame, drawn at wTo.
    wTo : array_like (4, 4), optional
        Object pose in the world (default: identity, the world of a free-flying camera).
    end_effector : bool
        Plot the end-effector trajectories (wTe) instead of the camera's.
    frustum_size : float, optional
        Frustum half-width (m); default 5% of the trajectories' extent.
    title : str, optional
    goal : array_like (4, 4), optional
        The desired pose in the world (of the camera, or of the end effector with
        `end_effector`); default: the end of the first converged run, else of the first run.

    Returns
    -------
    mpl_toolkits.mplot3d.Axes3D
    """
    if hasattr(results, "wTc"):
        _require_history(results, "results")
        results = [results]
    results = list(results)
    if not results:
        raise ValueError("results: no run to plot (an empty sequence)")
    for k, r in enumerate(results):
        _require_history(r, f"results[{k}]")
    ax = _axes(ax, projection="3d")
    paths = []
    for r in results:
        poses = r.wTe if end_effector else r.wTc
        if poses is None:
            raise ValueError("end_effector: a run without a robot has no end-effector poses")
        poses = _history(poses, "results")
        paths.append(poses)
    if goal is None:
        done = [p for r, p in zip(results, paths) if r.status == "converged"]
        goal = (done or paths)[0][-1]
    goal = np.asarray(goal, dtype=float)
    everything = [p[:, :3, 3] for p in paths] + [goal[None, :3, 3]]
    extent = max(float(np.ptp(np.concatenate(everything), axis=0).max()), 1e-3)
    size = frustum_size or 0.05 * extent
    start = paths[0][0]
    _frustum(ax, start, 1.4 * size, "0.45", ls="--", lw=1.2, label="start")
    _frustum(ax, goal, 1.4 * size, "k", lw=1.4, label="goal")
    ax.plot(*np.c_[start[:3, 3], goal[:3, 3]], "k:", lw=1.0, label="straight line")
    for k, (r, poses) in enumerate(zip(results, paths)):
        label = labels[k] if labels is not None else f"{r.scheme} ({r.status})"
        # The scheme's colour of the one palette; paths that coincide stay visible: each one
        # drawn narrower than the one before, over it.
        width = max(2.6 - 0.5 * k, 0.8) if len(results) > 1 else 1.2
        line = ax.plot(
            poses[:, 0, 3],
            poses[:, 1, 3],
            poses[:, 2, 3],
            lw=width,
            label=label,
            color=scheme_color(label),
        )[0]
        _frustum(ax, poses[-1], 0.6 * size, line.get_color())
    if target is not None:
        pose = np.eye(4) if wTo is None else np.asarray(wTo, float)
        points = core.transform_points(pose, np.asarray(target, float))
        ax.scatter(points[:, 0], points[:, 1], points[:, 2], color="k", s=12, label="target")
        everything.append(points)
    set_equal_aspect_3d(ax, np.concatenate(everything))
    ticker = require("matplotlib.ticker")
    # Few ticks (3D tick labels crowd each other), none at the corner where x and y meet.
    ax.xaxis.set_major_locator(ticker.MaxNLocator(4, prune="upper"))
    ax.yaxis.set_major_locator(ticker.MaxNLocator(4, prune="both"))
    ax.zaxis.set_major_locator(ticker.MaxNLocator(4))
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)", labelpad=10)  # clear of the z tick labels
    # Below the axes: a legend inside a 3D axes hides its ticks and the paths behind it.
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.1), ncol=2, frameon=False)
    ax.set_title(title or ("end-effector" if end_effector else "camera") + " trajectories")
    return ax


def plot_joint_positions(result, ax=None, title=None):
    """Joint positions against time, each normalised to its range [lower, upper] -> [0, 1].

    Lines at 0 and 1 are the joint limits; a joint with an infinite range is drawn in its own
    units. Only for runs with a robot.

    Parameters
    ----------
    result : SimulationResult
    ax : matplotlib.axes.Axes, optional
    title : str, optional

    Returns
    -------
    matplotlib.axes.Axes
    """
    _require_history(result)
    if result.q is None:
        raise ValueError("result: a run without a robot has no joint positions")
    _history(result.q)
    ax = _axes(ax)
    lower, upper = (np.asarray(x) for x in result.joint_limits)
    q = np.asarray(result.q)
    for j in range(q.shape[1]):
        span = upper[j] - lower[j]
        values = (q[:, j] - lower[j]) / span if np.isfinite(span) else q[:, j]
        ax.plot(result.t, values, lw=1.0, label=f"q{j + 1}")
    ax.axhline(0.0, color="r", lw=0.8, ls="--")
    ax.axhline(1.0, color="r", lw=0.8, ls="--")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("(q - lower) / (upper - lower) (1)")
    ax.legend(fontsize=7, ncol=3)
    ax.set_title(title or f"{result.scheme}: joints against their limits")
    return ax


def animate(
    result,
    target,
    camera,
    *,
    cdTo=None,
    path=None,
    fps: float = 10.0,
    max_frames: int = 60,
    dot_radius=None,
    dpi: int = 60,
):
    """An animation of a run: the camera's view (rendered image, current and desired features)
    next to the 3D camera path.

    Parameters
    ----------
    result : SimulationResult
    target : array_like, shape (n, 3), or imaging.DotTarget / imaging.MarkerTarget
        The target model in the object frame (metres); points are drawn as dots.
    camera : Camera or StereoRig
        The camera of the run (a rig: its left camera's view).
    cdTo : array_like, shape (4, 4), optional
        The desired pose: its pixels are drawn as crosses (default: the last sample's pixels).
    path : str or path-like, optional
        Save as an animated GIF (``.gif``, Pillow) or an MP4 (``.mp4``, needs ffmpeg).
    fps : float
        Frames per second of the saved file.
    max_frames : int
        Samples shown (evenly spaced, the first and the last included).
    dot_radius : float, optional
        Radius (m) of the drawn dots; default 6% of the target's extent.
    dpi : int
        Resolution of the saved frames.

    Returns
    -------
    matplotlib.animation.FuncAnimation

    Raises
    ------
    ValueError
        An unknown extension, ``.mp4`` without ffmpeg, or a result without history.
    """
    from pathlib import Path

    plt = require("matplotlib.pyplot")
    animation = require("matplotlib.animation")

    if not isinstance(camera, (core.Camera, core.StereoRig)):
        raise TypeError(f"camera: expected a Camera or StereoRig, got {type(camera).__name__}")
    if isinstance(target, (imaging.DotTarget, imaging.MarkerTarget)):
        drawn = target
        points = target.model_points
    else:
        points = np.asarray(target, dtype=np.float64)
        if points.ndim != 2 or points.shape[1] != 3:
            raise ValueError(f"target: expected shape (n, 3), got {points.shape}")
        extent = float(np.ptp(points, axis=0).max())
        drawn = imaging.DotTarget(points, dot_radius or 0.06 * max(extent, 1e-3))
    if path is not None:
        path = Path(path)
        if path.suffix.lower() not in (".gif", ".mp4"):
            raise ValueError(f"path: expected a .gif or .mp4 file, got '{path.name}'")
        if path.suffix.lower() == ".mp4" and not animation.FFMpegWriter.isAvailable():
            raise ValueError("path: writing .mp4 needs ffmpeg, which is not installed; use .gif")
    cTo = np.asarray(result.cTo)
    wTc = np.asarray(result.wTc)
    if len(cTo) == 0:
        raise ValueError("result: the run has no history (record_history=False)")
    view_camera = camera.camera if isinstance(camera, core.StereoRig) else camera
    to_view = (
        core.inverse(camera.cTl) if isinstance(camera, core.StereoRig) else np.eye(4)
    )  # controlled frame -> camera of the view
    renderer = imaging.Renderer(view_camera)

    def view_pose(T):
        return to_view @ T

    def pixels_at(T):
        points_v = core.transform_points(view_pose(T), points)
        if np.any(points_v[:, 2] <= 0):
            return np.full((len(points), 2), np.nan)
        return view_camera.project(points_v)

    desired = pixels_at(np.asarray(cdTo, float) if cdTo is not None else cTo[-1])
    frames = np.unique(np.linspace(0, len(cTo) - 1, min(max_frames, len(cTo))).round().astype(int))
    fig = plt.figure(figsize=(9.0, 3.8))
    ax_image = fig.add_subplot(1, 2, 1)
    ax_path = fig.add_subplot(1, 2, 2, projection="3d")
    width, height = view_camera.width, view_camera.height
    shown = ax_image.imshow(
        np.zeros((height, width), np.uint8), cmap="gray", vmin=0, vmax=255, extent=None
    )
    ax_image.plot(desired[:, 0], desired[:, 1], "x", color="tab:green", ms=8, label="desired")
    (current,) = ax_image.plot([], [], "o", mfc="none", color="tab:red", ms=8, label="current")
    (trail,) = ax_image.plot([], [], "-", color="tab:red", lw=0.6)
    ax_image.set_xlim(-0.5, width - 0.5)
    ax_image.set_ylim(height - 0.5, -0.5)
    ax_image.legend(loc="lower right", fontsize=7)
    title = ax_image.set_title("")
    positions = wTc[:, :3, 3]
    wTo = wTc[0] @ cTo[0]
    world_points = core.transform_points(wTo, points)
    ax_path.plot(*positions.T, color="0.7", lw=0.8)
    ax_path.scatter(*world_points.T, color="k", s=8)
    (camera_dot,) = ax_path.plot([], [], [], "o", color="tab:red")
    (walked,) = ax_path.plot([], [], [], "-", color="tab:red", lw=1.2)
    ax_path.set_xlabel("x (m)")
    ax_path.set_ylabel("y (m)")
    ax_path.set_zlabel("z (m)")
    ax_path.set_title(f"{result.scheme}: {result.status}")
    history = np.asarray(result.pixels)
    fig.tight_layout()

    def draw(k):
        T = cTo[k]
        try:
            image = renderer.render(view_pose(T), drawn)
        except ValueError:
            image = np.zeros((height, width), np.uint8)
        shown.set_data(image)
        measured = history[k] if not isinstance(camera, core.StereoRig) else pixels_at(T)
        current.set_data(measured[:, 0], measured[:, 1])
        upto = history[: k + 1, :, :] if not isinstance(camera, core.StereoRig) else None
        if upto is not None:
            trail.set_data(
                np.concatenate([np.append(upto[:, i, 0], np.nan) for i in range(upto.shape[1])]),
                np.concatenate([np.append(upto[:, i, 1], np.nan) for i in range(upto.shape[1])]),
            )
        title.set_text(f"t = {result.t[k]:.2f} s")
        camera_dot.set_data_3d(*positions[k : k + 1].T)
        walked.set_data_3d(*positions[: k + 1].T)
        return shown, current, trail, camera_dot, walked, title

    anim = animation.FuncAnimation(fig, draw, frames=frames, interval=1000.0 / fps, blit=False)
    if path is not None and path.suffix.lower() == ".gif":
        # One draw per frame straight into Pillow (FuncAnimation.save draws each frame twice).
        Image = require("PIL.Image")

        fig.set_dpi(dpi)
        images = []
        for k in frames:
            draw(k)
            fig.canvas.draw()
            images.append(Image.fromarray(np.asarray(fig.canvas.buffer_rgba())[:, :, :3]))
        images[0].save(
            path,
            save_all=True,
            append_images=images[1:],
            duration=int(round(1000.0 / fps)),
            loop=0,
        )
    elif path is not None:
        anim.save(str(path), writer=animation.FFMpegWriter(fps=fps), dpi=dpi)
    return anim
