"""The action inventory: the labels a token may carry, and BIO chunks.

Each action is one compound action the existing rule modules already understand
(``docs/crf.md`` tables label -> facts; :mod:`.instructions` produces them):

=================  ===============================================================
``TURN_LEFT``      turn left in place
``TURN_RIGHT``     turn right in place
``TURN_AROUND``    turn around in place
``FACE``           turn until the chunk's landmark is in front ("face the blue hall")
``TAKE_LEFT``      travel to the N-th place where a path opens on the left (N from
                   the chunk's ordinal, default 1; "end" -> the hall's end), then
                   turn left onto it -- their GHL1/GHL2/GHLZ
``TAKE_RIGHT``     the same on the right
``TRAVEL_COUNT``   travel N segments (N from the chunk's number, default 1)
``TRAVEL_END``     travel to the end of the hall
``TRAVEL_UNTIL``   travel until the chunk's landmark view holds (the N-th time, N
                   from an ordinal in the chunk)
``TRAVEL``         travel, termination unsaid (the planner's open travel: the path's
                   end, the next sentence's precondition, ...)
``GOAL``           declare the goal ("this is position 5")
=================  ===============================================================

A label is ``B-ACTION`` (first token of a chunk), ``I-ACTION`` (inside) or ``O``.
"""

from __future__ import annotations

from dataclasses import dataclass

ACTIONS = (
    "TURN_LEFT",
    "TURN_RIGHT",
    "TURN_AROUND",
    "FACE",
    "TAKE_LEFT",
    "TAKE_RIGHT",
    "TRAVEL_COUNT",
    "TRAVEL_END",
    "TRAVEL_UNTIL",
    "TRAVEL",
    "GOAL",
)
OUTSIDE = "O"
LABELS = (OUTSIDE,) + tuple(f"{p}-{a}" for a in ACTIONS for p in ("B", "I"))


@dataclass(frozen=True)
class Chunk:
    """An action over tokens ``start`` .. ``end - 1``."""

    action: str
    start: int
    end: int


def chunks(labels) -> list[Chunk]:
    """The action chunks of a BIO label sequence.  An ``I-X`` that does not continue an
    X chunk starts one (the lenient reading of CoNLL chunkers)."""
    out: list[Chunk] = []
    action, start = None, 0
    for i, lab in enumerate(list(labels) + [OUTSIDE]):
        prefix, _, name = lab.partition("-")
        continues = prefix == "I" and name == action
        if action is not None and not continues:
            out.append(Chunk(action, start, i))
            action = None
        if prefix in ("B", "I") and not continues:
            action, start = name, i
    return out


def bio(n: int, spans) -> list[str]:
    """BIO labels of length ``n`` for (action, start, end) spans (no overlaps)."""
    labels = [OUTSIDE] * n
    for action, start, end in spans:
        if action not in ACTIONS:
            raise ValueError(f"unknown action {action!r}")
        for i in range(start, end):
            labels[i] = ("B-" if i == start else "I-") + action
    return labels
