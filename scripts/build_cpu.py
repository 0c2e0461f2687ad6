#!/usr/bin/env python3
"""The CPU time of a first ``pip install .``, unit by unit.

Builds the wheel as ``pip install .`` does (``pip wheel --no-deps``: the pip entry point
``cmake/pip``, Release, no tests, no ccache) in a new, empty build directory, every compile and
link wrapped by ``scripts/cpu_launcher.sh``, and prints one row per unit (user + system CPU
seconds, wall seconds), the sums per target, the wall time of the whole command and the load
average before and after it (on a shared machine the CPU seconds are the figure to compare).

Usage::

    python scripts/build_cpu.py                     # --no-build-isolation (the build
                                                    # requirements installed beside pip)
    python scripts/build_cpu.py --isolation         # pip's default: a fresh isolated environment
    python scripts/build_cpu.py --source DIR        # build another tree (say a `git archive`)
    python scripts/build_cpu.py --log FILE          # only summarise a log written before
    python scripts/build_cpu.py -- -C cmake.define.X=Y   # extra arguments for pip

It never installs anything: the wheel goes to a temporary directory.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).absolute().parent.parent


def read_log(path: Path) -> list[tuple[float, float, str]]:
    """Rows ``(cpu_s, wall_s, output)`` of a launcher log, the largest CPU first."""
    rows = []
    for line in path.read_text().splitlines():
        parts = line.split(maxsplit=3)
        if len(parts) != 4:
            continue  # GNU time's "Command exited with non-zero status" lines
        try:
            user, system, wall = (float(p) for p in parts[:3])
        except ValueError:
            continue
        rows.append((user + system, wall, parts[3]))
    rows.sort(key=lambda r: -r[0])
    return rows


def group_of(output: str) -> str:
    """The part of the build a unit belongs to, from its output path."""
    if output.endswith((".gch", ".pch")):
        return "precompiled headers"
    if "/_core.dir/" in output:
        return "bindings"
    if "/visualservo.dir/" in output:
        return "core library"
    return "link"


def short(output: str) -> str:
    """An output path without the build tree's prefix."""
    i = output.rfind("CMakeFiles/")
    return output[i + len("CMakeFiles/") :] if i >= 0 else os.path.basename(output)


def summarise(rows: list[tuple[float, float, str]]) -> str:
    """The table of units and the sums per group, as Markdown."""
    lines = ["| unit | CPU s | wall s |", "|---|---:|---:|"]
    for cpu, wall, out in rows:
        lines.append(f"| {short(out)} | {cpu:.1f} | {wall:.1f} |")
    groups: dict[str, float] = {}
    for cpu, _, out in rows:
        groups[group_of(out)] = groups.get(group_of(out), 0.0) + cpu
    lines.append("")
    for name, cpu in sorted(groups.items(), key=lambda g: -g[1]):
        lines.append(f"{name}: {cpu:.1f} CPU s")
    lines.append(f"total: {sum(r[0] for r in rows):.1f} CPU s over {len(rows)} commands")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--isolation", action="store_true", help="pip's build isolation")
    parser.add_argument("--log", type=Path, help="summarise this launcher log only")
    parser.add_argument("--keep", type=Path, help="build in this (new) directory and keep it")
    parser.add_argument("--source", type=Path, default=ROOT, help="the tree to build (this one)")
    parser.add_argument("pip_args", nargs="*", help="extra arguments for pip (after --)")
    args = parser.parse_args(argv)
    if args.log:
        print(summarise(read_log(args.log)))
        return 0
    tmp = Path(tempfile.mkdtemp(prefix="vs-build-cpu-"))
    build = args.keep or tmp / "build"
    if build.exists():
        parser.error(f"--keep: {build} exists; the build must start from nothing")
    log = tmp / "cpu.log"
    launcher = ROOT / "scripts" / "cpu_launcher.sh"
    cmd = [sys.executable, "-m", "pip", "wheel", "--no-deps", "-v", "-w", str(tmp / "wheel")]
    if not args.isolation:
        cmd.append("--no-build-isolation")
    cmd += [
        "-C",
        f"build-dir={build}",
        "-C",
        f"cmake.define.CMAKE_CXX_COMPILER_LAUNCHER={launcher}",
        "-C",
        f"cmake.define.CMAKE_CXX_LINKER_LAUNCHER={launcher}",
        *args.pip_args,
        str(args.source),
    ]
    env = dict(os.environ, VS_CPU_LOG=str(log), CCACHE_DISABLE="1")
    load_before = os.getloadavg()
    start = time.monotonic()
    result = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    wall = time.monotonic() - start
    load_after = os.getloadavg()
    (tmp / "pip.log").write_bytes(result.stdout)
    if result.returncode != 0:
        sys.stdout.write(result.stdout.decode(errors="replace")[-4000:])
        print(f"pip failed ({result.returncode}); logs in {tmp}")
        return result.returncode
    print(summarise(read_log(log)))
    print(f"wall time of `pip wheel`: {wall:.1f} s")
    before = " ".join(f"{x:.2f}" for x in load_before)
    after = " ".join(f"{x:.2f}" for x in load_after)
    print(f"load average (1, 5, 15 min) before: {before}, after: {after}")
    print(f"logs in {tmp}")
    if not args.keep:
        shutil.rmtree(build, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
