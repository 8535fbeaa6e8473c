"""Labels -> steps: what each action of the inventory asks the planner for.

:func:`label_steps` is the one place where a labelled sentence becomes compound action
specifications (docs/crf.md, "The action inventory"): the steps and views of the
instruction model (:mod:`marco_asp.language.instructions`), which hands the planner
their typed facts (``docs/facts.md``).  A chunk's arguments come from its own tokens:

* a *count* is the first number, "twice"-like word or ordinal in the chunk;
* a *landmark* is what the chunk names after its last until-like word ("until",
  "to", "at", "reach", "see", ...) or, with none, anywhere in it: objects (seen where
  the follower stands, or in front when facing), floors (on the side the chunk names,
  else in any direction; in front when facing), pictures, and kinds of place
  (intersection, corner, dead end, T, end); a bare hall ("the second alley") is a
  place where a side path opens;
* a *path* is a floor named before that word ("down the red brick hall until ...");
* a landmark after "past" (up to the next until-like word) is passed on the way.
"""

from __future__ import annotations

from ...solving import facts as F
from ..instructions import Step, View
from .inventory import chunks
from .tokens import Tok

#: lexicon PLACE concepts that are kinds of place the views understand
_STRUCTURES = ("intersection", "corner", "deadend", "tee", "end")
#: words after which a chunk names where it ends or what it looks for
_GOAL_WORDS = {
    ("PREP", "until"),
    ("PREP", "to"),
    ("PREP", "into"),
    ("PREP", "at"),
    ("PREP", "when"),
    ("PREP", "toward"),
    ("PREP", "onto"),
    ("VERB", "reach"),
    ("VERB", "see"),
    ("VERB", "face"),
}


def _count(toks: list[Tok]) -> int | None:
    for t in toks:
        if t.cat in ("NUM", "TIMES", "ORD") and t.concept.lstrip("-").isdigit():
            n = int(t.concept)
            if n >= 1:
                return n
    return None


def _says_end(toks: list[Tok]) -> bool:
    return any(
        (t.cat == "PLACE" and t.concept == "end")
        or t.cat == "ENDPHRASE"
        or (t.cat == "ORD" and t.concept == "-1")
        for t in toks
    )


def split_goal(toks: list[Tok]) -> tuple[list[Tok], list[Tok]]:
    """(tokens before the chunk's last until-like word, tokens after it)."""
    cut = None
    for i, t in enumerate(toks):
        if (t.cat, t.concept) in _GOAL_WORDS:
            cut = i
    if cut is None:
        return [], toks
    return toks[:cut], toks[cut + 1 :]


def landmark(toks: list[Tok], facing: bool) -> View | None:
    atoms = []
    for i, t in enumerate(toks):
        side = next(
            (
                u.concept
                for u in toks[i + 1 : i + 4]
                if u.cat in ("SIDE", "DIR") and u.concept in ("left", "right")
            ),
            None,
        )
        if t.cat == "OBJ":
            atoms.append(("sees", F.Obj(t.concept), "front" if facing else "here"))
        elif t.cat == "FLOOR":
            atoms.append(("sees", F.Floor(t.concept), "front" if facing else side or "any"))
        elif t.cat == "PIC":
            atoms.append(("sees", F.Pic(t.concept), "front" if facing else "any"))
        elif t.cat == "PLACE" and t.concept in _STRUCTURES and not facing:
            atoms.append(("sees", F.Thing(t.concept), "here"))
    if not atoms and not facing and any(t.cat == "PATH" for t in toks):
        # "to the second alley": a place where a side path opens
        atoms.append(("sees", F.Thing("path"), "side"))
    unique = tuple(dict.fromkeys(atoms))
    return View(unique) if unique else None


def _path(toks: list[Tok]) -> View | None:
    floors = tuple(
        dict.fromkeys(("sees", F.Floor(t.concept), "front") for t in toks if t.cat == "FLOOR")
    )
    return View(floors) if floors else None


def split_past(toks: list[Tok]) -> tuple[list[Tok], list[Tok]]:
    """(the chunk without its "past X" phrase, the tokens of X): "past" up to the next
    until-like word or the chunk's end."""
    start = next((i for i, t in enumerate(toks) if (t.cat, t.concept) == ("PREP", "past")), None)
    if start is None:
        return toks, []
    end = next(
        (i for i in range(start + 1, len(toks)) if (toks[i].cat, toks[i].concept) in _GOAL_WORDS),
        len(toks),
    )
    return toks[:start] + toks[end:], toks[start + 1 : end]


def _until_count(toks: list[Tok]) -> int | None:
    """ "the second intersection", "two alleys": an ordinal, or a number before a hall or
    a kind of place, counts the places where the view holds (a number of segments,
    "two blocks to the lamp", does not)."""
    for i, t in enumerate(toks):
        nxt = toks[i + 1] if i + 1 < len(toks) else None
        if t.cat == "ORD" or (t.cat == "NUM" and nxt is not None and nxt.cat in ("PATH", "PLACE")):
            n = _count([t])
            if n:
                return n
    return None


def _travel(toks: list[Tok], action: str) -> Step:
    step = Step("travel")
    toks, passed = split_past(toks)
    past = landmark(passed, facing=False)
    if past is not None:
        step.args["past"] = past
    before, after = split_goal(toks)
    path = _path(before if before or action == "TRAVEL_UNTIL" else toks)
    if path is not None:
        step.args["path"] = path
    if action == "TRAVEL_COUNT":
        step.args["count"] = _count(toks) or 1
    elif action == "TRAVEL_END":
        step.args["until"] = View((("sees", F.Thing("end"), "here"),))
    elif action == "TRAVEL_UNTIL":
        view = landmark(after, facing=False)
        if view is not None:
            step.args["until"] = view
            n = _until_count(toks)
            if n and n > 1:
                step.args["count"] = n
    return step


def chunk_steps(action: str, toks: list[Tok]) -> list[Step]:
    """The steps of one labelled chunk (docs/crf.md)."""
    if action in ("TURN_LEFT", "TURN_RIGHT", "TURN_AROUND"):
        return [Step("turn", {"direction": action.split("_")[1].lower()})]
    if action == "FACE":
        view = landmark(split_goal(toks)[1], facing=True)
        return [Step("turn", {"until": view} if view else {})]
    if action in ("TAKE_LEFT", "TAKE_RIGHT"):
        side = action.split("_")[1].lower()
        if _says_end(toks):
            travel = Step("travel", {"until": View((("sees", F.Thing("end"), "here"),))})
        else:
            travel = Step("travel", {"until": View((("sees", F.Thing("path"), side),))})
            n = _count(toks)
            if n and n > 1:
                travel.args["count"] = n
        return [travel, Step("turn", {"direction": side})]
    if action.startswith("TRAVEL"):
        return [_travel(toks, action)]
    if action == "GOAL":
        n = next((int(t.concept) for t in toks if t.cat == "NUM"), None)
        return [Step("declare", {"goal": n} if n else {})]
    raise ValueError(f"unknown action {action!r}")


def label_steps(tokens: list[Tok], labels: list[str]) -> list[Step]:
    """The compound action specifications of a labelled sentence, chunk by chunk."""
    steps: list[Step] = []
    for c in chunks(labels):
        steps += chunk_steps(c.action, tokens[c.start : c.end])
    return steps
