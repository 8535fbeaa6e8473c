"""Writing outputs safely: whole files or nothing, and never over what should not be replaced.

* A regular file (or a path that does not exist yet) is written atomically: the data go
  to a temporary file beside the target and are renamed over it, so a reader (or a user
  after an interrupted run) sees the old file or the whole new one, never half a file.
  A symlink is resolved first: the file it points to is replaced, the link stays a link.
* A device, FIFO or socket (``/dev/null``, ``/dev/stdout``, a named pipe) is written
  straight through: renaming a file over ``/dev/null`` would turn it into a plain file.
* ``-`` is standard output.
* :func:`check_output` is called by the commands *before* their work: the folder must
  exist and be writable, the target must not be a folder, and an output may not be one
  of the command's inputs (``import-map X.xml -o X.xml``).

Standard output closed by the reader (``... | head``) is not a crash: :func:`guard_stdout`
makes later writes to it no-ops, so the command still writes its file outputs, and
:func:`stdout_lost` tells the CLI to exit with 141 (as a writer killed by SIGPIPE would).
"""

from __future__ import annotations

import io
import json
import os
import stat
import sys
import tempfile
from pathlib import Path

from ..errors import MarcoError

#: the output path that means standard output
STDOUT = "-"


def _umask() -> int:
    old = os.umask(0)
    os.umask(old)
    return old


def is_stdout(path) -> bool:
    return str(path) == STDOUT


def _stat(path: str) -> os.stat_result | None:
    """stat following symlinks; None when nothing is there (or a dangling link)."""
    try:
        return os.stat(path)
    except (FileNotFoundError, NotADirectoryError):
        return None
    except OSError as exc:
        raise MarcoError(f"{path}: cannot write: {exc.strerror}") from None


def _writes_through(st: os.stat_result | None) -> bool:
    return st is not None and not stat.S_ISREG(st.st_mode) and not stat.S_ISDIR(st.st_mode)


def same_file(a, b) -> bool:
    """Whether two paths name the same existing file (links resolved)."""
    try:
        return os.path.samefile(a, b)
    except OSError:
        return os.path.realpath(a) == os.path.realpath(b)


def check_output(path, option: str = "", inputs=(), folder: bool = False) -> None:
    """Fail now, in one line, if writing ``path`` later would fail or do harm.

    ``option`` names the flag in messages (``--json``); ``inputs`` are the command's
    input files; ``folder`` is for outputs that are folders (``report -o DIR``).
    """
    if path is None or (is_stdout(path) and not folder):
        return
    name = f"{option} {path}".strip()
    text = str(path)
    for inp in inputs:
        if inp is not None and not is_stdout(inp) and os.path.exists(inp) and same_file(text, inp):
            raise MarcoError(f"{name}: is also an input ({inp}); choose another output")
    st = _stat(text)
    if folder:
        if st is not None and not stat.S_ISDIR(st.st_mode):
            raise MarcoError(f"{name}: exists and is not a folder")
        target = Path(os.path.realpath(text))
        parent = target if st is not None else target.parent
        while not parent.exists():  # a folder made on demand: the nearest existing one
            parent = parent.parent
        if not os.access(parent, os.W_OK | os.X_OK):
            raise MarcoError(f"{name}: cannot write: folder {parent} is not writable")
        return
    if st is not None and stat.S_ISDIR(st.st_mode):
        raise MarcoError(f"{name}: cannot write: is a folder, want a file")
    if _writes_through(st):
        return
    directory = Path(os.path.realpath(text)).parent
    if not directory.is_dir():
        raise MarcoError(f"{name}: cannot write: folder {Path(text).parent} does not exist")
    if not os.access(directory, os.W_OK | os.X_OK):
        raise MarcoError(f"{name}: cannot write: folder {directory} is not writable")


def write_bytes(path: str | Path, data: bytes, parents: bool = True) -> Path:
    """Write ``data`` to ``path`` (see the module doc); ``parents`` creates missing
    folders, else a missing folder is an error (for output paths a user typed)."""
    if is_stdout(path):
        _write_stdout(data)
        return Path(STDOUT)
    text = str(path)
    st = _stat(text)
    if st is not None and stat.S_ISDIR(st.st_mode):
        raise MarcoError(f"{path}: cannot write: is a folder")
    if _writes_through(st):
        try:
            with open(text, "wb") as fh:
                fh.write(data)
        except OSError as exc:
            raise MarcoError(f"{path}: cannot write: {exc.strerror}") from None
        return Path(path)
    # the file a symlink points to is what gets replaced (realpath of a new path is itself)
    target = Path(os.path.realpath(text))
    directory = target.parent
    if not parents and not directory.is_dir():
        raise MarcoError(f"{path}: cannot write: directory {Path(text).parent} does not exist")
    mode = stat.S_IMODE(st.st_mode) if st is not None else 0o666 & ~_umask()
    try:
        directory.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=directory)
    except OSError as exc:
        raise MarcoError(f"{path}: cannot write: {exc.strerror}") from None
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        # mkstemp makes the file private (0600): keep the replaced file's mode, else
        # give it the mode a plain open() would
        os.chmod(tmp, mode)
        os.replace(tmp, target)
    except BaseException as exc:
        Path(tmp).unlink(missing_ok=True)
        if isinstance(exc, OSError):
            raise MarcoError(f"{path}: cannot write: {exc.strerror}") from None
        raise
    return Path(path)


def write_text(path: str | Path, text: str, parents: bool = True) -> Path:
    return write_bytes(path, text.encode("utf-8"), parents)


def write_json(path: str | Path, data, indent: int | None = 1) -> Path:
    return write_text(path, json.dumps(data, indent=indent, ensure_ascii=False) + "\n")


# -- standard output -----------------------------------------------------------------

_LOST = [False]


def _write_stdout(data: bytes) -> None:
    out = sys.stdout
    try:
        out.flush()
        buffer = getattr(out, "buffer", None)
        if buffer is None:
            out.write(data.decode("utf-8"))
        else:
            buffer.write(data)
        out.flush()
    except BrokenPipeError:
        _stdout_closed()
    except OSError as exc:
        raise _stdout_failed(exc) from None


def _stdout_closed() -> None:
    """Standard output's reader has gone: send the rest to /dev/null (so that Python's
    flush at exit does not fail too) and remember it for the exit status."""
    _LOST[0] = True
    _discard_stdout()


def _discard_stdout() -> None:
    """Point the stdout descriptor at /dev/null, and drop what Python still buffers."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.__stdout__.fileno())
        os.close(devnull)
    except (OSError, AttributeError, ValueError):
        pass


def stdout_open() -> bool:
    """Whether standard output is open (``>&-`` closes it: Python then has no
    sys.stdout, and the next file opened would take its descriptor)."""
    if sys.stdout is None:
        return False
    try:
        fd = sys.stdout.fileno()
    except (OSError, ValueError, AttributeError):
        return True  # no descriptor of its own (a test's StringIO): open
    try:
        os.fstat(fd)
    except OSError:
        return False
    return True


def flush_stdout() -> None:
    """Flush standard output now, so that a failed write (``>/dev/full``) is one error
    line from the command rather than a traceback at exit."""
    if sys.stdout is not None:
        sys.stdout.flush()


def _stdout_failed(exc: OSError):
    """A write to standard output failed (not a closed pipe: a full disk, an I/O
    error): the rest goes to /dev/null, and the command ends with one error line."""
    _discard_stdout()
    return MarcoError(f"standard output: cannot write: {exc.strerror or exc}")


def stdout_lost() -> bool:
    """Whether some output to standard output was lost to a closed pipe."""
    return _LOST[0]


class _GuardedStdout(io.TextIOBase):
    """sys.stdout that turns a closed pipe into a note instead of an exception."""

    def __init__(self, inner):
        self._inner = inner

    def write(self, s):
        if _LOST[0]:
            return len(s)
        try:
            return self._inner.write(s)
        except BrokenPipeError:
            _stdout_closed()
            return len(s)
        except OSError as exc:
            raise _stdout_failed(exc) from None

    def flush(self):
        if _LOST[0]:
            return
        try:
            self._inner.flush()
        except BrokenPipeError:
            _stdout_closed()
        except OSError as exc:
            raise _stdout_failed(exc) from None

    @property
    def buffer(self):
        return self._inner.buffer

    def fileno(self):
        return self._inner.fileno()

    def isatty(self):
        return self._inner.isatty()

    @property
    def encoding(self):
        return self._inner.encoding

    def writable(self):
        return True


def guard_stdout() -> None:
    """Install the closed-pipe guard on sys.stdout (once; the CLI calls it)."""
    _LOST[0] = False
    if not isinstance(sys.stdout, _GuardedStdout) and sys.stdout is not None:
        sys.stdout = _GuardedStdout(sys.stdout)
