#!/usr/bin/env python3
"""Benchmark of the ASP core: how ground size and time grow with instruction length.

Takes real corpus paragraphs on one map, joins them into one long text, and plans its
first k sentences for growing k, printing ground atoms and rules, ground and solve
time.  The figure to read is rules per sentence: it should stay flat (linear growth).

    python3 scripts/bench_asp.py [--map l] [--max-sentences 40]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from marco_asp.corpus import load_corpus  # noqa: E402
from marco_asp.language import parse_text  # noqa: E402
from marco_asp.maps import find_map  # noqa: E402
from marco_asp.planner import Planner, split_by_sentence  # noqa: E402
from marco_asp.simulator import Pose  # noqa: E402


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--corpus", default=str(ROOT.parent / "shared" / "corpus" / "sail"))
    ap.add_argument("--map", default="l")
    ap.add_argument("--max-sentences", type=int, default=40)
    ap.add_argument("--step", type=int, default=5)
    args = ap.parse_args()
    corpus = Path(args.corpus)
    m = find_map(args.map, corpus / "maps")
    items = load_corpus(corpus / f"Paragraph.{args.map}.xml")
    text = " ".join(ins.text.rstrip(" .") + "." for ins in items[:20])
    facts = split_by_sentence(parse_text(text))
    start = Pose(items[0].start, 0)
    t0 = time.perf_counter()
    planner = Planner(m, time_limit=60)
    print(f"static facts (world, perception) grounded once: {1000 * (time.perf_counter() - t0):.0f} ms")
    print(f"{'sentences':>9} {'steps':>6} {'atoms':>8} {'rules':>8} {'rules/sent':>10}"
          f" {'ground ms':>9} {'solve ms':>9}  status")
    sentences = sorted(facts)
    for k in list(range(args.step, min(args.max_sentences, len(sentences)) + 1, args.step)):
        part = [f for s in sentences[:k] for f in facts[s]]
        plan = planner.solve(part, start)
        ctl = planner._grounded[(part, start.place)][0]
        lp = ctl.statistics["problem"]["lp"]
        steps = part.count("step(")
        print(f"{k:>9} {steps:>6} {int(lp['atoms']):>8} {int(lp['rules']):>8}"
              f" {lp['rules'] / k:>10.0f} {plan.ground_ms:>9.0f} {plan.solve_ms:>9.0f}  {plan.status}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
