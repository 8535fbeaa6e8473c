"""Reading a command's input: ``-`` for a text or a corpus file means standard input."""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path


def text_argument(value: str) -> str:
    """The instruction text of a TEXT argument: the text itself, or stdin for ``-``."""
    if value != "-":
        return value
    return sys.stdin.read()


def corpus_paths(paths: list[str], scratch: str | Path) -> list[str]:
    """The corpus files to read, ``-`` replaced by a copy of stdin in ``scratch``
    (named by its format: SAIL XML starts with ``<``, else Oracle's .ccgsettrc)."""
    out = []
    for path in paths:
        if path != "-":
            out.append(path)
            continue
        data = sys.stdin.read()
        suffix = ".xml" if data.lstrip().startswith("<") else ".ccgsettrc"
        target = Path(scratch) / f"stdin{suffix}"
        target.write_text(data, encoding="utf-8")
        out.append(str(target))
    return out


def scratch_folder() -> tempfile.TemporaryDirectory:
    return tempfile.TemporaryDirectory(prefix="marco-asp-stdin-")
