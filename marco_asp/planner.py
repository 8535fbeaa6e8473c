"""Solving: instruction facts + map facts + rule modules -> a plan, with clingo.

Facts cross to clingo as symbols (:mod:`marco_asp.facts`), added through the backend;
nothing is formatted as text and parsed again on the way.

* Each rule file is parsed once per process (into clingo's AST, by content digest)
  and its statements are handed to every new grounding.
* The static modules (world, perception) are grounded once per map and rule content;
  their atoms become facts for every later solve ("static facts grounded once").
* The start pose is an external atom, so one grounding of an instruction serves the
  four start headings of the evaluation protocol.
* ``joint`` mode solves a whole paragraph at once, so later sentences can settle the
  ambiguity of earlier ones; ``stepwise`` solves sentence by sentence as MARCO did,
  each from where the previous one ended.
* A time limit per solve keeps the best plan found so far; an unsatisfiable program or
  no model within the limit is a clear "no plan" with its reason, never a hang.

Where the time of a solve goes is kept in :class:`Plan`: ``ground_ms`` (adding the
facts and rules and grounding) and ``solve_ms`` (search and optimisation).
"""

from __future__ import annotations

import hashlib
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import clingo
from clingo import ast

from . import facts as F
from .canonical import plan_key
from .bounded import interruptible
from .errors import MarcoError
from .lru import LRU
from .world.maps import HEADINGS, Map
from .rules import STATIC_MODULES, check_syntax, module_files, rule_text
from .world.simulator import Pose
from .windows import (MEMO_SIZE as WINDOW_MEMO_SIZE, fits_jointly, long_text_windows, solve_chain,
                      solve_window, split_by_sentence)

# core-guided optimisation (usc,oll) proves these plans optimal several times faster than
# the default model-guided search (measured on the slowest corpus paragraphs).  clingo's
# warnings stay on (an atom no rule defines is a typo or a missing module; the planner
# shows each once), except "operation undefined": cas_travel.lp's best_stop takes the
# #min of a set the grounder cannot yet know to be non-empty, so a ground instance with
# #sup exists that no model can make true, and clingo says so for every travel.
#
# ``optN`` with ``--project=show``: after the optimum is proven, clingo enumerates every
# optimal model projected on the shown atoms (the plans), so that the planner can take
# the canonical one (:mod:`marco_asp.canonical`); on the development corpus this costs
# nothing measurable (one paragraph run in nine has more than one optimal plan).
CLINGO_ARGS = ["--opt-mode=optN", "--project=show", "--opt-strategy=usc,oll",
               "-Wno-operation-undefined", "--models=0"]
#: optimal plans enumerated at most per solve: beyond this many equally good plans the
#: first in canonical order among those found is taken, and the plan says so
#: (``Plan.ties_complete``).  The development corpus has at most a few dozen.
MAX_TIED = 1000


@dataclass
class StepPlan:
    """What the plan does for one step (compound action specification)."""

    step: F.StepId
    kind: str
    direction: str | None
    begin: Pose
    mid: Pose  # after the implicit phase
    end: Pose
    inferred: str | None = None  # module that inferred the implicit phase
    skipped: bool = False
    relaxed: bool = False
    unmet: list[str] = field(default_factory=list)

    @property
    def sentence(self) -> int:
        return self.step.s

    @property
    def reading(self) -> int:
        return self.step.r

    @property
    def index(self) -> int:
        return self.step.i

    @property
    def term(self) -> str:
        """The step's term as written in the facts, ``s(S,R,I)`` (for reports)."""
        return str(self.step)


@dataclass
class Plan:
    status: str  # "optimal", "best found in time", "no plan"
    reason: str = ""
    steps: list[StepPlan] = field(default_factory=list)
    chosen: dict[int, int] = field(default_factory=dict)
    declared: bool = False
    final: Pose | None = None
    cost: list[int] = field(default_factory=list)
    ground_ms: float = 0.0
    solve_ms: float = 0.0
    #: ended by a bound (time limit over grounding, ground-size guard): the same text
    #: from another start heading would end the same way
    stopped: bool = False
    #: the time limit cut the search (no plan in time, or the best plan found in time)
    timed_out: bool = False
    #: how many optimal plans the solve found (the plan is the first of them in the
    #: canonical order, marco_asp.canonical); for a chain of windows or sentences, the
    #: product over its parts; 0 when no plan was proven optimal
    optimal_plans: int = 0
    #: every optimal plan was enumerated (False: the time limit or MAX_TIED came first,
    #: and the plan is the first among those found)
    ties_complete: bool = True

    @property
    def ok(self) -> bool:
        return self.status != "no plan"


def _pose(place: F.Place, heading: int) -> Pose:
    return Pose(place.xy, heading)


#: clingo's warnings already shown in this process
_SHOWN: set[str] = set()


class _Messages:
    """Collects clingo's messages so that a rule-file error becomes one clear line; a
    warning (not an error) is shown on stderr, once per process."""

    def __init__(self, quiet: bool = False):
        self.lines: list[str] = []
        self.quiet = quiet

    def __call__(self, code, message):
        message = message.strip()
        self.lines.append(message)
        if not self.quiet and "error" not in message and message not in _SHOWN:
            _SHOWN.add(message)
            print(f"marco-asp: clingo: {message}", file=sys.stderr, flush=True)

    def first_error(self) -> str:
        for line in self.lines:
            if "error" in line:
                return line.splitlines()[0]
        return self.lines[0].splitlines()[0] if self.lines else "unknown clingo error"


# -- rule files, parsed once --------------------------------------------------------------

@dataclass(frozen=True)
class RuleFile:
    """A rule module parsed into clingo's AST: its path, content digest and statements."""

    path: Path
    digest: str
    statements: tuple


_PARSED: dict[tuple[str, str], RuleFile] = {}
_BY_STAT: dict[str, tuple[tuple[int, int], RuleFile]] = {}


def rule_file(path) -> RuleFile:
    """The rule file at ``path``, parsed (once per process for each content; the file
    is read again only when its size or modification time changes)."""
    path = Path(path)
    try:
        st = path.stat()
    except OSError as exc:
        raise MarcoError(f"{path}: cannot read: {exc.strerror}") from None
    stamp = (st.st_mtime_ns, st.st_size)
    hit = _BY_STAT.get(str(path))
    if hit is not None and hit[0] == stamp:
        return hit[1]
    text = rule_text(path)
    digest = hashlib.sha256(text.encode("utf-8")).hexdigest()
    key = (str(path), digest)
    if key not in _PARSED:
        msgs = _Messages()
        statements: list = []
        try:
            # parsed from the file (not the text read above) so that clingo's messages
            # name the file and its lines
            ast.parse_files([str(path)], statements.append, logger=msgs, message_limit=20)
        except RuntimeError:
            check_syntax([path])   # the one-line "FILE: line N: ..." of a syntax error
            raise MarcoError(f"{path}: {msgs.first_error()}") from None
        _PARSED[key] = RuleFile(path, digest, tuple(statements))
    _BY_STAT[str(path)] = (stamp, _PARSED[key])
    return _PARSED[key]


def rules_digest(files) -> str:
    """One digest of rule files' names and contents (for caching)."""
    h = hashlib.sha256()
    for rf in files:
        h.update(rf.path.name.encode() + b"\0" + rf.digest.encode() + b"\n")
    return h.hexdigest()


_FACTS_AT = ast.Location(ast.Position("<facts>", 1, 1), ast.Position("<facts>", 1, 1))


class Facts:
    """Ground facts ready for a grounding: one statement that states them all (a pool
    of their symbols, which the grounder unpools).  Measured on the Grid map's 2171
    static atoms, a pool is added and grounded in about 3 ms, the same atoms through
    the backend (two Python calls per atom) in about 25 ms, as program text in 75 ms."""

    def __init__(self, symbols):
        self.symbols = tuple(symbols)
        self.statement = None if not self.symbols else ast.Rule(
            _FACTS_AT, ast.Literal(_FACTS_AT, ast.Sign.NoSign, ast.SymbolicAtom(
                ast.Pool(_FACTS_AT, [ast.SymbolicTerm(_FACTS_AT, sym) for sym in self.symbols]))), [])


def external(sym: clingo.Symbol):
    """The statement ``#external sym.`` (initially false)."""
    return ast.External(_FACTS_AT, ast.SymbolicAtom(ast.SymbolicTerm(_FACTS_AT, sym)), [],
                        ast.SymbolicTerm(_FACTS_AT, clingo.Function("false")))


def ground_program(facts, rules, externals=(), clingo_args=(), quiet=False) -> clingo.Control:
    """A Control (with the planner's options and ``clingo_args``) with ``facts``
    (:class:`Facts`), ``externals`` (symbols, initially false) and the ``rules``
    (RuleFiles, as parsed) added in this order, and the base program grounded.
    ``quiet``: clingo's warnings are not shown (a program made from the rule files,
    whose messages would not name them as the user wrote them)."""
    from .clingo_messages import explain

    msgs = _Messages(quiet)
    try:
        ctl = clingo.Control(CLINGO_ARGS + list(clingo_args), logger=msgs, message_limit=20)
    except RuntimeError as exc:
        raise MarcoError(f"--clingo-arg {' '.join(clingo_args)}: clingo refuses it: {exc}") from None
    with ast.ProgramBuilder(ctl) as builder:
        for part in facts:
            if part.statement is not None:
                builder.add(part.statement)
        for sym in externals:
            builder.add(external(sym))
    for rf in rules:
        try:
            with ast.ProgramBuilder(ctl) as builder:
                for stm in rf.statements:
                    builder.add(stm)
        except RuntimeError:
            raise MarcoError(explain(msgs.lines, None)) from None
    try:
        ctl.ground([("base", [])])
    except RuntimeError:
        raise MarcoError("grounding failed: " + explain(msgs.lines, None)) from None
    return ctl


# -- the map, once -------------------------------------------------------------------------

_STATIC_CACHE: dict[tuple, Facts] = {}


def map_digest(map_symbols) -> str:
    """Content digest of a map as the rules see it (its facts)."""
    h = hashlib.sha256()
    for sym in map_symbols:
        h.update(str(sym).encode() + b"\n")
    return h.hexdigest()


def static_atoms(map_symbols, digest: str, files, map_name: str = "", clingo_args=()) -> Facts:
    """The atoms of the static modules over the map (the map facts included), grounded
    once per map, rule content and clingo options."""
    key = (digest, rules_digest(files), tuple(clingo_args))
    if key not in _STATIC_CACHE:
        def ground_and_solve() -> tuple | None:
            ctl = ground_program([Facts(map_symbols)], files, clingo_args=clingo_args)
            with ctl.solve(yield_=True) as handle:
                for model in handle:
                    return tuple(model.symbols(atoms=True))
            return None

        # in a thread, so that Ctrl-C is honoured while clingo grounds a large map
        atoms = interruptible(ground_and_solve)
        if atoms is None:  # an empty world would give "optimal" empty plans: say so
            raise MarcoError(f"the static modules ({', '.join(f.path.name for f in files)}) have no"
                             f" answer set on map {map_name}: the world is unsatisfiable")
        _STATIC_CACHE[key] = Facts(atoms)
    return _STATIC_CACHE[key]


class Planner:
    """Plans instructions on one map with one set of rule modules."""

    def __init__(self, m: Map, variant: str = "full", without=(), rules_dir=None,
                 time_limit: float = 10.0, ground_cache: int = 8, extra_files=(),
                 clingo_args=()):
        self.map = m
        #: options passed through to clingo (--clingo-arg), after the planner's own
        self.clingo_args = tuple(clingo_args or ())
        # extra_files: modules a front end brings (the CRF's crf_decode.lp)
        self.files = module_files(variant, tuple(without or ()), rules_dir) + list(extra_files)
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
        self._static = static_atoms(map_symbols, self.map_digest, self.static_rules, m.name,
                                    self.clingo_args)
        #: recent groundings: (instruction symbols, start place) -> Control.  One
        #: grounding serves the four start headings (the start is an external); which
        #: headings it solved before does not matter: the plan is the canonical one
        self._grounded: LRU[tuple, clingo.Control] = LRU(ground_cache)
        #: optimal plans of long texts' windows (windows.solve_window)
        self.window_memo: LRU = LRU(WINDOW_MEMO_SIZE)
        self._batcher = None

    # -- grounding ---------------------------------------------------------------
    def _control(self, fact_symbols: tuple, start: Pose) -> tuple[clingo.Control, float]:
        """A grounding of the text at ``start``'s place (reused from an earlier start
        heading), and the ms its grounding took now (0 when reused)."""
        key = (fact_symbols, start.place)
        hit = self._grounded.get(key)
        if hit is not None:
            return hit, 0.0
        t0 = time.perf_counter()
        p = F.Place.of(start.place)
        ctl = ground_program([self._static, Facts(fact_symbols)], self.dynamic_rules,
                             [F.Start(p, h).symbol() for h in HEADINGS], self.clingo_args)
        self._grounded.put(key, ctl)
        return ctl, (time.perf_counter() - t0) * 1000

    @staticmethod
    def _assign_start(ctl: clingo.Control, start: Pose) -> None:
        p = F.Place.of(start.place)
        for h in HEADINGS:
            ctl.assign_external(F.Start(p, h).symbol(), h == start.heading)

    # -- solving -------------------------------------------------------------------
    def solve(self, facts, start: Pose, mode: str = "joint") -> Plan:
        """Plan the instruction ``facts`` (a ParseResult, typed facts, symbols, or ASP
        text written by hand) from ``start``; the time limit covers the whole text.

        ``joint`` solves the whole text at once when it fits the joint bound (as every
        corpus paragraph does), else a chain of windows of sentences, each starting
        where the previous one ended (:mod:`marco_asp.windows`): ground size and
        solving time grow with the window, not with the text.  ``stepwise`` chains
        single sentences.
        """
        if mode not in ("joint", "stepwise"):
            raise MarcoError(f"unknown mode '{mode}' (want joint or stepwise)")
        deadline = time.perf_counter() + self.time_limit
        facts = F.as_facts(facts)
        by_sentence = split_by_sentence(facts)
        if mode == "stepwise":
            return solve_chain(list(by_sentence.items()), start, deadline, self.time_limit,
                               lambda s, part, pose, dl: self._solve_one(part, pose, dl))
        if fits_jointly(by_sentence):
            return self._solve_one(facts, start, deadline)
        if start.place not in self.map.places:
            raise MarcoError(f"start place {start.place} is not on map {self.map.name}")
        return solve_chain(long_text_windows(by_sentence), start, deadline, self.time_limit,
                           lambda s, part, pose, dl: solve_window(self, s, part, pose, dl))

    def solve_batch(self, jobs):
        """Plans for ``jobs`` (instruction facts, start Pose) of one sentence each,
        grounded together (:mod:`marco_asp.batch`, a BatchResult): a Plan where it is
        the one the text gets alone, None where the text must be solved alone
        (``solve``).  The time limit covers the batch."""
        from .batch import Batcher

        if self._batcher is None:
            self._batcher = Batcher(self)
        deadline = time.perf_counter() + self.time_limit
        return self._batcher.solve([(tuple(F.symbols(F.as_facts(f))), s) for f, s in jobs], deadline)

    def solve_from(self, symbols, start: Pose, deadline: float) -> Plan:
        """One solve of the instruction facts ``symbols`` from the one pose ``start``, a
        fact: grounded for this solve only (a long text's window, windows.solve_window)."""
        t0 = time.perf_counter()
        begin = F.Start(F.Place.of(start.place), start.heading).symbol()
        ctl = ground_program([self._static, Facts(list(symbols) + [begin])], self.dynamic_rules,
                             (), self.clingo_args)
        return self._search(ctl, start, deadline, (time.perf_counter() - t0) * 1000)

    def _solve_one(self, facts: list[F.Term], start: Pose, deadline: float | None = None) -> Plan:
        if start.place not in self.map.places:
            raise MarcoError(f"start place {start.place} is not on map {self.map.name}")
        if deadline is None:
            deadline = time.perf_counter() + self.time_limit
        ctl, ground_ms = self._control(tuple(F.symbols(facts)), start)
        self._assign_start(ctl, start)
        return self._search(ctl, start, deadline, ground_ms)

    def _search(self, ctl: clingo.Control, start: Pose, deadline: float, ground_ms: float) -> Plan:
        """Solve a grounded program within what is left of ``deadline``: the first of its
        optimal plans in the canonical order (:mod:`marco_asp.canonical`), or the best
        plan found in time."""
        last: list = []
        optimal: dict[frozenset, tuple[list[int], list]] = {}

        def on_model(model: clingo.Model):
            symbols = model.symbols(shown=True)
            last[:] = [list(model.cost), symbols]
            if model.optimality_proven:
                optimal.setdefault(frozenset(symbols), (list(model.cost), symbols))
                return len(optimal) < MAX_TIED   # False stops the enumeration
            return True

        t0 = time.perf_counter()
        with ctl.solve(on_model=on_model, async_=True) as handle:
            # what grounding left of the time limit (at least a moment to find a model)
            finished = handle.wait(max(0.05, deadline - time.perf_counter()))
            if not finished:
                handle.cancel()
            result = handle.get()
        solve_ms = (time.perf_counter() - t0) * 1000
        if not last:
            reason = ("the instruction cannot be carried out from this pose with these rules"
                      if result.unsatisfiable else f"no plan found within {self.time_limit:g} s")
            return Plan(status="no plan", reason=reason, final=start, timed_out=not finished,
                        ground_ms=ground_ms, solve_ms=solve_ms)
        exhausted = finished and result.exhausted
        if not optimal and exhausted:
            # an optimisation mode that does not enumerate (a --clingo-arg): the last
            # model of an exhausted search is optimal
            optimal[frozenset(last[1])] = (last[0], last[1])
        if optimal:
            plans = [(cost, _read_plan(symbols, start), symbols) for cost, symbols in optimal.values()]
            cost, plan, _ = min(plans, key=lambda c: plan_key(start, _walk(c[1]), c[2]))
            plan.status = "optimal"
            plan.optimal_plans = len(plans)
            plan.ties_complete = exhausted
        else:
            plan = _read_plan(last[1], start)
            cost, plan.status, plan.ties_complete = last[0], "best found in time", False
        plan.cost, plan.timed_out = cost, not finished
        plan.ground_ms, plan.solve_ms = ground_ms, solve_ms
        return plan


def _walk(plan: Plan) -> list[Pose]:
    """The poses a plan passes through: each step's after its implicit phase, then after
    the step itself, in step order."""
    return [pose for st in plan.steps for pose in (st.mid, st.end)]


def _read_plan(symbols, start: Pose) -> Plan:
    chosen: dict[int, int] = {}
    kinds, dirs, begins, mids, ends = {}, {}, {}, {}, {}
    inferred, skipped, relaxed, unmet = {}, set(), set(), {}
    declared, final = False, None
    for sym in symbols:
        cls = F.PREDICATES.get((sym.name, len(sym.arguments)))
        if cls is None:
            continue   # an atom an added module shows for its own reasons
        fact = cls.from_symbol(sym)
        if isinstance(fact, F.Chosen):
            chosen[fact.s] = fact.r
        elif isinstance(fact, F.Step):
            kinds[fact.k] = fact.kind
        elif isinstance(fact, F.Direction):
            dirs[fact.k] = fact.d
        elif isinstance(fact, F.Begin):
            begins[fact.k] = _pose(fact.p, fact.h)
        elif isinstance(fact, F.Do):
            target = mids if fact.phase == "implicit" else ends
            target[fact.k] = _pose(fact.p, fact.h)
        elif isinstance(fact, F.Inferred):
            inferred[fact.k] = fact.module
        elif isinstance(fact, F.Skipped):
            skipped.add(fact.k)
        elif isinstance(fact, F.Relaxed):
            relaxed.add(fact.k)
        elif isinstance(fact, F.Unmet):
            unmet.setdefault(fact.k, []).append(fact.what)
        elif isinstance(fact, F.Declared):
            declared = True
        elif isinstance(fact, F.Final):
            final = _pose(fact.p, fact.h)
    steps = []
    for k, kind in kinds.items():
        begin = begins.get(k, start)
        steps.append(StepPlan(
            step=k, kind=kind, direction=dirs.get(k),
            begin=begin, mid=mids.get(k, begin), end=ends.get(k, begin),
            inferred=inferred.get(k), skipped=k in skipped, relaxed=k in relaxed,
            unmet=sorted(unmet.get(k, [])),
        ))
    steps.sort(key=lambda st: (st.sentence, st.index))
    return Plan(status="optimal", steps=steps, chosen=chosen, declared=declared,
                final=final or (steps[-1].end if steps else start))
