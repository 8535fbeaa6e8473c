"""asp/regions.lp: regions as the follower perceives them -- membership by a floor, a
picture or an object, a region seen in a direction, where a region ends and its middle
-- on the REGIONS map (drawn in tests/families/maps.py):

        A ------- B ------- C ------- D ------- E ------- F
     (sofa) blue,fish blue,fish  blue     brick     brick   (sofa)
                  | blue              | brick
                  G (lamp)            H (lamp)

blue region A B C D G, brick region D E F H (D in both), fish region A B C.
"""

from __future__ import annotations

import pytest

from asp_facts import VIEW as V
from asp_facts import atoms, view_holds
from families.maps import regions

MODULES = ("world", "perception", "views", "regions")
A, B, C, D, E, F, G, H = (0, 0), (1, 0), (2, 0), (3, 0), (4, 0), (5, 0), (1, 1), (3, 1)


def holds(conds: str, place, heading, modules=MODULES) -> bool:
    return view_holds(regions(), modules, conds, place, heading)


CASES = [
    # membership: a segment at the place has the floor (any heading)
    ("sees(V,region(floor(blue)),here).", A, 90, True),
    ("sees(V,region(floor(blue)),here).", G, 0, True),
    ("sees(V,region(floor(blue)),here).", F, 270, False),
    ("sees(V,region(floor(blue)),here).", D, 0, True),  # the boundary is in both
    ("sees(V,region(floor(brick)),here).", D, 0, True),
    ("sees(V,region(floor(brick)),here).", C, 90, False),
    ("sees(V,region(pic(fish)),here).", C, 90, True),  # fish on C's west segment
    ("sees(V,region(pic(fish)),here).", D, 270, False),
    # an object's region: where it stands and one segment away
    ("sees(V,region(obj(sofa)),here).", E, 0, True),
    ("sees(V,region(obj(sofa)),here).", D, 0, False),
    ("sees(V,region(obj(lamp)),any).", B, 90, True),
    # not in a region
    ("unsees(V,region(floor(blue)),here).", F, 90, True),
    ("unsees(V,region(floor(blue)),here).", D, 90, False),
    # a region seen in a direction: the path that way has its floor
    ("sees(V,region(floor(brick)),front).", D, 90, True),
    ("sees(V,region(floor(brick)),front).", D, 270, False),
    ("sees(V,region(floor(brick)),right).", D, 0, True),
    ("sees(V,region(floor(brick)),side).", D, 180, True),
    ("sees(V,region(floor(brick)),ahead).", A, 90, True),  # down the corridor
    ("sees(V,region(floor(brick)),ahead).", A, 270, False),  # a wall: nothing ahead
    ("sees(V,region(obj(sofa)),front).", C, 90, True),
    ("sees(V,region(obj(sofa)),left).", C, 0, True),  # west, down the hall
    # its end, walking through it: the region behind, not ahead
    ("sees(V,region_end(floor(blue)),here).", D, 90, True),  # brick ahead
    ("sees(V,region_end(floor(blue)),here).", C, 90, False),  # blue ahead
    ("sees(V,region_end(floor(brick)),here).", F, 90, True),  # a wall ahead
    ("sees(V,region_end(floor(blue)),here).", B, 0, True),  # G behind: the blue hall ends
    ("sees(V,region_end(floor(brick)),here).", H, 0, False),  # a wall behind: not walked in
    ("sees(V,region_end(pic(fish)),here).", C, 90, True),
    # its middle: the region ahead and behind
    ("sees(V,region_middle(floor(blue)),here).", B, 90, True),
    ("sees(V,region_middle(floor(blue)),here).", D, 90, False),
    ("sees(V,region_middle(floor(brick)),here).", E, 270, True),
    ("sees(V,region_middle(pic(fish)),here).", B, 270, True),
]


@pytest.mark.parametrize(("conds", "place", "heading", "expected"), CASES)
def test_region_views(conds, place, heading, expected):
    assert holds(conds, place, heading) is expected


def test_nothing_is_grounded_for_a_text_without_regions():
    facts = f"view({V}). sees({V},floor(blue),front)."
    got = atoms(regions(), MODULES, facts)
    assert not any(a.startswith(("in_region(", "region_named(", "feature_region(")) for a in got)


def test_without_the_module_a_region_view_never_holds():
    assert not holds("sees(V,region(floor(blue)),here).", A, 90, ("world", "perception", "views"))
