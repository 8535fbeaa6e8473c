"""A long text's chain of windows solved on two cores, spliced where the chains meet:
the same plan, in less time.

The chain of windows (:mod:`.windows`) is sequential: each window starts where the one
before ended.  But a window's optimal plan depends on nothing but its facts (numbered
from 1) and the pose it starts from, since the canonical choice among its tied optimal
plans (:mod:`.canonical`) depends only on those plans.  So the plan of window ``j``
from pose ``p`` is the same whichever process solves it, and a chain started from a
*wrong* pose gives the true chain's plans from the first window at which the two start
from the same pose.  They meet soon: on the 10,000-word text of
``scripts/bench_long.py`` (the demo map), chains started from 51 random poses at 17
places in the text met the true chain after 0 to 6 windows (median 2): the text's own
words pull the follower to the same places ("go to the end of the hall", "turn so
the wall is on your left").

So (:func:`solve_split`): this process solves the chain from the text's start, as ever,
while a helper process (forked, so it has the planner and its caches) solves ahead from
the middle of the text, from a guessed pose (the text's start pose), and sends back
each window's start pose and optimal plan.  At each window this process takes the
helper's plan where the helper began that window from the pose this process is at,
waits for it where the helper is solving it from that pose now, and solves the window
itself where neither.  When this process catches up with the helper, the helper jumps
ahead again, to the middle of what is left (from the pose it has), so the two
processes share the work however its cost is spread over the text.

Only plans that are optimal with their ties all enumerated are taken (the canonical
ones); a helper that fails, runs out of time or memory, or dies leaves its windows to
this process.  The plan is therefore the one a single process gives
(tests/test_split_chain.py); only where the time goes changes, and the memory: two
solver processes (the 10,000 words: 130 MB the larger of them, about 250 MB all the
follow command's processes together).  Where: the solver process of bounded.py, which
does nothing else (a planner used in process solves its chains alone); an evaluation's
paragraphs are solved whole and never split.
"""

from __future__ import annotations

import os
import time
from multiprocessing.connection import Connection, Pipe
from multiprocessing.sharedctypes import RawValue

from .bounded import die_with_parent, kill_and_reap
from .plan import Plan
from .windows import solve_chain, solve_window

#: a text of fewer windows is solved in one process (the helper's first windows, before
#: the chains meet, would be most of its work); the helper does not jump to a stretch
#: shorter than this either
MIN_STRETCH = 8


class _Helper:
    """A forked process that solves windows ahead of this one (see the module's
    docstring): it says ("begin", j, pose) before it solves window ``j`` from ``pose``
    and ("plan", j, pose, plan or None) after; None at its end."""

    def __init__(self, planner, parts, begin: int, guess, deadline: float):
        #: (window index, start pose) -> the helper's plan (None: not a canonical one)
        self.results: dict[tuple[int, object], Plan | None] = {}
        #: the window the helper is solving now, and from where
        self.solving: tuple[int, object] | None = None
        self.done = False
        #: the window this process is at, which the helper reads to know when to jump
        self.progress = RawValue("l", 0)
        receiving, sending = Pipe(duplex=False)
        pid = os.fork()
        if pid == 0:  # the helper
            try:
                receiving.close()
                die_with_parent()
                # clingo's messages about the rule files are this process's to show
                # (Planner.program: its first grounding is whole and not quiet)
                planner._whole_once = True
                _solve_ahead(planner, parts, begin, guess, deadline, self.progress, sending)
            except BaseException:  # noqa: BLE001 - nothing may escape into the caller's code
                pass
            finally:
                os._exit(0)
        sending.close()
        self.pid: int | None = pid
        self.conn: Connection = receiving

    def _take(self, timeout: float) -> bool:
        """Read one message within ``timeout`` s; False when none came (or the end)."""
        try:
            if not self.conn.poll(max(0.0, timeout)):
                return False
            message = self.conn.recv()
        except (EOFError, OSError):
            message = None
        if message is None:
            self.done, self.solving = True, None
            return False
        if message[0] == "begin":
            self.solving = (message[1], message[2])
        else:
            _, j, pose, plan = message
            self.results[(j, pose)] = plan
            self.solving = None
        return True

    def plan_of(self, j: int, pose, deadline: float) -> Plan | None:
        """The helper's plan of window ``j`` from ``pose``: one it has sent, or the one
        it is solving now (waited for until ``deadline``); None where it has neither."""
        self.progress.value = j
        while not self.done and self._take(0.0):
            pass
        while (j, pose) not in self.results and self.solving == (j, pose):
            if not self._take(deadline - time.perf_counter()) and not self.done:
                break  # the deadline: the chain says so
        return self.results.get((j, pose))

    def stop(self) -> None:
        if self.pid is None:
            return
        kill_and_reap(self.pid)
        self.conn.close()
        self.pid = None


def _solve_ahead(planner, parts, j: int, pose, deadline: float, progress, conn) -> None:
    """The helper's work: the chain of ``parts`` from window ``j`` at ``pose``, jumping
    to the middle of what is left whenever the caller (at window ``progress.value``) is
    about to reach the window it would solve next."""
    while j < len(parts) and time.perf_counter() < deadline:
        if progress.value >= j - 1:  # caught up: jump ahead, from the pose it has
            j = (max(j, progress.value) + len(parts)) // 2
            if len(parts) - j < MIN_STRETCH:
                break
        s, part = parts[j]
        conn.send(("begin", j, pose))
        sub = solve_window(planner, s, part, pose, deadline)
        conn.send(("plan", j, pose, sub if sub.canonical else None))
        if not sub.ok:
            break
        pose = sub.final
        j += 1
    conn.send(None)


def solve_split(planner, parts, start, deadline: float, time_limit: float, workers: int):
    """The chain of the windows ``parts`` ((first sentence, facts) each) from ``start``,
    as :func:`.windows.solve_chain` gives it, with a helper process solving ahead when
    ``workers`` (the CPUs to use) is at least 2 and the text has 2 x :data:`MIN_STRETCH`
    windows."""
    helper = None
    if workers >= 2 and len(parts) >= 2 * MIN_STRETCH:
        try:
            helper = _Helper(planner, parts, len(parts) // 2, start, deadline)
        except OSError:  # no process to spare: this one solves them all
            helper = None
    index = {s: j for j, (s, _) in enumerate(parts)}

    def solve_part(s, part, pose, dl):
        plan = helper.plan_of(index[s], pose, dl) if helper is not None else None
        return plan if plan is not None else solve_window(planner, s, part, pose, dl)

    try:
        return solve_chain(parts, start, deadline, time_limit, solve_part)
    finally:
        if helper is not None:
            helper.stop()
