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

This module draws the map and the routes on it; the pieces are apart: :mod:`.svg`
(palettes, layout, small shapes), :mod:`.routes` (the routes and notes, read and
checked before drawing) and :mod:`.legend` (the legend, and the notes drawn on the
routes).  Its names are the picture's API.
"""

from __future__ import annotations

from collections.abc import Sequence
from xml.sax.saxutils import escape, quoteattr

from ..errors import MarcoError
from ..world.maps import HEADINGS, Map
from .legend import legend, mark_leg, mark_tags
from .routes import (
    Mark,
    Trace,
    check_mark,
    check_trace,
    illegal_move_lines,
    illegal_moves,
    parse_trace,
    role_trace,
)
from .svg import (
    CELL,
    DASHES,
    FLOOR_COLORS,
    LEGEND_W,
    MARGIN,
    MARK_COLORS,
    PICTURE_LETTERS,
    ROLE_COLORS,
    TOP,
    TRACE_PALETTE,
    UNKNOWN_HEADING,
    Canvas,
    arrow,
    diamond,
    num,
    picture_tag,
    text_el,
    triangle,
)

#: the picture's API (the pieces live in .svg, .routes and .legend)
__all__ = [
    "CELL",
    "DASHES",
    "FLOOR_COLORS",
    "MARGIN",
    "MARK_COLORS",
    "ROLE_COLORS",
    "TOP",
    "TRACE_PALETTE",
    "UNKNOWN_HEADING",
    "Mark",
    "Trace",
    "illegal_move_lines",
    "illegal_moves",
    "parse_trace",
    "render_svg",
    "role_trace",
]

# -- the marks of a route's poses ---------------------------------------------------------


def _end_mark(t: Trace, end: tuple[float, float]) -> str:
    """A trace's end: an arrow (final heading) or a square ring (heading unknown)."""
    c = quoteattr(t.color)
    ex, ey = end
    parts = ['<g class="trace-marks">']
    h_end = t.poses[-1][2]
    if h_end in HEADINGS:
        parts.append(arrow(ex, ey, h_end, c))
    else:
        box = f'x="{num(ex - 15)}" y="{num(ey - 15)}" width="30" height="30"'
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
        f'<circle cx="{num(cx)}" cy="{num(cy)}" r="17" fill="none" stroke="#fff" stroke-width="6"/>',
        f'<circle class="start-ring" cx="{num(cx)}" cy="{num(cy)}" r="17" fill="none"'
        f' stroke={c} stroke-width="3.5"/>',
    ]
    for h in known:
        # the arrow sits on the ring, pointing out along the heading
        pts = triangle(cx, cy, h, 17, 30, 7)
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
            f'<circle cx="{num(cx)}" cy="{num(cy)}" r="{r}" fill="none" stroke={c}'
            ' stroke-width="2.5" stroke-dasharray="5 3"/>'
        )
    if h in HEADINGS:
        parts.append(
            f'<polygon class="target-heading" points="{triangle(cx, cy, h, 27, 38, 6)}" fill={c}/>'
        )
    return "".join(parts) + "</g>"


# -- the picture ---------------------------------------------------------------------------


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
        check_trace(m, t, n)
    if target is not None and tuple(target[:2]) not in m.places:
        raise MarcoError(
            f"target {tuple(target)}: no place {target[0]},{target[1]} on map {m.name}"
        )
    for mark in marks:
        check_mark(m, mark)
    errors = illegal_move_lines(m, traces)
    starts_given = starts
    cv = Canvas(m)
    out: list[str] = []

    # segments: a dark casing under the floor colour keeps pale floors visible on white
    out.append('<g class="segments" stroke-linecap="round">')
    segs = sorted(m.segments.values(), key=lambda s: (min(s.a, s.b), max(s.a, s.b)))
    for s in segs:
        (ax, ay), (bx, by) = cv.px(*s.a), cv.px(*s.b)
        out.append(
            f'<line x1="{num(ax)}" y1="{num(ay)}" x2="{num(bx)}" y2="{num(by)}"'
            ' stroke="#444" stroke-width="15"/>'
        )
    for s in segs:
        (ax, ay), (bx, by) = cv.px(*s.a), cv.px(*s.b)
        out.append(
            f'<line class="floor-{s.floor}" x1="{num(ax)}" y1="{num(ay)}" x2="{num(bx)}"'
            f' y2="{num(by)}" stroke="{FLOOR_COLORS[s.floor]}" stroke-width="12">'
            f"<title>{escape(s.floor)} floor</title></line>"
        )
    out.append("</g>")

    # places as small dots where halls meet
    out.append('<g class="places">')
    for x, y in sorted(m.places):
        cx, cy = cv.px(x, y)
        out.append(
            f'<circle cx="{num(cx)}" cy="{num(cy)}" r="3.5" fill="#fff" stroke="#333"'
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
        out.append(picture_tag(mx, my, PICTURE_LETTERS[s.picture], s.picture))
    out.append("</g>")

    # objects: a diamond and its name below-right of the place
    out.append('<g class="objects">')
    for (x, y), obj in sorted(m.places.items()):
        if not obj:
            continue
        cx, cy = cv.px(x, y)
        out.append(
            f'<g class="object"><title>{escape(obj)} at {x},{y}</title>'
            + diamond(cx + 15, cy + 15)
            + text_el(cx + 23, cy + 19, obj, size=11, fill="#111")
            + "</g>"
        )
    out.append("</g>")

    # the target under the routes: they end inside its rings
    if target is not None:
        out.append(_target_mark(*cv.px(*target[:2]), tuple(target)))

    # the legs walked by implicit actions, as halos under the routes they belong to
    out.extend(mark_leg(cv, mark) for mark in marks if len(mark.places) > 1)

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
        ptxt = " ".join(f"{num(a)},{num(b)}" for a, b in pts)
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
                f' (no segment)</title><line x1="{num(ax)}" y1="{num(ay)}" x2="{num(bx)}"'
                f' y2="{num(by)}" stroke="{ROLE_COLORS["error"]}" stroke-width="5"'
                ' stroke-dasharray="3 5" stroke-linecap="round"/>'
                + text_el(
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
            f'<circle cx="{num(cx)}" cy="{num(cy)}" r="11" fill="#1b1b1b" stroke="#fff"'
            f' stroke-width="2"/>'
            + text_el(cx, cy + 4.5, str(pid), size=13, anchor="middle", weight="bold", fill="#fff")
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
        out.append(mark_tags(cv, marks))
    out.extend(end_marks)

    # axis labels: the grid coordinates along the top and the left, only those in use
    # (a range over the span would be 10^8 labels for a map with two far-apart places)
    xs = sorted({p[0] for p in m.places})
    ys = sorted({p[1] for p in m.places})
    out.append('<g class="axes">')
    for x in xs:
        cx, _ = cv.px(x, ys[0])
        out.append(text_el(cx, TOP + 14, f"x={x}", size=10, anchor="middle", fill="#888"))
    for y in ys:
        _, cy = cv.px(xs[0], y)
        out.append(text_el(6, cy + 3.5, f"y={y}", size=10, fill="#888"))
    out.append("</g>")

    legend_svg, legend_h = legend(
        cv.map_w + 10,
        TOP + 10,
        traces,
        target is not None,
        show_start and bool(traces),
        bool(errors),
        sorted({mk.kind for mk in marks}, key=list(MARK_COLORS).index),
    )
    out.append(legend_svg)

    width = cv.map_w + LEGEND_W
    height = max(TOP + cv.map_h, TOP + 20 + legend_h)
    if errors:  # listed under the map, in the error colour
        out.append('<g class="errors">')
        row = height + 4
        out.append(
            text_el(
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
                f'<text class="error" x="12" y="{num(row)}" font-size="12"'
                f' fill="{ROLE_COLORS["error"]}">{escape(line)}</text>'
            )
        out.append("</g>")
        height = row + 12
    heading_title = title if title is not None else f"map {m.name}"
    head = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{num(width)}" height="{num(height)}"'
        f' viewBox="0 0 {num(width)} {num(height)}" font-family="DejaVu Sans, Arial, sans-serif">',
        f"<title>{escape(heading_title)}</title>",
        f'<rect width="{num(width)}" height="{num(height)}" fill="#ffffff"/>',
        text_el(12, 26, heading_title, size=16, weight="bold"),
    ]
    return "\n".join(head + out + ["</svg>"]) + "\n"
