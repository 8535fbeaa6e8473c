"""Content frames: a sentence's chunk tree -> clause frames (:class:`ClauseFrame`).

A clause frame keeps what matters for the route and drops word order, inflection and
spelling: the main verb, the direction phrases, a count of times, the arguments (each
a condition word with its phrase: :class:`Arg`), and whether it says "is", "you",
"this is" (a goal) or "position N".  A noun phrase (:class:`NounPhrase`) keeps its
head concept and category, the floors, objects and pictures named in it, its ordinal
or count, where it is said to be, and the phrases attached to it with "with/of".
Constituents that no slot takes are listed in ``ClauseFrame.dropped``.
"""

from __future__ import annotations

from dataclasses import dataclass

from .generic import generic_idioms
from .grammar import chunk
from .lexicon import Token
from .phrases import Arg, ClauseFrame, DirPhrase, NounPhrase, Phrase, Pronoun
from .regions import negate_in
from .subjects import DEMONSTRATIVES, clause_subject

#: condition words that open a subordinate clause with its own (ignored) verb
_CLAUSE_PREPS = {"until", "when", "at", "so", "after", "before", "past", "to"}
_STARTERS = {"VERB", "BE", "DECL", "POSN"}


@dataclass(eq=False)
class _Tok(Phrase):
    """A single tagged token left at top level (a verb, "is", a comma, a number ...)."""

    kind = "tok"
    cat: str = ""
    concept: str = ""
    words: str = ""


@dataclass(eq=False)
class _Side(Phrase):
    """ "to your left", "behind you": a side said of the phrase before it."""

    kind = "side"
    where: str = ""
    words: str = ""


@dataclass(eq=False)
class _PP:
    """A condition word (or several: "up to") with its object phrase."""

    kind = "pp"
    preps: list
    obj: Phrase | None
    words: str = ""


def _np_frame(tokens: list[Token]) -> NounPhrase:
    f = NounPhrase(words=" ".join(t.word for t in tokens))
    for t in tokens:
        if t.cat == "OBJ" and t.concept == "thing" and f.headcat is not None:
            continue  # "a painting thing": the noun before says what the thing is
        if t.cat == "FLOOR":
            f.floors.append(t.concept)
        elif t.cat == "OBJ":
            f.objs.append(t.concept)
        elif t.cat == "PIC":
            f.pics.append(t.concept)
        elif t.cat == "ORD":
            f.ord = int(t.concept)
        elif t.cat == "NUM":
            f.num = int(t.concept)
        elif t.cat == "NEG":
            f.neg = True
        elif t.cat == "MOD" and t.concept in ("long", "short"):
            f.size = t.concept
        elif t.cat == "MOD" and t.concept == "winding":
            f.winding = True
        elif t.cat == "DET" and t.word in DEMONSTRATIVES:
            f.this = True
        if t.cat in ("FLOORN", "PATH", "PLACE", "OBJ", "PICN", "UNIT", "POSN", "FLOOR", "PIC"):
            if f.headcat == "PLACE":
                f.kinds.append(f.head)
            f.head, f.headcat = t.concept, t.cat
    if f.headcat == "PLACE":
        f.kinds = []  # only kinds said of a hall ("dead end branch") are kept
    if f.headcat == "POSN":
        f.pos = f.num if f.num is not None else f.ord
    # "black easel": a colour word before an object describes the object, not a floor
    if f.objs and f.headcat == "OBJ" and f.floors:
        f.floors = []
    return f


def _tok(t: Token) -> _Tok:
    return _Tok(cat=t.cat, concept=t.concept, words=t.word)


def _flatten(tree, tokens: list[Token]) -> list:
    """Top-level constituents in order: NP / DIRP / PP nodes and single tags."""
    out = []

    def toks(node):
        return [tokens[int(i)] for i, _ in node.leaves()]

    for node in tree:
        if hasattr(node, "label"):
            label = node.label()
            if label == "VP":
                out.extend(_flatten(node, tokens))
            elif label == "NP":
                out.append(_np_frame(toks(node)))
            elif label == "DIRP":
                ts = toks(node)
                d = DirPhrase(dir=ts[-1].concept, words=" ".join(t.word for t in ts))
                for t in ts:
                    if t.cat == "ORD":
                        d.ord = int(t.concept)
                    elif t.cat == "NUM":
                        d.num = int(t.concept)
                out.append(d)
            elif label == "PP":
                preps = [t.concept for t in toks(node) if t.cat == "PREP"]
                for child in node:
                    if hasattr(child, "label"):
                        inner = _flatten(type(node)("S", [child]), tokens)
                        obj = inner[0] if inner else None
                    else:
                        t = tokens[int(child[0])]
                        if t.cat in ("PREP", "DET"):
                            continue
                        obj = _Side(where=t.concept, words=t.word) if t.cat == "SIDE" else _tok(t)
                    out.append(_PP(preps, obj, " ".join(t.word for t in toks(node))))
            else:
                out.extend(_flatten(node, tokens))
        else:
            out.append(_tok(tokens[int(node[0])]))
    return out


def _is_tok(c, *cats: str) -> bool:
    return c.kind == "tok" and c.cat in cats


def _starts_clause(items: list, j: int) -> bool:
    if j >= len(items):
        return False
    c = items[j]
    if _is_tok(c, "NUM", "PRON") and clause_subject(items[j:]) in ("number", "it"):
        return True  # "..., but 2 is at the corner", "go forward, and it is at the lamp"
    if _is_tok(c, *_STARTERS):
        return True
    if _is_tok(c, "PRON") and c.concept == "you":
        return True
    if (
        c.kind == "dirp"
        and c.dir != "back"
        and (j + 1 >= len(items) or not _is_tok(items[j + 1], "CONJ"))
    ):
        return True
    if _is_tok(c, "DET", "PRON") and j + 1 < len(items) and _is_tok(items[j + 1], "BE"):
        return True
    if _is_tok(c, "PREP") and c.concept in ("when", "at"):
        return True
    if c.kind == "pp" and c.preps and c.preps[0] in ("at", "when", "backto"):
        return True
    if c.kind == "np" and c.headcat == "POSN":
        return True
    return False


def _split(items: list) -> list[list]:
    """Split constituents into clauses at separators that start a new clause, and at a
    second main verb.  A clause that follows "then" keeps it as its first item (a
    verb-less "then the lamp" continues the verb before)."""
    clauses, cur = [], []
    has_verb = False
    subordinate = False
    for j, c in enumerate(items):
        if _is_tok(c, "COMMA", "CONJ"):
            side_pair = (
                c.concept != "then"
                and j > 0
                and items[j - 1].kind == "pp"
                and items[j - 1].obj is not None
                and items[j - 1].obj.kind == "side"
                and j + 1 < len(items)
                and items[j + 1].kind == "dirp"
            )
            if side_pair:
                cur.append(c)  # "to your left and right (should be ...)": one place, two sides
                continue
            if c.concept == "then" or _starts_clause(items, j + 1):
                if cur and not (len(cur) == 1 and _is_tok(cur[0], "CONJ")):
                    clauses.append(cur)
                cur, has_verb, subordinate = ([c] if c.concept == "then" else []), False, False
                continue
            cur.append(c)
            continue
        if _is_tok(c, "PREP") and c.concept in _CLAUSE_PREPS:
            subordinate = True
        if c.kind == "pp" and c.preps and c.preps[-1] in ("until", "when", "so"):
            subordinate = True
        if _is_tok(c, "VERB"):
            if has_verb and not subordinate and cur:
                clauses.append(cur)
                cur, subordinate = [], False
            if not subordinate:
                has_verb = True
        cur.append(c)
    if cur and not (len(cur) == 1 and _is_tok(cur[0], "CONJ")):
        clauses.append(cur)
    return clauses


def _clause_frame(items: list) -> ClauseFrame:
    f = ClauseFrame(words=" ".join(c.words for c in items))
    if items and _is_tok(items[0], "CONJ") and items[0].concept == "then":
        f.after_then = True
        items = items[1:]
        f.words = " ".join(c.words for c in items)
    f.subject = clause_subject(items)
    prep = None  # a condition word waiting for its object
    cond_you = None  # the word opening "until/when/where you ...", up to its object
    tee = None  # the ways one can go, just said ("... left or right onto X")
    last_np = None
    loose_num: tuple[int, str] | None = None  # a number not before its noun ("two more ...")
    last_with = None  # the noun phrase just attached with "with/containing/of", if any
    coord = None  # an object or pictures just coordinated ("... and the towers")
    for c in items:
        k = c.kind
        prev_with, last_with = last_with, None
        prev_coord, coord = coord, None
        prev_tee, tee = tee, None
        prev_cond, cond_you = cond_you, None
        if _is_tok(c, "BE", "FILL", "MOD", "VERB"):
            cond_you = prev_cond  # "when you can either turn only ...": still the condition
        if _is_tok(c, "DET", "FILL", "MOD"):
            last_with = prev_with  # words that do not end the phrase
        if _is_tok(c, "DET", "FILL", "MOD", "BE"):
            coord = prev_coord  # "... and the towers are (behind you)"
        if k == "tok":
            cat, concept = c.cat, c.concept
            if cat == "VERB":
                if prep is not None or (f.verb is not None):
                    # "until you reach X", "when you see X": the verb belongs to the condition
                    if prep is None:
                        f.dropped.append(c.words)
                    continue
                f.verb, f.verb_word = concept, c.words
            elif cat == "PREP":
                prep = concept
            elif cat == "BE":
                if prev_cond is None or prep is None:
                    f.be = True  # ("when you are at the lamp": the condition's own verb)
            elif cat == "PRON":
                if concept == "you":
                    f.you = True
                elif prep is not None:
                    f.args.append(Arg(prep, Pronoun(words=c.words)))
                    prep = None
                elif f.verb is not None and not f.args and not f.be and c.words != "here":
                    # "take it", "go there": the verb's object refers back (resolved by
                    # the modeler to the last thing mentioned)
                    f.args.append(Arg(None, Pronoun(words=c.words)))
            elif cat == "NEG":
                f.neg = True
            elif cat == "DECL":
                f.decl = True
            elif cat == "TEEPHRASE":
                if (
                    prep == "when"
                    and prev_cond == "where"
                    and (f.end or any(a.prep in ("to", "until", "into") for a in f.args))
                ):
                    prep = "to"  # "all the way to the end where you can only go left or right"
                tee = _tee_np()
                f.args.append(Arg(prep, tee))
                prep = None
                continue
            elif cat == "ENDPHRASE":
                f.end = True
                f.whole = f.whole or concept == "whole"
            elif cat == "TIMES":
                f.times = int(concept)
            elif cat == "NUM":
                if prep is None and f.pos is None and f.args and f.args[-1].np.headcat == "POSN":
                    f.args[-1].np.pos = int(concept)
                elif prep is None and f.verb is None:
                    f.bare_num = int(concept)  # "the end of this hall is 5", "3 is at ..."
                else:
                    f.dropped.append(c.words)
                    loose_num = (int(concept), c.words)  # "go two more segments"
            elif cat in ("DET", "FILL", "MOD", "CONJ", "COMMA", "MEET"):
                pass
            else:
                f.dropped.append(c.words)
        elif k == "np":
            if c.headcat == "POSN":
                f.pos = c.pos if c.pos is not None else f.pos
                f.decl = True
                continue
            if prep in ("with", "of") and last_np is not None:
                last_np.attached.append(c)
                prep, last_with = None, c
                continue
            if (
                prep is None
                and last_np is not None
                and f.args
                and f.args[-1].np is last_np
                and items
                and _coordinated(items, c)
            ):
                last_np.attached.append(c)
                if c.objs or _pictures(c):
                    # where it is, said next, is said of it ("the hall with fish and an
                    # easel at the end", "... and the towers are behind you")
                    coord = c
                continue
            f.args.append(Arg(prep, c))
            last_np, prep = c, None
        elif k == "dirp":
            if c.dir == "back" and last_np is not None and last_np.where:
                last_np.also.append("back")  # "the wall on your right and back"
                continue
            if prep is not None and prep not in ("to", "toward", "onto", "into"):
                f.args.append(Arg(prep, c))
                prep = None
            else:
                f.dirs.append(c)
                prep = None
        elif k == "side":
            pass
        elif k == "pp":
            obj = c.obj
            p = c.preps[-1] if c.preps else prep
            if obj is None:
                continue
            if (
                obj.kind == "side"
                and obj.where == "side"
                and any(_pictures(x) for x in (prev_with, prev_coord, last_np))
            ):
                # "the hall with towers on both sides", "fish on either side": pictures
                # line both walls of the corridor; the side says nothing more
                last_with = prev_with
                continue
            if (
                obj.kind == "np"
                and prev_tee is not None
                and p in ("onto", "into", "to", "toward")
                and obj.headcat in ("PATH", "FLOOR", "FLOORN")
            ):
                prev_tee.attached.append(obj)  # "... only go left or right onto a blue path"
                continue
            if (
                obj.kind == "side"
                and prev_coord is not None
                and prev_coord.where is None
                and obj.where != "side"
            ):
                prev_coord.where = obj.where  # "the fish ahead and the towers behind you"
                continue
            if (
                obj.kind == "side"
                and obj.where in ("left", "right")
                and last_np is not None
                and last_np.headcat == "UNIT"
                and prev_with is None
            ):
                # "two movements to the right": a distance said with a side goes that way
                f.dirs.append(DirPhrase(dir=obj.where, words=c.words, side=True))
                continue
            if obj.kind == "side":
                target = last_np
                if (
                    prev_with is not None
                    and prev_with.where is None
                    and (obj.where == "back" or prev_with.headcat == "PATH")
                ):
                    # "the hall with the end containing the easel at your back", "in the
                    # middle, with a dead end branch to the left": the side is said of the
                    # thing just described (behind, or a hall off to one side)
                    target = prev_with
                if target is not None and target.where is None:
                    target.where = obj.where
                elif obj.where in ("left", "right"):
                    # "side": said as a place ("to your left is ..."), not a direction word
                    f.dirs.append(DirPhrase(dir=obj.where, words=c.words, side=True))
                else:
                    f.dropped.append(c.words)
                continue
            if obj.kind == "np" and obj.headcat == "POSN":
                f.decl, f.pos = True, obj.pos if obj.pos is not None else f.pos
                continue
            if _is_tok(obj, "NUM") and p == "at":
                f.pos_at = int(obj.concept)  # "you are at 6": a named position
                continue
            if (
                obj.kind == "np"
                and p in ("on", "of")
                and obj.headcat == "PLACE"
                and obj.head == "wall"
                and not obj.floors
                and any(
                    _pictures(x)
                    for x in [prev_with, last_np] + (last_np.attached if last_np else [])
                )
            ):
                # "the pictures of towers on the walls", "fish on either side of the
                # walls": the walls the pictures hang on, not a wall to face
                last_with, coord = prev_with, prev_coord
                continue
            if obj.kind == "np" and p in ("with", "of") and last_np is not None:
                last_np.attached.append(obj)
                last_with = obj
                continue
            if (
                obj.kind == "np"
                and p == "at"
                and (prev_with or prev_coord) is not None
                and obj.headcat == "PLACE"
                and obj.head == "end"
            ):
                prev_with = prev_with or prev_coord
                # "the black hallway with the easel at the end of it": where the easel
                # stands along the hall, not a place to go to first
                prev_with.attached.append(obj)
                last_with = prev_with
                continue
            if (
                p == "when"
                and c.words.split()[0] == "where"
                and obj.kind == "np"
                and (f.end or any(a.prep in ("to", "until", "into") for a in f.args))
            ):
                # "all the way to the end of the hall where the green and yellow paths
                # meet": the where-clause describes the goal just named
                p = "to"
            if obj.kind == "dirp" and p in ("to", "toward", "onto", "into"):
                f.dirs.append(obj)
                continue
            if obj.kind == "tok":
                if obj.cat == "PRON" and (
                    obj.concept == "you" or (obj.words == "there" and p == "until")
                ):
                    # "until you ...", "until there is a dead end": the condition's object follows
                    prep = p
                    cond_you = c.words.split()[0] if obj.concept == "you" else None
                    continue
                if obj.cat != "PRON":
                    f.dropped.append(c.words)
                    continue
                obj = Pronoun(words=obj.words)
            f.args.append(Arg(p, obj))
            if obj.kind == "np":
                last_np = obj
            prep = None
    if f.bare_num is not None and (f.be or f.subject == "number") and f.pos is None and not f.decl:
        # a bare number beside "is" ("3 is at ...", "the end of this hall is 5"): a
        # position; a number before a unit or "more" ("2 more blocks") is a count
        f.decl, f.pos = True, f.bare_num
    if f.pos_at is not None and f.verb is None:
        f.decl, f.pos = True, f.pos_at
    units = [a for a in f.args if isinstance(a.np, NounPhrase) and a.np.headcat == "UNIT"]
    if f.bare_num is not None and not f.decl and units and units[0].np.num is None:
        # "2 more blocks", "two more segments": the number counts the unit after "more"
        units[0].np.num, f.bare_num = f.bare_num, None
    elif loose_num is not None and units and units[0].np.num is None:
        units[0].np.num = loose_num[0]
        f.dropped.remove(loose_num[1])
    return f


def _pictures(np) -> bool:
    """Whether ``np`` names wall pictures ("the towers", "fish pictures")."""
    return np is not None and np.kind == "np" and bool(np.pics or np.headcat == "PICN")


def _coordinated(items: list, c) -> bool:
    """Whether NP ``c`` follows "and"/"or" directly (a coordinated noun phrase)."""
    for j, x in enumerate(items):
        if x is c:
            return j > 0 and _is_tok(items[j - 1], "CONJ")
    return False


def _tee_np() -> NounPhrase:
    return NounPhrase(head="tee", headcat="PLACE", words="only left or right", options=True)


#: the words of a noun phrase (what is seen after "see")
_NP_CATS = {
    "DET",
    "ORD",
    "NUM",
    "MOD",
    "NEG",
    "FLOOR",
    "FLOORN",
    "PATH",
    "PLACE",
    "OBJ",
    "PIC",
    "PICN",
    "UNIT",
}
#: condition words that a meeting of halls or a look to one side can follow
_MEET_PREPS = {"until", "when", "to"}
#: the categories that end a noun phrase (what a relative clause can describe)
_HEADS = {"FLOOR", "FLOORN", "PATH", "PLACE", "OBJ", "PIC", "PICN"}


def _is_sense(t: Token, cat: str) -> bool:
    return t.cat == cat or any(s.cat == cat for s in t.senses)


def _condition_idioms(tokens: list[Token]) -> list[Token]:
    """Two ways of saying what ends a travel, rewritten to the plain condition they mean:

    - "until it intersects with the grey hall", "until it crosses the black", "(the end)
      where it meets the yellow hall": the hall followed ("it") meets another; the
      condition is the hall met ("until the grey hall": seen to one side);
    - "until you (can) look to the right and see a blue corridor", "when you look left
      and see ...": what is seen that way ("until you see a blue corridor to the right").
    """
    out = list(tokens)
    i = 0
    while i < len(out):
        t = out[i]
        if t.cat != "PREP" or t.concept not in _MEET_PREPS or i + 1 >= len(out):
            i += 1
            continue
        nxt = out[i + 1]
        # "until it intersects (with) X" -> "until X"
        if (
            nxt.cat == "PRON"
            and nxt.concept == "it"
            and nxt.word == "it"
            and i + 2 < len(out)
            and _is_sense(out[i + 2], "MEET")
        ):
            j = i + 3
            if j < len(out) and out[j].cat == "PREP" and out[j].concept == "with":
                j += 1
            del out[i + 1 : j]
            i += 1
            continue
        # "the corridor where you (can) see an easel" -> "the corridor with an easel": a
        # relative clause describing the noun before it
        if (
            nxt.cat == "PRON"
            and nxt.concept == "you"
            and t.concept == "when"
            and t.word == "where"
            and i > 0
            and out[i - 1].cat in _HEADS
        ):
            j = i + 2
            while j < len(out) and out[j].cat == "BE":
                j += 1
            if j < len(out) and out[j].cat == "VERB" and out[j].concept == "see":
                out[i : j + 1] = [Token(t.word, "PREP", "with", t.source)]
                i += 1
                continue
        # "until you (can) look <side> and see X" -> "until you see X <side>"
        if nxt.cat == "PRON" and nxt.concept == "you":
            j = i + 2
            while j < len(out) and out[j].cat == "BE":
                j += 1
            if (
                j + 3 < len(out)
                and out[j].cat == "VERB"
                and out[j].concept == "face"
                and out[j + 1].cat in ("SIDE", "DIR")
                and out[j + 1].concept in ("left", "right")
                and out[j + 2].cat == "CONJ"
                and out[j + 2].concept == "and"
                and out[j + 3].cat == "VERB"
                and out[j + 3].concept == "see"
            ):
                side = out[j + 1]
                k = j + 4
                while k < len(out) and out[k].cat in _NP_CATS:
                    k += 1
                if k > j + 4:
                    seen = out[j + 4 : k]
                    where = Token(side.word, "SIDE", side.concept, side.source)
                    out[i + 2 : k] = [out[j + 3]] + seen + [where]
                    i += 1
                    continue
        i += 1
    return out


def build_frames(tokens: list[Token]) -> list[ClauseFrame]:
    """Clause frames of one tagged sentence, in order."""
    tokens = generic_idioms(negate_in(_condition_idioms(tokens)))
    items = _flatten(chunk(tokens), tokens)
    return [_clause_frame(cl) for cl in _split(items)]
