#!/usr/bin/env python3
"""Where a grounding's atoms and rules come from: per predicate, over corpus texts.

Grounds each text as the planner does (its statements and static atoms, pruned; the
start poses as externals) with a clingo observer, and prints per text on average: the
ground atoms of each dynamic predicate, the non-fact ground rules by head predicate
(clingo's own auxiliary rules, from choices and aggregates, grouped by the predicates
in their bodies), and the options of the two phases of a step (offer_implicit/6 by
module, offer_main/6 by kind), whose number drives the size of everything downstream.

    python3 scripts/ground_profile.py Paragraph.l.xml --limit 40
    python3 scripts/ground_profile.py SingleSentence.grid.xml --limit 200 --top 15
"""

from __future__ import annotations

import argparse
import sys
import time
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import clingo  # noqa: E402
from clingo import ast  # noqa: E402

from marco_asp.followers.asp import instruction_text  # noqa: E402
from marco_asp.language import parse_text  # noqa: E402
from marco_asp.solving import facts as F  # noqa: E402
from marco_asp.solving.grounding import Facts, external  # noqa: E402
from marco_asp.solving.planner import Planner  # noqa: E402
from marco_asp.world.corpus import load_corpus  # noqa: E402
from marco_asp.world.maps import HEADINGS, find_map  # noqa: E402


class _Rules:
    """clingo observer: each ground rule's head and body literals."""

    def __init__(self):
        self.rules: list[tuple[tuple, tuple]] = []

    def rule(self, choice, head, body):
        self.rules.append((tuple(head), tuple(body)))

    def weight_rule(self, choice, head, lower_bound, body):
        self.rules.append((tuple(head), tuple(lit for lit, _ in body)))


def profile(planner: Planner, symbols: tuple, place) -> tuple[Counter, Counter, Counter, float]:
    """(atoms, non-fact rules, step options) of one grounding, and its ms."""
    starts = [F.Start(F.Place.of(place), h).symbol() for h in HEADINGS]
    static, rules, _ = planner.program(symbols, starts)
    obs = _Rules()
    ctl = clingo.Control(["-Wnone"])
    ctl.register_observer(obs)
    t0 = time.perf_counter()
    with ast.ProgramBuilder(ctl) as builder:
        for part in static + [Facts(symbols)]:
            builder.add(part.statement)
        for sym in starts:
            builder.add(external(sym))
        for rf in rules:
            for stm in rf.statements:
                builder.add(stm)
    ctl.ground([("base", [])])
    ms = (time.perf_counter() - t0) * 1000
    static_sigs = set(planner.static_parts)
    atoms, by_head, options = Counter(), Counter(), Counter()
    sig_of = {}
    for sa in ctl.symbolic_atoms:
        sig = (sa.symbol.name, len(sa.symbol.arguments))
        if sig in static_sigs:
            continue
        atoms[sig] += 1
        sig_of[sa.literal] = sig
        if sig in (("offer_implicit", 6), ("offer_main", 6)):
            options[f"{sig[0]}:{sa.symbol.arguments[5]}"] += 1
    for head, body in obs.rules:
        if not body:
            continue  # a fact
        sig = sig_of.get(head[0]) if head else ("(constraint)", 0)
        if sig is None:  # clingo's auxiliary atom: named by the predicates it reads
            sig = (
                "(aux of "
                + ",".join(sorted({sig_of.get(abs(lit), ("aux", 0))[0] for lit in body}))
                + ")",
                0,
            )
        by_head[sig] += 1
    return atoms, by_head, options, ms


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("file", help="a SAIL corpus file name (Paragraph.l.xml, ...)")
    ap.add_argument("--corpus", type=Path, default=ROOT.parent / "shared" / "corpus" / "sail")
    ap.add_argument("--limit", type=int, default=40)
    ap.add_argument("--top", type=int, default=25)
    args = ap.parse_args(argv)
    m = find_map("grid" if ".grid." in args.file else "l", args.corpus / "maps")
    planner = Planner(m)
    planner.program([])  # a planner's first grounding is whole; profile the pruned ones
    items = load_corpus(args.corpus / args.file)[: args.limit]
    atoms, rules, options = Counter(), Counter(), Counter()
    ms = 0.0
    for ins in items:
        symbols = tuple(F.symbols(F.as_facts(parse_text(instruction_text(ins)))))
        a, r, o, t = profile(planner, symbols, ins.start)
        atoms += a
        rules += r
        options += o
        ms += t
    n = len(items)
    print(
        f"{n} texts of {args.file}: per text {sum(atoms.values()) / n:.0f} ground atoms,"
        f" {sum(rules.values()) / n:.0f} non-fact rules, {ms / n:.1f} ms grounding"
        " (observed, so slower than the planner's)"
    )
    print(
        "step options per text: "
        + ", ".join(f"{k} {v / n:.1f}" for k, v in sorted(options.items()))
    )
    print(f"{'atoms per text':>40} | non-fact rules per text")
    left = [f"{s[0]}/{s[1]} {v / n:.1f}" for s, v in atoms.most_common(args.top)]
    right = [
        f"{s[0]}{'/' + str(s[1]) if s[1] else ''} {v / n:.1f}"
        for s, v in rules.most_common(args.top)
    ]
    for a, b in zip(left + [""] * (args.top - len(left)), right + [""] * (args.top - len(right))):
        print(f"{a:>40} | {b}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
