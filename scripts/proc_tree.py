"""A process and its descendants, read from /proc (Linux), for the benchmarks that
measure a command together with its workers, solver processes and helpers
(scripts/bench_cluster.py: their CPU time; scripts/bench_long.py: their memory)."""

from __future__ import annotations

import os


def stat_fields() -> dict[int, list[str]]:
    """Each process's fields of /proc/PID/stat after its command name (which may hold
    spaces and parentheses): [0] its state, [1] its parent, [11] and [12] its user and
    system CPU time in clock ticks.  A process that ends while being read is left out."""
    out: dict[int, list[str]] = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat", encoding="ascii", errors="replace") as fh:
                fields = fh.read().rsplit(")", 1)[1].split()
        except (OSError, IndexError):
            continue
        out[int(entry)] = fields
    return out


def descendants(root: int, fields: dict[int, list[str]]) -> set[int]:
    """``root`` and every process below it, by the parents in ``fields`` (stat_fields)."""
    children: dict[int, list[int]] = {}
    for pid, f in fields.items():
        children.setdefault(int(f[1]), []).append(pid)
    tree, todo = {root}, [root]
    while todo:
        for child in children.get(todo.pop(), []):
            if child not in tree:
                tree.add(child)
                todo.append(child)
    return tree
