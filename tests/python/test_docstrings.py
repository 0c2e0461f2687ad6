"""One source for each docstring: the C++ header comment is the description.

scripts/mkdoc.py turns the headers' `///` comments into bindings/docstrings.hpp; the bindings
compose each Python docstring from that description and their own numpydoc sections. These
tests hold the three halves of that contract: the generated header is current, no binding
literal repeats a sentence of a header comment (the text lives in one place), and every bound
entity's Python docstring carries its header's description (nothing was lost on the way). The
last test renders every public docstring of the compiled module through numpydoc and docutils
with warnings as errors, the check Sphinx -W makes on the documentation site.
"""

import importlib.util
import inspect
import io
import re
import sys
from pathlib import Path

import pytest
import visualservo._core as core

ROOT = Path(__file__).resolve().parents[2]


def _load_mkdoc():
    spec = importlib.util.spec_from_file_location("mkdoc", ROOT / "scripts" / "mkdoc.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules["mkdoc"] = module  # dataclasses look their module up there
    spec.loader.exec_module(module)
    return module


mkdoc = _load_mkdoc()
ENTITIES = mkdoc.read_all()


def test_generated_header_is_current():
    assert (ROOT / "bindings" / "docstrings.hpp").read_text() == mkdoc.render(ENTITIES), (
        "bindings/docstrings.hpp is not current: run scripts/mkdoc.py"
    )


def test_no_binding_literal_repeats_a_header_sentence():
    dups = mkdoc.duplicates(ENTITIES)
    assert not dups, "binding literals repeating a header comment (keep it in the header):\n" + (
        "\n".join(f"{f}:{line}: {s}" for f, line, s in dups)
    )


def test_duplicate_detector_finds_a_repeated_sentence():
    # The detector itself: a header sentence, reworded a little, counts as repeated.
    header = next(e for e in ENTITIES if e.qualified == "Camera::project")
    sentence = mkdoc.sentences(" ".join(header.comment))[0]
    words = mkdoc._words(sentence)
    assert mkdoc.similar(words, mkdoc._words(sentence.replace("given", "expressed")))
    assert not mkdoc.similar(words, mkdoc._words("Twist of the end effector in the base frame"))


def _python_object(entity):
    """The Python object bound for a C++ entity (same name, docs/conventions.md), or None."""
    if not entity.scope:
        for module in (core, getattr(core, "targets", None)):
            if module is not None and entity.key in vars(module):
                return vars(module)[entity.key]
        return None
    cls = getattr(core, entity.scope[0], None)
    if not inspect.isclass(cls) or len(entity.scope) > 1:
        return None
    if entity.key == "doc":
        return cls
    name = "__init__" if entity.key == "ctor" else entity.key
    member = _unwrap(vars(cls).get(name))
    if (
        name == "__init__"
        and not inspect.isroutine(member)
        or type(member).__name__ == "wrapper_descriptor"
    ):
        return None  # no constructor bound (an abstract base)
    if type(member).__name__ == "pybind11_static_property":
        return None  # pybind11 keeps no docstring on a static property
    return member


def _unwrap(member):
    return member.__func__ if isinstance(member, (staticmethod, classmethod)) else member


def _bound():
    pairs = []
    for e in ENTITIES:
        if e.kind in ("enum", "enum_value", "alias") or not e.python_text:
            continue
        obj = _python_object(e)
        if obj is not None:
            pairs.append((e, obj))
    return pairs


BOUND = _bound()


def test_most_bound_entities_are_found():
    # Guards the mapping below: the C++ entities that are bound under their own names.
    assert len(BOUND) > 300


def _normalized(text):
    return " ".join((text or "").split())


@pytest.mark.parametrize("entity,obj", BOUND, ids=[e.qualified for e, _ in BOUND])
def test_python_docstring_carries_the_header_description(entity, obj):
    doc = obj.__doc__ or getattr(getattr(obj, "fget", None), "__doc__", None)
    assert _normalized(entity.python_text) in _normalized(doc), (
        f"{entity.header}:{entity.line}: the docstring of {entity.qualified} lacks its header "
        "comment; bind it with doc::" + entity.qualified + " (bindings/vs_doc.hpp)"
    )


def _public_docstrings():
    out = []
    for module in (core, getattr(core, "targets", None)):
        if module is None:
            continue
        for name, obj in vars(module).items():
            if name.startswith("_") or not (inspect.isclass(obj) or callable(obj)):
                continue
            out.append((f"{module.__name__}.{name}", obj.__doc__))
            if inspect.isclass(obj):
                for attr, member in vars(obj).items():
                    if attr.startswith("_") and attr != "__init__":
                        continue
                    member = _unwrap(member)
                    doc = member.__doc__
                    if isinstance(doc, str):
                        out.append((f"{module.__name__}.{name}.{attr}", doc))
    return [(n, d) for n, d in out if d]


SIGNATURE = re.compile(r"^(?:\d+\. )?\w+\(.*\)(?: -> .*)?$|^Overloaded function\.$")


def test_every_public_docstring_renders_without_warnings():
    docutils_core = pytest.importorskip("docutils.core")
    docscrape = pytest.importorskip("numpydoc.docscrape_sphinx")
    from docutils.parsers.rst import roles

    # Sphinx's roles that numpydoc may emit, as plain text for docutils.
    for role in ("obj", "class", "func", "meth", "attr", "ref", "math"):
        roles.register_generic_role(role, __import__("docutils").nodes.literal)
    failures = []
    for name, doc in _public_docstrings():
        # pybind11's signature lines, which autodoc takes as the signature (not rendered).
        doc = "\n".join(line for line in doc.splitlines() if not SIGNATURE.match(line))
        try:
            rst = str(docscrape.SphinxDocString(inspect.cleandoc(doc)))
        except Exception as exc:  # numpydoc refuses the sections
            failures.append(f"{name}: numpydoc: {exc}")
            continue
        warnings = io.StringIO()
        docutils_core.publish_doctree(
            rst,
            settings_overrides={"warning_stream": warnings, "report_level": 2, "halt_level": 5},
        )
        if warnings.getvalue():
            failures.append(f"{name}: {warnings.getvalue().strip()}")
    assert not failures, "\n".join(failures)
