"""The edges of the fact layer: clingo symbols and ASP text to typed facts and back.

:func:`decode` reads any symbol of a declared predicate; :func:`as_facts` takes what a
front end hands over; text appears only here (:func:`facts_text` for ``--facts`` and
reports, :func:`from_text` for facts written by hand, e.g. in the rule tests).
"""

from __future__ import annotations

from collections.abc import Iterable

import clingo
from clingo import SymbolType, ast

from .terms import PREDICATES, FactError, Term


def decode(sym: clingo.Symbol) -> Term:
    """The fact a symbol of a declared predicate stands for."""
    cls = (
        PREDICATES.get((sym.name, len(sym.arguments))) if sym.type == SymbolType.Function else None
    )
    if cls is None:
        raise FactError(
            f"{sym}: no predicate {sym.name}/{len(sym.arguments) if sym.type == SymbolType.Function else 0} "
            "in the fact schema (docs/facts.md)"
        )
    try:
        return cls.from_symbol(sym)
    except FactError as exc:
        raise FactError(f"{sym}: {exc}") from None


def symbols(facts: Iterable) -> list[clingo.Symbol]:
    """Symbols of facts (typed facts or symbols already)."""
    return [f if isinstance(f, clingo.Symbol) else f.symbol() for f in facts]


def as_facts(facts) -> list[Term]:
    """Typed facts from what a front end hands over: a ``ParseResult`` (anything with a
    ``facts()`` method), typed facts, clingo symbols, or ASP text written by hand."""
    if isinstance(facts, str):
        return from_text(facts)
    if callable(getattr(facts, "facts", None)):
        facts = facts.facts()
        if isinstance(facts, str):
            return from_text(facts)
    return [decode(f) if isinstance(f, clingo.Symbol) else f for f in facts]


def from_text(text: str, where: str = "facts") -> list[Term]:
    """The facts written in ``text`` (ASP facts, as in ``docs/facts.md``), read by
    clingo's own parser and checked against the schema; a rule, a non-ground atom or an
    undeclared predicate is a clear error naming it."""
    out: list[Term] = []
    problems: list[str] = []

    def add(stm):
        if stm.ast_type in (ast.ASTType.Program, getattr(ast.ASTType, "Comment", None)):
            return
        if stm.ast_type != ast.ASTType.Rule or stm.body or stm.head.ast_type != ast.ASTType.Literal:
            problems.append(f"{where}: line {stm.location.begin.line}: not a fact: {stm}")
            return
        try:
            sym = clingo.parse_term(str(stm.head))
        except RuntimeError:
            problems.append(f"{where}: line {stm.location.begin.line}: not a ground fact: {stm}")
            return
        try:
            out.append(decode(sym))
        except FactError as exc:
            problems.append(f"{where}: line {stm.location.begin.line}: {exc}")

    try:
        ast.parse_string(
            text, add, logger=lambda code, msg: problems.append(f"{where}: {msg.strip()}")
        )
    except RuntimeError:
        pass
    if problems:
        raise FactError(problems[0].splitlines()[0])
    return out


def facts_text(facts: Iterable) -> str:
    """``facts`` as ASP text, one fact a line (the edge: ``--facts``, reports)."""
    lines = [f"{f}." for f in facts]
    return "\n".join(lines) + ("\n" if lines else "")
