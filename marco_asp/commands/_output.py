"""Writing a command's output: a file replaced atomically, or stdout for ``-``.

The text goes to a temporary file beside the target (same directory, so the rename
stays on one file system) and replaces the target only once it is complete.  ``-``
means standard output, as everywhere on the command line.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from ..atomic import write_text


def write_text_atomic(path: str | Path, text: str) -> None:
    """Write ``text`` to ``path`` (UTF-8) via temp file + rename; MarcoError on failure
    (a missing folder included: output paths are typed by the user).  ``-`` is stdout."""
    if str(path) == "-":
        sys.stdout.write(text)
        sys.stdout.flush()
        return
    write_text(path, text, parents=False)


def write_json_output(path: str | Path, data) -> None:
    """``--json PATH``: the JSON of a run, indented, to PATH or (``-``) stdout."""
    write_text_atomic(path, json.dumps(data, indent=1, ensure_ascii=False, default=str) + "\n")


def check_output_folder(option: str, path: str | None) -> None:
    """Refuse, before any work, an output path whose folder does not exist."""
    from ..errors import MarcoError

    if path and path != "-" and not Path(path).resolve().parent.is_dir():
        raise MarcoError(f"{option} {path}: folder {Path(path).parent} does not exist")
