"""Analytic results of Section 2 and 3 checked on the simulated runs (report section 4).

- Eq. (20) and section 2.3.2: with 3D points of an isotropic target (sum p p^t = alpha I: the
  tetrahedron, the cube) the rotation speed is lambda sin(theta) for any rotation: it grows
  up to theta = pi/2, falls after it, and vanishes at theta = pi.
- Eq. (11): with points and depth or 3D points the centroid moves on a straight line in the
  camera frame, for any rotation.
- Eqs. (26) and (35): with the pose in F_p, the object position in the camera frame and the
  camera pose in the world follow closed forms.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ... import _core as core
from ... import targets
from ..._extras import require
from ...palette import scheme_color
from ...plotting import set_equal_aspect_3d
from ._figures import _save

#: Angles (deg) of the rotation-speed check, up to the half turn.
ROTATION_ANGLES_DEG = (5.0, 15.0, 30.0, 45.0, 60.0, 75.0, 90.0, 105.0, 120.0, 135.0, 150.0,
                       165.0, 175.0, 180.0)  # fmt: skip
#: A generic rotation axis in the desired camera frame (not a symmetry axis of the target).
ROTATION_AXIS = np.array([0.3, -0.2, 1.0]) / np.linalg.norm([0.3, -0.2, 1.0])


def rotation_speed_rows(gain: float = 0.5, edge_m: float = 0.1) -> list:
    """The 3D-point law's rotation speed at the start of a pure rotation, against eq. (20).

    The camera starts at the desired distance (0.5 m) with the object rotated by theta about
    ROTATION_AXIS through its centroid; the first twist of v = -lambda L+ e (eq. 16, the
    exact pseudo-inverse, no 3D estimation error) is compared with ``|omega| = lambda sin(theta)``.

    Returns
    -------
    list of dict
        theta_deg, omega_rad_s (simulated ``|omega|``), predicted_rad_s (lambda sin theta) and
        relative_error for the tetrahedron (isotropic: eq. 20 exact) and the square (not
        isotropic: eq. 20 only approximate), key ``target``.
    """
    camera = core.Camera(500.0, 500.0, 320.0, 240.0, width=640, height=480)
    cdTo = core.pose([0.0, 0.0, 0.5], [0.0, 0.0, 0.0])
    law = core.ControlLaw(gain)
    rows = []
    for name, model in (
        ("tetrahedron", targets.tetrahedron(edge_m)),
        ("square", targets.square(edge_m, center=True)),
    ):
        for theta_deg in ROTATION_ANGLES_DEG:
            theta = math.radians(theta_deg)
            cTo = np.array(cdTo)
            cTo[:3, :3] = core.rotation(ROTATION_AXIS * theta) @ cdTo[:3, :3]
            f = core.Points3DFeatures(camera)
            f.set_desired_from_points(core.transform_points(cdTo, model))
            f.update_from_points(core.transform_points(cTo, model))
            out = law.compute(f.interaction_matrix, f.error)
            omega = float(np.linalg.norm(np.asarray(out.twist)[3:]))
            predicted = gain * math.sin(theta)
            rows.append(
                {
                    "target": name,
                    "theta_deg": theta_deg,
                    "omega_rad_s": omega,
                    "predicted_rad_s": predicted,
                    "relative_error": abs(omega - predicted) / max(predicted, 1e-300)
                    if predicted > 1e-12
                    else omega,
                }
            )
    return rows


def predicted_paths(setup, task, schemes=("ibvs_depth", "points3d", "pose_fp")) -> dict:
    """Noise-free free-flying runs of `schemes` on `task` (cTo, cdTo) with their closed forms.

    Returns
    -------
    dict
        scheme -> {'result': SimulationResult, 'centroid_c' (N, 3) simulated centroid in the
        camera frame, 'line_deviation_mm' its largest distance to the straight segment of
        eq. (11)}; for 'pose_fp' also 'predicted_centroid_c' (eq. 26) and 'predicted_wTc'
        (eq. 35) at the simulated times, with 'max_position_error_mm' against each.
    """
    cTo, cdTo = task
    camera = setup.camera()
    target = setup.target()
    out = {}
    for scheme in schemes:
        r = core.simulate(
            scheme, target, cTo, cdTo, camera=camera, gain=setup.gain, dt=setup.dt,
            max_time=60.0,
        )  # fmt: skip
        cTo_hist = np.asarray(r.cTo)
        centroid = cTo_hist[:, :3, :3] @ target.mean(axis=0) + cTo_hist[:, :3, 3]
        start, end = (
            centroid[0],
            np.asarray(cdTo)[:3, :3] @ target.mean(axis=0) + np.asarray(cdTo)[:3, 3],
        )
        span = end - start
        s = np.clip((centroid - start) @ span / float(span @ span), 0.0, 1.0)
        deviation = np.linalg.norm(centroid - start - np.outer(s, span), axis=1).max()
        entry = {"result": r, "centroid_c": centroid, "line_deviation_mm": 1000.0 * deviation}
        if scheme == "pose_fp":
            t = np.asarray(r.t)
            predicted = core.predict_object_position(cTo, cdTo, setup.gain, t)
            wTo = np.asarray(r.wTc[0]) @ np.asarray(cTo)
            wTc_pred = core.predict_camera_pose(wTo, cTo, cdTo, setup.gain, t)
            entry["predicted_centroid_c"] = np.asarray(predicted)
            entry["predicted_wTc"] = np.asarray(wTc_pred)
            entry["max_position_error_mm"] = 1000.0 * float(
                np.linalg.norm(np.asarray(predicted) - cTo_hist[:, :3, 3], axis=1).max()
            )
            entry["max_camera_error_mm"] = 1000.0 * float(
                np.linalg.norm(
                    np.asarray(wTc_pred)[:, :3, 3] - np.asarray(r.wTc)[:, :3, 3], axis=1
                ).max()
            )
        out[scheme] = entry
    return out


def figure_predicted_paths(paths: dict, out: Path, name: str) -> list:
    """Simulated centroid paths in the camera frame against the straight line of eq. (11) and
    the closed form of eq. (26); the camera path against eq. (35)."""
    plt = require("matplotlib.pyplot")

    MaxNLocator = require("matplotlib.ticker").MaxNLocator

    fig = plt.figure(figsize=(11, 6.2))
    ax = fig.add_subplot(1, 2, 1, projection="3d")
    every = []
    for k, (scheme, e) in enumerate(paths.items()):
        c = e["centroid_c"]
        every.append(c)
        colour = scheme_color(scheme)
        # Widths decrease down the list, so coinciding paths stay visible under each other.
        width = max(0.8, 3.2 - 0.7 * k)
        ax.plot(*c.T, color=colour, lw=width, label=f"{scheme}: simulated centroid")
        if "predicted_centroid_c" in e:
            p = e["predicted_centroid_c"]
            ax.plot(*p[::8].T, "o", color=colour, ms=3, mfc="none", label=f"{scheme}: eq. (26)")
    first = next(iter(paths.values()))["centroid_c"]
    ax.plot(*np.c_[first[0], first[-1]], "k:", lw=1.2, label="straight line, eq. (11)")
    set_equal_aspect_3d(ax, np.concatenate(every))
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")
    ax.set_title("object centroid in the camera frame", fontsize=9)
    fp = paths.get("pose_fp")
    ax2 = fig.add_subplot(1, 2, 2, projection="3d")
    if fp is not None:
        sim = np.asarray(fp["result"].wTc)[:, :3, 3]
        pred = fp["predicted_wTc"][:, :3, 3]
        ax2.plot(*sim.T, color=scheme_color("pose_fp"), lw=1.4, label="pose_fp: simulated camera")
        ax2.plot(*pred[::8].T, "o", color="k", ms=3, mfc="none", label="eq. (35)")
        ax2.plot(*sim[0], "^", color="0.4", label="start")
        ax2.plot(*sim[-1], "*", color="k", ms=9, label="goal")
        set_equal_aspect_3d(ax2, np.vstack([sim, pred]))
    ax2.set_xlabel("x (m)")
    ax2.set_ylabel("y (m)")
    ax2.set_zlabel("z (m)")
    ax2.set_title("camera in the world (pose in F_p)", fontsize=9)
    for a in (ax, ax2):  # four ticks per axis: the 3D tick labels no longer collide
        for axis in (a.xaxis, a.yaxis, a.zaxis):
            axis.set_major_locator(MaxNLocator(4))
        a.set_box_aspect(None, zoom=0.92)  # room for the z label inside the panel
        for axis in (a.xaxis, a.yaxis, a.zaxis):
            axis.labelpad = 12  # the axis labels clear of the tick labels
        # The legend below each panel, off the axes; curves that coincide (the straight line of
        # eq. (11) is the simulated centroid path) are named there though drawn on each other.
        fig.legend(
            *a.get_legend_handles_labels(),
            loc="lower center",
            bbox_to_anchor=(0.27 if a is ax else 0.75, 0.0),
            ncol=2,
            fontsize=8,
        )
    fig.subplots_adjust(left=0.02, right=0.97, top=0.95, bottom=0.14, wspace=0.12)
    return _save(fig, out, name)


def figure_rotation_speed(rows: list, out: Path, name: str) -> list:
    """``|omega|`` at the start against theta, simulated and lambda sin(theta) (eq. 20)."""
    plt = require("matplotlib.pyplot")

    fig, ax = plt.subplots(figsize=(6, 3.8))
    for k, target in enumerate(dict.fromkeys(r["target"] for r in rows)):
        sel = [r for r in rows if r["target"] == target]
        ax.plot(
            [r["theta_deg"] for r in sel],
            [r["omega_rad_s"] for r in sel],
            "o",
            color=f"C{k}",
            mfc="none",
            label=f"{target}: first twist of the 3D-point law",
        )
    theta = np.linspace(0.0, 180.0, 181)
    gain = rows[0]["predicted_rad_s"] / max(math.sin(math.radians(rows[0]["theta_deg"])), 1e-12)
    ax.plot(
        theta, gain * np.sin(np.radians(theta)), "k-", lw=1, label="lambda sin(theta), eq. (20)"
    )
    ax.set_xlabel("initial rotation theta (deg)")
    ax.set_ylabel("|omega| (rad/s)")
    ax.legend(fontsize=7)
    ax.set_title("section 2.3.2: rotation speed of 3D-point features", fontsize=9)
    fig.tight_layout()
    return _save(fig, out, name)
