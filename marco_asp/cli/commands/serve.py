"""``marco-asp serve``: the web page (marco_asp/web) on a local port."""

from __future__ import annotations

import sys
import threading

from ...io.limits import check_time_limit
from ...solving.planner import DEFAULT_TIME_LIMIT
from ...web.server import create_app, listen

EPILOG = """the page's state is in its URL (map, start, heading, text, variant, without,
mode, compare, b_variant, b_without, b_mode; README "Web page"), e.g.
  http://127.0.0.1:8000/?map=demo&start=1&heading=0&text=Go+down+the+blue+hall&without=infer_turn
Ctrl-C stops the server."""


def add_arguments(parser) -> None:
    parser.add_argument(
        "--host",
        default="127.0.0.1",
        help="address to listen on (default 127.0.0.1: this machine only)",
    )
    parser.add_argument("--port", type=int, default=8000, help="port (default 8000; 0: any free)")
    parser.add_argument(
        "--maps",
        metavar="DIR",
        help="a folder of more maps (map-NAME.xml, NAME.yaml), offered by name",
    )
    parser.add_argument(
        "--rules",
        metavar="DIR",
        help="folder of edited rule modules, as for follow (read again when a file changes)",
    )
    parser.add_argument(
        "--time-limit",
        type=float,
        default=DEFAULT_TIME_LIMIT,
        dest="time_limit",
        metavar="SECONDS",
        help="time limit for grounding and solving a text,"
        f" all start headings together (default {DEFAULT_TIME_LIMIT:g},"
        " as follow)",
    )


def io_paths(args):
    """What the guard compares (marco_asp/io/guard.py): serve writes no file."""
    return [], []


def run(args) -> int:
    check_time_limit(args.time_limit)

    app = create_app(maps_dir=args.maps, rules_dir=args.rules, time_limit=args.time_limit)
    server = listen(app, args.host, args.port)
    print(
        f"marco-asp serve: http://{args.host}:{server.port}/ (Ctrl-C stops it)",
        file=sys.stderr,
        flush=True,
    )
    # served from a thread while this one waits: werkzeug's serve_forever swallows
    # KeyboardInterrupt, and Ctrl-C (130) and kill (143) must end the command as
    # everywhere else (marco_asp/cli/app.py)
    thread = threading.Thread(target=server.serve_forever, name="marco-asp-serve", daemon=True)
    thread.start()
    try:
        while thread.is_alive():
            thread.join(0.5)
    finally:
        server.shutdown()
        server.server_close()
    return 0
