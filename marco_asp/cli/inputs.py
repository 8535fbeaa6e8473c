"""Reading a command's input: ``-`` for a text or a corpus file means standard input,
read up to the size cap of a text or corpus file (marco_asp/io/limits.py)."""

from __future__ import annotations

import argparse
import os
import tempfile
from pathlib import Path

from ..errors import MarcoError
from ..io.limits import read_stdin, trim
from .outputs import note


def count(value: str) -> int:
    """An argparse type: a whole number >= 0 (``--top``, ``--shown``, ``--limit``)."""
    try:
        n = int(value)
    except ValueError:
        n = -1
    if n < 0:
        raise argparse.ArgumentTypeError(f"want a whole number >= 0, not {trim(value)}")
    return n


def text_argument(value: str) -> str:
    """The instruction text of a TEXT argument: the text itself, or stdin for ``-``."""
    if value != "-":
        return value
    return read_stdin("text")


def corpus_paths(paths: list[str], scratch: str | Path) -> list[str]:
    """The corpus files to read, ``-`` replaced by a copy of stdin in ``scratch``
    (named by its format: SAIL XML starts with ``<``, else Oracle's .ccgsettrc).  ``-``
    may be given once; a file given twice is read once, with a note."""
    out: list[str] = []
    seen: dict[str, str] = {}
    if paths.count("-") > 1:
        raise MarcoError("- (standard input) is given more than once: it can be read once")
    for path in paths:
        if path != "-":
            real = os.path.realpath(path)
            if real in seen:
                note(f"note: {path}: the same file as {seen[real]}; read once")
                continue
            seen[real] = path
            out.append(path)
            continue
        data = read_stdin("corpus")
        suffix = ".xml" if data.lstrip().startswith("<") else ".ccgsettrc"
        target = Path(scratch) / f"stdin{suffix}"
        target.write_text(data, encoding="utf-8")
        out.append(str(target))
    return out


def scratch_folder() -> tempfile.TemporaryDirectory:
    return tempfile.TemporaryDirectory(prefix="marco-asp-stdin-")
