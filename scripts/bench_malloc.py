#!/usr/bin/env python3
"""Benchmark of the allocator (marco_asp/cli/allocator.py): the planner's work on the first
N texts of a development file, run once with glibc's malloc and once with jemalloc
preloaded, each in a fresh process, alternately for a few rounds; prints the CPU time of
each run, ground and solve time summed over the runs, and whether the plans (status,
cost, final pose, every step's poses) are the same.

    python3 scripts/bench_malloc.py [--file SingleSentence.grid.xml] [--limit 100] [--rounds 3]

CPU time, not wall time, so that it means something on a shared machine; the texts are
parsed before the clock starts (the front end does not depend on the allocator).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CORPUS = ROOT.parent / "shared" / "corpus" / "sail"


def child(path: Path, maps: Path, limit: int) -> dict:
    """The measurement itself (in the process whose allocator is measured)."""
    sys.path.insert(0, str(ROOT))
    from marco_asp.experiments.protocol import start_headings
    from marco_asp.followers.asp import instruction_text
    from marco_asp.language import parse_text
    from marco_asp.solving import facts as F
    from marco_asp.solving.planner import Planner
    from marco_asp.world.corpus import load_corpus
    from marco_asp.world.maps import find_map
    from marco_asp.world.simulator import Pose

    items = load_corpus(path)[:limit]
    m = find_map(items[0].map, maps)
    texts = [(ins, F.as_facts(parse_text(instruction_text(ins)))) for ins in items]
    planner = Planner(m, time_limit=100.0)
    digest = hashlib.sha256()
    ground = solve = 0.0
    runs = 0
    c0 = time.process_time()
    for ins, facts in texts:
        for heading in start_headings(ins):
            plan = planner.solve(facts, Pose(ins.start, heading))
            ground += plan.ground_ms
            solve += plan.solve_ms
            runs += 1
            digest.update(
                repr(
                    (
                        plan.status,
                        plan.cost,
                        plan.final,
                        [
                            (str(st.step), st.begin, st.mid, st.end, st.inferred)
                            for st in plan.steps
                        ],
                    )
                ).encode()
            )
    return {
        "cpu_s": time.process_time() - c0,
        "ground_s": ground / 1000,
        "solve_s": solve / 1000,
        "runs": runs,
        "plans": digest.hexdigest()[:16],
        "preload": os.environ.get("LD_PRELOAD", ""),
    }


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--file", default="SingleSentence.grid.xml", help="a SAIL file (in --corpus)")
    ap.add_argument("--corpus", type=Path, default=CORPUS)
    ap.add_argument("--limit", type=int, default=100, help="texts (default 100)")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    path = args.corpus / args.file
    if args.child:
        print(json.dumps(child(path, args.corpus / "maps", args.limit)))
        return 0
    from marco_asp.cli.allocator import library

    lib = library()
    if lib is None:
        print(
            "bench_malloc: jemalloc is not installed (Debian: apt-get install libjemalloc2)",
            file=sys.stderr,
        )
        return 1
    cmd = [
        sys.executable,
        __file__,
        "--child",
        "--file",
        args.file,
        "--corpus",
        str(args.corpus),
        "--limit",
        str(args.limit),
    ]
    base = {k: v for k, v in os.environ.items() if k != "LD_PRELOAD"}
    setups = {"glibc": base, "jemalloc": dict(base, LD_PRELOAD=lib)}
    results: dict[str, list[dict]] = {name: [] for name in setups}
    print(f"{args.file}, first {args.limit} texts, load average {os.getloadavg()[0]:.1f}")
    for _ in range(args.rounds):
        for name, env in setups.items():
            out = subprocess.run(cmd, env=env, check=True, capture_output=True, text=True).stdout
            r = json.loads(out.strip().splitlines()[-1])
            results[name].append(r)
            print(
                f"  {name:8s}: CPU {r['cpu_s']:6.2f} s  (ground {r['ground_s']:6.2f} s,"
                f" solve {r['solve_s']:5.2f} s, {r['runs']} runs)  plans {r['plans']}",
                flush=True,
            )
    best = {name: min(r["cpu_s"] for r in rs) for name, rs in results.items()}
    same = len({r["plans"] for rs in results.values() for r in rs}) == 1
    print(
        f"best CPU: glibc {best['glibc']:.2f} s, jemalloc {best['jemalloc']:.2f} s"
        f" (ratio {best['jemalloc'] / best['glibc']:.2f}); plans {'the same' if same else 'DIFFER'}"
    )
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
