"""``marco-asp render --map M [--trace POSES] [--trace-file FILE] -o out.svg``: a route picture."""

from __future__ import annotations

from ...errors import MarcoError
from ...io.limits import read_text
from ...replay.render import (
    DASHES,
    ROLE_COLORS,
    TRACE_PALETTE,
    illegal_move_lines,
    parse_trace,
    render_svg,
)
from ...world.maps import load_map
from .. import paths
from ..outputs import note, write_text_atomic
from .view import parse_heading


def add_arguments(parser) -> None:
    parser.add_argument(
        "--map", required=True, metavar="M", help="map file: project .yaml or SAIL .xml"
    )
    parser.add_argument(
        "--trace",
        action="append",
        default=[],
        metavar="POSES",
        help="a route 'x,y,h;x,y,h;...', a segment or a turn from pose to pose (heading"
        " optional, -1 = unknown; a leg no segment joins is drawn and is an error),"
        " or SAIL's '[(x, y, h), ...]'; 'LABEL: ...' names it (a label"
        " starting 'gold' or 'follower' takes that role's colour);"
        " repeatable",
    )
    parser.add_argument(
        "--trace-file",
        action="append",
        default=[],
        metavar="FILE",
        help="a file with one route per line in the --trace syntax"
        " (blank lines and # comments ignored); repeatable",
    )
    parser.add_argument(
        "--target",
        metavar="X,Y[,H]",
        default=None,
        help="mark the place the route should reach: a named position (4)"
        " or a place x,y, with x,y,h where the heading counts",
    )
    parser.add_argument("--title", default=None, help="title above the map (default: map name)")
    parser.add_argument(
        "-o",
        "--output",
        required=True,
        metavar="OUT.svg",
        help="SVG file to write (replaced atomically)",
    )


def read_trace_file(path: str) -> list[tuple[str, str]]:
    """(where, text) for each route line of ``path``; MarcoError if it cannot be read."""
    # size-capped (io/limits.py): a trace costs about a hundred times its size to draw
    lines = read_text(path, "trace").splitlines()
    found = [
        (f"{path}:{n}", line)
        for n, line in enumerate(lines, 1)
        if line.strip() and not line.lstrip().startswith("#")
    ]
    if not found:
        raise MarcoError(f"{path}: no routes in the file")
    return found


def io_paths(args):
    """What the guard compares (marco_asp/io/guard.py): the outputs and every input."""
    inputs = paths.map_input(args.map) + paths.files("trace file", args.trace_file)
    return paths.outputs(args, "output"), inputs


def run(args) -> int:

    sources = [(f"--trace {i}", text) for i, text in enumerate(args.trace, 1)]
    for path in args.trace_file:
        sources += read_trace_file(path)
    traces = []
    per_role: dict[str, int] = {}
    others = 0
    for i, (where, text) in enumerate(sources):
        t = parse_trace(text, where=where)
        t.label = t.label or (f"trace {i + 1}" if len(sources) > 1 else "route")
        role = next((r for r in ("gold", "follower") if t.label.lower().startswith(r)), "")
        if role:  # a role keeps its colour; several of one role differ by dashes
            k = per_role.get(role, 0)
            per_role[role] = k + 1
            t.role, t.color, t.dash = role, ROLE_COLORS[role], DASHES[k % len(DASHES)]
        else:
            t.color = TRACE_PALETTE[others % len(TRACE_PALETTE)]
            others += 1
        traces.append(t)
    m = load_map(args.map)
    target = None
    if args.target:
        head, _, h = (
            args.target.rpartition(",") if args.target.count(",") == 2 else (args.target, "", "")
        )
        target = tuple(m.resolve_place(head))
        if h:
            target += (parse_heading(h),)
    svg = render_svg(m, traces, title=args.title, target=target)  # raises before writing
    write_text_atomic(args.output, svg)
    illegal = illegal_move_lines(m, traces)
    if illegal:
        # a route through a wall is bad input: said in one line (exit 2), and drawn
        # dashed pink in the picture, which is written all the same: it shows where
        more = f", and {len(illegal) - 1} more" if len(illegal) > 1 else ""
        note(f"marco-asp: error: {illegal[0]}{more}; drawn in {args.output}")
        return 2
    # the picture is the result: what is said about it is a note
    note(f"wrote {args.output}: map {m.name}, {len(traces)} route(s)")
    return 0
