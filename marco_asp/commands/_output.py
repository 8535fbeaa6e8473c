"""Writing a command's output file atomically, so a failure never leaves half a file.

The text goes to a temporary file beside the target (same directory, so the rename
stays on one file system) and replaces the target only once it is complete.
"""

from __future__ import annotations

from pathlib import Path

from ..atomic import write_text


def write_text_atomic(path: str | Path, text: str) -> None:
    """Write ``text`` to ``path`` (UTF-8) via temp file + rename; MarcoError on failure
    (a missing folder included: output paths are typed by the user)."""
    write_text(path, text, parents=False)
