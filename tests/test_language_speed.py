"""The front end's own replacements for nltk's chunker and edit distance (imported
instead of nltk for a cheap start-up) agree with nltk; the WordNet answer cache is
current and is what the corpus words get; the whole corpus parses fast and without
loading WordNet's reader."""

import json
import random
import subprocess
import sys
import time
from pathlib import Path

from marco_asp.corpus import load_corpus
from marco_asp.language import lexicon
from marco_asp.language.distance import edit_distance
from marco_asp.language.grammar import GRAMMAR, chunk
from marco_asp.language.lexicon import tag
from marco_asp.language.text import split_sentences, tokenize

ROOT = Path(__file__).resolve().parents[1]
CORPUS = ROOT.parent / "shared" / "corpus" / "sail"
FILES = ["SingleSentence.grid.xml", "SingleSentence.l.xml", "Paragraph.grid.xml", "Paragraph.l.xml"]


def _shape(tree):
    if hasattr(tree, "label"):
        return (tree.label(), tuple(_shape(c) for c in tree))
    return tuple(tree)


def test_chunker_agrees_with_nltk_on_the_corpus():
    import nltk

    reference = nltk.RegexpParser(GRAMMAR)
    sentences = [s for ins in load_corpus(CORPUS / "Paragraph.grid.xml") for s in split_sentences(ins.text)]
    sentences += ["", "turn", "the the the", "go go go left left the the blue hall hall"]
    assert len(sentences) > 900
    for s in sentences:
        tokens = tag(tokenize(s))
        leaves = [(str(i), t.cat) for i, t in enumerate(tokens)]
        ours = _shape(chunk(tokens))
        theirs = _shape(reference.parse(leaves)) if leaves else ("S", ())
        assert ours == theirs, s


def test_edit_distance_agrees_with_nltk():
    from nltk.metrics.distance import edit_distance as nltk_distance

    assert edit_distance("teh", "the", transpositions=True) == 1
    assert edit_distance("teh", "the") == 2
    assert edit_distance("intesection", "intersection") == 1
    rng = random.Random(7)
    for _ in range(3000):
        a = "".join(rng.choice("abcd") for _ in range(rng.randint(0, 6)))
        b = "".join(rng.choice("abcd") for _ in range(rng.randint(0, 6)))
        for tr in (False, True):
            assert edit_distance(a, b, transpositions=tr) == nltk_distance(a, b, transpositions=tr), (a, b, tr)


def test_wordnet_cache_is_current():
    data = json.loads(lexicon.WORDNET_CACHE.read_text())
    assert data["key"] == lexicon._wordnet_key(lexicon.default_lexicon()), (
        "lexicon changed: run scripts/bench_language.py --refresh-wordnet-cache")
    assert data["words"], "the cache holds the corpus words that reach WordNet"


def test_whole_corpus_parses_fast_without_wordnet_reader():
    # a fresh process, as a user or the bench gets it: start-up included
    code = ("import time; t = time.perf_counter()\n"
            "from marco_asp.corpus import load_corpus\n"
            "from marco_asp.language import parse_text, wordnet\n"
            f"texts = [i.text for f in {FILES!r} for i in load_corpus({str(CORPUS)!r} + '/' + f)]\n"
            "n = sum(len(parse_text(x).sentences) for x in texts)\n"
            "print(n, wordnet._reader is not None, time.perf_counter() - t)\n")
    start = time.perf_counter()
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, check=True)
    wall = time.perf_counter() - start
    n, loaded, _ = out.stdout.split()
    assert int(n) > 4000
    assert loaded == "False", "a corpus word reached WordNet's reader: refresh the WordNet cache"
    assert wall < 10, f"whole corpus took {wall:.1f} s"
