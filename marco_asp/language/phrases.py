"""The content frames' types: phrases (noun phrases, pronouns, direction phrases), the
arguments of a clause (a condition word with its phrase) and the clause frame.

A clause frame keeps what matters for the route and drops word order, inflection and
spelling (:mod:`.frames` builds them from the chunk tree); a noun phrase keeps its
head concept and category, the floors, objects and pictures named in it, its ordinal
or count, where it is said to be, and the phrases attached to it with "with/of".
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields


class Phrase:
    """What every argument phrase answers, so that a check need not ask its kind first
    (a pronoun or a direction is nowhere, has no head and no count)."""

    kind = "phrase"
    words = ""
    where = None
    headcat = None
    head = None
    ord = None
    num = None
    neg = False

    def as_dict(self) -> dict:
        """The phrase's fields that say something (for ``marco-asp parse``)."""
        out = {"kind": self.kind}
        for f in fields(self):
            v = getattr(self, f.name)
            if v in (None, [], False, "") or f.name == "words":
                continue
            out[f.name] = (
                [x.as_dict() if isinstance(x, Phrase) else x for x in v]
                if isinstance(v, list)
                else v
            )
        return out


@dataclass(eq=False)
class NounPhrase(Phrase):
    """ "the second red brick hall to your left": head ``path``/PATH, floors [brick], ord 2,
    where left.  Compared by identity: two mentions of the same words are two phrases."""

    kind = "np"
    head: str | None = None
    headcat: str | None = None  # FLOORN, PATH, PLACE, OBJ, PICN, UNIT, POSN, FLOOR, PIC
    floors: list = field(default_factory=list)
    objs: list = field(default_factory=list)
    pics: list = field(default_factory=list)
    ord: int | None = None
    num: int | None = None
    where: str | None = None  # front, left, right, back, side ("to your left")
    #: phrases attached with "with/of/containing" or coordinated by "and"
    attached: list = field(default_factory=list)
    neg: bool = False  # "no furniture"
    pos: int | None = None  # "position 5": the number named
    words: str = ""
    also: list = field(default_factory=list)  # further sides ("on your right and back")
    size: str | None = None  # "long" / "short": "the longer end", "a short alley"
    winding: bool = False  # "the winding hall": it turns corner after corner
    kinds: list = field(
        default_factory=list
    )  # kinds of place said of another head ("a dead end branch")
    this: bool = False  # said with "this/that": "this hall", "that intersection"
    options: bool = False  # the ways one can go: "you can only go left or right"


@dataclass(eq=False)
class Pronoun(Phrase):
    """ "it", "there", "that": resolved by the modeler to the last thing mentioned."""

    kind = "pron"
    words: str = ""


@dataclass(eq=False)
class DirPhrase(Phrase):
    """A (counted) direction: "left", "the second right", "around", "back"."""

    kind = "dirp"
    dir: str = ""
    ord: int | None = None
    num: int | None = None
    words: str = ""
    side: bool = False  # said as a place ("to your left is ..."), not as a direction word


@dataclass(eq=False)
class Arg:
    """One argument of a clause: the condition word (None, "until", "at", "past", ...)
    and its phrase."""

    prep: str | None
    np: Phrase


@dataclass(eq=False)
class ClauseFrame:
    verb: str | None = None
    verb_word: str | None = None
    dirs: list = field(default_factory=list)  # DirPhrase
    times: int | None = None  # "twice", "three times"
    args: list = field(default_factory=list)  # Arg
    be: bool = False  # "is", "should be"
    you: bool = False  # "you" said (not a description of a place)
    neg: bool = False
    decl: bool = False  # "this is ...", "you are at ..."
    end: bool = False  # "to the end", "as far as you can"
    whole: bool = False  # "as far as it will go": round its corners
    pos: int | None = None  # the position number named
    bare_num: int | None = None  # a number with no noun ("the end of this hall is 5")
    #: what the clause opens with, when it says what that is (frames._subject):
    #: position, number, it, this, np
    subject: str | None = None
    pos_at: int | None = None  # "you are at 6"
    after_then: bool = False  # said after "then" ("..., then the lamp")
    dropped: list = field(default_factory=list)  # words no slot took
    words: str = ""

    def as_dict(self) -> dict:
        out = {}
        for f in fields(self):
            v = getattr(self, f.name)
            if v in (None, [], False, "") or f.name == "words":
                continue
            if f.name == "args":
                v = [{"prep": a.prep, "np": a.np.as_dict()} for a in v]
            elif f.name == "dirs":
                v = [d.as_dict() for d in v]
            out[f.name] = v
        return out
