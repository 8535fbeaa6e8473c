"""``marco-asp report``: an HTML page of the failures of an evaluation run."""

from __future__ import annotations

import sys

from ...errors import MarcoError
from ...experiments.report import DEFAULT_MAX_PICTURES, write_report
from .. import paths


def add_arguments(parser) -> None:
    parser.add_argument(
        "run",
        metavar="RUN.json",
        help="JSON report of marco-asp evaluate --json (or ablate --save-runs)",
    )
    parser.add_argument(
        "-o",
        "--output",
        required=True,
        metavar="DIR",
        help="folder for index.html (made if missing)",
    )
    parser.add_argument(
        "--maps",
        metavar="DIR",
        help="folder with the maps (default: the run's, which its JSON records;"
        " else beside its corpus files, else ../shared/corpus/sail/maps)",
    )
    parser.add_argument(
        "--max-pictures",
        type=int,
        default=None,
        dest="max_pictures",
        metavar="N",
        help="draw the map for the first N failed instructions only (default 500; 0 for none)",
    )


def io_paths(args):
    """What the guard compares (marco_asp/io/guard.py): the page written in the folder,
    the report read, the maps."""
    inputs = paths.files("report", [args.run]) + paths.folder("map", args.maps)
    return paths.outputs(args, folders={"output": ["index.html"]}), inputs


def run(args) -> int:

    limit = DEFAULT_MAX_PICTURES if args.max_pictures is None else args.max_pictures
    if limit < 0:
        raise MarcoError(f"--max-pictures must be >= 0, not {limit}")
    path = write_report(args.run, args.output, args.maps, max_pictures=limit)
    print(f"wrote {path}", file=sys.stderr)  # a note: the page is the result
    return 0
