"""The Python API: follow a route instruction in one call.

>>> import marco_asp
>>> o = marco_asp.follow("Go down the blue hall to the lamp and turn left.", "demo", 1)
>>> print(o.final)
(3, 0, 180)

:func:`follow` reads the text with the rule grammar, plans with the full rules and
replays the plan on the map, as ``marco-asp follow`` does; :class:`Follower` keeps one
map's planner for many texts; both take the follower's options by name (those of
:class:`~marco_asp.followers.config.FollowerConfig`: ``variant``, ``without``,
``rules``, ``mode``, ``time_limit``, ``front_end``, ``crf_model``, ``clingo_args``).
Results are not cached: each call follows its text.  Bad input (an unknown map, place,
heading or option) is a :class:`~marco_asp.errors.MarcoError` naming it.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from .errors import MarcoError
from .followers.asp import AspFollower
from .followers.config import FollowerConfig
from .followers.interface import Outcome
from .world.maps import HEADINGS, Map
from .world.maps import load_map as load_map_file
from .world.simulator import Pose

__all__ = ["Follower", "FollowerConfig", "Map", "Outcome", "Pose", "follow", "load_map"]

#: a place on a map: a named position (4), or (x, y)
PlaceSpec = int | str | Sequence[int]


def load_map(map: str | Path | Map) -> Map:
    """A map: a loaded :class:`~marco_asp.world.maps.Map` as it is, a shipped map's name
    (``"demo"``), or a map file (the project's ``.yaml`` or SAIL's ``.xml``)."""
    if isinstance(map, Map):
        return map
    return load_map_file(map)


class Follower:
    """Follows route instructions on one map, keeping its planner (the map's static
    world, grounded once, and recent groundings) from one text to the next.

    >>> from marco_asp import Follower
    >>> demo = Follower("demo")
    >>> o = demo.follow("Go down the blue hall to the lamp and turn left.", 1, heading=270,
    ...                 target=4)
    >>> o.success, [a["action"] for a in o.actions]
    (True, ['forward', 'forward', 'forward', 'forward', 'left'])
    """

    def __init__(self, map: str | Path | Map, **config):
        self.map = load_map(map)
        self.config = FollowerConfig.from_options(config)
        self._follower = AspFollower(self.config)
        # the rule files are read and the static world grounded now: a broken rule file
        # or an unsatisfiable world is an error here, not at the first text
        self._follower.planner(self.map)

    def follow(
        self,
        text: str,
        start: PlaceSpec,
        heading: int | None = None,
        target: PlaceSpec | None = None,
    ) -> Outcome:
        """Follow ``text`` from ``start`` (a named position, or a place (x, y)) facing
        ``heading`` (0, 90, 180 or 270); with ``heading`` None the follower looks around
        and starts facing the way that fits the text best, as ``marco-asp follow`` does.
        With a ``target`` (a named position, a place (x, y), or a pose (x, y, heading)),
        :attr:`Outcome.success` says whether the follower ended there."""
        if heading is not None and heading not in HEADINGS:
            raise MarcoError(
                f"heading {heading!r}: want one of {', '.join(map(str, HEADINGS))}"
                " or None (unknown)"
            )
        place = self.place(start)
        parsed = self._follower.parse(text)
        outcome = self._follower.follow_from(self.map, parsed, place, heading)
        if target is not None:
            outcome.success = self.reached(outcome.final, target)
        return outcome

    def place(self, spec: PlaceSpec) -> tuple[int, int]:
        """The place ``spec`` names on this map: a named position (4 or "4"), or a place
        ((3, 5) or "3,5"); MarcoError if the map has no such position or place."""
        if isinstance(spec, str):
            return self.map.resolve_place(spec)
        if isinstance(spec, int) and not isinstance(spec, bool):
            return self.map.resolve_place(str(spec))
        if (
            isinstance(spec, Sequence)
            and len(spec) == 2
            and all(isinstance(v, int) and not isinstance(v, bool) for v in spec)
        ):
            return self.map.resolve_place(f"{spec[0]},{spec[1]}")
        raise MarcoError(f"{spec!r}: want a named position (4) or a place (x, y)")

    def reached(self, final: Pose, target: PlaceSpec) -> bool:
        """Whether ``final`` is at ``target``: a named position or a place (the place
        counts), or a pose (x, y, heading) (the heading counts too)."""
        if isinstance(target, Sequence) and not isinstance(target, str) and len(target) == 3:
            x, y, h = target
            return final.place == self.place((x, y)) and final.heading == h
        return final.place == self.place(target)


def follow(
    text: str,
    map: str | Path | Map,
    start: PlaceSpec,
    heading: int | None = None,
    target: PlaceSpec | None = None,
    **config,
) -> Outcome:
    """Follow the route instruction ``text`` on ``map`` (a map file, a shipped map's name
    such as ``"demo"``, or a loaded Map) from ``start`` (a named position, or a place
    (x, y)); ``heading`` None: the heading that fits the text best.  ``config``: the
    follower's options by name.  See :meth:`Follower.follow`."""
    return Follower(map, **config).follow(text, start, heading, target)
