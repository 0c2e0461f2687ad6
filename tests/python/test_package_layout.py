"""The package's layout: imports go one way (no cycle, no late import of its own modules), and
``import visualservo`` needs numpy alone, the optional parts naming the pip extra they need."""

import ast
import subprocess
import sys
from pathlib import Path

import pytest
import visualservo

PACKAGE = Path(visualservo.__file__).resolve().parent

#: The command line loads each command's module when that command runs (a fast ``--help``).
LATE_IMPORTS_ALLOWED = {"visualservo.cli"}
#: The packages over optional dependencies (cyclonedds, rosbags, rerun, mujoco, opencv) and the
#: two entries into them (sensing="keypoints", the suite's MuJoCo platform) load a part only when
#: it runs, so that a missing extra fails where it is used and names it. Hoisting those imports
#: behind import-time guards is left to do; a cycle through them still fails the test above.
LATE_IMPORTS_ALLOWED_UNDER = (
    "visualservo.ros2",
    "visualservo.runtime",
    "visualservo.sim",
    "visualservo.perception",
    "visualservo._simulate",
    "visualservo.tasks",
)

#: Optional third-party modules: ``import visualservo`` must load none of them.
OPTIONAL = ("cv2", "matplotlib", "PIL", "pandas", "pyarrow", "tqdm", "dask", "mujoco")


def _module_name(path: Path) -> str:
    parts = ("visualservo", *path.relative_to(PACKAGE).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


#: Modules without Python source: the compiled core and the version file CMake writes.
COMPILED = ("visualservo._core", "visualservo._version")


def _modules() -> dict:
    """{module name: its .py file (None for the compiled ones)}."""
    modules = dict.fromkeys(COMPILED)
    modules.update({_module_name(p): p for p in PACKAGE.rglob("*.py")})
    return modules


def _imports(name: str, path: Path, modules: dict):
    """(imported visualservo module, line, at module level?) for every import in the file."""
    tree = ast.parse(path.read_text(), str(path))
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    top_level = {id(node) for node in tree.body}
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            targets = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - node.level + 1]
                module = ".".join([*base, node.module] if node.module else base)
            else:
                module = node.module or ""
            # `from package import submodule` imports the submodule.
            targets = [
                f"{module}.{a.name}" if f"{module}.{a.name}" in modules else module
                for a in node.names
            ]
        else:
            continue
        for target in targets:
            if target == "visualservo" or target.startswith("visualservo."):
                while target not in modules and "." in target:  # visualservo._core.x -> ._core
                    target = target.rpartition(".")[0]
                yield target, node.lineno, id(node) in top_level or _in_guard(tree, node)


def _in_guard(tree, node) -> bool:
    """True when `node` sits in a module-level if/try block (still imported at import time)."""
    for statement in tree.body:
        if isinstance(statement, (ast.If, ast.Try)) and any(n is node for n in ast.walk(statement)):
            return True
    return False


def _graph(modules: dict) -> dict:
    return {
        name: {t for t, _, _ in _imports(name, path, modules) if t != name and t in modules}
        for name, path in modules.items()
        if path is not None
    } | {name: set() for name, path in modules.items() if path is None}


def _cycles(graph: dict) -> list:
    """The cycles a depth-first search closes (each as a list of modules, first = last)."""
    state, stack, cycles = {}, [], []

    def visit(node):
        state[node] = "open"
        stack.append(node)
        for nxt in sorted(graph[node]):
            if state.get(nxt) == "open":
                cycles.append([*stack[stack.index(nxt) :], nxt])
            elif nxt not in state:
                visit(nxt)
        stack.pop()
        state[node] = "done"

    for node in sorted(graph):
        if node not in state:
            visit(node)
    return cycles


def _late(modules: dict) -> list:
    return [
        f"{name}:{line} imports {target} inside a function"
        for name, path in sorted(modules.items())
        if path is not None
        and name not in LATE_IMPORTS_ALLOWED
        and not name.startswith(LATE_IMPORTS_ALLOWED_UNDER)
        for target, line, top in _imports(name, path, modules)
        if not top
    ]


def test_the_package_imports_have_no_cycle():
    graph = _graph(_modules())
    assert "visualservo.tasks" in graph["visualservo.campaign._spec"]  # the walk sees imports
    assert "visualservo.paper._setups" in graph["visualservo.tasks"]
    cycles = _cycles(graph)
    assert cycles == [], "import cycles: " + "; ".join(" -> ".join(c) for c in cycles)


def test_no_late_import_of_the_package_s_own_modules():
    assert _late(_modules()) == []


def test_the_walk_finds_a_cycle_and_a_late_import(tmp_path, monkeypatch):
    # The checks above can fail: a made-up pair of modules importing each other, one late.
    package = tmp_path / "visualservo"
    (package / "sub").mkdir(parents=True)
    (package / "__init__.py").write_text("")
    (package / "sub" / "__init__.py").write_text("")
    (package / "a.py").write_text("from .sub import b\n")
    (package / "sub" / "b.py").write_text("def f():\n    from ..a import x\n")
    monkeypatch.setattr(sys.modules[__name__], "PACKAGE", package)
    modules = _modules()
    assert _cycles(_graph(modules)) == [["visualservo.a", "visualservo.sub.b", "visualservo.a"]]
    assert _late(modules) == ["visualservo.sub.b:2 imports visualservo.a inside a function"]


#: A short IBVS run (history recorded) as RUN.
RUN_CODE = (
    "import visualservo as vs\n"
    "camera = vs.Camera(500.0, 500.0, 320.0, 240.0, width=640, height=480)\n"
    "RUN = vs.simulate('ibvs', vs.targets.square(0.1), vs.pose([0, 0, 0.5], [0, 0, 0.1]),"
    " vs.pose([0, 0, 0.4], [0, 0, 0]), camera=camera)\n"
)


def _run(code: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=False, timeout=120
    )


def test_import_visualservo_needs_numpy_alone():
    # Every optional dependency made unimportable (None in sys.modules blocks an import).
    block = "import sys\n" + "".join(f"sys.modules[{m!r}] = None\n" for m in OPTIONAL)
    code = block + (
        "import visualservo, visualservo.tasks, visualservo.campaign, visualservo.paper\n"
        "import visualservo.paper.experiments, visualservo.imaging, visualservo.plotting\n"
        f"{RUN_CODE}print(RUN.status)\n"
    )
    result = _run(code)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == "converged"


@pytest.mark.parametrize(
    ("module", "call", "extra"),
    [
        (
            "visualservo.imaging",
            "as_gray(__import__('numpy').zeros((4, 4, 3), 'uint8'))",
            "imaging",
        ),
        ("visualservo.campaign", "summarize(None)", "campaign"),
        ("visualservo.plotting", "plot_image_trajectories(RUN)", "plot"),
    ],
)
def test_a_missing_extra_is_named(module, call, extra):
    blocked = {"imaging": "cv2", "campaign": "pandas", "plot": "matplotlib"}[extra]
    code = (
        f"import sys\nsys.modules[{blocked!r}] = None\nimport {module} as m\n{RUN_CODE}"
        f"try:\n    m.{call}\nexcept ImportError as e:\n    print(e)\n"
    )
    result = _run(code)
    assert result.returncode == 0, result.stderr
    assert f"pip install 'visualservo[{extra}]'" in result.stdout
