"""Figures of the reproduction (matplotlib, PNG and SVG)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ..._extras import require
from ...palette import scheme_color, scheme_marker
from ...plotting import (
    plot_camera_trajectories,
    plot_feature_errors,
    plot_image_trajectories,
    plot_joint_positions,
    plot_pixel_errors,
    plot_velocity,
)
from .._setups import INFEASIBLE
from ._sweeps import SWEEP_LABELS


def _in_view(border):
    """A border distance to plot: NaN (a gap in the line) when the view does not hold the
    target (negative, or None: a point behind the camera)."""
    return border if border is not None and border >= 0 else math.nan


def _save(fig, out: Path, name: str) -> list:
    files = []
    for ext in ("png", "svg"):
        path = out / f"{name}.{ext}"
        fig.savefig(path, dpi=110 if ext == "png" else None)
        files.append(path.name)
    plt = require("matplotlib.pyplot")

    plt.close(fig)
    return files


def _figure_images(results: dict, title: str, out: Path, name: str, desired=None) -> list:
    """Image trajectories, one panel per run, with the desired image (pixels (n, 2)) drawn."""
    plt = require("matplotlib.pyplot")

    fig, axes = plt.subplots(1, len(results), figsize=(4.6 * len(results), 3.9))
    for ax, (label, r) in zip(np.atleast_1d(axes), results.items()):
        plot_image_trajectories(r, ax, title=f"{label} ({r.status})", desired=desired)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return _save(fig, out, name)


def _figure_trajectories(
    results: dict, title: str, out: Path, name: str, target, wTo, end_effector=False, goal=None
) -> list:
    """3D paths: all runs overlaid (left), then one panel per run (the paper's Fig. 7 layout),
    so that curves that overlap stay readable; equal aspect, start and goal frusta."""
    plt = require("matplotlib.pyplot")

    count = len(results)
    fig = plt.figure(figsize=(4.6 * (count + 1), 5.4))
    # Room above the 3D panels for the titles and below them for the legends.
    fig.subplots_adjust(left=0.02, right=0.97, top=0.9, bottom=0.2, wspace=0.2)
    ax = fig.add_subplot(1, count + 1, 1, projection="3d")
    plot_camera_trajectories(
        list(results.values()),
        ax,
        labels=[f"{k} ({r.status})" for k, r in results.items()],
        target=target,
        wTo=wTo,
        end_effector=end_effector,
        title=title,
        goal=goal,
    )
    for k, (label, r) in enumerate(results.items()):
        a = fig.add_subplot(1, count + 1, k + 2, projection="3d")
        plot_camera_trajectories(
            r,
            a,
            labels=[f"{label} ({r.status})"],
            target=target,
            wTo=wTo,
            end_effector=end_effector,
            title=label,
            goal=goal,
        )
    return _save(fig, out, name)


def _figure_joints(results: dict, title: str, out: Path, name: str) -> list:
    """Joints against their limits, one panel per run (runs on a robot)."""
    plt = require("matplotlib.pyplot")

    fig, axes = plt.subplots(1, len(results), figsize=(4.6 * len(results), 3.6))
    for ax, (label, r) in zip(np.atleast_1d(axes), results.items()):
        plot_joint_positions(r, ax, title=f"{label} ({r.status})")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return _save(fig, out, name)


def _figure_stereo_motions(rows: list, out: Path, name: str) -> list:
    """Stereo: the outcome of every run label on every candidate motion, against the tilt of
    the motion's axis from the optical axis: fraction of seeds converged (Wilson 95 % bars)."""
    plt = require("matplotlib.pyplot")

    fig, axes = plt.subplots(1, 2, figsize=(12, 4.2), layout="constrained")
    labels = list(dict.fromkeys(r["scheme"] for r in rows))
    for k, label in enumerate(labels):
        sel = sorted((r for r in rows if r["scheme"] == label), key=lambda r: r["tilt_deg"])
        tilt = np.array([r["tilt_deg"] for r in sel]) + 0.25 * (k - len(labels) / 2)
        rate = np.array([r["converged"] for r in sel])
        low = np.array([r.get("converged_low", r["converged"]) for r in sel], dtype=float)
        high = np.array([r.get("converged_high", r["converged"]) for r in sel], dtype=float)
        color, marker = scheme_color(label), scheme_marker(label)
        axes[0].errorbar(
            tilt,
            rate,
            yerr=[rate - low, high - rate],
            fmt=marker,
            ms=3,
            capsize=2,
            label=label,
            color=color,
        )
        ok = rate > 0
        ratio = [r["path_ratio"] for r, o in zip(sel, ok) if o]
        axes[1].plot(tilt[ok], ratio, marker, ms=3, color=color, mfc="none")
    axes[0].set_ylabel("fraction of seeds converged (1)")
    axes[1].set_ylabel("median path ratio, converged seeds (1)")
    for ax in axes:
        ax.set_xlabel("tilt of the motion axis from the optical axis (deg)")
    axes[0].set_ylim(-0.05, 1.05)
    fig.legend(loc="outside right upper", fontsize=8)
    fig.suptitle("stereo: outcome over the candidate readings of the motion", fontsize=10)
    return _save(fig, out, name)


def _figure_stereo_run(label: str, r, out: Path, desired=None) -> list:
    """Fig. 4-6 style: left and right image trajectories, the pixel errors of the left image
    (what the paper plots for every scheme), the scheme's own feature errors, the velocity
    screw. `desired`: (2, n, 2) desired left and right pixels."""
    plt = require("matplotlib.pyplot")

    fig = plt.figure(figsize=(8.5, 12.0))
    grid = fig.add_gridspec(4, 2)
    plot_image_trajectories(
        r, fig.add_subplot(grid[0, 0]), title=f"{label}: left image", desired=desired
    )
    plot_image_trajectories(
        r, fig.add_subplot(grid[0, 1]), right=True, title=f"{label}: right image", desired=desired
    )
    if desired is not None:
        plot_pixel_errors(
            r, desired, fig.add_subplot(grid[1, :]), title=f"{label}: left pixel errors"
        )
    plot_feature_errors(r, fig.add_subplot(grid[2, :]), title=f"{label}: feature errors")
    plot_velocity(r, fig.add_subplot(grid[3, :]), title=f"{label}: velocity screw ({r.status})")
    fig.tight_layout()
    return _save(fig, out, f"stereo_{label}")


def _figure_sweep(rows: list, experiment: str, parameter: str, out: Path, name: str) -> list:
    """Converged fraction, closest approach to the border and to the joint limits, path ratio."""
    plt = require("matplotlib.pyplot")

    fig, axes = plt.subplots(1, 4, figsize=(17, 4.2), layout="constrained")
    schemes = list(dict.fromkeys(r["scheme"] for r in rows))
    markers = {"converged": "o", "left_field_of_view": "v", "joint_limit": "s", INFEASIBLE: "x"}
    values = sorted({r["value"] for r in rows})
    step = min(np.diff(values)) if len(values) > 1 else 1.0
    for k, scheme in enumerate(schemes):
        sel = [r for r in rows if r["scheme"] == scheme]
        # Small horizontal offsets keep coinciding curves visible.
        x = np.array([r["value"] for r in sel]) + 0.08 * step * (k - (len(schemes) - 1) / 2)
        rate = np.array([r["converged"] for r in sel])
        color = scheme_color(scheme)
        axes[0].plot(x, rate, "-", lw=1, label=scheme, color=color)
        low = np.array([r.get("converged_low", math.nan) for r in sel], dtype=float)
        high = np.array([r.get("converged_high", math.nan) for r in sel], dtype=float)
        axes[0].fill_between(x, low, high, color=color, alpha=0.15, lw=0)
        for xv, r in zip(x, sel):
            axes[0].plot(xv, r["converged"], markers.get(r["status"], "d"), color=color, mfc="none")
        for ax, key in zip(
            axes[1:], ("min_border_distance_px", "min_joint_limit_distance", "path_ratio")
        ):
            y = np.array([r[key] for r in sel], dtype=float)
            ax.plot(x, y, "-", marker=scheme_marker(scheme), ms=3, lw=1, color=color, mfc="none")
            q25 = np.array([r.get(f"{key}_q25", math.nan) for r in sel], dtype=float)
            q75 = np.array([r.get(f"{key}_q75", math.nan) for r in sel], dtype=float)
            ax.fill_between(x, q25, q75, color=color, alpha=0.15, lw=0)
    first = [r for r in rows if r["scheme"] == schemes[0]]
    axes[1].plot(
        [r["value"] for r in first],
        [_in_view(r["desired_border_px"]) for r in first],
        "k:",
        lw=1,
        label="desired view",
    )
    axes[1].axhline(0.0, color="r", lw=0.8)
    axes[2].axhline(0.0, color="r", lw=0.8)
    titles = (
        "fraction converged, Wilson 95% band\n(marker: main status; o conv. v fov s joint"
        " x infeasible)",
        "closest approach to border\nconverged seeds: median, IQR band",
        "closest approach to the nearest joint limit\nconverged seeds",
        "camera path / straight line\nconverged seeds: median, IQR band",
    )
    ylabels = (
        "converged (1)",
        "border distance (px)",
        "joint margin (fraction of range)",
        "path ratio (1)",
    )
    for ax, t, yl in zip(axes, titles, ylabels):
        ax.set_title(t, fontsize=9)
        ax.set_ylabel(yl, fontsize=9)
        ax.set_xlabel(SWEEP_LABELS.get(parameter, parameter), fontsize=9)
    swept = sorted({float(r["value"]) for r in rows})
    if len(swept) <= 3:  # a few levels (the delay's 0 / 1 step): ticks at them only
        for ax in axes:
            ax.set_xticks(swept)
    axes[0].set_ylim(-0.05, 1.05)
    handles, labels = axes[0].get_legend_handles_labels()
    more, more_labels = axes[1].get_legend_handles_labels()
    fig.legend(handles + more, labels + more_labels, loc="outside right upper", fontsize=8)
    fig.suptitle(
        f"{experiment}: sensitivity to {SWEEP_LABELS.get(parameter, parameter)}", fontsize=10
    )
    return _save(fig, out, name)
