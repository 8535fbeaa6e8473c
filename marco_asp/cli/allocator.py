"""A faster memory allocator (jemalloc) for the commands that ground and solve.

Why: every solve builds a fresh clingo Control, grounds a few thousand rules into it and
frees it again, so clingo makes hundreds of thousands of small allocations per run.
glibc's malloc handles that pattern badly once the heap is fragmented (profiled with
``perf``: 45 % of the solving process's samples in ``_int_malloc``, ``malloc_consolidate``,
``_int_free``).  With jemalloc the planner's work on the first 100 Grid single sentences
(``python3 scripts/bench_malloc.py``) took 2.5 s of CPU instead of 7.4 s, with the same
plans: the ground programs, and so the plans, do not depend on the allocator.

How: an allocator is chosen when a process starts (``LD_PRELOAD``), so a command that
solves re-executes itself once, at its start, with jemalloc preloaded, when the library
is installed (Debian: ``libjemalloc2``, which ``scripts/setup.sh`` installs); the worker
and solver processes it starts inherit it.  Without the library, or with
``MARCO_ASP_MALLOC=system``, nothing changes.  Only the command line does this (``cli.main``
called without arguments), never a library caller or a test.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

#: the environment variable that switches it off (``system``)
SWITCH = "MARCO_ASP_MALLOC"
#: where Debian, Fedora and a local build put the library
CANDIDATES = (
    "/usr/lib/x86_64-linux-gnu/libjemalloc.so.2",
    "/usr/lib/aarch64-linux-gnu/libjemalloc.so.2",
    "/usr/lib64/libjemalloc.so.2",
    "/usr/lib/libjemalloc.so.2",
    "/usr/local/lib/libjemalloc.so.2",
)


def library() -> str | None:
    """The jemalloc shared library on this machine, or None."""
    for path in CANDIDATES:
        if Path(path).is_file():
            return path
    return None


def preloaded(env=None) -> bool:
    """Whether jemalloc is already preloaded in the environment ``env``."""
    env = os.environ if env is None else env
    return "jemalloc" in env.get("LD_PRELOAD", "")


def reexec_command() -> tuple[str, list[str], dict] | None:
    """(executable, argv, environment) to run this process's own command line again
    with jemalloc preloaded; None when that is not wanted or not possible."""
    if os.environ.get(SWITCH, "").lower() in ("system", "off", "glibc") or preloaded():
        return None
    if not sys.platform.startswith("linux") or not getattr(sys, "orig_argv", None):
        return None
    lib = library()
    if lib is None or not sys.executable:
        return None
    env = dict(os.environ)
    env["LD_PRELOAD"] = lib + (":" + env["LD_PRELOAD"] if env.get("LD_PRELOAD") else "")
    return sys.executable, list(sys.orig_argv), env


def use_fast_allocator() -> None:
    """Re-execute this command with jemalloc preloaded (see the module docstring); a
    no-op where it is not available or already in place."""
    command = reexec_command()
    if command is None:
        return
    executable, argv, env = command
    sys.stdout.flush()
    sys.stderr.flush()
    try:
        os.execve(executable, argv, env)
    except OSError:
        return  # cannot re-execute here: go on with the system allocator
