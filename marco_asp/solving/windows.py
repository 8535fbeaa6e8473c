"""Long texts in windows of sentences: how a text too long to solve jointly is cut,
and why each window costs little and the same at sentence 1000 as at sentence 1.

A text of at most :data:`JOINT_STEPS` steps and :data:`JOINT_SENTENCES` sentences is
solved jointly, whole (every corpus paragraph is).  A longer text is a chain of
windows of consecutive sentences, each solved jointly from the pose where the one
before ended (:func:`solve_chain`):

* **the window's size counts what costs**: steps that move (turn, travel, find), at
  most :data:`WINDOW_STEPS`, in at most :data:`WINDOW_SENTENCES` sentences that move;
  a sentence that only checks a view or declares the goal rides along with its
  neighbours, and a run of sentences with no step at all is not solved;
* **numbered from 1**: a window's sentences are renumbered from 1 before grounding (the
  plan's steps are numbered back).  clingo keeps every symbol it ever made for the
  life of the process; with the text's own numbers each window made new ones
  (``s(900,1,2)``, ``begin(s(900,1,2),p(3,2),90)``, ...), so a 10,000-word text grew
  the solver by ~100 MB and its later windows grounded twice as slowly as its first.
  Renumbered, windows share their symbols;
* **the start pose a fact**: a window starts from one known pose, so ``start/2`` is a
  fact rather than an external per heading (less to ground), and the ground program
  is not kept for a second solve;
* **solved once**: a window solved optimally from a pose is remembered, so the same
  window from the same pose again (a text that repeats itself) costs a lookup.  The
  ground program of a renumbered window depends on nothing else, so the plan is the
  one a second solve would find;
* **on two cores**: for the same reason, the solver process has a helper solve ahead
  from the middle of the text, from a guessed pose, and takes its windows where the
  two chains meet (:mod:`.split_chain`): the same plan, in less time.
"""

from __future__ import annotations

import dataclasses
import time

from . import facts as F
from .plan import Plan

#: a text of at most this many steps (over all readings) and sentences is solved
#: jointly, whole.  The corpus's longest paragraph has 29 steps and 16 sentences, so
#: every paragraph is (as before windows existed).
JOINT_STEPS = 32
JOINT_SENTENCES = 16
#: a longer text is a chain of windows this large (moving steps, and sentences with
#: one): solving time grows faster than linearly with the window (a 32-step window of
#: text that fits its map badly takes seconds, an 8-step one tens of milliseconds),
#: while each window has a fixed cost (the rules grounded over the map)
WINDOW_STEPS = 8
WINDOW_SENTENCES = 4
#: step kinds that move the follower (the others check a view or declare the goal)
MOVING = ("turn", "travel", "find")
#: optimal window plans remembered per planner
MEMO_SIZE = 256


def split_by_sentence(facts) -> dict[int, list[F.Term]]:
    """Instruction facts grouped by sentence number, in sentence order."""
    groups: dict[int, list[F.Term]] = {}
    for fact in F.as_facts(facts):
        s = F.sentence_of(fact)
        if s is not None:
            groups.setdefault(s, []).append(fact)
    return dict(sorted(groups.items()))


def _steps(part: list[F.Term], kinds=None) -> int:
    """The steps among a sentence's facts (only those of ``kinds``, when given)."""
    return sum(
        1 for fact in part if isinstance(fact, F.Step) and (kinds is None or fact.kind in kinds)
    )


def sentence_windows(
    by_sentence: dict[int, list[F.Term]],
    max_steps: int = JOINT_STEPS,
    max_sentences: int = JOINT_SENTENCES,
    kinds=None,
) -> list[tuple[int, list[F.Term]]]:
    """Consecutive sentences grouped into windows: (first sentence, facts) each.

    A sentence's steps count towards ``max_steps``: all of them, or with ``kinds`` only
    steps of those kinds, and then a sentence with none of them rides along without
    counting towards ``max_sentences`` either (the joint bound counts every sentence)."""
    windows: list[tuple[int, list[F.Term]]] = []
    first, steps, sentences = 0, 0, 0
    parts: list[list[F.Term]] = []
    for s, part in by_sentence.items():
        n = _steps(part, kinds)
        counts = kinds is None or n > 0
        if parts and (steps + n > max_steps or (counts and sentences >= max_sentences)):
            windows.append((first, [f for p in parts for f in p]))
            parts, steps, sentences = [], 0, 0
        if not parts:  # a window begins
            first = s
        parts.append(part)
        steps += n
        sentences += counts
    if parts:
        windows.append((first, [f for p in parts for f in p]))
    return windows


def fits_jointly(by_sentence: dict[int, list[F.Term]]) -> bool:
    """Whether the text is solved whole (one window by the joint bound)."""
    return len(sentence_windows(by_sentence, JOINT_STEPS, JOINT_SENTENCES)) <= 1


def long_text_windows(by_sentence: dict[int, list[F.Term]]) -> list[tuple[int, list[F.Term]]]:
    """The windows a text beyond the joint bound is solved in."""
    return sentence_windows(by_sentence, WINDOW_STEPS, WINDOW_SENTENCES, kinds=MOVING)


# -- numbering a window from 1 -------------------------------------------------------------

#: the terms whose field ``s`` is a sentence number
_NUMBERED = (F.Sentence, F.Reading, F.StepId, F.ViewId)


def shift(term, by: int):
    """``term`` with every sentence number in it moved by ``by`` (nested terms too)."""
    if not isinstance(term, F.Term):
        return term
    changes: dict[str, object] = {}
    for name in term.field_names():
        value = getattr(term, name)
        if isinstance(value, F.Term):
            moved = shift(value, by)
            if moved is not value:
                changes[name] = moved
    if isinstance(term, _NUMBERED):
        changes["s"] = term.s + by
    # every Term is a dataclass (facts.terms.term), which mypy cannot see of the base class
    return dataclasses.replace(term, **changes) if changes else term  # type: ignore[type-var]


def _shift_plan(plan, by: int):
    """A copy of ``plan`` with its steps' and choices' sentence numbers moved by ``by``."""
    steps = [dataclasses.replace(st, step=shift(st.step, by)) for st in plan.steps]
    return dataclasses.replace(
        plan, steps=steps, chosen={s + by: r for s, r in plan.chosen.items()}, cost=list(plan.cost)
    )


# -- the chain ---------------------------------------------------------------------------


def solve_window(planner, first: int, part: list[F.Term], start, deadline: float):
    """One window's plan from ``start``: numbered from 1, solved (or remembered)."""
    if not any(isinstance(fact, F.Step) for fact in part):
        return Plan(status="optimal", final=start, optimal_plans=1)  # nothing to solve
    by = 1 - first
    local = [shift(fact, by) for fact in part]
    memo = planner.window_memo
    symbols = tuple(F.symbols(local))
    key = (symbols, start)
    hit = memo.get(key)
    if hit is not None:
        plan = _shift_plan(hit, -by)
        plan.ground_ms = plan.solve_ms = 0.0
        return plan
    plan = planner.solve_from(symbols, start, deadline)
    if plan.status == "optimal":
        memo.put(key, plan)
    return _shift_plan(plan, -by)


def solve_chain(parts, start, deadline: float, time_limit: float, solve_part):
    """The plans of ``parts`` ((first sentence, facts) each) chained: each starts where
    the previous ended; the first that finds no plan, or the deadline, ends the chain.
    ``solve_part(first, facts, pose, deadline)`` solves one part."""
    plan = Plan(status="optimal", final=start, optimal_plans=1)
    pose = start
    for s, part in parts:
        if time.perf_counter() >= deadline:
            plan.status, plan.timed_out = "no plan", True
            plan.reason = f"sentence {s}: time limit of {time_limit:g} s reached"
            break
        sub = solve_part(s, part, pose, deadline)
        plan.ground_ms += sub.ground_ms
        plan.solve_ms += sub.solve_ms
        plan.timed_out = plan.timed_out or sub.timed_out
        if not sub.ok:
            plan.status, plan.reason = "no plan", f"sentence {s}: {sub.reason}"
            break
        if sub.status != "optimal":
            plan.status = sub.status
        # each part chose the canonical one of its optimal plans
        plan.optimal_plans *= sub.optimal_plans
        plan.ties_complete = plan.ties_complete and sub.ties_complete
        plan.steps += sub.steps
        plan.chosen.update(sub.chosen)
        plan.declared = plan.declared or sub.declared
        if sub.cost:
            plan.cost = (
                [a + b for a, b in zip(plan.cost, sub.cost)] if plan.cost else list(sub.cost)
            )
        pose = sub.final
    plan.final = pose
    return plan
