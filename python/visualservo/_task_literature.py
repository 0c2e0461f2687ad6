"""What the literature reports for the classic tasks, and why a scoreboard run disagrees.

Each entry is the outcome a paper reports for a scheme on the kind of task (not on our sizes,
which are ours unless a task's docstring says otherwise), with the reference. The scoreboard's
column ``literature`` shows it, ``agrees_with_literature`` compares it with the run's status,
and `disagreement_reason` says, from the run's own metrics, why a run disagrees.
"""

from __future__ import annotations

import math

#: Expected outcomes: 'converges', 'fails' (any failure), or one failure status.
OUTCOMES = ("converges", "fails", "left_field_of_view", "joint_limit", "local_minimum")

CHAUMETTE_1998 = "Chaumette 1998"
GANS_2003 = "Gans, Hutchinson and Corke 2003"
CERVERA_2003 = "Cervera et al. 2003"

#: {(task, scheme, platform): (outcome, what is reported, reference)}: Chaumette's and Gans et
#: al.'s results are for a free-flying camera, the reproduced paper's for its robots.
LITERATURE = {
    ("chaumette_rotation_180", "ibvs", "free"): (
        "fails",
        "the camera retreats to infinity",
        CHAUMETTE_1998,
    ),
    ("chaumette_rotation_180", "pbvs", "free"): (
        "converges",
        "a pure rotation, no problem",
        CHAUMETTE_1998,
    ),
    ("chaumette_local_minimum", "ibvs", "free"): (
        "local_minimum",
        "stops at a nonzero error (e in the kernel of L^+)",
        CHAUMETTE_1998,
    ),
    ("chaumette_local_minimum", "pbvs", "free"): (
        "converges",
        "no local minimum in the pose space",
        CHAUMETTE_1998,
    ),
    ("chaumette_pbvs_field_of_view", "pbvs", "free"): (
        "left_field_of_view",
        "no control in the image: the target leaves the view",
        CHAUMETTE_1998,
    ),
    ("chaumette_pbvs_field_of_view", "ibvs", "free"): (
        "converges",
        "the image points stay controlled",
        CHAUMETTE_1998,
    ),
    ("gans_optical_axis_rotation", "ibvs", "free"): (
        "converges",
        "converges below 180 deg, with a camera retreat growing with the angle",
        f"{GANS_2003}, optical-axis rotation test",
    ),
    ("gans_optical_axis_translation", "ibvs", "free"): (
        "converges",
        "a straight line in the image and in space",
        f"{GANS_2003}, optical-axis translation test",
    ),
    ("gans_rotation_parallel_to_image", "ibvs", "free"): (
        "converges",
        "converges with a coupled translation",
        f"{GANS_2003}, rotation parallel to the image test",
    ),
    ("table1", "ibvs", "gantry"): ("converges", "converges (Table 1)", f"{CERVERA_2003}, Table 1"),
    ("table1", "ibvs_depth", "gantry"): (
        "converges",
        "converges, straighter camera path (Table 1)",
        f"{CERVERA_2003}, Table 1",
    ),
    ("table1", "points3d", "gantry"): (
        "converges",
        "converges, straighter camera path (Table 1)",
        f"{CERVERA_2003}, Table 1",
    ),
    ("table2", "pbvs", "gantry"): (
        "left_field_of_view",
        "loses the target (Fig. 9)",
        f"{CERVERA_2003}, Table 2",
    ),
    ("table2", "ibvs", "gantry"): (
        "joint_limit",
        "runs into a joint limit",
        f"{CERVERA_2003}, Table 2",
    ),
    ("table2", "pose_fp", "gantry"): (
        "converges",
        "converges (Fig. 10)",
        f"{CERVERA_2003}, Table 2",
    ),
    ("stereo_experiment", "stereo_ibvs", "pa10"): (
        "converges",
        "convergence is always achieved",
        f"{CERVERA_2003}, section 4.2",
    ),
    ("stereo_experiment", "points3d", "pa10"): (
        "converges",
        "convergence is always achieved",
        f"{CERVERA_2003}, section 4.2",
    ),
    ("stereo_experiment", "stereo_disparity", "pa10"): (
        "converges",
        "convergence is always achieved",
        f"{CERVERA_2003}, section 4.2",
    ),
}


def expected(task: str, scheme: str, platform: str):
    """(outcome, what is reported, reference) for the run, or None when no entry applies."""
    return LITERATURE.get((task, scheme, platform))


def agrees(outcome: str, status: str) -> bool:
    """Whether a run's status is the outcome the literature reports ('local_minimum': the
    run ends max_time, at a nonzero error)."""
    if outcome not in OUTCOMES:
        raise ValueError(f"outcome: one of {OUTCOMES}, got {outcome!r}")
    if outcome == "converges":
        return status == "converged"
    if outcome == "fails":
        return status != "converged"
    if outcome == "local_minimum":
        return status == "max_time"
    return status == outcome


def _number(row: dict, key: str):
    value = row.get(key)
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return None
    return float(value)


def disagreement_reason(outcome: str, row: dict) -> str:
    """Why the run `row` (a scoreboard row) does not show `outcome`, from its own metrics."""
    status = row["status"]
    border = _number(row, "min_border_distance_px")
    joint = _number(row, "min_joint_limit_distance")
    retreat = _number(row, "max_retreat_m")
    late = _number(row, "converged_late_s")
    if outcome == "left_field_of_view":
        text = f"ends {status}"
        if border is not None:
            text += f"; the target stays {border:.0f} px inside the image at its closest"
        return text + " (sizes ours: this task's geometry keeps the straight path in view)"
    if outcome == "joint_limit":
        text = f"ends {status}"
        if joint is not None:
            text += f"; closest approach to a joint limit {joint:.3f} of the joint's range"
        return text + " (the joint ranges of the paper's gantry are not given; ours: +-1 m)"
    if outcome == "fails":
        text = f"ends {status}"
        if retreat is not None:
            text += f" after a camera retreat of {retreat:.2f} m"
        return text + " (our sizes and gain keep it within the run's budget)"
    if outcome == "local_minimum":
        return f"ends {status}: it does not stop at a nonzero error here"
    # Expected to converge.
    text = f"ends {status}"
    if late is not None:
        text += f"; converges after {late:.1f} s with a longer budget (slow, not failing)"
    elif row.get("note"):
        text += f"; {row['note']}"
    return text
