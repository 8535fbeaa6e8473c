"""Spelling repair: the lexicon word a misspelt token most likely stands for.

Route directors type fast: "aesal" (easel), "interesection", "ahllway", "unitl",
"conataining".  :func:`repair` maps such a token to a word of the lexicon's
vocabulary, or gives None when no repair is plausible.  Guards keep it from doing harm:

- a vocabulary word is returned as itself;
- short words are left alone (a 3-letter token is repaired only when it is one swap of
  adjacent letters away from a vocabulary word: "teh" -> "the");
- the allowed edit distance (nltk's, with transpositions) grows with length: 1 for
  4-5 letters, 2 for 6 and more; a swap of adjacent letters is the commonest typing
  slip, so a 4-5 letter repair that uses one may take a second edit ("aesal" -> easel);
- at distance 2 the first letter must match, or the first two letters be swapped;
- ties go to the candidate sharing the longest prefix, then the same first letter,
  then the nearest length; a tie that remains gives None rather than a coin toss;
- a word longer than :data:`MAX_REPAIR_LENGTH` letters is left alone: no lexicon word is
  near that long, and the candidates of a word grow with the square of its length (the
  two-letter deletions of a 1,000-letter word are half a million strings);
- a real English word is never "repaired" into another one ("then" is not "the", "hall"
  is not "wall"): a token that WordNet knows (when it is installed), that is a common
  function word, or that is a vocabulary word plus a regular inflection, is no
  misspelling.

Speed: a :class:`SpellingRepairer` indexes its vocabulary once by deletions
(symmetric-delete look-up) so that a token is compared with the few vocabulary words
it could be within reach of, and caches answers per token.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable
from functools import lru_cache

from nltk.metrics.distance import edit_distance

# WordNet's word lists are loaded on the first question, not at import (about 0.1 s)
from . import wordnet

# Closed-class English words that WordNet (nouns, verbs, adjectives, adverbs only) does
# not list, and contractions: all real words, so never misspellings of something else.
FUNCTION_WORDS = frozenset(
    """
a about above across after afterwards again against ago ahead all almost along alongside
already also although always am among amongst an and another any anybody anyone
anything anyway anywhere are around as at away back be because been before beforehand
behind being below beneath beside besides between beyond both but by can cannot could
did do does doing done down during each either else enough even ever every everybody
everyone everything everywhere few for from further had has have having he her here
hers herself him himself his how however i if in inside instead into is it its itself
just last least less many may me might mine more most much must my myself near nearly
neither never next no nobody none nor not nothing now of off often on once one onto
only or other others otherwise our ours ourselves out outside over own past per quite
rather same several shall she should since so some somebody someone something
sometimes somewhere soon still such than that the their theirs them themselves then
there thereafter these they this those though through throughout thru thus til till to
together too toward towards twice under underneath unless unlike until unto up upon
us very via was we well were what whatever when whenever where whereas wherever whether
which while who whoever whole whom whose why will with within without would yet you
your yours yourself yourselves
ain't aren't can't couldn't didn't doesn't don't hadn't hasn't haven't he'd he'll he's
i'd i'll i'm i've isn't it'd it'll it's let's she'd she'll she's shouldn't that'll
that's there'd there'll there's they'd they'll they're they've wasn't we'd we'll we're
we've weren't what's where's who's won't wouldn't you'd you'll you're you've
""".split()
)

# Regular inflections: a vocabulary word plus one of these is a real word form.
_INFLECTIONS = ("s", "es", "ed", "d", "ing", "er", "est", "ly", "'s")

_WORD = re.compile(r"[a-z]+(?:'[a-z]+)?")
#: the longest token spelling repair looks at (the lexicon's longest word has 14 letters,
#: "interesection" for "intersection" is the longest slip seen in the corpus)
MAX_REPAIR_LENGTH = 30


def _wordnet_knows(word: str) -> bool | None:
    """Whether WordNet knows ``word``; None when WordNet is not installed."""
    return wordnet.known_word(word) if wordnet.available() else None


def _common_prefix(a: str, b: str) -> int:
    n = 0
    for x, y in zip(a, b):
        if x != y:
            break
        n += 1
    return n


def _deletions(word: str, depth: int) -> set[str]:
    """``word`` and every string made from it by deleting up to ``depth`` letters."""
    found = {word}
    layer = {word}
    for _ in range(depth):
        layer = {w[:i] + w[i + 1 :] for w in layer for i in range(len(w))}
        found |= layer
    return found


class SpellingRepairer:
    """Repairs tokens against one vocabulary; build once per vocabulary, then reuse.

    ``is_real_word(token) -> bool`` says whether a token is a real word and so no
    misspelling.  By default a real word is a function word or one WordNet knows;
    without WordNet, a vocabulary word plus a regular ending ("hallways") also counts,
    since nothing else can tell "floored" from a slip.
    """

    MAX_DELETIONS = 2  # the largest edit distance any length is allowed

    def __init__(
        self, vocabulary: Iterable[str], is_real_word: Callable[[str], bool] | None = None
    ):
        self._spelling: dict[str, str] = {}  # lower case -> the vocabulary's spelling
        for entry in vocabulary:
            self._spelling.setdefault(entry.lower(), entry)
        self.vocabulary = frozenset(self._spelling)
        self._is_real_word = is_real_word or self._default_is_real_word
        # Symmetric-delete index: two words within edit distance d (with adjacent
        # swaps) share a string reachable from both by at most d deletions.
        self._by_deletion: dict[str, list[str]] = {}
        for word in sorted(self.vocabulary):
            if _WORD.fullmatch(word):
                for variant in _deletions(word, self.MAX_DELETIONS):
                    self._by_deletion.setdefault(variant, []).append(word)
        self._cached_repair = lru_cache(maxsize=65536)(self._repair)

    def repair(self, word: str) -> str | None:
        """The vocabulary word ``word`` most likely means, or None (cached per token)."""
        return self._cached_repair(word)

    def _repair(self, word: str) -> str | None:
        token = word.lower()
        if token in self.vocabulary:
            return self._spelling[token]
        if len(token) > MAX_REPAIR_LENGTH or not _WORD.fullmatch(token):
            return None
        candidates = self._candidates(token)
        if not candidates:
            return None
        if self._is_real_word(token):
            return None
        ranked = sorted(candidates)
        if len(ranked) > 1 and ranked[0][:4] == ranked[1][:4]:
            return None  # equally good repairs: no way to choose
        return self._spelling[ranked[0][4]]

    def _candidates(self, token: str) -> list[tuple[int, int, int, int, str]]:
        """(distance, -shared prefix, other first letter, length gap, word) per allowed
        vocabulary word; lower tuples are likelier repairs."""
        length = len(token)
        depth = 1 if length <= 3 else self.MAX_DELETIONS
        nearby = {
            w for variant in _deletions(token, depth) for w in self._by_deletion.get(variant, ())
        }
        found = []
        for candidate in nearby:
            distance = edit_distance(token, candidate, transpositions=True)
            if not self._allowed(token, candidate, distance):
                continue
            found.append(
                (
                    distance,
                    -_common_prefix(token, candidate),
                    int(token[0] != candidate[0]),
                    abs(len(candidate) - length),
                    candidate,
                )
            )
        return found

    @staticmethod
    def _allowed(token: str, candidate: str, distance: int) -> bool:
        length = len(token)
        if length <= 3:
            # Only one swap of adjacent letters: "teh" -> the, but "hal" is no "hall".
            return (
                distance == 1 and len(candidate) == length and edit_distance(token, candidate) == 2
            )
        if distance >= 2 and token[0] != candidate[0] and token[:2] != candidate[1::-1]:
            # Slips in the first letter are rare: at distance 2 a different first
            # letter is allowed only as a swap of the first two ("aesal" -> easel);
            # otherwise "second" would be a slip for "beyond".
            return False
        limit = 1 if length <= 5 else 2
        if distance <= limit:
            return True
        # One swap plus one more slip, for 4-5 letters: a swap saves an edit over
        # plain Levenshtein distance.
        return length <= 5 and distance == limit + 1 and edit_distance(token, candidate) > distance

    def _default_is_real_word(self, token: str) -> bool:
        if token in FUNCTION_WORDS:
            return True
        known = _wordnet_knows(token)
        if known is not None:
            return known
        return any(
            token.endswith(ending) and token[: -len(ending)] in self.vocabulary
            for ending in _INFLECTIONS
        )


@lru_cache(maxsize=16)
def _repairer_for(vocabulary: frozenset) -> SpellingRepairer:
    return SpellingRepairer(vocabulary)


def repair(word: str, vocabulary: Iterable[str] | frozenset) -> str | None:
    """The vocabulary word a misspelt ``word`` most likely means, or None.

    A vocabulary word comes back as itself.  Pass the same frozenset each time: the
    repairer built for it (its index and its cache of answers) is kept and reused.
    """
    if not isinstance(vocabulary, frozenset):
        vocabulary = frozenset(vocabulary)
    return _repairer_for(vocabulary).repair(word)
