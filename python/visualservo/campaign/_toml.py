"""Specs from TOML files: parsing, the line of each key, and messages that name the key and
its line."""

from __future__ import annotations

import math
import re
from pathlib import Path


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
    """Read a TOML spec; returns (spec dict, {dotted key: line}, path as str).

    Parameters
    ----------
    path : str or os.PathLike
        The UTF-8 TOML spec file.
    """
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
