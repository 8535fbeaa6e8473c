"""``marco-asp serve``: the web page (marco_asp/web) on a local port."""

from __future__ import annotations

HELP = "serve a local web page: follow an instruction on a drawn map, switch modules off, compare"

EPILOG = """the page's state is in its URL (map, start, heading, text, variant, without,
mode, compare, b_variant, b_without, b_mode; README "Web page"), e.g.
  http://127.0.0.1:8000/?map=demo&start=1&heading=0&text=Go+down+the+blue+hall&without=infer_turn
Ctrl-C stops the server."""


def add_arguments(parser) -> None:
    parser.add_argument("--host", default="127.0.0.1",
                        help="address to listen on (default 127.0.0.1: this machine only)")
    parser.add_argument("--port", type=int, default=8000, help="port (default 8000; 0: any free)")
    parser.add_argument("--maps", metavar="DIR",
                        help="a folder of more maps (map-NAME.xml, NAME.yaml), offered by name")
    parser.add_argument("--rules", metavar="DIR",
                        help="folder of edited rule modules, as for follow (read again when"
                             " a file changes)")
    parser.add_argument("--time-limit", type=float, default=10.0, dest="time_limit",
                        metavar="SECONDS", help="time limit for grounding and solving a text,"
                                                " per start heading (default 10, as follow)")


def run(args) -> int:
    import sys

    from ..errors import MarcoError
    from ..limits import check_time_limit

    check_time_limit(args.time_limit)
    if not 0 <= args.port <= 65535:
        raise MarcoError(f"--port {args.port}: want a port number from 0 to 65535")
    from werkzeug.serving import make_server

    from ..web.server import create_app

    app = create_app(maps_dir=args.maps, rules_dir=args.rules, time_limit=args.time_limit)
    try:
        server = make_server(args.host, args.port, app, threaded=True)
    except OSError as exc:
        raise MarcoError(f"cannot listen on {args.host}:{args.port}: {exc.strerror}") from None
    print(f"marco-asp serve: http://{args.host}:{server.port}/ (Ctrl-C stops it)",
          file=sys.stderr, flush=True)
    try:
        server.serve_forever()
    finally:
        server.server_close()
    return 0
