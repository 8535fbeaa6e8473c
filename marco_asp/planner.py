"""Solving: instruction facts + map facts + rule modules -> a plan, with clingo.

* The static modules (world, perception) are grounded once per map and rule content;
  their atoms become plain facts for every later solve ("static facts grounded once").
* The start pose is an external atom, so one grounding of an instruction serves the
  four start headings of the evaluation protocol.
* ``joint`` mode solves a whole paragraph at once, so later sentences can settle the
  ambiguity of earlier ones; ``stepwise`` solves sentence by sentence as MARCO did,
  each from where the previous one ended.
* A time limit per solve keeps the best plan found so far; an unsatisfiable program or
  no model within the limit is a clear "no plan" with its reason, never a hang.
"""

from __future__ import annotations

import hashlib
import time
from collections import OrderedDict
from dataclasses import dataclass, field
from pathlib import Path

import clingo

from .bounded import interruptible
from .errors import MarcoError
from .maps import Map
from .rules import STATIC_MODULES, content_hash, module_files, rule_text
from .simulator import Pose
from .world_facts import map_facts, place_term

# core-guided optimisation (usc,oll) proves these plans optimal several times faster than
# the default model-guided search (measured on the slowest corpus paragraphs)
CLINGO_ARGS = ["--opt-mode=opt", "--opt-strategy=usc,oll", "-Wnone", "--models=0"]


@dataclass
class StepPlan:
    """What the plan does for one step (compound action specification)."""

    term: str  # s(S,R,I)
    sentence: int
    reading: int
    index: int
    kind: str
    direction: str | None
    begin: Pose
    mid: Pose  # after the implicit phase
    end: Pose
    inferred: str | None = None  # module that inferred the implicit phase
    skipped: bool = False
    relaxed: bool = False
    unmet: list[str] = field(default_factory=list)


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

    @property
    def ok(self) -> bool:
        return self.status != "no plan"


def _pose(place_sym: clingo.Symbol, heading_sym: clingo.Symbol) -> Pose:
    x, y = (a.number for a in place_sym.arguments)
    return Pose((x, y), heading_sym.number)


class _Messages:
    """Collects clingo's messages so that a rule-file error becomes one clear line."""

    def __init__(self):
        self.lines: list[str] = []

    def __call__(self, code, message):
        self.lines.append(message.strip())

    def first_error(self) -> str:
        for line in self.lines:
            if "error" in line:
                return line.splitlines()[0]
        return self.lines[0].splitlines()[0] if self.lines else "unknown clingo error"


_STATIC_CACHE: dict[str, str] = {}
_TEXT_CACHE: dict[Path, tuple[float, str]] = {}


def _module_text(path: Path) -> str:
    mtime = path.stat().st_mtime
    hit = _TEXT_CACHE.get(path)
    if hit and hit[0] == mtime:
        return hit[1]
    text = rule_text(path)
    _TEXT_CACHE[path] = (mtime, text)
    return text


def _ground_program(parts: list[tuple[str, str]], clingo_args=()) -> clingo.Control:
    """A Control with each (name, text) part added and the base program grounded."""
    from .clingo_messages import culprit, explain

    msgs = _Messages()
    try:
        ctl = clingo.Control(CLINGO_ARGS + list(clingo_args), logger=msgs, message_limit=20)
    except RuntimeError as exc:
        raise MarcoError(f"--clingo-arg {' '.join(clingo_args)}: clingo refuses it: {exc}") from None
    try:
        for name, text in parts:
            try:
                ctl.add("base", [], text)
            except RuntimeError:
                raise MarcoError(explain(msgs.lines, name)) from None
        ctl.ground([("base", [])])
    except RuntimeError:
        raise MarcoError("grounding failed: "
                         + explain(msgs.lines, culprit(parts, list(clingo_args)))) from None
    return ctl


def static_facts(m: Map, files: list[Path], clingo_args=()) -> str:
    """The atoms of the static modules over the map, as facts (cached)."""
    facts = map_facts(m)
    key = hashlib.sha256("\0".join([facts, content_hash(files), *clingo_args]).encode()).hexdigest()
    if key not in _STATIC_CACHE:
        def ground_and_solve() -> list[str] | None:
            ctl = _ground_program([("map facts", facts)]
                                  + [(str(f), _module_text(f)) for f in files], clingo_args)
            with ctl.solve(yield_=True) as handle:
                for model in handle:
                    return [f"{s}." for s in model.symbols(atoms=True)]
            return None

        # in a thread, so that Ctrl-C is honoured while clingo grounds a large map
        atoms = interruptible(ground_and_solve)
        if atoms is None:  # an empty world would give "optimal" empty plans: say so
            raise MarcoError(f"the static modules ({', '.join(f.name for f in files)}) have no"
                             f" answer set on map {m.name}: the world is unsatisfiable")
        _STATIC_CACHE[key] = "\n".join(atoms) + "\n"
    return _STATIC_CACHE[key]


def fact_symbols(facts: str) -> list[clingo.Symbol]:
    """The ground facts of an instruction-facts text (docs/facts.md) as symbols;
    comment lines are skipped."""
    symbols = []
    for line in facts.splitlines():
        line = line.strip()
        if not line or line.startswith("%"):
            continue
        for fact in line.split("."):
            if fact.strip():
                symbols.append(clingo.parse_term(fact.strip()))
    return symbols


def split_by_sentence(facts: str) -> dict[int, str]:
    """Instruction facts grouped by sentence number (first argument S, s(S,..) or v(S,..))."""
    groups: dict[int, list[str]] = {}
    for sym in fact_symbols(facts):
        arg = sym.arguments[0] if sym.arguments else None
        if arg is None:
            continue
        if arg.type == clingo.SymbolType.Function and arg.arguments:
            arg = arg.arguments[0]
        if arg.type == clingo.SymbolType.Number:
            groups.setdefault(arg.number, []).append(f"{sym}.")
    return {s: "\n".join(lines) + "\n" for s, lines in sorted(groups.items())}


#: a text of at most this many steps (over all readings) and sentences is solved
#: jointly, whole.  The corpus's longest paragraph has 29 steps and 16 sentences, so
#: every paragraph is (as before windows existed).
JOINT_STEPS = 32
JOINT_SENTENCES = 16
#: a longer text is a chain of windows this large: solving time grows faster than
#: linearly with the window (a 32-step window of text that fits its map badly takes
#: seconds, an 8-step one tens of milliseconds), so long texts get small windows
WINDOW_STEPS = 8
WINDOW_SENTENCES = 4


def sentence_windows(by_sentence: dict[int, str], max_steps: int = WINDOW_STEPS,
                     max_sentences: int = WINDOW_SENTENCES) -> list[tuple[int, str]]:
    """Consecutive sentences grouped into windows: (first sentence, facts) each."""
    windows: list[tuple[int, str]] = []
    first, parts, steps = None, [], 0
    for s, part in by_sentence.items():
        n = sum(1 for line in part.splitlines() if line.startswith("step("))
        if parts and (steps + n > max_steps or len(parts) >= max_sentences):
            windows.append((first, "".join(parts)))
            first, parts, steps = None, [], 0
        first = s if first is None else first
        parts.append(part)
        steps += n
    if parts:
        windows.append((first, "".join(parts)))
    return windows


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
        self.time_limit = time_limit
        self._static = static_facts(m, self.static_files, self.clingo_args)
        self._grounded: OrderedDict[tuple, tuple[clingo.Control, float]] = OrderedDict()
        self._ground_cache = ground_cache

    # -- grounding ---------------------------------------------------------------
    def _control(self, facts: str, place) -> tuple[clingo.Control, float]:
        key = (facts, place)
        if key in self._grounded:
            self._grounded.move_to_end(key)
            return self._grounded[key][0], 0.0
        t0 = time.perf_counter()
        parts = [("static facts", self._static), ("instruction facts", facts),
                 ("start", f"#external start({place_term(place)},H) : heading(H).\n")]
        parts += [(str(f), _module_text(f)) for f in self.dynamic_files]
        ctl = _ground_program(parts, self.clingo_args)
        ms = (time.perf_counter() - t0) * 1000
        self._grounded[key] = (ctl, ms)
        while len(self._grounded) > self._ground_cache:
            self._grounded.popitem(last=False)
        return ctl, ms

    # -- solving -------------------------------------------------------------------
    def solve(self, facts: str, start: Pose, mode: str = "joint") -> Plan:
        """Plan ``facts`` from ``start``; the time limit covers the whole text.

        ``joint`` solves a window of sentences at once (the whole text when it fits one
        window, as every corpus paragraph does) and chains the windows, each starting
        where the previous one ended: ground size and solving time grow with the
        window, not with the text.  ``stepwise`` chains single sentences.
        """
        if mode not in ("joint", "stepwise"):
            raise MarcoError(f"unknown mode '{mode}' (want joint or stepwise)")
        deadline = time.perf_counter() + self.time_limit
        by_sentence = split_by_sentence(facts)
        if mode == "joint":
            if len(sentence_windows(by_sentence, JOINT_STEPS, JOINT_SENTENCES)) <= 1:
                return self._solve_one(facts, start, deadline)
            parts = sentence_windows(by_sentence)
        else:
            parts = [(s, part) for s, part in by_sentence.items()]
        plan = Plan(status="optimal", final=start)
        pose = start
        for s, part in parts:
            if time.perf_counter() >= deadline:
                plan.status = "no plan"
                plan.reason = f"sentence {s}: time limit of {self.time_limit:g} s reached"
                break
            sub = self._solve_one(part, pose, deadline)
            plan.ground_ms += sub.ground_ms
            plan.solve_ms += sub.solve_ms
            if not sub.ok:
                plan.status, plan.reason = "no plan", f"sentence {s}: {sub.reason}"
                break
            if sub.status != "optimal":
                plan.status = sub.status
            plan.steps += sub.steps
            plan.chosen.update(sub.chosen)
            plan.declared = plan.declared or sub.declared
            plan.cost = [a + b for a, b in zip(plan.cost, sub.cost)] if plan.cost else list(sub.cost)
            pose = sub.final
        plan.final = pose
        return plan

    def _solve_one(self, facts: str, start: Pose, deadline: float | None = None) -> Plan:
        if start.place not in self.map.places:
            raise MarcoError(f"start place {start.place} is not on map {self.map.name}")
        if deadline is None:
            deadline = time.perf_counter() + self.time_limit
        ctl, ground_ms = self._control(facts, start.place)
        for h in (0, 90, 180, 270):
            ctl.assign_external(clingo.parse_term(f"start({place_term(start.place)},{h})"),
                                h == start.heading)
        best: list = []

        def on_model(model: clingo.Model):
            best[:] = [list(model.cost), model.symbols(shown=True)]

        t0 = time.perf_counter()
        with ctl.solve(on_model=on_model, async_=True) as handle:
            # what grounding left of the time limit (at least a moment to find a model)
            finished = handle.wait(max(0.05, deadline - time.perf_counter()))
            if not finished:
                handle.cancel()
            result = handle.get()
        solve_ms = (time.perf_counter() - t0) * 1000
        if not best:
            reason = ("the instruction cannot be carried out from this pose with these rules"
                      if result.unsatisfiable else f"no plan found within {self.time_limit:g} s")
            return Plan(status="no plan", reason=reason, final=start,
                        ground_ms=ground_ms, solve_ms=solve_ms)
        status = "optimal" if finished and result.exhausted else "best found in time"
        plan = _read_plan(best[1], start)
        plan.status, plan.cost = status, best[0]
        plan.ground_ms, plan.solve_ms = ground_ms, solve_ms
        return plan


def _read_plan(symbols, start: Pose) -> Plan:
    chosen: dict[int, int] = {}
    kinds, dirs, begins, mids, ends = {}, {}, {}, {}, {}
    inferred, skipped, relaxed, unmet = {}, set(), set(), {}
    declared, final = False, None
    for s in symbols:
        name, args = s.name, s.arguments
        if name == "chosen":
            chosen[args[0].number] = args[1].number
        elif name == "step":
            kinds[str(args[0])] = (args[0], args[1].name)
        elif name == "direction":
            dirs[str(args[0])] = args[1].name
        elif name == "begin":
            begins[str(args[0])] = _pose(args[1], args[2])
        elif name == "do":
            target = mids if args[1].name == "implicit" else ends
            target[str(args[0])] = _pose(args[2], args[3])
        elif name == "inferred":
            inferred[str(args[0])] = args[1].name
        elif name == "skipped":
            skipped.add(str(args[0]))
        elif name == "relaxed":
            relaxed.add(str(args[0]))
        elif name == "unmet":
            unmet.setdefault(str(args[0]), []).append(args[1].name)
        elif name == "declared":
            declared = True
        elif name == "final":
            final = _pose(args[0], args[1])
    steps = []
    for key, (term, kind) in kinds.items():
        s_, r_, i_ = (a.number for a in term.arguments)
        begin = begins.get(key, start)
        steps.append(StepPlan(
            term=key, sentence=s_, reading=r_, index=i_, kind=kind, direction=dirs.get(key),
            begin=begin, mid=mids.get(key, begin), end=ends.get(key, begin),
            inferred=inferred.get(key), skipped=key in skipped, relaxed=key in relaxed,
            unmet=sorted(unmet.get(key, [])),
        ))
    steps.sort(key=lambda st: (st.sentence, st.index))
    return Plan(status="optimal", steps=steps, chosen=chosen, declared=declared,
                final=final or (steps[-1].end if steps else start))
