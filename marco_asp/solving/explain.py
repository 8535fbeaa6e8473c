"""Words for what a plan says: the condition kinds of ``unmet(K,C)`` and the markers of
``follow``'s plan lines, shared by ``follow --help``, the README and the HTML report so
that they say the same thing."""

from __future__ import annotations

import re

#: condition kind (asp/cas_conditions.lp, asp/verify.lp) -> what did not hold, in words
CONDITIONS = {
    "pre": 'the view where the step starts ("at the corner, turn")',
    "path": 'the hall it travels ("down the brick hall"): it did not start facing it',
    "while": "the hall all along the way: some segment travelled is not on it",
    "past": 'the landmark to pass ("past the sofa")',
    "toward": 'the view ahead when the travel starts ("toward the lamp")',
    "away": 'the view behind when the step ends ("away from the easel")',
    "post": 'the view where the step ends ("so that you face ...")',
    "until": 'the view the turn ends facing ("turn to face the hall")',
    "expect": 'the view a verify step checks ("you should see a chair")',
}

#: the markers at the end of a plan line, explained (follow --help, README)
MARKERS = {
    "(unmet: C)": "the step was carried out, but its condition C did not hold"
    " (C: " + ", ".join(CONDITIONS) + ")",
    "(relaxed)": "a travel whose count or until-view could not be met stopped elsewhere"
    " instead: at the end of the hall if it could (asp/recover.lp)",
    "(skipped)": "a step that could not be carried out at all was left out (asp/recover.lp)",
    "[MODULE] P -> Q": "an implicit action the text leaves unsaid, with the module that"
    " inferred it (implicit_turn, implicit_travel, explore, find)",
}


def condition_words(kind: str) -> str:
    """ "path" -> "the hall it travels (...)"; an unknown kind is returned as it is."""
    return CONDITIONS.get(kind, kind)


_STEP = re.compile(r"^s\((\d+),(\d+),(\d+)\)$")


def step_words(term: str) -> str:
    """ "s(3,1,2)" -> "sentence 3, step 2" (the reading is left out: one is chosen)."""
    m = _STEP.match(term.strip())
    return f"sentence {m.group(1)}, step {m.group(3)}" if m else term


def unmet_words(entry: str) -> str:
    """A run's "s(3,1,1):path" -> "sentence 3, step 1: the hall it travels (...) did
    not hold"."""
    term, _, kind = entry.rpartition(":")
    if not term:
        return condition_words(entry)
    return f"{step_words(term)}: {condition_words(kind)}"
