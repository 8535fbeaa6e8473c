"""Writing a command's output through :mod:`marco_asp.io.atomic` (whole files or nothing;
``-`` is standard output; devices and FIFOs are written straight through), and the
notes a command writes on standard error."""

from __future__ import annotations

import json
import sys
from pathlib import Path

from ..errors import MarcoError
from ..io.atomic import is_stdout, write_text
from ..solving.rules import user_modules


def write_text_atomic(path: str | Path, text: str) -> None:
    """Write ``text`` to ``path`` (UTF-8); MarcoError on failure (a missing folder
    included: output paths are typed by the user)."""
    write_text(path, text, parents=False)


def write_json_output(path: str | Path, data) -> None:
    """``--json PATH``: the JSON of a run, indented, to PATH or (``-``) stdout."""
    write_text_atomic(path, json.dumps(data, indent=1, ensure_ascii=False, default=str) + "\n")


def result_stream(**outputs):
    """Where a command prints its text result (a table, the plan): stdout, unless one of
    its file ``outputs`` (by option name: ``json=args.json``) is ``-``; stdout then
    carries that output alone, so that it can be parsed, and the text goes to stderr.
    Two outputs both on stdout could not be told apart: bad input."""
    on_stdout = [name for name, path in outputs.items() if path is not None and is_stdout(path)]
    if len(on_stdout) > 1:
        raise MarcoError(
            " and ".join(f"--{n.replace('_', '-')} -" for n in on_stdout)
            + ": only one output can go to stdout"
        )
    return sys.stderr if on_stdout else sys.stdout


def nothing_to_evaluate(limit) -> bool:
    """``--limit 0`` takes no instruction: nothing to evaluate, which is exit status 1 as
    nothing to follow is (said in one line; no report written)."""
    if limit != 0:
        return False
    note("marco-asp: nothing to evaluate: --limit 0 takes no instruction")
    return True


def note(text: str) -> None:
    """A note, warning or error line on stderr (stdout carries the results)."""
    print(text, file=sys.stderr)


def announce_user_modules(files, rules_dir) -> None:
    """Say on stderr which loaded modules came from the user's --rules folder."""
    mine = user_modules(files, rules_dir)
    if rules_dir is not None:
        note(
            f"note: --rules {rules_dir}: "
            + (
                ", ".join(f"{f.name} ({what})" for f, what in mine)
                or "no module of this variant comes from there"
            )
        )
