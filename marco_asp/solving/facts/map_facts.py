"""Map facts (made from a map by :func:`map_facts`; read by ``asp/world.lp`` and
``asp/perception.lp``) and the start fact (an external atom of the planner: one
grounding serves four start headings)."""

from __future__ import annotations

from ...world.maps import HEADINGS, ROTATIONS, Map
from .terms import Place, Term, term

# -- map facts -------------------------------------------------------------------------------


@term("place", "map")
class IsPlace(Term):
    """P is a place of the map"""

    p: Place


@term("link", "map")
class Link(Term):
    """travelling one segment from P with heading H reaches Q"""

    p: Place
    h: int
    q: Place


@term("floor", "map")
class SegmentFloor(Term):
    """the segment between P and Q has floor F (both directions listed)"""

    p: Place
    q: Place
    f: str


@term("picture", "map")
class SegmentPicture(Term):
    """the segment between P and Q has wall picture W (both directions)"""

    p: Place
    q: Place
    w: str


@term("object", "map")
class ObjectAt(Term):
    """object O stands at place P"""

    p: Place
    o: str


@term("heading", "map")
class Heading(Term):
    """H is a heading (0 moves to y-1, 90 to x+1, 180 to y+1, 270 to x-1)"""

    h: int


@term("rotate", "map")
class Rotate(Term):
    """turning D (`left`, `right`, `around`, `none`) from heading H gives H2"""

    h: int
    d: str
    h2: int


def map_facts(m: Map) -> list[Term]:
    """The map facts of ``m``: headings, rotations, places, objects, links, floors and
    pictures (every segment in both directions)."""
    out: list[Term] = [Heading(h) for h in HEADINGS]
    out += [Rotate(h, d, (h + r) % 360) for h in HEADINGS for d, r in ROTATIONS.items()]
    for p, obj in sorted(m.places.items()):
        out.append(IsPlace(Place.of(p)))
        if obj:
            out.append(ObjectAt(Place.of(p), obj))
    for p in sorted(m.places):
        for h in HEADINGS:
            q = m.neighbour(p, h)
            if q is None:
                continue
            seg = m.segment(p, q)
            assert seg is not None  # neighbour() found it
            out.append(Link(Place.of(p), h, Place.of(q)))
            out.append(SegmentFloor(Place.of(p), Place.of(q), seg.floor))
            if seg.picture:
                out.append(SegmentPicture(Place.of(p), Place.of(q), seg.picture))
    return out


# -- start facts -------------------------------------------------------------------------------


@term("start", "start")
class Start(Term):
    """the follower starts at place P with heading H"""

    p: Place
    h: int
