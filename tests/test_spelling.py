"""Spelling repair against a lexicon vocabulary (marco_asp.language.spelling)."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from collections import Counter

import pytest

from marco_asp.language import spelling, wordnet
from marco_asp.language.spelling import FUNCTION_WORDS, SpellingRepairer, repair

# Concept and function words a route-instruction lexicon would have.
VOCABULARY = frozenset(
    """
easel intersection hallway alley alleyway containing butterfly position forward until
the to with when turn floor blue lamp toward another pictures segments black hall wall
one take times
""".split()
)

# Misspellings that directors really typed in the SAIL corpus, with what they meant.
CORPUS_MISSPELLINGS = {
    "aesal": "easel",  # one swap plus one slip, 5 letters
    "intesection": "intersection",
    "interesection": "intersection",
    "intersectino": "intersection",
    "conataining": "containing",
    "ahllway": "hallway",
    "halllway": "hallway",
    "buterfly": "butterfly",
    "butterlfy": "butterfly",
    "postion": "position",
    "postition": "position",
    "foward": "forward",
    "unitl": "until",
    "unti": "until",
    "teh": "the",  # 3 letters, but a single swap
    "whne": "when",
    "wiht": "with",
    "tunr": "turn",
    "flor": "floor",
    "bvlue": "blue",
    "lampl": "lamp",
    "towad": "toward",
    "antoher": "another",
    "pcitures": "pictures",
    "segements": "segments",
    "oine": "one",
    "taek": "take",
    "tiems": "times",
}


def corpus_tokens(corpus_dir) -> list[str]:
    tokens: list[str] = []
    for path in sorted((corpus_dir / "sail").glob("*.xml")):
        for instruction in ET.parse(path).iter("instruction"):
            tokens += re.findall(r"[a-z]+(?:'[a-z]+)?", (instruction.text or "").lower())
    return tokens


@pytest.fixture(scope="module")
def tokens(corpus_dir) -> list[str]:
    return corpus_tokens(corpus_dir)


@pytest.fixture(scope="module")
def with_wordnet():
    wordnet.reset()
    assert wordnet.available(), "WordNet missing: run scripts/setup.sh"
    yield
    wordnet.reset()


@pytest.fixture
def without_wordnet(monkeypatch):
    """Spelling as on a machine without WordNet (nothing warns: the stub says 'absent')."""
    monkeypatch.setattr(spelling, "_wordnet_knows", lambda word: None)


def test_corpus_misspellings_are_real_and_repaired(tokens, with_wordnet):
    seen = set(tokens)
    missing = sorted(set(CORPUS_MISSPELLINGS) - seen)
    assert not missing, f"not in the corpus: {missing}"
    repaired = {typo: repair(typo, VOCABULARY) for typo in CORPUS_MISSPELLINGS}
    assert repaired == CORPUS_MISSPELLINGS


@pytest.mark.parametrize(
    "typo, meant",
    [
        ("easle", "easel"),
        ("hallwary", "hallway"),
        ("allyway", "alleyway"),
        ("blakc", "black"),
        ("Aesal", "easel"),
    ],
)
def test_other_typical_slips(typo, meant, with_wordnet):
    assert repair(typo, VOCABULARY) == meant


@pytest.mark.parametrize("word", sorted(VOCABULARY))
def test_vocabulary_word_is_itself(word):
    assert repair(word, VOCABULARY) == word


def test_vocabulary_spelling_is_kept():
    assert SpellingRepairer(["Easel"]).repair("easel") == "Easel"
    assert SpellingRepairer(["Easel"]).repair("aesal") == "Easel"


def test_real_words_are_not_repaired_into_others(with_wordnet):
    # "then" is one letter from "the", "hall" one from "wall", "black" from "back".
    vocabulary = frozenset({"the", "wall", "back", "left", "chair", "floor"})
    for word in ("then", "them", "hall", "ball", "black", "lift", "chain", "flower"):
        assert repair(word, vocabulary) is None, word
    # Both vocabulary words: each stays itself.
    assert repair("hall", {"hall", "wall"}) == "hall"
    assert repair("wall", {"hall", "wall"}) == "wall"


def test_function_words_are_real_even_without_wordnet(without_wordnet):
    repairer = SpellingRepairer({"the", "when", "well", "there"})
    for word in ("then", "they", "where", "were", "will", "these"):
        assert repairer.repair(word) is None, word
    assert repairer.repair("whne") == "when"


def test_inflections_are_real_without_wordnet(without_wordnet):
    repairer = SpellingRepairer({"hallway", "turn", "move"})
    assert repairer.repair("hallways") is None
    assert repairer.repair("turned") is None
    assert repairer.repair("moved") is None
    assert repairer.repair("ahllway") == "hallway"


def test_short_words_only_swaps(with_wordnet):
    vocabulary = {"the", "hall", "to", "left"}
    assert repair("teh", vocabulary) == "the"
    assert repair("ot", vocabulary) == "to"
    assert repair("hal", vocabulary) is None  # an insertion, not a swap
    assert repair("lft", vocabulary) is None
    assert repair("th", vocabulary) is None


def test_distance_limit_scales_with_length():
    anything_goes = SpellingRepairer(
        {"floor", "position", "intersection", "easel"}, is_real_word=lambda w: False
    )
    assert anything_goes.repair("flor") == "floor"  # 4 letters, distance 1
    assert anything_goes.repair("flxxr") is None  # 5 letters, distance 2
    assert anything_goes.repair("aesal") == "easel"  # 5 letters, swap + 1
    assert anything_goes.repair("postition") == "position"  # 9 letters, distance 2
    assert anything_goes.repair("positxxxn") is None  # distance 3
    assert anything_goes.repair("intrsctn") is None  # distance 4


def test_first_letter_guard():
    anything_goes = SpellingRepairer({"beyond", "easel"}, is_real_word=lambda w: False)
    assert anything_goes.repair("second") is None  # distance 2, other first letter
    assert anything_goes.repair("aesal") == "easel"  # first two letters swapped


def test_ties_break_by_prefix_then_length_else_none():
    anything_goes = lambda vocabulary: SpellingRepairer(  # noqa: E731
        vocabulary, is_real_word=lambda w: False
    )
    # "oine": one (delete i, shares "o") beats line (substitute, shares nothing).
    assert anything_goes({"one", "line"}).repair("oine") == "one"
    # "towars": toward and towards both distance 1 and share "towar": same length wins.
    assert anything_goes({"toward", "towards"}).repair("towars") == "toward"
    # "doen": done (swap) and down (substitution) tie on everything: no guess.
    assert anything_goes({"done", "down"}).repair("doen") is None


def test_non_words_are_left_alone():
    vocabulary = {"pink", "flowered", "two"}
    for token in ("3", "pink-flowered", "tw0", ""):
        assert repair(token, vocabulary) is None


def test_module_level_repair_reuses_one_repairer_per_vocabulary():
    vocabulary = frozenset({"easel", "lamp", "sofa"})
    spelling._repairer_for.cache_clear()
    repair("aesal", vocabulary)
    repair("lampl", vocabulary)
    repair("sofa", set(vocabulary))  # an equal set finds the same repairer
    info = spelling._repairer_for.cache_info()
    assert (info.misses, info.hits) == (1, 2)


def test_whole_corpus_changes_no_vocabulary_word(tokens, with_wordnet):
    # (how fast: scripts/bench_language.py)
    counts = Counter(tokens)
    # A vocabulary as a lexicon would have it: the corpus' frequent real words.
    vocabulary = frozenset(
        w for w, n in counts.items() if n >= 5 and (w in FUNCTION_WORDS or wordnet.known_word(w))
    )
    repairer = SpellingRepairer(vocabulary)
    repaired = [repairer.repair(token) for token in tokens]
    changes = {t: r for t, r in zip(tokens, repaired) if r is not None and r != t}
    assert not set(changes) & vocabulary
    assert changes["aesal"] == "easel" and changes["interesection"] == "intersection"
    # Every change is of a token WordNet does not know: no real word is "repaired".
    assert not [t for t in changes if wordnet.known_word(t)]
    assert len(changes) >= 30
