"""Families of generic things ("a piece of furniture", "an object", "something": any
object), things counted past, a hall with no object, and the plain floor."""

from __future__ import annotations

from . import Family, Where

FIRST = (
    "walk forward until you reach a piece of furniture.",
    "go forward until you come to an object.",
    "walk ahead to the first item.",
    "go on until you get to something.",
    "walk until you reach a thing.",
    "move forward until you reach furniture.",
)
PAST_TWO = (
    "walk past the two objects.",
    "go past both pieces of furniture.",
    "walk forward past the two things.",
    "continue past the two items.",
    "go forward past two objects.",
    "walk on past the two pieces of furniture.",
)
NO_FURNITURE = (
    "turn into the side hall with no furniture.",
    "take the side hall that has no objects.",
    "turn down the hall with nothing in it.",
    "go into the hall without any furniture.",
    "take the empty side hall.",
    "turn into the side hall where there are no items.",
)
PLAIN = (
    "walk down the plain hall.",
    "follow the cement hall.",
    "go down the hall with no tiles.",
    "walk along the bare floor.",
    "take the concrete corridor.",
    "go down the hall with a plain floor.",
)

FAMILIES = [
    Family(
        name="generic thing: the first object ahead",
        meaning="travel to the first place ahead where any object stands",
        drawn=Where("comb", (0, 0, 90), (2, 0), FIRST),
        development=Where("grid", (3, 7, 270), (1, 7), FIRST),
        serves="generic.lp; lexicon objects.yaml (OBJ thing)",
    ),
    Family(
        name="generic things: past the two objects",
        meaning="travel past the second object ahead, one segment beyond it",
        drawn=Where("comb", (0, 0, 90), (4, 0), PAST_TWO),
        development=Where("grid", (0, 12, 0), (0, 9), PAST_TWO),
        serves="generic.lp; lexicon objects.yaml (OBJ thing); language/travel.py (past a count)",
    ),
    Family(
        name="generic negated: the hall with no furniture",
        meaning="at the side hall down which no object stands, turn to face down it",
        drawn=Where("comb", (0, 0, 90), (1, 0, 180), NO_FURNITURE),
        development=Where("grid", (0, 7, 180), (0, 9, 90), NO_FURNITURE),
        serves="generic.lp (unsees obj(thing)); language/generic.py; infer_travel.lp (pre)",
    ),
    Family(
        name="plain floor",
        meaning="travel along the plain (concrete) hall",
        drawn=Where("plain", (0, 1, 90), (2, 1, 90), PLAIN),
        development=Where("grid", (2, 5, 180), (2, 7, 180), PLAIN),
        serves="lexicon floors.yaml (concrete: plain, bare, cement, no tiles)",
    ),
]
