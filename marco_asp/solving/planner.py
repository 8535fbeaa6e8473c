"""Solving: instruction facts + map facts + rule modules -> a plan, with clingo.

Facts cross to clingo as symbols (:mod:`marco_asp.solving.facts`); rule files are parsed
once and the static world is grounded once per map (:mod:`.grounding`).
* The start pose is an external atom, so one grounding of an instruction serves the
  four start headings of the evaluation protocol.
* ``joint`` mode solves a whole paragraph at once, so later sentences can settle the
  ambiguity of earlier ones; ``stepwise`` solves sentence by sentence as MARCO did,
  each from where the previous one ended.
* A time limit per solve keeps the best plan found so far; an unsatisfiable program or
  no model within the limit is a clear "no plan" with its reason, never a hang.
* A paragraph is first solved without recovery moves (asp/recover.lp), a third of the
  ground program, and that plan is kept where no plan with one could be as good
  (:mod:`.recovery`): the same plans, about four runs in five settled so.

Where the time of a solve goes is kept in :class:`Plan`: ``ground_ms`` (adding the
facts and rules and grounding) and ``solve_ms`` (search and optimisation).
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from functools import cached_property
from pathlib import Path

import clingo

from ..errors import MarcoError
from ..lru import LRU
from ..world.maps import HEADINGS, Map
from ..world.simulator import Pose
from . import facts as F
from .batch import Batcher
from .canonical import plan_key
from .grounding import (
    Facts,
    RuleFile,
    ground_program,
    map_digest,
    rule_file,
    rules_digest,
    static_atoms,
    static_parts,
)
from .plan import Plan, read_plan, walk
from .pruning import Pruner, Sig, mentioned_predicates
from .recovery import RecoveryCut, without_recovery
from .recovery import analyse as analyse_recovery
from .rules import STATIC_MODULES, module_files
from .split_chain import solve_split
from .windows import MEMO_SIZE as WINDOW_MEMO_SIZE
from .windows import fits_jointly, long_text_windows, solve_chain, split_by_sentence

#: the time limit of a solve (grounding and search) unless one is given: the one
#: default of the follower's, the command line's and the API's time limit
DEFAULT_TIME_LIMIT = 10.0
#: optimal plans enumerated at most per solve: beyond this many equally good plans the
#: first in canonical order among those found is taken, and the plan says so
#: (``Plan.ties_complete``).  The development corpus has at most a few dozen.
MAX_TIED = 1000


class Planner:
    """Plans instructions on one map with one set of rule modules."""

    def __init__(
        self,
        m: Map,
        variant: str = "full",
        without=(),
        rules_dir=None,
        time_limit: float = DEFAULT_TIME_LIMIT,
        ground_cache: int = 8,
        extra_files=(),
        clingo_args=(),
        files=None,
        prune: bool = True,
    ):
        self.map = m
        #: options passed through to clingo (--clingo-arg), after the planner's own
        self.clingo_args = tuple(clingo_args or ())
        # the rule files in load order: ``files`` as given (a follower's configuration
        # says them), else the variant's after ``without`` and ``rules_dir``, then
        # ``extra_files`` (modules a front end brings: the CRF's crf_decode.lp)
        self.files = (
            list(files)
            if files is not None
            else module_files(variant, tuple(without or ()), rules_dir) + list(extra_files)
        )
        self.static_files = [f for f in self.files if f.stem in STATIC_MODULES]
        self.dynamic_files = [f for f in self.files if f.stem not in STATIC_MODULES]
        rules = [rule_file(f) for f in self.files]
        # defined.lp declares the map's optional inputs (object/2, picture/3) for the
        # static modules too
        self.static_rules = [r for r in rules if r.path.stem in STATIC_MODULES + ("defined",)]
        self.dynamic_rules = [r for r in rules if r.path.stem not in STATIC_MODULES]
        #: digest of the variant's rule files (names and contents), for cache keys
        self.rules_digest = rules_digest(rules)
        self.time_limit = time_limit
        map_symbols = F.symbols(F.map_facts(m))
        #: digest of the map's facts, for cache keys
        self.map_digest = map_digest(map_symbols)
        #: the static modules' atoms over the map (grounded now: a world without an
        #: answer set is said at once)
        self._static_atoms = static_atoms(
            map_symbols, self.map_digest, self.static_rules, m.name, self.clingo_args
        )
        self._prune = prune
        #: the planner's first grounding gets every statement, so that clingo's warnings
        #: about the rule files (a typo in an edited module) show once whatever the text
        self._whole_once = False
        self.rules_without_recovery = without_recovery(self.dynamic_rules)
        #: recent groundings: (instruction symbols, start place, without recovery) ->
        #: Control.  One grounding serves the four start headings (the start is an
        #: external); which headings it solved before does not matter: the plan is the
        #: canonical one
        self._grounded: LRU[tuple, clingo.Control] = LRU(ground_cache)
        #: texts (and start places) whose plan without recovery was not final from one
        #: start heading: the others go to the whole program at once (a text that needs
        #: a recovery move, or costs as much, mostly does from every heading)
        self._needs_recovery: LRU[tuple, bool] = LRU(ground_cache)
        #: the symbols of recent texts' facts: a text comes once per start heading, and
        #: making its symbols (about 0.5 ms a paragraph) costs forty times hashing them
        self._symbols: LRU[tuple, tuple[clingo.Symbol, ...]] = LRU(ground_cache)
        #: optimal plans of long texts' windows (windows.solve_window)
        self.window_memo: LRU = LRU(WINDOW_MEMO_SIZE)
        #: processes a long text's chain of windows may be split across
        #: (:mod:`.split_chain`: the same plan); the solver process (bounded.py) sets its
        #: CPUs, a planner used in process solves its chains alone
        self.chain_workers = 1
        self._batcher: Batcher | None = None

    # -- the dynamic rules analysed (on first use) ---------------------------------
    # Walking the rules' statements in Python takes about 0.4 s; only the process that
    # grounds needs it: the solver process makes it (analyse()) while the command parses
    # the text, an evaluation once before its workers fork.

    @cached_property
    def static_parts(self) -> dict[Sig, Facts]:
        """The static atoms the dynamic rules read, by predicate."""
        return static_parts(self._static_atoms, mentioned_predicates(self.dynamic_rules))

    @cached_property
    def static_facts(self) -> list[Facts]:
        """... as the facts every grounding starts from."""
        return list(self.static_parts.values())

    @cached_property
    def pruner(self) -> Pruner:
        """Which statements a text can fire (:mod:`.pruning`; prune=False: every statement
        for every text, the same plans, more slowly)."""
        return Pruner(self.dynamic_rules if self._prune else None, set(self.static_parts))

    @cached_property
    def recovery_cut(self) -> RecoveryCut | None:
        """Whether a text is first solved without the recovery moves (:mod:`.recovery`)."""
        return analyse_recovery(self.dynamic_rules)

    @cached_property
    def recovery_pruner(self) -> Pruner:
        """The statements of the program without recovery moves a text can fire."""
        rules = self.rules_without_recovery if self._prune else None
        return Pruner(rules, set(self.static_parts))

    def analyse(self) -> None:
        """Make the analyses of the dynamic rules now rather than on first use."""
        _ = (self.static_facts, self.pruner, self.recovery_cut, self.recovery_pruner)

    # -- grounding ---------------------------------------------------------------
    def program(
        self, symbols, externals=(), without_recovery: bool = False
    ) -> tuple[list[Facts], list[RuleFile], bool]:
        """The static atoms and rules a grounding of the fact ``symbols`` (and the
        ``externals``) gets: the statements the text can fire and the static atoms
        they read (:mod:`.pruning`), or everything for the planner's first; and
        whether clingo's messages are to be kept quiet (those of a pruned program do
        not say what the rule files as written would, e.g. that no rule left can
        derive ``unmet(K,expect)``; the first grounding shows the real ones).
        ``without_recovery``: the program without the recovery module (:mod:`.recovery`),
        always quiet (the whole program's grounding shows the messages)."""
        if without_recovery:
            if not self.recovery_pruner.usable:
                return self.static_facts, self.rules_without_recovery, True
            return (*self._pruned(self.recovery_pruner, symbols, externals), True)
        if not self.pruner.usable or not self._whole_once:
            self._whole_once = True
            return self.static_facts, self.dynamic_rules, False
        return (*self._pruned(self.pruner, symbols, externals), True)

    def _pruned(self, pruner: Pruner, symbols, externals) -> tuple[list[Facts], list[RuleFile]]:
        """The static atoms and the statements of ``pruner``'s modules the text can fire."""
        statements, static = pruner.select(symbols, externals)
        rules = RuleFile(Path("<pruned>"), "", tuple(statements))
        return [self.static_parts[sig] for sig in static], [rules]

    def _control(
        self, fact_symbols: tuple, start: Pose, without_recovery: bool = False
    ) -> tuple[clingo.Control, float]:
        """A grounding of the text at ``start``'s place (reused from an earlier start
        heading), and the ms its grounding took now (0 when reused)."""
        key = (fact_symbols, start.place, without_recovery)
        hit = self._grounded.get(key)
        if hit is not None:
            return hit, 0.0
        t0 = time.perf_counter()
        p = F.Place.of(start.place)
        starts = [F.Start(p, h).symbol() for h in HEADINGS]
        static, rules, quiet = self.program(fact_symbols, starts, without_recovery)
        # the start poses are open externals: each solve assumes its own (start_assumptions)
        ctl = ground_program([*static, Facts(fact_symbols)], rules, starts, self.clingo_args, quiet)
        self._grounded.put(key, ctl)
        return ctl, (time.perf_counter() - t0) * 1000

    @staticmethod
    def start_assumptions(start: Pose) -> list[tuple[clingo.Symbol, bool]]:
        """The solve's assumptions that the text starts at ``start`` and at none of the
        place's other poses: the same answer sets as setting the externals so, but
        setting an external after a solve makes clingo update the program (about 0.8 ms
        a paragraph), and an assumption does not (first 80 L paragraphs, four headings
        each: 5% faster, the same optimal models)."""
        p = F.Place.of(start.place)
        return [(F.Start(p, h).symbol(), h == start.heading) for h in HEADINGS]

    # -- solving -------------------------------------------------------------------
    def solve(
        self, facts, start: Pose, mode: str = "joint", time_limit: float | None = None
    ) -> Plan:
        """Plan the instruction ``facts`` (a ParseResult, typed facts, symbols, or ASP
        text written by hand) from ``start``; the time limit (``time_limit``, else the
        planner's) covers the whole text: one deadline for all its windows.

        ``joint`` solves the whole text at once when it fits the joint bound (as every
        corpus paragraph does), else a chain of windows of sentences, each starting
        where the previous one ended (:mod:`marco_asp.solving.windows`): ground size and
        solving time grow with the window, not with the text.  ``stepwise`` chains
        single sentences.
        """
        if mode not in ("joint", "stepwise"):
            raise MarcoError(f"unknown mode '{mode}' (want joint or stepwise)")
        limit = self.time_limit if time_limit is None else time_limit
        deadline = time.perf_counter() + limit
        facts = F.as_facts(facts)
        by_sentence = split_by_sentence(facts)
        if mode == "stepwise":
            return solve_chain(
                list(by_sentence.items()),
                start,
                deadline,
                self.time_limit,
                lambda s, part, pose, dl: self._solve_one(part, pose, dl),
            )
        if fits_jointly(by_sentence):
            return self._solve_one(facts, start, deadline)
        if start.place not in self.map.places:
            raise MarcoError(f"start place {start.place} is not on map {self.map.name}")
        return solve_split(
            self,
            long_text_windows(by_sentence),
            start,
            deadline,
            self.time_limit,
            self.chain_workers,
        )

    def solve_batch(self, jobs):
        """Plans for ``jobs`` (instruction facts, start Pose) of one sentence each,
        grounded together (:mod:`marco_asp.solving.batch`, a BatchResult): a Plan where it is
        the one the text gets alone, None where the text must be solved alone
        (``solve``).  The time limit covers the batch."""
        deadline = time.perf_counter() + self.time_limit
        return self.batcher().solve(
            [(self._symbols_of(F.as_facts(f)), s) for f, s in jobs], deadline
        )

    def batcher(self) -> Batcher:
        """The planner's Batcher (made on first use: the batch transform of the dynamic
        modules, once per process for each content, :func:`.batch.batch_program`)."""
        if self._batcher is None:
            self._batcher = Batcher(self)
        return self._batcher

    def solve_from(self, symbols, start: Pose, deadline: float) -> Plan:
        """One solve of the instruction facts ``symbols`` from the one pose ``start``, a
        fact: grounded for this solve only (a long text's window, windows.solve_window)."""
        t0 = time.perf_counter()
        begin = F.Start(F.Place.of(start.place), start.heading).symbol()
        symbols = [*symbols, begin]
        static, rules, quiet = self.program(symbols)
        ctl = ground_program([*static, Facts(symbols)], rules, (), self.clingo_args, quiet)
        return self._search(ctl, start, deadline, (time.perf_counter() - t0) * 1000)[0]

    def _solve_one(self, facts: list[F.Term], start: Pose, deadline: float | None = None) -> Plan:
        if start.place not in self.map.places:
            raise MarcoError(f"start place {start.place} is not on map {self.map.name}")
        if deadline is None:
            deadline = time.perf_counter() + self.time_limit
        symbols = self._symbols_of(facts)
        first = self._without_recovery_plan(symbols, start, deadline)
        if first is not None and first[1]:
            return first[0]
        ctl, ground_ms = self._control(symbols, start)
        plan, _ = self._search(ctl, start, deadline, ground_ms, self.start_assumptions(start))
        if first is not None:  # the time the first attempt took is this plan's too
            plan.ground_ms += first[0].ground_ms
            plan.solve_ms += first[0].solve_ms
        return plan

    def _symbols_of(self, facts: list[F.Term]) -> tuple[clingo.Symbol, ...]:
        """The symbols of the typed ``facts`` (made once per text, :attr:`_symbols`)."""
        key = tuple(facts)
        symbols = self._symbols.get(key)
        if symbols is None:
            symbols = tuple(F.symbols(facts))
            self._symbols.put(key, symbols)
        return symbols

    def _without_recovery_plan(
        self, symbols: tuple, start: Pose, deadline: float
    ) -> tuple[Plan, bool] | None:
        """The plan of the program without recovery moves and whether it is the whole
        program's (:mod:`.recovery`), or None where that cut is not sound for the rules."""
        cut = self.recovery_cut
        key = (symbols, start.place)
        # the planner's first text is grounded whole, with clingo's messages about the
        # rule files as written (program()): not without recovery
        if cut is None or not self._whole_once:
            return None
        if self._needs_recovery.get(key):
            return None
        ctl, ground_ms = self._control(symbols, start, without_recovery=True)
        plan, priorities = self._search(
            ctl, start, deadline, ground_ms, self.start_assumptions(start)
        )
        final = (
            plan.canonical
            and cut.settles(plan.cost, priorities)
            # about 0.4 ms of a paragraph's grounding (first 40 L paragraphs)
            and cut.costs_nonnegative(ctl)
        )
        if not final:
            self._needs_recovery.put(key, True)
        return plan, final

    def _search(
        self,
        ctl: clingo.Control,
        start: Pose,
        deadline: float,
        ground_ms: float,
        assumptions: Sequence[tuple[clingo.Symbol, bool]] = (),
    ) -> tuple[Plan, list[int]]:
        """Solve a grounded program (under ``assumptions``) within what is left of
        ``deadline``: the first of its optimal plans in the canonical order
        (:mod:`marco_asp.solving.canonical`), or the best plan found in time; and the
        priority of each of its cost values."""
        last: list = []
        optimal: dict[frozenset, tuple[list[int], Sequence[clingo.Symbol]]] = {}
        priorities: list[int] = []

        def on_model(model: clingo.Model):
            symbols = model.symbols(shown=True)
            last[:] = [list(model.cost), symbols]
            priorities[:] = list(model.priority)
            if model.optimality_proven:
                optimal.setdefault(frozenset(symbols), (list(model.cost), symbols))
                return len(optimal) < MAX_TIED  # False stops the enumeration
            return True

        t0 = time.perf_counter()
        with ctl.solve(on_model=on_model, async_=True, assumptions=list(assumptions)) as handle:
            # what grounding left of the time limit (at least a moment to find a model)
            finished = handle.wait(max(0.05, deadline - time.perf_counter()))
            if not finished:
                handle.cancel()
            result = handle.get()
        solve_ms = (time.perf_counter() - t0) * 1000
        if not last:
            reason = (
                "the instruction cannot be carried out from this pose with these rules"
                if result.unsatisfiable
                else f"no plan found within {self.time_limit:g} s"
            )
            return Plan(
                status="no plan",
                reason=reason,
                final=start,
                timed_out=not finished,
                ground_ms=ground_ms,
                solve_ms=solve_ms,
            ), priorities
        exhausted = finished and result.exhausted
        if not optimal and exhausted:
            # an optimisation mode that does not enumerate (a --clingo-arg): the last
            # model of an exhausted search is optimal
            optimal[frozenset(last[1])] = (last[0], last[1])
        if optimal:
            plans = [
                (cost, read_plan(symbols, start), symbols) for cost, symbols in optimal.values()
            ]
            # the first in the canonical order (one plan, most often: it is the first)
            cost, plan, _ = (
                plans[0]
                if len(plans) == 1
                else min(plans, key=lambda c: plan_key(start, walk(c[1]), c[2]))
            )
            plan.status = "optimal"
            plan.optimal_plans = len(plans)
            plan.ties_complete = exhausted
        else:
            plan = read_plan(last[1], start)
            cost, plan.status, plan.ties_complete = last[0], "best found in time", False
        plan.cost, plan.timed_out = cost, not finished
        plan.ground_ms, plan.solve_ms = ground_ms, solve_ms
        return plan, priorities
