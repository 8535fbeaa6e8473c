#!/usr/bin/env python3
"""Print the instruction facts (and the front end's warnings) of every text of the
development corpus: the four SAIL files and the Oracle development folds, each text
whole, as the follower joins it, and sentence by sentence.  A refactor of the
language front end must leave this output unchanged:

    python3 scripts/dump_facts.py > before.txt
    ... change the modeler ...
    python3 scripts/dump_facts.py > after.txt && diff before.txt after.txt
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from marco_asp.followers.asp import instruction_text  # noqa: E402
from marco_asp.language import parse_text  # noqa: E402
from marco_asp.world.corpus import load_corpus  # noqa: E402

CORPUS = ROOT.parent / "shared" / "corpus"
FILES = [
    "sail/SingleSentence.grid.xml",
    "sail/SingleSentence.l.xml",
    "sail/Paragraph.grid.xml",
    "sail/Paragraph.l.xml",
] + [f"oracle/dev-fold{i}.ccgsettrc" for i in range(5)]


def texts(corpus: Path) -> list[str]:
    """Every distinct text to model, in corpus order."""
    out: dict[str, None] = {}
    for name in FILES:
        for ins in load_corpus(corpus / name):
            for t in [ins.text, instruction_text(ins), *ins.sentences]:
                if t and t.strip():
                    out.setdefault(t, None)
    return list(out)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--corpus", type=Path, default=CORPUS, help="corpus folder (default ../shared/corpus)"
    )
    args = ap.parse_args(argv)
    out = sys.stdout
    for text in texts(args.corpus):
        result = parse_text(text)
        out.write(f"### {text}\n")
        out.write(result.facts_text())
        for w in result.warnings:
            out.write(f"% warning: {w}\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
