"""Families of route forms: counts, until-views, turns at a counted place."""

from __future__ import annotations

from . import Family, Where

FAMILIES = [
    Family(
        name="counts in words and digits",
        meaning="travel three segments ahead",
        drawn=Where(
            "hall",
            (0, 0, 90),
            (3, 0, 90),
            (
                "go forward three segments.",
                "go forward 3 segments.",
                "walk three blocks.",
                "walk 3 blocks.",
                "move forward three times.",
                "go 3 spaces forward.",
            ),
        ),
        development=Where(
            "grid",
            (0, 5, 180),
            (0, 8, 180),
            (
                "go forward three segments.",
                "go forward 3 segments.",
                "walk three blocks.",
                "walk 3 blocks.",
                "move forward three times.",
                "go 3 spaces forward.",
            ),
        ),
        serves="lexicon numbers.yaml, structures.yaml (UNIT); cas_travel.lp (count)",
    ),
]
