"""The legend beside a route picture (floors, wall pictures, marks, the routes, the
kinds of note) and the notes drawn on the routes (:class:`~.routes.Mark`: a tag beside
a place, and the leg of an implicit walk as a halo under the route).
"""

from __future__ import annotations

from collections.abc import Sequence
from xml.sax.saxutils import escape, quoteattr

from ..world.maps import FLOORS, PICTURES
from .routes import Mark, Trace
from .svg import (
    FLOOR_COLORS,
    MARK_COLORS,
    PICTURE_LETTERS,
    ROLE_COLORS,
    TAG_H,
    Canvas,
    diamond,
    num,
    picture_tag,
    tag,
    text_el,
)

#: what each kind of mark means, in the legend
MARK_WORDS = {
    "implicit": "implicit action (module)",
    "unmet": "condition not met",
    "relaxed": "relaxed travel",
    "skipped": "skipped step",
}
assert set(MARK_WORDS) == set(MARK_COLORS)


# -- notes on the routes -----------------------------------------------------------------


def _mark_attrs(mark: Mark) -> str:
    data = "".join(f" data-{escape(k)}={quoteattr(v)}" for k, v in sorted(mark.data.items()))
    return f'class="mark" data-kind={quoteattr(mark.kind)}{data}'


def mark_leg(cv: Canvas, mark: Mark) -> str:
    """The leg of an implicit walk: a wide translucent halo along its places."""
    pts = " ".join(f"{num(a)},{num(b)}" for a, b in (cv.px(*p) for p in mark.places))
    return (
        f"<g {_mark_attrs(mark)}><title>{escape(mark.title or mark.text)}</title>"
        f'<polyline class="mark-leg" points="{pts}" fill="none"'
        f' stroke="{MARK_COLORS[mark.kind]}" stroke-width="22" stroke-linejoin="round"'
        ' stroke-linecap="round" opacity="0.55"/></g>'
    )


def mark_tags(cv: Canvas, marks: Sequence[Mark]) -> str:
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
            + tag(cx - 13, cy + dy, mark.text, MARK_COLORS[mark.kind])
            + "</g>"
        )
    return "".join(out) + "</g>"


# -- the legend ---------------------------------------------------------------------------


def legend(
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
        out.append(text_el(x, row, s, size=12, weight="bold"))
        row += 6

    heading("Floors")
    for floor in FLOORS:
        row += 17
        out.append(
            f'<line x1="{num(x)}" y1="{num(row - 4)}" x2="{num(x + 28)}" y2="{num(row - 4)}"'
            ' stroke="#444" stroke-width="12" stroke-linecap="round"/>'
        )
        out.append(
            f'<line x1="{num(x)}" y1="{num(row - 4)}" x2="{num(x + 28)}" y2="{num(row - 4)}"'
            f' stroke="{FLOOR_COLORS[floor]}" stroke-width="9" stroke-linecap="round"/>'
        )
        out.append(text_el(x + 40, row, floor))
    heading("Wall pictures")
    for pic in PICTURES:
        row += 19
        out.append(picture_tag(x + 14, row - 4, PICTURE_LETTERS[pic], pic))
        out.append(text_el(x + 40, row, pic))
    heading("Marks")
    row += 21
    out.append(
        f'<circle cx="{num(x + 14)}" cy="{num(row - 4)}" r="9" fill="#1b1b1b"/>'
        + text_el(x + 14, row, "n", size=11, anchor="middle", weight="bold", fill="#fff")
        + text_el(x + 40, row, "named position")
    )
    row += 19
    out.append(diamond(x + 14, row - 4) + text_el(x + 40, row, "object"))
    if has_start:
        row += 22
        c = ROLE_COLORS["start"]
        out.append(
            f'<circle cx="{num(x + 14)}" cy="{num(row - 4)}" r="8" fill="none" stroke="{c}"'
            f' stroke-width="3"/><polygon points="{num(x + 28)},{num(row - 4)}'
            f' {num(x + 21)},{num(row - 9)} {num(x + 21)},{num(row + 1)}" fill="{c}"/>'
            + text_el(x + 40, row, "start, arrow = heading")
        )
    if has_target:
        row += 22
        c = ROLE_COLORS["target"]
        out.append(
            f'<circle cx="{num(x + 14)}" cy="{num(row - 4)}" r="9" fill="none" stroke="{c}"'
            f' stroke-width="2.5" stroke-dasharray="5 3"/>' + text_el(x + 40, row, "target place")
        )
    row += 19
    out.append(text_el(x, row, "up = heading 0, right = 90", size=10, fill="#555"))
    if traces:
        heading("Routes")
        for i, t in enumerate(traces):
            row += 19
            name = t.label or f"trace {i + 1}"
            c = quoteattr(t.color)
            dash = f' stroke-dasharray="{t.dash}"' if t.dash else ""
            out.append(
                f'<line x1="{num(x)}" y1="{num(row - 4)}" x2="{num(x + 28)}" y2="{num(row - 4)}"'
                f' stroke={c} stroke-width="3.5"{dash}/>'
            )
            out.append(text_el(x + 40, row, shorten(name, 26)))
        row += 19
        out.append(text_el(x, row, "end: arrow = heading, square = ?", size=10, fill="#555"))
        if has_errors:
            row += 19
            out.append(
                f'<line x1="{num(x)}" y1="{num(row - 4)}" x2="{num(x + 28)}"'
                f' y2="{num(row - 4)}" stroke="{ROLE_COLORS["error"]}" stroke-width="5"'
                ' stroke-dasharray="3 5"/>' + text_el(x + 40, row, "illegal move")
            )
    if mark_kinds:
        heading("Notes on the route")
        for kind in mark_kinds:
            row += 20
            out.append(
                tag(x + 14, row - 4, kind[:3], MARK_COLORS[kind], anchor="middle")
                + text_el(x + 40, row, MARK_WORDS[kind])
            )
    out.append("</g>")
    return "\n".join(out), row - y


def shorten(s: str, n: int) -> str:
    return s if len(s) <= n else s[: n - 1] + "\u2026"
