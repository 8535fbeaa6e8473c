"""Writing a command's output through :mod:`marco_asp.io.atomic` (whole files or nothing;
``-`` is standard output; devices and FIFOs are written straight through)."""

from __future__ import annotations

import json
from pathlib import Path

from ..io.atomic import write_text


def write_text_atomic(path: str | Path, text: str) -> None:
    """Write ``text`` to ``path`` (UTF-8); MarcoError on failure (a missing folder
    included: output paths are typed by the user)."""
    write_text(path, text, parents=False)


def write_json_output(path: str | Path, data) -> None:
    """``--json PATH``: the JSON of a run, indented, to PATH or (``-``) stdout."""
    write_text_atomic(path, json.dumps(data, indent=1, ensure_ascii=False, default=str) + "\n")
