"""The tagging front ends of the ASP follower: ``crf`` and ``baseline``.

A text is split into sentences as the rule grammar splits them; each sentence is
tokenised and labelled.  The ``crf`` front end keeps the CRF's n best labellings of a
sentence (distinct in the steps they ask for) as alternative *readings*, each with the
cost ``COST_PER_NAT x`` its score gap to the best; ``asp/crf_decode.lp`` then makes
the planner choose the best-scoring labelling whose plan is legal from the start
pose, jointly over the sentences of a paragraph.  The ``baseline`` front end has one
labelling per sentence.

Both build the instruction model of :mod:`marco_asp.language.instructions` (a
:class:`~marco_asp.language.instructions.ParseResult` of sentences, readings, steps and
views), as the rule grammar does, so the planner gets typed facts from every front end.

A labelling with no action (all ``O``: "you should see a lamp") is a reading whose
one step is a Verify with no expectation -- it does nothing, but it can be chosen.
"""

from __future__ import annotations

from ...lru import LRU
from ..instructions import ParseResult, Reading, Sentence, Step
from .baseline import baseline_labels
from .model import CrfModel
from .steps import label_steps
from .tokens import Tok, sentence_tokens, text_sentences

#: reading cost per nat of CRF score below the best labelling
COST_PER_NAT = 2
#: at most this many labellings per sentence, none costing more than MAX_COST (15 nats
#: below the best: e^-15 as likely); grounding grows with every reading kept
NBEST = 5
MAX_COST = 30
#: labelled texts kept per front end
PARSE_CACHE = 256
#: the rule modules a tagging front end brings to the planner (asp/NAME.lp)
DECODING_MODULES = ("crf_decode",)


def _steps_or_noop(tokens: list[Tok], labels: list[str]) -> list[Step]:
    return label_steps(tokens, labels) or [Step("verify")]


def _key(steps: list[Step]) -> tuple:
    return tuple((s.kind, tuple(sorted((k, repr(v)) for k, v in s.args.items()))) for s in steps)


def labelled_sentence(
    index: int, text: str, tokens: list[Tok], labellings: list[tuple[list[str], int]]
) -> Sentence:
    """The sentence ``index`` with one reading per labelling ((labels, cost) each, in
    order): the steps its labels ask for."""
    return Sentence(
        index,
        text,
        list(tokens),
        readings=[Reading(cost, _steps_or_noop(tokens, labels)) for labels, cost in labellings],
    )


def labelled_result(sentences) -> ParseResult:
    """The parse of [(tokens, [(labels, cost), ...]), ...] (sentences numbered from 1)."""
    return ParseResult(
        [
            labelled_sentence(i, "", toks, list(labellings))
            for i, (toks, labellings) in enumerate(sentences, 1)
        ],
        [],
    )


def distinct(tokens: list[Tok], scored, n: int = NBEST) -> list[tuple[list[str], int]]:
    """(labels, cost) for the best ``n`` labellings that ask for different steps."""
    out, seen = [], set()
    best = scored[0][1] if scored else 0.0
    for labels, score in scored:
        key = _key(_steps_or_noop(tokens, labels))
        if key in seen:
            continue
        seen.add(key)
        cost = int(round(COST_PER_NAT * (best - score)))
        if cost > MAX_COST:
            break
        out.append((labels, cost))
        if len(out) >= n:
            break
    return out


class TaggingFrontEnd:
    """Text -> :class:`ParseResult` by labelling each sentence's tokens; subclasses say
    how a sentence is labelled."""

    name = "tagging"
    #: the rule modules this front end brings to the planner
    modules = DECODING_MODULES

    def label(self, tokens: list[Tok]) -> list[tuple[list[str], int]]:  # pragma: no cover
        raise NotImplementedError

    def parse(self, text: str) -> ParseResult:
        """The labelled text (kept by text: a paragraph is followed from several start
        headings, and the tagging does not depend on the start)."""
        cache = self.__dict__.setdefault("_parsed", LRU(PARSE_CACHE))
        parsed = cache.get(text)
        if parsed is None:
            parsed = self._parse(text)
            cache.put(text, parsed)
        return parsed

    def _parse(self, text: str) -> ParseResult:
        sentences = []
        for i, s in enumerate(text_sentences(text), 1):
            toks = sentence_tokens(s)
            sentences.append(labelled_sentence(i, s, toks, self.label(toks)))
        return ParseResult(sentences, [])


class CrfFrontEnd(TaggingFrontEnd):
    name = "crf"

    def __init__(self, model_path, nbest: int = NBEST):
        self.model = CrfModel.load(model_path)
        self.nbest = nbest

    def label(self, tokens: list[Tok]) -> list[tuple[list[str], int]]:
        # more raw sequences than readings wanted: many differ only in chunk edges
        return distinct(tokens, self.model.nbest(tokens, 4 * self.nbest), self.nbest)


class BaselineFrontEnd(TaggingFrontEnd):
    name = "baseline"

    def label(self, tokens: list[Tok]) -> list[tuple[list[str], int]]:
        return [(baseline_labels(tokens), 0)]
