#!/usr/bin/env python3
"""Benchmark of the ASP core: how ground size and time grow with instruction length.

Takes real corpus paragraphs on one map, joins them into one long text, and plans its
first k sentences for growing k, printing the windows it is solved in (one while the
text fits a joint solve, see windows.JOINT_STEPS), the rules of the largest ground
program (the whole text, or one window), ground and solve time, time per sentence and
the process's peak memory.  Figures to read: time per sentence and peak memory should
stay flat once the text is solved in windows.

    python3 scripts/bench_asp.py [--map l] [--max-sentences 40]
"""

from __future__ import annotations

import argparse
import resource
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from marco_asp.language import parse_text  # noqa: E402
from marco_asp.solving.facts import Step  # noqa: E402
from marco_asp.solving.planner import Planner  # noqa: E402
from marco_asp.solving.windows import fits_jointly, long_text_windows, split_by_sentence  # noqa: E402
from marco_asp.world.corpus import load_corpus  # noqa: E402
from marco_asp.world.maps import find_map  # noqa: E402
from marco_asp.world.simulator import Pose  # noqa: E402


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--corpus", default=str(ROOT.parent / "shared" / "corpus" / "sail"))
    ap.add_argument("--map", default="l")
    ap.add_argument("--max-sentences", type=int, default=40)
    ap.add_argument("--step", type=int, default=5)
    ap.add_argument(
        "--time-limit",
        type=float,
        default=600.0,
        dest="time_limit",
        help="for each text (default 600 s: the bench measures, it does not cut)",
    )
    args = ap.parse_args()
    corpus = Path(args.corpus)
    m = find_map(args.map, corpus / "maps")
    items = load_corpus(corpus / f"Paragraph.{args.map}.xml")
    text = " ".join(ins.text.rstrip(" .") + "." for ins in items[:20])
    facts = split_by_sentence(parse_text(text))
    start = Pose(items[0].start, 0)
    t0 = time.perf_counter()
    planner = Planner(m, time_limit=args.time_limit)
    window_rules: list[int] = []
    search = planner._search

    def counted(ctl, *rest):  # the size of each window's ground program, once solved
        plan = search(ctl, *rest)
        window_rules.append(int(ctl.statistics["problem"]["lp"]["rules"]))
        return plan

    planner._search = counted
    print(
        f"static facts (the static modules) grounded once: {1000 * (time.perf_counter() - t0):.0f} ms"
    )
    print(
        f"{'sentences':>9} {'steps':>6} {'windows':>7} {'rules':>8} {'rules/sent':>10}"
        f" {'ground ms':>9} {'solve ms':>9} {'ms/sent':>7} {'peak MB':>7}  status"
    )
    sentences = sorted(facts)
    for k in list(range(args.step, min(args.max_sentences, len(sentences)) + 1, args.step)):
        part = [f for s in sentences[:k] for f in facts[s]]
        planner._grounded.clear()
        planner.window_memo.clear()
        window_rules.clear()
        plan = planner.solve(part, start)
        by_sentence = dict((s, facts[s]) for s in sentences[:k])
        windows = 1 if fits_jointly(by_sentence) else len(long_text_windows(by_sentence))
        # rules of the largest window's ground program (windows.solve_window: grounded
        # once each, not kept) or of the whole text's (kept in the ground cache)
        rules = max(
            [int(ctl.statistics["problem"]["lp"]["rules"]) for ctl in planner._grounded.values()]
            + window_rules
        )
        steps = sum(1 for f in part if isinstance(f, Step))
        peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
        total = plan.ground_ms + plan.solve_ms
        per_sentence = f"{rules / k:.0f}" if windows == 1 else "-"  # a window's share is not k's
        print(
            f"{k:>9} {steps:>6} {windows:>7} {rules:>8} {per_sentence:>10} {plan.ground_ms:>9.0f}"
            f" {plan.solve_ms:>9.0f} {total / k:>7.0f} {peak:>7.0f}  {plan.status}"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
