"""Drawn maps of the paraphrase families, beside those of tests/asp_maps.py.

``DRAWN`` names every drawn map a family may use.  A map added for a family is drawn in
a comment above its builder, as in tests/asp_maps.py.
"""

from __future__ import annotations

from asp_maps import comb, cross, hall, hook, make_map
from marco_asp.world.maps import Map

# -- REGIONS: a blue region (fish pictures on its west half) and a brick region --------
#
#        x=0       x=1       x=2       x=3       x=4       x=5
# y=0    A ------- B ------- C ------- D ------- E ------- F
#     (sofa) blue,fish blue,fish  blue     brick     brick   (sofa)
#                  |                   |
#                  | blue              | brick
# y=1              G (lamp)            H (lamp)
#
# blue region: A B C D G; brick region: D E F H (D, where the floors change, is in both);
# fish region: A B C.  A (0,0), F (5,0), G (1,1), H (3,1) are dead ends.


def regions() -> Map:
    return make_map(
        "regions",
        {
            (0, 0): "sofa",
            (1, 0): None,
            (2, 0): None,
            (3, 0): None,
            (4, 0): None,
            (5, 0): "sofa",
            (1, 1): "lamp",
            (3, 1): "lamp",
        },
        [
            ((0, 0), (1, 0), "blue", "fish"),
            ((1, 0), (2, 0), "blue", "fish"),
            ((2, 0), (3, 0), "blue", None),
            ((3, 0), (4, 0), "brick", None),
            ((4, 0), (5, 0), "brick", None),
            ((1, 0), (1, 1), "blue", None),
            ((3, 0), (3, 1), "brick", None),
        ],
    )


# -- PLAIN: a T with a plain (concrete) hall east and a wood hall north -----------------
#
#        x=0       x=1       x=2
# y=0              N
#                  | wood
# y=1    W ------- X ------- E
#          blue     concrete
#
# W (0,1), N (1,0), E (2,1) dead ends; X (1,1) a T.


def plain() -> Map:
    return make_map(
        "plain",
        {(0, 1): None, (1, 1): None, (2, 1): None, (1, 0): None},
        [
            ((0, 1), (1, 1), "blue", None),
            ((1, 1), (2, 1), "concrete", None),
            ((1, 1), (1, 0), "wood", None),
        ],
    )


DRAWN = {
    "comb": comb,
    "cross": cross,
    "hall": hall,
    "hook": hook,
    "regions": regions,
    "plain": plain,
}
