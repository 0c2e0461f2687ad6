"""The C++ layers of docs/architecture.md: each area of cpp/include/visualservo and cpp/src
includes only the areas below it (the control law stands on core and geometry alone)."""

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

#: What each area may include besides itself (docs/architecture.md, "C++").
ALLOWED = {
    "core": set(),
    "geometry": {"core"},
    "camera": {"core", "geometry"},
    "features": {"core", "geometry", "camera"},
    "estimation": {"core", "geometry", "camera"},
    "robots": {"core", "geometry"},
    "control": {"core", "geometry"},
    "servo": {"core", "geometry", "camera", "features", "estimation", "control"},
    "simulation": {
        "core",
        "geometry",
        "camera",
        "features",
        "estimation",
        "control",
        "robots",
        "servo",
    },
}

INCLUDE = re.compile(r'^\s*#\s*include\s+"visualservo/(\w+)/', re.M)


def _area_files(root: Path):
    """(area, file) of every header and source of the library under `root`."""
    for base in (root / "cpp" / "include" / "visualservo", root / "cpp" / "src"):
        for path in sorted(base.rglob("*.[ch]pp")):
            yield path.relative_to(base).parts[0], path


def _violations(root: Path) -> list:
    found = []
    for area, path in _area_files(root):
        for included in INCLUDE.findall(path.read_text()):
            if included != area and included not in ALLOWED.get(area, set()):
                found.append(f"{path.relative_to(root)} ({area}) includes {included}/")
    return found


def test_every_area_is_in_the_table():
    areas = {area for area, _ in _area_files(ROOT)}
    assert areas == set(ALLOWED), "add the new area to ALLOWED and to docs/architecture.md"


def test_each_area_includes_only_the_areas_below_it():
    assert _violations(ROOT) == []


@pytest.mark.parametrize("upper", ["features", "camera"])
def test_a_control_file_including_an_upper_area_fails_the_check(tmp_path, upper):
    # The check can fail: a made-up tree whose control law includes a feature or camera header.
    header = tmp_path / "cpp" / "include" / "visualservo" / "control" / "law.hpp"
    header.parent.mkdir(parents=True)
    header.write_text(f'#pragma once\n#include "visualservo/{upper}/x.hpp"\n')
    (tmp_path / "cpp" / "src").mkdir()
    assert _violations(tmp_path) == [
        f"cpp/include/visualservo/control/law.hpp (control) includes {upper}/"
    ]
