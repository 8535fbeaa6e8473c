#!/usr/bin/env python3
"""Time the language front end over the whole development corpus (both SingleSentence
files and both Paragraph files) in one fresh process and print the figure, start-up
(lexicon, nltk's chunker, WordNet's reader when an unknown word needs it) included.
Target: under 10 seconds.  Then the spelling repairer alone over every corpus token,
against a vocabulary of the corpus's frequent real words (as tests/test_spelling.py
builds it).  Target: under 1.5 seconds."""

from __future__ import annotations

import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from marco_asp.language import parse_text  # noqa: E402
from marco_asp.world.corpus import load_corpus  # noqa: E402

CORPUS = ROOT.parent / "shared" / "corpus" / "sail"
FILES = ["SingleSentence.grid.xml", "SingleSentence.l.xml", "Paragraph.grid.xml", "Paragraph.l.xml"]


def main() -> int:
    texts = [ins.text for name in FILES for ins in load_corpus(CORPUS / name)]
    start = time.perf_counter()
    # the first call loads the lexicon and the chunker: counted as start-up (WordNet's
    # reader loads later, for the first word that the lexicon, inflection and spelling
    # repair all fail on; its load is counted in the total)
    parse_text("turn left toward the hatrack")
    warm = time.perf_counter() - start
    sentences = steps = 0
    for text in texts:
        result = parse_text(text)
        sentences += len(result.sentences)
        steps += sum(len(r.steps) for sm in result.sentences for r in sm.readings[:1])
        result.facts()
    total = time.perf_counter() - start
    from marco_asp.language import wordnet

    print(f"WordNet reader loaded: {wordnet._reader is not None}")
    print(
        f"language front end: {len(texts)} texts, {sentences} sentences, {steps} steps "
        f"in {total:.2f} s (of which {warm:.2f} s start-up); {'OK' if total < 10 else 'TOO SLOW'} (< 10 s)"
    )
    print(spelling_figure())
    return 0


def spelling_figure() -> str:
    import re
    import xml.etree.ElementTree as ET
    from collections import Counter

    from marco_asp.language import wordnet
    from marco_asp.language.spelling import FUNCTION_WORDS, SpellingRepairer

    tokens: list[str] = []
    for path in sorted(CORPUS.glob("*.xml")):
        for instruction in ET.parse(path).iter("instruction"):
            tokens += re.findall(r"[a-z]+(?:'[a-z]+)?", (instruction.text or "").lower())
    counts = Counter(tokens)
    vocabulary = frozenset(
        w for w, n in counts.items() if n >= 5 and (w in FUNCTION_WORDS or wordnet.known_word(w))
    )
    start = time.perf_counter()
    repairer = SpellingRepairer(vocabulary)
    for token in tokens:
        repairer.repair(token)
    took = time.perf_counter() - start
    return (
        f"spelling repair: {len(tokens)} tokens in {took:.2f} s;"
        f" {'OK' if took < 1.5 else 'TOO SLOW'} (< 1.5 s)"
    )


if __name__ == "__main__":
    sys.exit(main())
