"""The tagging front ends of the ASP follower: ``crf`` and ``baseline``.

A text is split into sentences as the rule grammar splits them; each sentence is
tokenised and labelled.  The ``crf`` front end keeps the CRF's n best labellings of a
sentence (distinct in the steps they ask for) as alternative *readings*, each with the
cost ``COST_PER_NAT x`` its score gap to the best; ``asp/crf_decode.lp`` then makes
the planner choose the best-scoring labelling whose plan is legal from the start
pose, jointly over the sentences of a paragraph.  The ``baseline`` front end has one
labelling per sentence.

A labelling with no action (all ``O``: "you should see a lamp") is a reading whose
one step is a Verify with no expectation -- it does nothing, but it can be chosen.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ..solving import facts as F
from ..lru import LRU
from .instructions import Step, label_steps, reading_facts, sentence_fact
from .tokens import Tok, sentence_tokens, text_sentences

#: reading cost per nat of CRF score below the best labelling
COST_PER_NAT = 2
#: at most this many labellings per sentence, none costing more than MAX_COST (15 nats
#: below the best: e^-15 as likely); grounding grows with every reading kept
NBEST = 5
MAX_COST = 30
#: labelled texts kept per front end
PARSE_CACHE = 256
FRONT_ENDS = ("grammar", "crf", "baseline")


@dataclass
class TaggedSentence:
    index: int
    text: str
    tokens: list = field(default_factory=list)
    #: distinct labellings, best first: (labels, cost)
    candidates: list = field(default_factory=list)


def _steps_or_noop(tokens: list[Tok], labels: list[str]) -> list[Step]:
    return label_steps(tokens, labels) or [Step("verify")]


def _key(steps: list[Step]) -> tuple:
    return tuple((s.kind, tuple(sorted((k, repr(v)) for k, v in s.args.items()))) for s in steps)


class TaggedText:
    """A labelled text: what the ASP follower needs of a front end's result."""

    def __init__(self, sentences: list[TaggedSentence], warnings: list[str] | None = None):
        self.sentences = sentences
        self.warnings = list(warnings or [])

    def typed_facts(self) -> list:
        """The instruction facts (marco_asp.solving.facts classes)."""
        out = []
        for ts in self.sentences:
            out.append(sentence_fact(ts.index))
            for r, (labels, cost) in enumerate(ts.candidates, 1):
                out += reading_facts(ts.index, r, cost, _steps_or_noop(ts.tokens, labels))
        return out

    def symbols(self) -> list:
        return F.symbols(self.typed_facts())

    def facts(self) -> str:
        """As text: the edge (--facts, the planner's text interface)."""
        return F.facts_text(self.typed_facts())


def labelled_facts(sentences) -> str:
    """Facts of [(tokens, [(labels, cost), ...]), ...] (sentences numbered from 1)."""
    return TaggedText([TaggedSentence(i, "", toks, list(cands))
                       for i, (toks, cands) in enumerate(sentences, 1)]).facts()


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
    """Text -> :class:`TaggedText`; subclasses say how a sentence is labelled."""

    name = "tagging"

    def label(self, tokens: list[Tok]) -> list[tuple[list[str], int]]:  # pragma: no cover
        raise NotImplementedError

    def parse(self, text: str) -> TaggedText:
        """The labelled text (kept by text: a paragraph is followed from several start
        headings, and the tagging does not depend on the start)."""
        cache = self.__dict__.setdefault("_parsed", LRU(PARSE_CACHE))
        parsed = cache.get(text)
        if parsed is None:
            parsed = self._parse(text)
            cache.put(text, parsed)
        return parsed

    def _parse(self, text: str) -> TaggedText:
        sentences = []
        for i, s in enumerate(text_sentences(text), 1):
            toks = sentence_tokens(s)
            sentences.append(TaggedSentence(i, s, toks, self.label(toks)))
        return TaggedText(sentences)


class CrfFrontEnd(TaggingFrontEnd):
    name = "crf"

    def __init__(self, model_path, nbest: int = NBEST):
        from .model import CrfModel

        self.model = CrfModel.load(model_path)
        self.nbest = nbest

    def label(self, tokens: list[Tok]) -> list[tuple[list[str], int]]:
        # more raw sequences than readings wanted: many differ only in chunk edges
        return distinct(tokens, self.model.nbest(tokens, 4 * self.nbest), self.nbest)


class BaselineFrontEnd(TaggingFrontEnd):
    name = "baseline"

    def label(self, tokens: list[Tok]) -> list[tuple[list[str], int]]:
        from .baseline import baseline_labels

        return [(baseline_labels(tokens), 0)]


def get_front_end(name: str, crf_model=None):
    """The tagging front end ``name`` (``grammar`` is the rule grammar: None here)."""
    from ..errors import MarcoError

    if name == "grammar":
        return None
    if name == "baseline":
        return BaselineFrontEnd()
    if name == "crf":
        if not crf_model:
            raise MarcoError("--front-end crf needs --crf-model PATH (train one with "
                             "marco-asp train-crf)")
        return CrfFrontEnd(crf_model)
    raise MarcoError(f"unknown front end '{name}' (known: {', '.join(FRONT_ENDS)})")
