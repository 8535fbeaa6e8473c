"""The evaluation harness: the corpus's scoring protocol, run in parallel.

Protocol (``../shared/corpus/README.md``):

- single sentence: success when the final pose (x, y, heading) equals the last gold
  pose; where the start heading is unknown (-1) the four start headings are run and
  the item scores the mean;
- paragraph: success when the final place is the intended destination ``end``; the
  four start headings are always run and the item scores the mean.

:func:`evaluate_files` returns the JSON report that ``marco-asp evaluate --json`` writes::

    {"follower": NAME, "options": {...}, "files": [PATH, ...], "maps": DIR,
     (paths absolute: the report is read from other folders: report, compare --html)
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

The protocol is :mod:`.protocol`, the running of runs :mod:`.runs` (a local process
pool, or Dask: :mod:`.cluster`), the tables :mod:`.tables`.
"""

from __future__ import annotations

import json
import multiprocessing
import os
import statistics
import sys
import time
from collections.abc import Mapping

from tqdm import tqdm

from ..errors import MarcoError
from ..followers.config import FollowerConfig
from ..followers.registry import get_follower
from ..solving.batch import BATCH_SIZE
from .cluster import Cluster
from .protocol import TASKS, load_instructions, start_headings, target_of
from .runs import STAGES, forget_state, group_runs, init_worker, run_group
from .tables import crashed_runs, summary_rows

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
            self.bar = tqdm(
                total=total,
                desc=label,
                unit="run",
                file=sys.stderr,
                dynamic_ncols=True,
                smoothing=0.1,
            )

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
        rate = self.done / elapsed if elapsed > 0 else 0.0
        left = (self.total - self.done) / rate if rate > 0 else None
        eta = tqdm.format_interval(left) if left is not None else "?"
        return (
            f"{self.label}: {self.done}/{self.total} runs"
            f" ({100 * self.done / max(self.total, 1):.0f}%), {rate:.2f} runs/s,"
            f" {tqdm.format_interval(elapsed)} elapsed, ETA {eta}"
        )

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


#: runs per group of paragraphs, which are planned one by one: as the chunks were before
#: batching, so that the last group does not keep one worker busy while the others wait
PLAIN_GROUP = 16


def _execute(
    init_args: tuple,
    runs: list[tuple[int, int]],
    jobs: int,
    cluster,
    record: dict,
    follower_object=None,
):
    """The one choice of executor: yield (index, run record) for every run, unordered.

    ``cluster`` (an address or an open :class:`marco_asp.cluster.Cluster`): Dask;
    else ``jobs`` == 1: this process (with ``follower_object``, already prepared, if
    given); else a local process pool.  Either way each worker builds its state
    (follower and groundings) once and keeps it between runs.
    """
    if cluster is not None:
        if isinstance(cluster, Cluster):
            yield from cluster.run(init_args, runs, record)
        else:
            with Cluster(str(cluster)) as opened:
                yield from opened.run(init_args, runs, record)
    else:
        # runs go out in groups (consecutive runs: mostly one file, one map), which a
        # batching follower plans together (its one-sentence texts); enough groups that
        # the workers stay busy
        instructions = init_args[2]
        single = max(1, min(BATCH_SIZE, -(-len(runs) // (jobs * 4))))
        plain = max(1, min(PLAIN_GROUP, len(runs) // (jobs * 8)))
        groups = group_runs(runs, lambda i: single if instructions[i].kind == "single" else plain)
        if jobs == 1:
            init_worker(*init_args, follower_object=follower_object)
            for group in groups:
                yield from run_group(group)
            return
        # each worker builds its follower and receives the maps once (initializer);
        # jobs then carry only (instruction index, start heading)
        with multiprocessing.get_context().Pool(jobs, init_worker, init_args) as pool:
            for done in pool.imap_unordered(run_group, groups):
                yield from done


def evaluate_files(
    paths,
    maps_dir,
    follower: str = "stay",
    config: FollowerConfig | Mapping | None = None,
    jobs: int | None = None,
    limit: int | None = None,
    progress: bool | None = None,
    cluster=None,
) -> dict:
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
    instructions, maps = load_instructions(paths, maps_dir, limit)
    # fail early, in one line, on a bad name or option, broken rule files or variants
    # or an unsatisfiable world: before the first run, not as 0% after all of them
    first = get_follower(follower, config)
    first.prepare(
        list(maps.values()), one_sentence=any(ins.kind == "single" for ins in instructions)
    )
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
        for index, run in _execute(
            init_args, runs, jobs, cluster, cluster_record, first if run_config is config else None
        ):
            results[index].append(run)
            bar.tick()
    finally:
        bar.close()
        forget_state()
    check_not_all_stopped(results, config)
    items = []
    for i, ins in enumerate(instructions):
        item_runs = sorted(results[i], key=lambda r: r["start"][2])
        items.append(
            {
                "id": ins.id,
                "task": ins.kind,
                "map": ins.map,
                "director": ins.director,
                "file": os.path.abspath(ins.source),
                "text": ins.text,
                "rating": ins.rating,
                "human_success": ins.human_success,
                "start": [
                    ins.start[0],
                    ins.start[1],
                    -1 if ins.start_heading is None else ins.start_heading,
                ],
                "target": target_of(ins),
                "success": sum(r["success"] for r in item_runs) / len(item_runs),
                "gold_path": [list(p) for p in ins.path],
                "runs": item_runs,
            }
        )
    report = {
        "follower": follower,
        "options": config.options(),
        "files": [os.path.abspath(p) for p in paths],
        "maps": os.path.abspath(maps_dir),
        "run": record,
    }
    report.update(summary_rows(items))
    report["crashed"] = crashed_runs(items)
    report["timing"] = {"wall_s": round(time.perf_counter() - t0, 3)}
    for task in TASKS:
        ms = [r["ms"] for it in items if it["task"] == task for r in it["runs"]]
        if ms:
            report["timing"][task] = {
                "median_ms": round(statistics.median(ms), 3),
                "p95_ms": round(_percentile(ms, 95), 3),
                "n": len(ms),
            }
            stages = stage_times([r for it in items if it["task"] == task for r in it["runs"]])
            if stages:
                report["timing"][task]["stages"] = stages
    if cluster_record:
        report["cluster"] = cluster_record
    report["items"] = items
    return report


def stage_times(runs: list[dict]) -> dict:
    """Per stage: the total over the runs (seconds) and the median and 95th percentile
    per run (ms), from the runs' ``details`` (followers that report them)."""
    out = {}
    for stage in STAGES:
        values = [
            r["details"][f"{stage}_ms"]
            for r in runs
            if isinstance((r.get("details") or {}).get(f"{stage}_ms"), (int, float))
        ]
        if values:
            out[stage] = {
                "total_s": round(sum(values) / 1000, 3),
                "median_ms": round(statistics.median(values), 3),
                "p95_ms": round(_percentile(values, 95), 3),
            }
    return out


def check_not_all_stopped(results: dict[int, list[dict]], config: FollowerConfig) -> None:
    """MarcoError when a bound stopped every run (the time limit, the ground-size
    guard): that is rules or limits that cannot work, not a 0% result."""
    runs = [run for rs in results.values() for run in rs]
    if runs and all(
        run["error"] and (run.get("details") or {}).get("stopped") is True for run in runs
    ):
        raise MarcoError(
            f"every one of the {len(runs)} runs stopped at a bound (the time limit of"
            f" {config.time_limit:g} s, or the ground-size guard), none planned: the rules"
            " or the time limit cannot work on this corpus (this is not a 0% result)"
        )


def check_followers(paths, maps_dir, follower: str, configs, limit: int | None = None) -> None:
    """Build and prepare the follower once per configuration (e.g. per ablation variant)
    on the maps of ``paths``: a broken variant stops the command before the first run."""
    _, maps = load_instructions([str(p) for p in paths], maps_dir, limit)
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


def report_json(report: dict) -> str:
    """The report as JSON: a line per top-level key, and per item of ``items`` (each
    written compactly: json's C encoder, about five times faster than its indenting
    one, which took 0.4 s for the single-sentence report of Grid and L)."""

    def compact(value) -> str:
        # default=str: a follower's details might hold a stray non-JSON value; keep the report
        return json.dumps(value, default=str)

    lines = []
    for key, value in report.items():
        if key == "items" and isinstance(value, list) and value:
            body = "[\n" + ",\n".join(f"  {compact(item)}" for item in value) + "\n ]"
        else:
            body = compact(value)
        lines.append(f" {compact(key)}: {body}")
    return "{\n" + ",\n".join(lines) + "\n}\n"
