"""``marco-asp view --map M --at PLACE --heading H``: what the follower sees from a pose."""

from __future__ import annotations

import dataclasses
import os
import sys

from ...errors import MarcoError
from ...package import __version__
from ...world.maps import HEADINGS, load_map
from ...world.simulator import Pose, view
from .. import paths
from ..outputs import write_json_output


def add_arguments(parser) -> None:
    parser.add_argument(
        "--map", required=True, metavar="M", help="map file: project .yaml or SAIL .xml"
    )
    parser.add_argument(
        "--at", required=True, metavar="PLACE", help="a named position (4) or a place x,y (3,5)"
    )
    parser.add_argument(
        "--heading",
        required=True,
        metavar="H",
        help="0 (towards y-1), 90 (x+1), 180 (y+1) or 270 (x-1)",
    )
    parser.add_argument(
        "--json", metavar="PATH", help="write the view as JSON to PATH ('-' for stdout)"
    )


def parse_heading(text: str) -> int:
    """'90' -> 90; MarcoError naming the value unless it is one of the four headings."""
    try:
        h = int(str(text).strip())
    except ValueError:
        h = None
    if h not in HEADINGS:
        raise MarcoError(f"--heading '{text}': want one of {', '.join(map(str, HEADINGS))}")
    return h


def io_paths(args):
    """What the guard compares (marco_asp/io/guard.py): the outputs and every input."""
    return paths.outputs(args, "json"), paths.map_input(args.map)


def run(args) -> int:
    heading = parse_heading(args.heading)
    m = load_map(args.map)
    place = m.resolve_place(args.at)
    pid = m.position_of(place)
    seen = view(m, Pose(place, heading))
    out = sys.stderr if args.json == "-" else sys.stdout
    print(f"map {m.name}" + (f", named position {pid}" if pid is not None else ""), file=out)
    print(seen.text(), file=out)
    if args.json:
        write_json_output(
            args.json,
            {
                "version": __version__,
                "map": m.name,
                "map_file": os.path.abspath(m.source) if m.source else None,
                "at": list(place),
                "heading": heading,
                "position": pid,
                "places": [dataclasses.asdict(pv) for pv in seen.places],
                "behind": seen.behind,
            },
        )
    return 0
