"""Declarative Monte Carlo campaigns: schemes x tasks x perturbations x seeds, at scale.

A campaign is a spec (a dict, or a TOML file: see ``examples/campaign.toml``)::

    [campaign]
    name = "calibration"
    seed = 2003            # campaign seed
    seeds = 100            # runs per (scheme, task, perturbation, level)
    chunk_size = 1000      # runs per simulate_many call (does not change the results)
    schemes = ["ibvs", "points3d", "pose_fp"]

    [options]              # keywords of visualservo.simulate for every run (and noise_px)
    gain = 0.5
    max_time = 30.0

    [tasks.near_table1]    # a random task generator ...
    kind = "random"
    around = "table1"      # ... around the desired pose of a visualservo.tasks task
    angle_deg = [5.0, 40.0]
    distance_m = [0.02, 0.2]
    [tasks.table1]         # ... or a named task
    kind = "benchmark"
    benchmark = "table1"

    [perturbations.focal]
    kind = "focal_length"
    levels = [0.0, 0.1, 0.2]

Every run is one `simulate` run (through `simulate_many`, in chunks): its status and metrics are
one row of a pandas DataFrame (`RESULT_COLUMNS`). Runs are numbered in the order schemes, tasks,
perturbations, levels, seeds. Randomness (the initial pose of a random task, the direction of a
perturbation, the pixel-noise seed) is a counter-based function of the campaign seed, the name
of the task or perturbation and the run's seed number ``seed_index``; it does not depend on the
scheme or the level (common random numbers: schemes and levels are compared on the same draws),
nor on the chunk size, the backend or the number of workers, so that every backend gives the
same DataFrame.

Backends: local threads (default; chunks through `simulate_many`, whose C++ threads release the
GIL) or a Dask cluster (``client=`` a ``dask.distributed.Client`` or ``scheduler=`` its address;
``pip install "visualservo[cluster]"``). With ``out=``, each chunk is written as a Parquet file
under ``out/chunks`` as soon as it is done (memory stays flat) and a rerun skips the runs already
written (resumable; each chunk carries its format, `CHUNK_FORMAT`, and a folder holding chunks of
another format is refused rather than mixed). `summarize` gives success rates with Wilson 95%
intervals and medians with bootstrap 95% intervals; `plot` one figure per perturbation.

Perturbations (`PERTURBATIONS`; the level's unit in brackets): ``none``; ``focal_length``
(relative error of the controller's focal lengths, e.g. 0.1 = +10%); ``principal_point`` (px,
in a random direction per run); ``hand_eye_rotation`` (deg, about a random axis: the
controller's eTc; needs a robot); ``hand_eye_translation`` (m, random direction; needs a robot);
``stereo_baseline`` (relative error of the controller's baseline; stereo schemes); ``pixel_noise``
(px, uniform in +-level on u and v); ``delay`` (samples of measurement delay, 0 or 1);
``rate_2d`` (Hz of the image measurements); ``target_model`` (m: every point of the controller's
model moved by level m in its own random direction; it acts through the 3D estimates, so with
``three_d = "estimated"``); ``depth`` (relative: the 3D data the controller gets, true or
estimated, times 1 + level, as from a biased depth sensor). The controller's models (camera, rig,
eTc, target) carry the error; the world keeps the true ones; ``distortion`` (k1: the true
camera gets radial distortion k1 = level, the controller keeps the undistorted model, so the
distortion is not modelled).
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import re
import sys
import time
import uuid
import warnings
import zlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import _checks
from . import _core as core
from . import tasks as _tasks
from ._extras import require
from ._statuses import status_counts, status_text, wilson_interval
from .palette import scheme_color, scheme_marker

__all__ = [
    "CHUNK_FORMAT",
    "Campaign",
    "PERTURBATIONS",
    "RESULT_COLUMNS",
    "STATUSES",
    "bootstrap_median",
    "load_spec",
    "plot",
    "run_campaign",
    "run_chunk",
    "summarize",
    "wilson_interval",
    "write_report",
]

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

#: Format of the Parquet chunks that `run_campaign` writes under ``out/chunks``, recorded in each
#: chunk's schema metadata (key ``visualservo.chunk_format``) and in ``out/campaign.json``.
#: Format 1 (no mark; written before this version): `RESULT_COLUMNS` with every metric a numpy
#: float64 column, +inf where a metric does not apply (``time_to_converge`` of a run that did not
#: converge, ``min_joint_limit_distance`` without a robot, ``path_ratio`` of a zero straight
#: distance, every metric of an ``invalid_setup`` row) and -inf as ``min_border_distance`` of a
#: run with a point behind the camera. Format 2: every metric a pandas "Float64" column, <NA>
#: where it does not apply, and ``min_border_distance`` over the samples with every point in
#: front. Resuming a folder whose chunks have another format raises a ValueError (a run's
#: -inf border distance has no format-2 value: converting would mix two definitions).
CHUNK_FORMAT = 2
#: The most runs a campaign may have: run numbers are written with 10 digits in chunk names
#: and a resume marks each run done in one byte (1e9 runs: 1 GB).
MAX_RUNS = 10**9
_DIGEST_KEY = b"visualservo.campaign_digest"
_CHUNK_NAME = re.compile(r"runs-(\d{10})-(\d{10})\.parquet")
_FORMAT_KEY = b"visualservo.chunk_format"
_FORMATS = {
    1: "metrics float64 with +inf/-inf where a metric does not apply",
    2: 'metrics pandas "Float64" with <NA> where a metric does not apply',
}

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

#: Perturbation kinds: {kind: (unit, what the level means)}.
PERTURBATIONS = {
    "none": ("", "no perturbation (the level is ignored)"),
    "focal_length": ("relative", "controller focal lengths times (1 + level)"),
    "principal_point": ("px", "controller principal point moved by level px, random direction"),
    "hand_eye_rotation": ("deg", "controller eTc rotated by level deg about a random axis"),
    "hand_eye_translation": ("m", "controller eTc moved by level m in a random direction"),
    "stereo_baseline": ("relative", "controller stereo baseline times (1 + level)"),
    "pixel_noise": ("px", "uniform pixel noise in +-level px on u and v"),
    "delay": ("samples", "measurement delay, 0 or 1 sample"),
    "rate_2d": ("Hz", "rate of the image measurements (0: every control step)"),
    "target_model": ("m", "each point of the controller's target model moved by level m"),
    "depth": ("relative", "the controller's 3D data (depths, points, pose) times (1 + level)"),
    "distortion": ("k1", "true lens with radial distortion k1 = level, not in the controller"),
}
#: The simulate keywords a spec may set in [options] (the models come from the tasks).
_OPTION_KEYS = (
    "gain",
    "dt",
    "max_time",
    "interaction",
    "quantization",
    "rate_2d",
    "rate_3d",
    "delay",
    "three_d",
    "refine_pose",
    "tolerance_translation",
    "tolerance_rotation",
    "max_linear_speed",
    "max_angular_speed",
    "divergence_factor",
    "singular_threshold",
    "condition_limit",
    "robot_singular_threshold",
    "noise_px",
)
_CAMPAIGN_KEYS = ("name", "seed", "seeds", "chunk_size", "schemes")
_TASK_KEYS = {
    "benchmark": ("kind", "benchmark", "parameters", "robot"),
    "random": ("kind", "around", "angle_deg", "distance_m", "margin_px", "robot"),
}
_PERTURBATION_KEYS = ("kind", "levels")


# --------------------------------------------------------------------------------------------
# Counter-based random numbers: a function of (seed, stream, index, k), vectorized over index.
# --------------------------------------------------------------------------------------------
_GOLDEN = np.uint64(0x9E3779B97F4A7C15)
_MIX1 = np.uint64(0xBF58476D1CE4E5B9)
_MIX2 = np.uint64(0x94D049BB133111EB)


def _mix(x: np.ndarray) -> np.ndarray:
    """SplitMix64's finalizer on uint64 arrays (wrapping arithmetic)."""
    with np.errstate(over="ignore"):
        x = x + _GOLDEN
        x = (x ^ (x >> np.uint64(30))) * _MIX1
        x = (x ^ (x >> np.uint64(27))) * _MIX2
    return x ^ (x >> np.uint64(31))


def _stream(name: str) -> int:
    return zlib.crc32(name.encode())


def _keys(seed: int, stream: str, indices: np.ndarray) -> np.ndarray:
    base = _mix(np.array([seed], dtype=np.uint64)) ^ np.uint64(_stream(stream))
    return _mix(_mix(base) ^ np.asarray(indices, dtype=np.uint64))


def _uniform(seed: int, stream: str, indices, count: int) -> np.ndarray:
    """(len(indices), count) uniforms in [0, 1), a function of (seed, stream, index, column)."""
    keys = _keys(seed, stream, indices)[:, None]
    columns = np.arange(1, count + 1, dtype=np.uint64)[None, :]
    bits = _mix(keys ^ _mix(columns))
    return (bits >> np.uint64(11)).astype(np.float64) * (1.0 / 9007199254740992.0)


def _unit_vectors(u: np.ndarray) -> np.ndarray:
    """Uniform unit vectors (m, 3) from two uniform columns (m, 2)."""
    z = 2.0 * u[:, 0] - 1.0
    phi = 2.0 * math.pi * u[:, 1]
    r = np.sqrt(np.maximum(0.0, 1.0 - z * z))
    return np.stack([r * np.cos(phi), r * np.sin(phi), z], axis=1)


def _displaced(cdTo, angle, axis, distance, direction) -> np.ndarray:
    """(m, 4, 4) poses cTo = inverse(dTc) cdTo of cameras displaced from the desired one by
    dTc = (R(axis * angle), distance * direction) (Rodrigues' formula, eq. 68)."""
    m = len(angle)
    k = np.zeros((m, 3, 3))
    k[:, 0, 1], k[:, 0, 2], k[:, 1, 2] = -axis[:, 2], axis[:, 1], -axis[:, 0]
    k[:, 1, 0], k[:, 2, 0], k[:, 2, 1] = axis[:, 2], -axis[:, 1], axis[:, 0]
    s, c = np.sin(angle)[:, None, None], np.cos(angle)[:, None, None]
    dRc = np.eye(3) + s * k + (1.0 - c) * (k @ k)
    t = distance[:, None] * direction
    cRd = np.transpose(dRc, (0, 2, 1))
    out = np.zeros((m, 4, 4))
    out[:, :3, :3] = cRd @ cdTo[:3, :3]
    out[:, :3, 3] = np.einsum("mij,mj->mi", cRd, cdTo[:3, 3] - t)
    out[:, 3, 3] = 1.0
    return out


def _in_view(camera, target, cTo, margin) -> np.ndarray:
    """(m,) bool: every target point in front of the camera and `margin` px inside the image."""
    points = np.einsum("mij,nj->mni", cTo[:, :3, :3], target) + cTo[:, None, :3, 3]
    z = points[..., 2]
    front = np.all(z > 1e-3, axis=1)
    z = np.where(z > 1e-3, z, 1.0)
    x, y = points[..., 0] / z, points[..., 1] / z
    u = camera.fx * x + camera.skew * y + camera.cx
    v = camera.fy * y + camera.cy
    border = np.minimum(np.minimum(u, camera.width - u), np.minimum(v, camera.height - v))
    return front & np.all(border >= margin, axis=1)


# --------------------------------------------------------------------------------------------
# Specs: loading, line numbers, validation.
# --------------------------------------------------------------------------------------------
def _toml_loads(text: str) -> dict:
    try:
        import tomllib  # Python >= 3.11
    except ImportError:  # pragma: no cover - Python 3.9 / 3.10
        try:
            import tomli as tomllib
        except ImportError as error:
            raise ImportError(
                "reading a TOML spec on Python < 3.11 needs tomli: pip install tomli"
            ) from error
    return tomllib.loads(text)


def _key_lines(text: str) -> dict:
    """{dotted key: line number} of the tables and keys of a TOML text (first occurrence)."""
    lines: dict = {}
    table = ""
    for number, raw in enumerate(text.splitlines(), start=1):
        line = raw.strip()
        if not line or line.startswith("#"):
            continue
        header = re.match(r"^\[\[?\s*([^\]]+?)\s*\]\]?", line)
        if header:
            table = ".".join(p.strip().strip("\"'") for p in header.group(1).split("."))
            lines.setdefault(table, number)
            continue
        key = re.match(r"^([A-Za-z0-9_\-.\"' ]+?)\s*=", line)
        if key:
            name = ".".join(p.strip().strip("\"'") for p in key.group(1).split("."))
            lines.setdefault(f"{table}.{name}" if table else name, number)
    return lines


class _Where:
    """Names keys in messages, with their file and line when the spec came from a file."""

    def __init__(self, path=None, lines=None):
        self.path = path
        self.lines = lines or {}

    def fail(self, key: str, message: str):
        line = None
        probe = key
        while probe:
            if probe in self.lines:
                line = self.lines[probe]
                break
            probe = probe.rpartition(".")[0]
        where = f" ({self.path}, line {line})" if self.path and line else ""
        raise ValueError(f"{key}: {message}{where}")


def load_spec(path) -> tuple:
    """Read a TOML spec; returns (spec dict, {dotted key: line}, path as str)."""
    try:
        text = Path(path).read_text(encoding="utf-8")
    except UnicodeDecodeError as error:
        raise ValueError(f"spec: {path} is not UTF-8 text (TOML): {error}") from None
    try:
        spec = _toml_loads(text)
    except Exception as error:  # tomllib.TOMLDecodeError carries the line in its message
        raise ValueError(f"spec: {path} is not valid TOML: {error}") from None
    return spec, _key_lines(text), str(path)


def _number(where, key, value, minimum=None, integer=False, strict=False):
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        where.fail(key, f"must be a number, got {value!r}")
    if integer and not isinstance(value, int):
        where.fail(key, f"must be an integer, got {value!r}")
    if not math.isfinite(value):
        where.fail(key, f"must be finite, got {value!r}")
    if minimum is not None and (value <= minimum if strict else value < minimum):
        where.fail(key, f"must be {'>' if strict else '>='} {minimum}, got {value!r}")
    return value


def _range(where, key, value, minimum=0.0):
    if not isinstance(value, (list, tuple)) or len(value) != 2:
        where.fail(key, f"must be a range [low, high], got {value!r}")
    low = _number(where, key, value[0], minimum)
    high = _number(where, key, value[1], minimum)
    if low > high:
        where.fail(key, f"range [{low}, {high}] has its bounds reversed")
    return (float(low), float(high))


@dataclass(frozen=True)
class _Task:
    name: str
    kind: str
    base: _tasks.BenchmarkTask
    robot: str
    angle_deg: tuple = (0.0, 0.0)
    distance_m: tuple = (0.0, 0.0)
    margin_px: float = 0.0


@dataclass(frozen=True)
class _Perturbation:
    name: str
    kind: str
    levels: tuple


class Campaign:
    """A validated campaign spec and its runs.

    Parameters
    ----------
    spec : dict
        The spec (see the module docstring): tables ``campaign``, ``options``, ``tasks``,
        ``perturbations``.
    lines : dict, optional
        {dotted key: line} of the file the spec came from (for messages).
    path : str, optional
        That file.
    extra_tasks : dict, optional
        {name: BenchmarkTask} that ``benchmark`` / ``around`` may name besides
        `visualservo.tasks.TASKS` (threads backend only: a Dask worker rebuilds the
        campaign from the plain spec).

    Raises
    ------
    ValueError
        An unknown scheme, task, perturbation or key, a negative count, a reversed range: the
        message names the key (and its file line when the spec came from a file).
    """

    def __init__(
        self,
        spec: dict,
        lines: dict | None = None,
        path: str | None = None,
        extra_tasks: dict | None = None,
    ):
        if not isinstance(spec, dict):
            raise TypeError(f"spec: must be a dict, not {type(spec).__name__}")
        where = _Where(path, lines)
        self.extra_tasks = dict(extra_tasks or {})
        self.spec = spec
        self.path = path
        for key in spec:
            if key not in ("campaign", "options", "tasks", "perturbations"):
                where.fail(key, "unknown table; valid: campaign, options, tasks, perturbations")
        head = spec.get("campaign", {})
        if not isinstance(head, dict):
            where.fail("campaign", "must be a table")
        for key in head:
            if key not in _CAMPAIGN_KEYS:
                where.fail(f"campaign.{key}", f"unknown key; valid: {', '.join(_CAMPAIGN_KEYS)}")
        self.name = str(head.get("name", "campaign"))
        self.seed = int(_number(where, "campaign.seed", head.get("seed", 0), 0, integer=True))
        self.seeds = int(_number(where, "campaign.seeds", head.get("seeds", 10), 1, integer=True))
        self.chunk_size = int(
            _number(where, "campaign.chunk_size", head.get("chunk_size", 1000), 1, integer=True)
        )
        schemes = head.get("schemes")
        if not isinstance(schemes, list) or not schemes:
            where.fail("campaign.schemes", "must be a non-empty list of scheme names")
        for s in schemes:
            try:
                _tasks.parse_scheme(s)
            except (ValueError, TypeError) as error:
                where.fail("campaign.schemes", str(error).partition(": ")[2])
        self.schemes = tuple(schemes)

        options = spec.get("options", {})
        if not isinstance(options, dict):
            where.fail("options", "must be a table")
        for key in options:
            if key not in _OPTION_KEYS:
                where.fail(f"options.{key}", f"unknown key; valid: {', '.join(_OPTION_KEYS)}")
        self.options = dict(options)

        tasks = spec.get("tasks")
        if not isinstance(tasks, dict) or not tasks:
            where.fail("tasks", "must hold at least one task table")
        self.tasks = tuple(self._task(where, n, t) for n, t in tasks.items())

        perturbations = spec.get("perturbations", {"none": {"kind": "none"}})
        if not isinstance(perturbations, dict) or not perturbations:
            where.fail("perturbations", "must be a table of perturbation tables")
        self.perturbations = tuple(
            self._perturbation(where, n, p) for n, p in perturbations.items()
        )
        self._check_applicable(where)
        self._check_options(where)
        self.groups = tuple(
            (s, t, p, level)
            for s in range(len(self.schemes))
            for t in range(len(self.tasks))
            for p in range(len(self.perturbations))
            for level in range(len(self.perturbations[p].levels))
        )
        if self.n_runs > MAX_RUNS:
            where.fail(
                "campaign.seeds",
                f"gives {self.n_runs:,} runs ({len(self.groups)} scheme x task x level groups x "
                f"{self.seeds:,} seeds), more than a campaign stores ({MAX_RUNS:,}: chunk names "
                "hold 10-digit run numbers, and resuming keeps one byte per run)",
            )

    # ----------------------------------------------------------------------------------------
    @classmethod
    def from_toml(cls, path) -> Campaign:
        """The campaign of a TOML file (errors name the key and its line)."""
        spec, lines, name = load_spec(path)
        return cls(spec, lines, name)

    @property
    def n_runs(self) -> int:
        """Total number of runs."""
        return len(self.groups) * self.seeds

    @property
    def digest(self) -> str:
        """SHA-256 of the spec (canonical JSON): identifies the campaign's results on disk."""
        extra = {
            n: [np.asarray(t.target).tolist(), np.asarray(t.cTo).tolist(), repr(t.camera)]
            for n, t in self.extra_tasks.items()
        }
        text = json.dumps([self.spec, extra], sort_keys=True, default=str)
        return hashlib.sha256(text.encode()).hexdigest()

    def __repr__(self) -> str:
        return (
            f"Campaign(name='{self.name}', schemes={len(self.schemes)}, tasks={len(self.tasks)}, "
            f"perturbations={len(self.perturbations)}, seeds={self.seeds}, runs={self.n_runs})"
        )

    # ----------------------------------------------------------------------------------------
    def _task(self, where, name, table) -> _Task:
        key = f"tasks.{name}"
        if not isinstance(table, dict):
            where.fail(key, "must be a table")
        kind = table.get("kind", "benchmark")
        if kind not in _TASK_KEYS:
            where.fail(f"{key}.kind", f"unknown task kind '{kind}'; valid: benchmark, random")
        for k in table:
            if k not in _TASK_KEYS[kind]:
                where.fail(f"{key}.{k}", f"unknown key; valid: {', '.join(_TASK_KEYS[kind])}")
        robot = table.get("robot", "free")
        if robot not in _tasks.PLATFORMS:
            where.fail(
                f"{key}.robot", f"unknown robot '{robot}'; valid: {', '.join(_tasks.PLATFORMS)}"
            )
        source = table.get("benchmark" if kind == "benchmark" else "around")
        source_key = f"{key}.{'benchmark' if kind == 'benchmark' else 'around'}"
        if source not in _tasks.TASKS and source not in self.extra_tasks:
            valid = [*_tasks.TASKS, *self.extra_tasks]
            where.fail(source_key, f"unknown task '{source}'; valid: {', '.join(valid)}")
        parameters = table.get("parameters", {})
        if source in self.extra_tasks:
            base = self.extra_tasks[source]
        else:
            try:
                base = _tasks.get_task(source, **parameters)
            except TypeError as error:
                where.fail(f"{key}.parameters", str(error))
        if kind == "benchmark":
            return _Task(name, kind, base, robot)
        angle = _range(where, f"{key}.angle_deg", table.get("angle_deg", [0.0, 0.0]))
        if angle[1] > 180.0:
            where.fail(f"{key}.angle_deg", "angles must lie in [0, 180] degrees")
        distance = _range(where, f"{key}.distance_m", table.get("distance_m", [0.0, 0.0]))
        margin = float(_number(where, f"{key}.margin_px", table.get("margin_px", 0.0), 0.0))
        return _Task(name, kind, base, robot, angle, distance, margin)

    def _perturbation(self, where, name, table) -> _Perturbation:
        key = f"perturbations.{name}"
        if not isinstance(table, dict):
            where.fail(key, "must be a table")
        for k in table:
            if k not in _PERTURBATION_KEYS:
                where.fail(f"{key}.{k}", f"unknown key; valid: {', '.join(_PERTURBATION_KEYS)}")
        kind = table.get("kind")
        if kind not in PERTURBATIONS:
            where.fail(
                f"{key}.kind",
                f"unknown perturbation '{kind}'; valid: {', '.join(PERTURBATIONS)}",
            )
        if kind == "none":
            return _Perturbation(name, kind, (0.0,))
        levels = table.get("levels")
        if not isinstance(levels, list) or not levels:
            where.fail(f"{key}.levels", "must be a non-empty list of numbers")
        minimum = -0.9 if kind in ("focal_length", "stereo_baseline", "depth") else 0.0
        if kind == "distortion":
            minimum = -1.0
        values = tuple(float(_number(where, f"{key}.levels", v, minimum)) for v in levels)
        if kind == "delay" and any(v not in (0.0, 1.0) for v in values):
            where.fail(f"{key}.levels", "the simulation has 0 or 1 sample of delay")
        return _Perturbation(name, kind, values)

    def _check_applicable(self, where):
        for p in self.perturbations:
            key = f"perturbations.{p.name}.kind"
            if p.kind.startswith("hand_eye") and all(t.robot == "free" for t in self.tasks):
                where.fail(key, "a hand-eye error needs a task with a robot (robot = 'gantry')")
            if p.kind == "stereo_baseline" and not any(
                core.scheme(_tasks.parse_scheme(s)[0]).stereo for s in self.schemes
            ):
                where.fail(key, "a baseline error needs a stereo scheme")

    def _check_options(self, where):
        """Set up each (scheme, task) with the options as the runs take them (their real
        max_time included) and run one step, to name a bad option early."""
        for s in self.schemes:
            for t in range(len(self.tasks)):
                kwargs, target, cTo, cdTo = self._trial(s, t)
                try:
                    scheme = _tasks.parse_scheme(s)[0]
                    core.ServoSimulation(scheme, target, cTo, cdTo, **kwargs).step()
                except TypeError as error:  # a value of the wrong type: name the spec's key
                    name = str(error).partition(":")[0]
                    if name in self.options:
                        where.fail(f"options.{name}", str(error))
                    raise ValueError(f"options: {error}") from None
                except ValueError as error:
                    name = str(error).partition(":")[0]
                    if name == "max_time" and name not in self.options and "dt" in self.options:
                        name = "dt"  # too many steps of the spec's dt in the default max_time
                    if name in self.options or (name == "noise" and "noise_px" in self.options):
                        where.fail(f"options.{name if name != 'noise' else 'noise_px'}", str(error))
                    # Otherwise a problem of this task for this scheme: a row with its status.

    def _trial(self, scheme, t):
        task = self.tasks[t]
        kwargs = self._base_kwargs(scheme, task)
        kwargs["record_history"] = False
        return kwargs, task.base.target, task.base.cTo, task.base.cdTo

    def _base_kwargs(self, scheme: str, task: _Task) -> dict:
        options = dict(self.options)
        noise = options.pop("noise_px", None)
        kwargs = task.base.kwargs(scheme, task.robot, **options)
        if noise is not None:
            try:
                u, v = (noise, noise) if not isinstance(noise, (list, tuple)) else noise
                kwargs["noise"] = core.PixelNoise.uniform(float(u), float(v))
            except (TypeError, ValueError) as error:  # the spec's key, not PixelNoise's argument
                raise ValueError(
                    f"options.noise_px: must be a half-width >= 0 (px) or a pair of them, got "
                    f"{noise!r} ({error})"
                ) from None
        return kwargs

    # ----------------------------------------------------------------------------------------
    def chunks(self, chunk_size: int | None = None, done: np.ndarray | None = None) -> list:
        """The work units: [(group, first seed index, stop)], never across groups.

        Parameters
        ----------
        chunk_size : int, optional
            Runs per chunk (default: the spec's).
        done : numpy.ndarray of bool, shape (n_runs,), optional
            Runs already computed; they are left out.
        """
        if chunk_size is not None and (
            isinstance(chunk_size, bool) or not isinstance(chunk_size, (int, np.integer))
        ):
            raise TypeError(f"chunk_size: expected an integer, got {chunk_size!r}")
        size = int(self.chunk_size if chunk_size is None else chunk_size)  # 0 is refused
        if size < 1:
            raise ValueError(f"chunk_size: must be >= 1, got {size}")
        out = []
        for g in range(len(self.groups)):
            todo = None if done is None else ~done[g * self.seeds : (g + 1) * self.seeds]
            if todo is None or todo.all():
                out += [(g, j, min(j + size, self.seeds)) for j in range(0, self.seeds, size)]
                continue
            j = 0
            while j < self.seeds:
                if not todo[j]:
                    j += 1
                    continue
                stop = j
                while stop < self.seeds and todo[stop] and stop - j < size:
                    stop += 1
                out.append((g, j, stop))
                j = stop
        return out

    def initial_poses(self, t: int, seed_indices: np.ndarray) -> list:
        """Initial poses cTo (4, 4) of task `t` for the given seed numbers.

        A random task draws the camera displacement from the desired pose: a rotation of an
        angle uniform in ``angle_deg`` about a uniform random axis and a translation of a length
        uniform in ``distance_m`` in a uniform random direction (desired-camera frame), redrawn
        (up to 1000 times, each draw a function of the seed number and the attempt) until every
        target point is in front of the camera and at least ``margin_px`` inside the image.
        """
        task = self.tasks[t]
        indices = np.asarray(seed_indices, dtype=np.int64)
        if task.kind == "benchmark":
            return [task.base.cTo] * len(indices)
        camera = task.base.camera
        target = np.asarray(task.base.target, dtype=float)
        cdTo = np.asarray(task.base.cdTo, dtype=float)
        poses = np.empty((len(indices), 4, 4))
        pending = np.arange(len(indices))
        for attempt in range(1000):
            if len(pending) == 0:
                break
            u = _uniform(self.seed, f"task/{task.name}/{attempt}", indices[pending], 6)
            low, high = np.radians(task.angle_deg)
            cTo = _displaced(
                cdTo,
                low + (high - low) * u[:, 0],
                _unit_vectors(u[:, 1:3]),
                task.distance_m[0] + (task.distance_m[1] - task.distance_m[0]) * u[:, 3],
                _unit_vectors(u[:, 4:6]),
            )
            ok = _in_view(camera, target, cTo, task.margin_px)
            poses[pending[ok]] = cTo[ok]
            pending = pending[~ok]
        if len(pending):
            raise ValueError(
                f"tasks.{task.name}: no initial pose with the target in view after 1000 draws; "
                "narrow angle_deg or distance_m"
            )
        return list(poses)

    def _perturbed(self, scheme: str, task: _Task, p: _Perturbation, level: float, indices):
        """(kwargs shared by the chunk, per-run overrides or None)."""
        kwargs = self._base_kwargs(scheme, task)
        kind = p.kind
        if kind == "none" or (level == 0.0 and kind not in ("rate_2d",)):
            return kwargs, None
        camera = task.base.camera
        stereo = "rig" in kwargs

        def with_camera(cam):
            if stereo:
                return {"controller_rig": core.StereoRig(cam, task.base.baseline)}
            return {"controller_camera": cam}

        if kind == "focal_length":
            cam = core.Camera(
                camera.fx * (1 + level),
                camera.fy * (1 + level),
                camera.cx,
                camera.cy,
                camera.skew,
                width=camera.width,
                height=camera.height,
            )
            kwargs.update(with_camera(cam))
            return kwargs, None
        if kind == "stereo_baseline":
            if stereo:
                kwargs["controller_rig"] = core.StereoRig(camera, task.base.baseline * (1 + level))
            return kwargs, None
        if kind == "pixel_noise":
            kwargs["noise"] = core.PixelNoise.uniform(level, level)
            return kwargs, None
        if kind == "delay":
            kwargs["delay"] = bool(level)
            return kwargs, None
        if kind == "rate_2d":
            kwargs["rate_2d"] = level
            return kwargs, None
        if kind == "depth":
            kwargs["depth_scale"] = 1.0 + level
            return kwargs, None
        if kind == "distortion":
            lens = core.Camera(
                camera.fx,
                camera.fy,
                camera.cx,
                camera.cy,
                camera.skew,
                width=camera.width,
                height=camera.height,
                distortion=[level, 0.0, 0.0, 0.0, 0.0],
            )
            if stereo:
                kwargs["rig"] = core.StereoRig(lens, task.base.baseline)
                kwargs["controller_rig"] = core.StereoRig(camera, task.base.baseline)
            else:
                kwargs["camera"] = lens
                kwargs["controller_camera"] = camera
            return kwargs, None
        overrides = []
        if kind == "target_model":
            target = np.asarray(task.base.target, dtype=float)
            n = len(target)
            u = _uniform(self.seed, f"perturbation/{p.name}", indices, 2 * n)
            for k in range(len(indices)):
                moves = _unit_vectors(u[k].reshape(n, 2)) * level
                overrides.append({"controller_target": target + moves})
            return kwargs, overrides
        u = _uniform(self.seed, f"perturbation/{p.name}", indices, 2)
        if kind == "principal_point":
            phi = 2.0 * math.pi * u[:, 0]
            for k in range(len(indices)):
                cam = core.Camera(
                    camera.fx,
                    camera.fy,
                    camera.cx + level * math.cos(phi[k]),
                    camera.cy + level * math.sin(phi[k]),
                    camera.skew,
                    width=camera.width,
                    height=camera.height,
                )
                overrides.append(with_camera(cam))
            return kwargs, overrides
        if task.robot == "free":
            return kwargs, None  # eTc does not act on a free-flying camera
        eTc = np.asarray(kwargs.get("eTc", np.eye(4)), dtype=float)
        directions = _unit_vectors(u)
        for k in range(len(indices)):
            if kind == "hand_eye_rotation":
                error = core.pose([0.0, 0.0, 0.0], math.radians(level) * directions[k])
            else:
                error = core.pose(level * directions[k], [0.0, 0.0, 0.0])
            overrides.append({"controller_eTc": eTc @ error})
        return kwargs, overrides

    def run_chunk(self, group: int, start: int, stop: int, threads: int = 0) -> dict:
        """Run seeds [start, stop) of `group`; returns {column: list or array} (RESULT_COLUMNS;
        the metrics as pandas "Float64" arrays, <NA> where a metric does not apply).

        A run that cannot be set up (ValueError from `simulate`) is a row with status
        ``invalid_setup`` and its message in ``error``; the other runs of the chunk still run.
        """
        s, t, p, level_index = self.groups[group]
        scheme = self.schemes[s]
        task = self.tasks[t]
        perturbation = self.perturbations[p]
        level = perturbation.levels[level_index]
        indices = np.arange(start, stop, dtype=np.int64)
        count = len(indices)
        base_scheme, _ = _tasks.parse_scheme(scheme)
        noise_seeds = (_keys(self.seed, "noise", indices) >> np.uint64(1)).tolist()
        errors = [""] * count
        try:
            starts = self.initial_poses(t, indices)
            kwargs, overrides = self._perturbed(scheme, task, perturbation, level, indices)
        except ValueError as error:
            starts, kwargs, overrides = None, None, None
            errors = [str(error)] * count
        out = None
        if starts is not None:
            try:
                out = core.simulate_many(
                    base_scheme,
                    task.base.target,
                    starts,
                    [task.base.cdTo],
                    seeds=noise_seeds,
                    threads=threads,
                    overrides=overrides,
                    **kwargs,
                )
            except ValueError:
                out = None
        if out is None:  # one run at a time: the failing ones become rows with their status
            rows = []
            for k in range(count):
                try:
                    if starts is None:
                        raise ValueError(errors[k])
                    rows.append(
                        core.simulate_many(
                            base_scheme,
                            task.base.target,
                            [starts[k]],
                            [task.base.cdTo],
                            seeds=[noise_seeds[k]],
                            threads=1,
                            overrides=None if overrides is None else [overrides[k]],
                            **kwargs,
                        )
                    )
                except ValueError as error:
                    errors[k] = str(error)
                    rows.append(None)
            out = {
                "status": [r["status"][0] if r else "invalid_setup" for r in rows],
                "converged": np.array([bool(r["converged"][0]) if r else False for r in rows]),
                "iterations": np.array([int(r["iterations"][0]) if r else 0 for r in rows]),
            }
            for m in METRICS:
                out[m] = np.array([float(r[m][0]) if r else 0.0 for r in rows])
                applies = [bool(r.get("has_" + m, [True])[0]) if r else False for r in rows]
                out["has_" + m] = np.array(applies, dtype=bool)
        columns = {
            "run": group * self.seeds + indices,
            "scheme": [scheme] * count,
            "task": [task.name] * count,
            "perturbation": [perturbation.name] * count,
            "level": np.full(count, level),
            "seed_index": indices,
            "status": list(out["status"]),
            "converged": np.asarray(out["converged"], dtype=bool),
            "iterations": np.asarray(out["iterations"], dtype=np.int64),
        }
        for m in METRICS:
            values = np.asarray(out[m], dtype=np.float64)
            applies = np.asarray(out.get("has_" + m, np.ones(count, dtype=bool)), dtype=bool)
            columns[m] = _nullable(values, applies)
        columns["error"] = errors
        return columns


def _nullable(values: np.ndarray, applies: np.ndarray):
    """A pandas "Float64" array: `values` where `applies`, <NA> elsewhere."""
    pd = require("pandas")

    return pd.arrays.FloatingArray(np.where(applies, values, 0.0), ~applies)


def run_chunk(spec: dict, group: int, start: int, stop: int, threads: int = 1) -> dict:
    """`Campaign.run_chunk` from a plain spec (what a Dask worker runs)."""
    return Campaign(spec).run_chunk(group, start, stop, threads=threads)


def _frame(columns: dict):
    pd = require("pandas")

    return pd.DataFrame({c: columns[c] for c in RESULT_COLUMNS})


def _chunk_name(first: int, last: int) -> str:
    return f"runs-{first:010d}-{last:010d}.parquet"


def _write_chunk(columns: dict, folder: Path, name: str, digest: str) -> str:
    """Write a chunk atomically, marked with `CHUNK_FORMAT` and the campaign's spec digest;
    returns the SHA-256 of the file written. The temporary file's name starts with a dot (the
    folder's reader skips it) and is unique to this writer (process and call)."""
    pa = require("pyarrow")
    pq = require("pyarrow.parquet")

    table = pa.Table.from_pandas(_frame(columns), preserve_index=False)
    metadata = dict(table.schema.metadata or {})
    metadata[_FORMAT_KEY] = str(CHUNK_FORMAT).encode()
    metadata[_DIGEST_KEY] = digest.encode()
    tmp = folder / f".{name}.{os.getpid()}-{uuid.uuid4().hex}.tmp"
    # A writer stopped midway leaves its temporary file: the next one, under the folder's lock,
    # removes it.
    pq.write_table(table.replace_schema_metadata(metadata), tmp)
    checksum = _sha256(tmp)
    os.replace(tmp, folder / name)
    return checksum


def _sha256(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def _own_chunks(folder: Path) -> list:
    """[(first, last, path)] of the files named as this module names chunks, by first run;
    any other file (a copy, a temporary file) is never read."""
    found = []
    for f in folder.iterdir():
        match = _CHUNK_NAME.fullmatch(f.name)
        if match and f.is_file():
            found.append((int(match.group(1)), int(match.group(2)), f))
    return sorted(found)


def _chunk_metadata(path: Path) -> dict:
    pa = require("pyarrow")
    pq = require("pyarrow.parquet")

    try:
        return dict(pq.read_schema(path).metadata or {})
    except (OSError, pa.ArrowException) as error:
        raise ValueError(
            f"out: {path} is not a readable Parquet chunk ({error}); delete it to recompute its "
            "runs"
        ) from None


def _chunk_format(path: Path) -> int:
    """The format of a written chunk (1 when it carries no mark: written before the mark)."""
    mark = _chunk_metadata(path).get(_FORMAT_KEY)
    try:
        return int(mark) if mark is not None else 1
    except ValueError:
        return -1


def _check_chunk_formats(root: Path, folder: Path) -> None:
    """Refuse a folder holding chunks of another format than `CHUNK_FORMAT`."""
    found = {}
    for _, _, f in _own_chunks(folder):
        found.setdefault(_chunk_format(f), f)
    others = sorted(k for k in found if k != CHUNK_FORMAT)
    if not others:
        return
    k = others[0]
    what = _FORMATS.get(k, "unknown to this version" if k < 0 else "written by a newer version")
    raise ValueError(
        f"out: {root} holds runs written in chunk format {k} ({what}; e.g. {found[k].name}) "
        f"and this version writes format {CHUNK_FORMAT} ({_FORMATS[CHUNK_FORMAT]}); the two "
        f"are not mixed: run the campaign into a new folder, or delete {folder} to recompute "
        "its runs"
    )


class _FolderLock:
    """An exclusive lock on a campaign folder (``out/.lock``), held while one process writes
    it: a second writer gets a ValueError at once instead of mixing its chunks in."""

    def __init__(self, root: Path):
        self.path = root / ".lock"
        self.file = None

    def __enter__(self):
        self.file = open(self.path, "a+")  # held until __exit__
        try:
            _lock_file(self.file)
        except OSError:
            self.file.seek(0)
            holder = self.file.read().strip() or "unknown"
            self.file.close()
            self.file = None
            raise ValueError(
                f"out: {self.path.parent} is being written by another process (pid {holder}); "
                "wait for it to finish, or use another folder"
            ) from None
        self.file.seek(0)
        self.file.truncate()
        self.file.write(str(os.getpid()))
        self.file.flush()
        return self

    def __exit__(self, *exc):
        if self.file is not None:
            self.file.close()  # closing the descriptor releases the lock
            self.file = None
        return False


def _lock_file(file) -> None:
    """Take an exclusive, non-blocking lock on an open file; OSError if another process has it."""
    try:
        import fcntl
    except ImportError:  # Windows
        import msvcrt

        file.seek(0)
        msvcrt.locking(file.fileno(), msvcrt.LK_NBLCK, 1)
        return
    fcntl.flock(file.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)


_CHECKSUMS = "chunks.sha256"


def _read_checksums(root: Path) -> dict | None:
    """{chunk name: SHA-256} from ``out/chunks.sha256`` (sha256sum's format, one line appended
    per chunk written; a torn last line is ignored), or None when the file does not exist."""
    path = root / _CHECKSUMS
    if not path.exists():
        return None
    sums = {}
    for line in path.read_text().splitlines():
        checksum, _, name = line.partition("  ")
        if len(checksum) == 64 and _CHUNK_NAME.fullmatch(name):
            sums[name] = checksum
    return sums


def _append_checksum(root: Path, name: str, checksum: str) -> None:
    with open(root / _CHECKSUMS, "a") as f:
        f.write(f"{checksum}  {name}\n")
        f.flush()
        os.fsync(f.fileno())


def _verified_chunks(campaign: Campaign, root: Path, folder: Path, legacy: bool) -> list:
    """[(first, last, path)] of the chunks whose runs are kept: each named as this module names
    them, written for this spec (its digest in the chunk) and intact (its SHA-256 as recorded
    when written). A chunk of another spec or a corrupted one is refused (ValueError naming
    it); a chunk written but never recorded (the writer killed between the two) is deleted and
    recomputed, with a warning. `legacy`: the folder predates the checksums (its manifest has
    the spec's digest): its chunks are taken as they are and recorded now."""
    sums = _read_checksums(root) or {}
    kept = []
    for first, last, path in _own_chunks(folder):
        mark = _chunk_metadata(path).get(_DIGEST_KEY)
        if mark is not None and mark.decode(errors="replace") != campaign.digest:
            raise ValueError(
                f"out: {path} holds runs of another campaign spec (its digest differs); use a "
                "new folder, or delete that chunk"
            )
        if path.name in sums:
            if _sha256(path) != sums[path.name]:
                raise ValueError(
                    f"out: {path} is corrupted (its SHA-256 differs from the one recorded in "
                    f"{root / _CHECKSUMS} when it was written); delete it to recompute its runs"
                )
        elif legacy and mark is None:
            _append_checksum(root, path.name, _sha256(path))
        else:
            warnings.warn(
                f"out: {path} was written but its checksum was never recorded (an interrupted "
                "run); its runs are recomputed",
                RuntimeWarning,
                stacklevel=3,
            )
            path.unlink()
            continue
        if last < first or last >= campaign.n_runs:
            raise ValueError(
                f"out: {path} names runs outside this campaign's 0..{campaign.n_runs - 1}"
            )
        if kept and first <= kept[-1][1]:
            raise ValueError(
                f"out: {path} and {kept[-1][2]} hold the same runs (two writers, or a copy); "
                "delete one of them"
            )
        kept.append((first, last, path))
    return kept


def _done_mask(campaign: Campaign, chunks: list) -> np.ndarray:
    done = np.zeros(campaign.n_runs, bool)
    for first, last, _ in chunks:
        done[first : last + 1] = True
    return done


def _read_chunks(paths: list):
    """The runs of the chunks at `paths`, one DataFrame; a file that cannot be read is named."""
    pd = require("pandas")
    pa = require("pyarrow")

    frames = []
    for path in paths:
        try:
            frames.append(pd.read_parquet(path))
        except (OSError, pa.ArrowException) as error:
            raise ValueError(
                f"out: {path} cannot be read ({error}); delete it to recompute its runs"
            ) from None
    if not frames:
        return _frame({c: [] for c in RESULT_COLUMNS})
    return pd.concat(frames, ignore_index=True)


def _progress_bar(total: int, enabled: bool, initial: int = 0):
    if not enabled:
        return None
    try:
        from tqdm.auto import tqdm
    except ImportError:  # pragma: no cover - tqdm is a dependency
        return None
    return tqdm(total=total, initial=initial, unit="run", desc="campaign", file=sys.stderr)


def _connect(client, scheduler, workers, timeout):
    """(client, close_when_done) for the Dask backend."""
    try:
        from dask import distributed
    except ImportError as error:
        raise ImportError(
            "the Dask backend needs dask.distributed: pip install 'visualservo[cluster]' "
            "(or pip install 'dask[distributed]')"
        ) from error
    if client is not None:
        return client, False
    try:
        return distributed.Client(scheduler, timeout=f"{timeout}s"), True
    except (OSError, TimeoutError) as error:
        raise ConnectionError(
            f"scheduler: could not reach the Dask scheduler at '{scheduler}' within "
            f"{timeout:g} s ({type(error).__name__}: {error})"
        ) from None


#: The most threads a campaign's chunk asks of simulate_many (its bound).
_MAX_WORKERS = 4096


def _run_on_threads(campaign: Campaign, chunks: list, threads: int, deliver) -> None:
    """Run `chunks` on `threads` local threads, delivering each chunk in this thread.

    With several chunks, `threads` chunks run at once, each through a one-thread
    `simulate_many` (which releases the GIL): the serial parts of a chunk (its setups, its
    Parquet file) then overlap the C++ runs of the others instead of idling the other cores.
    At most 2 x `threads` chunks are in flight, so memory stays flat. A single chunk runs on
    all the threads. The results do not depend on either way (each run is a function of its
    index).
    """
    if threads <= 1 or len(chunks) < 2:
        for g, start, stop in chunks:
            deliver(g, start, stop, campaign.run_chunk(g, start, stop, threads=threads))
        return
    from concurrent.futures import FIRST_COMPLETED, ThreadPoolExecutor, wait

    todo = iter(chunks)
    with ThreadPoolExecutor(max_workers=threads) as pool:
        running = {}

        def submit() -> bool:
            chunk = next(todo, None)
            if chunk is None:
                return False
            running[pool.submit(campaign.run_chunk, *chunk, threads=1)] = chunk
            return True

        for _ in range(2 * threads):
            if not submit():
                break
        while running:
            done, _ = wait(running, return_when=FIRST_COMPLETED)
            for future in done:
                g, start, stop = running.pop(future)
                deliver(g, start, stop, future.result())
                submit()


def run_campaign(
    spec,
    out=None,
    *,
    client=None,
    scheduler: str | None = None,
    workers: int | None = None,
    chunk_size: int | None = None,
    progress: bool = True,
    timeout: float = 10.0,
    return_frame: bool = True,
):
    """Run a campaign; returns its results as a pandas DataFrame (`RESULT_COLUMNS`).

    Parameters
    ----------
    spec : Campaign, dict or path of a TOML file
    out : str or Path, optional
        Folder: each chunk is written to ``out/chunks/runs-FIRST-LAST.parquet`` as soon as it
        is done and runs already written are not recomputed (resume); ``out/campaign.json``
        records the spec and the `CHUNK_FORMAT`. Without it, results stay in memory. One
        process writes a folder at a time (an exclusive lock on ``out/.lock``). Each chunk
        carries the spec's digest, and its SHA-256 is appended to ``out/chunks.sha256``
        (``sha256sum -c`` checks it); only files named ``runs-FIRST-LAST.parquet`` are read,
        each verified against its checksum first.
    client : dask.distributed.Client, optional
        Run the chunks on this Dask cluster.
    scheduler : str, optional
        Address of a Dask scheduler (e.g. ``tcp://10.0.0.1:8786``) to connect to.
    workers : int, optional
        Local threads (threads backend; default: one per core; several chunks run at once,
        one thread each) or C++ threads per Dask task (default 1).
    chunk_size : int, optional
        Runs per chunk (default: the spec's). Results do not depend on it.
    progress : bool
        A progress bar (tqdm) on stderr.
    timeout : float
        Seconds to wait for the scheduler.
    return_frame : bool
        Return the DataFrame (False: return None, results only on disk, for huge campaigns).

    Raises
    ------
    ValueError
        A bad spec (naming the key and its line), `out` holding another campaign, or `out`
        holding chunks of another `CHUNK_FORMAT` (written by another version: e.g. format 1,
        with inf where a metric does not apply), which are not mixed with this version's;
        `out` written by another process at the moment; a chunk of another spec, corrupted
        (checksum), unreadable or overlapping another (each named). A chunk written but whose
        checksum was never recorded (an interrupted run) is recomputed, with a RuntimeWarning.
    ConnectionError
        The scheduler cannot be reached within `timeout`.
    ImportError
        A scheduler or client is given and dask.distributed is not installed.
    """
    require("pandas")  # a missing extra is named before any work starts

    if isinstance(spec, Campaign):
        campaign = spec
    elif isinstance(spec, dict):
        campaign = Campaign(spec)
    elif isinstance(spec, (str, os.PathLike)):
        campaign = Campaign.from_toml(spec)
    else:
        raise TypeError(f"spec: must be a Campaign, dict or path, not {type(spec).__name__}")
    if workers is not None and (isinstance(workers, bool) or int(workers) < 1):
        raise ValueError(f"workers: must be >= 1, got {workers}")
    if workers is not None and int(workers) > _MAX_WORKERS:
        # simulate_many's own bound: beyond, every chunk would fall back to one run at a time.
        raise ValueError(f"workers: must be <= {_MAX_WORKERS}, got {workers}")
    if out is None:
        return _run_in(
            campaign,
            None,
            None,
            client,
            scheduler,
            workers,
            chunk_size,
            progress,
            timeout,
            return_frame,
        )
    root = Path(out)
    if root.exists() and not root.is_dir():
        raise ValueError(f"out: {root} exists and is not a folder")
    folder = root / "chunks"
    folder.mkdir(parents=True, exist_ok=True)
    with _FolderLock(root):
        return _run_in(
            campaign,
            root,
            folder,
            client,
            scheduler,
            workers,
            chunk_size,
            progress,
            timeout,
            return_frame,
        )


def _run_in(
    campaign, root, folder, client, scheduler, workers, chunk_size, progress, timeout, return_frame
):
    """run_campaign's work, in `folder` (held under its lock) or in memory (folder None)."""
    pd = require("pandas")

    done = None
    kept = []
    if folder is not None:
        manifest = root / "campaign.json"
        try:
            recorded = json.loads(manifest.read_text()) if manifest.exists() else None
        except (json.JSONDecodeError, UnicodeDecodeError) as error:
            raise ValueError(f"out: {manifest} is not a campaign manifest ({error})") from None
        if recorded is not None and (
            not isinstance(recorded, dict) or recorded.get("digest") != campaign.digest
        ):
            raise ValueError(
                f"out: {root} holds the results of another campaign spec; use a new folder"
            )
        _check_chunk_formats(root, folder)
        for stale in folder.glob(".runs-*.tmp"):  # under the lock: no writer owns them
            stale.unlink()
        legacy = recorded is not None and _read_checksums(root) is None
        kept = _verified_chunks(campaign, root, folder, legacy)
        if recorded is None or recorded.get("chunk_format") != CHUNK_FORMAT:
            text = json.dumps(
                {
                    "name": campaign.name,
                    "digest": campaign.digest,
                    "chunk_format": CHUNK_FORMAT,
                    "spec": campaign.spec,
                },
                indent=1,
                default=str,
            )
            tmp = root / f".campaign.json.{os.getpid()}-{uuid.uuid4().hex}.tmp"
            tmp.write_text(text)
            os.replace(tmp, manifest)
        (root / _CHECKSUMS).touch()
        done = _done_mask(campaign, kept)
    chunks = campaign.chunks(chunk_size, done)
    initial = int(done.sum()) if done is not None else 0
    bar = _progress_bar(campaign.n_runs, progress, initial)
    frames = []
    written = [path for _, _, path in kept]

    def deliver(g, start, stop, columns):
        if folder is not None:
            first = g * campaign.seeds + start
            name = _chunk_name(first, first + (stop - start) - 1)
            _append_checksum(root, name, _write_chunk(columns, folder, name, campaign.digest))
            written.append(folder / name)
        elif return_frame:
            frames.append(_frame(columns))
        if bar is not None:
            bar.update(stop - start)

    try:
        if client is None and scheduler is None:
            _run_on_threads(campaign, chunks, workers or os.cpu_count() or 1, deliver)
        else:
            if campaign.extra_tasks:
                raise ValueError(
                    "spec: a campaign with extra_tasks runs on threads only (Dask workers "
                    "rebuild it from the plain spec)"
                )
            dask_client, close = _connect(client, scheduler, workers, timeout)
            try:
                as_completed = require("dask.distributed").as_completed

                futures = {}
                for g, start, stop in chunks:
                    f = dask_client.submit(
                        run_chunk,
                        campaign.spec,
                        g,
                        start,
                        stop,
                        workers or 1,
                        pure=False,
                        retries=2,
                    )
                    futures[f] = (g, start, stop)
                for f in as_completed(list(futures)):
                    g, start, stop = futures[f]
                    deliver(g, start, stop, f.result())
                    f.release()
            finally:
                if close:
                    dask_client.close()
    finally:
        if bar is not None:
            bar.close()
    if not return_frame:
        return None
    if folder is not None:
        frame = _read_chunks(written)
    else:
        frame = (
            pd.concat(frames, ignore_index=True)
            if frames
            else _frame({c: [] for c in RESULT_COLUMNS})
        )
    return frame.sort_values("run", kind="stable").reset_index(drop=True)[list(RESULT_COLUMNS)]


# --------------------------------------------------------------------------------------------
# Statistics.
# --------------------------------------------------------------------------------------------


def bootstrap_median(values, resamples: int = 2000, level: float = 0.95, seed: int = 0) -> tuple:
    """(median, low, high): the median and its percentile bootstrap interval (seeded).

    Missing values (None, pandas <NA>: a metric that does not apply to a run) and non-finite
    ones are left out (``len`` of what is left is the count of the statistic); with none left
    the result is (None, None, None), never NaN or inf (docs/conventions.md, "Missing
    measurements and metrics that do not apply").
    """
    if hasattr(values, "dropna"):  # a pandas Series or array: <NA> left out
        values = values.dropna().to_numpy(dtype=np.float64)
    elif isinstance(values, (list, tuple)):
        values = [v for v in values if v is not None]
    x = _checks.real_array(values, "values", (None,), finite=False)
    resamples = _checks.integer(resamples, "resamples", minimum=1, maximum=10**7)
    level = _checks.real_number(level, "level", minimum=0.0, strict=True, maximum=1.0)
    seed = _checks.integer(seed, "seed", minimum=0)
    x = x[np.isfinite(x)]
    if x.size == 0:
        return (None, None, None)
    rng = np.random.default_rng(seed)
    medians = np.empty(resamples)
    block = max(1, 2_000_000 // x.size)
    for first in range(0, resamples, block):
        count = min(block, resamples - first)
        picks = rng.integers(0, x.size, size=(count, x.size))
        medians[first : first + count] = np.median(x[picks], axis=1)
    alpha = (1 - level) / 2
    low, high = np.quantile(medians, [alpha, 1 - alpha])
    return (float(np.median(x)), float(low), float(high))


def summarize(frame, metric: str = "time_to_converge", resamples: int = 2000):
    """Per (scheme, task, perturbation, level): runs, successes, rate with its Wilson 95%
    interval, and the median of `metric` over the converged runs with a bootstrap 95% interval.

    Returns
    -------
    pandas.DataFrame
        Columns scheme, task, perturbation, level, runs, converged, rate, rate_low, rate_high,
        ``{metric}_count`` (the converged runs to which `metric` applies: those of the median),
        ``{metric}_median``, ``{metric}_low``, ``{metric}_high`` (pandas "Float64", <NA> when
        the count is 0), statuses (e.g. "converged:95, left_field_of_view:5",
        `status_counts` / `status_text`).
    """
    pd = require("pandas")

    rows = []
    keys = ["scheme", "task", "perturbation", "level"]
    for n_group, (key, g) in enumerate(frame.groupby(keys, sort=False)):
        n = len(g)
        k = int(g["converged"].sum())
        low, high = wilson_interval(k, n)
        used = g.loc[g["converged"], metric].dropna()
        med = bootstrap_median(used, resamples, seed=n_group)
        rows.append(
            dict(
                zip(keys, key),
                runs=n,
                converged=k,
                rate=k / n if n else 0.0,
                rate_low=low,
                rate_high=high,
                **{
                    f"{metric}_count": len(used),
                    f"{metric}_median": med[0],
                    f"{metric}_low": med[1],
                    f"{metric}_high": med[2],
                },
                statuses=status_text(status_counts(g["status"]), separator=", "),
            )
        )
    summary = pd.DataFrame(rows)
    for c in (f"{metric}_median", f"{metric}_low", f"{metric}_high"):
        if c in summary:
            summary[c] = pd.array(summary[c].tolist(), dtype="Float64")
    return summary


#: Units of the metrics in the figures' labels.
_METRIC_UNITS = {
    "path_length": "m",
    "straight_distance": "m",
    "path_ratio": "1",
    "max_pixel_excursion": "px",
    "min_border_distance": "px",
    "min_joint_limit_distance": "fraction of range",
    "time_to_converge": "s",
    "final_translation_error": "m",
    "final_rotation_error": "rad",
}


def plot(
    summary,
    out_dir,
    metric: str = "time_to_converge",
    prefix: str = "perturbation",
    units: dict | None = None,
) -> list:
    """One figure per perturbation: success rate (top) and median `metric` of the converged
    runs (bottom) against the level, a column per task, a line per scheme (colours and markers
    of `visualservo.palette`, small horizontal offsets so that equal curves stay visible), bands
    for the 95% intervals, the legend outside the axes. PNG and SVG; returns the file names
    written to `out_dir`. `units`: {perturbation name: unit of its level} (e.g. from the
    campaign's kinds, `PERTURBATIONS`)."""
    matplotlib = require("matplotlib")

    matplotlib.use("Agg")
    plt = require("matplotlib.pyplot")

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    units = units or {}
    metric_unit = _METRIC_UNITS.get(metric, "")
    files = []
    for name, p in summary.groupby("perturbation", sort=False):
        tasks = list(dict.fromkeys(p["task"]))
        schemes = list(dict.fromkeys(p["scheme"]))
        fig, axes = plt.subplots(
            2,
            len(tasks),
            figsize=(3.8 * len(tasks) + 1.8, 5.6),
            squeeze=False,
            sharex="col",
            layout="constrained",
        )
        levels = np.sort(p["level"].unique().astype(np.float64))
        spread = float(np.ptp(levels)) if len(levels) > 1 else 1.0
        labelled = set()
        for c, task in enumerate(tasks):
            for scheme, s in p[p["task"] == task].groupby("scheme", sort=False):
                s = s.sort_values("level")
                shift = 0.012 * spread * (schemes.index(scheme) - (len(schemes) - 1) / 2)
                x = s["level"].to_numpy(dtype=np.float64) + shift
                colour, marker = scheme_color(scheme), scheme_marker(scheme)
                style = dict(color=colour, marker=marker, ms=4, lw=1.2, mfc="none")
                label = None if scheme in labelled else scheme
                labelled.add(scheme)
                axes[0][c].plot(x, s["rate"], label=label, **style)
                axes[0][c].fill_between(
                    x, s["rate_low"], s["rate_high"], color=colour, alpha=0.15, lw=0
                )
                ok = s[f"{metric}_median"].notna().to_numpy(dtype=bool)
                med = s[f"{metric}_median"][ok].to_numpy(dtype=np.float64)
                axes[1][c].plot(x[ok], med, **style)
                axes[1][c].fill_between(
                    x[ok],
                    s[f"{metric}_low"][ok].to_numpy(dtype=np.float64),
                    s[f"{metric}_high"][ok].to_numpy(dtype=np.float64),
                    color=colour,
                    alpha=0.15,
                    lw=0,
                )
            axes[0][c].set_title(str(task), fontsize=10)
            axes[0][c].set_ylim(-0.04, 1.04)
            unit = units.get(name, "")
            axes[1][c].set_xlabel(f"{_readable(name)} ({unit or 1})")
        axes[0][0].set_ylabel("success rate (1)\nWilson 95% band")
        axes[1][0].set_ylabel(f"median {metric.replace('_', ' ')} ({metric_unit})\nconverged runs")
        fig.legend(loc="outside right upper", fontsize=8, title="scheme", title_fontsize=8)
        fig.suptitle(f"perturbation: {_readable(name)}", fontsize=11)
        stem = f"{prefix}_{re.sub(r'[^A-Za-z0-9_]+', '_', name)}"
        for ext in ("png", "svg"):
            fig.savefig(out / f"{stem}.{ext}", dpi=130 if ext == "png" else None)
            files.append(f"{stem}.{ext}")
        plt.close(fig)
    return files


def _readable(name: str) -> str:
    """An identifier as words for a figure ('hand_eye_rotation' -> 'hand-eye rotation')."""
    return str(name).replace("hand_eye", "hand-eye").replace("_", " ")


def _chunk_note(campaign: Campaign) -> str:
    """The chunk size the runs used, saying when the spec's was capped: a chunk never spans
    two (scheme, task, perturbation, level) groups, so it holds at most `seeds` runs."""
    used = min(campaign.chunk_size, campaign.seeds)
    if used < campaign.chunk_size:
        return (
            f"Chunks of {used} runs: chunk_size = {campaign.chunk_size} is capped at the "
            f"{campaign.seeds} seeds of a group (a chunk never spans two groups)."
        )
    return f"Chunks of at most {used} runs (chunk_size)."


def write_report(campaign: Campaign, frame, out_dir, elapsed_s: float | None = None) -> list:
    """summary.csv, one figure per perturbation and report.md in `out_dir`; returns the names."""
    out = Path(out_dir)
    summary = summarize(frame)
    summary.to_csv(out / "summary.csv", index=False)
    units = {q.name: PERTURBATIONS.get(q.kind, ("",))[0] for q in campaign.perturbations}
    figures = plot(summary, out, units=units)
    lines = [
        f"# Campaign '{campaign.name}'",
        "",
        f"{campaign.n_runs} runs: {len(campaign.schemes)} schemes x {len(campaign.tasks)} tasks x "
        f"{sum(len(p.levels) for p in campaign.perturbations)} perturbation levels x "
        f"{campaign.seeds} seeds (campaign seed {campaign.seed})"
        + (f", {elapsed_s:.1f} s." if elapsed_s is not None else "."),
        "Success rates with Wilson 95% intervals; medians of the time to converge (s) over the",
        "converged runs with bootstrap 95% intervals.",
        _chunk_note(campaign),
        "",
        "| scheme | task | perturbation | level | runs | success | 95% interval | "
        "median time (s) | 95% interval | statuses |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in summary.itertuples(index=False):
        med = r.time_to_converge_median
        lines.append(
            f"| {r.scheme} | {r.task} | {r.perturbation} | {r.level:g} | {r.runs} | "
            f"{r.rate:.2f} | [{r.rate_low:.2f}, {r.rate_high:.2f}] | "
            + (
                f"{med:.2f} | [{r.time_to_converge_low:.2f}, {r.time_to_converge_high:.2f}]"
                if r.time_to_converge_count
                else "- | -"
            )
            + f" | {r.statuses} |"
        )
    lines += [""] + [f"![{f}]({f})" for f in figures if f.endswith(".png")] + [""]
    (out / "report.md").write_text("\n".join(lines))
    return ["summary.csv", *figures, "report.md"]


def main_run(path, out, scheduler=None, workers=None, progress=True, chunk_size=None) -> dict:
    """What ``visualservo campaign`` does: run, then write summary.csv, figures, report.md."""
    campaign = Campaign.from_toml(path)
    start = time.perf_counter()
    frame = run_campaign(
        campaign,
        out,
        scheduler=scheduler,
        workers=workers,
        progress=progress,
        chunk_size=chunk_size,
    )
    elapsed = time.perf_counter() - start
    files = write_report(campaign, frame, out, elapsed)
    return {"campaign": campaign, "frame": frame, "files": files, "elapsed_s": elapsed}
