"""Running an evaluation's runs on a Dask distributed cluster (``--cluster ADDRESS``).

The same runs as the local process pool, sent as small batches of (instruction index,
start heading) to a Dask scheduler: ``tcp://host:8786`` (started with Dask's own
``dask scheduler`` / ``dask worker`` commands) or ``local:N`` (a :class:`LocalCluster`
of N single-threaded worker processes on 127.0.0.1, for trying it).  Needs the optional
extra ``pip install 'marco-asp[cluster]'``.

- **Per-worker state, as in the local pool.**  The follower's name and configuration, the
  instructions and the maps go to every worker once per evaluation; each worker thread builds its
  follower on its first batch and keeps it (with its per-map groundings) for the
  following batches of the same evaluation.  A new evaluation (the next ablation
  variant) replaces it.
- **Identical results.**  A batch runs :func:`marco_asp.experiments.runs.run_group` exactly as a
  local worker runs a group; only the per-run times (``ms``) differ, as between any two runs.
- **Lost workers.**  When a worker dies, the scheduler sends its unfinished batches (and
  finished ones whose results were only there) to other workers: Dask does the rerun.
  The count comes from the scheduler's own ``remove-worker`` events, so it is exact.

What the workers need: the same ``marco_asp`` (shipped rule modules, front end and
lexicon, engine code), WordNet data if the client has it, and the same clingo.  Each
worker compares a digest of these with the client's before its first run and refuses,
in one line, when they differ.  The client reads the corpus and the maps and sends them
with the evaluation, and it sends the files of a ``--rules`` folder or a ``--crf-model``
too (:func:`pack_files`), so those paths may be relative or local to the client.
"""

from __future__ import annotations

import functools
import hashlib
import os
import re
import shutil
import socket
import tempfile
import threading
import time
import uuid
from collections.abc import Iterator, Sequence
from pathlib import Path

import clingo

from ..errors import MarcoError
from ..followers.cache import engine_version, front_end_version, tree_digest, wordnet_available
from ..followers.config import FollowerConfig
from ..io.limits import trim
from ..package import ASP_DIR
from .runs import make_state, run_group

LOCAL = re.compile(r"local:(\d+)$")
#: a scheduler's address: [PROTOCOL://]HOST:PORT (HOST a name, an IPv4 or [IPv6] address)
ADDRESS = re.compile(r"(?:[a-z][a-z0-9+.-]*://)?(?:\[[0-9a-fA-F:.]+\]|[A-Za-z0-9_.-]+):\d{1,5}")

#: per worker process: (evaluation token, thread id) -> the state of runs.init_worker
_WORKER_STATE: dict = {}
_WORKER_LOCK = threading.Lock()


def _import_distributed():
    try:
        import distributed
    except ImportError:
        raise MarcoError(
            "--cluster needs Dask distributed: pip install 'marco-asp[cluster]'"
        ) from None
    return distributed


# -- what the client sends besides the runs -----------------------------------------------

#: follower options that name files a worker reads (a --rules folder, a CRF model): the
#: client sends their contents, so a relative path, or a folder only the client's
#: machine has, works on any worker
PATH_OPTIONS = ("rules", "crf_model")


def _files_of(path: Path) -> list[Path]:
    """The files of a path option that a follower reads: a folder's rule modules
    (``*.lp``) and ``variants.yaml``, or the one file."""
    if path.is_dir():
        return sorted(
            p
            for p in path.iterdir()
            if p.is_file() and (p.suffix == ".lp" or p.name == "variants.yaml")
        )
    return [path]


def _digest(files: list[tuple[str, bytes]]) -> str:
    h = hashlib.sha256()
    for name, data in files:
        h.update(name.encode() + b"\0" + hashlib.sha256(data).digest())
    return h.hexdigest()


def pack_files(config: FollowerConfig) -> dict:
    """``{option: (is a folder, absolute path, [(file name, bytes), ...])}`` for the path
    options set (:func:`_files_of`)."""
    packed = {}
    for key in PATH_OPTIONS:
        value = getattr(config, key)
        if not value:
            continue
        path = Path(value).resolve()
        try:
            packed[key] = (
                path.is_dir(),
                str(path),
                [(p.name, p.read_bytes()) for p in _files_of(path)],
            )
        except OSError as exc:
            raise MarcoError(
                f"--{key.replace('_', '-')} {value}: cannot read {exc.filename}: {exc.strerror}"
            ) from None
    return packed


def _same_files_at(path: Path, digest: str) -> bool:
    try:
        return _digest([(p.name, p.read_bytes()) for p in _files_of(path)]) == digest
    except OSError:
        return False


def unpack_files(config: FollowerConfig, packed: dict) -> FollowerConfig:
    """Worker side: ``config`` with each packed path option pointing at the client's
    files: at the client's own absolute path when this machine sees the same files there
    (a LocalCluster, a shared file system), else at a copy in a folder of the temporary
    directory named by their digest (made once per machine and contents; written aside
    and renamed, so that workers starting together never see half a folder)."""
    out = {}
    for key, (is_dir, client_path, files) in packed.items():
        digest = _digest(files)
        if Path(client_path).exists() and _same_files_at(Path(client_path), digest):
            out[key] = client_path
            continue
        root = Path(tempfile.gettempdir()) / f"marco-asp-{key}-{digest[:20]}"
        if not root.is_dir():
            aside = Path(tempfile.mkdtemp(prefix=root.name + ".", dir=root.parent))
            for name, data in files:
                (aside / name).write_bytes(data)
            try:
                os.rename(aside, root)
            except OSError:  # another worker made it first
                shutil.rmtree(aside, ignore_errors=True)
        out[key] = str(root) if is_dir else str(root / files[0][0])
    return config.replace(**out)


@functools.lru_cache(maxsize=1)
def fingerprint() -> dict:
    """What makes this machine's runs what they are, besides the options: the shipped
    rule modules, the front end's code and lexicon, the engine's code, whether WordNet
    is there, clingo's version.  A worker whose fingerprint differs from the client's
    would give other results, so it refuses to run."""
    return {
        "rule modules": tree_digest(["*.lp", "variants.yaml"], ASP_DIR),
        "front end": front_end_version(),
        "engine": engine_version(),
        "WordNet": wordnet_available(),
        "clingo": clingo.__version__,
    }


def check_fingerprint(client_side: dict) -> None:
    mine = fingerprint()
    differ = [k for k in client_side if mine.get(k) != client_side[k]]
    if differ:
        raise MarcoError(
            f"--cluster: worker on {socket.gethostname()} has another "
            f"marco_asp than the client (differs: {', '.join(differ)}): "
            "install the same version, lexicon and WordNet data on every worker"
        )


def _run_batch(token: str, shared: tuple, batch: Sequence[tuple[int, int]]) -> list:
    """Worker side: run ``batch`` with this thread's follower for evaluation ``token``."""
    key = (token, threading.get_ident())
    with _WORKER_LOCK:
        state = _WORKER_STATE.get(key)
        if state is None:
            # a new evaluation: drop the followers (and groundings) of earlier ones
            for old in [k for k in _WORKER_STATE if k[0] != token]:
                del _WORKER_STATE[old]
    if state is None:
        follower, config, instructions, maps, packed, client_side = shared
        check_fingerprint(client_side)
        state = make_state(follower, unpack_files(config, packed), instructions, maps)
        with _WORKER_LOCK:
            _WORKER_STATE[key] = state
    return run_group(list(batch), state)


def _shared(inputs: tuple) -> tuple:
    """The evaluation's shared inputs as a task result: workers fetch it once from a peer,
    and the scheduler can recompute it (unlike scattered data) if its holders die."""
    return inputs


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


#: Dask settings for ``local:N``, each measured (2-core machine, an idle LocalCluster of 2
#: workers for 20 s): the defaults cost 0.92 s CPU in this process (scheduler, nannies,
#: client) and 0.7 s in each worker, taken from the runs on a small machine; these cost
#: 0.17 s and 0.06 s.  Nothing reads what they turn down: there is no dashboard, and the
#: runs need no statistical profile of the workers' threads (sampled every 10 ms by
#: default), no event-loop tick every 20 ms (it only warns of a blocked loop) and no
#: psutil system monitor twice a second; memory is still watched once a second.
LOCAL_CONFIG = {
    "distributed.worker.profile.enabled": False,
    "distributed.admin.tick.interval": "1s",
    "distributed.admin.system-monitor.interval": "10s",
    "distributed.worker.memory.monitor-interval": "1s",
    # workers forked from a clean server process that has imported distributed and
    # marco_asp once, instead of spawned afresh to import them each (measured: cluster
    # start 2.97 s -> 1.74 s, close 1.0 s -> 0.08 s); not forked from this process,
    # which has threads (the client's event loop) by then
    "distributed.worker.multiprocessing-method": "forkserver",
}

#: modules the forkserver imports once, so that its forked workers start with them
PRELOAD = [
    "distributed",
    "marco_asp.experiments.cluster",
    "marco_asp.experiments.evaluation",
    "marco_asp.followers.asp",
]


def _local_cluster(distributed, workers: int):
    """A LocalCluster of ``workers`` single-threaded processes on 127.0.0.1,
    with :data:`LOCAL_CONFIG` (passed on to the workers by their nannies)."""
    import logging

    import dask

    with dask.config.set(LOCAL_CONFIG):
        context = distributed.utils.get_mp_context()  # sets Dask's own forkserver preload
        if context.get_start_method() == "forkserver":
            context.set_forkserver_preload(PRELOAD)  # no effect once the server runs
        return distributed.LocalCluster(
            n_workers=workers,
            threads_per_worker=1,
            processes=True,
            host="127.0.0.1",
            # the scheduler's HTTP server (no dashboard: bokeh is not a dependency) on a
            # free loopback port, not on 8787 of every interface
            dashboard_address="127.0.0.1:0",
            silence_logs=logging.CRITICAL,
        )


class Cluster:
    """A connection to a Dask scheduler (or a LocalCluster it started), as a context."""

    def __init__(self, address: str):
        self.address = address.strip()
        if not self.address:
            raise MarcoError("--cluster: empty address (want tcp://HOST:PORT or local:N)")
        match = LOCAL.match(self.address)
        self.local_workers = int(match.group(1)) if match else None
        if match is None and not ADDRESS.fullmatch(self.address):
            raise MarcoError(
                f"--cluster {trim(self.address)}: not an address (want tcp://HOST:PORT,"
                " HOST:PORT or local:N)"
            )
        if self.local_workers == 0:
            raise MarcoError("--cluster local:N needs at least one worker")
        self.client = None
        self._local = None

    def __enter__(self) -> Cluster:
        distributed = _import_distributed()

        try:
            if self.local_workers is not None:
                self._local = _local_cluster(distributed, self.local_workers)
                self.client = distributed.Client(self._local)
            else:
                self.client = distributed.Client(self.address, timeout="20s")
        except (OSError, TimeoutError, ValueError) as exc:
            self.__exit__(None, None, None)
            raise MarcoError(
                f"--cluster {self.address}: cannot reach a Dask scheduler "
                f"({type(exc).__name__}: {exc})"
            ) from None
        return self

    def __exit__(self, *exc) -> None:
        if self.client is not None:
            self.client.close()
        if self._local is not None:
            self._local.close()
        self.client = self._local = None

    def workers(self) -> int:
        return len(self.client.scheduler_info(n_workers=-1)["workers"])

    def run(
        self, init_args: tuple, runs: Sequence[tuple[int, int]], record: dict
    ) -> Iterator[tuple[int, dict]]:
        """Yield (index, run record) as batches finish; fills ``record`` with the cluster's
        address, workers and the number of batches and runs that were retried."""
        distributed = _import_distributed()
        client = self.client
        workers = max(1, self.workers())
        size = max(1, min(16, len(runs) // (workers * 8)))
        batches = [list(runs[i : i + size]) for i in range(0, len(runs), size)]
        token = uuid.uuid4().hex
        since = time.time()
        # distinct key prefixes put the inputs and the batches in separate task groups:
        # the batches are then "root-ish" (many tasks on one small input), which the
        # scheduler queues and hands to a worker as it frees a thread, so the last
        # batches go to whoever is idle; in one group with the inputs they were all
        # assigned up front and left to work stealing (measured: one worker finished
        # 11 s before the other)
        follower, config, instructions, maps = init_args
        inputs = (follower, config, instructions, maps, pack_files(config), fingerprint())
        shared = client.submit(_shared, inputs, key=f"marco-inputs-{token}", pure=False)
        # every batch depends on the shared inputs, and the scheduler places a task where
        # its inputs are: held by one worker, they drew every batch to it (measured: the
        # other worker idle, wall time = the sum of the batches). A copy on each worker
        # makes all workers equally near; the task can still be recomputed if all die.
        distributed.wait(shared)
        if workers > 1:
            client.replicate([shared], n=workers)
        # one graph for all the batches (client.map), so that the scheduler sees the
        # whole group at once
        futures = client.map(
            _run_batch,
            [token] * len(batches),
            [shared] * len(batches),
            batches,
            key=[f"marco-runs-{token}-{n}" for n in range(len(batches))],
            pure=False,
        )
        keys = [f.key for f in futures]
        sizes = {f.key: len(b) for f, b in zip(futures, batches)}
        try:
            for future in distributed.as_completed(futures):
                try:
                    results = future.result()
                except distributed.client.FutureCancelledError as exc:
                    raise MarcoError(
                        f"--cluster {self.address}: a batch was cancelled ({exc})"
                    ) from None
                except distributed.KilledWorker as exc:
                    raise MarcoError(
                        f"--cluster {self.address}: a batch of runs killed every "
                        f"worker it was given to ({exc})"
                    ) from None
                future.release()  # the result is here now: a later lost worker need not redo it
                yield from results
            futures.clear()
            lost = client.run_on_scheduler(_lost_keys_on_scheduler(), since=since, keys=keys)
        finally:
            for f in futures:
                f.cancel()
            del shared
        record.update(
            {
                "address": self.address,
                "workers": workers,
                "batches": len(batches),
                "lost_workers": lost["workers"],
                "retried_batches": len(lost["retried"]),
                "retried_runs": sum(sizes[k] for k in lost["retried"]),
            }
        )
