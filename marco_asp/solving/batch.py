"""Many one-sentence texts planned in one grounding, with the plans they get alone.

Why: grounding the dynamic modules has a fixed cost of about 15 ms (clingo prepares
each of some 280 rules, whatever the facts), several times what a single sentence's
own atoms cost.  A batch pays it once.  Measured in one process on the development
single sentences: Grid 36.9 ms per run alone, 9.8 ms in batches of 64; L 52.1 against
13.6 ms (of 1552 and 1784 runs, 64 and 47 given back).  A batch gets every statement
(no pruning, :mod:`marco_asp.solving.pruning`): 64 texts together fire nearly all of
them (pruned, first 192 sentences of each map: 1% faster).  Paragraphs are not batched:
their own atoms dominate, and alone one grounding serves four start headings (60
Grid paragraphs, 240 runs: 50 ms alone, 229 ms batched).

How: every atom of a dynamic predicate gets the text's number as a first argument
(``step(K,T)`` becomes ``step(N,K,T)``); the static world (map facts and the static
modules' atoms) is shared.  Every rule gets ``batch_text(N)`` in its body, so the texts
never meet; the weak constraints get ``N`` in their tuples, so the optimum of the sum
is every text at its own optimum.  What a text's plan shows becomes
``batch_shown(N,Atom)``, and its cost elements ``batch_cost(N,Priority,Weight,Tuple)``.

The same plans: when a text has several optimal plans, the planner alone takes the
first in the canonical order (:mod:`marco_asp.solving.canonical`), while the batch's optimum
is whichever clingo meets first.  So after the optimum, the batch asks clingo for
another model in which some text's shown atoms differ while each text keeps its
optimal cost; every text that can differ is *tied* and is given back (``None``) to be
planned alone, where all its optimal plans are enumerated.  A text whose optimal plan is
unique gets that plan here, which is the plan it gets alone.  Anything unusual (a module with
constructs the transform does not know, a text with no plan, a batch over its time)
also gives the texts back: the batch is an optimisation, never a different answer.
"""

from __future__ import annotations

import time
from collections import defaultdict
from pathlib import Path

import clingo
from clingo import ast

from . import facts as F
from .grounding import FACTS_AT, Facts, RuleFile, ground_program
from .plan import BatchResult, read_plan

#: texts planned in one grounding (Grid, 300 sentences, 534 runs, ms per run: 15.1 at
#: 16, 10.2 at 32, 8.4 at 64 and at 128)
BATCH_SIZE = 64

_AT = FACTS_AT
_TEXT = ast.Variable(_AT, "BATCH_N")


class Unbatchable(Exception):
    """A rule module uses something the batch transform does not model."""


def _sig(term):
    """(name, arity) of an atom's term, or None (a number, a variable, ...)."""
    if term.ast_type == ast.ASTType.Function:
        return term.name, len(term.arguments)
    if term.ast_type == ast.ASTType.SymbolicTerm and term.symbol.type == clingo.SymbolType.Function:
        return term.symbol.name, len(term.symbol.arguments)
    return None


class _Tag(ast.Transformer):
    """Puts the text's number first in every atom of a dynamic predicate."""

    def __init__(self, static: set):
        self.static = static

    def visit_SymbolicAtom(self, atom):
        return atom.update(symbol=self.term(atom.symbol))

    def term(self, t):
        if t.ast_type == ast.ASTType.Pool:  # p(a;b): each alternative
            return t.update(arguments=[self.term(a) for a in t.arguments])
        if t.ast_type == ast.ASTType.UnaryOperation:  # -p(X), classical negation
            return t.update(argument=self.term(t.argument))
        sig = _sig(t)
        if sig is None or sig in self.static:
            return t
        if t.ast_type == ast.ASTType.Function:
            return t.update(arguments=[_TEXT] + list(t.arguments))
        return ast.Function(_AT, sig[0], [_TEXT], 0)

    def visit_Defined(self, x):
        return x if (x.name, x.arity) in self.static else x.update(arity=x.arity + 1)

    def visit_TheoryAtom(self, x):
        raise Unbatchable("a theory atom")


class _HeadCheck(ast.Transformer):
    """Finds a rule head over a static predicate: its atoms would be shared by all texts."""

    def __init__(self, static: set):
        self.static = static

    def visit_SymbolicAtom(self, atom):
        t = atom.symbol
        while t.ast_type == ast.ASTType.UnaryOperation:
            t = t.argument
        sigs = [_sig(a) for a in t.arguments] if t.ast_type == ast.ASTType.Pool else [_sig(t)]
        if any(s in self.static for s in sigs if s is not None):
            raise Unbatchable(f"a rule defines the static predicate {sigs[0][0]}")
        return atom


def _atom(name: str, args) -> ast.AST:
    return ast.Literal(
        _AT, ast.Sign.NoSign, ast.SymbolicAtom(ast.Function(_AT, name, list(args), 0))
    )


def _plain(name: str, arity: int, variables) -> ast.AST:
    if arity == 0:
        return ast.SymbolicTerm(_AT, clingo.Function(name))
    return ast.Function(_AT, name, list(variables), 0)


def tagged_statements(rules, static: set) -> list:
    """The statements of the dynamic ``rules`` (RuleFiles) for a batch; raises
    :class:`Unbatchable` on a construct it does not model."""
    out = [
        ast.ShowSignature(_AT, "batch_shown", 2, True),
        ast.ShowSignature(_AT, "batch_cost", 4, True),
    ]
    ast.parse_string(CHECK, out.append)
    for rf in rules:
        out += _tagged_file(rf, static)
    return out


#: a rule file's statements for a batch, by (path, digest, static predicates): the
#: whole program and the one without recovery (:func:`escapable`) share them
_TAGGED: dict[tuple, list] = {}


def _tagged_file(rf, static: set) -> list:
    key = (str(rf.path), rf.digest, frozenset(static))
    if rf.digest and key in _TAGGED:
        return _TAGGED[key]
    tag, heads = _Tag(static), _HeadCheck(static)
    in_text = _atom("batch_text", [_TEXT])
    out: list = []
    for stm in rf.statements:
        kind = stm.ast_type
        if kind == ast.ASTType.Rule:
            heads(stm.head)
            new = tag(stm)
            out.append(new.update(body=list(new.body) + [in_text]))
        elif kind == ast.ASTType.Minimize:
            new = tag(stm)
            body = list(new.body) + [in_text]
            out.append(new.update(terms=[_TEXT] + list(new.terms), body=body))
            # the element itself, so that each text's cost can be summed
            element = ast.Function(_AT, "", list(stm.terms), 0)
            out.append(
                ast.Rule(_AT, _atom("batch_cost", [_TEXT, stm.priority, stm.weight, element]), body)
            )
        elif kind == ast.ASTType.ShowSignature:
            if not stm.name:  # "#show." hides what is not shown
                out.append(stm)
                continue
            if (stm.name, stm.arity) in static:
                raise Unbatchable(f"#show of the static predicate {stm.name}/{stm.arity}")
            xs = [ast.Variable(_AT, f"BATCH_X{i}") for i in range(stm.arity)]
            body = [
                tag(
                    ast.Literal(
                        _AT, ast.Sign.NoSign, ast.SymbolicAtom(_plain(stm.name, stm.arity, xs))
                    )
                ),
                in_text,
            ]
            out.append(
                ast.Rule(_AT, _atom("batch_shown", [_TEXT, _plain(stm.name, stm.arity, xs)]), body)
            )
        elif kind == ast.ASTType.ShowTerm:
            new = tag(stm)
            out.append(
                ast.Rule(_AT, _atom("batch_shown", [_TEXT, stm.term]), list(new.body) + [in_text])
            )
        elif kind == ast.ASTType.Program:
            if stm.name != "base" or stm.parameters:
                raise Unbatchable(f"the program part #program {stm.name}")
            out.append(stm)
        elif kind in (ast.ASTType.Definition, ast.ASTType.Comment):
            out.append(stm)
        elif kind == ast.ASTType.Defined:
            out.append(tag(stm))
        else:
            raise Unbatchable(f"a {kind.name} statement")
    if rf.digest:
        _TAGGED[key] = out
    return out


#: a text of a batch without recovery moves that gives up (has no plan there)
ESCAPE = "batch_escape"


def _can_fail(head) -> bool:
    """Whether a rule with this head can leave a text without an answer set: a
    constraint, or a choice with bounds."""
    if head.ast_type == ast.ASTType.Literal:
        atom = head.atom
        if atom.ast_type == ast.ASTType.BooleanConstant:
            return True  # a constraint
        # -p(X): classical negation meets p(X) in no answer set
        return atom.symbol.ast_type == ast.ASTType.UnaryOperation
    if head.ast_type == ast.ASTType.Aggregate:
        return head.left_guard is not None or head.right_guard is not None
    return True  # a disjunction or a theory atom: not modelled, treated as able to fail


def escapable(statements: list, top: int) -> list:
    """A batch program in which a text may give up: ``batch_escape(N)``, charged at
    priority ``top`` (above every level of the rules), turns off the text's constraints
    and bounded choices.  So a text with no plan in this program (the program without
    recovery, :mod:`.recovery`) gives up alone, not the whole batch; the others keep
    their optimum, since the texts never meet."""
    escaped = ast.Function(_AT, ESCAPE, [_TEXT], 0)
    on = ast.Literal(_AT, ast.Sign.Negation, ast.SymbolicAtom(escaped))
    out = [ast.ShowSignature(_AT, ESCAPE, 1, True)]
    for stm in statements:
        if stm.ast_type == ast.ASTType.Rule and _can_fail(stm.head):
            stm = stm.update(body=list(stm.body) + [on])
        out.append(stm)
    ast.parse_string(
        f"{{ {ESCAPE}(N) }} :- batch_text(N).\n:~ {ESCAPE}(N). [1@{top},N]", out.append
    )
    return out


#: the check for other optimal plans, grounded with the batch: after the optimum, its
#: shown atoms are made true (batch_was) and the texts still open (batch_open)
CHECK = """
#external batch_was(N,A) : batch_shown(N,A).
batch_differs(N) :- batch_shown(N,A), not batch_was(N,A).
batch_differs(N) :- batch_was(N,A), not batch_shown(N,A).
#external batch_open(N) : batch_text(N).
batch_some :- batch_differs(N), batch_open(N).
#show batch_differs/1.
"""


def _tagged(n: int, sym: clingo.Symbol) -> clingo.Symbol:
    return clingo.Function(sym.name, [clingo.Number(n)] + list(sym.arguments), sym.positive)


def _counted(args: list[clingo.Symbol]) -> bool:
    """Whether a batch_cost atom (its ``args``) counts: clingo drops a weak constraint's
    element whose weight or priority is not an integer (a #min of nothing, #sup)."""
    return args[1].type == clingo.SymbolType.Number and args[2].type == clingo.SymbolType.Number


def _solve_within(ctl: clingo.Control, deadline: float, **options):
    """``ctl.solve(**options)`` until ``deadline``: its SolveResult, or None when the
    deadline ended it first."""
    with ctl.solve(async_=True, **options) as handle:
        if not handle.wait(max(0.0, deadline - time.perf_counter())):
            handle.cancel()
            handle.get()
            return None
        return handle.get()


#: (the dynamic modules' paths and digests, the static predicates) -> the batch program
#: (a RuleFile) or why there is none.  The transform walks every node of every
#: statement in Python (about 2 s for the shipped modules), and a process plans batches
#: on two maps whose static predicates are the same, in every worker of an evaluation
#: and in each worker's solver process: made once per process, and made by
#: AspFollower.prepare before the workers are forked, so that they inherit it.
_PROGRAMS: dict[tuple, tuple[RuleFile | None, str]] = {}


def batch_program(rules, static: set) -> tuple[RuleFile | None, str]:
    """(the dynamic ``rules`` (RuleFiles) transformed for a batch, as one rule file for
    ground_program, or None; why they cannot be batched, or ""), made once per process
    for each content."""
    key = (tuple((str(rf.path), rf.digest) for rf in rules), frozenset(static))
    hit = _PROGRAMS.get(key) if all(rf.digest for rf in rules) else None
    if hit is None:
        try:
            hit = (RuleFile(Path("<batch>"), "", tuple(tagged_statements(rules, static))), "")
        except Unbatchable as exc:
            hit = (None, str(exc))
        if all(rf.digest for rf in rules):
            _PROGRAMS[key] = hit
    return hit


def cut_batch_program(planner) -> RuleFile | None:
    """The batch program of the planner's modules without recovery, where a text may
    give up (:func:`escapable`), or None (no sound recovery cut, or not batchable)."""
    cut = planner.recovery_cut
    if cut is None:
        return None
    static = set(planner.static_parts)
    try:
        statements = tagged_statements(planner.rules_without_recovery, static)
    except Unbatchable:
        return None
    top = max(cut.priorities) + 1
    return RuleFile(Path("<batch without recovery>"), "", tuple(escapable(statements, top)))


#: a job of a batch without recovery whose plan there is not final: to the whole batch
UNSETTLED = object()


class Batcher:
    """Plans batches of texts on one planner's map and modules."""

    def __init__(self, planner):
        self.planner = planner
        #: the dynamic modules transformed, as one rule file for ground_program
        self.program, self.why_not = batch_program(planner.dynamic_rules, set(planner.static_parts))
        #: ... without recovery, tried first (:mod:`.recovery`): a text whose optimum there
        #: is final keeps it, the others go to a batch of the whole program
        self.cut_program = cut_batch_program(planner) if self.program is not None else None
        # the first text goes alone: its grounding shows clingo's warnings about the
        # rule files (a typo in an edited module), which a batch's messages would not
        self.warned = False

    @property
    def usable(self) -> bool:
        return self.program is not None

    def solve(self, jobs, deadline: float) -> BatchResult:
        """Plans for ``jobs`` (instruction symbols, start Pose): a Plan where the text's
        optimal plan is unique, None where it must be planned alone."""
        if (
            not self.usable
            or len(jobs) < 2
            or any(start.place not in self.planner.map.places for _symbols, start in jobs)
        ):
            return BatchResult.given_back(len(jobs))  # alone, an off-map start is an error
        if not self.warned:
            self.warned = True
            rest = self.solve(jobs[1:], deadline)
            return BatchResult([None] + rest.plans, rest.ground_ms, rest.solve_ms)
        if self.cut_program is None:
            return self._solve(self.program, jobs, deadline)
        first = self._solve(self.cut_program, jobs, deadline, cut=True)
        left = [i for i, plan in enumerate(first.plans) if plan is UNSETTLED]
        plans = list(first.plans)
        ground_ms, solve_ms = first.ground_ms, first.solve_ms
        if left:
            whole = (
                self._solve(self.program, [jobs[i] for i in left], deadline)
                if len(left) >= 2
                else BatchResult.given_back(len(left))
            )
            for i, plan in zip(left, whole.plans):
                if plan is not None:  # its share of the first batch too
                    plan.ground_ms += first.ground_ms
                    plan.solve_ms += first.solve_ms
                plans[i] = plan
            ground_ms += whole.ground_ms * len(left) / len(jobs)
            solve_ms += whole.solve_ms * len(left) / len(jobs)
        return BatchResult(plans, ground_ms, solve_ms)

    def _solve(self, program: RuleFile, jobs, deadline: float, cut: bool = False) -> BatchResult:
        """One batch of ``program``: a Plan per job, None for a job to be planned alone,
        and with ``cut`` (the program without recovery) :data:`UNSETTLED` for a job whose
        plan there is not the whole program's."""
        t0 = time.perf_counter()
        # the same text from the same pose is one text of the batch
        ids: dict[tuple, int] = {}
        for symbols, start in jobs:
            ids.setdefault((tuple(symbols), start), len(ids))
        facts = []
        for (symbols, start), n in ids.items():
            facts.append(clingo.Function("batch_text", [clingo.Number(n)]))
            begin = F.Start(F.Place.of(start.place), start.heading).symbol()
            facts.extend(_tagged(n, s) for s in (*symbols, begin))
        ctl = ground_program(
            [*self.planner.static_facts, Facts(facts)],
            [program],
            (),
            self.planner.clingo_args,
            quiet=True,
        )
        t1 = time.perf_counter()

        def shares() -> tuple[float, float]:
            now = time.perf_counter()
            return (t1 - t0) * 1000 / len(jobs), (now - t1) * 1000 / len(jobs)

        def back() -> BatchResult:  # every job planned alone, or by the whole batch
            result = BatchResult.given_back(len(jobs), *shares())
            if cut:
                result.plans = [UNSETTLED] * len(jobs)
            return result

        found = self._optimum(ctl, deadline)
        if found is None:
            return back()
        per: dict[int, list] = defaultdict(list)
        levels: dict[int, dict[int, int]] = defaultdict(dict)
        escaped: set[int] = set()
        for sym in found:
            # a symbol's name and arguments are each a call into clingo (the arguments
            # a new list): asked once per atom, some thousands per batch
            name, args = sym.name, sym.arguments
            n = args[0].number
            if name == "batch_shown":
                per[n].append(args[1])
            elif name == "batch_cost" and _counted(args):  # (N, Priority, Weight, Tuple)
                prio, weight = args[1].number, args[2].number
                levels[n][prio] = levels[n].get(prio, 0) + weight
            elif name == ESCAPE:
                escaped.add(n)
        unsettled: set[int] = set()
        if cut:
            rules_cut = self.planner.recovery_cut
            assert rules_cut is not None  # cut_program is made only with one
            if not rules_cut.costs_nonnegative(ctl, tagged=True):
                return back()
            for n in range(len(ids)):
                prios = sorted(levels[n], reverse=True)
                if n in escaped or not rules_cut.settles([levels[n][p] for p in prios], prios):
                    unsettled.add(n)
        tied = self._tied(ctl, levels, set(found), len(ids), deadline, unsettled)
        if tied is None:
            return back()
        share_ground, share_solve = shares()
        plans: list = []
        for symbols, start in jobs:
            n = ids[(tuple(symbols), start)]
            if n in unsettled:
                plans.append(UNSETTLED)
                continue
            if n in tied:  # alone, the planner takes the canonical one of its plans
                plans.append(None)
                continue
            plan = read_plan(per[n], start)
            plan.cost = [levels[n][p] for p in sorted(levels[n], reverse=True)]
            plan.ground_ms, plan.solve_ms = share_ground, share_solve
            plan.optimal_plans = 1
            plans.append(plan)
        return BatchResult(plans, share_ground, share_solve)

    @staticmethod
    def _optimum(ctl, deadline: float):
        best: list = []

        def on_model(model):
            best[:] = [model.symbols(shown=True)]

        # the optimum only: enumerating the batch's optimal models would multiply the
        # texts' ties (the tie check below finds them text by text)
        ctl.configuration.solve.opt_mode = "opt"
        result = _solve_within(ctl, deadline, on_model=on_model)
        if result is None or not best or not result.exhausted:
            return None  # a text with no plan makes the batch unsatisfiable
        return best[0]

    @staticmethod
    def _tied(
        ctl,
        levels: dict[int, dict[int, int]],
        shown: set,
        count: int,
        deadline: float,
        unsettled: set[int],
    ) -> set | None:
        """The texts with another optimal plan: a model in which a text's shown atoms
        differ while its cost stays its optimum, looked for until there is none.

        Each text's optimum is bounded on its own, level by level (at most its optimal
        cost at each level: lexicographically no better, so exactly as good), and the
        batch's sum is not optimised: so a text's alternatives are searched for in its
        own part of the program, not against everyone's optimality proof again.  What
        "differs" means is in the program (:data:`CHECK`): the optimum's shown atoms
        become true externals."""
        for sym in shown:
            if sym.name == "batch_shown":
                ctl.assign_external(clingo.Function("batch_was", sym.arguments), True)
        # the texts whose plan this batch gives (all of them but in a batch without
        # recovery, where an unsettled one goes on to the whole program's)
        settled = set(range(count)) - unsettled
        with ctl.backend() as backend:
            weighted: dict[tuple[int, int], list] = defaultdict(list)
            for sa in ctl.symbolic_atoms.by_signature("batch_cost", 4):
                args = sa.symbol.arguments
                if not _counted(args):
                    continue
                n, prio, weight = (a.number for a in args[:3])
                weighted[(n, prio)].append((sa.literal, weight))
            for (n, prio), lits in weighted.items():
                # :- optimum + 1 <= #sum { W : cost atom of text n at this level }
                backend.add_weight_rule([], levels[n].get(prio, 0) + 1, lits)
            # a settled text of a batch without recovery keeps its plan there
            for n in settled:
                escape = ctl.symbolic_atoms[clingo.Function(ESCAPE, [clingo.Number(n)])]
                if escape is not None:
                    backend.add_rule([], [escape.literal])
        some = ctl.symbolic_atoms[clingo.Function("batch_some")]
        if some is None:
            return set()  # nothing shown, nothing can differ
        ctl.configuration.solve.opt_mode = "ignore"
        ctl.configuration.solve.models = "1"
        open_texts, tied = set(settled), set()
        for n in open_texts:
            ctl.assign_external(clingo.Function("batch_open", [clingo.Number(n)]), True)
        differs = {n: clingo.Function("batch_differs", [clingo.Number(n)]) for n in open_texts}
        while open_texts:
            found: list[int] = []

            def on_model(model):
                found.extend(n for n in open_texts if model.contains(differs[n]))

            if _solve_within(ctl, deadline, on_model=on_model, assumptions=[some.literal]) is None:
                return None
            if not found:
                break
            tied.update(found)
            open_texts.difference_update(found)
            for n in found:
                ctl.assign_external(clingo.Function("batch_open", [clingo.Number(n)]), False)
        return tied
