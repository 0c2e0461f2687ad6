"""Running a campaign: on local threads or a Dask cluster, in memory or into a resumable
folder."""

from __future__ import annotations

import json
import os
import sys
import uuid
from pathlib import Path

from .._extras import require
from ._columns import RESULT_COLUMNS, _frame
from ._dask import _run_on_dask
from ._spec import Campaign
from ._store import (
    _CHECKSUMS,
    CHUNK_FORMAT,
    _append_checksum,
    _check_chunk_formats,
    _chunk_name,
    _done_mask,
    _FolderLock,
    _read_checksums,
    _read_chunks,
    _verified_chunks,
    _write_chunk,
)


def _progress_bar(total: int, enabled: bool, initial: int = 0):
    if not enabled:
        return None
    try:
        from tqdm.auto import tqdm
    except ImportError:  # pragma: no cover - tqdm is a dependency
        return None
    return tqdm(total=total, initial=initial, unit="run", desc="campaign", file=sys.stderr)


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
            _run_on_dask(campaign, chunks, client, scheduler, workers, timeout, deliver)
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
