"""The fact schema is checked, not only written down.

* ``docs/facts.md`` lists exactly the predicates of :mod:`marco_asp.solving.facts` (each
  signature as the layer writes it) and the What and Where constants the layer knows.
* Every predicate a rule module reads (in a body, a condition, a #show or an
  optimisation statement) is defined by some module or declared in the layer.
* A module header's ``Reads:`` and ``Defines:`` name only predicates the module reads
  or defines (read with clingo's own parser).
"""

from __future__ import annotations

import re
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
    if term.ast_type == ast.ASTType.SymbolicTerm and term.symbol.type == SymbolType.Function \
            and term.symbol.name:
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
        for c in ([node.condition] if t == ast.ASTType.HeadAggregateElement else node.condition):
            _walk(c, role if t == ast.ASTType.HeadAggregateElement else "reads", out)
        return
    for key in node.child_keys:
        child = getattr(node, key)
        if child is None:
            continue
        for c in ([child] if hasattr(child, "ast_type") else list(child)):
            _walk(c, role, out)


def uses(path: Path) -> tuple[set, set]:
    """(predicates read, predicates defined) by the module at ``path``."""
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
                _walk(stm.term, "reads", out)   # #show p(X) : p(X): shows what it reads
        elif t == ast.ASTType.ShowSignature and stm.name:
            out.add(("reads", (stm.name, stm.arity)))

    ast.parse_files([str(path)], visit)
    return ({s for r, s in out if r == "reads"}, {s for r, s in out if r == "defines"})


# -- module headers -------------------------------------------------------------------

#: terms a header may write inside a predicate's description (what is seen: floor(F))
_TERMS = {("obj", 1), ("floor", 1), ("pic", 1), ("between", 2)}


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


def header(path: Path) -> tuple[set, set]:
    """(Reads, Defines) of the module's header comment."""
    text = path.read_text(encoding="utf-8")
    m = re.match(r"\s*%\*(.*?)\*%", text, re.DOTALL)
    assert m, f"{path.name}: no header comment"
    block = m.group(1)
    reads = re.search(r"Reads:(.*?)(?=\n\s*Defines:|\Z)", block, re.DOTALL)
    defines = re.search(r"Defines:(.*)", block, re.DOTALL)
    return (_listed(reads.group(1)) if reads else set(),
            _listed(defines.group(1)) if defines else set())


@pytest.mark.parametrize("path", MODULES, ids=lambda p: p.name)
def test_a_module_header_names_only_what_it_reads_and_defines(path):
    reads, defines = uses(path)
    said_reads, said_defines = header(path)
    assert not said_reads - reads, f"{path.name}: Reads lists what it does not read"
    assert not said_defines - defines, f"{path.name}: Defines lists what it does not define"


def test_every_predicate_read_is_defined_or_declared():
    defined = set(F.PREDICATES)
    read_by: dict = {}
    for path in MODULES:
        reads, defines = uses(path)
        defined |= defines
        for sig in reads:
            read_by.setdefault(sig, []).append(path.name)
    undeclared = {f"{n}/{a}": mods for (n, a), mods in read_by.items() if (n, a) not in defined}
    assert not undeclared, f"read but neither defined by a module nor in marco_asp/solving/facts/: {undeclared}"


# -- docs/facts.md against the layer ----------------------------------------------------

def _doc_signatures() -> set:
    """The predicates that docs/facts.md's tables list: `name(A,B)` or `name` in a row's
    first cell."""
    out = set()
    for line in DOC.read_text(encoding="utf-8").splitlines():
        m = re.match(r"\|\s*`([a-z_]\w*)(?:\(([^`]*)\))?`\s*\|", line)
        if m:
            out.add((m.group(1), len(m.group(2).split(",")) if m.group(2) else 0, line))
    return out


def test_docs_list_every_predicate_of_the_layer():
    listed = {(n, a) for n, a, _ in _doc_signatures()}
    missing = [cls.signature() for sig, cls in sorted(F.PREDICATES.items()) if sig not in listed]
    assert not missing, f"docs/facts.md does not list {missing}"


def test_docs_list_no_predicate_the_layer_does_not_declare():
    whats = {w for w in F.THINGS} | {"obj", "floor", "pic", "between"}
    for name, arity, line in _doc_signatures():
        if (name, arity) in F.PREDICATES or (name in whats) or name in F.WHERES:
            continue
        pytest.fail(f"docs/facts.md lists `{name}/{arity}`, which marco_asp/solving/facts/ does not declare: {line}")


def test_docs_write_each_predicate_as_the_layer_does():
    doc = DOC.read_text(encoding="utf-8")
    for cls in F.PREDICATES.values():
        assert f"`{cls.signature()}`" in doc, f"docs/facts.md: want `{cls.signature()}`"
