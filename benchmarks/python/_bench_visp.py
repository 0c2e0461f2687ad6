"""The ViSP reference of ``python benchmarks/python/bench.py``: measured in the same run, or said
unavailable.

benchmarks/visp/ builds ``visualservo_visp_reference`` (ViSP 3.5 and visualservo side by side
on the same points, interleaved batches) when CMake finds ViSP; CI builds without it and a
wheel never has it. Where the program exists (next to this build's ``_core``:
``BUILD/benchmarks/visp/``, or the path in ``$VISUALSERVO_VISP_REFERENCE``), `reference` runs it
and prints its figures, ViSP's beside ours; otherwise it prints that the reference is not
available and how to build it. No typed figure stands in for a measured one.
"""

from __future__ import annotations

import os
import re
import subprocess
from pathlib import Path

PROGRAM = "visualservo_visp_reference"
ENVIRONMENT = "VISUALSERVO_VISP_REFERENCE"
HOW_TO_BUILD = (
    "install ViSP (Debian/Ubuntu: apt install libvisp-dev) and build a tree with "
    "scripts/dev_build.sh build-dev, which then builds benchmarks/visp/" + PROGRAM + " "
    f"(or set {ENVIRONMENT} to the program's path)"
)

_NUMBER = r"(\d+(?:\.\d*)?(?:[eE][-+]?\d+)?)"
_VERSION = re.compile(r"ViSP (\S+) side by side")
_IBVS = re.compile(
    rf"visualservo ImagePointFeatures\s+{_NUMBER}\s+vpServo \+ vpFeaturePoint\s+{_NUMBER}"
)
_POSE = re.compile(
    rf"^\s*n=(\d+) (3D|coplanar) (POSIT(?: \+ refinement)?)\s+{_NUMBER} \({_NUMBER} px\)\s+"
    rf"(\S+)\s+(?:{_NUMBER} \({_NUMBER} px\)|refused)",
    re.MULTILINE,
)


def find_program() -> Path | None:
    """The side-by-side program of this build tree (or ``$VISUALSERVO_VISP_REFERENCE``), or
    None where it is not built."""
    given = os.environ.get(ENVIRONMENT)
    if given:
        candidates = [Path(given)]
    else:
        from visualservo import _core

        build = Path(_core.__file__).resolve().parents[2]  # BUILD/python/visualservo/_core*.so
        candidates = [build / "benchmarks" / "visp" / PROGRAM]
    for path in candidates:
        if path.is_file() and os.access(path, os.X_OK):
            return path
    return None


def parse(text: str) -> dict:
    """The figures of the program's output: {"visp_version", "ibvs_us": (ours, visp),
    "pose_us": {(n, "3D" or "coplanar", our method, ViSP method): (ours, visp or None)}}.

    Raises ValueError when the 4-point IBVS row is not in `text`.
    """
    ibvs = _IBVS.search(text)
    if ibvs is None:
        raise ValueError("text: no 4-point IBVS row in the output of " + PROGRAM)
    version = _VERSION.search(text)
    pose = {}
    for m in _POSE.finditer(text):
        key = (int(m.group(1)), m.group(2), m.group(3), m.group(6))
        pose[key] = (float(m.group(4)), None if m.group(7) is None else float(m.group(7)))
    return {
        "visp_version": version.group(1) if version else "?",
        "ibvs_us": (float(ibvs.group(1)), float(ibvs.group(2))),
        "pose_us": pose,
    }


def reference(print_fn=print, batches: int = 20, timeout: float = 120.0) -> dict:
    """Run the side-by-side program if it is built and print its figures; returns them
    (`parse`, with "available" True and "program"), or {"available": False, "reason": ...}."""
    program = find_program()
    if program is None:
        given = os.environ.get(ENVIRONMENT)
        reason = (
            f"{ENVIRONMENT}={given} is not an executable file"
            if given
            else f"{PROGRAM} is not built here"
        )
        print_fn(f"  reference: ViSP side by side not available ({reason}: {HOW_TO_BUILD})")
        return {"available": False, "reason": reason}
    try:
        done = subprocess.run(
            [str(program), str(int(batches))],
            capture_output=True,
            text=True,
            timeout=timeout,
            check=True,
        )
        figures = parse(done.stdout)
    except (OSError, subprocess.SubprocessError, ValueError) as error:
        reason = f"{program} failed: {type(error).__name__}: {error}"
        print_fn(f"  reference: ViSP side by side not available ({reason})")
        return {"available": False, "reason": reason}
    ours, visp = figures["ibvs_us"]
    version = figures["visp_version"]
    print_fn(
        f"  reference, measured now by {program.name} (best of {int(batches)} interleaved "
        f"batches): 4-point IBVS iteration, ViSP {version} vpServo {visp:.2f} us, "
        f"visualservo {ours:.2f} us ({visp / ours:.1f}x)"
    )
    coplanar = figures["pose_us"].get(
        (20, "coplanar", "POSIT + refinement", "DEMENTHON_VIRTUAL_VS")
    )
    if coplanar is not None and coplanar[1] is not None:
        print_fn(
            f"    coplanar pose, n = 20: ViSP DEMENTHON_VIRTUAL_VS {coplanar[1]:.2f} us, "
            f"visualservo POSIT + refinement {coplanar[0]:.2f} us "
            f"({coplanar[1] / coplanar[0]:.1f}x)"
        )
    return {"available": True, "program": str(program), **figures}
