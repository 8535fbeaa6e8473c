"""Statement pruning: a grounding gets only the statements its text can fire.

Why: clingo prepares every statement it is given, whatever the facts, and a text uses
few of the rule modules' ~440 statements: a paragraph without a find step fires none
of ``asp/find_goal.lp``, one without a precondition none of the precondition search.
The static atoms a grounding receives are cut the same way: only the predicates its
remaining statements mention.

What is left out, and why that is sound: a statement with a positive body literal
``p(...)`` can only fire when some atom of ``p`` can be true.  Starting from the
predicates of the text's facts, the static atoms and the externals, a statement is
*live* when every positive body literal of it (outside aggregates and conditions) can
be true, and then the predicates of its head can be true too; repeated until nothing
changes.  For an input predicate (one that only facts give, no rule defines) a literal
with a constant argument must also match a fact there: ``step(K,find)`` needs a find
step, not just a step.  A statement that is not live derives nothing in any answer set
(its body is false in every one), so leaving it out changes no answer set, and so no
plan; a #minimize or #show element whose body cannot be true contributes nothing
either.

Where: the planner prunes the grounding of a paragraph (``Planner._control``) and of a
long text's window (``Planner.solve_from``, :mod:`.windows`); its first grounding keeps every statement,
so that clingo's warnings about the rule files as written show once.  A batch of
one-sentence texts is not pruned: 64 texts together fire nearly every statement.  A
rule module with a construct this analysis does not model (#theory, #heuristic,
#project, #edge, a program part other than base) switches pruning off: every statement
is kept, as without this module.

Measured (in one process, pruning on against off, first 20 paragraphs of each map from
four headings, and 62 windows of the 10,000-word text): the same plans; grounding -16%
(L), -23% (Grid), -19% (windows).
"""

from __future__ import annotations

from collections import defaultdict
from dataclasses import dataclass

import clingo
from clingo import ast

#: a predicate: (name, arity); classical negation ``-p`` is the name "-p"
Sig = tuple[str, int]
_AT = ast.Location(ast.Position("<pruned>", 1, 1), ast.Position("<pruned>", 1, 1))


def atom_signature(term) -> tuple[Sig, list] | None:
    """The predicate of an atom's term and its argument terms, or None (a pool, a
    number, ...)."""
    name = ""
    while term.ast_type == ast.ASTType.UnaryOperation:  # -p(X)
        name, term = "-", term.argument
    if term.ast_type == ast.ASTType.Function and not term.external:
        return (name + term.name, len(term.arguments)), list(term.arguments)
    if term.ast_type == ast.ASTType.SymbolicTerm and term.symbol.type == clingo.SymbolType.Function:
        sym = term.symbol
        return (("-" if not sym.positive else "") + sym.name, len(sym.arguments)), [
            ast.SymbolicTerm(_AT, a) for a in sym.arguments
        ]
    return None


#: AST nodes that are terms (or compare terms): no atom lies below them
_TERMS = {
    ast.ASTType.Variable,
    ast.ASTType.SymbolicTerm,
    ast.ASTType.Function,
    ast.ASTType.Pool,
    ast.ASTType.UnaryOperation,
    ast.ASTType.BinaryOperation,
    ast.ASTType.Interval,
    ast.ASTType.Comparison,
    ast.ASTType.Guard,
}


def _collect(node, found: set[Sig]) -> None:
    kind = node.ast_type
    if kind == ast.ASTType.SymbolicAtom:
        t = node.symbol
        for alt in t.arguments if t.ast_type == ast.ASTType.Pool else [t]:
            got = atom_signature(alt)
            if got is not None:
                found.add(got[0])
        return
    if kind in _TERMS:
        return
    for key in node.child_keys:
        child = getattr(node, key)
        if isinstance(child, ast.AST):
            _collect(child, found)
        elif isinstance(child, (list, tuple, ast.ASTSequence)):
            for c in child:
                _collect(c, found)


def predicates_in(node) -> set[Sig]:
    """The predicates of every symbolic atom in ``node`` (an AST node or a list of them)."""
    found: set[Sig] = set()
    for n in node if isinstance(node, (list, tuple, ast.ASTSequence)) else [node]:
        if n is not None:
            _collect(n, found)
    return found


#: a positive body literal: its predicate and its constant arguments (position, symbol)
Need = tuple[Sig, tuple[tuple[int, clingo.Symbol], ...]]


def positive_atoms(body) -> list[tuple[Sig, list]]:
    """(predicate, argument terms) of each positive plain atom of a body (not an
    aggregate, a conditional literal or a comparison)."""
    out = []
    for lit in body:
        if (
            lit.ast_type != ast.ASTType.Literal
            or lit.sign != ast.Sign.NoSign
            or lit.atom.ast_type != ast.ASTType.SymbolicAtom
        ):
            continue
        got = atom_signature(lit.atom.symbol)
        if got is not None:
            out.append(got)
    return out


def _needs(body) -> tuple[Need, ...]:
    """The positive body literals a statement cannot fire without (plain atoms only: an
    aggregate or a conditional literal may hold over nothing)."""
    out = []
    for sig, args in positive_atoms(body):
        consts = tuple(
            (i, a.symbol) for i, a in enumerate(args) if a.ast_type == ast.ASTType.SymbolicTerm
        )
        out.append((sig, consts))
    return tuple(out)


class Unprunable(Exception):
    """A statement the analysis does not model."""


@dataclass(frozen=True)
class _Statement:
    stm: object
    needs: tuple[Need, ...]
    defines: frozenset[Sig]
    mentions: frozenset[Sig]


def _analyse(stm) -> _Statement:
    kind = stm.ast_type
    if kind == ast.ASTType.Rule:
        head = predicates_in(stm.head)
        return _Statement(
            stm, _needs(stm.body), frozenset(head), frozenset(head | predicates_in(stm.body))
        )
    if kind in (ast.ASTType.Minimize, ast.ASTType.ShowTerm):
        return _Statement(stm, _needs(stm.body), frozenset(), frozenset(predicates_in(stm.body)))
    if kind == ast.ASTType.External:
        atom = predicates_in(stm.atom)
        return _Statement(
            stm, _needs(stm.body), frozenset(atom), frozenset(atom | predicates_in(stm.body))
        )
    if kind == ast.ASTType.Program:
        if stm.name != "base" or stm.parameters:
            raise Unprunable(f"the program part #program {stm.name}")
        return _Statement(stm, (), frozenset(), frozenset())
    if kind in (
        ast.ASTType.Defined,
        ast.ASTType.ShowSignature,
        ast.ASTType.Definition,
        ast.ASTType.Comment,
    ):
        return _Statement(stm, (), frozenset(), frozenset())
    raise Unprunable(f"a {kind.name} statement")


#: rule file digest -> its statements analysed (once per process for each content)
_ANALYSED: dict[str, list[_Statement]] = {}


def _analysed(rf) -> list[_Statement]:
    if not rf.digest:
        return [_analyse(stm) for stm in rf.statements]
    if rf.digest not in _ANALYSED:
        _ANALYSED[rf.digest] = [_analyse(stm) for stm in rf.statements]
    return _ANALYSED[rf.digest]


def mentioned_predicates(rules) -> set[Sig]:
    """The predicates the statements of ``rules`` (RuleFiles) mention (a file the
    analysis does not model: every atom in it)."""
    out: set[Sig] = set()
    for rf in rules:
        try:
            for st in _analysed(rf):
                out |= st.mentions
        except Unprunable:
            for stm in rf.statements:
                out |= predicates_in(stm)
    return out


class Pruner:
    """The statements of rule modules (RuleFiles) a text can fire, and the static
    predicates they read (:meth:`select`)."""

    def __init__(self, rules, static: set[Sig]):
        """``rules`` None: switched off (every statement kept); ``static``: the
        predicates of the static atoms a grounding may receive."""
        self.static = set(static)
        self.statements: list[_Statement] | None = None
        if rules is None:
            self.why_not = "switched off"
            return
        try:
            self.statements = [st for rf in rules for st in _analysed(rf)]
        except Unprunable as exc:
            self.statements, self.why_not = None, str(exc)
            return
        self.why_not = ""
        self.defined: set[Sig] = set().union(*(st.defines for st in self.statements))
        #: predicate -> the statements that need it
        self._waiting_on: dict[Sig, list[int]] = defaultdict(list)
        for i, st in enumerate(self.statements):
            for sig in {sig for sig, _ in st.needs}:
                self._waiting_on[sig].append(i)
        # per statement, made once (select() goes through them all for every text): the
        # constant arguments its needs ask of the facts, (predicate, position, constant),
        # and the predicates it needs
        self._constants = [
            tuple((sig, i, sym) for sig, consts in st.needs for i, sym in consts)
            for st in self.statements
        ]
        self._needed = [frozenset(sig for sig, _ in st.needs) for st in self.statements]

    @property
    def usable(self) -> bool:
        return self.statements is not None

    def select(self, symbols, externals=()) -> tuple[list, list[Sig]]:
        """For a text's fact ``symbols`` and the ``externals`` of its grounding: the
        live statements (in their order) and the static predicates they mention."""
        assert self.statements is not None
        # each fact's arguments, by predicate (a symbol's arguments are a call into
        # clingo that makes a new list: asked once per fact)
        facts: dict[Sig, list[list[clingo.Symbol]]] = defaultdict(list)
        for sym in (*symbols, *externals):
            args = sym.arguments
            facts[(("-" if not sym.positive else "") + sym.name, len(args))].append(args)
        # the values each input predicate has at each argument position
        values: dict[Sig, list[set]] = {
            sig: [set(column) for column in zip(*rows)]
            for sig, rows in facts.items()
            if sig not in self.defined
        }
        possible: set[Sig] = set(facts) | self.static
        missing: list[set[Sig] | None] = []
        for constants, needed in zip(self._constants, self._needed):
            ok = True
            for sig, i, sym in constants:
                seen = values.get(sig)
                if seen is not None and sym not in seen[i]:
                    ok = False
                    break
            missing.append(set(needed - possible) if ok else None)
        live = [m is not None and not m for m in missing]
        queue = [i for i, ok in enumerate(live) if ok]
        while queue:
            for sig in self.statements[queue.pop()].defines:
                if sig in possible:
                    continue
                possible.add(sig)
                for j in self._waiting_on.get(sig, ()):
                    m = missing[j]
                    if m is not None and sig in m:
                        m.discard(sig)
                        if not m and not live[j]:
                            live[j] = True
                            queue.append(j)
        kept = [st for st, ok in zip(self.statements, live) if ok]
        mentioned = set().union(*(st.mentions for st in kept)) if kept else set()
        return [st.stm for st in kept], sorted(mentioned & set(self.static))
