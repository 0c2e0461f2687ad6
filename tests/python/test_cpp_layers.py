"""The C++ layers of docs/architecture.md: each area of cpp/include/visualservo and cpp/src
includes only the areas below it (the control law stands on core and geometry alone), and what
core declares, core defines (every input check in one place)."""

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


_COMMENT = re.compile(r"//[^\n]*|/\*.*?\*/", re.S)
_STRING = re.compile(r'R"(\w*)\((?:.|\n)*?\)\1"|"(?:\\.|[^"\\\n])*"|\'(?:\\.|[^\'\\])*\'')
_NAME = re.compile(r"(operator\s*\S+?|~?[A-Za-z_]\w*(?:\s*::\s*~?[A-Za-z_]\w*)*)\s*\($")


def _namespace_statements(text: str):
    """(statement, terminator) of every statement of a C++ file at namespace scope (outside any
    class or function body); terminator is ";" or "{" (a body follows)."""
    text = _STRING.sub('""', _COMMENT.sub(" ", text))
    text = re.sub(r"^\s*#[^\n]*", " ", text, flags=re.M)
    stack, start = [], 0  # stack: True for a namespace's brace
    for i, char in enumerate(text):
        if char not in ";{}":
            continue
        statement = " ".join(text[start:i].split())
        start = i + 1
        at_namespace_scope = all(stack)
        if char == "{":
            opens_namespace = re.match(r"(inline\s+)?namespace\b", statement) is not None
            if at_namespace_scope and not opens_namespace and "(" in statement:
                yield statement, "{"
            stack.append(opens_namespace or statement.startswith('extern ""'))
        elif char == "}":
            if stack:
                stack.pop()
        elif at_namespace_scope and statement:
            yield statement, ";"


def _function_name(statement: str):
    """The name of the function a namespace-scope statement declares or defines, or None."""
    if re.match(r"(template|using|typedef|static_assert|friend|extern template)\b", statement):
        return None
    head = statement[: statement.find("(") + 1] if "(" in statement else ""
    if not head or "=" in head:
        return None  # not a function (a variable, possibly initialised by a call)
    match = _NAME.search(head)
    return None if match is None else re.sub(r"\s+", "", match.group(1))


def _core_definitions_outside_core(root: Path) -> list:
    """The functions declared (not defined) in a core header whose definition is not in
    cpp/src/core, with where they are defined instead (or "nowhere")."""
    include = root / "cpp" / "include" / "visualservo" / "core"
    declared = {}
    for header in sorted(include.glob("*.hpp")):
        for statement, end in _namespace_statements(header.read_text()):
            name = _function_name(statement)
            if end == ";" and name is not None and "::" not in name:
                declared.setdefault(name, header.relative_to(root))
    defined = {}
    for source in sorted((root / "cpp" / "src").rglob("*.cpp")):
        area = source.relative_to(root / "cpp" / "src").parts[0]
        for statement, end in _namespace_statements(source.read_text()):
            name = _function_name(statement)
            if end == "{" and name is not None:
                name = name.removeprefix("visualservo::")
                defined.setdefault(name, set()).add((area, source.relative_to(root)))
    found = []
    for name, header in declared.items():
        places = defined.get(name, set())
        if not any(area == "core" for area, _ in places):
            where = ", ".join(sorted(str(path) for _, path in places)) or "nowhere"
            found.append(f"{name} ({header}) is defined in {where}")
    return found


def test_what_core_declares_core_defines():
    assert _core_definitions_outside_core(ROOT) == []


def test_the_core_declarations_are_found():
    # The parser sees the declarations it is meant to check (a parser that finds none passes
    # the check above vacuously).
    include = ROOT / "cpp" / "include" / "visualservo" / "core" / "checks.hpp"
    names = {
        _function_name(statement)
        for statement, end in _namespace_statements(include.read_text())
        if end == ";"
    }
    assert {"fail_argument", "require_positive", "require_camera_matrix"} <= names
    assert "require_finite_result" not in names  # a template defined in the header


def test_a_core_declaration_defined_in_another_area_fails_the_check(tmp_path):
    # A made-up tree whose core header declares a check that the camera area defines.
    header = tmp_path / "cpp" / "include" / "visualservo" / "core" / "checks.hpp"
    header.parent.mkdir(parents=True)
    header.write_text(
        "#pragma once\nnamespace visualservo {\n"
        "/// A check.\n[[noreturn]] void fail_argument(const char* name, const char* what);\n"
        "void require_camera_matrix(const Eigen::Matrix3d& K, const char* name);\n"
        "template <typename T> void require_finite(const T& m) { if (!m.allFinite()) {} }\n"
        "class Camera { public: void check(int a); };\n"
        "}  // namespace visualservo\n"
    )
    for area, body in [
        ("core", "void fail_argument(const char* name, const char* what) { throw 1; }"),
        (
            "camera",
            "void Camera::check(int a) {}\n"
            "void require_camera_matrix(const Eigen::Matrix3d& K,\n"
            "    const char* name) { if (K(0, 0) > 0) { return; } }",
        ),
    ]:
        source = tmp_path / "cpp" / "src" / area / "x.cpp"
        source.parent.mkdir(parents=True)
        source.write_text(f"namespace visualservo {{\n{body}\n}}  // namespace visualservo\n")
    assert _core_definitions_outside_core(tmp_path) == [
        "require_camera_matrix (cpp/include/visualservo/core/checks.hpp) is defined in "
        "cpp/src/camera/x.cpp"
    ]
