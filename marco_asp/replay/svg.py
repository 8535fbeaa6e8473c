"""SVG pieces shared by a route picture, its legend and its notes: the palettes (one
colour per floor, per role, per kind of note), the layout (pixels per grid step,
margins), and small shapes as SVG text (a number written compactly, a text element,
a picture tag, a diamond, a triangle along a heading, an arrow, a rounded tag).

Coordinates follow the map: x grows to the right, y downwards, so heading 0 (towards
y-1) points up the page (:class:`Canvas`).
"""

from __future__ import annotations

from xml.sax.saxutils import escape

from ..world.maps import FLOORS, PICTURES, STEP, Map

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


class Canvas:
    """Grid coordinates -> pixels for one map."""

    def __init__(self, m: Map):
        xs = [p[0] for p in m.places]
        ys = [p[1] for p in m.places]
        self.x0, self.y0 = min(xs), min(ys)
        self.map_w = (max(xs) - self.x0) * CELL + MARGIN + RIGHT
        self.map_h = (max(ys) - self.y0) * CELL + 2 * MARGIN

    def px(self, x: float, y: float) -> tuple[float, float]:
        return (MARGIN + (x - self.x0) * CELL, TOP + MARGIN + (y - self.y0) * CELL)


def num(v: float) -> str:
    """A compact coordinate: 12, 12.5 (not 12.000000)."""
    return f"{v:.1f}".rstrip("0").rstrip(".")


def text_el(
    x: float,
    y: float,
    s: str,
    size: int = 11,
    anchor: str = "start",
    weight: str = "normal",
    fill: str = "#222",
) -> str:
    return (
        f'<text x="{num(x)}" y="{num(y)}" font-size="{size}" text-anchor="{anchor}"'
        f' font-weight="{weight}" fill="{fill}">{escape(s)}</text>'
    )


def picture_tag(x: float, y: float, letter: str, name: str) -> str:
    return (
        f'<g class="picture"><title>{escape(name)}</title>'
        f'<rect x="{num(x - 7)}" y="{num(y - 7)}" width="14" height="14" rx="3"'
        f' fill="#fffdf2" stroke="#555" stroke-width="1"/>'
        + text_el(x, y + 3.8, letter, size=10, anchor="middle", weight="bold", fill="#333")
        + "</g>"
    )


def diamond(x: float, y: float, r: float = 5) -> str:
    pts = f"{num(x)},{num(y - r)} {num(x + r)},{num(y)} {num(x)},{num(y + r)} {num(x - r)},{num(y)}"
    return f'<polygon points="{pts}" fill="#fff" stroke="#222" stroke-width="1.5"/>'


def triangle(x: float, y: float, heading: int, base: float, tip: float, half: float) -> str:
    """The points of a triangle pointing along ``heading`` from (x, y): its base
    ``base`` pixels out, ``half`` wide each side, its tip ``tip`` pixels out."""
    dx, dy = STEP[heading]
    px_, py_ = -dy, dx  # perpendicular
    corners = (
        (x + dx * tip, y + dy * tip),
        (x + dx * base + px_ * half, y + dy * base + py_ * half),
        (x + dx * base - px_ * half, y + dy * base - py_ * half),
    )
    return " ".join(f"{num(a)},{num(b)}" for a, b in corners)


def arrow(x: float, y: float, heading: int, color_attr: str) -> str:
    """A triangle just ahead of (x, y) pointing along ``heading``, leaving the place's
    position disc visible (colour: a quoted attribute)."""
    pts = triangle(x, y, heading, 11, 24, 7)
    return (
        f'<polygon class="end" points="{pts}" fill={color_attr} stroke="#fff" stroke-width="1.5"/>'
    )


TAG_H = 15  # height of a mark's tag (pixels)


def tag(x: float, y: float, text: str, color: str, anchor: str = "end") -> str:
    """A small rounded tag reading ``text``, its ``anchor`` edge at x, centred on y."""
    w = 7 + 6.2 * len(text)
    left = {"end": x - w, "middle": x - w / 2}.get(anchor, x)
    return (
        f'<rect x="{num(left)}" y="{num(y - TAG_H / 2)}" width="{num(w)}" height="{TAG_H}"'
        f' rx="4" fill="#fff" stroke="{color}" stroke-width="1.5"/>'
        + text_el(left + w / 2, y + 3.8, text, size=10, anchor="middle", weight="bold", fill=color)
    )
