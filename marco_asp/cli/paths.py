"""What a command reads and writes, for the output guard (:mod:`marco_asp.io.guard`).

Every command module defines ``io_paths(args) -> (outputs, inputs)`` from these
helpers; :func:`marco_asp.cli.app.main` calls it and the guard before the command runs,
so that no command can write over a file it reads, whichever command it is.
"""

from __future__ import annotations

import os
from pathlib import Path

from ..errors import MarcoError
from ..io.guard import Input, Output, folder_files
from ..package import ASP_DIR
from ..solving.rules import included_files
from ..world.maps import shipped_map


def outputs(args, *names: str, folders: dict | None = None) -> list[Output]:
    """An Output for each argparse dest in ``names`` that was given (the option named
    by its flag: ``save_runs`` -> ``--save-runs``, ``output`` -> ``-o``), and for each
    of ``folders`` (dest -> the file patterns it writes)."""
    found = [
        Output(_flag(n), getattr(args, n)) for n in names if getattr(args, n, None) is not None
    ]
    for name, writes in (folders or {}).items():
        value = getattr(args, name, None)
        if value is not None:
            found.append(Output(_flag(name), value, folder=True, writes=tuple(writes)))
    return found


def _flag(dest: str) -> str:
    return "-o" if dest == "output" else "--" + dest.replace("_", "-")


def files(what: str, paths) -> list[Input]:
    """Inputs for given file paths (None and ``-`` skipped)."""
    return [Input(what, str(p)) for p in (paths or []) if p is not None and str(p) != "-"]


def map_input(value: str | None) -> list[Input]:
    """The map file of a ``--map`` value: the file, or the shipped map of that name."""
    if value is None:
        return []
    if not os.path.exists(value):
        shipped = shipped_map(value)
        return [Input("map", str(shipped))] if shipped is not None else []
    return [Input("map", value)]


#: the files a command may read in a folder it is given, by what the folder holds
READ_IN_FOLDER = {
    "map": ("*.xml", "*.yaml", "*.yml"),  # world.maps.find_map_file
    "rule file": ("*.lp", "variants.yaml"),
    "corpus file": ("*.xml", "*.ccgsettrc", "*.yaml", "*.yml"),
}


def folder(what: str, path: str | None, recursive: bool = False) -> list[Input]:
    """The files a command may read in a folder it is given (``--maps``, ``--rules``,
    the corpus folder): those named as :data:`READ_IN_FOLDER` says."""
    return folder_files(path, what, READ_IN_FOLDER[what], recursive)


def rule_inputs(args) -> list[Input]:
    """The rule files a follower may read: the shipped modules and variants, the
    ``--rules`` folder's files, what any of them ``#include``s, and the CRF model."""
    found = folder("rule file", str(ASP_DIR)) + folder("rule file", getattr(args, "rules", None))
    for inp in list(found):
        if inp.path.endswith(".lp"):
            try:
                found += [Input("rule file", str(p)) for p in included_files(Path(inp.path))]
            except MarcoError:
                pass  # unreadable: said when (and if) the follower loads it
    return found + files("CRF model", [getattr(args, "crf_model", None)])
