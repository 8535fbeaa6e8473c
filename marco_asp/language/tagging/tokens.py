"""The tokens the tagger labels: the project lexicon's tokens of a sentence.

A token is a word or a multi-word lexicon phrase ("red brick", "to your right") with
its lexicon class.  The class is what generalises from one map to another: the
content classes (floors, objects, pictures) keep only their category, so that a model
trained where the hall is "blue" and the object a "lamp" reads "brick" and "easel"
alike; the closed classes (directions, numbers, condition words, verbs, kinds of
place) keep their concept, since "left" and "right" must stay apart.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..lexicon import tag
from ..text import split_sentences, tokenize

#: categories whose concept names a thing of one particular map (kept out of the class)
CONTENT_CATEGORIES = ("FLOOR", "OBJ", "PIC")


@dataclass(frozen=True)
class Tok:
    word: str  # as written (a phrase keeps its spaces)
    cat: str  # lexicon category (FLOOR, DIR, VERB, ... UNK)
    concept: str  # concept id within the category ("brick", "left", "go")

    @property
    def lexclass(self) -> str:
        """The token's lexicon class, as the CRF's features see it."""
        if self.cat in CONTENT_CATEGORIES or self.cat == "UNK":
            return self.cat
        return f"{self.cat}:{self.concept}"


def sentence_tokens(sentence: str) -> list[Tok]:
    """The tagged tokens of one sentence (commas included: they separate clauses)."""
    return [Tok(t.word, t.cat, t.concept) for t in tag(tokenize(sentence))]


def text_sentences(text: str) -> list[str]:
    """The sentences of a text, split as the rule grammar splits them."""
    return split_sentences(text)
