#!/usr/bin/env python3
"""Time the language front end over the whole development corpus (both SingleSentence
files and both Paragraph files) in one fresh process and print the figure, start-up
(lexicon, nltk's chunker, WordNet's reader when an unknown word needs it) included.
Target: under 10 seconds."""

from __future__ import annotations

import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from marco_asp.corpus import load_corpus  # noqa: E402
from marco_asp.language import parse_text  # noqa: E402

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
    print(f"language front end: {len(texts)} texts, {sentences} sentences, {steps} steps "
          f"in {total:.2f} s (of which {warm:.2f} s start-up); {'OK' if total < 10 else 'TOO SLOW'} (< 10 s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
