"""Running an evaluation's runs on a Dask distributed cluster (``--cluster ADDRESS``).

The same runs as the local process pool, sent as small batches of (instruction index,
start heading) to a Dask scheduler: ``tcp://host:8786`` (started with Dask's own
``dask scheduler`` / ``dask worker`` commands) or ``local:N`` (a :class:`LocalCluster`
of N single-threaded worker processes on 127.0.0.1, for trying it).  Needs the optional
extra ``pip install 'marco-asp[cluster]'``.

- **Per-worker state, as in the local pool.**  The follower's name and options, the
  instructions and the maps go to every worker once per evaluation; each worker thread builds its
  follower on its first batch and keeps it (with its per-map groundings) for the
  following batches of the same evaluation.  A new evaluation (the next ablation
  variant) replaces it.
- **Identical results.**  A batch runs :func:`marco_asp.evaluation._run_one` exactly as a
  local worker does; only the per-run times (``ms``) differ, as between any two runs.
- **Lost workers.**  When a worker dies, the scheduler sends its unfinished batches (and
  finished ones whose results were only there) to other workers: Dask does the rerun.
  The count comes from the scheduler's own ``remove-worker`` events, so it is exact.

Workers must import the same ``marco_asp`` (same version, rules and lexicon) and see
any ``--rules`` folder at the same path; the corpus and maps are read by the client
and shipped to the workers.
"""

from __future__ import annotations

import re
import threading
import time
import uuid
from collections.abc import Iterator, Sequence

from .errors import MarcoError

LOCAL = re.compile(r"local:(\d+)$")

#: per worker process: (evaluation token, thread id) -> the state of evaluation._init_worker
_WORKER_STATE: dict = {}
_WORKER_LOCK = threading.Lock()


def _import_distributed():
    try:
        import distributed
    except ImportError:
        raise MarcoError("--cluster needs Dask distributed: pip install 'marco-asp[cluster]'")\
            from None
    return distributed


def _run_batch(token: str, init_args: tuple, batch: Sequence[tuple[int, int]]) -> list:
    """Worker side: run ``batch`` with this thread's follower for evaluation ``token``."""
    from .evaluation import _make_state, _run_one

    key = (token, threading.get_ident())
    with _WORKER_LOCK:
        state = _WORKER_STATE.get(key)
        if state is None:
            # a new evaluation: drop the followers (and groundings) of earlier ones
            for old in [k for k in _WORKER_STATE if k[0] != token]:
                del _WORKER_STATE[old]
    if state is None:
        state = _make_state(*init_args)
        with _WORKER_LOCK:
            _WORKER_STATE[key] = state
    return [_run_one(job, state) for job in batch]


def _shared(init_args: tuple) -> tuple:
    """The evaluation's shared inputs as a task result: workers fetch it once from a peer,
    and the scheduler can recompute it (unlike scattered data) if its holders die."""
    return init_args


def _lost_keys_on_scheduler():
    """A function for ``Client.run_on_scheduler``: the given task keys that a removed
    worker was running, or held the only result of, since ``since`` (from the
    scheduler's remove-worker events).  Made inside a function so that it is pickled by
    value: the scheduler need not have marco_asp installed.  It filters on the scheduler
    because some events of topic "all" hold objects that cannot be serialised."""

    def lost(dask_scheduler, since, keys):
        wanted = set(keys)
        retried = {}
        workers = 0
        for stamp, msg in dask_scheduler.get_events("all"):
            if stamp < since or not isinstance(msg, dict) or msg.get("action") != "remove-worker":
                continue
            workers += 1
            for k in set(msg.get("processing-tasks", ())) | set(msg.get("lost-computed-tasks", ())):
                if k in wanted:
                    retried[k] = retried.get(k, 0) + 1
        return {"workers": workers, "retried": retried}

    return lost


class Cluster:
    """A connection to a Dask scheduler (or a LocalCluster it started), as a context."""

    def __init__(self, address: str):
        self.address = address.strip()
        if not self.address:
            raise MarcoError("--cluster: empty address (want tcp://HOST:PORT or local:N)")
        match = LOCAL.match(self.address)
        self.local_workers = int(match.group(1)) if match else None
        if self.local_workers == 0:
            raise MarcoError("--cluster local:N needs at least one worker")
        self.client = None
        self._local = None

    def __enter__(self) -> Cluster:
        distributed = _import_distributed()
        import logging

        try:
            if self.local_workers is not None:
                self._local = distributed.LocalCluster(
                    n_workers=self.local_workers, threads_per_worker=1, processes=True,
                    host="127.0.0.1", dashboard_address="127.0.0.1:0",  # no fixed port
                    silence_logs=logging.CRITICAL)
                self.client = distributed.Client(self._local)
            else:
                self.client = distributed.Client(self.address, timeout="20s")
        except (OSError, TimeoutError) as exc:
            self.__exit__(None, None, None)
            raise MarcoError(f"--cluster {self.address}: cannot reach a Dask scheduler "
                             f"({type(exc).__name__}: {exc})") from None
        return self

    def __exit__(self, *exc) -> None:
        if self.client is not None:
            self.client.close()
        if self._local is not None:
            self._local.close()
        self.client = self._local = None

    def workers(self) -> int:
        return len(self.client.scheduler_info(n_workers=-1)["workers"])

    def run(self, init_args: tuple, runs: Sequence[tuple[int, int]],
            record: dict) -> Iterator[tuple[int, dict]]:
        """Yield (index, run record) as batches finish; fills ``record`` with the cluster's
        address, workers and the number of batches and runs that were retried."""
        distributed = _import_distributed()
        client = self.client
        workers = max(1, self.workers())
        size = max(1, min(16, len(runs) // (workers * 8)))
        batches = [list(runs[i:i + size]) for i in range(0, len(runs), size)]
        token = uuid.uuid4().hex
        since = time.time()
        shared = client.submit(_shared, init_args, key=f"marco-{token}-inputs", pure=False)
        # every batch depends on the shared inputs, and the scheduler places a task where
        # its inputs are: held by one worker, they drew every batch to it (measured: the
        # other worker idle, wall time = the sum of the batches). A copy on each worker
        # makes all workers equally near; the task can still be recomputed if all die.
        distributed.wait(shared)
        if workers > 1:
            client.replicate([shared], n=workers)
        futures = [client.submit(_run_batch, token, shared, b, key=f"marco-{token}-{n}",
                                 pure=False) for n, b in enumerate(batches)]
        keys = [f.key for f in futures]
        sizes = {f.key: len(b) for f, b in zip(futures, batches)}
        try:
            for future in distributed.as_completed(futures):
                try:
                    results = future.result()
                except distributed.client.FutureCancelledError as exc:
                    raise MarcoError(f"--cluster {self.address}: a batch was cancelled ({exc})")\
                        from None
                except distributed.KilledWorker as exc:
                    raise MarcoError(f"--cluster {self.address}: a batch of runs killed every "
                                     f"worker it was given to ({exc})") from None
                future.release()  # the result is here now: a later lost worker need not redo it
                yield from results
            futures.clear()
            lost = client.run_on_scheduler(_lost_keys_on_scheduler(), since=since, keys=keys)
        finally:
            for f in futures:
                f.cancel()
            del shared
        record.update({
            "address": self.address, "workers": workers, "batches": len(batches),
            "lost_workers": lost["workers"], "retried_batches": len(lost["retried"]),
            "retried_runs": sum(sizes[k] for k in lost["retried"]),
        })
