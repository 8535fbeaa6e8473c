"""Atomic file writes: write to a temporary file beside the target, then rename.

A reader (or a user after an interrupted run) sees the old file or the whole new one,
never half a file: the rename is atomic on one file system.
"""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path

from .errors import MarcoError


def _umask() -> int:
    old = os.umask(0)
    os.umask(old)
    return old


def write_bytes(path: str | Path, data: bytes, parents: bool = True) -> Path:
    """Write ``data`` atomically; ``parents`` creates missing folders, else a missing
    folder is an error (for output paths a user typed)."""
    path = Path(path)
    directory = path.parent if str(path.parent) else Path(".")
    if not parents and not directory.is_dir():
        raise MarcoError(f"{path}: cannot write: directory {directory} does not exist")
    try:
        directory.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    except OSError as exc:
        raise MarcoError(f"{path}: cannot write: {exc.strerror}") from None
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        # mkstemp makes the file private (0600); give it the mode a plain open() would
        os.chmod(tmp, 0o666 & ~_umask())
        os.replace(tmp, path)
    except BaseException as exc:
        Path(tmp).unlink(missing_ok=True)
        if isinstance(exc, OSError):
            raise MarcoError(f"{path}: cannot write: {exc.strerror}") from None
        raise
    return path


def write_text(path: str | Path, text: str, parents: bool = True) -> Path:
    return write_bytes(path, text.encode("utf-8"), parents)


def write_json(path: str | Path, data, indent: int | None = 1) -> Path:
    return write_text(path, json.dumps(data, indent=indent, ensure_ascii=False) + "\n")
