"""Generic things in the text: "a piece of furniture", "an object", "something" (the
lexicon's OBJ ``thing``: any object, asp/generic.lp), and halls or places said to have
none ("the hall with no furniture", "the side hall that has no objects", "the hall
with nothing in it", "the empty side hall", "an empty intersection").

Only a generic thing is negated this way: "no furniture" says something the follower
can see (no object down that hall), "not the sofa" says nothing about where to go.
"""

from __future__ import annotations

from dataclasses import replace

from .lexicon import Token
from .phrases import Arg, ClauseFrame, NounPhrase, Phrase

#: the words that say a hall or a place has nothing in it
_EMPTY = {"empty", "vacant"}


def is_generic(np: Phrase | None) -> bool:
    return np is not None and np.kind == "np" and np.headcat == "OBJ" and np.objs == ["thing"]


def nothing() -> NounPhrase:
    """ "no furniture": no object at all."""
    return NounPhrase(head="thing", headcat="OBJ", objs=["thing"], neg=True, words="nothing")


def generic_idioms(tokens: list[Token]) -> list[Token]:
    """ "without any furniture" is "without furniture"; "nothing (in it)" is "no thing"
    (but "nothing on the walls" is about pictures, not objects: left as it is)."""
    out: list[Token] = []
    for i, t in enumerate(tokens):
        prev = out[-1] if out else None
        if t.cat == "DET" and t.word == "any" and prev is not None and prev.cat == "NEG":
            continue
        if t.cat == "NEG" and t.word == "nothing":
            rest = [x.word for x in tokens[i + 1 : i + 4]]
            if not any(w in ("wall", "walls") for w in rest):
                out += [
                    Token("no", "NEG", "no", t.source),
                    Token("thing", "OBJ", "thing", t.source),
                ]
                continue
        out.append(t)
    return out


def is_empty_hall(np: Phrase) -> bool:
    """Whether ``np`` is a hall said to have no object ("the hall with no furniture")."""
    return (
        np.kind == "np"
        and np.headcat == "PATH"
        and any(is_generic(w) and w.neg for w in np.attached)
    )


def fold_nothing(f: ClauseFrame) -> None:
    """Join "no furniture" to the hall or place it is said of, whatever the words between
    ("the hall without furniture", "the side hall where there are no items", "the empty
    side hall"), so that the phrase says it (views.py reads it as no object there)."""
    kept: list[Arg] = []
    for a in f.args:
        np = a.np
        if (
            is_generic(np)
            and len(kept) >= 2
            and kept[-1].np.kind == "pron"
            and kept[-1].prep in ("on", "when")
        ):
            kept.pop()  # "the side hall where there are no items": the hall itself
        host = kept[-1].np if kept else None
        if np.kind == "np" and np.neg and np.headcat in ("PATH", "PLACE") and _said_empty(np):
            np = replace(np, neg=False, attached=list(np.attached) + [nothing()])
            a.np = np
        if (
            is_generic(np)
            and (np.neg or f.neg)
            and a.prep in (None, "with")
            and host is not None
            and host.kind == "np"
            and host.headcat in ("PATH", "PLACE")
        ):
            host.attached.append(replace(np, neg=True))
            continue
        if (
            np.kind == "pron"
            and a.prep in ("on", "when")
            and host is not None
            and host.kind == "np"
            and any(is_generic(w) and w.neg for w in host.attached)
        ):
            continue  # "the hall with nothing in it", "the hall where there are ...": itself
        kept.append(a)
    f.args = kept


def _said_empty(np: NounPhrase) -> bool:
    return (
        not np.floors and not np.objs and not np.pics and any(w in _EMPTY for w in np.words.split())
    )


def empty_hall_arg(args: list[Arg]) -> Arg | None:
    """The hall with no object a clause turns into or takes ("turn into the side hall
    with no furniture", "take the empty side hall"), if that is all it says."""
    halls = [
        a
        for a in args
        if a.prep in (None, "into", "onto", "along", "on", "to") and is_empty_hall(a.np)
    ]
    if len(halls) != 1 or len(args) != 1:
        return None
    return halls[0]
