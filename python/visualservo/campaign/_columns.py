"""The columns of a campaign's results: one row per run (`RESULT_COLUMNS`), its statuses
and its metrics, nullable where a metric does not apply."""

from __future__ import annotations

import numpy as np

from .._extras import require

#: Metric columns of a result row (from `simulate_many`): nullable floats (pandas "Float64"),
#: <NA> where a metric does not apply or the run could not be set up (docs/conventions.md,
#: "Missing measurements and metrics that do not apply").
METRICS = (
    "path_length",
    "straight_distance",
    "path_ratio",
    "max_pixel_excursion",
    "min_border_distance",
    "min_joint_limit_distance",
    "time_to_converge",
    "final_translation_error",
    "final_rotation_error",
)
#: Columns of the campaign DataFrame, in order. ``error`` is empty unless the run could not be
#: set up (status ``invalid_setup``: e.g. the target not in view of a stereo rig at the goal).
RESULT_COLUMNS = (
    "run",
    "scheme",
    "task",
    "perturbation",
    "level",
    "seed_index",
    "status",
    "converged",
    "iterations",
    *METRICS,
    "error",
)


#: Statuses a row can have: those of `simulate` and invalid_setup (see ``error``).
STATUSES = (
    "converged",
    "left_field_of_view",
    "joint_limit",
    "singular",
    "robot_singular",
    "estimation_failed",
    "diverged",
    "max_time",
    "invalid_setup",
)


def _nullable(values: np.ndarray, applies: np.ndarray):
    """A pandas "Float64" array: `values` where `applies`, <NA> elsewhere."""
    pd = require("pandas")

    return pd.arrays.FloatingArray(np.where(applies, values, 0.0), ~applies)


def _frame(columns: dict):
    pd = require("pandas")

    return pd.DataFrame({c: columns[c] for c in RESULT_COLUMNS})
