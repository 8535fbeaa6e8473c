"""Plans without recovery first: a text is solved without the recovery module's moves
(``asp/recover.lp``: a relaxed travel, a skipped step), and grounded with them only
when its plan might lose to one that uses them.

Why: recovery offers a relaxed travel and a skip wherever a step may begin, and every
pose a relaxed travel reaches begins a new fan of offers for the next step.  On the
development paragraphs the program without ``recover.lp`` has a third of the ground
rules, and about four runs in five need no more than it (their optimal plan costs
less than any recovery move).

Why the plan is the one the whole program gives.  Let F be the whole program and R
the same without the recovery module's statements:

1. R has exactly the answer sets of F that make no recovery move (the same shown atoms,
   the same costs).  The module only offers moves of its own kinds (``offer_main/6``
   heads with a constant kind) and charges for them (``penalty/3`` heads, each with a
   body that makes a ``main_move/6`` of one of those kinds); no statement elsewhere
   reads ``offer_main/6`` but as the condition of a choice (steps.lp's main phase), and
   none reads ``penalty/3`` but a ``#minimize``.  :func:`analyse` checks all this on the
   statements as written.
2. Every recovery move costs at least :attr:`RecoveryCut.floor` at the priority of the
   ``#minimize`` over ``penalty/3``: for each kind, the least weight of a set of its
   penalty rules that covers every case (one with no further condition, or two whose
   further conditions are one literal and its negation), read from the module, so an
   edit of its weights moves the floor, and a shape this does not model switches the
   cut off.
3. No cost is negative: a ``#minimize`` at that priority or above whose weight is a
   negative number, or not a number or a variable, switches the cut off, and so does a
   rule that gives the atom a weight is taken from (``penalty(K,C,W)``,
   ``reading(S,R,C)``) a negative number; weights computed by rules are checked on R's
   ground atoms (:meth:`RecoveryCut.costs_nonnegative`).  Rules that would give a negative
   penalty only at poses a recovery move reaches are not seen there: the modules'
   penalties are costs, never gains (prefer.lp).

So when R's optimum costs nothing above that priority and less than the floor at it,
every plan that makes a recovery move is strictly worse, F's optimal plans are R's,
and the canonical choice among them (:mod:`.canonical`) is the same plan.  Otherwise
(a costlier optimum, no plan, the time limit, ties not all enumerated) the text is
grounded and solved whole, as before.  Long texts' windows are solved whole from the
start: eight steps of corpus text cost more than the floor in three windows of four,
so the first attempt would mostly be wasted.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import clingo
from clingo import ast

from .pruning import Sig, atom_signature, positive_atoms, predicates_in

#: the module whose moves are tried last, by file stem
RECOVERY_MODULE = "recover"
OFFER: Sig = ("offer_main", 6)
MOVE: Sig = ("main_move", 6)
PENALTY: Sig = ("penalty", 3)


@dataclass(frozen=True)
class RecoveryCut:
    """What makes a plan without recovery final (see the module's docstring)."""

    #: the least cost of any recovery move, at the penalty priority
    floor: int
    #: the priority of the #minimize over penalty/3
    level: int
    #: atoms whose argument gives a weight at ``level`` or above: (predicate, position)
    weight_sources: tuple[tuple[Sig, int], ...]
    #: the priorities of every #minimize, highest first: the cost vector of a plan
    #: without recovery must have them all, as the whole program's does (clingo leaves
    #: out a level with no ground element: crf_decode.lp's level 3 charges only
    #: recovery moves, and its plans are left to the whole program)
    priorities: tuple[int, ...]

    def settles(self, cost: Sequence[int], priorities: Sequence[int]) -> bool:
        """Whether an optimum of this cost (one value per priority) without recovery is
        the optimum with it."""
        if len(cost) != len(priorities) or tuple(priorities) != self.priorities:
            return False
        for value, priority in zip(cost, priorities):
            if priority > self.level and value != 0:
                return False
            if priority == self.level and value >= self.floor:
                return False
        return True

    def costs_nonnegative(self, ctl: clingo.Control, tagged: bool = False) -> bool:
        """Whether no weight the ground program can charge at the penalty priority or
        above (from its atoms) is a negative number.  A weight that is no number
        (``penalty(K,C,#sup)`` from a #min over nothing, which no model makes true) is
        not charged: clingo drops a #minimize element whose weight is not an integer.
        ``tagged``: a batch's program (:mod:`.batch`)."""
        shift = 1 if tagged else 0  # a batch's atoms have the text's number first
        for (name, arity), position in self.weight_sources:
            for atom in ctl.symbolic_atoms.by_signature(name, arity + shift):
                w = atom.symbol.arguments[position + shift]
                if w.type == clingo.SymbolType.Number and w.number < 0:
                    return False
        return True


def _constant(term) -> clingo.Symbol | None:
    if term.ast_type == ast.ASTType.SymbolicTerm:
        return term.symbol
    if term.ast_type == ast.ASTType.Function and not term.arguments and not term.external:
        return clingo.Function(term.name)
    return None


def _negative_number(term) -> bool:
    """Whether the term is a negative number as written (``-1`` is parsed as the minus
    of 1)."""
    if (
        term.ast_type == ast.ASTType.UnaryOperation
        and term.operator_type == ast.UnaryOperator.Minus
    ):
        inner = _constant(term.argument)
        return inner is not None and inner.type == clingo.SymbolType.Number and inner.number > 0
    w = _constant(term)
    return w is not None and w.type == clingo.SymbolType.Number and w.number < 0


def _head_atom(stm) -> tuple[Sig, list] | None:
    head = stm.head
    if head.ast_type != ast.ASTType.Literal or head.sign != ast.Sign.NoSign:
        return None
    if head.atom.ast_type != ast.ASTType.SymbolicAtom:
        return None
    return atom_signature(head.atom.symbol)


def _offered_kinds(statements) -> set[clingo.Symbol] | None:
    """The move kinds the statements offer (offer_main/6 heads), or None when one is
    not a constant."""
    kinds = set()
    for stm in statements:
        got = _head_atom(stm) if stm.ast_type == ast.ASTType.Rule else None
        if got is not None and got[0] == OFFER:
            kind = _constant(got[1][5])
            if kind is None:
                return None
            kinds.add(kind)
    return kinds


def _kinds_and_floor(statements) -> tuple[set[clingo.Symbol], int] | None:
    """The move kinds of the recovery module's statements and their floor, or None (a
    shape not modelled)."""
    kinds = _offered_kinds(statements)
    if kinds is None:
        return None
    charges: list[tuple[clingo.Symbol, int, list[str]]] = []  # (kind, weight, conditions)
    for stm in statements:
        if stm.ast_type in (ast.ASTType.Program, ast.ASTType.Comment):
            continue
        if stm.ast_type != ast.ASTType.Rule:
            return None
        got = _head_atom(stm)
        if got is None:
            return None
        sig, args = got
        if sig == OFFER:
            continue
        if sig != PENALTY:
            return None
        weight = _constant(args[2])
        if weight is None or weight.type != clingo.SymbolType.Number or weight.number < 0:
            return None
        # the one main_move/6 of a recovery kind the charge is for, and what else it needs
        moves = [
            (i, args)
            for i, lit in enumerate(stm.body)
            for sig, args in positive_atoms([lit])
            if sig == MOVE
        ]
        if len(moves) != 1:
            return None
        where, move_args = moves[0]
        kind = _constant(move_args[5])
        if kind is None:
            return None
        others = [str(lit) for i, lit in enumerate(stm.body) if i != where]
        charges.append((kind, weight.number, others))
    if not kinds or any(kind not in kinds for kind, _, _ in charges):
        return None  # a charge for another module's moves would be lost without it
    floors = []
    for kind in kinds:
        mine = [(w, others) for k, w, others in charges if k == kind]
        covers = [w for w, others in mine if not others]
        for w1, o1 in mine:
            for w2, o2 in mine:
                if len(o1) == 1 and len(o2) == 1 and o2[0] == "not " + o1[0]:
                    covers.append(min(w1, w2))
        if not covers:
            return None
        floors.append(max(covers))
    return kinds, min(floors)


def _reads_only_as_allowed(statements) -> bool:
    """Whether the statements outside the recovery module read ``offer_main/6`` only as
    the condition of a choice and ``penalty/3`` only in a #minimize (or a #show)."""
    for stm in statements:
        kind = stm.ast_type
        if kind in (ast.ASTType.Rule, ast.ASTType.ShowTerm, ast.ASTType.External):
            if {OFFER, PENALTY} & predicates_in(stm.body):
                return False
        # a choice may read offers in its elements' conditions (steps.lp's main phase); a
        # plain head offer_main/penalty is another module's own
        if (
            kind == ast.ASTType.Rule
            and stm.head.ast_type == ast.ASTType.Aggregate
            and PENALTY in predicates_in(stm.head)
        ):
            return False
    return True


def _levels(statements) -> tuple[int, tuple[tuple[Sig, int], ...], tuple[int, ...]] | None:
    """The priority of the #minimize over penalty/3, where the weights at it and above
    come from, and every priority (highest first), or None (a weight that may be
    negative, a priority not a number)."""
    minimizes: list[tuple[int, ast.AST]] = []  # (priority, statement)
    for stm in statements:
        if stm.ast_type == ast.ASTType.Minimize:
            written = _constant(stm.priority)
            if written is None or written.type != clingo.SymbolType.Number:
                return None
            minimizes.append((written.number, stm))
    levels = {p for p, stm in minimizes if any(s == PENALTY for s, _ in positive_atoms(stm.body))}
    if len(levels) != 1:
        return None
    level = levels.pop()
    sources: set[tuple[Sig, int]] = set()
    for priority, stm in minimizes:
        if priority < level:
            continue
        weight = stm.weight
        constant = _constant(weight)
        if constant is not None:
            if constant.type != clingo.SymbolType.Number or constant.number < 0:
                return None
            continue
        if weight.ast_type != ast.ASTType.Variable:
            return None
        found = [
            (sig, i)
            for sig, args in positive_atoms(stm.body)
            for i, a in enumerate(args)
            if a.ast_type == ast.ASTType.Variable and a.name == weight.name
        ]
        if not found:
            return None
        sources.add(found[0])
    return level, tuple(sorted(sources)), tuple(sorted({p for p, _ in minimizes}, reverse=True))


def _writes_a_negative_weight(statements, sources) -> bool:
    """Whether a rule's head gives one of the weight ``sources`` a negative number."""
    for stm in statements:
        got = _head_atom(stm) if stm.ast_type == ast.ASTType.Rule else None
        if got is None:
            continue
        if any(got[0] == sig and _negative_number(got[1][i]) for sig, i in sources):
            return True
    return False


#: the cut by the modules' names and contents: a process plans on two maps (an
#: evaluation's), and the analysis walks every statement in Python (~0.1 s)
_CUTS: dict[tuple, RecoveryCut | None] = {}


def analyse(dynamic_rules) -> RecoveryCut | None:
    """The cut for these dynamic rule modules (RuleFiles), or None where it would not
    be sound (no recovery module, or a shape the analysis does not model); made once per
    process for each content."""
    key = tuple((rf.path.stem, rf.digest) for rf in dynamic_rules)
    if all(rf.digest for rf in dynamic_rules):
        if key not in _CUTS:
            _CUTS[key] = _analyse(dynamic_rules)
        return _CUTS[key]
    return _analyse(dynamic_rules)


def _analyse(dynamic_rules) -> RecoveryCut | None:
    recovery = [rf for rf in dynamic_rules if rf.path.stem == RECOVERY_MODULE]
    if len(recovery) != 1:
        return None
    found = _kinds_and_floor(recovery[0].statements)
    if found is None or found[1] <= 0:
        return None
    kinds, floor = found
    others = [stm for rf in dynamic_rules if rf is not recovery[0] for stm in rf.statements]
    offered_elsewhere = _offered_kinds(others)
    # a kind other modules offer too would not be a recovery move alone
    if offered_elsewhere is None or offered_elsewhere & kinds:
        return None
    if not _reads_only_as_allowed(others):
        return None
    statements = [stm for rf in dynamic_rules for stm in rf.statements]
    levels = _levels(statements)
    if levels is None or _writes_a_negative_weight(statements, levels[1]):
        return None
    return RecoveryCut(floor=floor, level=levels[0], weight_sources=levels[1], priorities=levels[2])


def without_recovery(dynamic_rules) -> list:
    """The dynamic rule modules but the recovery module."""
    return [rf for rf in dynamic_rules if rf.path.stem != RECOVERY_MODULE]
