"""A follower run as the result cache stores it, and the schema it must meet to be read back.

A cache entry is a file anybody who can write the cache folder may have changed: a
string where a number belongs, a list ten thousand deep, a pose off every map.  So
:func:`outcome_from_dict` checks the whole entry against :data:`OUTCOME` (every key,
its type and range) and gives a ValueError for anything else; the cache counts that
as a miss and the run's result replaces the entry.  What is checked is exactly what
:func:`outcome_to_dict` writes (from the asp follower's ``carry_out``); a change to
that is a change to the follower's code, which is part of every cache key, so old
entries are never read by a follower that writes a different shape.
"""

from __future__ import annotations

import math

from ..io.limits import MAX_COORDINATE
from ..world.maps import HEADINGS
from ..world.simulator import Pose
from .interface import Outcome

#: most actions (and plan lines, checks ...) an entry may list: far more than a
#: 10,000-word text makes
MAX_ITEMS = 1_000_000


def _int(lo=None, hi=None):
    def check(v) -> bool:
        return (
            isinstance(v, int)
            and not isinstance(v, bool)
            and (lo is None or v >= lo)
            and (hi is None or v <= hi)
        )

    return check


def _number(v) -> bool:
    return (
        isinstance(v, (int, float))
        and not isinstance(v, bool)
        and math.isfinite(v)
        and 0 <= v < 1e12
    )


def _text(v) -> bool:
    return isinstance(v, str)


def _flag(v) -> bool:
    return isinstance(v, bool)


def _optional(check):
    return lambda v: v is None or check(v)


def _list(check):
    return lambda v: isinstance(v, list) and len(v) <= MAX_ITEMS and all(check(x) for x in v)


def _record(fields: dict, optional: dict | None = None):
    """A dict with exactly the keys of ``fields`` (and maybe those of ``optional``),
    each value passing its check."""
    optional = optional or {}

    def check(v) -> bool:
        if not isinstance(v, dict) or not set(fields) <= set(v) <= set(fields) | set(optional):
            return False
        return all(({**fields, **optional})[k](x) for k, x in v.items())

    return check


_coordinate = _int(-MAX_COORDINATE, MAX_COORDINATE)


def _pose(v) -> bool:
    return (
        isinstance(v, list)
        and len(v) == 3
        and _coordinate(v[0])
        and _coordinate(v[1])
        and _int()(v[2])
        and (v[2] in HEADINGS or v[2] == -1)
    )


ACTION = _record(
    {
        "action": _text,
        "from": _pose,
        "implicit": _optional(_text),
        "sentence": _optional(_int(0)),
        "step": _optional(_text),
    }
)
DETAILS = _record(
    {
        "facts": _text,
        "status": _text,
        "plan": _list(_text),
        "skipped": _list(_text),
        "unmet": _list(_text),
        "inferred": _list(_text),
        "warnings": _list(_text),
        "cost": _list(_int()),
        "chosen": lambda v: isinstance(v, dict) and all(_int()(x) for x in v.values()),
        "ground_ms": _number,
        "solve_ms": _number,
        "stopped": _flag,
        "optimal_plans": _int(0),
        "ties_complete": _flag,
    },
    optional={
        "replay_ms": _number,
        "parse_ms": _number,
        "batch": _int(1),
        "verified": _list(_record({"step": _text, "pose": _text, "holds": _flag})),
    },
)
#: the schema of a stored run
OUTCOME = _record(
    {
        "final": lambda v: _pose(v) and v[2] in HEADINGS,
        "actions": _list(ACTION),
        "declared": _flag,
        "error": _optional(_text),
        "details": DETAILS,
    }
)


def outcome_to_dict(o: Outcome) -> dict:
    return {
        "final": [o.final.place[0], o.final.place[1], o.final.heading],
        "actions": o.actions,
        "declared": o.declared,
        "error": o.error,
        "details": o.details,
    }


def outcome_from_dict(d) -> Outcome:
    """The Outcome stored by :func:`outcome_to_dict`; ValueError when ``d`` is not one
    (a cache entry rewritten, truncated, from another version, or planted)."""
    if not OUTCOME(d):
        raise ValueError("not a stored outcome")
    x, y, h = d["final"]
    return Outcome(
        final=Pose((x, y), h),
        actions=d["actions"],
        declared=d["declared"],
        error=d["error"],
        details=d["details"],
    )
