"""The campaign folder: Parquet chunks with their format, digest and checksum, the folder's
lock, and the verification of what a resume keeps."""

from __future__ import annotations

import hashlib
import os
import re
import uuid
import warnings
from pathlib import Path

import numpy as np

from .._extras import require
from ._columns import RESULT_COLUMNS, _frame
from ._spec import Campaign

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
_DIGEST_KEY = b"visualservo.campaign_digest"
_CHUNK_NAME = re.compile(r"runs-(\d{10})-(\d{10})\.parquet")
_FORMAT_KEY = b"visualservo.chunk_format"
_FORMATS = {
    1: "metrics float64 with +inf/-inf where a metric does not apply",
    2: 'metrics pandas "Float64" with <NA> where a metric does not apply',
}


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
