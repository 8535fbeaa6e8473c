"""The ASP follower: front end -> instruction facts -> clingo plan -> simulated walk.

Its options are a :class:`~marco_asp.followers.config.FollowerConfig`: the rule modules
(variant, without, rules), the mode (joint or stepwise), the time limit per solve,
clingo's options, the result cache, batching (off: every text planned alone, the same
plans more slowly; see :mod:`marco_asp.solving.batch`), the front end (the grammar, or
the taggers of :mod:`marco_asp.language.tagging`, which bring ``asp/crf_decode.lp``) and
its CRF model.  A planner is built once per map and reused; parses are cached by text.
"""

from __future__ import annotations

import time

from ..errors import MarcoError
from ..language import parse_text
from ..language.frontend import get_front_end
from ..replay.executor import execute, segments
from ..solving import facts as F
from ..solving.bounded import SolverProcess
from ..solving.plan import BatchResult, Plan
from ..solving.planner import Planner
from ..solving.rules import check_syntax, named_cost
from ..solving.windows import split_by_sentence
from ..world.maps import HEADINGS, Map
from ..world.simulator import Pose
from .cache import default_cache
from .config import FollowerConfig
from .interface import Outcome, Task, TaskFollower
from .stored import outcome_from_dict, outcome_to_dict

#: grounded sentences a stepwise planner keeps: a paragraph's later sentences are
#: grounded once per place they start from, and the runs from the other start headings
#: mostly reach the same places (on 30 L paragraphs with the CRF, 8 kept: 277 of 564
#: groundings reused, 64 kept: 380; plans identical)
STEPWISE_GROUND_CACHE = 64
#: the least time a start heading is given when the text's time is nearly spent
MIN_SOLVE_S = 0.05
#: the text planned once per map before any run (AspFollower._probe): one step that
#: every map allows from every place, and where it ends
PROBE_TEXT = "turn left"


def probe_end(start: Pose) -> Pose:
    """Where :data:`PROBE_TEXT` ends from ``start``: turned left, in place."""
    return Pose(start.place, (start.heading - 90) % 360)


def plan_lines(
    plan: Plan, sentences: dict[int, str] | None = None, m: Map | None = None
) -> list[str]:
    """The plan, readably: per sentence its steps, with implicit phases marked; given the
    map, each move says how many segments it walks (a relaxed travel's too, which the
    cost's distance level leaves to its penalty)."""

    def walked(st, phase: str) -> str:
        n = segments(st, phase, m) if m is not None else None
        return f", {n} segment{'' if n == 1 else 's'}" if n else ""

    lines: list[str] = []
    current = None
    for st in plan.steps:
        if st.sentence != current:
            current = st.sentence
            text = (sentences or {}).get(st.sentence, "")
            lines.append(f"sentence {st.sentence} (reading {st.reading}): {text}".rstrip(": "))
        if st.inferred:
            lines.append(f"  [{st.inferred}] {st.begin} -> {st.mid}{walked(st, 'implicit')}")
        what = st.kind + (f" {st.direction}" if st.direction else "")
        flags = []
        if st.skipped:
            flags.append("skipped")
        if st.relaxed:
            flags.append("relaxed")
        if st.unmet:
            flags.append("unmet: " + ", ".join(st.unmet))
        lines.append(
            f"  {what}: {st.mid} -> {st.end}{walked(st, 'main')}"
            + (f"  ({'; '.join(flags)})" if flags else "")
        )
    return lines


class AspFollower(TaskFollower):
    name = "asp"

    def __init__(self, config: FollowerConfig | None = None, **options):
        super().__init__(config, **options)
        self._planners: dict[str, Planner] = {}
        self._solvers: dict[int, SolverProcess] = {}
        self.front_end = get_front_end(self.config.front_end, self.config.crf_model)
        self.cache = default_cache() if self.config.cacheable else None

    def planner(self, m) -> Planner:
        """The planner of map ``m`` (built on first use, then reused)."""
        key = m.source or m.name
        if key not in self._planners:
            c = self.config
            self._planners[key] = Planner(
                m,
                files=c.rule_files(),
                time_limit=c.time_limit,
                clingo_args=c.clingo_args,
                **({"ground_cache": STEPWISE_GROUND_CACHE} if c.mode == "stepwise" else {}),
            )
        return self._planners[key]

    def prepare(self, maps, one_sentence: bool = True) -> None:
        """Rule files parse, the variant resolves, the static world has an answer set
        on every map (all checked by building the planners), and the other modules
        parse: one error now instead of a failed run per instruction.  ``one_sentence``
        False: no one-sentence text will come (paragraphs only), so no batch program."""
        for m in maps:
            check_syntax(self.planner(m).dynamic_files)
            # the rules' analyses, made once here: an evaluation's workers fork from this
            # process and inherit them
            self.planner(m).analyse()
            if self.batches and one_sentence:
                # the batch transform, made here once: an evaluation's workers (and
                # their solver processes) are forked from this process and inherit it
                self.planner(m).batcher()
            self._probe(self.planner(m))

    def _probe(self, planner: Planner) -> None:
        """Plan :data:`PROBE_TEXT` once on the planner's map, within the bounds of a run:
        rules that cannot be grounded (an unsafe variable: clingo's file:line), that
        never stop grounding, or that do not carry out a plain turn (no steps module, an
        empty one, a variant with no modules) would fail every run, so they are one
        error now instead of 0% after all of them.  No plan at all is left to the runs
        (rules may be strict on purpose)."""
        start = Pose(min(planner.map.places), HEADINGS[0])
        plan = self.solve(planner, F.as_facts(parse_text(PROBE_TEXT)), start)
        where = f"on map {planner.map.name}"
        if plan.stopped or plan.timed_out:
            raise MarcoError(
                f"the rules do not plan the one-step text {PROBE_TEXT!r} {where} within"
                f" the time limit of {self.config.time_limit:g} s (a rule whose grounding"
                " never ends?): every run would stop there"
            )
        if plan.ok and (not plan.steps or plan.final != probe_end(start)):
            raise MarcoError(
                f"the rules make no step of the one-step text {PROBE_TEXT!r} {where}: the"
                f" plan ends at {plan.final}, not {probe_end(start)} (is steps.lp left out,"
                " or empty? a variant without modules?)"
            )

    def follow(self, task: Task) -> Outcome:
        planner = self.planner(task.map)
        text = instruction_text(task.instruction)
        key, hit = self._cached(planner, text, task)
        if hit is not None:
            return hit
        return self.follow_text(planner, text, task.start, key)

    @property
    def batches(self) -> bool:
        # a tagger's readings and stepwise chains are planned one text at a time
        c = self.config
        return c.batch and c.front_end == "grammar" and c.mode == "joint"

    def follow_many(self, tasks: list[Task]) -> list:
        """Follow ``tasks``; those of one sentence are planned in batches per map
        (:mod:`marco_asp.solving.batch`: the plans they get alone, several times faster), the
        rest, and a batch's tied texts, one by one."""
        if not self.batches:
            return super().follow_many(tasks)
        out: list = [None] * len(tasks)
        waiting: dict[int, list] = {}  # id(planner) -> [(i, key, parsed, facts, ms)]
        planners = {}
        for i, task in enumerate(tasks):
            try:
                planner = self.planner(task.map)
                text = instruction_text(task.instruction)
                key, hit = self._cached(planner, text, task)
                if hit is not None:
                    out[i] = hit
                    continue
                parsed, parse_ms = self._timed_parse(text)
                facts = F.as_facts(parsed)
                if len(split_by_sentence(facts)) > 1:
                    out[i] = self._finish(planner, parsed, facts, task.start, key, parse_ms)
                else:  # one sentence (or none the front end could model)
                    planners[id(planner)] = planner
                    waiting.setdefault(id(planner), []).append((i, key, parsed, facts, parse_ms))
            except Exception as exc:  # noqa: BLE001 - recorded for this task only
                out[i] = exc
        for pid, group in waiting.items():
            planner = planners[pid]
            try:
                batch = self._solver(planner).solve_batch(
                    [(facts, tasks[i].start) for i, _k, _p, facts, _ms in group]
                )
            except Exception:  # noqa: BLE001 - the batch is only a shortcut
                batch = BatchResult.given_back(len(group))
            for (i, key, parsed, facts, parse_ms), plan in zip(group, batch.plans):
                try:
                    if plan is None:  # tied or given back: alone, plus its share of the batch
                        plan = self.solve(planner, facts, tasks[i].start)
                        plan.ground_ms += batch.ground_ms
                        plan.solve_ms += batch.solve_ms
                        batched = 0
                    else:
                        batched = len(group)
                    out[i] = self._finish(
                        planner, parsed, facts, tasks[i].start, key, parse_ms, plan, batched
                    )
                except Exception as exc:  # noqa: BLE001
                    out[i] = exc
        return out

    def _finish(
        self, planner, parsed, facts, start, key, parse_ms, plan=None, batched=0
    ) -> Outcome:
        """Plan (unless ``plan`` came from a batch), replay, and cache one text."""
        if plan is None:
            plan = self.solve(planner, facts, start)
        outcome = self.carry_out(planner, parsed, plan, start)
        outcome.details["parse_ms"] = round(parse_ms, 2)
        if batched:
            # its plan came from a batch of this many texts (times: its share)
            outcome.details["batch"] = batched
        if key is not None and not outcome.error:
            self.cache.put(key, outcome_to_dict(outcome))
        return outcome

    def _cached(self, planner, text: str, task: Task):
        """(cache key or None, the cached Outcome or None)."""
        key = None
        if self.cache is not None:
            # the map's digest is the planner's, made once per map (not once per run)
            # the rules by the planner's digest: their contents and all they #include
            key = self.cache.run_key(
                text=text,
                map=planner.map_digest,
                start=task.start,
                rule_files=planner.files,
                rules_closure=planner.rules_digest,
                **self.config.cache_key_parts(),
            )
            # an entry that fails the schema is a miss; the put after the run repairs it
            hit = self.cache.get(key, outcome_from_dict)
            if hit is not None:
                return key, hit
        return key, None

    def parse(self, text: str):
        """The front end's model of ``text`` (``facts()``, ``sentences``, ``warnings``)."""
        return self.front_end.parse(text)

    def follow_text(self, planner: Planner, text: str, start, key=None) -> Outcome:
        """Parse, plan, replay ``text`` from ``start`` (and cache it under ``key``)."""
        parsed, parse_ms = self._timed_parse(text)
        # the solver process gets the typed facts (pickled), not the whole parse
        return self._finish(planner, parsed, F.as_facts(parsed), start, key, parse_ms)

    def _timed_parse(self, text: str):
        """(the parse of ``text``, ms it took)."""
        t0 = time.perf_counter()
        parsed = self.parse(text)
        return parsed, (time.perf_counter() - t0) * 1000

    def solve(
        self, planner: Planner, facts, start, mode: str | None = None, time_limit=None
    ) -> Plan:
        """``planner.solve`` in the planner's solver process (bounded.py): the time limit
        (``time_limit``, else the configured one) covers grounding, memory is bounded,
        Ctrl-C ends it at once."""
        return self._solver(planner).solve(facts, start, mode or self.config.mode, time_limit)

    def start_solver(self, planner: Planner) -> None:
        """Start the planner's solver process now: it analyses the rules (about 0.4 s)
        while this process parses the text."""
        self._solver(planner).start()

    def _solver(self, planner: Planner) -> SolverProcess:
        solver = self._solvers.get(id(planner))
        if solver is None or solver.planner is not planner:
            solver = self._solvers[id(planner)] = SolverProcess(planner)
        return solver

    def carry_out(self, planner: Planner, parsed, plan: Plan, start) -> Outcome:
        """Replay a solved ``plan`` of the ``parsed`` text from ``start`` as an Outcome.

        ``details`` keeps where the time went: ``ground_ms`` and ``solve_ms`` (the
        planner), ``replay_ms`` (the executor, with the Verify checks); ``follow_text``
        adds ``parse_ms`` (the front end; a text parsed before costs nothing)."""
        sentences = {s.index: s.text for s in parsed.sentences}
        details = {
            "facts": parsed.facts_text(),
            "status": plan.status,
            "plan": plan_lines(plan, sentences, planner.map),
            "skipped": [st.term for st in plan.steps if st.skipped],
            "unmet": [f"{st.term}:{c}" for st in plan.steps for c in st.unmet],
            "inferred": [f"{st.term}:{st.inferred}" for st in plan.steps if st.inferred],
            "warnings": list(parsed.warnings),
            "cost": plan.cost,
            # sentence -> the reading chosen (a tagger's labelling: which of its n best)
            "chosen": {str(k): v for k, v in sorted(plan.chosen.items())},
            "ground_ms": round(plan.ground_ms, 2),
            "solve_ms": round(plan.solve_ms, 2),
            # a bound ended it: the time limit (grounding or search) or the ground-size guard
            "stopped": plan.stopped or plan.timed_out,
            # how many equally good plans there were; this one is the first of them in
            # the canonical order (marco_asp.solving.canonical); "ties_complete" false: the
            # enumeration of the ties was cut short (time limit, or MAX_TIED of them)
            "optimal_plans": plan.optimal_plans,
            "ties_complete": plan.ties_complete,
        }
        if not plan.ok:
            return Outcome(
                final=start,
                error=f"no plan: {plan.reason}",
                details=details,
                error_kind="no_plan",
                start=start,
                plan=plan,
            )
        t0 = time.perf_counter()
        ex = execute(planner.map, plan, start, parsed, planner.files)
        details["replay_ms"] = round((time.perf_counter() - t0) * 1000, 2)
        details["verified"] = ex.verified
        return Outcome(
            final=ex.final,
            actions=ex.actions,
            declared=ex.declared,
            error=ex.error,
            details=details,
            error_kind=ex.error_kind,
            start=start,
            plan=plan,
        )

    # -- one text on one map, the heading maybe unknown (the command line, the API) --------
    def plan_from(
        self, planner: Planner, facts, place, heading: int | None = None, tried: list | None = None
    ) -> tuple[Pose, Plan]:
        """The plan of the instruction ``facts`` from ``place``, and the start pose it
        begins at: facing ``heading``; or, where the heading is unknown (None), facing
        the way that fits the text best: each of the four headings is tried, the best
        plan wins (a plan before no plan, then the least cost), the first heading on a
        tie; a plan a bound stopped ends the search (the grounding is the same for every
        heading: it would stop again).  ``tried`` (a list) gets each (start, plan) solved.

        The time limit bounds the whole text: the headings tried share one deadline
        (each gets what the ones before left), so a given heading has at least the
        time any heading has when it is unknown, and never a worse chance of a plan."""
        best = None
        deadline = time.monotonic() + self.config.time_limit
        for h in [heading] if heading is not None else HEADINGS:
            left = deadline - time.monotonic()
            if best is not None and left <= 0:
                break  # the text's time is spent: the best plan so far
            start = Pose(place, h)
            plan = self.solve(planner, facts, start, time_limit=max(left, MIN_SOLVE_S))
            if tried is not None:
                tried.append((start, plan))
            rank = (not plan.ok, plan.cost)
            if best is None or rank < best[0]:
                best = (rank, start, plan)
            if plan.stopped:
                break
        _, start, plan = best
        return start, plan

    def follow_from(self, m: Map, parsed, place, heading: int | None = None) -> Outcome:
        """Follow the ``parsed`` text (:meth:`parse`) on map ``m`` from ``place``, facing
        ``heading`` or, where it is unknown (None), the way that fits the text best
        (:meth:`plan_from`); the Outcome says the start pose chosen, the plan and its
        cost by level.  Not cached: one text, followed once."""
        planner = self.planner(m)
        start, plan = self.plan_from(planner, F.as_facts(parsed), place, heading)
        outcome = self.carry_out(planner, parsed, plan, start)
        if plan.ok:
            outcome.cost_by_level = dict(named_cost(plan.cost, planner.files))
        return outcome


def instruction_text(ins) -> str:
    """The text to follow; Oracle paragraphs come as sentences without full stops."""
    if len(ins.sentences) > 1:
        return ". ".join(s.strip().rstrip(".") for s in ins.sentences) + "."
    return ins.text
