"""``marco-asp parse "TEXT"``: show how the language front end reads a route instruction."""

from __future__ import annotations

import sys

from ...language import parse_text
from ...package import __version__
from .. import paths
from ..inputs import text_argument
from ..outputs import write_json_output


def add_arguments(parser) -> None:
    parser.add_argument(
        "text", nargs="+", help="instruction text (several words are joined; '-' reads stdin)"
    )
    parser.add_argument("--facts-only", action="store_true", help="print only the ASP facts")
    parser.add_argument(
        "--json", metavar="PATH", help="write the parse as JSON to PATH ('-' for stdout)"
    )


def _frame_text(frame, indent: str = "    ") -> str:
    keep = frame.as_dict()
    return indent + repr(keep)


def parse_record(result) -> dict:
    """The JSON of a parse: per sentence its tokens, readings (steps) and what was left."""
    return {
        "sentences": [
            {
                "index": sm.index,
                "text": sm.text,
                "tokens": [
                    {"word": t.word, "cat": t.cat, "concept": t.concept, "source": t.source}
                    for t in sm.tokens
                ],
                "readings": [
                    {"cost": r.cost, "steps": [s.describe() for s in r.steps]} for r in sm.readings
                ],
                "skipped": sm.error or None,
                "dropped": list(sm.dropped),
                "unknown": list(sm.unknown),
            }
            for sm in result.sentences
        ],
        "facts": result.facts_text(),
        "warnings": list(result.warnings),
    }


def io_paths(args):
    """What the guard compares (marco_asp/io/guard.py): the text is no file."""
    return paths.outputs(args, "json"), []


def run(args) -> int:
    text = text_argument(args.text[0]) if args.text == ["-"] else " ".join(args.text)
    result = parse_text(text)
    steps = any(r.steps for sm in result.sentences for r in sm.readings)
    out = sys.stderr if args.json == "-" else sys.stdout
    for w in result.warnings:
        print(f"warning: {w}", file=sys.stderr)
    if not result.sentences:
        pass  # an empty text: nothing to show, said below (the facts would be none)
    elif args.facts_only:
        print(result.facts_text(), end="", file=out)
    else:
        for sm in result.sentences:
            print(f"sentence {sm.index}: {sm.text}", file=out)
            print("  tokens: " + " ".join(str(t) for t in sm.tokens), file=out)
            print("  frames:", file=out)
            for f in sm.frames:
                print(_frame_text(f), file=out)
            if sm.error:
                print(f"  skipped: {sm.error}", file=out)
            for r, reading in enumerate(sm.readings, 1):
                print(f"  reading {r} (cost {reading.cost}):", file=out)
                for i, step in enumerate(reading.steps, 1):
                    print(f"    {i}. {step.describe()}", file=out)
            if sm.dropped:
                print("  dropped: " + "; ".join(sm.dropped), file=out)
        print("facts:", file=out)
        print(result.facts_text(), end="", file=out)
    if args.json:
        write_json_output(
            args.json,
            {
                "version": __version__,
                "text": text,
                **parse_record(result),
                "exit_status": 0 if steps else 1,
            },
        )
    if not steps:
        print(
            "marco-asp: nothing to follow: "
            + ("the text is empty" if not text.strip() else "no sentence of the text gives a step"),
            file=sys.stderr,
        )
        return 1
    return 0
