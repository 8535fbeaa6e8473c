#!/usr/bin/env python3
"""Benchmark of --cluster: the local process pool against a Dask LocalCluster, back to back.

Evaluates the same corpus files twice with the asp follower and the result cache off:
first with N local worker processes (the default executor), then with ``--cluster
local:N`` (N single-threaded Dask workers on 127.0.0.1).  Prints both wall times (the
whole call, as the command takes it: for the cluster from starting it to closing it, and
those three parts), their ratio, the CPU seconds of each run's whole process tree
(workers and their solver processes), and whether the two runs' items agree but for
their timings.  On a shared machine the wall times are noisy: ``--rounds R`` runs both R
times, alternating which goes first, and prints the load average around each run; the
CPU figures are less disturbed by other jobs.  Run it from a fixed checkout (``git
archive``), not a worktree that may change under it.

    python3 scripts/bench_cluster.py [--workers 2] [--limit N] [--rounds R] [--cluster-first] [FILE ...]
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import threading
import time
from pathlib import Path

# a sibling module of this script (its folder is first on sys.path when run)
from proc_tree import descendants, stat_fields

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from marco_asp.experiments.cluster import Cluster  # noqa: E402
from marco_asp.experiments.evaluation import evaluate_files  # noqa: E402


def _without_timings(items):
    return json.loads(
        json.dumps(
            [
                {
                    **it,
                    "runs": [
                        {
                            k: (
                                {dk: dv for dk, dv in v.items() if not dk.endswith("_ms")}
                                if k == "details"
                                else v
                            )
                            for k, v in r.items()
                            if k != "ms"
                        }
                        for r in it["runs"]
                    ],
                }
                for it in items
            ]
        )
    )


class TreeCpu:
    """CPU seconds (user + system) of this process and all its descendants (pool or Dask
    workers, their solver processes, the forkserver), sampled from /proc every 0.2 s
    while a run goes on: a figure that other engineers' load on a shared machine does
    not inflate as it does the wall time.  Linux only; 0 elsewhere."""

    def __init__(self):
        self.seen: dict[int, float] = {}
        self.parent: dict[int, int] = {}
        self.own = 0.0  # CPU seconds of the watching thread
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._watch, daemon=True)

    def _tree(self) -> dict[int, float]:
        tick = os.sysconf("SC_CLK_TCK")
        fields = stat_fields()
        mine = descendants(os.getpid(), fields) & set(fields)
        self.parent.update({p: int(fields[p][1]) for p in mine})
        return {p: (int(fields[p][11]) + int(fields[p][12])) / tick for p in mine}

    def _watch(self):
        while not self._stop.wait(0.2):
            for pid, t in self._tree().items():
                self.seen[pid] = max(t, self.seen.get(pid, 0.0))
            # its own reading of /proc is no part of the run: taken off this process
            self.own = time.thread_time()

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

    def roles(self) -> str:
        """The CPU seconds by role: this process (with the scheduler and nannies of a
        LocalCluster), the workers (the parents of solver processes), their solver
        processes (the follower's forked clingo servers: the leaves), the rest (the
        forkserver, multiprocessing's resource tracker)."""
        me = os.getpid()
        parents = set(self.parent.values())
        used = self._used()
        solvers = {
            p
            for p in used
            if p not in parents and self.parent.get(p) != me and self.parent.get(p) in used
        }
        workers = {self.parent[p] for p in solvers}
        rest = set(used) - solvers - workers - {me}
        part = lambda ps: sum(used[p] for p in ps)  # noqa: E731
        return (
            f"this process {used.get(me, 0.0):.1f}, {len(workers)} workers "
            f"{part(workers):.1f}, {len(solvers)} solver processes {part(solvers):.1f}, "
            f"other {part(rest):.1f}"
        )

    def _used(self) -> dict[int, float]:
        used = {p: t - self.before.get(p, 0.0) for p, t in self.seen.items()}
        used[os.getpid()] = max(0.0, used.get(os.getpid(), 0.0) - self.own)
        return used

    def seconds(self) -> float:
        return sum(self._used().values()) if hasattr(self, "before") else 0.0


def main() -> int:
    sail = ROOT.parent / "shared" / "corpus" / "sail"
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "files",
        nargs="*",
        default=[str(sail / "SingleSentence.grid.xml"), str(sail / "SingleSentence.l.xml")],
    )
    ap.add_argument("--maps", default=str(sail / "maps"))
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--limit", type=int, default=None)
    ap.add_argument(
        "--cluster-first",
        action="store_true",
        dest="cluster_first",
        help="run the cluster first (load on a shared machine drifts: try both orders)",
    )
    ap.add_argument(
        "--rounds",
        type=int,
        default=1,
        help="rounds of both executors, the first of each alternating (ABBA)",
    )
    args = ap.parse_args()
    os.environ["MARCO_ASP_CACHE"] = "off"
    common = dict(follower="asp", config={"cache": False}, limit=args.limit, progress=False)

    def run_local():
        t0 = time.perf_counter()
        report = evaluate_files(args.files, args.maps, jobs=args.workers, **common)
        return report, time.perf_counter() - t0, ""

    def run_dask():
        # what `evaluate --cluster local:N` does, with its three parts timed apart
        t0 = time.perf_counter()
        with Cluster(f"local:{args.workers}") as cluster:
            t1 = time.perf_counter()
            report = evaluate_files(args.files, args.maps, cluster=cluster, **common)
            t2 = time.perf_counter()
        t3 = time.perf_counter()
        return (
            report,
            t3 - t0,
            (
                f" (start {t1 - t0:.1f} s, runs {t2 - t1:.1f} s, close "
                f"{t3 - t2:.1f} s; {report['cluster']['batches']} batches)"
            ),
        )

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
                reports[which], wall, extra = run_dask() if which == "cluster" else run_local()
            walls[which].append(wall)
            cpus[which].append(cpu.seconds())
            roles = cpu.roles() if hasattr(cpu, "before") else ""
            label = "local process pool" if which == "local" else f"--cluster local:{args.workers}"
            print(
                f"round {n + 1}: {label}: {wall:.1f} s wall, {cpus[which][-1]:.1f} s CPU"
                f"{extra}, load average "
                f"{load:.1f} -> {os.getloadavg()[0]:.1f}",
                flush=True,
            )
            if roles:
                print(f"  CPU s: {roles}", flush=True)
        local, dask = reports["local"], reports["cluster"]
        same = same and _without_timings(local["items"]) == _without_timings(dask["items"])
        print(
            f"round {n + 1}: ratio cluster / local: "
            f"{walls['cluster'][-1] / walls['local'][-1]:.2f}",
            flush=True,
        )
    runs = sum(len(it["runs"]) for it in local["items"])
    a, b = sum(walls["local"]), sum(walls["cluster"])
    print(
        f"{len(local['items'])} instructions, {runs} runs, {args.workers} workers, "
        f"{args.rounds} round(s)"
    )
    print(f"local process pool: {a:.1f} s wall, {sum(cpus['local']):.1f} s CPU in all")
    print(
        f"--cluster local:{args.workers}: {b:.1f} s wall, {sum(cpus['cluster']):.1f} s CPU in all"
    )
    print(
        f"ratio cluster / local: {b / a:.2f} wall, "
        f"{sum(cpus['cluster']) / max(sum(cpus['local']), 1e-9):.2f} CPU"
    )
    print(f"items identical but for timings: {'yes' if same else 'NO'}")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
