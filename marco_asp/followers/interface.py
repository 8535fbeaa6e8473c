"""The follower interface: a :class:`Task` in, an :class:`Outcome` out.

A follower is built once per worker from its name and a :class:`FollowerConfig`
(:func:`marco_asp.followers.registry.get_follower`) and then asked to
:meth:`TaskFollower.follow` many tasks.  Only the ``gold`` follower may read the
instruction's gold path; every other follower works from the text, the map and its own
perception.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ..solving.plan import Plan, StepPlan
from ..world.corpus import Instruction
from ..world.maps import Map
from ..world.simulator import Pose
from .config import OPTIONS, FollowerConfig


@dataclass
class Task:
    instruction: Instruction
    map: Map
    #: the start pose of this run (the harness fixes the heading)
    start: Pose


#: the kinds of error a run can end with, carried with it as data (``Outcome.error_kind``,
#: a run's ``error_kind`` in evaluate's JSON), so that no report reads message text
ERROR_KINDS = {
    "no_plan": "the solver found no plan (unsatisfiable or timed out)",
    "illegal": "the plan tried a move the simulator refused (e.g. into a wall)",
    "mismatch": "planner and simulator disagree on what a Verify step sees",
    "crash": "the follower failed with an error",
}


@dataclass
class Outcome:
    """How a run ended: where the follower stands, what it did, and (from the ``asp``
    follower) the plan it carried out."""

    final: Pose
    #: each {"action", "from": [x, y, h], "implicit": None | str, "sentence": int | None}
    actions: list[dict] = field(default_factory=list)
    declared: bool = False
    #: e.g. "no plan: ..."; the run still counts (as a failure unless at the target)
    error: str | None = None
    #: JSON-serialisable extras kept in the JSON report
    details: dict = field(default_factory=dict)
    #: with an error: which of ERROR_KINDS it is
    error_kind: str | None = None
    #: the pose the run started from (where the heading was unknown: the one chosen)
    start: Pose | None = None
    #: the plan carried out (None: no planner, or a result read back from the cache)
    plan: Plan | None = None
    #: the plan's cost by level name, most important first ("penalty", "distance", ...)
    cost_by_level: dict[str, int] = field(default_factory=dict)
    #: whether the run reached the target it was given (None: no target was given)
    success: bool | None = None

    def to_json(self) -> dict:
        """The outcome as JSON: start and final pose ([x, y, heading]), success, the goal
        declared, the error, the actions, the Verify checks and the plan
        (:func:`plan_json`)."""
        return {
            "start": pose_json(self.start) if self.start is not None else None,
            "final": pose_json(self.final),
            "success": self.success,
            "declared": self.declared,
            "error": self.error,
            "error_kind": self.error_kind,
            "actions": self.actions,
            "verified": self.details.get("verified"),
            "plan": plan_json(self.plan, self.cost_by_level) if self.plan is not None else None,
        }


def pose_json(pose: Pose) -> list[int]:
    """A pose as JSON: [x, y, heading]."""
    return [pose.place[0], pose.place[1], pose.heading]


def plan_json(plan: Plan, cost_by_level: dict[str, int] | None = None) -> dict:
    """A plan as JSON (``follow --json``, :meth:`Outcome.to_json`): its status, cost (by
    level name where known), the number of equally good plans and the steps."""
    if not plan.ok:
        return {"status": plan.status, "reason": plan.reason}
    return {
        "status": plan.status,
        "cost": plan.cost,
        "cost_by_level": dict(cost_by_level or {}),
        "optimal_plans": plan.optimal_plans,
        "ties_complete": plan.ties_complete,
        "steps": [step_json(st) for st in plan.steps],
    }


def step_json(st: StepPlan) -> dict:
    """One step of a plan as JSON: its term, sentence, reading, kind and direction, the
    poses it begins at, reaches after its implicit phase and ends at, and its flags."""
    return {
        "step": st.term,
        "sentence": st.sentence,
        "reading": st.reading,
        "kind": st.kind,
        "direction": st.direction,
        "begin": pose_json(st.begin),
        "after_implicit": pose_json(st.mid),
        "end": pose_json(st.end),
        "inferred": st.inferred,
        "skipped": st.skipped,
        "relaxed": st.relaxed,
        "unmet": list(st.unmet),
    }


class TaskFollower:
    """The follower interface: built once (per worker) with a :class:`FollowerConfig`,
    then asked to :meth:`follow` many tasks.  (Named so that the Python API's
    ``marco_asp.Follower``, a follower of one map, is not mistaken for it.)"""

    name = "base"

    def __init__(self, config: FollowerConfig | None = None, **options):
        # options by name: unknown ones are ignored, so that one set of options serves
        # every follower
        config = config or FollowerConfig()
        self.config = config.replace(**{k: v for k, v in options.items() if k in OPTIONS})

    @property
    def options(self) -> dict:
        """The options that were given (the config's, by name)."""
        return self.config.options()

    def follow(self, task: Task) -> Outcome:  # pragma: no cover - interface
        raise NotImplementedError

    #: whether :meth:`follow_many` does more than follow each task in turn (then the
    #: evaluation hands it groups of runs and shares out the group's time)
    batches = False

    def follow_many(self, tasks: list[Task]) -> list[Outcome | Exception]:
        """An Outcome, or the exception that ended it, for each of ``tasks``: one broken
        task must not end the others."""
        out: list[Outcome | Exception] = []
        for task in tasks:
            try:
                out.append(self.follow(task))
            except Exception as exc:  # noqa: BLE001 - the caller records it per task
                out.append(exc)
        return out

    def prepare(self, maps, one_sentence: bool = True) -> None:
        """Check everything that would make every run fail (rules, options, the world on
        each map) once, before the first run: MarcoError in one line if something does.
        ``one_sentence``: whether one-sentence texts will come (what a follower makes
        ready for them alone can be left out when not)."""


def action_record(
    action: str, pose: Pose, implicit: str | None = None, sentence: int | None = None
) -> dict:
    """One entry of :attr:`Outcome.actions`."""
    return {
        "action": action,
        "from": [pose.place[0], pose.place[1], pose.heading],
        "implicit": implicit,
        "sentence": sentence,
    }
