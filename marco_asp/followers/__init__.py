"""The followers interface: a :class:`Task` in, an :class:`Outcome` out.

A follower is built once per worker from its name and command-line options
(:func:`get_follower`) and then asked to :meth:`Follower.follow` many tasks.  Only the
``gold`` follower may read the instruction's gold path; every other follower works
from the text, the map and its own perception.
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass, field

from ..world.corpus import Instruction
from ..errors import MarcoError
from ..world.maps import Map
from ..world.simulator import Pose

FOLLOWER_NAMES = ("stay", "gold", "asp")

#: name -> "module:Class"; modules are imported only when the follower is asked for,
#: so that the ASP follower's heavy imports (clingo, nltk) stay out of the others.
_REGISTRY = {
    "stay": "marco_asp.followers.basic:StayFollower",
    "gold": "marco_asp.followers.basic:GoldFollower",
    "asp": "marco_asp.followers.asp:AspFollower",
}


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


class Follower:
    name = "base"

    def __init__(self, **options):
        # unknown options are ignored so that one command line serves every follower
        self.options = options

    def follow(self, task: Task) -> Outcome:  # pragma: no cover - interface
        raise NotImplementedError

    #: whether :meth:`follow_many` does more than follow each task in turn (then the
    #: evaluation hands it groups of runs and shares out the group's time)
    batches = False

    def follow_many(self, tasks: list[Task]) -> list:
        """An Outcome, or the exception that ended it, for each of ``tasks``: one broken
        task must not end the others."""
        out = []
        for task in tasks:
            try:
                out.append(self.follow(task))
            except Exception as exc:  # noqa: BLE001 - the caller records it per task
                out.append(exc)
        return out

    def prepare(self, maps) -> None:
        """Check everything that would make every run fail (rules, options, the world on
        each map) once, before the first run: MarcoError in one line if something does."""


def action_record(action: str, pose: Pose, implicit: str | None = None,
                  sentence: int | None = None) -> dict:
    """One entry of :attr:`Outcome.actions`."""
    return {"action": action, "from": [pose.place[0], pose.place[1], pose.heading],
            "implicit": implicit, "sentence": sentence}


def get_follower(name: str, **options) -> Follower:
    target = _REGISTRY.get(name)
    if target is None:
        raise MarcoError(f"unknown follower '{name}' (known: {', '.join(FOLLOWER_NAMES)})")
    module_name, class_name = target.split(":")
    try:
        module = importlib.import_module(module_name)
    except ModuleNotFoundError as exc:
        if exc.name != module_name:
            raise  # a real missing dependency inside the module: show it
        raise MarcoError(f"follower '{name}' is not available") from None
    cls = getattr(module, class_name, None)
    if cls is None:
        raise MarcoError(f"follower '{name}' is not available ({module_name} has no {class_name})")
    return cls(**options)
