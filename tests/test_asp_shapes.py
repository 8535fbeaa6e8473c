"""asp/shapes.lp: the shapes of places directors name -- inside a hall, a kind of place
seen down a side corridor (a dead-end branch), the long and the short way, between
two things -- on the BRANCH map (drawn in tests/asp_maps.py):

        W ------- M ------- N ------- X ------- Z        a blue hall, walls at W and Z
     (lamp)       |                 (chair)
                  S                                      a grass branch, dead end at S
"""

from __future__ import annotations

import pytest

from asp_facts import view_holds
from asp_maps import BM, BN, BS, BW, BX, BZ, branch

MODULES = ("world", "perception", "views", "shapes")


def holds(conds: str, place, heading, modules=MODULES) -> bool:
    return view_holds(branch(), modules, conds, place, heading)


CASES = [
    # inside a hall, not at its end ("in the middle of the hall")
    ("sees(V,middle,here).", BN, 90, True),
    ("sees(V,middle,here).", BN, 0, False),  # facing a wall: across the hall
    ("sees(V,middle,here).", BW, 90, False),  # the hall's end is behind
    ("sees(V,middle,front).", BW, 90, True),  # M, N, X lie inside it
    ("sees(V,middle,front).", BX, 90, False),  # only Z, the end, is ahead
    # a dead end down a side corridor: the branch, and the hall it opens from
    ("sees(V,deadend,right).", BM, 90, True),
    ("sees(V,deadend,left).", BM, 90, False),
    ("sees(V,deadend,left).", BM, 270, True),
    ("sees(V,deadend,side).", BM, 270, True),
    ("sees(V,deadend,side).", BN, 90, False),  # walls on both sides
    ("sees(V,deadend,here).", BM, 90, False),  # M itself is no dead end
    ("sees(V,deadend,here).", BS, 0, True),
    ("sees(V,tee,back).", BS, 180, True),  # behind S: M, a T seen from the branch
    # the long and the short way of a hall, and a short branch off a longer hall
    ("sees(V,long,front).", BM, 90, True),  # 3 segments ahead, 1 behind
    ("sees(V,long,front).", BM, 270, False),
    ("sees(V,short,front).", BM, 270, True),
    ("sees(V,short,back).", BM, 90, True),  # behind, 1 segment: the shorter end
    ("sees(V,long,front).", BN, 90, False),  # 2 and 2: neither is longer
    ("sees(V,short,front).", BN, 90, False),
    ("sees(V,short,right).", BM, 90, True),  # the branch: 1 against the hall's 3
    ("sees(V,long,right).", BM, 90, False),
    ("sees(V,short,side).", BM, 270, True),
    ("sees(V,long,front).", BM, 180, False),  # facing the branch, a wall behind: it is
    ("sees(V,short,front).", BM, 180, True),  # ... measured against the hall across
    ("sees(V,long,back).", BS, 0, False),  # at the dead end: the one way out is
    ("sees(V,long,front).", BS, 0, True),  # ... the longer (walls every other way)
    ("sees(V,long,ahead).", BM, 90, True),  # "ahead" of a length: the way in front
    # between two things, one each way along the hall
    ("sees(V,between(obj(lamp),obj(chair)),here).", BN, 0, True),  # any heading at N
    ("sees(V,between(obj(chair),obj(lamp)),here).", BM, 90, True),
    ("sees(V,between(obj(lamp),obj(chair)),here).", BX, 90, False),  # the chair is here
    ("sees(V,between(obj(thing),obj(thing)),here).", BN, 90, True),  # any two objects
    ("sees(V,between(obj(thing),obj(thing)),here).", BW, 90, False),  # the lamp is here
    ("sees(V,between(obj(lamp),obj(chair)),here).", BZ, 270, False),  # both one way
    ("sees(V,between(obj(lamp),obj(chair)),here).", BS, 0, False),
    ("sees(V,between(obj(lamp),end),here).", BN, 90, True),  # Z's wall east
    ("sees(V,between(obj(lamp),end),here).", BW, 90, False),
]


@pytest.mark.parametrize("conds,place,heading,expected", CASES)
def test_shape(conds, place, heading, expected):
    assert holds(conds, place, heading) is expected


def test_without_shapes_a_side_kind_of_place_is_not_read_as_here():
    # views.lp alone reads kinds of place here or down the corridor ahead only
    assert not holds("sees(V,deadend,right).", BM, 90, ("world", "perception", "views"))
    assert holds("sees(V,intersection,here).", BM, 90, ("world", "perception", "views"))
