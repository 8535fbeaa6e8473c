"""Baseline followers: ``stay`` (does nothing) and ``gold`` (replays the gold path).

``stay`` gives the floor of the scores (how often the start already is the target);
``gold`` checks that the corpus's gold paths are legal on the maps, and so that the
harness and the simulator agree with the corpus.  ``gold`` is the only follower that
reads :attr:`Instruction.path`.
"""

from __future__ import annotations

from ..errors import IllegalMove
from ..world.simulator import Pose, Simulator, actions_between
from .interface import Outcome, Task, TaskFollower, action_record


class StayFollower(TaskFollower):
    name = "stay"

    def follow(self, task: Task) -> Outcome:
        return Outcome(final=task.start)


class GoldFollower(TaskFollower):
    name = "gold"

    def follow(self, task: Task) -> Outcome:
        sim = Simulator(task.map, task.start)
        actions: list[dict] = []
        path = task.instruction.path
        # The run starts at the harness's start pose.  Its heading fixes an unknown
        # first heading (-1): gold then turns from it to the path's next heading.  A
        # known first heading (Oracle traces) that differs from the run's (the protocol
        # runs all four) is turned to first, as the path's own first step.
        first = path[0]
        if (first[0], first[1]) != task.start.place:
            return Outcome(
                final=sim.pose,
                error=f"gold path starts at {first[:2]}, not at the run's start {task.start.place}",
                error_kind="illegal",
            )
        begin = 1 if first[2] == -1 else 0
        for i, (x, y, h) in enumerate(path[begin:], begin):
            nxt = Pose((x, y), h)
            moves = actions_between(task.map, sim.pose, nxt)
            if moves is None:
                # the corpus has a few poses that are not one action apart (e.g. L
                # path 807 moves north while its heading says east): stop and say so
                # rather than invent moves
                prev = path[i - 1] if i else _pose_tuple(task.start)
                return Outcome(
                    final=sim.pose,
                    actions=actions,
                    error=f"gold path step {i}: {tuple(prev)} -> {(x, y, h)} "
                    f"is not a legal action from {sim.pose}",
                    error_kind="illegal",
                )
            for move in moves:
                actions.append(action_record(move, sim.pose))
                try:
                    sim.do(move)
                except IllegalMove as exc:  # pragma: no cover - actions_between checks
                    return Outcome(
                        final=sim.pose, actions=actions, error=str(exc), error_kind="illegal"
                    )
        return Outcome(final=sim.pose, actions=actions)


def _pose_tuple(pose: Pose) -> tuple[int, int, int]:
    return (pose.place[0], pose.place[1], pose.heading)
