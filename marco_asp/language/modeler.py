"""The rule grammar's instruction modeler: a text -> sentences -> clause frames ->
readings of steps (the instruction model of :mod:`.instructions`).

MARCO's linguistic stack, stage by stage: sentences and tokens (:mod:`.text`),
concept tags (:mod:`.lexicon`), verb-argument chunks (:mod:`.grammar`), clause frames
(:mod:`.frames`), and readings built clause by clause (:mod:`.clauses`, with
:mod:`.views` and :mod:`.travel`).  :func:`parse_text` never raises on a string.
"""

from __future__ import annotations

from .clauses import ReadingBuilder
from .frames import build_frames
from .instructions import ParseResult, Sentence
from .lexicon import tag
from .spelling import MAX_REPAIR_LENGTH
from .text import split_sentences, tokenize


def _prefer_travel_unless_next_travels(sm: Sentence, nxt: Sentence) -> None:
    """ "take the black path towards the brick intersection. this will be position 3": an
    open-ended turn-or-travel sentence travels when the next sentence does not (the
    look-ahead for a travel's termination); followed by a travel ("... follow it to the
    end") or by nothing, turning only stays preferred."""
    if not getattr(sm, "turn_only_first", False) or len(sm.readings) < 2:
        return
    first = nxt.readings[0].steps[0] if nxt.readings and nxt.readings[0].steps else None
    if first is None or first.kind != "travel":
        sm.readings[0].cost, sm.readings[1].cost = sm.readings[1].cost, sm.readings[0].cost
        sm.readings.reverse()


def model_sentence(index: int, text: str, context: dict | None = None) -> Sentence:
    """Model one sentence; ``context`` carries what earlier sentences mentioned (the
    referents of "it", "there") and is updated."""
    sm = Sentence(index, text)
    try:
        sm.tokens = tag(tokenize(text))
        sm.unknown = [t.word for t in sm.tokens if t.cat == "UNK"]
        sm.frames = build_frames(sm.tokens)
        sm.readings = ReadingBuilder(sm, context).build(sm.frames)
        if not sm.readings:
            sm.error = "no action could be modelled"
    except Exception as exc:  # noqa: BLE001 - a front-end bug must not stop the other sentences
        sm.readings = []
        sm.error = f"internal error: {type(exc).__name__}: {exc}"
    return sm


def parse_text(text) -> ParseResult:
    try:
        pieces = split_sentences(text if isinstance(text, str) else str(text))
    except Exception as exc:  # noqa: BLE001 - parse_text never raises on a string: a warning
        return ParseResult([], [f"text could not be split: {type(exc).__name__}"])
    sentences, warnings = [], []
    context: dict = {}
    for n, piece in enumerate(pieces, 1):
        sm = model_sentence(n, piece, context)
        if sentences:
            _prefer_travel_unless_next_travels(sentences[-1], sm)
        sentences.append(sm)
        if sm.error:
            warnings.append(f"sentence {n} skipped ({sm.error}): {piece[:80]!r}")
        warnings += _word_warnings(n, sm.dropped, sm.unknown)
    return ParseResult(sentences, warnings)


def _word_warnings(n: int, dropped, unknown) -> list[str]:
    """What a sentence left out, each word said once: a dropped constituent names the
    unknown words in it, a constituent inside a longer dropped one is not said again,
    and an unknown word that was all of a dropped constituent is said as unknown."""
    lines = []
    told: set[str] = set()
    phrases = list(dict.fromkeys(dropped))
    for d in phrases:
        words = d.lower().split()
        if any(d != o and f" {d.lower()} " in f" {o.lower()} " for o in phrases):
            continue  # part of a longer dropped constituent, said with it
        new = [u for u in dict.fromkeys(unknown) if u.lower() in words and u not in told]
        told.update(new)
        said = f"unknown word{'s' if len(new) > 1 else ''} {', '.join(map(_said, new))}"
        if words == [u.lower() for u in new]:
            lines.append(f"sentence {n}: {said} (dropped)")
        elif new:
            lines.append(f"sentence {n}: dropped unmodelled constituent {_quote(d)} ({said})")
        else:
            lines.append(f"sentence {n}: dropped unmodelled constituent {_quote(d)}")
    for u in dict.fromkeys(unknown):
        if u in told:
            continue
        lines.append(f"sentence {n}: unknown word {_said(u)}")
    return lines


def _said(word: str) -> str:
    """An unknown word as a warning names it: quoted (cut when long), and a word too long
    for spelling repair says so."""
    if len(word) > MAX_REPAIR_LENGTH:
        return (
            f"{_quote(word)}: longer than {MAX_REPAIR_LENGTH} letters, so not repaired or looked up"
        )
    return repr(word)


def _quote(text: str, limit: int = 80) -> str:
    """``repr(text)``, cut to ``limit`` characters with the full length said."""
    return repr(text) if len(text) <= limit else f"{text[:limit]!r}... ({len(text)} characters)"
