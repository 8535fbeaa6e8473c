#!/usr/bin/env python3
"""The speed benchmark of issue 8: both development evaluations (single sentences and
paragraphs, Grid and L), result cache off, for one or more checkouts run back to back,
with the wall time, the time per run and where it went (parse, ground, solve, replay;
the stage breakdown of ``evaluate --json``).

    python3 scripts/bench_eval.py                          # this checkout
    python3 scripts/bench_eval.py --tree /tmp/old --tree . # an old checkout, then this one
    python3 scripts/bench_eval.py --compare                # also: same items in every tree

Each evaluation runs in a fresh process of that checkout (``PYTHONPATH=TREE python3 -m
marco_asp evaluate ...``); the JSON reports are kept in ``--out`` (default a temp folder)
so that ``scripts/compare_items.py`` can compare them.  Targets (issue 8): both
evaluations in at most half the wall time of commit 9516689, median single-sentence run
at most 12 ms, paragraph 95th percentile at most 100 ms.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CORPUS = ROOT.parent / "shared" / "corpus" / "sail"
EVALS = {"single": "SingleSentence", "paragraph": "Paragraph"}


def run_eval(tree: Path, kind: str, out: Path, jobs: int | None, corpus: Path) -> dict:
    stem = EVALS[kind]
    # through cli.main, not "-m marco_asp": older checkouts have no __main__
    cmd = [
        sys.executable,
        "-c",
        "import sys; from marco_asp.cli import main; sys.exit(main())",
        "evaluate",
        str(corpus / f"{stem}.grid.xml"),
        str(corpus / f"{stem}.l.xml"),
        "--maps",
        str(corpus / "maps"),
        "--follower",
        "asp",
        "--json",
        str(out),
    ]
    if jobs:
        cmd += ["--jobs", str(jobs)]
    env = dict(os.environ, PYTHONPATH=str(tree), MARCO_ASP_CACHE="off")
    t0 = time.perf_counter()
    subprocess.run(cmd, cwd=tree, env=env, check=True, stdout=subprocess.DEVNULL)
    wall = time.perf_counter() - t0
    report = json.loads(out.read_text(encoding="utf-8"))
    return {"wall_s": wall, "timing": report["timing"]}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--tree",
        action="append",
        type=Path,
        help="a checkout to measure (repeatable; default: this one)",
    )
    ap.add_argument("--jobs", type=int, default=None, help="worker processes (default: cores)")
    ap.add_argument("--out", type=Path, default=None, help="folder for the JSON reports")
    ap.add_argument("--corpus", type=Path, default=CORPUS, help="the SAIL corpus folder")
    ap.add_argument(
        "--compare",
        action="store_true",
        help="check that every tree gives the same items as the first",
    )
    args = ap.parse_args(argv)
    trees = [t.resolve() for t in (args.tree or [ROOT])]
    out = args.out or Path(tempfile.mkdtemp(prefix="marco-bench-"))
    out.mkdir(parents=True, exist_ok=True)
    print(
        f"machine: {os.cpu_count()} cores, load average {os.getloadavg()[0]:.1f}; reports in {out}"
    )
    results = {}
    for n, tree in enumerate(trees):
        for kind in EVALS:
            path = out / f"{n}-{kind}.json"
            results[(n, kind)] = run_eval(tree, kind, path, args.jobs, args.corpus)
            t = results[(n, kind)]["timing"].get(kind, {})
            stages = t.get("stages", {})
            breakdown = (
                ", ".join(f"{s} {v['total_s']:.1f} s" for s, v in stages.items()) or "no stages"
            )
            print(
                f"[{n}] {tree}  {kind:9s}: wall {results[(n, kind)]['wall_s']:6.1f} s, "
                f"median {t.get('median_ms', 0):6.1f} ms, p95 {t.get('p95_ms', 0):6.1f} ms "
                f"per run ({breakdown})",
                flush=True,
            )
        total = sum(results[(n, k)]["wall_s"] for k in EVALS)
        print(f"[{n}] both evaluations: {total:.1f} s", flush=True)
    if len(trees) > 1:
        first = sum(results[(0, k)]["wall_s"] for k in EVALS)
        for n in range(1, len(trees)):
            total = sum(results[(n, k)]["wall_s"] for k in EVALS)
            print(f"[{n}] / [0]: {total / first:.2f} of the wall time")
    status = 0
    if args.compare and len(trees) > 1:
        sys.path.insert(0, str(ROOT / "scripts"))
        from compare_items import compare

        for n in range(1, len(trees)):
            for kind in EVALS:
                old = json.loads((out / f"0-{kind}.json").read_text(encoding="utf-8"))
                new = json.loads((out / f"{n}-{kind}.json").read_text(encoding="utf-8"))
                diffs = compare(old, new)
                print(f"[{n}] {kind}: {len(diffs)} runs differ from [0]")
                for d in diffs[:10]:
                    print("   ", d)
                status = status or (1 if diffs else 0)
    return status


if __name__ == "__main__":
    sys.exit(main())
