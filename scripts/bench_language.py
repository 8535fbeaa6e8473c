#!/usr/bin/env python3
"""Time the language front end over the whole development corpus (both SingleSentence
files and both Paragraph files) and print the figure.  Target: under 10 seconds."""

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
    # the first calls load the lexicon, nltk and the helpers (WordNet loads on the first
    # word that neither the lexicon nor spelling repair knows): counted as start-up
    parse_text("turn left toward the zorbulating furniture")
    warm = time.perf_counter() - start
    sentences = steps = 0
    for text in texts:
        result = parse_text(text)
        sentences += len(result.sentences)
        steps += sum(len(r.steps) for sm in result.sentences for r in sm.readings[:1])
        result.facts()
    total = time.perf_counter() - start
    print(f"language front end: {len(texts)} texts, {sentences} sentences, {steps} steps "
          f"in {total:.2f} s (of which {warm:.2f} s start-up); {'OK' if total < 10 else 'TOO SLOW'} (< 10 s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
