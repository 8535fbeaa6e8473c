"""The subject of a clause: what the clause opens with, when what follows says what
that is or has ("position 3 is at the corner", "it's at the lamp", "1 has a bench",
"the corner of the wood and the blue halls is position 3").  The modeler reads the
goal described from it (language/goals.py); frames.py opens a clause at a goal
subject ("..., but 2 is at the corner")."""

from __future__ import annotations

#: "this is ...", "that will be ..."
DEMONSTRATIVES = {"this", "that", "these", "those"}


def _is(c, *cats: str) -> bool:
    """Whether constituent ``c`` is a single token of one of the categories ``cats``."""
    return c.kind == "tok" and c.cat in cats


#: the words that say what a subject is or has ("3 is at the corner", "it's at the
#: lamp", "position 1 has a bench"): "is at" is one filler token, "has" opens a with-phrase
_IS_AT = "is at"
_HAVE = ("has", "have", "had")


def _says_is(items: list, j: int) -> bool:
    """Whether item ``j`` is "is/will be", "is at" or "has ...": what follows says what
    the phrase before it is, or has."""
    if j >= len(items):
        return False
    c = items[j]
    if _is(c, "BE") or (_is(c, "FILL") and c.words == _IS_AT):
        return True
    return c.kind == "pp" and c.words.split()[0] in _HAVE


def clause_subject(items: list) -> str | None:
    """What the clause's opening phrase is, when a description of it follows ("is",
    "is at", "has"): ``position`` ("position 3 is ...", "your goal is ..."), ``number``
    ("3 is at ..."), ``it`` ("it is at ..."), ``this`` ("this is ...", "here is ..."),
    ``np`` ("the chair is position 2"); None when the clause opens otherwise.  Words
    that join clauses come first and do not count ("but 2 is at ...", "after that it
    is ...")."""
    j = 0
    while j < len(items) and _is(items[j], "CONJ", "COMMA", "FILL") and items[j].words != _IS_AT:
        j += 1
    if j >= len(items):
        return None
    c = items[j]
    if c.kind == "np" and c.headcat == "POSN":
        return "position"
    if c.kind == "np":
        # the phrase runs on through what describes it ("the corner of the wood and the
        # blue halls is ...")
        k = j + 1
        while k < len(items) and (
            items[k].kind in ("np", "pp") or _is(items[k], "CONJ", "DET", "COMMA")
        ):
            k += 1
        return "np" if _says_is(items, k) and not _is(items[k], "FILL") else None
    if not _says_is(items, j + 1):
        return None
    if _is(c, "NUM"):
        return "number"
    if _is(c, "PRON") and c.words == "it":
        return "it"
    if (_is(c, "DET") and c.words in DEMONSTRATIVES) or (_is(c, "PRON") and c.words == "here"):
        return "this"
    return None
