"""``marco-asp view --map M --at PLACE --heading H``: what the follower sees from a pose."""

from __future__ import annotations

HELP = "print what the follower sees from a pose (MARCO's perception model)"


def add_arguments(parser) -> None:
    parser.add_argument("--map", required=True, metavar="M",
                        help="map file: project .yaml or SAIL .xml")
    parser.add_argument("--at", required=True, metavar="PLACE",
                        help="a named position (4) or a place x,y (3,5)")
    parser.add_argument("--heading", required=True, metavar="H",
                        help="0 (towards y-1), 90 (x+1), 180 (y+1) or 270 (x-1)")


def parse_heading(text: str) -> int:
    """'90' -> 90; MarcoError naming the value unless it is one of the four headings."""
    from ..errors import MarcoError
    from ..maps import HEADINGS

    try:
        h = int(str(text).strip())
    except ValueError:
        h = None
    if h not in HEADINGS:
        raise MarcoError(f"--heading '{text}': want one of {', '.join(map(str, HEADINGS))}")
    return h


def run(args) -> int:
    from ..maps import load_map
    from ..simulator import Pose, view

    heading = parse_heading(args.heading)
    m = load_map(args.map)
    place = m.resolve_place(args.at)
    pid = m.position_of(place)
    print(f"map {m.name}" + (f", named position {pid}" if pid is not None else ""))
    print(view(m, Pose(place, heading)).text())
    return 0
