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

The package is a facade over private modules of one job each: `_spec` (the validated spec,
`Campaign`), `_toml` (TOML files and the line of each key), `_sampling` (counter-based random
numbers, initial poses, perturbed keywords), `_columns` (the rows' columns), `_chunk` (the runs
of one chunk), `_store` (the Parquet folder, its lock and checksums), `_run` (`run_campaign` on
threads), `_dask` (the cluster backend), `_summary` (intervals), `_figures` (`plot`) and
`_report` (`write_report`, the command line's ``campaign``). Import from ``visualservo.campaign``.
"""

from __future__ import annotations

# The compiled core the runs call, reachable as before (a benchmark times simulate_many there).
from .. import _core as core  # noqa: F401
from .._statuses import wilson_interval
from ._columns import METRICS as METRICS
from ._columns import RESULT_COLUMNS, STATUSES
from ._dask import run_chunk
from ._figures import plot
from ._report import _chunk_note as _chunk_note
from ._report import main_run as main_run
from ._report import write_report
from ._run import run_campaign
from ._sampling import _keys as _keys
from ._spec import MAX_RUNS as MAX_RUNS
from ._spec import PERTURBATIONS, Campaign
from ._store import CHUNK_FORMAT
from ._store import _append_checksum as _append_checksum
from ._store import _chunk_format as _chunk_format
from ._store import _chunk_name as _chunk_name
from ._store import _read_checksums as _read_checksums
from ._store import _sha256 as _sha256
from ._store import _write_chunk as _write_chunk
from ._summary import bootstrap_median, summarize
from ._toml import load_spec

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
