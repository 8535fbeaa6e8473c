"""``marco-asp render --map M [--trace POSES] [--trace-file FILE] -o out.svg``: a route picture."""

from __future__ import annotations

HELP = "draw a map (and routes on it) as an SVG picture"


def add_arguments(parser) -> None:
    parser.add_argument("--map", required=True, metavar="M",
                        help="map file: project .yaml or SAIL .xml")
    parser.add_argument("--trace", action="append", default=[], metavar="POSES",
                        help="a route 'x,y,h;x,y,h;...' (heading optional, -1 = unknown),"
                             " or SAIL's '[(x, y, h), ...]'; 'LABEL: ...' names it; repeatable")
    parser.add_argument("--trace-file", action="append", default=[], metavar="FILE",
                        help="a file with one route per line in the --trace syntax"
                             " (blank lines and # comments ignored); repeatable")
    parser.add_argument("--title", default=None, help="title above the map (default: map name)")
    parser.add_argument("-o", "--output", required=True, metavar="OUT.svg",
                        help="SVG file to write (replaced atomically)")


def read_trace_file(path: str) -> list[tuple[str, str]]:
    """(where, text) for each route line of ``path``; MarcoError if it cannot be read."""
    from ..errors import MarcoError

    try:
        with open(path, encoding="utf-8") as fh:
            lines = fh.read().splitlines()
    except OSError as exc:
        raise MarcoError(f"{path}: cannot read: {exc.strerror}") from None
    except UnicodeDecodeError:
        raise MarcoError(f"{path}: not a UTF-8 text file") from None
    found = [(f"{path}:{n}", line) for n, line in enumerate(lines, 1)
             if line.strip() and not line.lstrip().startswith("#")]
    if not found:
        raise MarcoError(f"{path}: no routes in the file")
    return found


def run(args) -> int:
    from ..atomic import check_output
    from ..maps import load_map
    from ..render import TRACE_PALETTE, parse_trace, render_svg
    from ._output import write_text_atomic

    check_output(args.output, "-o", inputs=[args.map, *args.trace_file])

    sources = [(f"--trace {i}", text) for i, text in enumerate(args.trace, 1)]
    for path in args.trace_file:
        sources += read_trace_file(path)
    traces = []
    for i, (where, text) in enumerate(sources):
        t = parse_trace(text, where=where, color=TRACE_PALETTE[i % len(TRACE_PALETTE)])
        t.label = t.label or (f"trace {i + 1}" if len(sources) > 1 else "route")
        traces.append(t)
    m = load_map(args.map)
    svg = render_svg(m, traces, title=args.title)  # raises before anything is written
    write_text_atomic(args.output, svg)
    import sys

    from ..atomic import is_stdout

    # with -o - the picture itself is on stdout: the summary goes to stderr
    print(f"{args.output}: map {m.name}, {len(traces)} route(s)",
          file=sys.stderr if is_stdout(args.output) else sys.stdout)
    return 0
