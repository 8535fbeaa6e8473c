"""The evaluation harness: the corpus's scoring protocol, run in parallel.

Protocol (``../shared/corpus/README.md``):

- single sentence: success when the final pose (x, y, heading) equals the last gold
  pose; where the start heading is unknown (-1) the four start headings are run and
  the item scores the mean;
- paragraph: success when the final place is the intended destination ``end``; the
  four start headings are always run and the item scores the mean.

:func:`evaluate_files` returns the JSON report that ``marco-asp evaluate --json`` writes::

    {"follower": NAME, "options": {...}, "files": [PATH, ...],
     "summary":     [{"task", "map", "n", "success"}, ...],        map "grid" | "l" | "all"
     "by_director": [{"task", "map", "director", "n", "success"}, ...],
     "by_rating":   [{"task", "map", "bin", "n", "success", "human_success"}, ...],
     "crashed": N,  runs on which the follower itself failed (error_kind "crash"): not an
                    instruction it could not follow, and evaluate exits 3
     "timing": {"wall_s", "single": {"median_ms", "p95_ms", "n",
                                     "stages": {STAGE: {"total_s", "median_ms", "p95_ms"}}},
                "paragraph": {...}},          STAGE: parse, ground, solve, replay
     "items": [{"id", "task", "map", "director", "file", "text", "rating",
                "human_success", "start": [x, y, h|-1], "target": [x, y] | [x, y, h],
                "success": mean over runs, "gold_path": [[x, y, h], ...],
                "runs": [{"start", "final", "success", "declared", "error",
                          "error_kind" (followers.ERROR_KINDS), "actions", "details",
                          "ms"}, ...]}, ...]}

:func:`summary_rows` recomputes the three tables from any subset of ``items`` (the
ablation study uses that); :func:`format_tables` and :func:`format_markdown` print them.
"""

from __future__ import annotations

import json
import multiprocessing
import os
import statistics
import sys
import time
from collections.abc import Mapping
from pathlib import Path

from .followers.config import FollowerConfig
from .followers.registry import get_follower
from .io.atomic import write_text
from .world.corpus import Instruction, load_corpus
from .errors import CorpusError, MarcoError, exception_line
from .world.maps import HEADINGS, Map, find_map
from .world.simulator import Pose

TASKS = ("single", "paragraph")
TASK_TITLES = {"single": "single sentences", "paragraph": "paragraphs"}

#: the MARCO paper's Table 1 bins of mean human rating: x < rating <= y.  The scale's
#: floor (a mean of exactly 1) belongs to the first bin, as nothing lies below it.
RATING_BINS = (("1-2.5", 1.0, 2.5), ("2.5-3.5", 2.5, 3.5), ("3.5-5", 3.5, 5.0), ("5-6", 5.0, 6.0))


def rating_bin(rating: float | None) -> str | None:
    """The bin name of a mean human rating (x < rating <= y), None outside 1..6."""
    if rating is None:
        return None
    if rating == RATING_BINS[0][1]:
        return RATING_BINS[0][0]
    for name, low, high in RATING_BINS:
        if low < rating <= high:
            return name
    return None


# -- the protocol ---------------------------------------------------------------------


def start_headings(ins: Instruction) -> tuple[int, ...]:
    """The start headings the protocol runs for ``ins``."""
    if ins.kind == "single" and ins.start_heading is not None:
        return (ins.start_heading,)
    return HEADINGS


def target_of(ins: Instruction) -> list[int]:
    """The report's target: [x, y] for paragraphs, [x, y, h] (h = -1 unknown) for singles."""
    if ins.kind == "paragraph":
        return [ins.end[0], ins.end[1]]
    return [ins.end[0], ins.end[1], -1 if ins.end_heading is None else ins.end_heading]


def is_success(ins: Instruction, start: Pose, final: Pose) -> bool:
    if ins.kind == "paragraph":
        return final.place == ins.end
    # A last gold pose with unknown heading only occurs on one-pose paths (the
    # sentence moves nowhere): the gold pose is then the run's own start pose.
    heading = start.heading if ins.end_heading is None else ins.end_heading
    return final.place == ins.end and final.heading == heading


# -- running --------------------------------------------------------------------------

#: per-process state of a worker (or of the main process when jobs == 1)
_STATE: dict = {}


def _make_state(follower: str, config: FollowerConfig, instructions: list[Instruction],
                maps: dict[str, Map], follower_object=None) -> dict:
    """What a worker keeps between runs: its follower (with its per-map groundings),
    the instructions and the maps."""
    return {"follower": follower_object or get_follower(follower, config),
            "instructions": instructions, "maps": maps}


def _init_worker(*init_args, follower_object=None) -> None:
    if multiprocessing.parent_process() is not None:
        end_with_parent()
    _STATE.update(_make_state(*init_args, follower_object=follower_object))


def end_with_parent() -> None:
    """In a pool worker: die with the parent (a ``kill -9`` of evaluate left workers
    printing BrokenPipeError tracebacks), and leave Ctrl-C to the parent, which ends
    the pool (a worker's own KeyboardInterrupt is a traceback per worker)."""
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    try:
        import ctypes

        libc = ctypes.CDLL(None, use_errno=True)
        PR_SET_PDEATHSIG = 1
        libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL)
    except (OSError, AttributeError):  # not Linux: the watcher below still ends us
        pass
    parent = os.getppid()
    if parent == 1:  # the parent is already gone
        os._exit(1)

    def watch():
        while os.getppid() == parent:
            time.sleep(0.5)
        os._exit(1)

    import threading

    threading.Thread(target=watch, name="end-with-parent", daemon=True).start()


def _pose_list(p: Pose) -> list[int]:
    return [p.place[0], p.place[1], p.heading]


def _task(job: tuple[int, int], state: dict):
    from .followers.interface import Task

    index, heading = job
    ins: Instruction = state["instructions"][index]
    return Task(instruction=ins, map=state["maps"][ins.map], start=Pose(ins.start, heading))


def _run_one(job: tuple[int, int], state: dict | None = None) -> tuple[int, dict]:
    """Run instruction ``index`` from start heading ``heading``: (index, run record).
    ``state`` is this worker's (:func:`_make_state`), by default the process's own."""
    state = _STATE if state is None else state
    task = _task(job, state)
    t0 = time.perf_counter()
    try:
        outcome = state["follower"].follow(task)
    except Exception as exc:  # one broken run must not end the evaluation
        outcome = exc
    return _record(job[0], task, outcome, (time.perf_counter() - t0) * 1000.0)


def _run_group(jobs: list[tuple[int, int]], state: dict | None = None) -> list[tuple[int, dict]]:
    """Run several jobs; a follower that plans them together (``batches``) gets them at
    once.  Each run's ``ms`` is then the time its stages report (parse, ground, solve,
    replay; a batched plan's ground and solve are its share of the batch) plus an equal
    share of the rest of the group's time (passing texts to the solver process, ...)."""
    state = _STATE if state is None else state
    follower = state["follower"]
    if not getattr(follower, "batches", False) or len(jobs) < 2:
        return [_run_one(job, state) for job in jobs]
    tasks = [_task(job, state) for job in jobs]
    t0 = time.perf_counter()
    try:
        outcomes = follower.follow_many(tasks)
        if len(outcomes) != len(tasks):
            raise TypeError(f"follow_many() gave {len(outcomes)} outcomes for {len(tasks)} tasks")
    except Exception:  # noqa: BLE001 - one broken group: each run on its own
        return [_run_one(job, state) for job in jobs]
    total = (time.perf_counter() - t0) * 1000.0
    own = [sum(float(o.details.get(f"{stage}_ms", 0.0)) for stage in STAGES)
           if hasattr(o, "details") else 0.0 for o in outcomes]
    rest = max(0.0, total - sum(own)) / len(jobs)
    return [_record(job[0], task, outcome, ms + rest)
            for job, task, outcome, ms in zip(jobs, tasks, outcomes, own)]


def _record(index: int, task, outcome, ms: float) -> tuple[int, dict]:
    """(index, run record) of one run; ``outcome`` an Outcome or the exception it raised."""
    from .followers.interface import Outcome

    ins, start = task.instruction, task.start
    crashed = False
    if not isinstance(outcome, BaseException) and (
            not isinstance(outcome, Outcome) or not isinstance(outcome.final, Pose)):
        outcome = TypeError(f"follow() returned {type(outcome).__name__}, not an Outcome")
    if isinstance(outcome, BaseException):
        # a crash is a failure even where the start happens to be the target
        outcome, crashed = Outcome(final=start, error=exception_line(outcome), error_kind="crash"), True
    return index, {
        "start": _pose_list(start),
        "final": _pose_list(outcome.final),
        "success": not crashed and is_success(ins, start, outcome.final),
        "declared": bool(outcome.declared),
        "error": outcome.error,
        "error_kind": (outcome.error_kind or "crash") if outcome.error else None,
        "actions": list(outcome.actions),
        "details": dict(outcome.details),
        "ms": round(ms, 3),
    }


def _load(paths, maps_dir, limit) -> tuple[list[Instruction], dict[str, Map]]:
    instructions: list[Instruction] = []
    for p in paths:
        items = load_corpus(p, maps_dir)
        instructions.extend(items[:limit] if limit is not None else items)
    maps: dict[str, Map] = {}
    for ins in instructions:
        if ins.map not in maps:
            try:
                maps[ins.map] = find_map(ins.map, maps_dir)
            except MarcoError as exc:
                raise CorpusError(f"{ins.source}: entry {ins.id}: {exc}") from None
        check_on_map(ins, maps[ins.map])
    return instructions, maps


def check_on_map(ins: Instruction, m: Map) -> None:
    """An entry's start, end and gold path must lie on its map, and the gold path must
    move only along segments: else scoring against it means nothing."""
    def fail(what: str):
        raise CorpusError(f"{ins.source}: entry {ins.id}: {what} (map {ins.map})")

    if ins.start not in m.places:
        fail(f"start {ins.start} is not a place on the map")
    if ins.end not in m.places:
        fail(f"end {ins.end} is not a place on the map")
    for i, pose in enumerate(ins.path):
        if pose[:2] not in m.places:
            fail(f"gold path pose {i} {pose} is not on the map")
        if i and pose[:2] != ins.path[i - 1][:2] and m.segment(ins.path[i - 1][:2], pose[:2]) is None:
            fail(f"gold path step {i} {ins.path[i - 1]} -> {pose} does not follow a segment")


#: seconds between two progress lines when stderr is not a terminal (a log, CI)
PROGRESS_EVERY_S = 30.0


class _Progress:
    """Progress on stderr: a tqdm bar (count, rate, ETA) on a terminal; elsewhere (a
    log file, CI) one line every :data:`PROGRESS_EVERY_S` seconds and one at the end."""

    def __init__(self, total: int, enabled: bool, label: str = "evaluate"):
        self.total, self.done, self.enabled, self.label = total, 0, enabled, label
        self.t0 = self.last = time.monotonic()
        self.bar = None
        if enabled and sys.stderr.isatty():
            from tqdm import tqdm

            self.bar = tqdm(total=total, desc=label, unit="run", file=sys.stderr,
                            dynamic_ncols=True, smoothing=0.1)

    def tick(self) -> None:
        self.done += 1
        if self.bar is not None:
            self.bar.update(1)
        elif self.enabled:
            now = time.monotonic()
            if now - self.last >= PROGRESS_EVERY_S or self.done == self.total:
                self.last = now
                sys.stderr.write(self.line(now - self.t0) + "\n")
                sys.stderr.flush()

    def line(self, elapsed: float) -> str:
        from tqdm import tqdm

        rate = self.done / elapsed if elapsed > 0 else 0.0
        left = (self.total - self.done) / rate if rate > 0 else None
        eta = tqdm.format_interval(left) if left is not None else "?"
        return (f"{self.label}: {self.done}/{self.total} runs"
                f" ({100 * self.done / max(self.total, 1):.0f}%), {rate:.2f} runs/s,"
                f" {tqdm.format_interval(elapsed)} elapsed, ETA {eta}")

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


#: runs per group of paragraphs, which are planned one by one: as the chunks were before
#: batching, so that the last group does not keep one worker busy while the others wait
PLAIN_GROUP = 16


def _groups(runs: list[tuple[int, int]], size_of) -> list[list[tuple[int, int]]]:
    """``runs`` in order, cut into groups of about ``size_of(index)`` (of the group's first
    instruction), never between two runs of one instruction (its start headings share a
    grounding when planned alone)."""
    groups: list[list[tuple[int, int]]] = []
    for run in runs:
        if groups and (len(groups[-1]) < size_of(groups[-1][0][0]) or groups[-1][-1][0] == run[0]):
            groups[-1].append(run)
        else:
            groups.append([run])
    return groups


def _execute(init_args: tuple, runs: list[tuple[int, int]], jobs: int, cluster,
             record: dict, follower_object=None):
    """The one choice of executor: yield (index, run record) for every run, unordered.

    ``cluster`` (an address or an open :class:`marco_asp.cluster.Cluster`): Dask;
    else ``jobs`` == 1: this process (with ``follower_object``, already prepared, if
    given); else a local process pool.  Either way each worker builds its state
    (follower and groundings) once and keeps it between runs.
    """
    if cluster is not None:
        from .cluster import Cluster

        if isinstance(cluster, Cluster):
            yield from cluster.run(init_args, runs, record)
        else:
            with Cluster(str(cluster)) as opened:
                yield from opened.run(init_args, runs, record)
    else:
        from .solving.batch import BATCH_SIZE

        # runs go out in groups (consecutive runs: mostly one file, one map), which a
        # batching follower plans together (its one-sentence texts); enough groups that
        # the workers stay busy
        instructions = init_args[2]
        single = max(1, min(BATCH_SIZE, -(-len(runs) // (jobs * 4))))
        plain = max(1, min(PLAIN_GROUP, len(runs) // (jobs * 8)))
        groups = _groups(runs, lambda i: single if instructions[i].kind == "single" else plain)
        if jobs == 1:
            _init_worker(*init_args, follower_object=follower_object)
            for group in groups:
                yield from _run_group(group)
            return
        # each worker builds its follower and receives the maps once (initializer);
        # jobs then carry only (instruction index, start heading)
        with multiprocessing.get_context().Pool(jobs, _init_worker, init_args) as pool:
            for done in pool.imap_unordered(_run_group, groups):
                yield from done


def evaluate_files(paths, maps_dir, follower: str = "stay",
                   config: FollowerConfig | Mapping | None = None,
                   jobs: int | None = None, limit: int | None = None,
                   progress: bool | None = None, cluster=None) -> dict:
    """Evaluate ``follower`` on the corpus files ``paths``; returns the JSON report.

    ``config``: the follower's configuration (or its options by name); ``cluster``: run
    on Dask (an address, ``local:N``, or an open cluster.Cluster) instead of ``jobs``
    local processes; the report then has a ``cluster`` entry (address, workers, lost
    workers, retried batches and runs).
    """
    config = as_config(config)
    paths = [str(p) for p in paths]
    if not paths:
        raise MarcoError("no corpus files given")
    if limit is not None and limit < 0:
        raise MarcoError(f"--limit must be >= 0, not {limit}")
    t0 = time.perf_counter()
    instructions, maps = _load(paths, maps_dir, limit)
    # fail early, in one line, on a bad name or option, broken rule files or variants
    # or an unsatisfiable world: before the first run, not as 0% after all of them
    first = get_follower(follower, config)
    first.prepare(list(maps.values()))
    run_config = config
    cache = getattr(first, "cache", None)
    if cache is not None and not cache.writable():  # one warning, here, not one per run
        run_config = config.replace(cache=False)
    # what the runs are made with, taken before them (the checkout may move meanwhile)
    record = run_config.provenance(follower)
    runs = [(i, h) for i, ins in enumerate(instructions) for h in start_headings(ins)]
    jobs = max(1, int(jobs or os.cpu_count() or 1))
    jobs = min(jobs, max(1, len(runs)))
    bar = _Progress(len(runs), True if progress is None else progress)
    results: dict[int, list[dict]] = {i: [] for i in range(len(instructions))}
    init_args = (follower, run_config, instructions, maps)
    cluster_record: dict = {}
    try:
        for index, run in _execute(init_args, runs, jobs, cluster, cluster_record,
                                   first if run_config is config else None):
            results[index].append(run)
            bar.tick()
    finally:
        bar.close()
        _STATE.clear()
    items = []
    for i, ins in enumerate(instructions):
        item_runs = sorted(results[i], key=lambda r: r["start"][2])
        items.append({
            "id": ins.id, "task": ins.kind, "map": ins.map, "director": ins.director,
            "file": ins.source, "text": ins.text, "rating": ins.rating,
            "human_success": ins.human_success,
            "start": [ins.start[0], ins.start[1],
                      -1 if ins.start_heading is None else ins.start_heading],
            "target": target_of(ins),
            "success": sum(r["success"] for r in item_runs) / len(item_runs),
            "gold_path": [list(p) for p in ins.path],
            "runs": item_runs,
        })
    report = {"follower": follower, "options": config.options(), "files": paths, "run": record}
    report.update(summary_rows(items))
    report["crashed"] = crashed_runs(items)
    report["timing"] = {"wall_s": round(time.perf_counter() - t0, 3)}
    for task in TASKS:
        ms = [r["ms"] for it in items if it["task"] == task for r in it["runs"]]
        if ms:
            report["timing"][task] = {"median_ms": round(statistics.median(ms), 3),
                                      "p95_ms": round(_percentile(ms, 95), 3), "n": len(ms)}
            stages = stage_times([r for it in items if it["task"] == task for r in it["runs"]])
            if stages:
                report["timing"][task]["stages"] = stages
    if cluster_record:
        report["cluster"] = cluster_record
    report["items"] = items
    return report


#: the stages of a run whose times a follower reports in its details (``STAGE_ms``)
STAGES = ("parse", "ground", "solve", "replay")


def stage_times(runs: list[dict]) -> dict:
    """Per stage: the total over the runs (seconds) and the median and 95th percentile
    per run (ms), from the runs' ``details`` (followers that report them)."""
    out = {}
    for stage in STAGES:
        values = [r["details"][f"{stage}_ms"] for r in runs
                  if isinstance((r.get("details") or {}).get(f"{stage}_ms"), (int, float))]
        if values:
            out[stage] = {"total_s": round(sum(values) / 1000, 3),
                          "median_ms": round(statistics.median(values), 3),
                          "p95_ms": round(_percentile(values, 95), 3)}
    return out


def check_followers(paths, maps_dir, follower: str, configs, limit: int | None = None) -> None:
    """Build and prepare the follower once per configuration (e.g. per ablation variant)
    on the maps of ``paths``: a broken variant stops the command before the first run."""
    _, maps = _load([str(p) for p in paths], maps_dir, limit)
    for config in configs:
        get_follower(follower, config).prepare(list(maps.values()))


def as_config(config: FollowerConfig | Mapping | None) -> FollowerConfig:
    """A FollowerConfig from one, or from options by name (an unknown name is an error)."""
    if isinstance(config, FollowerConfig):
        return config
    return FollowerConfig.from_options(config)


def _percentile(values: list[float], q: float) -> float:
    """Nearest-rank percentile (no interpolation: a value that was measured)."""
    ordered = sorted(values)
    rank = max(1, -(-len(ordered) * q // 100))
    return ordered[int(rank) - 1]


# -- tables ---------------------------------------------------------------------------


def _mean(values) -> float:
    values = list(values)
    return sum(values) / len(values) if values else 0.0


def summary_rows(items: list[dict]) -> dict:
    """The report's ``summary``, ``by_director`` and ``by_rating`` rows for ``items``."""
    summary, by_director, by_rating = [], [], []
    for task in TASKS:
        task_items = [it for it in items if it["task"] == task]
        if not task_items:
            continue
        maps = sorted({it["map"] for it in task_items}) + ["all"]

        def pick(rows, m):
            return rows if m == "all" else [it for it in rows if it["map"] == m]

        for m in maps:
            sel = pick(task_items, m)
            summary.append({"task": task, "map": m, "n": len(sel),
                            "success": _mean(it["success"] for it in sel)})
        for director in sorted({it["director"] for it in task_items}):
            d_items = [it for it in task_items if it["director"] == director]
            for m in maps:
                sel = pick(d_items, m)
                if sel:
                    by_director.append({"task": task, "map": m, "director": director,
                                        "n": len(sel),
                                        "success": _mean(it["success"] for it in sel)})
        rated = [it for it in task_items if rating_bin(it.get("rating")) is not None]
        for name, _, _ in RATING_BINS:
            b_items = [it for it in rated if rating_bin(it["rating"]) == name]
            for m in maps:
                sel = pick(b_items, m)
                if sel:
                    hs = [it["human_success"] for it in sel if it.get("human_success") is not None]
                    by_rating.append({"task": task, "map": m, "bin": name, "n": len(sel),
                                      "success": _mean(it["success"] for it in sel),
                                      "human_success": _mean(hs) if hs else None})
    return {"summary": summary, "by_director": by_director, "by_rating": by_rating}


def _pct(x: float | None) -> str:
    return "-" if x is None else f"{100 * x:.1f}%"


def _tables(report: dict) -> list[tuple[str, list[str], list[list[str]]]]:
    """(title, header, rows) of every table in the report."""
    tables = []
    for task in TASKS:
        rows = [r for r in report["summary"] if r["task"] == task]
        if not rows:
            continue
        title = TASK_TITLES[task]
        tables.append((f"{title} by map", ["map", "n", "success"],
                       [[r["map"], str(r["n"]), _pct(r["success"])] for r in rows]))
        maps = [r["map"] for r in rows]
        d_rows = [r for r in report["by_director"] if r["task"] == task]
        cells = {(r["director"], r["map"]): r for r in d_rows}
        directors = sorted({r["director"] for r in d_rows})
        body = []
        for d in directors + ["all"]:
            line = [d or "?"]
            for m in maps:
                r = cells.get((d, m)) if d != "all" else next(x for x in rows if x["map"] == m)
                line.append(f"{_pct(r['success'])} ({r['n']})" if r else "-")
            body.append(line)
        tables.append((f"{title} by director: success (n)", ["director"] + maps, body))
        b_rows = [r for r in report["by_rating"] if r["task"] == task and r["map"] == "all"]
        if b_rows:
            tables.append((f"{title} by mean human rating (x < rating <= y)",
                           ["rating", "n", "success", "human success"],
                           [[r["bin"], str(r["n"]), _pct(r["success"]),
                             _pct(r["human_success"])] for r in b_rows]))
    return tables


def format_tables(report: dict) -> str:
    out = [f"follower {report['follower']}"
           + (f" {json.dumps(report['options'], sort_keys=True)}" if report["options"] else "")
           + f", {len(report['items'])} instructions, {report['timing']['wall_s']:.1f} s"]
    for title, header, rows in _tables(report):
        widths = [max(len(str(c)) for c in col) for col in zip(header, *rows)]
        out.append("")
        out.append(title)
        for line in [header] + rows:
            out.append("  " + "  ".join(c.ljust(w) if i == 0 else c.rjust(w)
                                         for i, (c, w) in enumerate(zip(line, widths))))
    if report.get("cluster"):
        out += ["", cluster_line(report["cluster"])]
    out += _error_lines(report)
    return "\n".join(out)


def cluster_line(c: dict) -> str:
    """Where the runs ran and how many a lost worker made Dask run again."""
    return (f"cluster {c['address']}: {c['workers']} workers, {c['batches']} batches; "
            f"{c['lost_workers']} worker(s) lost, {c['retried_batches']} batches "
            f"({c['retried_runs']} runs) retried")


def crashed_runs(items) -> int:
    """How many runs crashed: the follower failed with an error (followers.ERROR_KINDS
    "crash") rather than carrying out the instruction or finding no plan for it."""
    return sum(1 for it in items for r in it["runs"] if r.get("error_kind") == "crash")


def crash_note(crashed: int, command: str = "evaluate") -> str:
    """The line a command prints on stderr (and exits 3 with) when runs crashed."""
    return (f"marco-asp {command}: {crashed} run(s) crashed (the follower failed with an error;"
            " they count as failures in the tables, and the report lists them)")


def _error_lines(report: dict, shown: int = 10) -> list[str]:
    """A count of runs that ended with an error and the first few, one item a line."""
    errors = sum(1 for it in report["items"] for r in it["runs"] if r["error"])
    if not errors:
        return []
    crashed = crashed_runs(report["items"])
    lines = ["", f"{errors} run(s) ended with an error" + (f", {crashed} of them a crash" if crashed else "")
             + " (all are in the JSON report's runs):"]
    failed = [it for it in report["items"] if any(r["error"] for r in it["runs"])]
    for it in failed[:shown]:
        runs = [r for r in it["runs"] if r["error"]]
        lines.append(f"  {it['task']} {it['map']} {it['id']} ({len(runs)} of {len(it['runs'])}"
                     f" runs): {runs[0]['error']}")
    if len(failed) > shown:
        lines.append(f"  ... and {len(failed) - shown} more item(s)")
    return lines


def format_markdown(report: dict) -> str:
    out = [f"# Evaluation: follower `{report['follower']}`", ""]
    if report["options"]:
        out += [f"Options: `{json.dumps(report['options'], sort_keys=True)}`", ""]
    out += ["Files: " + ", ".join(f"`{f}`" for f in report["files"]), ""]
    for title, header, rows in _tables(report):
        out += [f"## {title[0].upper()}{title[1:]}", "",
                "| " + " | ".join(header) + " |",
                "|" + "|".join("---" if i == 0 else "---:" for i in range(len(header))) + "|"]
        out += ["| " + " | ".join(line) + " |" for line in rows]
        out.append("")
    return "\n".join(out)


def write_atomic(path: str | Path, text: str) -> None:
    """Write ``text`` to ``path`` via a temp file and rename: never half-written."""
    write_text(path, text, parents=False)


def report_json(report: dict) -> str:
    # default=str: a follower's details might hold a stray non-JSON value; keep the report
    return json.dumps(report, indent=1, default=str) + "\n"
