"""A follow result (the plain dict of :mod:`.follow_adapter`) drawn on its map.

The walk is the follower's trace of :mod:`marco_asp.render` (the poses its actions
start from, then the final pose); each note of the plan becomes a :class:`Mark`: a tag
naming the module that inferred an implicit action (and a halo along the legs that
action walked), an unmet condition, a relaxed or a skipped step.  Without a route the
map is drawn with the start alone, so that a place can be picked on it.
"""

from __future__ import annotations

from ..maps import HEADINGS, Map
from ..render import UNKNOWN_HEADING, Mark, render_svg, role_trace


def inline(svg: str) -> str:
    """An SVG document as an element inside HTML (no XML declaration)."""
    return svg.split("?>", 1)[1].lstrip() if svg.startswith("<?xml") else svg


def walk(result: dict) -> list[tuple[int, int, int]]:
    """The poses of the walk: each action's start pose, then the final pose."""
    if not result.get("route"):
        return []
    return [tuple(a["from"]) for a in result["actions"]] + [tuple(result["final"])]


def implicit_legs(result: dict) -> list[Mark]:
    """One halo per run of consecutive implicit actions that moves: the places it walks
    through, tagged with the module that inferred it (turns in place draw no leg)."""
    poses = walk(result)
    legs: list[Mark] = []
    run: list[tuple[int, int, int]] = []
    label = None

    def close():
        places = [tuple(p[:2]) for p in run]
        if label and len(set(places)) > 1:
            legs.append(Mark(places=_dedup(places), text=label, kind="implicit",
                             title=f"walked by {label}", data={"module": label}))

    for i, action in enumerate(result.get("actions", [])):
        mark = action.get("implicit")
        if mark != label:
            close()
            run, label = [], mark
        if mark:
            run = run or [poses[i]]
            run.append(poses[i + 1])
    close()
    return legs


def note_marks(result: dict) -> list[Mark]:
    """A tag per note (implicit action, unmet condition, relaxed or skipped step)."""
    return [Mark(places=[tuple(n["place"])], text=n["what"], kind=n["kind"], title=n["text"],
                 data={"module": n["what"]} if n["kind"] == "implicit" else {})
            for n in result.get("notes", [])]


def route_svg(m: Map, result: dict, title: str = "") -> str:
    """The result on its map, as an inline SVG element."""
    poses = walk(result)
    head = title or f"map {m.name}"
    if poses:
        x, y, h = result["final"]
        head += f": ends at ({x}, {y}, {h})"
        svg = render_svg(m, [role_trace(poses, "follower", label="route")], title=head,
                         marks=implicit_legs(result) + note_marks(result))
        return inline(svg)
    return map_svg(m, result["start"], result.get("chosen_heading"), head)


def map_svg(m: Map, start=None, heading: int | None = None, title: str = "") -> str:
    """The map alone (the start marked if given), to pick a start on."""
    starts = [tuple(start) + (heading if heading in HEADINGS else UNKNOWN_HEADING,)] \
        if start else None
    return inline(render_svg(m, [], title=title or f"map {m.name}", starts=starts))


def _dedup(places: list[tuple[int, int]]) -> list[tuple[int, int]]:
    """``places`` without a place repeated next to itself (a turn on the way)."""
    out: list[tuple[int, int]] = []
    for p in places:
        if not out or out[-1] != p:
            out.append(p)
    return out
