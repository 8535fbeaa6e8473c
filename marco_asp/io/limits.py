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
import stat
import sys
from pathlib import Path

import yaml

from ..errors import MarcoError

MB = 1 << 20
#: size caps by kind of file (or stream: standard input is read under the same caps), in
#: bytes.  The development corpus's largest files are 0.3 MB for a corpus file, 10 KB
#: for a map, 7 MB for a full evaluation report; a trace file of 1 MB is some 40,000
#: routes of poses, and drawing one costs about a hundred times its size in memory (a
#: 14 MB trace took 1.4 GB), so traces are capped lower than the rest; a text of 4 MB
#: is some 700,000 words
MAX_BYTES = {
    "map": 2 * MB,
    "corpus": 64 * MB,
    "rules": 2 * MB,
    "variants": 1 * MB,
    "report": 512 * MB,
    "trace": 1 * MB,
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


def why_not(path, want: str = "file") -> str:
    """Why ``path`` is no ``want`` (``file`` or ``folder``), for an error message: no
    such file, a symbolic link to something missing, a folder, a device ..."""
    text = str(path)
    if os.path.islink(text) and not os.path.exists(text):
        return f"a symbolic link to {trim(os.readlink(text), 120)}, which does not exist"
    try:
        mode = os.stat(text).st_mode
    except FileNotFoundError:
        return f"no such {want}"
    except OSError as exc:
        return f"cannot be read ({exc.strerror})"
    if stat.S_ISDIR(mode):
        return "a folder" if want != "folder" else "a folder"
    if stat.S_ISREG(mode):
        return "a file, not a folder" if want == "folder" else "a file"
    kind = next(
        (
            name
            for test, name in (
                (stat.S_ISCHR, "a character device"),
                (stat.S_ISBLK, "a block device"),
                (stat.S_ISFIFO, "a named pipe"),
                (stat.S_ISSOCK, "a socket"),
            )
            if test(mode)
        ),
        "not a regular file",
    )
    return f"{kind}, not a {want}"


def require_folder(path, option: str) -> None:
    """MarcoError ``OPTION PATH: why not`` unless ``path`` is a folder."""
    if not os.path.isdir(str(path)):
        raise MarcoError(f"{option} {path}: {why_not(path, 'folder')}")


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


def read_stdin(kind: str) -> str:
    """Standard input as UTF-8 text, read up to the cap for ``kind`` and refused beyond
    it (``parse - </dev/zero`` stops after 4 MB, not at the machine's memory)."""
    cap = MAX_BYTES[kind]
    stream = getattr(sys.stdin, "buffer", None)
    try:
        if stream is None:  # a test's StringIO
            text = sys.stdin.read(cap + 1) if sys.stdin is not None else ""
            data = text.encode("utf-8", "surrogatepass")
        else:
            data = stream.read(cap + 1)
    except OSError as exc:
        raise MarcoError(f"standard input: cannot read: {exc.strerror}") from None
    if len(data) > cap:
        raise MarcoError(
            f"standard input: larger than the {cap / MB:g} MB allowed for a {kind};"
            " give a file or a shorter text"
        )
    return decode(data, "standard input")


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
    walked), nesting deeper than MAX_DEPTH and a key given twice in one mapping (the
    loader keeps the last silently), from the event stream, before composing."""
    # one frame per open collection: [is a mapping, a key comes next, the keys seen]
    frames: list[list] = []
    for event in yaml.parse(text, Loader=_FAST or yaml.SafeLoader):
        line = event.start_mark.line + 1
        if isinstance(event, yaml.AliasEvent):
            raise MarcoError(f"{source}: line {line}: YAML aliases (*name) are not allowed")
        top = frames[-1] if frames else None
        if isinstance(event, yaml.ScalarEvent):
            if top is not None and top[0]:
                if top[1] and event.value in top[2]:
                    # a second key of the same name silently replaced the first
                    raise MarcoError(f"{source}: line {line}: key {trim(event.value)} given twice")
                if top[1]:
                    top[2].add(event.value)
                top[1] = not top[1]
        elif isinstance(event, (yaml.SequenceStartEvent, yaml.MappingStartEvent)):
            if top is not None and top[0]:
                top[1] = not top[1]
            frames.append([isinstance(event, yaml.MappingStartEvent), True, set()])
            if len(frames) > MAX_DEPTH:
                raise MarcoError(f"{source}: line {line}: YAML nested more than {MAX_DEPTH} deep")
        elif isinstance(event, (yaml.SequenceEndEvent, yaml.MappingEndEvent)):
            frames.pop()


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
