"""Training labels without hand annotation: from a single sentence's gold path segment.

The heuristic (docs/crf.md, "Deriving the labels"):

1. **Gold actions.**  The path segment is compressed into moves: the heading changes
   at one place make one turn (net left, right or around), a run of forward moves one
   travel of k segments.  A first pose with unknown heading (-1) makes an *orient*
   action (the follower's first look round).
2. **Clauses.**  The sentence's tokens are cut into clauses at commas and
   conjunctions ("and", "then"), and before a second action verb.  Each clause offers
   the actions its words can express: a direction word (left / right / around) a turn,
   with an ordinal or "end" also a take (travel to that side path, then turn onto it);
   "face" or a turn verb with a landmark and no direction a face; a motion verb, or a
   count of segments, or "until / to" with a landmark, a travel; "position" or a goal
   phrase the goal.
3. **Alignment.**  Gold actions and clauses are aligned in order (a dynamic programme
   that explains as many gold actions as possible); a clause that explains a turn and
   the travel after it ("take a left down the blue hall") is split at the first
   preposition after its direction word.  A travel's label says what ends it, checked
   against the gold path: the chunk's count equal to the segments travelled, the
   hall's end where the travel stopped facing a wall, a landmark, or nothing said.
   Gold actions no clause explains stay unlabelled: they are the implicit actions the
   rule modules infer.  Clauses explaining nothing are ``O``.

Whether a derived labelling is *consistent* with its gold path -- its facts, planned
from the segment's start, end at the segment's final pose -- is checked by
:func:`marco_asp.experiments.front_ends.consistent` (the planner, full variant).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

from ...errors import MarcoError
from ...world.corpus import load_corpus
from ...world.maps import Map, find_map
from ...world.simulator import Pose
from .inventory import bio
from .steps import landmark, split_goal, split_past
from .tokens import Tok, sentence_tokens

_TURN_WORDS = {"left": "TURN_LEFT", "right": "TURN_RIGHT", "around": "TURN_AROUND"}
_ACTION_VERBS = ("go", "turn", "face", "take", "follow")
_TRAVEL_VERBS = ("go", "follow", "reach")


@dataclass(frozen=True)
class GoldAction:
    kind: str  # orient | turn | travel
    arg: object = None  # turn: left/right/around; travel: k segments
    end: tuple = ()  # pose (x, y, h) after the action


def gold_actions(path) -> list[GoldAction]:
    """The gold path segment as orient / turn / travel moves."""
    out: list[GoldAction] = []
    poses = list(path)
    if not poses:
        return out
    i = 0
    if poses[0][2] == -1:
        if len(poses) > 1 and poses[1][:2] == poses[0][:2]:
            out.append(GoldAction("orient", None, tuple(poses[1])))
            i = 1
        else:
            return out
    while i < len(poses) - 1:
        a, b = poses[i], poses[i + 1]
        if a[:2] == b[:2]:
            j = i
            while j < len(poses) - 1 and poses[j + 1][:2] == poses[j][:2]:
                j += 1
            diff = (poses[j][2] - a[2]) % 360
            if diff:
                out.append(
                    GoldAction(
                        "turn", {90: "right", 180: "around", 270: "left"}[diff], tuple(poses[j])
                    )
                )
            i = j
        else:
            j = i
            while j < len(poses) - 1 and poses[j + 1][:2] != poses[j][:2]:
                j += 1
            out.append(GoldAction("travel", j - i, tuple(poses[j])))
            i = j
    return out


# -- clauses ---------------------------------------------------------------------------


def clauses(tokens: list[Tok]) -> list[tuple[int, int]]:
    """(start, end) token spans of the clauses; commas and conjunctions lie outside."""
    spans, start, has_verb = [], None, False
    for i, t in enumerate(tokens):
        if t.cat in ("COMMA", "CONJ"):
            if start is not None:
                spans.append((start, i))
            start, has_verb = None, False
            continue
        verb = t.cat == "VERB" and t.concept in _ACTION_VERBS
        if verb and has_verb and start is not None and i > start:
            spans.append((start, i))
            start, has_verb = None, False
        if start is None:
            start = i
        has_verb = has_verb or verb
    if start is not None:
        spans.append((start, len(tokens)))
    return spans


def _has(toks, cat, concept=None) -> bool:
    return any(t.cat == cat and (concept is None or t.concept == concept) for t in toks)


def _direction(toks) -> str | None:
    for t in toks:
        if t.cat == "DIR" and t.concept in _TURN_WORDS:
            return t.concept
    return None


def _landmarked(toks) -> bool:
    return any(
        t.cat in ("OBJ", "FLOOR", "PIC")
        or (t.cat == "PLACE" and t.concept in ("intersection", "corner", "deadend", "tee", "end"))
        for t in toks
    )


def _travel_cue(toks) -> bool:
    return (
        any(t.cat == "VERB" and t.concept in _TRAVEL_VERBS for t in toks)
        or _has(toks, "DIR", "forward")
        or _has(toks, "UNIT")
        or _has(toks, "ENDPHRASE")
        or (_has(toks, "VERB", "take") and _has(toks, "PATH") and _direction(toks) is None)
    )


def _face_cue(toks) -> bool:
    if _has(toks, "VERB", "face") or _has(toks, "PREP", "toward"):
        return _landmarked(toks)
    return _has(toks, "VERB", "turn") and _direction(toks) is None and _landmarked(toks)


def _count_of(toks) -> int | None:
    for t in toks:
        if t.cat in ("NUM", "TIMES") and t.concept.isdigit():
            return int(t.concept)
    return None


def _ordinal_or_end(toks) -> bool:
    return (
        any(t.cat == "ORD" for t in toks) or _has(toks, "PLACE", "end") or _has(toks, "ENDPHRASE")
    )


def _travel_label(toks, action: GoldAction, m: Map | None) -> str:
    """What ends this gold travel, as far as the clause says it."""
    n = _count_of(toks)
    if n == action.arg and (_has(toks, "UNIT") or _has(toks, "TIMES")):
        return "TRAVEL_COUNT"
    says_end = _has(toks, "PLACE", "end") or _has(toks, "ENDPHRASE")
    if says_end and m is not None:
        x, y, h = action.end
        if m.neighbour((x, y), h) is None:
            return "TRAVEL_END"
    rest, passed = split_past(toks)
    if (
        landmark(split_goal(rest)[1], facing=False) is not None
        or landmark(passed, facing=False) is not None
    ):
        return "TRAVEL_UNTIL"
    if n == action.arg:
        return "TRAVEL_COUNT"
    return "TRAVEL"


def _split_at_prep(toks_span: tuple[int, int], tokens: list[Tok]) -> int | None:
    """Where a turn-and-travel clause splits: the first preposition after its direction."""
    start, end = toks_span
    seen_dir = False
    for i in range(start, end):
        t = tokens[i]
        if t.cat == "DIR" and t.concept in _TURN_WORDS:
            seen_dir = True
        elif seen_dir and t.cat == "PREP" and i > start:
            return i
    return None


def derive_spans(tokens: list[Tok], path, m: Map | None = None) -> list[tuple[str, int, int]]:
    """The (action, start, end) chunks the heuristic projects onto ``tokens``."""
    gold = gold_actions(path)
    spans = clauses(tokens)

    def options(i: int, j: int) -> list[tuple[int, list]]:
        """Ways clause j explains gold actions from i: (how many, chunks)."""
        g = gold[i]
        s, e = spans[j]
        toks = tokens[s:e]
        out = []
        d = _direction(toks)
        if g.kind == "turn":
            if d == g.arg:
                out.append((1, [(_TURN_WORDS[d], s, e)]))
                nxt = gold[i + 1] if i + 1 < len(gold) else None
                cut = _split_at_prep((s, e), tokens)
                if (
                    nxt is not None
                    and nxt.kind == "travel"
                    and cut is not None
                    and (_travel_cue(tokens[cut:e]) or _landmarked(tokens[cut:e]))
                ):
                    label = _travel_label(tokens[cut:e], nxt, m)
                    out.append((2, [(_TURN_WORDS[d], s, cut), (label, cut, e)]))
            elif d is None and _face_cue(toks):
                out.append((1, [("FACE", s, e)]))
        elif g.kind == "orient":
            if _face_cue(toks):
                out.append((1, [("FACE", s, e)]))
        elif g.kind == "travel":
            nxt = gold[i + 1] if i + 1 < len(gold) else None
            if (
                nxt is not None
                and nxt.kind == "turn"
                and nxt.arg == d
                and d != "around"
                and _ordinal_or_end(toks)
            ):
                out.append((2, [(f"TAKE_{d.upper()}", s, e)]))
            if d is None and (_travel_cue(toks) or (_landmarked(toks) and _has(toks, "PREP"))):
                out.append((1, [(_travel_label(toks, g, m), s, e)]))
        return out

    @lru_cache(maxsize=None)
    def best(i: int, j: int) -> tuple[int, tuple]:
        if i >= len(gold) or j >= len(spans):
            return 0, ()
        # a match comes first, so that among equally good alignments the earliest
        # clause explains a gold action (max keeps the first of equals)
        cands = []
        for n, chunk in options(i, j):
            sub_n, sub = best(i + n, j + 1)
            cands.append((sub_n + n, tuple(chunk) + sub))
        cands += [best(i, j + 1), best(i + 1, j)]
        return max(cands, key=lambda c: (c[0], -len(c[1])))

    result = list(best(0, 0)[1])
    # a sentence that moves nowhere may still declare the goal
    for s, e in spans:
        toks = tokens[s:e]
        if (_has(toks, "DECL") or _has(toks, "POSN")) and not any(
            a < e and s < b for _, a, b in result
        ):
            result.append(("GOAL", s, e))
    return sorted(result, key=lambda c: c[1])


def derive_labels(text: str, path, m: Map | None = None) -> tuple[list[Tok], list[str]]:
    """(tokens, BIO labels) of a single sentence from its gold path segment."""
    tokens = sentence_tokens(text)
    return tokens, bio(len(tokens), derive_spans(tokens, path, m))


def start_pose(path) -> Pose:
    """The pose a segment starts from; an unknown first heading is the one it turns to."""
    x, y, h = path[0]
    if h == -1:
        h = path[1][2] if len(path) > 1 and path[1][:2] == (x, y) else 0
    return Pose((x, y), h)


@dataclass
class LabelledSentence:
    instruction: object  # the corpus Instruction (single sentence)
    tokens: list
    labels: list


def labelled_corpus(paths, maps_dir) -> list[LabelledSentence]:
    """Every single sentence of the SingleSentence ``paths`` with its derived labels."""
    maps: dict[str, Map] = {}
    out = []
    for p in paths:
        for ins in load_corpus(p, maps_dir):
            if ins.kind != "single":
                raise MarcoError(
                    f"{p}: entry {ins.id}: not a single sentence "
                    f"(labels are derived from SingleSentence files)"
                )
            if ins.map not in maps:
                maps[ins.map] = find_map(ins.map, maps_dir)
            tokens, labels = derive_labels(ins.text, ins.path, maps[ins.map])
            out.append(LabelledSentence(ins, tokens, labels))
    return out
