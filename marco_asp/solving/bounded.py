"""Bounded solving: grounding and solving in a child process that can be stopped.

clingo cannot interrupt its grounder, and while it grounds Python sees no Ctrl-C; a
rule such as ``inf(X+1) :- inf(X).`` grounds until memory runs out.  So a
:class:`SolverProcess` forks a child that holds the :class:`~marco_asp.solving.planner.Planner`
(its static facts and ground cache come along, copied on write) and answers solve
requests over a pipe, while the parent waits in short polls:

* **one time limit** for grounding and solving: the planner's own limit bounds the
  search (keeping the best plan found); a child still busy a moment after the limit is
  killed, and the text gets "no plan" with the reason;
* **a ground-size guard**: the child's address space may grow by at most
  :data:`MEMORY_BUDGET` bytes; beyond that clingo fails to allocate, the child reports
  it and is replaced;
* **Ctrl-C within a second**: the parent polls every 0.1 s, kills the child and lets
  the KeyboardInterrupt go on; the child itself ignores SIGINT and dies with its
  parent (PR_SET_PDEATHSIG).

A new child is forked for the next request after one was killed.
"""

from __future__ import annotations

import os
import signal
import threading
import time
from collections.abc import Callable
from multiprocessing.connection import Pipe
from typing import TypeVar

from ..errors import MarcoError, exception_line
from ..io.limits import available_cpus
from .plan import BatchResult, Plan

T = TypeVar("T")

#: how much the child's address space may grow beyond its size at fork (bytes)
MEMORY_BUDGET = 1536 << 20
#: how long past the time limit a child may take to answer before it is killed (s);
#: the limit itself is kept by the planner, this covers a grounder that never returns
GRACE = 1.0
POLL = 0.1


def interruptible(fn: Callable[..., T], *args) -> T | None:
    """``fn(*args)`` in a thread while this one waits in short joins: clingo releases the
    GIL while it grounds, so Ctrl-C reaches the main thread at once (the abandoned
    thread is a daemon and ends with the process)."""
    result: dict = {}

    def run():
        try:
            result["value"] = fn(*args)
        except BaseException as exc:  # noqa: BLE001 - re-raised in the caller
            result["error"] = exc

    worker = threading.Thread(target=run, name="interruptible", daemon=True)
    worker.start()
    while worker.is_alive():
        worker.join(POLL)
    if "error" in result:
        raise result["error"]
    return result.get("value")


def die_with_parent() -> None:
    """Have this process killed when its parent dies (PR_SET_PDEATHSIG; Linux)."""
    try:
        import ctypes

        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass


def kill_and_reap(pid: int) -> None:
    """SIGKILL the child process ``pid`` and wait for it (gone already: nothing to do)."""
    try:
        os.kill(pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    try:
        os.waitpid(pid, 0)
    except ChildProcessError:
        pass


def _address_space() -> int:
    try:
        with open("/proc/self/statm") as fh:
            return int(fh.read().split()[0]) * os.sysconf("SC_PAGE_SIZE")
    except (OSError, ValueError, IndexError):
        return 0


def _limit_memory() -> None:
    try:
        import resource

        size = _address_space()
        if size:
            resource.setrlimit(resource.RLIMIT_AS, (size + MEMORY_BUDGET, resource.RLIM_INFINITY))
    except (ImportError, ValueError, OSError):
        pass


def _serve(planner, conn) -> None:
    """The child's loop: ("solve", (facts, start, mode, time limit)) in, ("plan", Plan) out, or
    ("batch", jobs) in, ("plan", [Plan or None]) out; or an error out."""
    while True:
        try:
            kind, request = conn.recv()
        except (EOFError, OSError):
            return
        try:
            if kind == "batch":
                reply = ("plan", planner.solve_batch(request))
            else:
                reply = ("plan", planner.solve(*request))
        except MemoryError:
            conn.send(("memory", None))
            return  # the heap is in an unknown state: a fresh child takes over
        except MarcoError as exc:
            reply = ("error", str(exc))
        except Exception as exc:  # noqa: BLE001 - sent to the parent as one line
            reply = ("crash", exception_line(exc))
        conn.send(reply)


class SolverProcess:
    """``solve(facts, start, mode)`` like the planner's, run in a child process."""

    def __init__(self, planner):
        self.planner = planner
        self.pid: int | None = None
        self.conn = None

    # -- the child ----------------------------------------------------------------
    def _start(self) -> None:
        parent_end, child_end = Pipe()
        pid = os.fork()
        if pid == 0:  # the child
            status = 0
            try:
                parent_end.close()
                signal.signal(signal.SIGINT, signal.SIG_IGN)
                signal.signal(signal.SIGTERM, signal.SIG_DFL)
                die_with_parent()
                _limit_memory()
                # this process does nothing but solve: a long text's chain of windows
                # may be split across the cores (split_chain.py)
                self.planner.chain_workers = available_cpus()
                try:  # the rules' analyses, made here while the parent parses the text
                    self.planner.analyse()
                except Exception:  # noqa: BLE001 - made again by the first request, which says it
                    pass
                _serve(self.planner, child_end)
            except BaseException:  # noqa: BLE001 - nothing may escape into the parent's code
                status = 1
            finally:
                os._exit(status)
        child_end.close()
        self.pid, self.conn = pid, parent_end

    def stop(self) -> None:
        """Kill the child (if any) and reap it."""
        if self.pid is None:
            return
        kill_and_reap(self.pid)
        self.conn.close()
        self.pid, self.conn = None, None

    def __del__(self):
        try:
            self.stop()
        except Exception:  # noqa: BLE001 - interpreter shutdown
            pass

    # -- solving --------------------------------------------------------------------
    def solve(self, facts, start, mode: str = "joint", time_limit: float | None = None):
        """``planner.solve`` in the child, within ``time_limit`` (default the planner's:
        what is left of a text's time when several start headings share it)."""
        if not self._running():  # no process to spare: solve here, without the bounds
            return self.planner.solve(facts, start, mode, time_limit)
        limit = self.planner.time_limit if time_limit is None else time_limit
        kind, value = self._ask(("solve", (facts, start, mode, time_limit)), limit)
        if kind == "plan":
            return value
        if kind == "timeout":
            return Plan(
                status="no plan",
                final=start,
                stopped=True,
                # the text's limit, of which this solve had what was left
                reason="grounding and solving did not end within the time limit of"
                f" {self.planner.time_limit:g} s",
            )
        if kind == "died":
            return Plan(status="no plan", final=start, reason="the solver process died")
        if kind == "memory":
            return Plan(
                status="no plan",
                final=start,
                stopped=True,
                reason=f"grounding exceeded the ground-size guard ({MEMORY_BUDGET >> 20} MB)",
            )
        if kind == "error":
            raise MarcoError(value)
        raise RuntimeError(value)

    def solve_batch(self, jobs):
        """``planner.solve_batch(jobs)`` in the child (a BatchResult).  A batch the
        bounds end (time, memory, a dead child) gives every job back to be solved
        alone, each with its own bounds."""
        if not self._running():
            return self.planner.solve_batch(jobs)
        kind, value = self._ask(("batch", jobs))
        if kind == "plan":
            return value
        if kind == "error":
            raise MarcoError(value)
        if kind == "crash":
            raise RuntimeError(value)
        return BatchResult.given_back(len(jobs))

    def start(self) -> None:
        """Fork the child now (else at the first request): it analyses the planner's rules
        (Planner.analyse) while this process goes on, e.g. parses the text to solve."""
        self._running()

    def _running(self) -> bool:
        """Whether the child runs, started now if need be: False when no process can be
        spared (the caller then solves in this process, without the bounds)."""
        if self.pid is None:
            try:
                self._start()
            except OSError:
                return False
        return True

    def _ask(self, request, limit: float | None = None) -> tuple:
        """Send ``request`` to the child and wait, within the time limit (``limit``, else
        the planner's) and its grace, for (kind, value); "timeout", "died" and "memory"
        leave no child behind."""
        limit = self.planner.time_limit if limit is None else limit
        deadline = time.monotonic() + limit + GRACE
        try:
            self.conn.send(request)
            while not self.conn.poll(POLL):
                if time.monotonic() > deadline:
                    self.stop()
                    return "timeout", None
            kind, value = self.conn.recv()
        except (EOFError, OSError, BrokenPipeError):
            self.stop()
            return "died", None
        except BaseException:  # Ctrl-C, kill: the child goes too
            self.stop()
            raise
        if kind == "memory":
            self.stop()
        return kind, value
