"""asp/views.lp: when a view description holds, for each Where and each What.

A view is written as its conditions, e.g. "sees(V,floor(blue),front)"; the test
grounds world + perception + views over the map and asks for holds(V,P,H).
Maps and their drawings: tests/asp_maps.py.
"""

from __future__ import annotations

import pytest

from asp_facts import VIEW as V
from asp_facts import atoms, p, view_holds
from asp_maps import CE, CN, CS, CW, CX, A, B, C, D, E, cross, hook

MAPS = {"hook": hook(), "cross": cross()}


def holds(map_name: str, conds: str, place, heading) -> bool:
    return view_holds(MAPS[map_name], ("world", "perception", "views"), conds, place, heading)


CASES = [
    # -- objects --------------------------------------------------------------------
    ("cross", "sees(V,obj(chair),here).", CW, 90, True),
    ("cross", "sees(V,obj(chair),here).", CX, 270, False),
    ("cross", "sees(V,obj(chair),front).", CX, 270, True),  # one segment down
    ("cross", "sees(V,obj(chair),front).", CX, 0, False),
    ("cross", "sees(V,obj(chair),front).", CW, 90, False),  # front excludes here
    ("cross", "sees(V,obj(chair),ahead).", CW, 90, True),  # ahead includes here
    ("cross", "sees(V,obj(chair),ahead).", CX, 270, True),
    ("cross", "sees(V,obj(lamp),ahead).", CX, 270, False),
    ("hook", "sees(V,obj(chair),ahead).", A, 90, True),  # three segments down
    ("hook", "sees(V,obj(sofa),ahead).", A, 90, False),  # down a side hall: unseen
    # objects stand at places: one here is beside the follower, "to the left" / "on a
    # side" / "any"; to a side or behind it may also be seen down the corridor that
    # way (the chair stands at W, west of X)
    ("cross", "sees(V,obj(chair),left).", CW, 0, True),
    ("cross", "sees(V,obj(chair),right).", CW, 0, True),
    ("cross", "sees(V,obj(chair),back).", CW, 0, True),
    ("cross", "sees(V,obj(chair),side).", CW, 0, True),
    ("cross", "sees(V,obj(chair),any).", CW, 0, True),
    ("cross", "sees(V,obj(chair),any).", CX, 0, False),
    ("cross", "sees(V,obj(chair),left).", CX, 0, True),
    ("cross", "sees(V,obj(chair),side).", CX, 0, True),
    ("cross", "sees(V,obj(chair),side).", CX, 180, True),
    ("cross", "sees(V,obj(chair),right).", CX, 180, True),
    ("cross", "sees(V,obj(chair),back).", CX, 90, True),
    ("cross", "sees(V,obj(chair),right).", CX, 0, False),
    ("cross", "sees(V,obj(chair),side).", CX, 90, False),  # ahead, not to a side
    ("hook", "sees(V,obj(sofa),right).", C, 90, True),  # down the side hall to F
    ("hook", "sees(V,obj(sofa),right).", B, 90, False),
    # -- floors in each direction (facing 0 at X: wood front, blue left, brick right,
    #    grass back) ------------------------------------------------------------------
    ("cross", "sees(V,floor(wood),front).", CX, 0, True),
    ("cross", "sees(V,floor(blue),front).", CX, 0, False),
    ("cross", "sees(V,floor(blue),left).", CX, 0, True),
    ("cross", "sees(V,floor(blue),right).", CX, 0, False),
    ("cross", "sees(V,floor(brick),right).", CX, 0, True),
    ("cross", "sees(V,floor(grass),back).", CX, 0, True),
    ("cross", "sees(V,floor(brick),side).", CX, 0, True),
    ("cross", "sees(V,floor(blue),side).", CX, 0, True),
    ("cross", "sees(V,floor(grass),side).", CX, 0, False),  # behind is not a side
    ("cross", "sees(V,floor(grass),any).", CX, 0, True),
    ("cross", "sees(V,floor(grass),here).", CX, 90, True),
    ("cross", "sees(V,floor(gravel),any).", CX, 0, False),
    ("cross", "sees(V,floor(blue),left).", CX, 180, False),  # facing 180 blue is right
    ("cross", "sees(V,floor(blue),right).", CX, 180, True),
    # floors down the corridor: the segment ahead or a side path at a place ahead
    ("hook", "sees(V,floor(brick),ahead).", A, 90, True),  # C's front, 2 places on
    ("hook", "sees(V,floor(grass),ahead).", A, 90, True),  # C's side path south
    ("hook", "sees(V,floor(grass),ahead).", B, 270, False),
    ("hook", "sees(V,floor(wood),ahead).", B, 90, False),
    # -- pictures -----------------------------------------------------------------------
    ("cross", "sees(V,pic(fish),front).", CX, 0, True),
    ("cross", "sees(V,pic(fish),front).", CX, 90, False),
    ("cross", "sees(V,pic(fish),left).", CX, 90, True),
    ("hook", "sees(V,pic(tower),ahead).", A, 90, True),  # B -> C has the tower
    ("hook", "sees(V,pic(tower),ahead).", C, 90, False),
    ("hook", "sees(V,pic(butterfly),ahead).", C, 90, True),  # C's side path F
    ("hook", "sees(V,pic(fish),here).", B, 90, True),  # behind, remembered
    # -- paths and walls -----------------------------------------------------------------
    ("hook", "sees(V,wall,front).", B, 0, True),
    ("hook", "sees(V,wall,front).", B, 90, False),
    ("hook", "sees(V,path,left).", B, 0, True),
    ("hook", "sees(V,path,right).", B, 0, True),
    ("hook", "sees(V,path,back).", B, 0, False),
    ("hook", "sees(V,wall,back).", B, 0, True),
    ("hook", "sees(V,path,side).", C, 90, True),  # south side path F
    ("hook", "sees(V,path,side).", B, 90, False),
    ("hook", "sees(V,wall,side).", B, 90, True),
    ("hook", "sees(V,wall,any).", A, 90, True),
    ("cross", "sees(V,wall,any).", CX, 0, False),
    ("hook", "sees(V,wall,here).", D, 90, True),  # facing the end wall
    ("hook", "sees(V,wall,here).", D, 270, False),
    ("hook", "sees(V,path,ahead).", A, 90, True),
    ("hook", "sees(V,path,front).", D, 90, False),
    ("hook", "sees(V,path,here).", D, 90, True),  # the one path, behind
    # -- kinds of place -------------------------------------------------------------------
    ("hook", "sees(V,intersection,here).", C, 90, True),
    ("hook", "sees(V,intersection,here).", B, 90, False),
    ("hook", "sees(V,intersection,front).", A, 90, True),  # C, two places on
    ("hook", "sees(V,intersection,ahead).", A, 90, True),
    ("hook", "sees(V,intersection,ahead).", D, 270, True),
    ("hook", "sees(V,intersection,ahead).", B, 270, True),  # A, a corner, is one too
    ("hook", "sees(V,corner,here).", A, 90, True),
    ("hook", "sees(V,corner,here).", B, 90, False),
    ("hook", "sees(V,corner,ahead).", C, 270, True),
    ("hook", "sees(V,corner,ahead).", A, 90, True),  # ahead includes here: A
    ("hook", "sees(V,deadend,here).", D, 270, True),
    ("hook", "sees(V,deadend,ahead).", A, 90, True),
    ("hook", "sees(V,deadend,ahead).", C, 180, True),  # F
    ("hook", "sees(V,deadend,ahead).", E, 0, True),  # E itself (A is a corner)
    ("hook", "sees(V,tee,here).", C, 0, True),
    ("hook", "sees(V,tee,here).", C, 90, False),
    ("hook", "sees(V,tee,here).", A, 270, False),  # path only on one side
    ("hook", "sees(V,end,here).", D, 90, True),
    ("hook", "sees(V,end,here).", D, 270, False),
    ("hook", "sees(V,end,ahead).", A, 90, True),  # D facing 90
    ("hook", "sees(V,end,front).", B, 90, True),
    ("hook", "sees(V,end,any).", E, 180, True),
    # -- unsees and conjunctions ------------------------------------------------------------
    ("cross", "unsees(V,obj(chair),here).", CW, 0, False),
    ("cross", "unsees(V,obj(chair),here).", CX, 0, True),
    ("cross", "unsees(V,floor(blue),front).", CX, 0, True),
    ("cross", "unsees(V,floor(blue),front).", CX, 270, False),
    ("cross", "unsees(V,wall,any).", CX, 0, True),
    ("hook", "sees(V,obj(chair),here). sees(V,end,here).", D, 90, True),
    ("hook", "sees(V,obj(chair),here). sees(V,end,here).", D, 270, False),
    ("hook", "sees(V,obj(chair),here). sees(V,floor(blue),back).", D, 90, False),
    ("hook", "sees(V,intersection,here). unsees(V,path,left).", C, 90, True),
    ("hook", "sees(V,intersection,here). unsees(V,path,right).", C, 90, False),
    (
        "cross",
        "sees(V,floor(wood),front). sees(V,floor(blue),left). "
        "sees(V,floor(brick),right). sees(V,floor(grass),back).",
        CX,
        0,
        True,
    ),
    ("cross", "sees(V,floor(wood),front). sees(V,floor(blue),right).", CX, 0, False),
]


@pytest.mark.parametrize(
    "map_name, conds, place, heading, expected",
    CASES,
    ids=[f"{c[0]}-{c[1]}@{c[2][0]},{c[2][1]},{c[3]}" for c in CASES],
)
def test_view_holds(map_name, conds, place, heading, expected):
    assert holds(map_name, conds, place, heading) is expected


def test_a_view_holds_at_exactly_the_matching_poses():
    facts = f"view({V}). sees({V},floor(blue),front)."
    found = atoms(cross(), ("world", "perception", "views"), facts)
    poses = {a for a in found if a.startswith(f"holds({V},")}
    # blue floor in front: at X facing 270 (towards W), at W facing 90 (towards X)
    assert poses == {f"holds({V},{p(CX)},270)", f"holds({V},{p(CW)},90)"}


def test_views_are_independent():
    facts = (
        "view(v(1,1,1)). sees(v(1,1,1),obj(lamp),here). "
        "view(v(1,1,2)). sees(v(1,1,2),obj(chair),here)."
    )
    found = atoms(cross(), ("world", "perception", "views"), facts)
    assert f"holds(v(1,1,1),{p(CS)},0)" in found
    assert f"holds(v(1,1,2),{p(CS)},0)" not in found
    assert f"holds(v(1,1,2),{p(CW)},0)" in found
    assert not any(a.startswith(f"holds(v(1,1,1),{p(q)},") for q in (CN, CE, CX, CW) for a in found)


def test_structure_ahead_includes_here_as_documented():
    # standing in the intersection C, looking east along the hall
    assert holds("hook", "sees(V,intersection,ahead).", C, 90)
