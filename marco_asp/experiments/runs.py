"""Running an evaluation's runs: the state a worker keeps between runs (its follower,
with its per-map groundings, the instructions and the maps), one run or a group of runs
(a batching follower plans a group's one-sentence texts together) and its record in
the report.  The local process pool (:mod:`.evaluation`) and the Dask workers
(:mod:`.cluster`) run the same functions.
"""

from __future__ import annotations

import ctypes
import multiprocessing
import os
import signal
import threading
import time

from ..errors import exception_line
from ..followers.config import FollowerConfig
from ..followers.interface import Outcome, Task
from ..followers.registry import get_follower
from ..world.corpus import Instruction
from ..world.maps import Map
from ..world.simulator import Pose
from .protocol import is_success

#: the stages of a run whose times a follower reports in its details (``STAGE_ms``)
STAGES = ("parse", "ground", "solve", "replay")

#: per-process state of a worker (or of the main process when jobs == 1)
_STATE: dict = {}


def make_state(
    follower: str,
    config: FollowerConfig,
    instructions: list[Instruction],
    maps: dict[str, Map],
    follower_object=None,
) -> dict:
    """What a worker keeps between runs: its follower (with its per-map groundings),
    the instructions and the maps."""
    return {
        "follower": follower_object or get_follower(follower, config),
        "instructions": instructions,
        "maps": maps,
    }


def init_worker(*init_args, follower_object=None) -> None:
    if multiprocessing.parent_process() is not None:
        end_with_parent()
    _STATE.update(make_state(*init_args, follower_object=follower_object))


def end_with_parent() -> None:
    """In a pool worker: die with the parent (a ``kill -9`` of evaluate left workers
    printing BrokenPipeError tracebacks), and leave Ctrl-C to the parent, which ends
    the pool (a worker's own KeyboardInterrupt is a traceback per worker)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    try:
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

    threading.Thread(target=watch, name="end-with-parent", daemon=True).start()


def _pose_list(p: Pose) -> list[int]:
    return [p.place[0], p.place[1], p.heading]


def _task(job: tuple[int, int], state: dict):
    index, heading = job
    ins: Instruction = state["instructions"][index]
    return Task(instruction=ins, map=state["maps"][ins.map], start=Pose(ins.start, heading))


def run_one(job: tuple[int, int], state: dict | None = None) -> tuple[int, dict]:
    """Run instruction ``index`` from start heading ``heading``: (index, run record).
    ``state`` is this worker's (:func:`make_state`), by default the process's own."""
    state = _STATE if state is None else state
    task = _task(job, state)
    t0 = time.perf_counter()
    try:
        outcome = state["follower"].follow(task)
    except Exception as exc:  # noqa: BLE001 - one broken run must not end the evaluation
        outcome = exc
    return record_run(job[0], task, outcome, (time.perf_counter() - t0) * 1000.0)


def run_group(jobs: list[tuple[int, int]], state: dict | None = None) -> list[tuple[int, dict]]:
    """Run several jobs; a follower that plans them together (``batches``) gets them at
    once.  Each run's ``ms`` is then the time its stages report (parse, ground, solve,
    replay; a batched plan's ground and solve are its share of the batch) plus an equal
    share of the rest of the group's time (passing texts to the solver process, ...)."""
    state = _STATE if state is None else state
    follower = state["follower"]
    if not getattr(follower, "batches", False) or len(jobs) < 2:
        return [run_one(job, state) for job in jobs]
    tasks = [_task(job, state) for job in jobs]
    t0 = time.perf_counter()
    try:
        outcomes = follower.follow_many(tasks)
        if len(outcomes) != len(tasks):
            raise TypeError(f"follow_many() gave {len(outcomes)} outcomes for {len(tasks)} tasks")
    except Exception:  # noqa: BLE001 - one broken group: each run on its own
        return [run_one(job, state) for job in jobs]
    total = (time.perf_counter() - t0) * 1000.0
    own = [
        sum(float(o.details.get(f"{stage}_ms", 0.0)) for stage in STAGES)
        if hasattr(o, "details")
        else 0.0
        for o in outcomes
    ]
    rest = max(0.0, total - sum(own)) / len(jobs)
    return [
        record_run(job[0], task, outcome, ms + rest)
        for job, task, outcome, ms in zip(jobs, tasks, outcomes, own)
    ]


def record_run(index: int, task, outcome, ms: float) -> tuple[int, dict]:
    """(index, run record) of one run; ``outcome`` an Outcome or the exception it raised."""
    ins, start = task.instruction, task.start
    crashed = False
    if not isinstance(outcome, BaseException) and (
        not isinstance(outcome, Outcome) or not isinstance(outcome.final, Pose)
    ):
        outcome = TypeError(f"follow() returned {type(outcome).__name__}, not an Outcome")
    if isinstance(outcome, BaseException):
        # a crash is a failure even where the start happens to be the target
        outcome, crashed = (
            Outcome(final=start, error=exception_line(outcome), error_kind="crash"),
            True,
        )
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


def group_runs(runs: list[tuple[int, int]], size_of) -> list[list[tuple[int, int]]]:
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


def forget_state() -> None:
    """Drop this process's worker state (the follower and its groundings)."""
    _STATE.clear()
