"""Tiny hand-made maps for the tests of the ASP rule modules (``asp/*.lp``).

Each map is small enough to draw, and is drawn in a comment above its builder with
its coordinates, floors, pictures and objects.  Headings (docs/facts.md): 0 moves to
y-1 (up in the drawings), 90 to x+1 (right), 180 to y+1 (down), 270 to x-1 (left);
a right turn adds 90, so facing 0 the left path is the one at heading 270.

The maps are built in code as :class:`marco_asp.world.maps.Map` objects; ``make_map``
checks each segment joins two existing grid neighbours, as the file readers do.
"""

from __future__ import annotations

from pathlib import Path

from marco_asp.world.maps import Map, Segment, parse_yaml_map


def make_map(name: str, places: dict, segments: list, positions: dict | None = None) -> Map:
    """places: {(x, y): object or None}; segments: [((x, y), (x, y), floor, picture)]."""
    m = Map(name=name, source=f"<test map {name}>")
    m.places = dict(places)
    for a, b, floor, picture in segments:
        assert a in m.places and b in m.places, f"{name}: segment to a missing place"
        assert abs(a[0] - b[0]) + abs(a[1] - b[1]) == 1, f"{name}: {a}-{b} is not one step"
        m.segments[frozenset((a, b))] = Segment(a, b, floor, picture)
    m.positions = dict(positions or {})
    return m


# -- HOOK: every kind of place (perception, world, views) ---------------------------
#
#        x=0              x=1              x=2              x=3
# y=0    A --------------- B --------------- C --------------- D
#        |   blue, fish     (lamp) blue,      |     brick        (chair)
#        |                         tower      |
#        | wood                               | grass, butterfly
# y=1    E                                    F (sofa)
#
# A (0,0) corner (east and south); B (1,0) straight hall (two opposite paths);
# C (2,0) three paths: intersection, and a tee when facing 0 (wall ahead, paths left
# and right); D (3,0), E (0,1), F (2,1) dead ends.
A, B, C, D, E, F = (0, 0), (1, 0), (2, 0), (3, 0), (0, 1), (2, 1)


def hook() -> Map:
    return make_map(
        "hook",
        {A: None, B: "lamp", C: None, D: "chair", E: None, F: "sofa"},
        [
            (A, B, "blue", "fish"),
            (B, C, "blue", "tower"),
            (C, D, "brick", None),
            (A, E, "wood", None),
            (C, F, "grass", "butterfly"),
        ],
    )


# -- CROSS: a four-way intersection with a different floor each way ------------------
#
#             x=0          x=1          x=2
# y=0                      N
#                          |  wood, fish
# y=1         W ---------- X ---------- E
#          (chair)  blue       brick
#                          |  grass
# y=2                      S (lamp)
#
# X = (1,1).  Facing 0 at X: front N wood, left W blue, right E brick, back S grass.
CN, CW, CX, CE, CS = (1, 0), (0, 1), (1, 1), (2, 1), (1, 2)
#: floor of the segment leaving X with each heading (read off the drawing)
CROSS_FLOOR = {0: "wood", 90: "brick", 180: "grass", 270: "blue"}


def cross() -> Map:
    return make_map(
        "cross",
        {CN: None, CW: "chair", CX: None, CE: None, CS: "lamp"},
        [
            (CX, CN, "wood", "fish"),
            (CW, CX, "blue", None),
            (CX, CE, "brick", None),
            (CX, CS, "grass", None),
        ],
    )


# -- COMB: a hall with two side halls (travel, conditions, implicit actions) ---------
#
#        x=0       x=1       x=2       x=3       x=4       x=5
# y=0    A ------- B ------- L ------- Z ------- o ------- F
#          blue      blue      blue      brick     brick   (sofa)
#                  |       (lamp)     |(easel)
#                  | wood             | wood
# y=1              G                  H (chair)
#
# A (0,0) dead end (its only path goes east); B (1,0) and Z (3,0) intersections
# (paths west, east, south: wall to the north); the blue floor ends at Z, the brick
# floor runs on to the dead end F (5,0).  Objects: lamp L (2,0), easel Z (3,0),
# chair H (3,1), sofa F (5,0).  No barstool anywhere (the impossible landmark).
MA, MB, ML, MZ, M4, MF, MG, MH = (0, 0), (1, 0), (2, 0), (3, 0), (4, 0), (5, 0), (1, 1), (3, 1)


def comb() -> Map:
    return make_map(
        "comb",
        {MA: None, MB: None, ML: "lamp", MZ: "easel", M4: None, MF: "sofa", MG: None, MH: "chair"},
        [
            (MA, MB, "blue", None),
            (MB, ML, "blue", None),
            (ML, MZ, "blue", None),
            (MZ, M4, "brick", None),
            (M4, MF, "brick", None),
            (MB, MG, "wood", None),
            (MZ, MH, "wood", None),
        ],
        positions={1: MA, 2: MZ},
    )


# -- HALL: one straight hall with a lamp at each end (preferences) ------------------
#
#        x=0      x=1      x=2      x=3      x=4      x=5
# y=0    L ------ o ------ o ------ o ------ o ------ L
#     (lamp)   all segments blue                   (lamp)
#
# From (2,0) the west lamp is 2 segments away, the east one 3; from (3,0) the
# other way round.  Facing 0 or 180 the follower faces a wall.
def hall() -> Map:
    places = {(x, 0): None for x in range(6)}
    places[(0, 0)] = places[(5, 0)] = "lamp"
    return make_map("hall", places, [((x, 0), (x + 1, 0), "blue", None) for x in range(5)])


# -- BRANCH: a long hall with a short dead-end branch (place shapes, shapes.lp) ------
#
#        x=0       x=1       x=2       x=3       x=4
# y=0    W ------- M ------- N ------- X ------- Z
#     (lamp)  blue  |  blue     blue   (chair) blue
#                   | grass
# y=1               S
#
# The blue hall runs W..Z (both ends walls); at M (1,0) a one-segment grass branch
# leads south to the dead end S (1,1).  Facing 90 at M: 3 segments ahead, 1 behind,
# the branch on the right; N (2,0) lies inside the hall between the lamp (W) and the
# chair (X).
BW, BM, BN, BX, BZ, BS = (0, 0), (1, 0), (2, 0), (3, 0), (4, 0), (1, 1)


def branch() -> Map:
    return make_map(
        "branch",
        {BW: "lamp", BM: None, BN: None, BX: "chair", BZ: None, BS: None},
        [
            (BW, BM, "blue", None),
            (BM, BN, "blue", None),
            (BN, BX, "blue", None),
            (BX, BZ, "blue", None),
            (BM, BS, "grass", None),
        ],
    )


# -- WIND: a hall that turns corner after corner (winding.lp) -----------------------
#
#        x=0       x=1       x=2
# y=0    A ------- B
#        dead end  |  (corner)
# y=1    G ------- C ------- D  (corner)
#                 (T: paths   |
#                  N, W, E)   |
# y=2                         E (chair, dead end)
#
# All floors wood.  From A facing 90 the hall turns at B (south), then reaches C,
# where a third path (west, to the dead end G) makes a T, not a corner; from C the
# hall turns again at D (south) and ends at E.
WA, WB, WC, WD, WE, WG = (0, 0), (1, 0), (1, 1), (2, 1), (2, 2), (0, 1)


def wind() -> Map:
    return make_map(
        "wind",
        {WA: None, WB: None, WC: None, WD: None, WE: "chair", WG: None},
        [
            (WA, WB, "wood", None),
            (WB, WC, "wood", None),
            (WC, WD, "wood", None),
            (WD, WE, "wood", None),
            (WG, WC, "wood", None),
        ],
    )


# -- CORRIDOR: a corridor with a side hall, as a map file (the solver process's tests
# and the command line's read it from disk) -----------------------------------------
#
#    (0,0) --blue-- (1,0) --blue-- (2,0)        position 1 at (0,0)
#                     |
#                   grass
#                     |
#                   (1,1)
CORRIDOR_YAML = (
    "name: corridor\nplaces:\n  - {at: [0, 0], position: 1}\n  - {at: [1, 0]}\n"
    "  - {at: [2, 0]}\n  - {at: [1, 1]}\nsegments:\n"
    "  - {from: [0, 0], to: [1, 0], floor: blue}\n"
    "  - {from: [1, 0], to: [2, 0], floor: blue}\n"
    "  - {from: [1, 0], to: [1, 1], floor: grass}\n"
)


def corridor_file(folder: Path) -> Map:
    """The CORRIDOR map, written to ``folder``/corridor.yaml and read from there."""
    path = Path(folder) / "corridor.yaml"
    path.write_text(CORRIDOR_YAML, encoding="utf-8")
    return parse_yaml_map(CORRIDOR_YAML, path)
