"""asp/routes.lp on hand-made maps: the fewest legs and segments between places.

The hook map (tests/asp_maps.py):

       x=0       x=1       x=2       x=3
y=0    A ------- B ------- C ------- D
       |                   |
y=1    E                   F

and the wind map, whose dead end E is four legs from A (one more than a search walks):

       x=0       x=1       x=2
y=0    A ------- B
                 |
y=1    G ------- C ------- D
                           |
y=2                        E

Headings: 0 up, 90 right, 180 down, 270 left.
"""

from __future__ import annotations

import re

import pytest

from asp_facts import atoms, p
from asp_maps import WA, WE, A, B, C, D, E, F, hook, wind
from marco_asp.solving.planner import Planner

MODULES = ("world", "perception", "routes")


@pytest.fixture(scope="module")
def hook_atoms():
    return atoms(hook(), MODULES)


def test_a_leg_is_a_straight_travel_down_one_corridor(hook_atoms):
    for there in (B, C, D, E):
        assert f"leg({p(A)},{p(there)})" in hook_atoms
    assert f"leg({p(A)},{p(F)})" not in hook_atoms  # round the corner at C
    assert f"leg({p(A)},{p(A)})" not in hook_atoms


@pytest.mark.parametrize(
    "start, place, heading, legs",
    [
        (A, D, 90, 1),  # straight down the hall
        (E, D, 90, 2),  # up to A, then along the hall
        (D, F, 180, 2),  # back to C, then down to F
        (E, F, 180, 3),  # up to A, along to C, down to F
        (A, A, 270, 2),  # out along the hall and back, arriving facing west
    ],
)
def test_legs_to_a_pose_are_the_fewest_arriving_along_its_heading(
    hook_atoms, start, place, heading, legs
):
    found = {a for a in hook_atoms if a.startswith(f"legs_to({p(start)},{p(place)},{heading},")}
    assert found == {f"legs_to({p(start)},{p(place)},{heading},{legs})"}


def test_no_route_arrives_where_no_corridor_leads(hook_atoms):
    # F is reached only southwards (from C): arriving facing north is impossible
    assert not any(a.startswith(f"legs_to({p(E)},{p(F)},0,") for a in hook_atoms)


def test_legs_near_a_place_arrive_along_any_heading(hook_atoms):
    assert f"legs_near({p(A)},{p(B)},1)" in hook_atoms
    assert f"legs_near({p(E)},{p(F)},3)" in hook_atoms
    assert f"legs_near({p(A)},{p(A)},2)" in hook_atoms


@pytest.mark.parametrize(
    "start, place, segments",
    [
        (A, A, 0),
        (A, B, 1),
        (E, F, 4),
        (D, E, 4),
        (F, D, 2),
    ],
)
def test_walk_dist_is_the_shortest_walk(hook_atoms, start, place, segments):
    found = {a for a in hook_atoms if a.startswith(f"walk_dist({p(start)},{p(place)},")}
    assert found == {f"walk_dist({p(start)},{p(place)},{segments})"}


def test_every_pair_of_places_has_one_distance(hook_atoms):
    pairs = [
        re.match(r"walk_dist\((p\(\d+,\d+\)),(p\(\d+,\d+\))", a).groups()
        for a in hook_atoms
        if a.startswith("walk_dist(")
    ]
    assert len(pairs) == len(set(pairs)) == 6 * 6


def test_a_search_walks_at_most_three_legs_but_any_distance():
    found = atoms(wind(), MODULES)
    # A -> B -> C -> D -> E: four legs, four segments
    assert not any(a.startswith(f"legs_to({p(WA)},{p(WE)},") for a in found)
    assert not any(a.startswith(f"legs_near({p(WA)},{p(WE)},") for a in found)
    assert f"walk_dist({p(WA)},{p(WE)},4)" in found


def test_a_grounding_receives_only_the_static_atoms_its_rules_read():
    planner = Planner(hook())
    names = {name for name, _ in planner.static_parts}
    assert {"legs_to", "legs_near", "walk_dist", "ahead", "dirsee"} <= names
    # routes.lp's steps towards its answers, and map facts only the static modules read
    assert not names & {"legs_to_any", "legs_near_any", "walk_any", "link", "floor"}
