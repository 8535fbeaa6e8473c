"""Labels -> instruction facts: what each action of the inventory asks the planner for.

:func:`label_steps` is the one place where a labelled sentence becomes compound action
specifications (docs/crf.md, "The action inventory"); :func:`reading_facts` turns them
into the typed instruction facts of :mod:`marco_asp.solving.facts` (``docs/facts.md``).  A chunk's
arguments come from its own tokens:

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

from dataclasses import dataclass, field

from ..solving import facts as F
from .inventory import chunks
from .tokens import Tok

#: lexicon PLACE concepts that are kinds of place the views understand
_STRUCTURES = ("intersection", "corner", "deadend", "tee", "end")
#: words after which a chunk names where it ends or what it looks for
_GOAL_WORDS = {("PREP", "until"), ("PREP", "to"), ("PREP", "into"), ("PREP", "at"),
               ("PREP", "when"), ("PREP", "toward"), ("PREP", "onto"),
               ("VERB", "reach"), ("VERB", "see"), ("VERB", "face")}


@dataclass(frozen=True)
class View:
    """A conjunction of (what, where) expectations: a :class:`marco_asp.solving.facts.What` and
    a place word (``here``, ``front``, ``any`` ...)."""

    atoms: tuple


@dataclass
class Step:
    kind: str                                   # turn | travel | declare
    args: dict = field(default_factory=dict)    # direction, count, until, path, goal


def _count(toks: list[Tok]) -> int | None:
    for t in toks:
        if t.cat in ("NUM", "TIMES", "ORD") and t.concept.lstrip("-").isdigit():
            n = int(t.concept)
            if n >= 1:
                return n
    return None


def _says_end(toks: list[Tok]) -> bool:
    return any((t.cat == "PLACE" and t.concept == "end") or t.cat == "ENDPHRASE"
               or (t.cat == "ORD" and t.concept == "-1") for t in toks)


def _split_goal(toks: list[Tok]) -> tuple[list[Tok], list[Tok]]:
    """(tokens before the chunk's last until-like word, tokens after it)."""
    cut = None
    for i, t in enumerate(toks):
        if (t.cat, t.concept) in _GOAL_WORDS:
            cut = i
    if cut is None:
        return [], toks
    return toks[:cut], toks[cut + 1:]


def _landmark(toks: list[Tok], facing: bool) -> View | None:
    atoms = []
    for i, t in enumerate(toks):
        side = next((u.concept for u in toks[i + 1:i + 4]
                     if u.cat in ("SIDE", "DIR") and u.concept in ("left", "right")), None)
        if t.cat == "OBJ":
            atoms.append((F.Obj(t.concept), "front" if facing else "here"))
        elif t.cat == "FLOOR":
            atoms.append((F.Floor(t.concept), "front" if facing else side or "any"))
        elif t.cat == "PIC":
            atoms.append((F.Pic(t.concept), "front" if facing else "any"))
        elif t.cat == "PLACE" and t.concept in _STRUCTURES and not facing:
            atoms.append((F.Thing(t.concept), "here"))
    if not atoms and not facing and any(t.cat == "PATH" for t in toks):
        # "to the second alley": a place where a side path opens
        atoms.append((F.Thing("path"), "side"))
    unique = tuple(dict.fromkeys(atoms))
    return View(unique) if unique else None


def _path(toks: list[Tok]) -> View | None:
    floors = tuple(dict.fromkeys((F.Floor(t.concept), "front")
                                 for t in toks if t.cat == "FLOOR"))
    return View(floors) if floors else None


def _split_past(toks: list[Tok]) -> tuple[list[Tok], list[Tok]]:
    """(the chunk without its "past X" phrase, the tokens of X): "past" up to the next
    until-like word or the chunk's end."""
    start = next((i for i, t in enumerate(toks) if (t.cat, t.concept) == ("PREP", "past")), None)
    if start is None:
        return toks, []
    end = next((i for i in range(start + 1, len(toks)) if (toks[i].cat, toks[i].concept)
                in _GOAL_WORDS), len(toks))
    return toks[:start] + toks[end:], toks[start + 1:end]


def _until_count(toks: list[Tok]) -> int | None:
    """"the second intersection", "two alleys": an ordinal, or a number before a hall or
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
    toks, passed = _split_past(toks)
    past = _landmark(passed, facing=False)
    if past is not None:
        step.args["past"] = past
    before, after = _split_goal(toks)
    path = _path(before if before or action == "TRAVEL_UNTIL" else toks)
    if path is not None:
        step.args["path"] = path
    if action == "TRAVEL_COUNT":
        step.args["count"] = _count(toks) or 1
    elif action == "TRAVEL_END":
        step.args["until"] = View(((F.Thing("end"), "here"),))
    elif action == "TRAVEL_UNTIL":
        view = _landmark(after, facing=False)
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
        view = _landmark(_split_goal(toks)[1], facing=True)
        return [Step("turn", {"until": view} if view else {})]
    if action in ("TAKE_LEFT", "TAKE_RIGHT"):
        side = action.split("_")[1].lower()
        if _says_end(toks):
            travel = Step("travel", {"until": View(((F.Thing("end"), "here"),))})
        else:
            travel = Step("travel", {"until": View(((F.Thing("path"), side),))})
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
        steps += chunk_steps(c.action, tokens[c.start:c.end])
    return steps


def reading_facts(sentence: int, reading: int, cost: int, steps: list[Step]) -> list:
    """The instruction facts of one reading (docs/facts.md), typed."""
    out = [F.Reading(sentence, reading, cost)]
    j = 0
    for i, st in enumerate(steps, 1):
        k = F.StepId(sentence, reading, i)
        out.append(F.Step(k, st.kind))
        for key, value in st.args.items():
            if isinstance(value, View):
                j += 1
                v = F.ViewId(sentence, reading, j)
                out += [F.VIEW_ARGS[key](k, v), F.View(v)]
                out += [F.Sees(v, what, where) for what, where in value.atoms]
            elif key == "direction":
                out.append(F.Direction(k, value))
            elif key == "count":
                out.append(F.Count(k, value))
            elif key == "goal":
                out.append(F.Goal(k, value))
            else:  # pragma: no cover - label_steps makes no other argument
                raise ValueError(f"unknown step argument {key!r}")
    return out


def sentence_fact(sentence: int):
    return F.Sentence(sentence)
