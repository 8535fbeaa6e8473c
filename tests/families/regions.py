"""Families of regions: a stretch of halls that share a floor, a picture or an object,
named by a region word ("area", "room", "section", "zone", "region", "part"), entered,
with an object in it or not in it, and "in this area" after entering one."""

from __future__ import annotations

from . import Family, Where

_SERVES = "regions.lp; lexicon structures.yaml (PLACE region); language/regions.py"

FAMILIES = [
    Family(
        name="region: entering it",
        meaning="walk to the nearest place of the region named",
        drawn=Where(
            "regions",
            (0, 0, 90),
            (3, 0),
            (
                "go to the brick area.",
                "walk into the brick region.",
                "head for the brick section.",
                "enter the brick zone.",
                "make your way to the part with brick floors.",
                "walk until you are in the brick room.",
            ),
        ),
        development=Where(
            "grid",
            (3, 8, 0),
            (3, 6),
            (
                "go to the pink area.",
                "walk into the pink region.",
                "head for the pink section.",
                "enter the pink zone.",
                "make your way to the part with pink floors.",
                "walk until you are in the pink room.",
            ),
        ),
        serves=_SERVES,
    ),
    Family(
        name="region: an object in it",
        meaning="the object of that kind that stands in the region, not the nearest one",
        drawn=Where(
            "regions",
            (2, 0, 270),
            (5, 0),
            (
                "go to the sofa in the brick area.",
                "find the sofa in the brick section.",
                "the sofa in the brick room is position 5.",
                "position 5 is at the sofa in the brick zone.",
                "it is at the sofa in the brick region.",
                "walk to the sofa that is in the brick part.",
            ),
        ),
        development=Where(
            "grid",
            (2, 8, 90),
            (1, 6),
            (
                "go to the easel in the pink area.",
                "find the easel in the pink section.",
                "the easel in the pink room is position 5.",
                "position 5 is at the easel in the pink zone.",
                "it is at the easel in the pink region.",
                "walk to the easel that is in the pink part.",
            ),
        ),
        serves=_SERVES + " (a region said of an object)",
    ),
    Family(
        name="region: not in it",
        meaning="the object of that kind that stands outside the region named",
        drawn=Where(
            "regions",
            (2, 0, 270),
            (5, 0),
            (
                "go to the sofa that is not in the blue area.",
                "find the sofa outside the blue area.",
                "position 5 is at the sofa, not in the blue area.",
                "it is at the sofa, but not in the blue section.",
                "the sofa not in the blue room is position 5.",
                "go to the other sofa, not the one in the blue zone.",
            ),
        ),
        development=Where(
            "grid",
            (2, 6, 270),
            (3, 8),
            (
                "go to the easel that is not in the pink area.",
                "find the easel outside the pink area.",
                "position 5 is at the easel, not in the pink area.",
                "it is at the easel, but not in the pink section.",
                "the easel not in the pink room is position 5.",
                "go to the other easel, not the one in the pink zone.",
            ),
        ),
        serves=_SERVES + " (unsees region; conditions.yaml outside)",
    ),
    Family(
        name="region: in this area",
        meaning="after entering a region, the object in this area is the one in it",
        drawn=Where(
            "regions",
            (2, 0, 270),
            (5, 0),
            (
                "go to the brick area. find the sofa in this area.",
                "walk into the brick region. the sofa in this area is position 5.",
                "enter the brick section. position 5 is at the sofa in this section.",
                "head for the brick zone. it is at the sofa in this zone.",
                "go to the brick area. go to the sofa in this area.",
            ),
        ),
        development=Where(
            "grid",
            (3, 5, 180),
            (1, 6),
            (
                "go to the pink area. find the easel in this area.",
                "walk into the pink region. the easel in this area is position 5.",
                "enter the pink section. position 5 is at the easel in this section.",
                "head for the pink zone. it is at the easel in this zone.",
                "go to the pink area. go to the easel in this area.",
            ),
        ),
        # "go to the brick room. the sofa in this room." (a place alone, after a route,
        # as the goal described) waits for issue 24 item 1, the described goals
        serves=_SERVES + " (the region of 'this area': the last one named)",
    ),
]
