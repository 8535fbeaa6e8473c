"""The simulator: poses, the simple actions with their legality, and MARCO's perception.

A :class:`Pose` is a place and a heading (0, 90, 180, 270; see :mod:`marco_asp.world.maps`).
Simple actions are ``left``, ``right``, ``forward`` (travel one segment), ``verify``
and ``declare``.  ``forward`` into a wall raises :class:`~marco_asp.errors.IllegalMove`.

Perception (DESIGN.md): from a pose the follower looks down the corridor ahead, place
by place, as long as a segment continues.  At each place it sees the object there, the
floor of the side path to its left and right (or a wall), and the floor and wall
picture of the segment leading on; at the far end the view closes with a wall.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ..errors import IllegalMove
from .maps import DIRECTION_NAMES, HEADINGS, TURNS, Map, Place


@dataclass(frozen=True, order=True)
class Pose:
    place: Place
    heading: int

    def __post_init__(self):
        if self.heading not in HEADINGS:
            raise ValueError(f"heading must be one of {HEADINGS}, not {self.heading}")

    def turned(self, degrees: int) -> "Pose":
        return Pose(self.place, (self.heading + degrees) % 360)

    def __str__(self) -> str:
        return f"({self.place[0]}, {self.place[1]}, {self.heading})"


def left_of(heading: int) -> int:
    return (heading - 90) % 360


def right_of(heading: int) -> int:
    return (heading + 90) % 360


def step(m: Map, pose: Pose, action: str) -> Pose:
    """The pose after one simple action; IllegalMove if it cannot be taken."""
    if action == "left":
        return pose.turned(-90)
    if action == "right":
        return pose.turned(90)
    if action == "forward":
        nxt = m.neighbour(pose.place, pose.heading)
        if nxt is None:
            raise IllegalMove(f"travel into a wall at {pose}")
        return Pose(nxt, pose.heading)
    if action in ("verify", "declare"):
        return pose
    raise IllegalMove(f"unknown action '{action}'")


def actions_between(m: Map, a: Pose, b: Pose) -> list[str] | None:
    """The simple actions leading from ``a`` to the next gold pose ``b`` (one move or turn).

    Gold paths in the corpus list every pose, changing one thing at a time; a turn of 180
    degrees between two listed poses becomes two right turns.  None if ``b`` is not one
    action away.
    """
    if a.place == b.place:
        diff = (b.heading - a.heading) % 360
        return list(TURNS[diff])
    if m.neighbour(a.place, a.heading) == b.place and a.heading == b.heading:
        return ["forward"]
    return None


# -- perception ------------------------------------------------------------------


@dataclass(frozen=True)
class PlaceView:
    """What the follower sees of one place down the corridor (distance 0 = here)."""

    distance: int
    place: Place
    object: str | None
    left: str | None  # floor of the side path to the left, None = wall
    right: str | None
    floor_ahead: str | None  # floor of the segment leading on, None = end wall
    picture_ahead: str | None


@dataclass(frozen=True)
class View:
    pose: Pose
    places: tuple[PlaceView, ...] = field(default_factory=tuple)
    #: floor behind the follower (remembered from before turning), None = wall
    behind: str | None = None

    def text(self) -> str:
        """A readable rendering for ``marco-asp view``: one aligned row per place."""
        h = self.pose.heading
        lines = [
            f"view from {self.pose.place[0]},{self.pose.place[1]} facing {h}"
            f" ({DIRECTION_NAMES[h]}); left is {left_of(h)}, right is {right_of(h)}"
        ]
        rows = [("", "place", "object", "left", "right", "ahead")]
        for pv in self.places:
            if pv.floor_ahead:
                ahead = f"{pv.floor_ahead} floor, {pv.picture_ahead or 'no'} picture"
            else:
                ahead = "wall (end of the view)"
            rows.append(
                (
                    "here" if pv.distance == 0 else f"+{pv.distance}",
                    f"{pv.place[0]},{pv.place[1]}",
                    pv.object or "-",
                    pv.left or "wall",
                    pv.right or "wall",
                    ahead,
                )
            )
        widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]) - 1)]
        for r in rows:
            lines.append("  " + "  ".join(c.ljust(w) for c, w in zip(r, widths)) + "  " + r[-1])
        lines.append(f"behind: {self.behind + ' floor' if self.behind else 'wall'}")
        return "\n".join(line.rstrip() for line in lines)


def _floor(m: Map, place: Place, heading: int) -> str | None:
    seg = m.segment_towards(place, heading)
    return seg.floor if seg else None


def view(m: Map, pose: Pose) -> View:
    """The view from ``pose``: place by place down the corridor until the end wall."""
    h = pose.heading
    places = []
    place: Place | None = pose.place
    seen: set[Place] = set()
    d = 0
    while place is not None and place not in seen:
        seen.add(place)
        seg = m.segment_towards(place, h)
        places.append(
            PlaceView(
                distance=d,
                place=place,
                object=m.object_at(place),
                left=_floor(m, place, left_of(h)),
                right=_floor(m, place, right_of(h)),
                floor_ahead=seg.floor if seg else None,
                picture_ahead=seg.picture if seg else None,
            )
        )
        place = m.neighbour(place, h)
        d += 1
    return View(pose=pose, places=tuple(places), behind=_floor(m, pose.place, (h + 180) % 360))


class Simulator:
    """A follower walking a map: current pose, the trace of actions taken."""

    def __init__(self, m: Map, pose: Pose):
        if pose.place not in m.places:
            raise IllegalMove(f"start place {pose.place} is not on map {m.name}")
        self.map = m
        self.pose = pose
        self.trace: list[tuple[str, Pose]] = []  # (action, pose it starts from)
        self.declared = False

    def do(self, action: str) -> Pose:
        new = step(self.map, self.pose, action)
        self.trace.append((action, self.pose))
        if action == "declare":
            self.declared = True
        self.pose = new
        return new

    def view(self) -> View:
        return view(self.map, self.pose)
