"""``marco-asp coverage FILE...``: how much of a corpus the language front end models."""

from __future__ import annotations

import os
import sys
from collections import Counter

from ...language import parse_text
from ...package import __version__
from ...world.corpus import load_corpus
from .. import paths
from ..inputs import corpus_paths, count, scratch_folder
from ..outputs import write_json_output


def add_arguments(parser) -> None:
    parser.add_argument(
        "files",
        nargs="+",
        metavar="FILE",
        help="SAIL XML or Oracle corpus files ('-' reads one from stdin)",
    )
    parser.add_argument(
        "--json", metavar="PATH", help="also write the figures as JSON to PATH ('-' for stdout)"
    )
    parser.add_argument(
        "--top", type=count, default=15, help="how many unknown words and gaps to list"
    )


def measure(texts: list[str], top: int = 15) -> dict:
    """Coverage figures over instruction texts (each text is one or more sentences)."""
    sentences = with_cas = 0
    unknown, gaps, skipped = Counter(), Counter(), Counter()
    for text in texts:
        result = parse_text(text)
        for sm in result.sentences:
            sentences += 1
            if any(r.steps for r in sm.readings):
                with_cas += 1
            else:
                skipped[_shape(sm)] += 1
            unknown.update(sm.unknown)
            for d in sm.dropped:
                gaps[d.lower()] += 1
    return {
        "sentences": sentences,
        "with_cas": with_cas,
        "coverage": round(with_cas / sentences, 4) if sentences else 0.0,
        "unknown_words": dict(unknown.most_common(top)),
        "gaps": dict(gaps.most_common(top)),
        "skipped_shapes": dict(skipped.most_common(top)),
    }


def _shape(sm) -> str:
    """A sentence's tag sequence ("PRON BE VERB DET OBJ"): what kind of text is missed."""
    return " ".join(t.cat for t in sm.tokens) or "(empty)"


def io_paths(args):
    """What the guard compares (marco_asp/io/guard.py): the outputs and every input."""
    return paths.outputs(args, "json"), paths.files("corpus file", args.files)


def run(args) -> int:
    texts = []
    with scratch_folder() as scratch:
        for path in corpus_paths(args.files, scratch):
            for ins in load_corpus(path):
                texts.append(ins.text)
    figures = measure(texts, args.top)
    out = sys.stderr if args.json == "-" else sys.stdout
    print(f"sentences: {figures['sentences']}", file=out)
    print(f"with at least one compound action specification: {figures['with_cas']}", file=out)
    print(f"coverage: {figures['coverage']:.4f}", file=out)
    print(
        "unknown words: "
        + (", ".join(f"{w} ({n})" for w, n in figures["unknown_words"].items()) or "none"),
        file=out,
    )
    print("most frequent dropped constituents:", file=out)
    for g, n in figures["gaps"].items():
        print(f"  {n:4d}  {g}", file=out)
    print("most frequent shapes of skipped sentences:", file=out)
    for g, n in figures["skipped_shapes"].items():
        print(f"  {n:4d}  {g}", file=out)
    if args.json:
        files = [f if f == "-" else os.path.abspath(f) for f in args.files]
        write_json_output(args.json, {"version": __version__, "files": files, **figures})
    return 0
