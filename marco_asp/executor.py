"""The executor: replays a solved plan in the simulator, simple action by simple action.

Each phase of a step is a move between two poses (a turn in place, or a straight
travel, possibly with a turn before and after); the executor expands it into the
simple actions ``left``, ``right``, ``forward``, ``verify`` and ``declare``, runs
them in the :class:`~marco_asp.simulator.Simulator` (which refuses illegal moves), and
marks each implicit action with the module that inferred it.  It checks that every
phase ends at the pose the plan promised.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from .errors import IllegalMove
from .maps import Map
from .planner import Plan, StepPlan
from .simulator import Pose, Simulator

#: heading change (degrees clockwise) -> simple turns, per the step's stated direction
_TURNS = {0: [], 90: ["right"], 180: ["right", "right"], 270: ["left"]}


def turns(frm: int, to: int, direction: str | None = None) -> list[str]:
    diff = (to - frm) % 360
    if diff == 180 and direction == "left":
        return ["left", "left"]
    return list(_TURNS[diff])


def moves(a: Pose, b: Pose, direction: str | None = None) -> list[str]:
    """Simple actions from pose a to pose b (same place, or b straight ahead of a)."""
    if a.place == b.place:
        return turns(a.heading, b.heading, direction)
    dx, dy = b.place[0] - a.place[0], b.place[1] - a.place[1]
    if dx and dy:
        raise IllegalMove(f"plan moves diagonally from {a} to {b}")
    travel = {(0, -1): 0, (1, 0): 90, (0, 1): 180, (-1, 0): 270}[(dx // abs(dx or 1), dy // abs(dy or 1))]
    return turns(a.heading, travel) + ["forward"] * (abs(dx) + abs(dy)) + turns(travel, b.heading)


@dataclass
class Execution:
    final: Pose
    actions: list[dict] = field(default_factory=list)
    declared: bool = False
    error: str | None = None


def execute(m: Map, plan: Plan, start: Pose) -> Execution:
    sim = Simulator(m, start)
    out = Execution(final=start)

    def run(actions, step: StepPlan, implicit: str | None):
        for act in actions:
            frm = sim.pose
            sim.do(act)
            out.actions.append({"action": act, "from": [frm.place[0], frm.place[1], frm.heading],
                                "implicit": implicit, "sentence": step.sentence,
                                "step": step.term})

    try:
        for step in plan.steps:
            if sim.pose != step.begin:
                raise IllegalMove(f"step {step.term} begins at {step.begin}, follower is at {sim.pose}")
            run(moves(step.begin, step.mid), step, step.inferred)
            direction = step.direction if step.kind == "turn" else None
            run(moves(step.mid, step.end, direction), step, None)
            if step.kind == "verify":
                run(["verify"], step, None)
            elif step.kind == "declare":
                run(["declare"], step, None)
            if sim.pose != step.end:
                raise IllegalMove(f"step {step.term} should end at {step.end}, ended at {sim.pose}")
    except IllegalMove as exc:
        out.error = f"illegal plan: {exc}"
    out.final = sim.pose
    out.declared = sim.declared
    return out
