#!/usr/bin/env python3
"""Benchmark of long texts (issue 12): two texts followed on the demo map, each in a
fresh ``marco-asp follow`` process under ``/usr/bin/time -v``, with wall time, CPU time
(user + sys, children included) and peak memory (below), and what the follower did.

* ``10k``: the first 10,000 words of the development paragraphs (Paragraph.grid.xml,
  then Paragraph.l.xml), each paragraph ending in a full stop;
* ``turn-left``: "turn left and " x 2000 (one sentence of 2000 clauses, 28 KB).

Targets: each followed (a plan carried out, not a stop with an error) in under 10 s and
500 MB (issue 12), and the 10,000 words in at most 15 s and 300 MB (issue 20).  Peak
memory is said twice: the largest resident set of one process (``/usr/bin/time``: the
command, its solver process, or the solver's helper, solving a long text's windows
ahead on a second core) and the largest sum over all of them at once (their
proportional set sizes, so pages they share count once, sampled every 50 ms); the
targets are checked on the sum.  ``--profile DIR`` also writes a cProfile of each run
(of the command's own process).

``--bounds`` also measures the bounds of bounded.py that tests/test_bounded.py checks
as behaviour only: how long past a 1 s time limit ``follow`` takes to give up on a
grounding that would run for hours, and how soon after Ctrl-C (SIGINT to its process
group) it exits while clingo grounds.

    python3 scripts/bench_long.py [--time-limit 600] [--text 10k] [--profile /tmp/prof]
    python3 scripts/bench_long.py --bounds --text none
"""

from __future__ import annotations

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

# a sibling module of this script (its folder is first on sys.path when run)
from proc_tree import descendants, stat_fields

ROOT = Path(__file__).resolve().parent.parent
CORPUS = ROOT.parent / "shared" / "corpus" / "sail"
WORDS = 10_000
TARGET_S, TARGET_MB = 10.0, 500.0
#: issue 20's targets for the 10,000 words
TARGET_10K_S, TARGET_10K_MB = 15.0, 300.0


def text_10k(corpus: Path, words: int = WORDS) -> str:
    """The first ``words`` words of the development paragraphs, Grid then L."""
    sys.path.insert(0, str(ROOT))
    from marco_asp.followers.asp import instruction_text
    from marco_asp.world.corpus import load_corpus

    out: list[str] = []
    for name in ("Paragraph.grid.xml", "Paragraph.l.xml"):
        for ins in load_corpus(corpus / name):
            out += instruction_text(ins).split()
            if len(out) >= words:
                return " ".join(out[:words])
    raise SystemExit(f"bench_long: the corpus has fewer than {words} words of paragraphs")


def text_turn_left() -> str:
    return "turn left and " * 2000


TEXTS = {"10k": lambda corpus: text_10k(corpus), "turn-left": lambda corpus: text_turn_left()}


def time_v(stderr: str) -> dict:
    """The figures of ``/usr/bin/time -v`` (the last lines of stderr)."""

    def field(name: str) -> str:
        m = re.search(rf"^\s*{re.escape(name)}: (.*)$", stderr, re.M)
        return m.group(1).strip() if m else ""

    wall = field("Elapsed (wall clock) time (h:mm:ss or m:ss)")
    parts = [float(p) for p in wall.split(":")] if wall else [0.0]
    seconds = 0.0
    for p in parts:
        seconds = seconds * 60 + p
    return {
        "wall_s": seconds,
        "cpu_s": float(field("User time (seconds)") or 0)
        + float(field("System time (seconds)") or 0),
        "peak_mb": int(field("Maximum resident set size (kbytes)") or 0) / 1024,
    }


def _pss_kb(pid: int) -> int:
    try:
        with open(f"/proc/{pid}/smaps_rollup", encoding="ascii") as fh:
            for line in fh:
                if line.startswith("Pss:"):
                    return int(line.split()[1])
    except (OSError, ValueError):
        pass
    return 0


class TreeMemory(threading.Thread):
    """The largest sum of the proportional set sizes of a process and its descendants,
    sampled every 50 ms while it runs."""

    def __init__(self, pid: int):
        super().__init__(daemon=True)
        self.pid, self.peak_kb, self.running = pid, 0, True

    def run(self) -> None:
        while self.running:
            tree = descendants(self.pid, stat_fields())
            self.peak_kb = max(self.peak_kb, sum(_pss_kb(p) for p in tree))
            time.sleep(0.05)


def run(name: str, text: str, args, scratch: Path) -> dict:
    text_file = scratch / f"{name}.txt"
    text_file.write_text(text, encoding="utf-8")
    out = scratch / f"{name}.json"
    follow = [
        "follow",
        "--map",
        args.map,
        "--start",
        args.start,
        "--heading",
        str(args.heading),
        "--time-limit",
        str(args.time_limit),
        "--json",
        str(out),
        "-",
    ]
    if args.profile:
        Path(args.profile).mkdir(parents=True, exist_ok=True)
        py = [
            sys.executable,
            "-m",
            "cProfile",
            "-o",
            str(Path(args.profile) / f"{name}.prof"),
            "-m",
            "marco_asp",
        ]
    else:
        py = [sys.executable, "-m", "marco_asp"]
    env = dict(os.environ, PYTHONPATH=str(ROOT), MARCO_ASP_CACHE="off")
    with open(text_file, encoding="utf-8") as stdin:
        proc = subprocess.Popen(
            ["/usr/bin/time", "-v"] + py + follow,
            stdin=stdin,
            cwd=ROOT,
            env=env,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        sampler = TreeMemory(proc.pid)
        sampler.start()
        _, stderr = proc.communicate()
        sampler.running = False
        sampler.join()
    figures = time_v(stderr)
    figures["tree_peak_mb"] = sampler.peak_kb / 1024
    figures["exit"] = proc.returncode
    record = json.loads(out.read_text(encoding="utf-8")) if out.exists() else {}
    outcome = record.get("outcome") or {}
    plan = record.get("plan") or {}
    figures["status"] = plan.get("status", "-")
    figures["reason"] = plan.get("reason", "")
    figures["steps"] = len(plan.get("steps") or [])
    figures["actions"] = len(outcome.get("actions") or [])
    figures["final"] = outcome.get("final")
    figures["error"] = outcome.get("error")
    figures["words"] = len(text.split())
    figures["followed"] = proc.returncode == 0 and bool(outcome) and not outcome.get("error")
    if proc.returncode not in (0, 1):
        lines = [line for line in stderr.splitlines() if line.strip()]
        figures["stderr"] = " | ".join([line for line in lines if not line.startswith("\t")][-3:])
    return figures


#: a grounding that runs for hours in a few MB (tests/test_bounded.py's ENDLESS)
ENDLESS = "n(1..100000).\nnever :- n(X), n(Y), X + Y < 0.\n"


def bounds(scratch: Path) -> dict:
    """Seconds from start to exit with a 1 s time limit, and from SIGINT to exit."""
    import signal
    import time

    rules = scratch / "rules"
    rules.mkdir()
    (rules / "endless.lp").write_text(ENDLESS, encoding="utf-8")
    (rules / "variants.yaml").write_text("full: {base: full, add: [endless]}\n", encoding="utf-8")
    env = dict(os.environ, PYTHONPATH=str(ROOT), MARCO_ASP_CACHE="off")

    def follow(limit: str) -> subprocess.Popen:
        return subprocess.Popen(
            [
                sys.executable,
                "-m",
                "marco_asp",
                "follow",
                "--map",
                "demo",
                "--start",
                "1",
                "--heading",
                "0",
                "--rules",
                str(rules),
                "--time-limit",
                limit,
                "turn left",
            ],
            cwd=ROOT,
            env=env,
            stdout=subprocess.DEVNULL,
            stderr=subprocess.PIPE,
            start_new_session=True,
        )

    out = {}
    t0 = time.perf_counter()
    proc = follow("1")
    err = proc.communicate()[1].decode()
    out["time_limit_1s_exit_s"] = time.perf_counter() - t0
    out["time_limit_reason"] = err.strip().splitlines()[-1] if err.strip() else ""
    proc = follow("3600")
    time.sleep(3.0)  # start-up, then clingo grounds
    t0 = time.perf_counter()
    os.killpg(proc.pid, signal.SIGINT)
    proc.communicate()
    out["ctrl_c_exit_s"] = time.perf_counter() - t0
    out["ctrl_c_status"] = proc.returncode
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--corpus", type=Path, default=CORPUS)
    ap.add_argument("--map", default="demo")
    ap.add_argument("--start", default="1")
    ap.add_argument("--heading", type=int, default=0)
    ap.add_argument(
        "--time-limit",
        type=float,
        default=600.0,
        dest="time_limit",
        help="follow's --time-limit (default 600 s: the bench measures, it does not cut)",
    )
    ap.add_argument(
        "--text",
        action="append",
        choices=sorted(TEXTS) + ["none"],
        help="which text (repeatable; default both; none: only --bounds)",
    )
    ap.add_argument(
        "--bounds",
        action="store_true",
        help="also time the time limit and Ctrl-C on an endless grounding",
    )
    ap.add_argument("--profile", metavar="DIR", help="write a cProfile of each run to DIR")
    ap.add_argument("--json", metavar="PATH", help="write the figures as JSON")
    args = ap.parse_args(argv)
    if not Path("/usr/bin/time").exists():
        raise SystemExit("bench_long: /usr/bin/time is needed (Debian package 'time')")
    try:
        load = os.getloadavg()[0]
    except OSError:
        load = float("nan")
    print(f"load average at start: {load:.2f} ({os.cpu_count()} cores)")
    results = {}
    ok = True
    with tempfile.TemporaryDirectory(prefix="bench-long-") as scratch:
        for name in [t for t in args.text or ["10k", "turn-left"] if t != "none"]:
            r = results[name] = run(name, TEXTS[name](args.corpus), args, Path(scratch))
            met = r["followed"] and r["wall_s"] < TARGET_S and r["tree_peak_mb"] < TARGET_MB
            ok = ok and met
            targets = (
                f"{'met' if met else 'NOT met'}: followed, < {TARGET_S:g} s, < {TARGET_MB:g} MB"
            )
            if name == "10k":
                met20 = (
                    r["followed"]
                    and r["wall_s"] <= TARGET_10K_S
                    and r["tree_peak_mb"] <= TARGET_10K_MB
                )
                targets += (
                    f"; {'met' if met20 else 'NOT met'}: at most {TARGET_10K_S:g} s and"
                    f" {TARGET_10K_MB:g} MB"
                )
            print(
                f"{name:>9}: {r['words']} words, wall {r['wall_s']:.1f} s, cpu {r['cpu_s']:.1f} s,"
                f" peak {r['peak_mb']:.0f} MB (one process), {r['tree_peak_mb']:.0f} MB (all),"
                f" exit {r['exit']}, plan {r['status']}"
                f" ({r['steps']} steps), {r['actions']} actions, final {r['final']}"
                + (f", reason: {r['reason']}" if r["reason"] else "")
                + (f", error: {r['error']}" if r["error"] else "")
                + (f", stderr: {r['stderr']}" if r.get("stderr") else "")
                + f"  [{targets}]",
                flush=True,
            )
        if args.bounds:
            b = results["bounds"] = bounds(Path(scratch))
            print(
                f"   bounds: --time-limit 1 on an endless grounding: exit after"
                f" {b['time_limit_1s_exit_s']:.1f} s (start-up included): {b['time_limit_reason']}"
            )
            print(
                f"           Ctrl-C while grounding: exit {b['ctrl_c_status']} after"
                f" {b['ctrl_c_exit_s']:.2f} s",
                flush=True,
            )
    try:
        load_end = os.getloadavg()[0]
    except OSError:
        load_end = float("nan")
    print(f"load average at end: {load_end:.2f}")
    if args.json:
        Path(args.json).write_text(
            json.dumps({"load": [load, load_end], "runs": results}, indent=1), encoding="utf-8"
        )
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
