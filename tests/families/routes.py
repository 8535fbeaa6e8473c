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
    Family(
        name="terse route",
        meaning="a bare direction, 'forward' or 'one segment' continues the route like the sentence before it",
        drawn=Where(
            "comb",
            (0, 0, 90),
            (1, 1, 180),
            (
                "walk to the first intersection. turn right. go forward one segment.",
                "walk to the first intersection. right. forward one segment.",
                "walk to the first intersection, then right, then forward one segment.",
                "first intersection. right. one segment forward.",
                "go to the first intersection. then right. then one segment.",
                "walk to the first intersection and turn right. forward.",
            ),
        ),
        development=Where(
            "grid",
            (1, 9, 0),
            (0, 7, 270),
            (
                "walk to the lamp. turn left. go forward one segment.",
                "walk to the lamp. left. forward one segment.",
                "walk to the lamp, then left, then forward one segment.",
                "the lamp. left. one segment forward.",
                "go to the lamp. then left. then one segment.",
                "walk to the lamp and turn left. forward.",
            ),
        ),
        serves="language/clauses.py (a bare direction: take_turn_clause; continue_travel), language/travel.py (distance_only: a distance alone), language/frames.py (a number before 'more' counts its unit); find_goal.lp (named/1: a place named alone is the way on); infer_travel.lp, cas_travel.lp (count)",
    ),
    Family(
        name="the second left",
        meaning="turn left at the second place where the left opens",
        drawn=Where(
            "comb",
            (5, 0, 270),
            (1, 0, 180),
            (
                "take the second left.",
                "make the 2nd left.",
                "turn left at the second intersection.",
                "turn left at the 2nd intersection.",
                "make a left at the second intersection.",
                "the second left.",
                "take your second left.",
            ),
        ),
        development=Where(
            "grid",
            (0, 5, 180),
            (0, 7, 90),
            (
                "take the second left.",
                "make the 2nd left.",
                "turn left at the second intersection.",
                "turn left at the 2nd intersection.",
                "make a left at the second intersection.",
                "the second left.",
                "take your second left.",
            ),
        ),
        serves="lexicon numbers.yaml (ORD 2nd, second); language/clauses.py (take_turn_clause, pre_count); infer_travel.lp (count >= 2: not where the turn begins)",
    ),
    Family(
        name="until you reach / get to / come to / see / hit",
        meaning="travel ahead to the object",
        drawn=Where(
            "comb",
            (0, 0, 90),
            (5, 0, 90),
            (
                "walk forward until you reach the sofa.",
                "walk forward until you get to the sofa.",
                "walk forward until you come to the sofa.",
                "walk forward until you see the sofa beside you.",
                "walk forward until you hit the sofa.",
                "walk forward till you arrive at the sofa.",
            ),
        ),
        development=Where(
            "grid",
            (0, 5, 180),
            (0, 11, 180),
            (
                "walk forward until you reach the coat rack.",
                "walk forward until you get to the coat rack.",
                "walk forward until you come to the coat rack.",
                "walk forward until you see the coat rack beside you.",
                "walk forward until you hit the coat rack.",
                "walk forward till you arrive at the coat rack.",
            ),
        ),
        serves="lexicon conditions.yaml (until, till), verbs.yaml (reach: reach, get to, come to, hit, arrive at); language/frames.py (the condition's own verb); cas_travel.lp (until)",
    ),
    Family(
        name="terse route: a hall named after then",
        meaning="after a turn, 'then X' with X a floor or hall goes down it to its end",
        drawn=Where(
            "comb",
            (1, 1, 0),
            (0, 0, 270),
            (
                "go forward one segment. left. then blue.",
                "go forward one segment. turn left. then the blue hall.",
                "go forward one segment, then left, then blue.",
                "one segment forward. left. then down the blue hall.",
                "go forward one segment. turn left. then follow the blue hall to its end.",
            ),
        ),
        development=Where(
            "grid",
            (2, 9, 0),
            (0, 8, 270),
            (
                "go forward one segment. left. then gravel.",
                "go forward one segment. turn left. then the gravel hall.",
                "go forward one segment, then left, then gravel.",
                "one segment forward. left. then down the gravel hall.",
                "go forward one segment. turn left. then follow the gravel hall to its end.",
            ),
        ),
        serves="language/clauses.py (continue_travel: a hall after 'then' is the way on, along it); cas_travel.lp (path)",
    ),
]
