"""Findings on the stereo experiment (report section 2): which readings of the motion are
feasible, how each scheme does across them with several seeds, and why disparity fails."""

from __future__ import annotations

import math

import numpy as np

from ... import _core as core
from ... import paper, targets
from .._setups import STEREO_RUNS, StereoSetup
from .._stereo_motion import (
    STEREO_ROTATION_ANGLE,
    STEREO_TRANSLATION_M,
    _rpy,
    _stereo_border,
    stereo_candidates,
)
from ._sweeps import status_counts, status_text, wilson_interval

#: Bins of the tilt of the rotation axis from the optical axis (deg).
TILT_BINS = (0.0, 15.0, 30.0, 45.0, 60.0, 75.0, 90.0)


def _tilt_deg(axis) -> float:
    return math.degrees(math.acos(min(1.0, abs(float(axis[2])))))


def feasibility_by_tilt(setup: StereoSetup | None = None) -> list:
    """Of all the seeded candidate motions (80.6 deg, 250 mm, axis and direction uniform on the
    sphere), the fraction whose initial view keeps the square in both images, per tilt bin.

    Returns
    -------
    list of dict
        tilt_low_deg, tilt_high_deg, candidates, feasible, best_border_px.
    """
    candidates = stereo_candidates(setup)
    rows = []
    for lo, hi in zip(TILT_BINS[:-1], TILT_BINS[1:]):
        top = hi if hi < TILT_BINS[-1] else math.inf
        sel = [c for c in candidates if lo <= _tilt_deg(c[1]) < top]
        feasible = [c for c in sel if c[0] is not None and c[0] > 0]
        rows.append(
            {
                "tilt_low_deg": lo,
                "tilt_high_deg": hi,
                "candidates": len(sel),
                "feasible": len(feasible),
                "best_border_px": max((c[0] for c in sel if c[0] is not None), default=None),
            }
        )
    return rows


#: Desired depths (m) of the square, facing the rig and centred, at which the literal reading is
#: tried besides the setup's: the paper does not give its desired view.
LITERAL_DEPTHS_M = (0.3, 0.5, 0.7, 1.0, 1.5)


def _best_literal_border(rig, square, cdTo, directions: int, seed: int):
    """Best initial border distance (px, None when behind the rig) of the literal motion over
    `directions` seeded translation directions, ending at cdTo."""
    tu = core.thetau(_rpy(72.0, 57.0, 50.0))
    rng = np.random.default_rng(seed)
    best = None
    for _ in range(directions):
        d = rng.normal(size=3)
        d /= np.linalg.norm(d)
        dTc = core.pose(STEREO_TRANSLATION_M * d, tu)
        border = _stereo_border(rig, square, core.inverse(dTc) @ cdTo)
        if border is not None and (best is None or border > best):
            best = border
    return best


def literal_reading(setup: StereoSetup | None = None, directions: int = 2000, seed: int = 9):
    """The paper's motion read literally: roll-pitch-yaw (72, 57, 50) deg, 250 mm along each of
    `directions` seeded directions, ending at the desired view of the setup (the square facing
    the rig, centred, ``desired_depth_m`` ahead).

    Returns
    -------
    dict
        'best_border_px': the best initial border distance over the directions (px; negative:
        the square is out of an image whatever the direction; None: behind the rig),
        'tilt_deg': the rotation axis's tilt from the optical axis, 'desired_depth_m', and
        'by_depth': {depth (m): best border (px)} for the same motion ending at the desired
        views `LITERAL_DEPTHS_M` (facing and centred), since the paper gives no desired view.
    """
    setup = setup or StereoSetup()
    rig = paper.stereo_rig()
    square = targets.square(paper.STEREO_SQUARE_SIDE_M, center=True)
    tu = core.thetau(_rpy(72.0, 57.0, 50.0))

    def best(depth):
        cdTo = core.pose([0.0, 0.0, depth], [0.0, 0.0, 0.0])
        return _best_literal_border(rig, square, cdTo, directions, seed)

    return {
        "best_border_px": best(setup.desired_depth_m),
        "tilt_deg": _tilt_deg(tu / np.linalg.norm(tu)),
        "desired_depth_m": float(setup.desired_depth_m),
        "by_depth": {float(d): best(d) for d in LITERAL_DEPTHS_M},
    }


def stall(result, cdTo, relative: float = 1e-9) -> dict:
    """Where a run that ended without converging stood still: the final feature error, since
    when it has not changed, and how far the controlled frame was from the goal then and at the
    end.

    Parameters
    ----------
    result : SimulationResult
    cdTo : array_like (4, 4)
        The desired pose of the object in the controlled frame.
    relative : float
        The error counts as unchanged while its norm is within this fraction of the final one.

    Returns
    -------
    dict
        'status', 'error_norm' (final norm of the feature error, the features' units: px),
        'constant_since_s' (s), 'translation_error_mm' at the end and 'creep_mm' (how much it
        shrank over the constant stretch).
    """
    e = np.linalg.norm(np.asarray(result.error), axis=1)
    t = np.asarray(result.t)
    final = e[-1]
    same = np.abs(e - final) <= relative * max(final, 1e-300)
    first = len(e) - 1
    while first > 0 and same[first - 1]:
        first -= 1
    cdTo = np.asarray(cdTo)
    dist = [float(np.linalg.norm((cdTo @ core.inverse(np.asarray(T)))[:3, 3])) for T in result.cTo]
    return {
        "status": result.status,
        "error_norm": float(final),
        "constant_since_s": float(t[first]),
        "translation_error_mm": 1000 * dist[-1],
        "creep_mm": 1000 * (dist[first] - dist[-1]),
    }


def spread_runs(setup: StereoSetup | None = None, per_bin: int = 4, seeds=(1, 2, 3)) -> list:
    """Every STEREO_RUNS entry on feasible motions spread over the tilt bins (the `per_bin`
    feasible candidates of each bin with the largest border distance), `seeds` noise seeds each.

    Returns
    -------
    list of dict
        One row per (tilt bin, run label): runs, converged, its Wilson 95 % interval, the
        statuses ('status:count' joined by '|').
    """
    setup = setup or StereoSetup()
    square = targets.square(paper.STEREO_SQUARE_SIDE_M, center=True)
    cdTo = core.pose([0.0, 0.0, setup.desired_depth_m], [0.0, 0.0, 0.0])
    candidates = [c for c in stereo_candidates(setup) if c[0] is not None and c[0] > 5.0]
    rows = []
    for lo, hi in zip(TILT_BINS[:-1], TILT_BINS[1:]):
        chosen = [c for c in candidates if lo <= _tilt_deg(c[1]) < hi][:per_bin]
        if not chosen:
            continue
        for label, scheme, gain in STEREO_RUNS:
            out = core.simulate_many(
                scheme,
                square,
                [c[3] for c in chosen for _ in seeds],
                [cdTo],
                seeds=[s for _ in chosen for s in seeds],
                **setup.kwargs(gain),
            )
            statuses = list(out["status"])
            counts = status_counts(statuses)
            ok = int(np.sum(out["converged"]))
            low, high = wilson_interval(ok, len(statuses))
            rows.append(
                {
                    "tilt_low_deg": lo,
                    "tilt_high_deg": hi,
                    "motions": len(chosen),
                    "scheme": label,
                    "runs": len(statuses),
                    "converged": ok / len(statuses),
                    "converged_low": low,
                    "converged_high": high,
                    "statuses": status_text(counts),
                }
            )
    return rows


#: The twist saturation of the diagnosis's third variant (m/s, deg/s).
SATURATION_M_S = 0.25
SATURATION_DEG_S = 30.0


def disparity_diagnosis(setup: StereoSetup | None = None, count: int = 24) -> dict:
    """Why disparity fails where stereo image points converge, on the `count` motions of the
    report's motion sweep: with and without noise, the interaction matrices' condition numbers,
    the peak commanded speeds, the joint nearest its limit, and the outcome when the twist is
    saturated (0.25 m/s, 30 deg/s).

    Returns
    -------
    dict
        'rows': one per (motion, variant, scheme) with status, median_condition, peak_speed_m_s,
        peak_rate_deg_s, nearest_joint (1-based) and its margin (fraction of range);
        'summary': per (variant, scheme): converged count, median condition, median peak speed.
    """
    setup = setup or StereoSetup()
    square = targets.square(paper.STEREO_SQUARE_SIDE_M, center=True)
    cdTo = core.pose([0.0, 0.0, setup.desired_depth_m], [0.0, 0.0, 0.0])
    chosen = stereo_candidates(setup)[:count]
    noisy = setup.kwargs(0.5)
    clean = {k: v for k, v in noisy.items() if k not in ("noise", "quantization")}
    saturated = dict(
        noisy,
        max_linear_speed=SATURATION_M_S,
        max_angular_speed=math.radians(SATURATION_DEG_S),
    )
    variants = (("noisy", noisy), ("noise-free", clean), ("noisy, saturated twist", saturated))
    rows = []
    for k, c in enumerate(chosen):
        for variant, kwargs in variants:
            for scheme in ("stereo_ibvs", "stereo_disparity"):
                r = core.simulate(scheme, square, c[3], cdTo, **kwargs)
                q = np.asarray(r.q)
                lo, hi = (np.asarray(x) for x in r.joint_limits)
                margin = np.minimum(q - lo, hi - q) / (hi - lo)
                joint = int(np.argmin(margin.min(axis=0)))
                v = np.asarray(r.velocity)
                rows.append(
                    {
                        "motion": k,
                        "variant": variant,
                        "scheme": scheme,
                        "status": r.status,
                        "median_condition": float(np.median(np.asarray(r.condition))),
                        "peak_speed_m_s": float(np.linalg.norm(v[:, :3], axis=1).max()),
                        "peak_rate_deg_s": float(
                            np.degrees(np.linalg.norm(v[:, 3:], axis=1).max())
                        ),
                        "nearest_joint": joint + 1,
                        "nearest_joint_margin": float(margin[:, joint].min()),
                    }
                )
    summary = []
    for variant, _ in variants:
        for scheme in ("stereo_ibvs", "stereo_disparity"):
            sel = [r for r in rows if r["variant"] == variant and r["scheme"] == scheme]
            failed = [r for r in sel if r["status"] != "converged"]
            summary.append(
                {
                    "variant": variant,
                    "scheme": scheme,
                    "motions": len(sel),
                    "converged": len(sel) - len(failed),
                    "failures": status_text(status_counts(r["status"] for r in failed)),
                    "failed_joints": sorted({r["nearest_joint"] for r in failed}),
                    "median_condition": float(np.median([r["median_condition"] for r in sel])),
                    "median_peak_speed_m_s": float(np.median([r["peak_speed_m_s"] for r in sel])),
                    "max_peak_speed_m_s": float(max(r["peak_speed_m_s"] for r in sel)),
                }
            )
    return {"rows": rows, "summary": summary}


__all__ = [
    "STEREO_ROTATION_ANGLE",
    "disparity_diagnosis",
    "feasibility_by_tilt",
    "literal_reading",
    "spread_runs",
]
