"""Bounds on what the project reads, so bad input costs one clear error line, not the machine.

* every input file is read through :func:`read_text` with a size cap per kind (maps,
  corpus files, rule modules, reports), and non-UTF-8 bytes are an error naming the
  byte offset;
* YAML is read by :func:`load_yaml`: a safe loader, after a pass over the event stream
  that refuses aliases outright (a 1 KB "billion laughs" file expands to gigabytes) and
  nesting deeper than MAX_DEPTH (instead of a ``RecursionError``);
* error messages quote a value through :func:`trim`, never whole;
* :func:`check_time_limit` is the one check of ``--time-limit`` (positive and finite).
"""

from __future__ import annotations

import json
import math
import os
import sys
from pathlib import Path

import yaml

from ..errors import MarcoError

MB = 1 << 20
#: size caps by kind of file, in bytes (the development corpus's largest files are
#: 0.3 MB for a corpus file, 10 KB for a map, 7 MB for a full evaluation report)
MAX_BYTES = {
    "map": 2 * MB,
    "corpus": 64 * MB,
    "rules": 2 * MB,
    "variants": 1 * MB,
    "report": 512 * MB,
    "trace": 16 * MB,
    "text": 4 * MB,
}
#: how deep YAML / JSON may nest (maps nest 3 deep, reports about 6)
MAX_DEPTH = 64
#: largest map accepted (places); the SAIL maps have about 80.  The static world of a
#: 4900-place grid took 30 s to ground (perception grows faster than the map)
MAX_PLACES = 1000
#: coordinates must stay well inside clingo's 32-bit integers, so that x+1 and the
#: like never wrap around (clingo computes modulo 2^32)
MAX_COORDINATE = 2**30


def trim(value, limit: int = 40) -> str:
    """``repr(value)`` cut to about ``limit`` characters, for error messages."""
    try:
        text = repr(value)
    except RecursionError:
        text = f"<{type(value).__name__} nested too deeply>"
    if len(text) > limit:
        text = text[:limit] + f"... ({len(text)} characters)"
    return text


def _size_error(path, kind: str, size: int) -> MarcoError:
    cap = MAX_BYTES[kind]
    return MarcoError(
        f"{path}: {size / MB:.1f} MB is larger than the {cap / MB:g} MB allowed for a {kind} file"
    )


def read_bytes(path: str | Path, kind: str) -> bytes:
    """The file's bytes, refusing files over the cap for ``kind`` (read no further)."""
    cap = MAX_BYTES[kind]
    try:
        with open(path, "rb") as fh:
            if os.path.isfile(path):
                size = os.fstat(fh.fileno()).st_size
                if size > cap:
                    raise _size_error(path, kind, size)
            data = fh.read(cap + 1)
    except FileNotFoundError:
        raise MarcoError(f"{path}: cannot read: no such file") from None
    except IsADirectoryError:
        raise MarcoError(f"{path}: is a folder, want a {kind} file") from None
    except OSError as exc:
        raise MarcoError(f"{path}: cannot read: {exc.strerror}") from None
    if len(data) > cap:
        raise _size_error(path, kind, len(data))
    return data


def decode(data: bytes, path) -> str:
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data[: exc.start].count(b"\n") + 1
        raise MarcoError(f"{path}: line {line}: not UTF-8 text (byte {exc.start})") from None


def read_text(path: str | Path, kind: str) -> str:
    """The file as UTF-8 text, capped by kind; MarcoError naming the file otherwise."""
    return decode(read_bytes(path, kind), path)


# -- YAML --------------------------------------------------------------------------------


_FAST = getattr(yaml, "CSafeLoader", None)  # libyaml: about 4x faster than pure Python


def _check_events(text: str, source) -> None:
    """Refuse aliases (``*name``: a 1 KB "billion laughs" file stands for gigabytes once
    walked) and nesting deeper than MAX_DEPTH, from the event stream, before composing."""
    depth = 0
    for event in yaml.parse(text, Loader=_FAST or yaml.SafeLoader):
        if isinstance(event, yaml.AliasEvent):
            raise MarcoError(
                f"{source}: line {event.start_mark.line + 1}: YAML aliases (*name) are not allowed"
            )
        if isinstance(event, (yaml.SequenceStartEvent, yaml.MappingStartEvent)):
            depth += 1
            if depth > MAX_DEPTH:
                raise MarcoError(
                    f"{source}: line {event.start_mark.line + 1}: YAML nested"
                    f" more than {MAX_DEPTH} deep"
                )
        elif isinstance(event, (yaml.SequenceEndEvent, yaml.MappingEndEvent)):
            depth -= 1


def load_yaml(text: str, source) -> object:
    """Parse YAML ``text`` safely; MarcoError ``SOURCE: line N: ...`` on any problem."""
    try:
        _check_events(text, source)
        return yaml.load(text, Loader=_FAST or yaml.SafeLoader)  # safe loaders only
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        line = f"line {mark.line + 1}: " if mark else ""
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise MarcoError(f"{source}: {line}YAML syntax error: {trim(problem, 80)}") from None
    except RecursionError:
        raise MarcoError(f"{source}: YAML nested too deeply") from None


def load_json(text: str, source) -> object:
    """Parse JSON ``text``; deep nesting and syntax errors are one line naming ``source``."""
    try:
        return json.loads(text)
    except RecursionError:
        raise MarcoError(f"{source}: JSON nested too deeply") from None
    except ValueError as exc:
        raise MarcoError(f"{source}: not JSON: {trim(str(exc), 80)}") from None


# -- options -----------------------------------------------------------------------------


def check_time_limit(value, option: str = "--time-limit") -> None:
    """A time limit must be a positive, finite number of seconds (None: the default)."""
    if value is None:
        return
    try:
        ok = math.isfinite(float(value)) and float(value) > 0
    except (TypeError, ValueError):
        ok = False
    if not ok:
        raise MarcoError(f"{option} must be a positive number of seconds, not {trim(value)}")


def available_cpus() -> int:
    """The CPUs this process may run on (its affinity mask, else the machine's count)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):
        return max(1, os.cpu_count() or 1)


def cap_jobs(jobs: int, option: str = "--jobs") -> int:
    """``--jobs N``: at least 1, and at most the CPUs here (more processes than CPUs
    only share them, and each holds a solver: 37 processes took 1.85 GB for a
    12-item run), with a note on stderr when it is lowered."""
    if jobs < 1:
        raise MarcoError(f"{option} must be at least 1, not {jobs}")
    cpus = available_cpus()
    if jobs > cpus:
        print(
            f"marco-asp: note: {option} {jobs}: using {cpus}, the number of CPUs here",
            file=sys.stderr,
        )
        return cpus
    return jobs
