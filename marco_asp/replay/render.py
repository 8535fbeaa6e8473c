"""Route pictures: a map with routes drawn on it, as plain SVG text (no dependencies).

The drawing keeps the map's own orientation: x grows to the right, y grows downwards,
so heading 0 (towards y-1) points up the page.  Segments are thick lines coloured by
floor; each segment's wall picture is a small lettered tag beside its middle (B
butterfly, F fish, T tower); objects are labelled diamonds at their places; named
positions are numbered discs.  Each trace is a polyline through the places it visits,
shifted a few pixels per trace so that routes sharing a hall stay apart, with a ring
at its first pose and an arrow (final heading known) or a square ring (unknown) at its
last; rings and arrows leave a named position under them readable.  Optional
:class:`Mark` notes say what happened along a route (an implicit action and the module
that inferred it, an unmet condition, a relaxed or skipped step): a tag beside a place,
and a leg walked by an implicit action drawn as a wide halo under the route.  Every
place dot carries ``data-place="x,y"``, so a page can tell which place was clicked.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass, field
from xml.sax.saxutils import escape, quoteattr

from ..errors import MarcoError
from ..io.limits import trim
from ..world.maps import FLOORS, HEADINGS, PICTURES, STEP, Map

#: floor -> line colour, chosen to resemble the SAIL environments' textures
FLOOR_COLORS = {
    "blue": "#3a6fd8",
    "brick": "#a0412d",
    "concrete": "#a8a8a8",
    "flower": "#e79ad6",
    "grass": "#4aa84a",
    "gravel": "#6b5e4f",
    "wood": "#c08a4e",
    "yellow": "#f1cf2f",
}
PICTURE_LETTERS = {"butterfly": "B", "fish": "F", "tower": "T"}
#: one colour per role in every picture (none is a floor colour)
ROLE_COLORS = {
    "gold": "#111111",  # the gold path (what the director meant)
    "follower": "#d62728",  # the follower's walk
    "start": "#1f9e89",  # the start pose and its heading(s)
    "target": "#8e44ad",  # the place the route should reach
    "error": "#ff1493",  # an illegal move (a leg no segment joins)
}
#: one colour per kind of note on a route (Mark.kind): tags and halos, none a floor colour
MARK_COLORS = {
    "implicit": "#e65100",  # an implicit action, tagged with the module that inferred it
    "unmet": "#ad1457",  # a condition of the step that did not hold
    "relaxed": "#5d4037",  # a travel that stopped elsewhere than it was told
    "skipped": "#616161",  # a step left out
}
#: colours for further traces that the caller did not colour (no role, no floor colour)
TRACE_PALETTE = ("#ff7f0e", "#1f3fbf", "#17becf", "#7f7f00", "#8c564b", "#bcbd22")
#: dash patterns telling apart several traces of one role (the first is solid)
DASHES = ("", "9 5", "3 4", "12 4 3 4")

CELL = 80  # pixels per grid step
MARGIN = 56  # around the map (room for axis labels and tags)
RIGHT = 90  # right of the map: room for object names at the east edge
TOP = 44  # room for the title
LEGEND_W = 215
UNKNOWN_HEADING = -1

assert set(FLOOR_COLORS) == set(FLOORS) and set(PICTURE_LETTERS) == set(PICTURES)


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


# -- drawing ------------------------------------------------------------------------


class _Canvas:
    """Grid coordinates -> pixels for one map."""

    def __init__(self, m: Map):
        xs = [p[0] for p in m.places]
        ys = [p[1] for p in m.places]
        self.x0, self.y0 = min(xs), min(ys)
        self.map_w = (max(xs) - self.x0) * CELL + MARGIN + RIGHT
        self.map_h = (max(ys) - self.y0) * CELL + 2 * MARGIN

    def px(self, x: float, y: float) -> tuple[float, float]:
        return (MARGIN + (x - self.x0) * CELL, TOP + MARGIN + (y - self.y0) * CELL)


def _f(v: float) -> str:
    """A compact coordinate: 12, 12.5 (not 12.000000)."""
    return f"{v:.1f}".rstrip("0").rstrip(".")


def _text(
    x: float,
    y: float,
    s: str,
    size: int = 11,
    anchor: str = "start",
    weight: str = "normal",
    fill: str = "#222",
) -> str:
    return (
        f'<text x="{_f(x)}" y="{_f(y)}" font-size="{size}" text-anchor="{anchor}"'
        f' font-weight="{weight}" fill="{fill}">{escape(s)}</text>'
    )


def _picture_tag(x: float, y: float, letter: str, name: str) -> str:
    return (
        f'<g class="picture"><title>{escape(name)}</title>'
        f'<rect x="{_f(x - 7)}" y="{_f(y - 7)}" width="14" height="14" rx="3"'
        f' fill="#fffdf2" stroke="#555" stroke-width="1"/>'
        + _text(x, y + 3.8, letter, size=10, anchor="middle", weight="bold", fill="#333")
        + "</g>"
    )


def _diamond(x: float, y: float, r: float = 5) -> str:
    pts = f"{_f(x)},{_f(y - r)} {_f(x + r)},{_f(y)} {_f(x)},{_f(y + r)} {_f(x - r)},{_f(y)}"
    return f'<polygon points="{pts}" fill="#fff" stroke="#222" stroke-width="1.5"/>'


def _triangle(x: float, y: float, heading: int, base: float, tip: float, half: float) -> str:
    """The points of a triangle pointing along ``heading`` from (x, y): its base
    ``base`` pixels out, ``half`` wide each side, its tip ``tip`` pixels out."""
    dx, dy = STEP[heading]
    px_, py_ = -dy, dx  # perpendicular
    corners = (
        (x + dx * tip, y + dy * tip),
        (x + dx * base + px_ * half, y + dy * base + py_ * half),
        (x + dx * base - px_ * half, y + dy * base - py_ * half),
    )
    return " ".join(f"{_f(a)},{_f(b)}" for a, b in corners)


def _arrow(x: float, y: float, heading: int, color_attr: str) -> str:
    """A triangle just ahead of (x, y) pointing along ``heading``, leaving the place's
    position disc visible (colour: a quoted attribute)."""
    pts = _triangle(x, y, heading, 11, 24, 7)
    return (
        f'<polygon class="end" points="{pts}" fill={color_attr} stroke="#fff" stroke-width="1.5"/>'
    )


def _end_mark(t: Trace, end: tuple[float, float]) -> str:
    """A trace's end: an arrow (final heading) or a square ring (heading unknown)."""
    c = quoteattr(t.color)
    ex, ey = end
    parts = ['<g class="trace-marks">']
    h_end = t.poses[-1][2]
    if h_end in HEADINGS:
        parts.append(_arrow(ex, ey, h_end, c))
    else:
        box = f'x="{_f(ex - 15)}" y="{_f(ey - 15)}" width="30" height="30"'
        parts.append(f'<rect {box} fill="none" stroke="#fff" stroke-width="5"/>')
        parts.append(f'<rect class="end" {box} fill="none" stroke={c} stroke-width="3"/>')
    return "".join(parts) + "</g>"


def _start_mark(cx: float, cy: float, place, headings) -> str:
    """The start pose: one ring at the place and an arrow per start heading drawn
    (several runs from one place share the ring instead of piling rings up)."""
    c = quoteattr(ROLE_COLORS["start"])
    known = sorted({h for h in headings if h in HEADINGS})
    what = ", ".join(map(str, known)) if known else "unknown"
    parts = [
        f'<g class="start"><title>start at {place[0]},{place[1]}, heading {what}</title>',
        f'<circle cx="{_f(cx)}" cy="{_f(cy)}" r="17" fill="none" stroke="#fff" stroke-width="6"/>',
        f'<circle class="start-ring" cx="{_f(cx)}" cy="{_f(cy)}" r="17" fill="none"'
        f' stroke={c} stroke-width="3.5"/>',
    ]
    for h in known:
        # the arrow sits on the ring, pointing out along the heading
        pts = _triangle(cx, cy, h, 17, 30, 7)
        parts.append(
            f'<polygon class="start-heading" data-heading="{h}" points="{pts}"'
            f' fill={c} stroke="#fff" stroke-width="1.5"/>'
        )
    return "".join(parts) + "</g>"


def _target_mark(cx: float, cy: float, target) -> str:
    """The target place: a double ring (and an arrow where the heading counts)."""
    c = quoteattr(ROLE_COLORS["target"])
    h = target[2] if len(target) > 2 else UNKNOWN_HEADING
    what = f", heading {h}" if h in HEADINGS else ""
    parts = [f'<g class="target"><title>target {target[0]},{target[1]}{what}</title>']
    for r in (21, 27):
        parts.append(
            f'<circle cx="{_f(cx)}" cy="{_f(cy)}" r="{r}" fill="none" stroke={c}'
            ' stroke-width="2.5" stroke-dasharray="5 3"/>'
        )
    if h in HEADINGS:
        parts.append(
            f'<polygon class="target-heading" points="{_triangle(cx, cy, h, 27, 38, 6)}" fill={c}/>'
        )
    return "".join(parts) + "</g>"


#: what each kind of mark means, in the legend
MARK_WORDS = {
    "implicit": "implicit action (module)",
    "unmet": "condition not met",
    "relaxed": "relaxed travel",
    "skipped": "skipped step",
}
assert set(MARK_WORDS) == set(MARK_COLORS)

TAG_H = 15  # height of a mark's tag (pixels)


def _tag(x: float, y: float, text: str, color: str, anchor: str = "end") -> str:
    """A small rounded tag reading ``text``, its ``anchor`` edge at x, centred on y."""
    w = 7 + 6.2 * len(text)
    left = {"end": x - w, "middle": x - w / 2}.get(anchor, x)
    return (
        f'<rect x="{_f(left)}" y="{_f(y - TAG_H / 2)}" width="{_f(w)}" height="{TAG_H}"'
        f' rx="4" fill="#fff" stroke="{color}" stroke-width="1.5"/>'
        + _text(left + w / 2, y + 3.8, text, size=10, anchor="middle", weight="bold", fill=color)
    )


def _mark_attrs(mark: Mark) -> str:
    data = "".join(f" data-{escape(k)}={quoteattr(v)}" for k, v in sorted(mark.data.items()))
    return f'class="mark" data-kind={quoteattr(mark.kind)}{data}'


def _mark_leg(cv: _Canvas, mark: Mark) -> str:
    """The leg of an implicit walk: a wide translucent halo along its places."""
    pts = " ".join(f"{_f(a)},{_f(b)}" for a, b in (cv.px(*p) for p in mark.places))
    return (
        f"<g {_mark_attrs(mark)}><title>{escape(mark.title or mark.text)}</title>"
        f'<polyline class="mark-leg" points="{pts}" fill="none"'
        f' stroke="{MARK_COLORS[mark.kind]}" stroke-width="22" stroke-linejoin="round"'
        ' stroke-linecap="round" opacity="0.55"/></g>'
    )


def _mark_tags(cv: _Canvas, marks: Sequence[Mark]) -> str:
    """Each mark's tag left of its place, the first above it, the second below, then
    further out by turns (objects are named below right, pictures tagged mid-hall)."""
    out = ['<g class="marks">']
    stacked: dict[tuple[int, int], int] = {}
    for mark in marks:
        place = tuple(mark.places[0])
        row = stacked.get(place, 0)
        stacked[place] = row + 1
        cx, cy = cv.px(*place)
        dy = (21 + (row // 2) * (TAG_H + 3)) * (-1 if row % 2 == 0 else 1)
        out.append(
            f"<g {_mark_attrs(mark)}><title>{escape(mark.title or mark.text)}</title>"
            + _tag(cx - 13, cy + dy, mark.text, MARK_COLORS[mark.kind])
            + "</g>"
        )
    return "".join(out) + "</g>"


def _check_mark(m: Map, mark: Mark) -> None:
    if mark.kind not in MARK_COLORS:
        raise MarcoError(
            f"mark {trim(mark.text)}: kind {trim(mark.kind)} is not one of {', '.join(MARK_COLORS)}"
        )
    if not mark.places:
        raise MarcoError(f"mark {trim(mark.text)}: no place")
    for x, y in mark.places:
        if (x, y) not in m.places:
            raise MarcoError(f"mark {trim(mark.text)}: no place {x},{y} on map {m.name}")


def _check_trace(m: Map, t: Trace, number: int) -> None:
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


def render_svg(
    m: Map,
    traces: Sequence[Trace] = (),
    title: str | None = None,
    target=None,
    show_start: bool = True,
    starts=None,
    marks: Sequence[Mark] = (),
) -> str:
    """The map ``m`` with ``traces`` drawn on it, as an SVG document (text).

    ``target`` (x, y) or (x, y, heading) marks the place the route should reach; the
    start poses ``starts`` (default: the traces' first poses) are drawn as the start
    (``show_start``); ``marks`` are notes on the routes (:class:`Mark`)."""
    if not m.places:
        raise MarcoError(f"{m.source or m.name}: map has no places to draw")
    for n, t in enumerate(traces, 1):
        _check_trace(m, t, n)
    if target is not None and tuple(target[:2]) not in m.places:
        raise MarcoError(
            f"target {tuple(target)}: no place {target[0]},{target[1]} on map {m.name}"
        )
    for mark in marks:
        _check_mark(m, mark)
    errors = illegal_move_lines(m, traces)
    starts_given = starts
    cv = _Canvas(m)
    out: list[str] = []

    # segments: a dark casing under the floor colour keeps pale floors visible on white
    out.append('<g class="segments" stroke-linecap="round">')
    segs = sorted(m.segments.values(), key=lambda s: (min(s.a, s.b), max(s.a, s.b)))
    for s in segs:
        (ax, ay), (bx, by) = cv.px(*s.a), cv.px(*s.b)
        out.append(
            f'<line x1="{_f(ax)}" y1="{_f(ay)}" x2="{_f(bx)}" y2="{_f(by)}"'
            ' stroke="#444" stroke-width="15"/>'
        )
    for s in segs:
        (ax, ay), (bx, by) = cv.px(*s.a), cv.px(*s.b)
        out.append(
            f'<line class="floor-{s.floor}" x1="{_f(ax)}" y1="{_f(ay)}" x2="{_f(bx)}"'
            f' y2="{_f(by)}" stroke="{FLOOR_COLORS[s.floor]}" stroke-width="12">'
            f"<title>{escape(s.floor)} floor</title></line>"
        )
    out.append("</g>")

    # places as small dots where halls meet
    out.append('<g class="places">')
    for x, y in sorted(m.places):
        cx, cy = cv.px(x, y)
        out.append(
            f'<circle cx="{_f(cx)}" cy="{_f(cy)}" r="3.5" fill="#fff" stroke="#333"'
            f' stroke-width="1" data-place="{x},{y}"><title>{x},{y}</title></circle>'
        )
    out.append("</g>")

    # wall pictures: a tag beside the middle of the segment (above a horizontal one,
    # left of a vertical one) so that routes along the hall never hide it
    out.append('<g class="pictures">')
    for s in segs:
        if not s.picture:
            continue
        (ax, ay), (bx, by) = cv.px(*s.a), cv.px(*s.b)
        mx, my = (ax + bx) / 2, (ay + by) / 2
        if ay == by:
            my -= 17
        else:
            mx -= 17
        out.append(_picture_tag(mx, my, PICTURE_LETTERS[s.picture], s.picture))
    out.append("</g>")

    # objects: a diamond and its name below-right of the place
    out.append('<g class="objects">')
    for (x, y), obj in sorted(m.places.items()):
        if not obj:
            continue
        cx, cy = cv.px(x, y)
        out.append(
            f'<g class="object"><title>{escape(obj)} at {x},{y}</title>'
            + _diamond(cx + 15, cy + 15)
            + _text(cx + 23, cy + 19, obj, size=11, fill="#111")
            + "</g>"
        )
    out.append("</g>")

    # the target under the routes: they end inside its rings
    if target is not None:
        out.append(_target_mark(*cv.px(*target[:2]), tuple(target)))

    # the legs walked by implicit actions, as halos under the routes they belong to
    out.extend(_mark_leg(cv, mark) for mark in marks if len(mark.places) > 1)

    # traces, each shifted along the diagonal so that two routes in one hall stay apart
    n = len(traces)
    end_marks: list[str] = []
    starts: dict[tuple[int, int], list[int]] = {}
    for i, t in enumerate(traces):
        off = (i - (n - 1) / 2) * 7
        pts = []
        for x, y, _h in t.poses:
            p = cv.px(x, y)
            p = (p[0] + off, p[1] + off)
            if not pts or pts[-1] != p:
                pts.append(p)
        name = t.label or f"trace {i + 1}"
        ptxt = " ".join(f"{_f(a)},{_f(b)}" for a, b in pts)
        dash = f' stroke-dasharray="{t.dash}"' if t.dash else ""
        role = f' data-role="{escape(t.role)}"' if t.role else ""
        out.append(f'<g class="trace"{role}><title>{escape(name)}</title>')
        out.append(
            f'<polyline points="{ptxt}" fill="none" stroke="#fff" stroke-width="7"'
            ' stroke-linejoin="round" stroke-linecap="round" opacity="0.85"/>'
        )
        out.append(
            f'<polyline class="route" points="{ptxt}" fill="none" stroke={quoteattr(t.color)}'
            f' stroke-width="3.5" stroke-linejoin="round" stroke-linecap="round"{dash}/>'
        )
        for _k, a, b in illegal_moves(m, t):
            (ax, ay), (bx, by) = cv.px(*a), cv.px(*b)
            ax, ay, bx, by = ax + off, ay + off, bx + off, by + off
            mx, my = (ax + bx) / 2, (ay + by) / 2
            out.append(
                f'<g class="illegal"><title>illegal move: {a[0]},{a[1]} -> {b[0]},{b[1]}'
                f' (no segment)</title><line x1="{_f(ax)}" y1="{_f(ay)}" x2="{_f(bx)}"'
                f' y2="{_f(by)}" stroke="{ROLE_COLORS["error"]}" stroke-width="5"'
                ' stroke-dasharray="3 5" stroke-linecap="round"/>'
                + _text(
                    mx,
                    my + 6,
                    "\u2715",
                    size=18,
                    anchor="middle",
                    weight="bold",
                    fill=ROLE_COLORS["error"],
                )
                + "</g>"
            )
        out.append("</g>")
        end_marks.append(_end_mark(t, pts[-1]))
        starts.setdefault(tuple(t.poses[0][:2]), []).append(t.poses[0][2])

    # named positions go above the route lines (a route passing a position must not
    # hide it); the routes' start and end marks above everything
    out.append('<g class="positions">')
    for pid, (x, y) in sorted(m.positions.items()):
        cx, cy = cv.px(x, y)
        out.append(
            f'<g class="position" data-place="{x},{y}">'
            f"<title>position {pid} at {x},{y}</title>"
            f'<circle cx="{_f(cx)}" cy="{_f(cy)}" r="11" fill="#1b1b1b" stroke="#fff"'
            f' stroke-width="2"/>'
            + _text(cx, cy + 4.5, str(pid), size=13, anchor="middle", weight="bold", fill="#fff")
            + "</g>"
        )
    out.append("</g>")
    if starts_given is not None:
        starts = {}
        for x, y, h in starts_given:
            starts.setdefault((x, y), []).append(h)
    if show_start:
        for place, headings in starts.items():
            out.append(_start_mark(*cv.px(*place), place, headings))
    if marks:
        out.append(_mark_tags(cv, marks))
    out.extend(end_marks)

    # axis labels: the grid coordinates along the top and the left, only those in use
    # (a range over the span would be 10^8 labels for a map with two far-apart places)
    xs = sorted({p[0] for p in m.places})
    ys = sorted({p[1] for p in m.places})
    out.append('<g class="axes">')
    for x in xs:
        cx, _ = cv.px(x, ys[0])
        out.append(_text(cx, TOP + 14, f"x={x}", size=10, anchor="middle", fill="#888"))
    for y in ys:
        _, cy = cv.px(xs[0], y)
        out.append(_text(6, cy + 3.5, f"y={y}", size=10, fill="#888"))
    out.append("</g>")

    legend, legend_h = _legend(
        cv.map_w + 10,
        TOP + 10,
        traces,
        target is not None,
        show_start and bool(traces),
        bool(errors),
        sorted({mk.kind for mk in marks}, key=list(MARK_COLORS).index),
    )
    out.append(legend)

    width = cv.map_w + LEGEND_W
    height = max(TOP + cv.map_h, TOP + 20 + legend_h)
    if errors:  # listed under the map, in the error colour
        out.append('<g class="errors">')
        row = height + 4
        out.append(
            _text(
                12,
                row,
                f"Errors ({len(errors)})",
                size=13,
                weight="bold",
                fill=ROLE_COLORS["error"],
            )
        )
        for line in errors:
            row += 17
            out.append(
                f'<text class="error" x="12" y="{_f(row)}" font-size="12"'
                f' fill="{ROLE_COLORS["error"]}">{escape(line)}</text>'
            )
        out.append("</g>")
        height = row + 12
    heading_title = title if title is not None else f"map {m.name}"
    head = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{_f(width)}" height="{_f(height)}"'
        f' viewBox="0 0 {_f(width)} {_f(height)}" font-family="DejaVu Sans, Arial, sans-serif">',
        f"<title>{escape(heading_title)}</title>",
        f'<rect width="{_f(width)}" height="{_f(height)}" fill="#ffffff"/>',
        _text(12, 26, heading_title, size=16, weight="bold"),
    ]
    return "\n".join(head + out + ["</svg>"]) + "\n"


def _legend(
    x: float,
    y: float,
    traces: Sequence[Trace],
    has_target: bool = False,
    has_start: bool = False,
    has_errors: bool = False,
    mark_kinds: Sequence[str] = (),
) -> tuple[str, float]:
    """The legend block at (x, y) and its height."""
    out = ['<g class="legend">']
    row = y

    def heading(s: str) -> None:
        nonlocal row
        row += 20
        out.append(_text(x, row, s, size=12, weight="bold"))
        row += 6

    heading("Floors")
    for floor in FLOORS:
        row += 17
        out.append(
            f'<line x1="{_f(x)}" y1="{_f(row - 4)}" x2="{_f(x + 28)}" y2="{_f(row - 4)}"'
            ' stroke="#444" stroke-width="12" stroke-linecap="round"/>'
        )
        out.append(
            f'<line x1="{_f(x)}" y1="{_f(row - 4)}" x2="{_f(x + 28)}" y2="{_f(row - 4)}"'
            f' stroke="{FLOOR_COLORS[floor]}" stroke-width="9" stroke-linecap="round"/>'
        )
        out.append(_text(x + 40, row, floor))
    heading("Wall pictures")
    for pic in PICTURES:
        row += 19
        out.append(_picture_tag(x + 14, row - 4, PICTURE_LETTERS[pic], pic))
        out.append(_text(x + 40, row, pic))
    heading("Marks")
    row += 21
    out.append(
        f'<circle cx="{_f(x + 14)}" cy="{_f(row - 4)}" r="9" fill="#1b1b1b"/>'
        + _text(x + 14, row, "n", size=11, anchor="middle", weight="bold", fill="#fff")
        + _text(x + 40, row, "named position")
    )
    row += 19
    out.append(_diamond(x + 14, row - 4) + _text(x + 40, row, "object"))
    if has_start:
        row += 22
        c = ROLE_COLORS["start"]
        out.append(
            f'<circle cx="{_f(x + 14)}" cy="{_f(row - 4)}" r="8" fill="none" stroke="{c}"'
            f' stroke-width="3"/><polygon points="{_f(x + 28)},{_f(row - 4)}'
            f' {_f(x + 21)},{_f(row - 9)} {_f(x + 21)},{_f(row + 1)}" fill="{c}"/>'
            + _text(x + 40, row, "start, arrow = heading")
        )
    if has_target:
        row += 22
        c = ROLE_COLORS["target"]
        out.append(
            f'<circle cx="{_f(x + 14)}" cy="{_f(row - 4)}" r="9" fill="none" stroke="{c}"'
            f' stroke-width="2.5" stroke-dasharray="5 3"/>' + _text(x + 40, row, "target place")
        )
    row += 19
    out.append(_text(x, row, "up = heading 0, right = 90", size=10, fill="#555"))
    if traces:
        heading("Routes")
        for i, t in enumerate(traces):
            row += 19
            name = t.label or f"trace {i + 1}"
            c = quoteattr(t.color)
            dash = f' stroke-dasharray="{t.dash}"' if t.dash else ""
            out.append(
                f'<line x1="{_f(x)}" y1="{_f(row - 4)}" x2="{_f(x + 28)}" y2="{_f(row - 4)}"'
                f' stroke={c} stroke-width="3.5"{dash}/>'
            )
            out.append(_text(x + 40, row, _shorten(name, 26)))
        row += 19
        out.append(_text(x, row, "end: arrow = heading, square = ?", size=10, fill="#555"))
        if has_errors:
            row += 19
            out.append(
                f'<line x1="{_f(x)}" y1="{_f(row - 4)}" x2="{_f(x + 28)}"'
                f' y2="{_f(row - 4)}" stroke="{ROLE_COLORS["error"]}" stroke-width="5"'
                ' stroke-dasharray="3 5"/>' + _text(x + 40, row, "illegal move")
            )
    if mark_kinds:
        heading("Notes on the route")
        for kind in mark_kinds:
            row += 20
            out.append(
                _tag(x + 14, row - 4, kind[:3], MARK_COLORS[kind], anchor="middle")
                + _text(x + 40, row, MARK_WORDS[kind])
            )
    out.append("</g>")
    return "\n".join(out), row - y


def _shorten(s: str, n: int) -> str:
    return s if len(s) <= n else s[: n - 1] + "\u2026"
