"""Which plan is followed when several are equally good: a canonical order over plans.

clingo returns one of a program's optimal models, and which one depends on the ground
program's atom numbering: on the order runs come in, on batching, on the worker
process, on any edit of any rule file.  So the planner enumerates every optimal plan
(the optimal models projected on the shown atoms) and takes the first in an order that
depends only on the plans themselves.  Any way of running a text, and any rule file
that keeps the set of optimal plans, then follows the same plan.

The order, most significant first:

1. **the walk**: the poses the plan passes through, step by step (each step's pose
   after its implicit phase, then after the step itself), each compared with the pose
   before it from the follower's point of view, the least change of course first:
   where the move goes (staying put, then on ahead, then to the right, to the left,
   back; then the diagonals of a move of several legs), a nearer place before a
   farther one, and the heading it ends with (unchanged, then turned right, turned
   left, turned round).  Right before left is the maze walker's right-hand rule: a
   convention, so that the choice is the same everywhere;
2. **the rest of the plan**: the readings chosen, what each step inferred, its unmet
   conditions and penalties, compared as the sorted text of the plan's atoms (a total
   order, so two different plans never tie).

Nothing here reads the map or the ground program.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

import clingo

from ..world.simulator import Pose

#: the unit step ahead for each heading (maps.py: 0 moves to y-1, 90 to x+1, ...)
_AHEAD = {0: (0, -1), 90: (1, 0), 180: (0, 1), 270: (-1, 0)}
#: where a move goes, seen from the pose it starts at: (sign ahead, sign to the right)
_WHERE = {
    (0, 0): 0,
    (1, 0): 1,
    (0, 1): 2,
    (0, -1): 3,
    (-1, 0): 4,
    (1, 1): 5,
    (1, -1): 6,
    (-1, 1): 7,
    (-1, -1): 8,
}
#: the heading a move ends with, turned from the heading it started with
_TURN = {0: 0, 90: 1, 270: 2, 180: 3}


def _sign(v: int) -> int:
    return (v > 0) - (v < 0)


def move_key(a: Pose, b: Pose) -> tuple[int, int, int, int]:
    """The move from ``a`` to ``b`` seen from ``a``: (where it goes, how far in legs,
    how far ahead, how the heading turned).  Given ``a``, different ``b`` have
    different keys."""
    dx, dy = b.place[0] - a.place[0], b.place[1] - a.place[1]
    fx, fy = _AHEAD[a.heading]
    rx, ry = _AHEAD[(a.heading + 90) % 360]
    ahead, right = dx * fx + dy * fy, dx * rx + dy * ry
    return (
        _WHERE[(_sign(ahead), _sign(right))],
        abs(ahead) + abs(right),
        abs(ahead),
        _TURN[(b.heading - a.heading) % 360],
    )


def walk_key(start: Pose, poses: Iterable[Pose]) -> tuple:
    """The walk through ``poses`` from ``start``, each move seen from the pose before."""
    keys, here = [], start
    for pose in poses:
        keys.append(move_key(here, pose))
        here = pose
    return tuple(keys)


def plan_key(start: Pose, walk: Iterable[Pose], symbols: Sequence[clingo.Symbol]) -> tuple:
    """A plan's place in the canonical order: its walk from ``start`` (the poses after
    each phase, in step order), then the sorted text of its atoms ``symbols``."""
    return walk_key(start, walk), tuple(sorted(str(sym) for sym in symbols))
