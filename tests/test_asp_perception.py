"""asp/perception.lp on hand-made maps: the corridor ahead, what is seen in each
relative direction, objects, and the kinds of place.

Headings: 0 -> y-1, 90 -> x+1, 180 -> y+1, 270 -> x-1; right = heading + 90.
Maps and their drawings: tests/asp_maps.py.
"""

from __future__ import annotations

import pytest

from asp_facts import atoms, p
from asp_maps import CN, CROSS_FLOOR, CW, CX, A, B, C, D, E, F, cross, hook

MODULES = ("world", "perception")
#: relative direction -> degrees added to the heading (right = +90)
OFFSET = {"front": 0, "right": 90, "back": 180, "left": 270}


@pytest.fixture(scope="module")
def hook_atoms():
    return atoms(hook(), MODULES)


@pytest.fixture(scope="module")
def cross_atoms():
    return atoms(cross(), MODULES)


def ahead_of(found: set[str], place, heading) -> list[tuple[int, str]]:
    prefix = f"ahead({p(place)},{heading},"
    out = []
    for a in found:
        if a.startswith(prefix):
            d, q = a[len(prefix) : -1].split(",", 1)
            out.append((int(d), q))
    return sorted(out)


# -- ahead/4 -----------------------------------------------------------------------


def test_ahead_runs_down_the_corridor_and_stops_at_the_wall(hook_atoms):
    assert ahead_of(hook_atoms, A, 90) == [(0, p(A)), (1, p(B)), (2, p(C)), (3, p(D))]


def test_ahead_from_the_middle_and_backwards(hook_atoms):
    assert ahead_of(hook_atoms, C, 270) == [(0, p(C)), (1, p(B)), (2, p(A))]
    assert ahead_of(hook_atoms, C, 180) == [(0, p(C)), (1, p(F))]


def test_ahead_facing_a_wall_is_only_here(hook_atoms):
    assert ahead_of(hook_atoms, B, 0) == [(0, p(B))]
    assert ahead_of(hook_atoms, D, 90) == [(0, p(D))]


def test_ahead_does_not_turn_corners(hook_atoms):
    # from E facing 0 the corridor is E -> A; it does not bend east along the blue hall
    assert ahead_of(hook_atoms, E, 0) == [(0, p(E)), (1, p(A))]


# -- dirsee/4 ----------------------------------------------------------------------


@pytest.mark.parametrize("heading", [0, 90, 180, 270])
@pytest.mark.parametrize("rel", ["front", "left", "right", "back"])
def test_dirsee_floor_in_each_relative_direction(cross_atoms, heading, rel):
    """At the cross every direction has its own floor, so a swapped left/right shows."""
    expected = CROSS_FLOOR[(heading + OFFSET[rel]) % 360]
    seen = {a for a in cross_atoms if a.startswith(f"dirsee({p(CX)},{heading},{rel},floor(")}
    assert seen == {f"dirsee({p(CX)},{heading},{rel},floor({expected}))"}
    assert f"dirsee({p(CX)},{heading},{rel},path)" in cross_atoms
    assert f"dirsee({p(CX)},{heading},{rel},wall)" not in cross_atoms


def test_dirsee_left_and_right_by_the_heading_convention(cross_atoms):
    # facing 0 (towards y-1): the left is west (x-1), the right east (x+1)
    assert f"dirsee({p(CX)},0,left,floor(blue))" in cross_atoms
    assert f"dirsee({p(CX)},0,right,floor(brick))" in cross_atoms
    # facing 90 (towards x+1): the left is north (wood), the right south (grass)
    assert f"dirsee({p(CX)},90,left,floor(wood))" in cross_atoms
    assert f"dirsee({p(CX)},90,right,floor(grass))" in cross_atoms


@pytest.mark.parametrize(
    "heading, rel", [(0, "front"), (90, "left"), (180, "back"), (270, "right")]
)
def test_dirsee_picture_of_the_one_segment_that_has_one(cross_atoms, heading, rel):
    # only the wood segment X-N has a picture (fish); it lies at absolute heading 0
    assert f"dirsee({p(CX)},{heading},{rel},pic(fish))" in cross_atoms
    pics = {a for a in cross_atoms if a.startswith(f"dirsee({p(CX)},{heading},") and "pic(" in a}
    assert pics == {f"dirsee({p(CX)},{heading},{rel},pic(fish))"}


def test_dirsee_walls(hook_atoms):
    # B is a straight east-west hall: facing 0 the front and back are walls
    assert f"dirsee({p(B)},0,front,wall)" in hook_atoms
    assert f"dirsee({p(B)},0,back,wall)" in hook_atoms
    assert f"dirsee({p(B)},0,left,path)" in hook_atoms
    assert f"dirsee({p(B)},0,right,path)" in hook_atoms
    # a dead end: the one path, walls elsewhere
    assert f"dirsee({p(D)},90,back,floor(brick))" in hook_atoms
    for rel in ("front", "left", "right"):
        assert f"dirsee({p(D)},90,{rel},wall)" in hook_atoms
        assert f"dirsee({p(D)},90,{rel},path)" not in hook_atoms


def test_objsee_only_where_the_object_stands(hook_atoms, cross_atoms):
    objs = {a for a in hook_atoms if a.startswith("objsee(")}
    assert objs == {f"objsee({p(B)},lamp)", f"objsee({p(D)},chair)", f"objsee({p(F)},sofa)"}
    assert f"objsee({p(CW)},chair)" in cross_atoms
    assert f"objsee({p(CN)},chair)" not in cross_atoms


# -- pk/3: kinds of place ------------------------------------------------------------


def kinds(found, place, heading) -> set[str]:
    prefix = f"pk({p(place)},{heading},"
    return {a[len(prefix) : -1] for a in found if a.startswith(prefix)}


@pytest.mark.parametrize(
    "place, heading, expected",
    [
        (A, 90, {"corner", "intersection"}),  # halls meeting at a corner intersect too
        (A, 270, {"corner", "intersection", "end"}),  # wall ahead, path left (south), wall right
        (A, 0, {"corner", "intersection", "end"}),  # wall ahead, wall left, path right
        (B, 90, set()),  # a straight hall, looking along it
        (B, 0, {"tee", "end"}),  # facing the hall's side wall: paths left and right
        (C, 90, {"intersection"}),
        (C, 0, {"intersection", "tee", "end"}),  # the T proper: wall ahead, blue left, brick right
        (C, 180, {"intersection"}),
        (D, 90, {"deadend", "end"}),
        (D, 270, {"deadend"}),
        (E, 180, {"deadend", "end"}),
        (F, 0, {"deadend"}),
    ],
)
def test_kinds_of_place(hook_atoms, place, heading, expected):
    assert kinds(hook_atoms, place, heading) == expected


def test_four_way_is_an_intersection_never_a_tee(cross_atoms):
    for h in (0, 90, 180, 270):
        assert kinds(cross_atoms, CX, h) == {"intersection"}
