#!/usr/bin/env python3
"""Benchmark of --cluster: the local process pool against a Dask LocalCluster, back to back.

Evaluates the same corpus files twice with the asp follower and the result cache off:
first with N local worker processes (the default executor), then with ``--cluster
local:N`` (N single-threaded Dask workers on 127.0.0.1).  Prints both wall times (as
the reports record them: corpus loading to the last run), their ratio, and whether the
two runs' items agree but for their timings.  On a shared machine the figures are
noisy: run it more than once.

    python3 scripts/bench_cluster.py [--workers 2] [--limit N] [--cluster-first] [FILE ...]
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from marco_asp.evaluation import evaluate_files  # noqa: E402


def _without_timings(items):
    return json.loads(json.dumps([
        {**it, "runs": [{k: ({dk: dv for dk, dv in v.items() if not dk.endswith("_ms")}
                             if k == "details" else v) for k, v in r.items() if k != "ms"}
                        for r in it["runs"]]} for it in items]))


def main() -> int:
    sail = ROOT.parent / "shared" / "corpus" / "sail"
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("files", nargs="*", default=[str(sail / "SingleSentence.grid.xml"),
                                                  str(sail / "SingleSentence.l.xml")])
    ap.add_argument("--maps", default=str(sail / "maps"))
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--limit", type=int, default=None)
    ap.add_argument("--cluster-first", action="store_true", dest="cluster_first",
                    help="run the cluster first (load on a shared machine drifts: try both orders)")
    args = ap.parse_args()
    os.environ["MARCO_ASP_CACHE"] = "off"
    common = dict(follower="asp", options={"cache": False}, limit=args.limit, progress=False)
    def run_local():
        return evaluate_files(args.files, args.maps, jobs=args.workers, **common)

    def run_dask():
        return evaluate_files(args.files, args.maps, cluster=f"local:{args.workers}", **common)

    if args.cluster_first:
        dask, local = run_dask(), run_local()
    else:
        local, dask = run_local(), run_dask()
    runs = sum(len(it["runs"]) for it in local["items"])
    a, b = local["timing"]["wall_s"], dask["timing"]["wall_s"]
    print(f"{len(local['items'])} instructions, {runs} runs, {args.workers} workers")
    print(f"local process pool: {a:.1f} s wall")
    print(f"--cluster local:{args.workers}: {b:.1f} s wall ({dask['cluster']['batches']} batches)")
    print(f"ratio cluster / local: {b / a:.2f}")
    same = _without_timings(local["items"]) == _without_timings(dask["items"])
    print(f"items identical but for timings: {'yes' if same else 'NO'}")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
