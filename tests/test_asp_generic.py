"""asp/generic.lp: a generic thing ("a piece of furniture", "an object") is any object,
here, down the corridor or down the corridor to one side -- on the COMB map (drawn in
tests/asp_maps.py):

        A ------- B ------- L ------- Z ------- Y ------- F
          blue      blue      blue      brick     brick   (sofa)
                  |       (lamp)     |(easel)
                  | wood             | wood
                  G                  H (chair)
"""

from __future__ import annotations

import pytest

from asp_facts import VIEW as V
from asp_facts import atoms, view_holds
from asp_maps import comb

MODULES = ("world", "perception", "views", "generic")
A, B, L, Z, Y, F, G, H = (0, 0), (1, 0), (2, 0), (3, 0), (4, 0), (5, 0), (1, 1), (3, 1)


def holds(conds: str, place, heading, modules=MODULES) -> bool:
    return view_holds(comb(), modules, conds, place, heading)


CASES = [
    ("sees(V,obj(thing),here).", L, 90, True),  # the lamp
    ("sees(V,obj(thing),here).", Z, 0, True),  # the easel
    ("sees(V,obj(thing),here).", B, 90, False),  # nothing stands at B
    ("sees(V,obj(thing),front).", A, 90, True),  # the lamp down the hall
    ("sees(V,obj(thing),front).", B, 270, False),  # only A, empty, that way
    ("sees(V,obj(thing),front).", G, 0, False),  # B, then a wall
    ("sees(V,obj(thing),right).", Z, 90, True),  # the chair down the side hall
    ("sees(V,obj(thing),left).", B, 90, False),  # G: nothing down the side hall
    ("sees(V,obj(thing),ahead).", Y, 90, True),  # the sofa
    ("unsees(V,obj(thing),here).", B, 90, True),
    ("unsees(V,obj(thing),here).", F, 90, False),
]


@pytest.mark.parametrize(("conds", "place", "heading", "expected"), CASES)
def test_a_generic_thing_is_any_object(conds, place, heading, expected):
    assert holds(conds, place, heading) is expected


def test_nothing_is_grounded_for_a_text_without_generic_things():
    got = atoms(comb(), MODULES, f"view({V}). sees({V},obj(lamp),front).")
    assert not any(a.startswith(("some_object(", "generic_named")) for a in got)


def test_a_named_object_is_not_any_object():
    assert not holds("sees(V,obj(chair),here).", L, 90)
