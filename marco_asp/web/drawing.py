"""A follow result (the plain dict of :mod:`.follow_adapter`) drawn on its map.

The walk is the follower's trace of :mod:`marco_asp.render` (the poses its actions
start from, then the final pose); each note of the plan becomes a :class:`Mark`: a tag
naming the module that inferred an implicit action (and a halo along the legs that
action walked: the executor marks each action with its step), an unmet condition, a
relaxed or a skipped step.  Without a route the map is drawn with the start alone, so
that a place can be picked on it.
"""

from __future__ import annotations

from ..replay.render import UNKNOWN_HEADING, Mark, render_svg, role_trace
from ..world.maps import HEADINGS, Map


def inline(svg: str) -> str:
    """An SVG document as an element inside HTML (no XML declaration)."""
    return svg.split("?>", 1)[1].lstrip() if svg.startswith("<?xml") else svg


def walk(result: dict) -> list[tuple[int, int, int]]:
    """The poses of the walk: each action's start pose, then the final pose."""
    if not result.get("route"):
        return []
    return [tuple(a["from"]) for a in result["actions"]] + [tuple(result["final"])]


def implicit_leg(result: dict, step: str) -> list[tuple[int, int]]:
    """The places the implicit actions of ``step`` walk through (one place for a turn in
    place): where each starts, then where the last one ends."""
    poses = walk(result)
    mine = [
        i
        for i, a in enumerate(result.get("actions", []))
        if a.get("step") == step and a.get("implicit")
    ]
    if not mine:
        return []
    return _dedup(
        [(poses[i][0], poses[i][1]) for i in mine]
        + [(poses[mine[-1] + 1][0], poses[mine[-1] + 1][1])]
    )


def note_marks(result: dict) -> list[Mark]:
    """A mark per note: a tag (an implicit action's also a halo along the legs it walks),
    naming the module that inferred it, the unmet condition, or the relaxed or skipped
    step."""
    marks = []
    for n in result.get("notes", []):
        places = [(n["place"][0], n["place"][1])]
        data: dict[str, str] = {}
        if n["kind"] == "implicit":
            places = implicit_leg(result, n["step"]) or places
            data = {"module": n["what"]}
        marks.append(
            Mark(places=places, text=n["what"], kind=n["kind"], title=n["text"], data=data)
        )
    return marks


def route_svg(m: Map, result: dict, title: str = "") -> str:
    """The result on its map, as an inline SVG element."""
    poses = walk(result)
    head = title or f"map {m.name}"
    if poses:
        x, y, h = result["final"]
        head += f": ends at ({x}, {y}, {h})"
        svg = render_svg(
            m, [role_trace(poses, "follower", label="route")], title=head, marks=note_marks(result)
        )
        return inline(svg)
    return map_svg(m, result["start"], result.get("chosen_heading"), head)


def map_svg(m: Map, start=None, heading: int | None = None, title: str = "") -> str:
    """The map alone (the start marked if given), to pick a start on."""
    starts = (
        [tuple(start) + (heading if heading in HEADINGS else UNKNOWN_HEADING,)] if start else None
    )
    return inline(render_svg(m, [], title=title or f"map {m.name}", starts=starts))


def _dedup(places: list[tuple[int, int]]) -> list[tuple[int, int]]:
    """``places`` without a place repeated next to itself (a turn on the way)."""
    out: list[tuple[int, int]] = []
    for p in places:
        if not out or out[-1] != p:
            out.append(p)
    return out
