"""The fact schema and the rule modules' interface are checked, not only written down.

* ``docs/facts.md`` lists exactly the predicates of :mod:`marco_asp.solving.facts` (each
  signature as the layer writes it) and the What and Where constants the layer knows,
  and exactly the extension points below.
* Every predicate a rule module reads (in a body, a condition, a #show or an
  optimisation statement) is defined by some module or declared in the layer.
* A module header's ``Reads:``, ``Defines:``, ``Helpers:`` and ``Shows:`` say exactly
  what the module reads, defines and shows (read with clingo's own parser): Reads what
  it reads from elsewhere (and the extension points it reads), Defines what other
  modules or the Python side may use, Helpers what only the module itself reads.
* A predicate defined by two modules is an extension point (docs/facts.md), never a
  helper that two modules happen to name alike.
"""

from __future__ import annotations

import re
from functools import lru_cache
from pathlib import Path

import pytest
from clingo import SymbolType, ast

from marco_asp import ASP_DIR, PROJECT_ROOT
from marco_asp.solving import facts as F

DOC = PROJECT_ROOT / "docs" / "facts.md"
MODULES = sorted(ASP_DIR.glob("*.lp"))


# -- what a module reads and defines, by clingo's parser ------------------------------


def _signature(term):
    """(name, arity) of an atom's term, or None (comparisons, tuples, numbers)."""
    if term.ast_type == ast.ASTType.Function and term.name:
        return [(term.name, len(term.arguments))]
    if (
        term.ast_type == ast.ASTType.SymbolicTerm
        and term.symbol.type == SymbolType.Function
        and term.symbol.name
    ):
        return [(term.symbol.name, len(term.symbol.arguments))]
    if term.ast_type == ast.ASTType.Pool:
        return [s for t in term.arguments for s in (_signature(t) or [])]
    return None


def _walk(node, role: str, out: set) -> None:
    t = node.ast_type
    if t == ast.ASTType.SymbolicAtom:
        for sig in _signature(node.symbol) or []:
            out.add((role, sig))
        return
    if t == ast.ASTType.ConditionalLiteral:
        _walk(node.literal, role, out)
        for c in node.condition:
            _walk(c, "reads", out)
        return
    if t in (ast.ASTType.HeadAggregateElement, ast.ASTType.BodyAggregateElement):
        for c in [node.condition] if t == ast.ASTType.HeadAggregateElement else node.condition:
            _walk(c, role if t == ast.ASTType.HeadAggregateElement else "reads", out)
        return
    for key in node.child_keys:
        child = getattr(node, key)
        if child is None:
            continue
        for c in [child] if hasattr(child, "ast_type") else list(child):
            _walk(c, role, out)


@lru_cache(maxsize=None)
def _uses(path: Path) -> dict[str, frozenset]:
    """The predicates the module at ``path`` reads, defines and shows, by role (parsed once
    per path: the modules do not change while the tests run)."""
    out: set = set()

    def visit(stm):
        t = stm.ast_type
        if t == ast.ASTType.Rule:
            _walk(stm.head, "defines", out)
            for lit in stm.body:
                _walk(lit, "reads", out)
        elif t == ast.ASTType.External:
            _walk(stm.atom, "defines", out)
            for lit in stm.body:
                _walk(lit, "reads", out)
        elif t in (ast.ASTType.ShowTerm, ast.ASTType.Minimize):
            for lit in stm.body:
                _walk(lit, "reads", out)
            if t == ast.ASTType.ShowTerm:
                for sig in _signature(stm.term) or []:  # #show do(K,main,P,H) : ...
                    out.add(("shows", sig))
        elif t == ast.ASTType.ShowSignature and stm.name:  # #show chosen/2: shows what it reads
            out.add(("reads", (stm.name, stm.arity)))
            out.add(("shows", (stm.name, stm.arity)))

    ast.parse_files([str(path)], visit)
    return {
        role: frozenset(s for r, s in out if r == role) for role in ("reads", "defines", "shows")
    }


def uses(path: Path) -> tuple[set, set]:
    """(predicates read, predicates defined) by the module at ``path``."""
    u = _uses(path)
    return u["reads"], u["defines"]


#: the extension points: predicates that several modules define, each adding what it
#: models (docs/facts.md, "Extension points"); any other predicate has one defining module
EXTENSION_POINTS = {
    ("offer_implicit", 6),
    ("offer_main", 6),
    ("penalty", 3),
    ("part_holds", 5),
    ("unmet", 2),
    ("travel_dist", 2),
}


def interface(path: Path, read_elsewhere: set) -> dict[str, set]:
    """What the module's header must say: Reads (what it reads and does not define
    itself, and the extension points it reads), Defines (what it defines that another
    module reads, the layer declares, or an extension point), Helpers (what it defines
    for itself alone) and Shows."""
    u = _uses(path)
    reads, defines = u["reads"], u["defines"]
    public = {
        s for s in defines if s in read_elsewhere or s in F.PREDICATES or s in EXTENSION_POINTS
    }
    return {
        "Reads": {s for s in reads if s not in defines or s in EXTENSION_POINTS},
        "Defines": public,
        "Helpers": defines - public,
        "Shows": u["shows"],
    }


def _readers() -> dict:
    """predicate -> the modules that read it."""
    out: dict = {}
    for path in MODULES:
        for sig in _uses(path)["reads"]:
            out.setdefault(sig, set()).add(path.name)
    return out


# -- module headers -------------------------------------------------------------------

#: terms a header may write inside a predicate's description (what is seen: floor(F))
_TERMS = {
    ("obj", 1),
    ("floor", 1),
    ("pic", 1),
    ("between", 2),
    ("region", 1),
    ("region_end", 1),
    ("region_middle", 1),
}


def _listed(text: str) -> set:
    """The predicates a header section names: name/N or name(Args) (not the terms of
    What: floor(F), pic(W) ...)."""
    found = {(n, int(a)) for n, a in re.findall(r"\b([a-z_]\w*)/(\d+)", text)}
    for name, args in re.findall(r"\b([a-z_]\w*)\(((?:[^()]|\([^()]*\))*)\)", text):
        depth, arity = 0, 1
        for ch in args:
            depth += ch == "("
            depth -= ch == ")"
            arity += ch == "," and depth == 0
        found.add((name, arity))
    return found - _TERMS


SECTIONS = ("Reads", "Defines", "Helpers", "Shows")


def header(path: Path) -> dict[str, set]:
    """The predicates each section of the module's header comment names.  A section
    runs from its label (``Reads:`` at the start of a line) to the next label or a blank
    line."""
    text = path.read_text(encoding="utf-8")
    m = re.match(r"\s*%\*(.*?)\*%", text, re.DOTALL)
    assert m, f"{path.name}: no header comment"
    out: dict[str, set] = {s: set() for s in SECTIONS}
    current = None
    for line in m.group(1).splitlines():
        label = re.match(r"([A-Z]\w*):", line)
        if label:
            current = label.group(1) if label.group(1) in SECTIONS else None
            line = line[label.end() :]
        elif not line.strip():
            current = None
        if current:
            out[current] |= _listed(line)
    return out


def _named(sigs) -> list[str]:
    return sorted(f"{n}/{a}" for n, a in sigs)


@pytest.mark.parametrize("path", MODULES, ids=lambda p: p.name)
def test_a_module_header_says_exactly_what_it_reads_defines_and_shows(path):
    readers = _readers()
    read_elsewhere = {s for s, mods in readers.items() if mods - {path.name}}
    want = interface(path, read_elsewhere)
    said = header(path)
    for section in SECTIONS:
        missing, extra = want[section] - said[section], said[section] - want[section]
        assert not missing and not extra, (
            f"{path.name}: {section}: missing {_named(missing)}, listed but not so {_named(extra)}"
        )


def test_the_header_check_finds_a_name_missing_from_a_section(tmp_path):
    # a drawn module: its header forgets f/1, which the rule reads, and ends Helpers at the
    # blank line (e/1 after it is prose, not a section)
    path = tmp_path / "m.lp"
    path.write_text(
        "%*\nm.lp -- a test.\nReads:   a/1,\n         b(X,Y).\nDefines: c(X) (a thing)."
        "\nHelpers: d/0.\n\nNotes: e/1 is not in a section.\n*%\n"
        "c(X) :- a(X), b(X,_), f(X).\nd :- c(1).\n",
        encoding="utf-8",
    )
    assert header(path) == {
        "Reads": {("a", 1), ("b", 2)},
        "Defines": {("c", 1)},
        "Helpers": {("d", 0)},
        "Shows": set(),
    }
    want = interface(path, read_elsewhere={("c", 1)})
    assert want["Reads"] - header(path)["Reads"] == {("f", 1)}
    assert want["Defines"] == {("c", 1)} and want["Helpers"] == {("d", 0)}


def test_a_predicate_defined_by_two_modules_is_an_extension_point():
    by: dict = {}
    for path in MODULES:
        for sig in _uses(path)["defines"]:
            by.setdefault(sig, []).append(path.name)
    shared = {
        f"{n}/{a}": mods
        for (n, a), mods in by.items()
        if len(mods) > 1 and (n, a) not in EXTENSION_POINTS
    }
    assert not shared, f"defined by several modules, but not an extension point: {shared}"


def test_every_extension_point_is_defined_and_read_by_the_modules():
    readers = _readers()
    for sig in sorted(EXTENSION_POINTS):
        assert any(sig in _uses(p)["defines"] for p in MODULES), f"{sig}: no module defines it"
        assert sig in readers, f"{sig}: no module reads it"


# -- docs/facts.md against the layer ----------------------------------------------------

#: the heading of docs/facts.md's part on the modules' own interface; the layer's
#: predicates are the ones listed above it
MODULES_PART = "## Rule modules: the extension points"


def _doc_parts() -> tuple[str, str]:
    """docs/facts.md: (the layer's part, the rule modules' part)."""
    text = DOC.read_text(encoding="utf-8")
    assert MODULES_PART in text, f"docs/facts.md: no section {MODULES_PART!r}"
    i = text.index(MODULES_PART)
    return text[:i], text[i:]


def _doc_signatures(text: str | None = None) -> set:
    """The predicates that a part of docs/facts.md's tables list (default: the layer's):
    `name(A,B)` or `name` in a row's first cell."""
    out = set()
    for line in (_doc_parts()[0] if text is None else text).splitlines():
        m = re.match(r"\|\s*`([a-z_]\w*)(?:\(([^`]*)\))?`\s*\|", line)
        if m:
            out.add((m.group(1), len(m.group(2).split(",")) if m.group(2) else 0, line))
    return out


def test_docs_list_exactly_the_extension_points():
    part = _doc_parts()[1]
    table = part[part.index("### The extension points") : part.index("**`offer_implicit")]
    listed = {(n, a) for n, a, _ in _doc_signatures(table)}
    assert listed == EXTENSION_POINTS, f"docs/facts.md's extension points: {_named(listed)}"


def test_docs_list_what_a_module_may_read_as_the_modules_define_it():
    # every predicate of "What a module may read" is defined by the module the row names
    part = _doc_parts()[1]
    table = part[part.index("### What a module may read") : part.index("A module must not")]
    for line in table.splitlines():
        if not line.startswith("| `"):
            continue
        cells = [c.strip() for c in line.strip("|").split("|")]
        module = ASP_DIR / cells[-1]
        sigs = _listed(cells[0].replace("`", ""))
        assert sigs <= _uses(module)["defines"], f"{line}: not all defined by {module.name}"


def test_docs_list_every_predicate_of_the_layer():
    listed = {(n, a) for n, a, _ in _doc_signatures()}
    missing = [cls.signature() for sig, cls in sorted(F.PREDICATES.items()) if sig not in listed]
    assert not missing, f"docs/facts.md does not list {missing}"


def test_docs_list_no_predicate_the_layer_does_not_declare():
    whats = {w for w in F.THINGS} | {
        "obj",
        "floor",
        "pic",
        "between",
        "region",
        "region_end",
        "region_middle",
    }
    for name, arity, line in _doc_signatures():
        if (name, arity) in F.PREDICATES or (name in whats) or name in F.WHERES:
            continue
        pytest.fail(
            f"docs/facts.md lists `{name}/{arity}`, which marco_asp/solving/facts/ does not declare: {line}"
        )


def test_docs_write_each_predicate_as_the_layer_does():
    doc = DOC.read_text(encoding="utf-8")
    for cls in F.PREDICATES.values():
        assert f"`{cls.signature()}`" in doc, f"docs/facts.md: want `{cls.signature()}`"
