"""The campaign spec, validated: schemes, tasks, perturbations and options, and its runs
numbered and grouped (`Campaign`)."""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass

import numpy as np

from .. import _core as core
from .. import tasks as _tasks
from . import _chunk, _sampling
from ._toml import _number, _range, _Where, load_spec

#: The most runs a campaign may have: run numbers are written with 10 digits in chunk names
#: and a resume marks each run done in one byte (1e9 runs: 1 GB).
MAX_RUNS = 10**9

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
#: Keywords of simulate that the campaign sets itself: the seeds come from [campaign], the
#: history is never kept, the configuration is the task's.
_CAMPAIGN_OWNED = ("seed", "record_history", "configuration")
#: The simulate keywords a spec may set in [options] (the models come from the tasks): the
#: options' field list, and noise_px.
_OPTION_KEYS = tuple(
    name for name, _, _ in core.SimulationOptions.fields() if name not in _CAMPAIGN_OWNED
) + ("noise_px",)
_CAMPAIGN_KEYS = ("name", "seed", "seeds", "chunk_size", "schemes")
_TASK_KEYS = {
    "benchmark": ("kind", "benchmark", "parameters", "robot"),
    "random": ("kind", "around", "angle_deg", "distance_m", "margin_px", "robot"),
}
_PERTURBATION_KEYS = ("kind", "levels")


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
        """The campaign of a TOML file (errors name the key and its line).

        Parameters
        ----------
        path : str or os.PathLike
            The UTF-8 TOML spec file.
        """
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

        Parameters
        ----------
        t : int
            Index of the task in ``tasks``.
        seed_indices : array_like of int, shape (n,)
            Seed numbers of the runs (0 <= i < ``seeds``); one pose per seed number.
        """
        return _sampling.initial_poses(self.tasks[t], self.seed, seed_indices)

    def _perturbed(self, scheme: str, task: _Task, p: _Perturbation, level: float, indices):
        """(kwargs shared by the chunk, per-run overrides or None)."""
        kwargs = self._base_kwargs(scheme, task)
        return _sampling.perturbed(kwargs, task, p, level, indices, self.seed)

    def run_chunk(self, group: int, start: int, stop: int, threads: int = 0) -> dict:
        """Run seeds [start, stop) of `group`; returns {column: list or array} (RESULT_COLUMNS;
        the metrics as pandas "Float64" arrays, <NA> where a metric does not apply).

        A run that cannot be set up (ValueError from `simulate`) is a row with status
        ``invalid_setup`` and its message in ``error``; the other runs of the chunk still run.

        Parameters
        ----------
        group : int
            Index in ``groups`` of the (scheme, task, perturbation, level) group.
        start, stop : int
            First and one-past-last seed numbers of the chunk, 0 <= start <= stop <= ``seeds``.
        threads : int, default 0
            Worker threads of `simulate_many` (0: one per core); results do not depend on it.
        """
        return _chunk.run_chunk(self, group, start, stop, threads)
