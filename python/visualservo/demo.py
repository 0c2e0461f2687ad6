"""A short demonstration: a servo run, and the paper's tasks as the cameras see them.

It runs image-based visual servoing on the paper's Table 1 task (the tetrahedron, the gantry's
camera free-flying) and writes it as an animated GIF: the camera's view, rendered, with the
current and desired image points, beside the camera's path. It also projects the paper's targets
from the initial and desired camera poses of Tables 1 and 2, and the stereo target through the
rig of Section 4.2 with its noise and 200 x 200 quantization, triangulates the stereo points back
and reports the reconstruction error.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from . import _core as core
from . import paper, plotting, targets
from ._extras import require
from ._simulate import simulate


def _image_axes(ax, camera, title):
    ax.set_xlim(0, camera.width)
    ax.set_ylim(camera.height, 0)
    ax.set_aspect("equal")
    ax.set_xlabel("u (px)")
    ax.set_ylabel("v (px)")
    ax.set_title(title, fontsize=9)
    ax.plot([0, camera.width, camera.width, 0, 0], [0, 0, camera.height, camera.height, 0], "k-")


def servo_run(out_dir: str | Path, frames: int = 40) -> dict:
    """Run IBVS on the paper's Table 1 task and write it as ``servo_run.gif`` into `out_dir`.

    Parameters
    ----------
    out_dir : str or Path
        Output folder (created).
    frames : int
        Frames of the GIF (samples of the run, evenly spaced, first and last included).

    Returns
    -------
    dict
        The run's ``status``, ``iterations``, ``time_s``, ``path_ratio`` and the largest pixel
        error at the end, ``final_pixel_error_px``.
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    camera = paper.monocular_camera()
    tetra = targets.tetrahedron(paper.TETRAHEDRON_EDGE_M)
    cTo = core.inverse(paper.TABLE1_INITIAL_oTc)
    cdTo = core.inverse(paper.TABLE1_DESIRED_oTc)
    result = simulate("ibvs", tetra, cTo, cdTo, camera=camera, gain=0.5, dt=0.04)
    desired = camera.project(core.transform_points(cdTo, tetra))
    matplotlib = require("matplotlib")
    matplotlib.use("Agg")
    plt = require("matplotlib.pyplot")
    plotting.animate(
        result, tetra, camera, cdTo=cdTo, path=out / "servo_run.gif", max_frames=frames
    )
    plt.close(plt.gcf())  # the animation's figure, current once drawn
    return {
        "status": result.status,
        "iterations": int(result.iterations),
        "time_s": round(float(result.iterations) * 0.04, 2),
        "path_ratio": round(float(result.path_ratio), 3),
        "final_pixel_error_px": float(np.abs(result.pixels[-1] - desired).max()),
    }


def run(out_dir: str | Path, seed: int = 0) -> dict:
    """Write ``servo_run.gif``, ``demo.png`` and ``demo.json`` into `out_dir`; return the numbers.

    Parameters
    ----------
    out_dir : str or Path
        Output folder (created).
    seed : int
        Seed of the pixel noise.
    """
    matplotlib = require("matplotlib")

    matplotlib.use("Agg")
    plt = require("matplotlib.pyplot")

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    camera = paper.monocular_camera()
    tetra = targets.tetrahedron(paper.TETRAHEDRON_EDGE_M)
    summary: dict = {"servo_run": servo_run(out)}
    fig, axes = plt.subplots(2, 2, figsize=(10, 8))
    for ax, name, initial, desired in (
        (axes[0, 0], "table1", paper.TABLE1_INITIAL_oTc, paper.TABLE1_DESIRED_oTc),
        (axes[0, 1], "table2", paper.TABLE2_INITIAL_oTc, paper.TABLE2_DESIRED_oTc),
    ):
        start = camera.project(core.transform_points(core.inverse(initial), tetra))
        goal = camera.project(core.transform_points(core.inverse(desired), tetra))
        _image_axes(ax, camera, f"{name}: tetrahedron, initial (o) and desired (x) images")
        ax.plot(start[:, 0], start[:, 1], "bo")
        ax.plot(goal[:, 0], goal[:, 1], "rx")
        dTo = core.inverse(desired)
        off_axis = np.degrees(np.arctan2(np.hypot(*dTo[:2, 3]), dTo[2, 3]))
        summary[name] = {
            "desired_object_origin_in_camera_mm": (dTo[:3, 3] * 1000).round(1).tolist(),
            "desired_object_off_axis_deg": round(float(off_axis), 2),
            "desired_border_distance_px": round(float(camera.border_distance(goal)), 1),
        }

    rig = paper.stereo_rig()
    square = targets.square(paper.STEREO_SQUARE_SIDE_M, center=True)
    cTo = core.pose([0.0, 0.0, 0.6], [0.0, 0.0, 0.0])
    points_c = core.transform_points(cTo, square)
    left, right = rig.project(points_c)
    noise = core.PixelNoise.uniform(*paper.STEREO_NOISE_PX, seed=seed)
    left_measured = core.quantize(noise.apply(left))
    right_measured = core.quantize(noise.apply(right))
    reconstructed = rig.triangulate(left_measured, right_measured)
    error_mm = np.linalg.norm(reconstructed - points_c, axis=1) * 1000
    for ax, side, exact, measured in (
        (axes[1, 0], "left", left, left_measured),
        (axes[1, 1], "right", right, right_measured),
    ):
        _image_axes(ax, rig.camera, f"stereo {side}: exact (+) and noisy quantized (o) pixels")
        ax.plot(exact[:, 0], exact[:, 1], "k+")
        ax.plot(measured[:, 0], measured[:, 1], "o", mfc="none")
    summary["stereo"] = {
        "triangulation_error_mm": error_mm.round(2).tolist(),
        "disparity_px": (left[:, 0] - right[:, 0]).round(2).tolist(),
    }
    fig.suptitle("visualservo demo: the paper's tasks as seen by the cameras", fontsize=11)
    fig.tight_layout()
    fig.savefig(out / "demo.png", dpi=110)
    plt.close(fig)
    (out / "demo.json").write_text(json.dumps(summary, indent=2))
    return summary
