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
    Family(
        name="described goal: an object",
        meaning="the goal is described by an object out of sight: walk to it",
        drawn=Where(
            "comb",
            (0, 0, 90),
            (3, 1),
            (
                "position 2 is at the chair.",
                "pos 2 is at the chair.",
                "the chair is position 2.",
                "it is at the chair.",
                "at the chair.",
                "your goal is the chair.",
                "go to the chair.",
                "find the chair.",
            ),
        ),
        development=Where(
            "grid",
            (3, 5, 180),
            (1, 5),
            (
                "position 2 is at the coat rack.",
                "pos 2 is at the coat rack.",
                "the coat rack is position 2.",
                "it is at the coat rack.",
                "at the coat rack.",
                "your goal is the coat rack.",
                "go to the coat rack.",
                "find the coat rack.",
            ),
        ),
        serves="find_goal.lp (the search: walks to where it holds best), find.lp; lexicon DECL/POSN, 'goal'",
    ),
    Family(
        name="described goal: where two halls meet",
        meaning="the goal is described as where two halls meet: walk there",
        drawn=Where(
            "hook",
            (3, 0, 270),
            (0, 0),
            (
                "position 3 is at the corner of the blue and the wood halls.",
                "3 is where the blue hall meets the wood hall.",
                "the corner of the blue and the wood halls is position 3.",
                "it's at the corner of the wood and the blue floors.",
                "the corner where the blue and the wood floors meet.",
                "your goal is the corner of the blue and the wood halls.",
                "find the corner of the blue and the wood halls.",
            ),
        ),
        development=Where(
            "l",
            (23, 18, 0),
            (21, 23),
            (
                "position 3 is at the intersection of the yellow and the grey halls.",
                "3 is where the yellow hall meets the grey hall.",
                "the intersection of the yellow and the grey halls is position 3.",
                "it's at the intersection of the grey and the yellow floors.",
                "the intersection where the yellow and the grey floors meet.",
                "your goal is the intersection of the yellow and the grey halls.",
                "find the intersection of the yellow and the grey halls.",
            ),
        ),
        serves="find_goal.lp, views.lp (where halls meet); language/goals.py (the described goal, the subject test)",
    ),
    Family(
        name="described goal after a route that clearly misses it",
        meaning="after a short route, the goal is described elsewhere: search for it from the route's end",
        drawn=Where(
            "comb",
            (0, 0, 90),
            (3, 1),
            (
                "go forward one segment. I am not sure after that, but position 2 is at the chair.",
                "go forward one segment. from there I do not know, but 2 is at the chair.",
                "go forward one segment. after that it is at the chair.",
                "go forward one segment. from there, find the chair.",
                "go forward one segment. then go to the chair.",
                "go forward one segment. your goal is the chair.",
            ),
        ),
        development=Where(
            "l",
            (22, 17, 90),
            (21, 23),
            (
                "go forward one segment. I am not sure after that, but position 2 is at the intersection of the yellow and the grey halls.",
                "go forward one segment. from there I do not know, but 2 is where the yellow and grey halls meet.",
                "go forward one segment. after that it is at the intersection of the yellow and the grey halls.",
                "go forward one segment. from there, find the intersection of the yellow and the grey halls.",
                "go forward one segment. then go to the intersection of the yellow and the grey halls.",
                "go forward one segment. your goal is the intersection of the yellow and the grey halls.",
            ),
        ),
        serves="find_goal.lp (after a route: the route's end meets it or the costs choose a search); language/goals.py",
    ),
]
