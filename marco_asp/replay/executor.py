"""The executor: replays a solved plan in the simulator, simple action by simple action.

Each phase of a step is a move between two poses (a turn in place, or a straight
travel, possibly with a turn before and after); the executor expands it into the
simple actions ``left``, ``right``, ``forward``, ``verify`` and ``declare``, runs
them in the :class:`~marco_asp.world.simulator.Simulator` (which refuses illegal moves), and
marks each implicit action with the module that inferred it.  It checks that every
phase ends at the pose the plan promised.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field

from ..errors import IllegalMove
from ..solving import facts as F
from ..solving.plan import Plan, StepPlan
from ..world.maps import HEADING_OF, TURNS, Map
from ..world.simulator import Pose, Simulator
from ..world.simulator import step as take
from . import checker


def turns(frm: int, to: int, direction: str | None = None) -> list[str]:
    """The simple turns from heading ``frm`` to ``to``; turning around goes the way the
    step says (``left``: two left turns)."""
    diff = (to - frm) % 360
    if diff == 180 and direction == "left":
        return ["left", "left"]
    return list(TURNS[diff])


def route(m: Map, a: Pose, b: Pose) -> list[str]:
    """A shortest sequence of simple actions leading from pose a to pose b (breadth
    first over poses): how the executor walks a search (find.lp, find_goal.lp)
    between two poses."""
    back: dict[Pose, tuple[Pose, str] | None] = {a: None}
    queue = deque([a])
    while queue:
        pose = queue.popleft()
        if pose == b:
            out = []
            while back[pose] is not None:
                pose, act = back[pose]
                out.append(act)
            return out[::-1]
        for act in ("forward", "left", "right"):
            try:
                nxt = take(m, pose, act)
            except IllegalMove:
                continue
            if nxt not in back:
                back[nxt] = (pose, act)
                queue.append(nxt)
    raise IllegalMove(f"no route from {a} to {b}")


def moves(a: Pose, b: Pose, direction: str | None = None, m: Map | None = None) -> list[str]:
    """Simple actions from pose a to pose b: a turn in place, a straight travel (with a
    turn before and after), or -- given the map -- any route between them."""
    if a.place == b.place:
        return turns(a.heading, b.heading, direction)
    if m is not None:
        return route(m, a, b)
    dx, dy = b.place[0] - a.place[0], b.place[1] - a.place[1]
    if dx and dy:
        raise IllegalMove(f"plan moves diagonally from {a} to {b}")
    travel = HEADING_OF[(dx // abs(dx or 1), dy // abs(dy or 1))]
    return turns(a.heading, travel) + ["forward"] * (abs(dx) + abs(dy)) + turns(travel, b.heading)


def phase_moves(step: StepPlan, phase: str, m: Map) -> list[str]:
    """The simple actions of one phase of ``step`` as the executor walks them: the
    implicit phase (begin -> mid) walks a route for a search (find) or a winding hall;
    the step's own phase (mid -> end) turns the way a turn says, and a find step's is a
    search too (asp/find_goal.lp); every other phase is a turn or a straight travel."""
    if phase == "implicit":
        return moves(step.begin, step.mid, m=m if step.inferred in ("find", "winding") else None)
    direction = step.direction if step.kind == "turn" else None
    return moves(step.mid, step.end, direction, m if step.kind == "find" else None)


def segments(step: StepPlan, phase: str, m: Map) -> int | None:
    """How many segments a phase of ``step`` walks (None: no legal way, said by execute)."""
    try:
        return phase_moves(step, phase, m).count("forward")
    except IllegalMove:
        return None


@dataclass
class Execution:
    final: Pose
    actions: list[dict] = field(default_factory=list)
    declared: bool = False
    error: str | None = None
    #: "illegal" (a move the simulator refused) or "mismatch" (a Verify judged otherwise)
    error_kind: str | None = None
    #: per Verify step: {"step", "pose", "holds"} as judged from the simulator's view
    verified: list[dict] = field(default_factory=list)


def check_verifies(m: Map, plan: Plan, facts, modules=None) -> list[dict]:
    """Judge each Verify step of the plan with the simulator's perception (checker.py),
    by the view semantics among the planner's ``modules``; ``facts`` are the
    instruction facts (typed, symbols, a ParseResult or text)."""
    facts = F.as_facts(facts)
    expected: dict[F.StepId, list[F.ViewId]] = {}
    for fact in facts:
        if isinstance(fact, F.Expect):
            expected.setdefault(fact.k, []).append(fact.v)
    # each view description holds or not by its own sees/unsees atoms (views.lp), so a
    # check is handed only the views its step expects: handing every check all the text's
    # views made replay quadratic in the text (a 10,000-word text: 129 checks x 1400
    # views); the checker grounds the checks at one place together
    view_facts: dict[F.ViewId, list[F.Term]] = {}
    for fact in facts:
        if isinstance(fact, (F.View, F.Sees, F.Unsees)):
            view_facts.setdefault(fact.v, []).append(fact)
    steps = [st for st in plan.steps if st.kind == "verify" and st.step in expected]
    asked = [
        (st.end, [f for v in dict.fromkeys(expected[st.step]) for f in view_facts.get(v, [])])
        for st in steps
    ]
    held = checker.views_holding_at(m, asked, modules)
    return [
        {
            "step": st.term,
            "pose": str(st.end),
            "holds": all(v in here for v in expected[st.step]),
        }
        for st, here in zip(steps, held)
    ]


def execute(m: Map, plan: Plan, start: Pose, facts=None, modules=None) -> Execution:
    """Replay ``plan`` from ``start``; with the instruction ``facts``, also check each
    Verify against the simulator's view and against what the planner believed."""
    sim = Simulator(m, start)
    out = Execution(final=start)

    def run(actions, step: StepPlan, implicit: str | None):
        term = step.term
        for act in actions:
            frm = sim.pose
            sim.do(act)
            out.actions.append(
                {
                    "action": act,
                    "from": [frm.place[0], frm.place[1], frm.heading],
                    "implicit": implicit,
                    "sentence": step.sentence,
                    "step": term,
                }
            )

    try:
        for step in plan.steps:
            if sim.pose != step.begin:
                raise IllegalMove(
                    f"step {step.term} begins at {step.begin}, follower is at {sim.pose}"
                )
            run(phase_moves(step, "implicit", m), step, step.inferred)
            run(phase_moves(step, "main", m), step, None)
            if step.kind == "verify":
                run(["verify"], step, None)
            elif step.kind == "declare":
                run(["declare"], step, None)
            if sim.pose != step.end:
                raise IllegalMove(f"step {step.term} should end at {step.end}, ended at {sim.pose}")
    except IllegalMove as exc:
        out.error, out.error_kind = f"illegal plan: {exc}", "illegal"
    out.final = sim.pose
    out.declared = sim.declared
    if facts is not None and out.error is None:
        out.verified = check_verifies(m, plan, facts, modules)
        believed = {st.term: "expect" not in st.unmet for st in plan.steps}
        wrong = [v["step"] for v in out.verified if v["holds"] != believed.get(v["step"])]
        if wrong:
            out.error = (
                f"perception mismatch: planner and simulator disagree on verify {', '.join(wrong)}"
            )
            out.error_kind = "mismatch"
    return out
