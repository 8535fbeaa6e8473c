"""``marco-asp parse "TEXT"``: show how the language front end reads a route instruction."""

from __future__ import annotations

HELP = "show the tokens, frames, steps and facts the language front end makes of TEXT"


def add_arguments(parser) -> None:
    parser.add_argument("text", nargs="+", help="instruction text (several words are joined)")
    parser.add_argument("--facts-only", action="store_true", help="print only the ASP facts")


def _frame_text(frame, indent: str = "    ") -> str:
    keep = frame.as_dict()
    return indent + repr(keep)


def run(args) -> int:
    from ..language import parse_text

    result = parse_text(" ".join(args.text))
    if args.facts_only:
        print(result.facts_text(), end="")
        return 0
    for sm in result.sentences:
        print(f"sentence {sm.index}: {sm.text}")
        print("  tokens: " + " ".join(str(t) for t in sm.tokens))
        print("  frames:")
        for f in sm.frames:
            print(_frame_text(f))
        if sm.error:
            print(f"  skipped: {sm.error}")
        for r, reading in enumerate(sm.readings, 1):
            print(f"  reading {r} (cost {reading.cost}):")
            for i, step in enumerate(reading.steps, 1):
                print(f"    {i}. {step.describe()}")
        if sm.dropped:
            print("  dropped: " + "; ".join(sm.dropped))
    print("facts:")
    print(result.facts_text(), end="")
    for w in result.warnings:
        print(f"warning: {w}")
    return 0
