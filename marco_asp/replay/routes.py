"""What a route picture draws, read and checked before any drawing: routes
(:class:`Trace`, parsed from the command line's ``x,y,h;...`` or SAIL's
``[(x, y, h), ...]``), notes on them (:class:`Mark`), and the legs no segment joins
(a walk through a wall, drawn and listed as an error).
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass, field

from ..errors import MarcoError
from ..io.limits import trim
from ..world.maps import HEADINGS, Map
from .svg import MARK_COLORS, ROLE_COLORS, TRACE_PALETTE, UNKNOWN_HEADING


@dataclass
class Trace:
    """A route to draw: poses (x, y, heading), heading -1 when unknown."""

    poses: list[tuple[int, int, int]] = field(default_factory=list)
    label: str = ""
    color: str = "#d62728"
    #: "gold", "follower" or "" (another route); the legend groups by it
    role: str = ""
    #: dash pattern, to tell apart several traces of one role ("6 4")
    dash: str = ""


@dataclass
class Mark:
    """A note on a route: a tag reading ``text`` beside the first of ``places``; with
    two places or more, also the leg through them drawn as a halo under the routes (the
    walk of an implicit travel).  ``kind`` is a key of MARK_COLORS; ``title`` the
    tooltip (the whole note, where ``text`` is its short form)."""

    places: list[tuple[int, int]]
    text: str
    kind: str = "implicit"
    title: str = ""
    #: what the note is about, kept as a data attribute for pages and tests
    #: (``data-module="implicit_turn"``)
    data: dict[str, str] = field(default_factory=dict)


def role_trace(poses, role: str, label: str = "", dash: str = "") -> Trace:
    """A trace in its role's colour (gold or follower)."""
    return Trace(
        poses=list(poses), label=label or role, color=ROLE_COLORS[role], role=role, dash=dash
    )


def illegal_moves(m: Map, t: Trace) -> list[tuple[int, tuple[int, int], tuple[int, int]]]:
    """(pose index, from place, to place) for each leg of ``t`` between two different
    places that no segment joins: a walk through a wall, never a legal move."""
    out = []
    for i in range(1, len(t.poses)):
        a, b = tuple(t.poses[i - 1][:2]), tuple(t.poses[i][:2])
        if a != b and m.segment(a, b) is None:
            out.append((i, a, b))
    return out


def illegal_move_lines(m: Map, traces: Sequence[Trace]) -> list[str]:
    """One line per illegal move of ``traces``: what the picture lists as errors."""
    return [
        f"illegal move in {t.label or f'trace {n}'}: pose {i}, {a[0]},{a[1]} -> {b[0]},{b[1]}"
        f" (no segment joins them)"
        for n, t in enumerate(traces, 1)
        for i, a, b in illegal_moves(m, t)
    ]


# -- parsing traces given on the command line ---------------------------------------

_TUPLE = re.compile(r"\(\s*(-?\d+)\s*,\s*(-?\d+)\s*(?:,\s*(-?\d+)\s*)?\)")


def parse_trace(text: str, where: str = "trace", color: str = TRACE_PALETTE[0]) -> Trace:
    """``"x,y,h;x,y,h;..."`` (heading optional) or SAIL's ``"[(x, y, h), ...]"`` -> Trace.

    An optional ``"label:"`` prefix names the trace.  ``where`` names the source in
    errors (``--trace 2``, ``routes.txt:3``).
    """
    label, body = "", text.strip()
    if ":" in body:
        label, body = (s.strip() for s in body.split(":", 1))
    if "(" in body:
        found = _TUPLE.findall(body)
        if not found or _TUPLE.sub("", body).strip("[] ,\t") != "":
            raise MarcoError(
                f"{where}: cannot read poses in {trim(text.strip())} (want [(x, y, heading), ...])"
            )
        items = [[a, b] + ([c] if c else []) for a, b, c in found]
    else:
        items = [[v.strip() for v in part.split(",")] for part in body.split(";") if part.strip()]
    poses = []
    for i, parts in enumerate(items, 1):
        try:
            if len(parts) not in (2, 3):
                raise ValueError
            x, y = int(parts[0]), int(parts[1])
            h = int(parts[2]) if len(parts) == 3 else UNKNOWN_HEADING
        except ValueError:
            raise MarcoError(
                f"{where}: pose {i} {trim(','.join(parts))}: want x,y or x,y,heading"
            ) from None
        if h not in HEADINGS and h != UNKNOWN_HEADING:
            raise MarcoError(
                f"{where}: pose {i} {trim(','.join(parts))}: heading {h} is not one of"
                f" {', '.join(map(str, HEADINGS))} (or -1 for unknown)"
            )
        poses.append((x, y, h))
    if not poses:
        raise MarcoError(f"{where}: no poses")
    return Trace(poses=poses, label=label, color=color)


# -- checks before drawing ------------------------------------------------------------


def check_mark(m: Map, mark: Mark) -> None:
    if mark.kind not in MARK_COLORS:
        raise MarcoError(
            f"mark {trim(mark.text)}: kind {trim(mark.kind)} is not one of {', '.join(MARK_COLORS)}"
        )
    if not mark.places:
        raise MarcoError(f"mark {trim(mark.text)}: no place")
    for x, y in mark.places:
        if (x, y) not in m.places:
            raise MarcoError(f"mark {trim(mark.text)}: no place {x},{y} on map {m.name}")


def check_trace(m: Map, t: Trace, number: int) -> None:
    name = t.label or f"trace {number}"
    for i, pose in enumerate(t.poses, 1):
        if len(pose) != 3:
            raise MarcoError(f"{name}: pose {i} {pose!r}: want (x, y, heading)")
        x, y, h = pose
        if (x, y) not in m.places:
            raise MarcoError(f"{name}: pose {i} ({x}, {y}, {h}): no place {x},{y} on map {m.name}")
        if h not in HEADINGS and h != UNKNOWN_HEADING:
            raise MarcoError(
                f"{name}: pose {i} ({x}, {y}, {h}): heading {h} is not one of"
                f" {', '.join(map(str, HEADINGS))} (or -1)"
            )
