#!/usr/bin/env python3
"""Benchmark of --cluster: the local process pool against a Dask LocalCluster, back to back.

Evaluates the same corpus files twice with the asp follower and the result cache off:
first with N local worker processes (the default executor), then with ``--cluster
local:N`` (N single-threaded Dask workers on 127.0.0.1).  Prints both wall times (as
the reports record them: corpus loading to the last run), their ratio, and whether the
two runs' items agree but for their timings, with the CPU seconds of each run's whole
process tree (workers and their solver processes).  On a shared machine the wall times
are noisy: ``--rounds R`` runs both R times, alternating which goes first, and prints the
load average around each run; the CPU figures are less disturbed by other jobs.

    python3 scripts/bench_cluster.py [--workers 2] [--limit N] [--rounds R] [--cluster-first] [FILE ...]
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import threading
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from marco_asp.evaluation import evaluate_files  # noqa: E402


def _without_timings(items):
    return json.loads(json.dumps([
        {**it, "runs": [{k: ({dk: dv for dk, dv in v.items() if not dk.endswith("_ms")}
                             if k == "details" else v) for k, v in r.items() if k != "ms"}
                        for r in it["runs"]]} for it in items]))


class TreeCpu:
    """CPU seconds (user + system) of this process and all its descendants (pool or Dask
    workers, their solver processes, the forkserver), sampled from /proc every 0.2 s
    while a run goes on: a figure that other engineers' load on a shared machine does
    not inflate as it does the wall time.  Linux only; 0 elsewhere."""

    def __init__(self):
        self.seen: dict[int, float] = {}
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._watch, daemon=True)

    @staticmethod
    def _tree() -> dict[int, float]:
        tick = os.sysconf("SC_CLK_TCK")
        parents, cpu = {}, {}
        for entry in os.listdir("/proc"):
            if not entry.isdigit():
                continue
            try:
                with open(f"/proc/{entry}/stat") as f:
                    fields = f.read().rsplit(")", 1)[1].split()
            except OSError:
                continue
            parents[int(entry)] = int(fields[1])
            cpu[int(entry)] = (int(fields[11]) + int(fields[12])) / tick
        mine, frontier = {os.getpid()}, [os.getpid()]
        while frontier:
            p = frontier.pop()
            kids = [c for c, pp in parents.items() if pp == p and c not in mine]
            mine.update(kids)
            frontier.extend(kids)
        return {p: cpu[p] for p in mine if p in cpu}

    def _watch(self):
        while not self._stop.wait(0.2):
            for pid, t in self._tree().items():
                self.seen[pid] = max(t, self.seen.get(pid, 0.0))

    def __enter__(self):
        if os.path.isdir("/proc"):
            self.before = self._tree()
            self._thread.start()
        return self

    def __exit__(self, *exc):
        if self._thread.is_alive():
            self._stop.set()
            self._thread.join()
            for pid, t in self._tree().items():
                self.seen[pid] = max(t, self.seen.get(pid, 0.0))

    def seconds(self) -> float:
        if not hasattr(self, "before"):
            return 0.0
        return sum(t - self.before.get(pid, 0.0) for pid, t in self.seen.items())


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
    ap.add_argument("--rounds", type=int, default=1,
                    help="rounds of both executors, the first of each alternating (ABBA)")
    args = ap.parse_args()
    os.environ["MARCO_ASP_CACHE"] = "off"
    common = dict(follower="asp", options={"cache": False}, limit=args.limit, progress=False)
    def run_local():
        return evaluate_files(args.files, args.maps, jobs=args.workers, **common)

    def run_dask():
        return evaluate_files(args.files, args.maps, cluster=f"local:{args.workers}", **common)

    same = True
    walls: dict[str, list[float]] = {"local": [], "cluster": []}
    cpus: dict[str, list[float]] = {"local": [], "cluster": []}
    for n in range(args.rounds):
        # ABBA: the first of a round alternates, so a load that drifts one way over the
        # minutes falls on both executors alike
        order = ["cluster", "local"] if (n % 2 == 1) != args.cluster_first else ["local", "cluster"]
        reports = {}
        for which in order:
            load = os.getloadavg()[0]
            with TreeCpu() as cpu:
                reports[which] = run_dask() if which == "cluster" else run_local()
            wall = reports[which]["timing"]["wall_s"]
            walls[which].append(wall)
            cpus[which].append(cpu.seconds())
            extra = (f" ({reports[which]['cluster']['batches']} batches)"
                     if which == "cluster" else "")
            label = "local process pool" if which == "local" else f"--cluster local:{args.workers}"
            print(f"round {n + 1}: {label}: {wall:.1f} s wall, {cpus[which][-1]:.1f} s CPU"
                  f"{extra}, load average "
                  f"{load:.1f} -> {os.getloadavg()[0]:.1f}", flush=True)
        local, dask = reports["local"], reports["cluster"]
        same = same and _without_timings(local["items"]) == _without_timings(dask["items"])
        print(f"round {n + 1}: ratio cluster / local: "
              f"{dask['timing']['wall_s'] / local['timing']['wall_s']:.2f}", flush=True)
    runs = sum(len(it["runs"]) for it in local["items"])
    a, b = sum(walls["local"]), sum(walls["cluster"])
    print(f"{len(local['items'])} instructions, {runs} runs, {args.workers} workers, "
          f"{args.rounds} round(s)")
    print(f"local process pool: {a:.1f} s wall, {sum(cpus['local']):.1f} s CPU in all")
    print(f"--cluster local:{args.workers}: {b:.1f} s wall, {sum(cpus['cluster']):.1f} s CPU in all")
    print(f"ratio cluster / local: {b / a:.2f} wall, "
          f"{sum(cpus['cluster']) / max(sum(cpus['local']), 1e-9):.2f} CPU")
    print(f"items identical but for timings: {'yes' if same else 'NO'}")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
