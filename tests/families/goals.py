"""Families of described goals: where the text says what the goal looks like."""

from __future__ import annotations

from . import Family, Where

FAMILIES = [
    Family(
        name="a described goal after a route that ends there",
        meaning="walk to a landmark; the goal is there (the route's end meets the description)",
        drawn=Where(
            "comb",
            (0, 0, 90),
            (3, 0),
            (
                "walk to the easel. this is position 2.",
                "walk to the easel. position 2 is at the easel.",
                "walk to the easel. pos 2 is the intersection with the easel.",
                "walk to the easel. it is at the easel.",
                "walk to the easel. the easel is position 2.",
                "walk to the easel. your goal is the easel.",
                "walk to the easel. the intersection with the easel.",
            ),
        ),
        development=Where(
            "grid",
            (1, 9, 0),
            (1, 7),
            (
                "walk to the lamp. this is position 2.",
                "walk to the lamp. position 2 is at the lamp.",
                "walk to the lamp. pos 2 is the intersection with the lamp.",
                "walk to the lamp. it is at the lamp.",
                "walk to the lamp. the lamp is position 2.",
                "walk to the lamp. your goal is the lamp.",
                "walk to the lamp. the intersection with the lamp.",
            ),
        ),
        serves="cas_travel.lp (until), verify.lp (declare), find_goal.lp (stays where it holds)",
    ),
]
