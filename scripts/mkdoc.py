#!/usr/bin/env python3
"""One source for each docstring: the `///` comments of the public C++ headers.

Reads every header under cpp/include/visualservo/ and writes bindings/docstrings.hpp, one
constant per documented C++ entity (class, struct, function, method, constructor, enum, enum
value, type alias, member variable), addressed by its qualified name without the `visualservo`
namespace:

    doc::polar_point_interaction            the free function
    doc::PolarPointFeatures::doc            the class itself
    doc::PolarPointFeatures::ctor           its (first documented) constructor; ctor_2, ...
    doc::PolarPointFeatures::update         a method; overloads are update_2, update_3, ...
    doc::ServoStatus::kOk                   an enum value (a `///<` comment after it)

The bindings compose a Python docstring from the constant (the description: summary,
equations, frames, units, contracts) and their own numpydoc sections (Parameters, Returns,
Raises, Examples: what is Python-specific) with `vs_doc` (bindings/vs_doc.hpp).

The headers follow one style, so no C++ parser is needed: a `///` block documents the
declaration that follows it directly (a block followed by a blank line is the file's comment and
is not an entity's); `///<` after an enum value documents that value. The text is turned into
reStructuredText that numpydoc and Sphinx render: a line indented under its paragraph (an
equation, a matrix) starts a literal block; `std::invalid_argument` reads `ValueError` (what the
bindings raise for it). A paragraph that starts with "C++:" is for C++ readers only (say, "no
validation, hot path" of a function the binding validates) and stays out of the docstring.

Usage:
    scripts/mkdoc.py              rewrite bindings/docstrings.hpp
    scripts/mkdoc.py --check      fail (exit 1, printing the difference) when it is not current
    scripts/mkdoc.py --duplicates list the sentences of header comments that a binding string
                                  literal repeats (exit 1 if any)
    scripts/mkdoc.py --cpp-api P  write the C++ API page of the documentation to P (docs/conf.py
                                  does, into docs/cpp_api.rst, at every build)
"""

from __future__ import annotations

import argparse
import difflib
import re
import sys
import textwrap
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
INCLUDE = ROOT / "cpp" / "include"
HEADERS = INCLUDE / "visualservo"
OUTPUT = ROOT / "bindings" / "docstrings.hpp"
BINDINGS = ROOT / "bindings"

# C++ wording -> what a Python reader of the same sentence sees (the binding translates the
# exception: std::invalid_argument arrives as ValueError).
PYTHON_WORDING = [
    (re.compile(r"\bstd::invalid_argument\b"), "ValueError"),
    (re.compile(r"\bstd::overflow_error\b"), "OverflowError"),
    (re.compile(r"\bstd::out_of_range\b"), "IndexError"),
]


@dataclass
class Entity:
    """One documented C++ entity."""

    scope: tuple[str, ...]  # enclosing classes/enums (namespaces visualservo and detail dropped)
    name: str  # the C++ name ("ctor" for a constructor, "doc" for the class or enum itself)
    kind: str  # class, enum, enum_value, function, method, ctor, alias, variable
    comment: list[str]  # the comment lines without the `/// ` prefix
    header: str  # path relative to the repository root
    line: int  # 1-based line of the declaration
    key: str = field(default="")  # the constant's name inside its scope (overloads numbered)

    @property
    def qualified(self) -> str:
        return "::".join([*self.scope, self.key])

    @property
    def python_text(self) -> str:
        return to_rst(self.comment)


# ----------------------------------------------------------------------------------------------
# Reading the headers

_DECL_END = re.compile(r"[;{]")
_CLASS = re.compile(
    r"^(?:template\s*<.*>\s*)?(class|struct)\s+(?:\[\[\w+\]\]\s*)?(\w+(?:::\w+)*)\b(?!\s*;)"
)
_ENUM = re.compile(r"^enum\s+(?:class\s+|struct\s+)?(\w+)")
_ALIAS = re.compile(r"^(?:template\s*<.*>\s*)?using\s+(\w+)\s*=")
_NAMESPACE = re.compile(r"^(?:inline\s+)?namespace\s*([\w:]*)\s*\{")
_ENUM_VALUE = re.compile(r"^(k\w+|\w+)\s*(?:=\s*[^,]+)?,?\s*(?:///<\s?(.*))?$")


def _strip_comment(line: str) -> str:
    """The text of a line without // comments and string literals (for brace counting)."""
    line = re.sub(r'"(?:\\.|[^"\\])*"', '""', line)
    line = re.sub(r"'(?:\\.|[^'\\])*'", "''", line)
    return line.split("//", 1)[0]


def _declaration_complete(code: str) -> bool:
    depth = 0
    for ch in code:
        if ch == "(":
            depth += 1
        elif ch == ")":
            depth -= 1
        elif ch in ";{}" and depth == 0:
            return True
    return False


def _function_name(decl: str) -> str | None:
    """The name of the function a declaration declares, or None if it is not one."""
    decl = re.sub(r"^template\s*<[^>]*(?:<[^>]*>[^>]*)*>\s*", "", decl)
    depth = 0
    for i, ch in enumerate(decl):
        if ch == "<":
            depth += 1
        elif ch == ">":
            depth -= 1
        elif ch == "(" and depth <= 0:
            head = decl[:i].rstrip()
            m = re.search(r"(operator\s*\S+|~?\w+)$", head)
            if not m:
                return None
            name = m.group(1)
            if name in {"if", "for", "while", "return", "static_assert", "decltype"}:
                return None
            return name
        elif ch in "={;" and depth <= 0:
            return None
    return None


def read_header(path: Path, undocumented: list[Entity] | None = None) -> list[Entity]:
    """The documented entities of a header (and its undocumented declarations into
    `undocumented` when given)."""
    rel = path.relative_to(ROOT).as_posix()
    lines = path.read_text().splitlines()
    entities: list[Entity] = []
    # Stack of (kind, name, depth at which it opened): namespaces, classes, enums, other blocks.
    stack: list[tuple[str, str]] = []
    pending_opener: tuple[str, str] | None = None
    comment: list[str] = []
    comment_done = False  # a blank line after a `///` block: it is the file's comment
    i = 0
    n = len(lines)

    def scope() -> tuple[str, ...]:
        return tuple(
            part for kind, name in stack if kind in {"class", "enum"} for part in name.split("::")
        )

    def in_enum() -> bool:
        return bool(stack) and stack[-1][0] == "enum"

    def in_body() -> bool:
        # Inside a function body or an initializer: nothing there is an entity.
        return any(kind == "block" for kind, _ in stack)

    while i < n:
        raw = lines[i]
        text = raw.strip()
        if text.startswith("///") and not text.startswith("///<"):
            if comment_done:
                comment, comment_done = [], False
            body = text[3:]
            comment.append(body[1:] if body.startswith(" ") else body)
            i += 1
            continue
        if not text:
            if comment:
                comment_done = True
            i += 1
            continue
        if text.startswith("//") or text.startswith("#"):
            if text.startswith("#") and comment:
                comment, comment_done = [], False
            i += 1
            continue
        if re.match(r"^(public|private|protected)\s*:$", text) or re.match(
            r"^(?:using [\w:]+|(?:class|struct) \w+);$", text
        ):
            i += 1
            continue
        attached = comment if (comment and not comment_done) else []
        comment, comment_done = [], False

        if in_enum() and not in_body():
            # Enum values, one per line, each documented by a block before it or `///<` after.
            m = _ENUM_VALUE.match(text)
            if m and not text.startswith("}"):
                trailing = [m.group(2)] if m.group(2) else []
                j = i + 1
                while j < n and lines[j].strip().startswith("///<"):
                    trailing.append(lines[j].strip()[4:].strip())
                    j += 1
                doc = attached + trailing
                if doc:
                    entities.append(Entity(scope(), m.group(1), "enum_value", doc, rel, i + 1))
                i = j
                continue

        # Gather the whole declaration (up to `;` or `{` outside parentheses).
        j = i
        joined = _strip_comment(text)
        while not _declaration_complete(joined) and j + 1 < n:
            j += 1
            joined += " " + _strip_comment(lines[j].strip())
        decl = " ".join(joined.split())

        if not in_body() and (attached or undocumented is not None):
            found = _entity_of(decl, attached, scope(), stack, rel, i + 1)
            (entities if attached else undocumented if undocumented is not None else []).extend(
                found
            )

        # Track the scopes the declaration's lines open and close.
        for k in range(i, j + 1):
            code = _strip_comment(lines[k])
            for ch in code:
                if ch == "{":
                    if pending_opener is None:
                        pending_opener = _opener(decl, stack)
                    stack.append(pending_opener)
                    pending_opener = ("block", "")
                elif ch == "}":
                    if stack:
                        stack.pop()
            pending_opener = None
            # Single-line enums: `enum class X { kA, kB };` has no per-value documentation.
        i = j + 1
    return entities


def _opener(decl: str, stack: list[tuple[str, str]]) -> tuple[str, str]:
    """What the first `{` of a declaration opens."""
    if any(kind == "block" for kind, _ in stack):
        return ("block", "")
    m = _NAMESPACE.match(decl)
    if m:
        return ("namespace", m.group(1))
    m = _ENUM.match(decl)
    if m:
        return ("enum", m.group(1))
    m = _CLASS.match(decl)
    if m and _function_name(decl.split("{", 1)[0]) is None:
        return ("class", m.group(2))
    return ("block", "")


def _entity_of(decl, comment, scope, stack, rel, line) -> list[Entity]:
    head = decl.split("{", 1)[0].strip()
    m = _NAMESPACE.match(decl)
    if m:
        return []
    m = _ENUM.match(head)
    if m:
        return [Entity((*scope, m.group(1)), "doc", "enum", comment, rel, line)]
    m = _ALIAS.match(head)
    if m:
        return [Entity(scope, m.group(1), "alias", comment, rel, line)]
    name = _function_name(head)
    m = _CLASS.match(head)
    if m and name is None:
        # A nested class defined out of its class (class Servo::MatchedPoints) is scoped in it.
        return [Entity((*scope, *m.group(2).split("::")), "doc", "class", comment, rel, line)]
    if name is not None:
        if name.startswith("operator") or name.startswith("~"):
            return []
        if scope and name == scope[-1]:
            return [Entity(scope, "ctor", "ctor", comment, rel, line)]
        return [Entity(scope, name, "method" if scope else "function", comment, rel, line)]
    # A member variable or constant: `double gain = 0.5;`, `static constexpr int n = 3;`.
    m = re.match(r"^(?:[\w:<>,\s*&]+?)\b(\w+)\s*(?:=[^;]*|\[[^;]*\])?;$", head.rstrip(";") + ";")
    if m and not head.startswith("friend") and not m.group(1).endswith("_"):
        return [Entity(scope, m.group(1), "variable", comment, rel, line)]
    return []


def read_all(undocumented: list[Entity] | None = None) -> list[Entity]:
    entities: list[Entity] = []
    for path in sorted(HEADERS.rglob("*.hpp")):
        entities.extend(read_header(path, undocumented))
    # Constant names: overloads (and a second documented constructor) numbered in header order.
    seen: dict[tuple[tuple[str, ...], str], int] = {}
    for e in entities:
        k = (e.scope, e.name)
        seen[k] = seen.get(k, 0) + 1
        e.key = e.name if seen[k] == 1 else f"{e.name}_{seen[k]}"
    return entities


# ----------------------------------------------------------------------------------------------
# reStructuredText


# reStructuredText markup that plain prose triggers by accident: |x| (a substitution reference)
# and name_ (a hyperlink reference) become inline literals.
_BARS = re.compile(
    r"(?:^|(?<=[\s(\[{<:/'\"-]))\|(?=\S)([^|`]*?\S)\|(\^\w+)?(?=$|[\s.,;:!?)\]}'\"-])"
)
_TRAILING_UNDERSCORE = re.compile(r"(?<![`\w])(\w+_)(?=$|[\s.,;:!?)\]}'\"/-])")


_ENUM_BLOCK = re.compile(r"struct EnumNames<(\w+)>\s*\{(.*?)\n\};", re.S)
_ENUM_ARGUMENT = re.compile(r'argument = "(\w+)"')
_ENUM_ENTRY = re.compile(r'\{\s*(\w+)::(k\w+),\s*"([^"]+)"')


def _enum_python_names() -> dict[str, str]:
    """'ThreeDSource::kEstimated' -> "three_d='estimated'": every value of the EnumNames tables
    (core/enum_names.hpp), as a Python caller writes it (the argument and the name)."""
    names: dict[str, str] = {}
    for path in sorted(HEADERS.rglob("*.hpp")):
        for block in _ENUM_BLOCK.finditer(path.read_text()):
            argument = _ENUM_ARGUMENT.search(block.group(2))
            for enum, value, name in _ENUM_ENTRY.findall(block.group(2)):
                if enum == block.group(1):
                    names[f"{enum}::{value}"] = (
                        f"{argument.group(1)}='{name}'" if argument else f"'{name}'"
                    )
    return names


_ENUM_NAMES: dict[str, str] | None = None
_CPP_ENUMERATOR = re.compile(r"\b[A-Z]\w*::k[A-Z]\w*\b")
_BARE_ENUMERATOR = re.compile(r"(?<![\w:.'])k[A-Z]\w*\b")
_CONSTANT = re.compile(
    r"constexpr\s+(?:double|int|float|std::size_t|long)\s+(k[A-Z]\w*)\s*=\s*"
    r"([-+]?(?:\d+\.?\d*(?:e[-+]?\d+)?|0x1p[-+]?\d+))\s*;"
)
_SCOPED_NAME = re.compile(r"\b(?:std|Eigen)::(\w+)|\b([A-Z]\w*)::(\w+)")


def _bare_python_names() -> dict[str, str]:
    """'kEstimated' -> "'estimated'" for an enumerator written without its enumeration, when
    every enumeration that has it names it alike; 'kNoReprojection' -> '1e300' for a constant
    with a literal value."""
    names: dict[str, set[str]] = {}
    for path in sorted(HEADERS.rglob("*.hpp")):
        for block in _ENUM_BLOCK.finditer(path.read_text()):
            for _enum, value, name in _ENUM_ENTRY.findall(block.group(2)):
                names.setdefault(value, set()).add(f"'{name}'")
    out = {value: next(iter(n)) for value, n in names.items() if len(n) == 1}
    for path in sorted(HEADERS.rglob("*.hpp")):
        for constant, value in _CONSTANT.findall(path.read_text()):
            out.setdefault(constant, value)
    return out


_BARE_NAMES: dict[str, str] | None = None


def _scoped_python_name(m: re.Match) -> str:
    """std::vector -> vector, Eigen::Isometry3d -> Isometry3d, Camera::project -> Camera.project
    (the Python name of a C++ entity is its C++ name)."""
    if m.group(1):
        return m.group(1)
    return f"{m.group(2)}.{m.group(3)}"


def _python_wording(text: str) -> str:
    global _ENUM_NAMES
    if _ENUM_NAMES is None:
        _ENUM_NAMES = _enum_python_names()
    for pattern, replacement in PYTHON_WORDING:
        text = pattern.sub(replacement, text)
    # C++ enumerators read as the Python names that select them.
    text = _CPP_ENUMERATOR.sub(lambda m: _ENUM_NAMES.get(m.group(0), m.group(0)), text)
    global _BARE_NAMES
    if _BARE_NAMES is None:
        _BARE_NAMES = _bare_python_names()
    text = _BARE_ENUMERATOR.sub(lambda m: _BARE_NAMES.get(m.group(0), m.group(0)), text)
    text = _SCOPED_NAME.sub(_scoped_python_name, text)
    text = _BARS.sub(lambda m: f"``|{m.group(1)}|{m.group(2) or ''}``", text)
    return _TRAILING_UNDERSCORE.sub(r"``\1``", text)


_LIST_ITEM = re.compile(r"^(?:[-*]|\d+[.)]) ")


def _rst_only(text: str) -> str:
    """The escapes of _python_wording without its C++ -> Python rewording (the C++ API page)."""
    text = _BARS.sub(lambda m: f"``|{m.group(1)}|{m.group(2) or ''}``", text)
    return _TRAILING_UNDERSCORE.sub(r"``\1``", text)


def to_rst(comment: list[str], cpp: bool = False) -> str:
    """The docstring text of a comment: paragraphs, indented lines as literal blocks.

    With `cpp`, the text of the C++ API page: the "C++:" paragraphs kept, C++ names kept."""
    wording = _rst_only if cpp else _python_wording
    paragraphs: list[list[str]] = [[]]
    for line in comment:
        if not line.strip():
            paragraphs.append([])
        else:
            paragraphs[-1].append(line.rstrip())
    out: list[str] = []
    for para in paragraphs:
        if not para:
            continue
        if para[0].lstrip().startswith("C++:") and not cpp:
            continue  # for C++ readers only
        # Classify the lines: prose, list items and their continuation lines, and indented
        # (literal) lines; then emit each run with the blank lines reStructuredText wants.
        kinds: list[tuple[str, str]] = []
        item_col = -1  # column of the current list item's text
        for line in para:
            ind = len(line) - len(line.lstrip())
            body = line.strip()
            item = _LIST_ITEM.match(body)
            if item:
                kinds.append(("item", body))
                item_col = ind + len(item.group(0))
            elif item_col >= 0 and 0 < ind <= item_col + 1 and kinds[-1][0] in ("item", "cont"):
                kinds.append(("cont", body))
            elif ind > 0:
                kinds.append(("literal", line))
                item_col = -1
            else:
                kinds.append(("prose", body))
                item_col = -1
        previous = ""
        for k, (kind, text) in enumerate(kinds):
            group = "list" if kind in ("item", "cont") else kind
            if kind == "literal":
                if previous != "literal":
                    last = next((x for x in reversed(out) if x), "")
                    if last.endswith("::"):
                        pass
                    elif out and out[-1] and "" not in out:
                        # The summary paragraph: numpydoc dedents what follows it, so the
                        # literal block gets its own "::" paragraph.
                        out.extend(["", "::"])
                    elif out and out[-1]:
                        prev = out[-1]
                        out[-1] = prev[:-1] + "::" if prev.endswith(":") else prev + " ::"
                    else:
                        out.append("::")
                    out.append("")
                    run = [t for kk, t in kinds[k:]]
                    stop = next(
                        (i for i, (kk, _) in enumerate(kinds[k:]) if kk != "literal"), len(run)
                    )
                    indent = min(len(x) - len(x.lstrip()) for x in run[:stop])
                out.append("    " + text[indent:])
            else:
                if previous and previous != group and out and out[-1]:
                    out.append("")
                if kind == "cont":
                    marker = _LIST_ITEM.match(
                        next(t for kk, t in reversed(kinds[:k]) if kk == "item")
                    ).group(0)
                    out.append(" " * len(marker) + wording(text))
                else:
                    out.append(wording(text))
            previous = group
        if out and out[-1]:
            out.append("")
    while out and not out[-1]:
        out.pop()
    return "\n".join(out)


# ----------------------------------------------------------------------------------------------
# The generated header


def render(entities: list[Entity]) -> str:
    scopes = {e.scope[: k + 1] for e in entities for k in range(len(e.scope))}
    clashes = [e.qualified for e in entities if (*e.scope, e.key) in scopes]
    if clashes:
        raise SystemExit(f"mkdoc.py: constants named like a documented class: {clashes}")
    out = [
        "// Generated by scripts/mkdoc.py from the `///` comments of cpp/include/visualservo/:",
        "// do not edit (edit the header comment, then run scripts/mkdoc.py; CI runs --check).",
        "// One constant per documented C++ entity, by qualified name: doc::Class::doc (the",
        "// class), doc::Class::ctor, doc::Class::method, doc::function, doc::Enum::kValue;",
        "// overloads are numbered name_2, name_3, ... in header order.",
        "#pragma once",
        "",
        "// clang-format off",
        "namespace visualservo::doc {",
    ]
    by_header: dict[str, list[Entity]] = {}
    for e in entities:
        by_header.setdefault(e.header, []).append(e)
    for header, items in by_header.items():
        out.append("")
        out.append(f"// {header}")
        # Group by scope, opening nested namespaces for classes and enums.
        open_scope: tuple[str, ...] = ()
        for e in items:
            if e.scope != open_scope:
                common = 0
                while (
                    common < min(len(open_scope), len(e.scope))
                    and open_scope[common] == e.scope[common]
                ):
                    common += 1
                for _ in range(len(open_scope) - common):
                    out.append("}  // namespace")
                for name in e.scope[common:]:
                    out.append(f"namespace {name} {{")
                open_scope = e.scope
            text = e.python_text
            out.append(f'inline constexpr char {e.key}[] = R"doc({text})doc";')
        for _ in open_scope:
            out.append("}  // namespace")
    out.append("")
    out.append("}  // namespace visualservo::doc")
    out.append("// clang-format on")
    out.append("")
    return "\n".join(out)


# ----------------------------------------------------------------------------------------------
# Duplicates: a binding string literal that repeats a sentence of a header comment

_LITERAL = re.compile(r'R"(\w*)\((.*?)\)\1"|"((?:\\.|[^"\\\n])*)"', re.S)


def binding_literals() -> list[tuple[str, int, str]]:
    """(file, line, text) of every string literal of bindings/*.cpp and bindings/*.hpp (but
    the generated header)."""
    found = []
    for path in sorted(BINDINGS.glob("*.[ch]pp")):
        if path == OUTPUT:
            continue
        source = path.read_text()
        # Drop comments first (a comment may quote a sentence).
        code = re.sub(r"//[^\n]*", lambda m: " " * len(m.group(0)), source)
        for m in _LITERAL.finditer(code):
            text = m.group(2) if m.group(2) is not None else m.group(3)
            line = code.count("\n", 0, m.start()) + 1
            found.append((path.relative_to(ROOT).as_posix(), line, text))
    return found


def sentences(text: str, min_words: int = 6) -> list[str]:
    """The sentences of a text (normalized whitespace) with at least min_words words."""
    flat = " ".join(text.split())
    parts = re.split(r"(?<=[.;:!?])\s+(?=[A-Z(])", flat)
    out = []
    for p in parts:
        p = p.strip().rstrip(".;:")
        if len(p.split()) >= min_words:
            out.append(p)
    return out


_SECTION_LINE = re.compile(r"^(?:\S.* : .*|[\w, *]+|-{3,})$")


def _prose_blocks(text: str) -> list[str]:
    """The prose of a docstring literal, one block per numpydoc entry: the lines of an entry's
    description (indented under `name : type`), and the paragraphs outside the sections."""
    blocks: list[list[str]] = [[]]
    for line in text.splitlines():
        if not line.strip() or _SECTION_LINE.match(line):
            blocks.append([])
        else:
            blocks[-1].append(line.strip())
    return [" ".join(b) for b in blocks if b]


def _words(sentence: str) -> frozenset[str]:
    return frozenset(re.findall(r"[a-z0-9_^*+-]+", sentence.lower().replace("`", "")))


def similar(a: frozenset[str], b: frozenset[str], threshold: float = 0.8) -> bool:
    """Two sentences say the same when their word sets overlap by `threshold` (Jaccard): 0.8
    tells "Desired pose of the object in the camera frame" from "Initial pose of ..." (0.78)."""
    return len(a & b) >= threshold * len(a | b)


def duplicates(
    entities: list[Entity] | None = None, matches: list[Entity] | None = None
) -> list[tuple[str, int, str]]:
    """(file, line, sentence) of each binding sentence (6 words or more) that repeats a
    sentence of a header comment: the same words, or 80 % of them (Jaccard). With `matches`,
    the header entity of each repeated sentence is appended to it."""
    entities = read_all() if entities is None else entities
    header: list[frozenset[str]] = []
    owners: list[Entity] = []
    for e in entities:
        for s in sentences(" ".join(e.comment)):
            header.append(_words(s))
            owners.append(e)
    index: dict[str, list[int]] = {}
    for k, words in enumerate(header):
        for w in words:
            index.setdefault(w, []).append(k)
    dups = []
    for file, line, text in binding_literals():
        for s in (s for block in _prose_blocks(text) for s in sentences(block)):
            words = _words(s)
            counts: dict[int, int] = {}
            for w in words:
                for k in index.get(w, ()):
                    counts[k] = counts.get(k, 0) + 1
            candidates = [
                (len(words & header[k]) / len(words | header[k]), k)
                for k, c in counts.items()
                if c >= 0.8 * len(words) and similar(words, header[k])
            ]
            match = max(candidates)[1] if candidates else None
            if match is not None:
                dups.append((file, line, s))
                if matches is not None:
                    matches.append(owners[match])
    return dups


# ----------------------------------------------------------------------------------------------
# The C++ API page of the documentation site


def _declaration(entity: Entity) -> str:
    """The declaration an entity's comment documents, as the header writes it."""
    lines = (ROOT / entity.header).read_text().splitlines()[entity.line - 1 :]
    decl: list[str] = []
    for line in lines:
        code = _strip_comment(line).rstrip()
        decl.append(code)
        if code.endswith((";", "}")) or "{" in code or entity.kind == "enum_value":
            break
    text = textwrap.dedent("\n".join(decl))
    text = re.sub(r"\s*\{.*$", "", text, flags=re.S)  # an inline body: the signature only
    return text.rstrip(" ;,") + ("" if entity.kind == "enum_value" else ";")


def render_cpp_api(entities: list[Entity]) -> str:
    """reStructuredText of the C++ API: per header, each documented entity's declaration and
    comment (the same comments as the Python docstrings, with their C++ wording)."""
    out = [
        ".. Generated by scripts/mkdoc.py from the headers' /// comments (docs/conf.py runs it).",
        "",
        "C++ API",
        "=======",
        "",
        "The public headers of the C++ library, ``cpp/include/visualservo/<area>/<concept>.hpp``",
        "(CMake target ``visualservo::visualservo``, namespace ``visualservo``), with their",
        "comments: the same text as the Python docstrings of the bound names. Units, frames and",
        "notation: :doc:`conventions`.",
        "",
    ]
    by_header: dict[str, list[Entity]] = {}
    for e in entities:
        by_header.setdefault(e.header, []).append(e)
    for header, items in sorted(by_header.items()):
        title = header.removeprefix("cpp/include/visualservo/")
        out += [title, "-" * len(title), ""]
        for e in items:
            name = "::".join([*e.scope, e.name]) if e.name not in ("doc", "ctor") else None
            if name is None:
                name = (
                    "::".join(e.scope)
                    if e.name == "doc"
                    else "::".join([*e.scope, "(constructor)"])
                )
            out += [f"**{name}** ({e.kind.replace('_', ' ')})", "", ".. code-block:: cpp", ""]
            out += ["   " + line for line in _declaration(e).splitlines()]
            out += ["", to_rst(e.comment, cpp=True), ""]
    return "\n".join(out).rstrip() + "\n"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--check", action="store_true", help="fail if the header is not current")
    parser.add_argument(
        "--duplicates", action="store_true", help="list header sentences repeated by bindings"
    )
    parser.add_argument("--cpp-api", metavar="PATH", help="write the C++ API page (.rst) there")
    args = parser.parse_args()
    entities = read_all()
    if args.cpp_api:
        Path(args.cpp_api).write_text(render_cpp_api(entities))
        print(f"mkdoc.py: wrote {args.cpp_api} ({len(entities)} entities)")
        return 0
    if args.duplicates:
        dups = duplicates(entities)
        for file, line, s in dups:
            print(f"{file}:{line}: {s}")
        print(f"mkdoc.py: {len(dups)} binding sentences repeat a header comment")
        return 1 if dups else 0
    text = render(entities)
    if args.check:
        current = OUTPUT.read_text() if OUTPUT.exists() else ""
        if current == text:
            print(f"mkdoc.py: {OUTPUT.relative_to(ROOT)} is current ({len(entities)} docstrings)")
            return 0
        sys.stdout.writelines(
            difflib.unified_diff(
                current.splitlines(True),
                text.splitlines(True),
                str(OUTPUT.relative_to(ROOT)),
                "generated",
            )
        )
        print(
            "mkdoc.py: bindings/docstrings.hpp is not current; run scripts/mkdoc.py",
            file=sys.stderr,
        )
        return 1
    OUTPUT.write_text(text)
    print(f"mkdoc.py: wrote {OUTPUT.relative_to(ROOT)} ({len(entities)} docstrings)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
