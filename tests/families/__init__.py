"""Paraphrase families: one meaning written at least five ways, one final pose.

Each family is invented text (never taken from the corpus), checked on a small drawn map
and on one of the development maps (tests/test_paraphrase_families.py): every member
must end where the family says, at the place and, where the meaning fixes it, the
heading.  A member that fails is a reading to repair, not a member to delete.

The families are grouped by what they exercise, a module each (goals, regions, generic
things, routes); ``ALL`` collects them.  docs/families.md tables them with the rule
modules and lexicon entries that serve each.
"""

from __future__ import annotations

from dataclasses import dataclass

Pose3 = tuple[int, int, int]


@dataclass(frozen=True)
class Where:
    """A map to follow the members on: ``map`` (a drawn map of tests/asp_maps.py or
    tests/families/maps.py, or the development map ``grid`` / ``l``), the start pose
    and the end every member reaches: (x, y) or (x, y, heading)."""

    map: str
    start: Pose3
    end: tuple[int, ...]
    members: tuple[str, ...]


@dataclass(frozen=True)
class Family:
    name: str
    #: what the family means, in words
    meaning: str
    drawn: Where
    development: Where
    #: the rule modules and lexicon entries that serve it (docs/families.md)
    serves: str


def _collect() -> list[Family]:
    """The FAMILIES of every module of this package but maps.py, modules by name."""
    import importlib
    import pkgutil

    out: list[Family] = []
    for info in sorted(pkgutil.iter_modules(__path__), key=lambda i: i.name):
        if info.name != "maps":
            out.extend(importlib.import_module(f"{__name__}.{info.name}").FAMILIES)
    return out


ALL: list[Family] = _collect()
