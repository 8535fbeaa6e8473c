"""Shimizu & Haas's hand-written rule baseline (their section 4.2), for these maps.

Their rules, with this corpus's words for their concepts:

* each mention of LEFT / RIGHT (a direction word, or a side phrase "on your right")
  is an action on that side; with an ordinal, LAST or END within three tokens (across
  clause boundaries: "go to the end and turn left"), the
  action is to go to that side path -- the N-th, or the one at the end -- and turn
  onto it (``TAKE_LEFT`` / ``TAKE_RIGHT``); alone it is the turn (``TURN_LEFT`` /
  ``TURN_RIGHT``);  [their default "go to the hallway on that side" presumed an
  advance first; here "turn left" is said at the place of the turn, so the bare
  mention is the turn and any travel before it is left to the implicit-travel rules]
* their DOOR has no counterpart here; their "DOOR at the end of the instruction
  without LEFT/RIGHT: go straight into the room" becomes a landmark (object, floor,
  picture or kind of place) in the last clause without LEFT/RIGHT: travel until it
  (``TRAVEL_UNTIL``);
* the actions in the order of their mentions.

Each action labels the clause (:func:`.derive.clauses`) of its mention, so the
overlap match can be measured; like theirs, it marks no chunk starts of its own, so
the exact match is not reported for it.
"""

from __future__ import annotations

from .derive import clauses
from .inventory import bio
from .tokens import Tok

NEAR = 3


def _side(t: Tok) -> str | None:
    if t.cat in ("DIR", "SIDE") and t.concept in ("left", "right"):
        return t.concept
    return None


def _ordinal_or_end(t: Tok) -> bool:
    return t.cat == "ORD" or (t.cat == "PLACE" and t.concept == "end") or t.cat == "ENDPHRASE"


def _landmark(t: Tok) -> bool:
    return t.cat in ("OBJ", "FLOOR", "PIC") or (
        t.cat == "PLACE" and t.concept in ("intersection", "corner", "deadend", "tee", "end")
    )


def baseline_spans(tokens: list[Tok]) -> list[tuple[str, int, int]]:
    spans = []
    cl = clauses(tokens)
    for n, (s, e) in enumerate(cl):
        mention = next((i for i in range(s, e) if _side(tokens[i])), None)
        if mention is not None:
            side = _side(tokens[mention]).upper()
            near = tokens[max(0, mention - NEAR) : mention + NEAR + 1]
            kind = "TAKE" if any(_ordinal_or_end(t) for t in near) else "TURN"
            spans.append((f"{kind}_{side}", s, e))
        elif n == len(cl) - 1 and any(_landmark(t) for t in tokens[s:e]):
            spans.append(("TRAVEL_UNTIL", s, e))
    return spans


def baseline_labels(tokens: list[Tok]) -> list[str]:
    return bio(len(tokens), baseline_spans(tokens))
