"""The output guard: before a command does any work, no output may be one of its inputs,
no two outputs may share a path, and standard output (``-``) is used at most once.

A command lists what it will write (:class:`Output`: a file, or a folder and the
names it writes there) and every file it will read (:class:`Input`: corpus files, maps,
rule files with what they ``#include``, models, reports, traces), and
:func:`guard_outputs` compares them all before the work starts:

* by resolved path (``os.path.realpath``: links and ``..`` followed) and by
  :func:`os.path.samefile` (hard links, bind mounts), so ``--json ./x/../base.json``
  and a link to an input are caught as well as the plain name;
* a folder output is compared through the names it writes (``report -o DIR`` writes
  ``DIR/index.html``): an input that is one of those files is refused, an unrelated
  input in the same folder is not;
* an output path that is empty (``--json ""``) is refused rather than ignored.

A violation is a :class:`~marco_asp.errors.MarcoError` (one line, exit status 2 from
the command line), raised before anything is read or written, so nothing is written.
Then each output is checked with :func:`.atomic.check_output` (folder exists and is
writable, the target is no folder).
"""

from __future__ import annotations

import fnmatch
import os
from collections.abc import Iterable
from dataclasses import dataclass

from ..errors import MarcoError
from .atomic import STDOUT, check_output, is_stdout


@dataclass(frozen=True)
class Output:
    """A path a command writes: ``option`` names it in messages (``--json``); a folder
    output (``folder``) writes the files matching ``writes`` (glob patterns) in it."""

    option: str
    path: str
    folder: bool = False
    writes: tuple[str, ...] = ()


@dataclass(frozen=True)
class Input:
    """A file a command reads; ``what`` names it in messages (``corpus file``)."""

    what: str
    path: str


def _real(path: str) -> str:
    return os.path.realpath(os.path.expanduser(path))


def _same(a: str, b: str) -> bool:
    """Whether two paths name one file: the same resolved path, or (both existing)
    the same inode."""
    if _real(a) == _real(b):
        return True
    try:
        return os.path.samefile(a, b)
    except OSError:
        return False


def _written_by(out: Output, inp: Input) -> bool:
    """Whether the folder output ``out`` writes the file ``inp``."""
    real = _real(inp.path)
    folder = os.path.dirname(real)
    if not (_same(folder, out.path)):
        return False
    name = os.path.basename(real)
    return any(fnmatch.fnmatchcase(name, pattern) for pattern in out.writes)


def guard_outputs(outputs: Iterable[Output], inputs: Iterable[Input]) -> None:
    """Refuse (MarcoError, one line) outputs that are inputs, outputs that share a path,
    ``-`` used twice and empty output paths; then check each output is writable."""
    outputs = [o for o in outputs if o.path is not None]
    inputs = [i for i in inputs if i.path is not None and not is_stdout(i.path)]
    to_stdout: list[Output] = []
    for out in outputs:
        if not str(out.path).strip():
            raise MarcoError(f"{out.option}: empty path (give a file name, or - for stdout)")
        if is_stdout(out.path) and not out.folder:
            to_stdout.append(out)
    if len(to_stdout) > 1:
        raise MarcoError(
            f"{to_stdout[0].option} - and {to_stdout[1].option} -: standard output can"
            " carry one of them only; write the other to a file"
        )
    files = [o for o in outputs if not is_stdout(o.path) or o.folder]
    for i, out in enumerate(files):
        for other in files[i + 1 :]:
            if _same(out.path, other.path):
                raise MarcoError(
                    f"{out.option} {out.path} and {other.option} {other.path}: the same"
                    " path; give each output its own"
                )
        for inp in inputs:
            clash = _written_by(out, inp) if out.folder else _same(out.path, inp.path)
            if clash:
                raise MarcoError(
                    f"{out.option} {out.path}: is also an input (the {inp.what} {inp.path});"
                    " choose another output"
                )
    for out in outputs:
        check_output(out.path, out.option, folder=out.folder)


def folder_files(
    folder: str | None,
    what: str,
    patterns: tuple[str, ...] = ("*",),
    recursive: bool = False,
    limit: int = 10000,
) -> list[Input]:
    """An :class:`Input` for each file in ``folder`` whose name matches one of
    ``patterns`` (the files the command may read there; None or a missing folder:
    none), down its subfolders with ``recursive`` (at most ``limit`` files)."""
    if folder is None or not os.path.isdir(folder):
        return []
    found: list[Input] = []
    walk = os.walk(folder) if recursive else [(folder, [], os.listdir(folder))]
    for root, dirs, names in walk:
        dirs.sort()
        for name in sorted(names):
            path = os.path.join(root, name)
            if any(fnmatch.fnmatch(name, p) for p in patterns) and os.path.isfile(path):
                found.append(Input(what, path))
                if len(found) >= limit:
                    return found
    return found


__all__ = ["Input", "Output", "STDOUT", "folder_files", "guard_outputs"]
