"""Python help speaks Python: every parameter of every public call of visualservo and its public
subpackages is documented in the numpydoc "Parameters" (or "Other Parameters") section of its
docstring, and no public docstring or signature shows a C++ identifier."""

import ast
import importlib
import inspect
import pkgutil
import re

import pytest
import visualservo as vs

docscrape = pytest.importorskip("numpydoc.docscrape", reason="numpydoc parses the docstrings")

#: Subpackages whose import needs an optional dependency (they are walked when it is there).
OPTIONAL = {"ros2": "rclpy", "sim": "mujoco"}

#: A pybind11 signature line: "name(arguments) -> returns", "1. name(...)" for an overload.
SIGNATURE = re.compile(r"^(?:\d+\. )?(\w+)\((.*)\)(?: -> .*)?$")

#: C++ spellings a Python reader should never meet: namespaces, Class::member, kEnumerators.
CPP = re.compile(r"\b(?:std|Eigen)::\w+|\b[A-Z]\w*::\w+|(?<![\w'\"`.])k[A-Z][a-z]\w*\b")


def _modules():
    out = [vs, vs.targets]
    for info in pkgutil.iter_modules(vs.__path__):
        if info.name.startswith("_") or not info.ispkg:
            continue
        if info.name in OPTIONAL:
            try:
                importlib.import_module(OPTIONAL[info.name])
            except ImportError:
                continue
        out.append(importlib.import_module(f"visualservo.{info.name}"))
    return out


def _public(module):
    names = getattr(module, "__all__", None)
    if names is None:
        names = [n for n in dir(module) if not n.startswith("_")]
    for name in names:
        obj = getattr(module, name, None)
        if inspect.isclass(obj) or inspect.isroutine(obj):
            if (getattr(obj, "__module__", "") or "").startswith("visualservo"):
                yield f"{module.__name__}.{name}", obj


def _calls():
    """(qualified name, callable, docstrings that may document its parameters)."""
    seen = set()
    for module in _modules():
        for name, obj in _public(module):
            if id(obj) in seen:
                continue
            seen.add(id(obj))
            if inspect.isclass(obj):
                init = obj.__dict__.get("__init__")
                docs = [obj.__doc__, getattr(init, "__doc__", None)]
                yield name, obj, docs
                for attr, member in vars(obj).items():
                    if attr.startswith("_"):
                        continue
                    if isinstance(member, (staticmethod, classmethod)):
                        member = member.__func__
                    if inspect.isroutine(member):
                        yield f"{name}.{attr}", member, [member.__doc__]
            else:
                yield name, obj, [obj.__doc__]


def _signature_names(line: str) -> list[str]:
    m = SIGNATURE.match(line.strip())
    try:
        tree = ast.parse(f"def f({m.group(2)}): pass")
    except SyntaxError:
        return []
    a = tree.body[0].args
    return [x.arg for x in a.posonlyargs + a.args + a.kwonlyargs]


def _parameters(obj) -> set[str]:
    """The names a caller passes: self, cls, *args and **kwargs left out."""
    target = obj.__init__ if inspect.isclass(obj) and "__signature__" not in vars(obj) else obj
    try:
        signature = inspect.signature(obj)
    except (ValueError, TypeError):
        names = []
        for line in (target.__doc__ or "").splitlines():
            if SIGNATURE.match(line.strip()):
                names += _signature_names(line)
        return {n for n in names if n not in ("self", "cls", "arg0")} - {"args", "kwargs"}
    return {
        p.name
        for p in signature.parameters.values()
        if p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD) and p.name not in ("self", "cls")
    }


def _documented(docs, attributes=False) -> set[str]:
    """The names of the Parameters sections (and, for a record type whose constructor takes its
    fields, of its Attributes section)."""
    out = set()
    for doc in docs:
        if not doc:
            continue
        lines = [line for line in doc.splitlines() if not SIGNATURE.match(line.strip())]
        parsed = docscrape.NumpyDocString(inspect.cleandoc("\n".join(lines)))
        sections = ("Parameters", "Other Parameters") + (("Attributes",) if attributes else ())
        for section in sections:
            for p in parsed[section]:
                for name in p.name.split(","):
                    out.add(name.strip().lstrip("*"))
    return out


CALLS = list(_calls())
NAMES = {c[0] for c in CALLS}

#: Parameters not documented yet, by call: this list may only shrink (document them and
#: remove the entry); a parameter missing elsewhere fails the test.
KNOWN_UNDOCUMENTED = {}


def test_the_walk_finds_the_public_api():
    names = {name for name, _, _ in CALLS}
    for expected in ("visualservo.simulate", "visualservo.Servo", "visualservo.Servo.update"):
        assert expected in names
    assert len(CALLS) > 300


def _record(obj) -> bool:
    """A dataclass or named tuple: its constructor's parameters are its documented fields."""
    return inspect.isclass(obj) and (
        hasattr(obj, "__dataclass_fields__") or (issubclass(obj, tuple) and hasattr(obj, "_fields"))
    )


def _undocumented(name, obj, docs) -> set[str]:
    return _parameters(obj) - _documented(docs, attributes=_record(obj))


def test_every_parameter_is_documented():
    """No undocumented parameter but those of KNOWN_UNDOCUMENTED, which may only shrink: an
    entry whose parameters became documented must leave the list."""
    found = {}
    for name, obj, docs in CALLS:
        missing = _undocumented(name, obj, docs)
        if missing:
            found[name] = sorted(missing)
    new = {n: m for n, m in found.items() if set(m) - set(KNOWN_UNDOCUMENTED.get(n, ()))}
    assert not new, "document these parameters:\n" + "\n".join(f"{n}: {m}" for n, m in new.items())
    stale = sorted(
        n for n, m in KNOWN_UNDOCUMENTED.items() if set(m) - set(found.get(n, ())) and n in NAMES
    )
    assert not stale, f"documented now, remove from KNOWN_UNDOCUMENTED: {stale}"


def test_no_public_docstring_or_signature_shows_a_cpp_identifier():
    found = []
    for name, obj, docs in CALLS:
        for doc in docs:
            for m in CPP.finditer(doc or ""):
                found.append(f"{name}: {m.group(0)}")
        try:
            text = str(inspect.signature(obj))
        except (ValueError, TypeError):
            continue
        found += [f"{name} (signature): {m.group(0)}" for m in CPP.finditer(text)]
    assert not found, "\n".join(sorted(set(found)))
