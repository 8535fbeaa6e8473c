"""``marco-asp compare BASE.json NEW.json``: what a change won and lost, instruction by
instruction, with the paired test that ``ablate`` uses."""

from __future__ import annotations

from ...experiments.compare import compare_reports, format_markdown, format_text, write_html
from ...experiments.pages import load_run
from ...io.atomic import write_json, write_text
from .. import paths
from ..inputs import count
from ..outputs import note, result_stream


def add_arguments(parser) -> None:
    parser.add_argument(
        "base",
        metavar="BASE.json",
        help="evaluation report of the baseline"
        " (evaluate --json, or ablate --save-runs DIR/VARIANT.json)",
    )
    parser.add_argument("new", metavar="NEW.json", help="evaluation report of the change")
    parser.add_argument("--markdown", metavar="PATH", help="write the comparison as Markdown")
    parser.add_argument("--json", metavar="PATH", help="write the comparison as JSON")
    parser.add_argument(
        "--html",
        metavar="DIR",
        help="write DIR/index.html: the won and lost"
        " instructions, base and new plans side by side on the map",
    )
    parser.add_argument(
        "--maps",
        metavar="DIR",
        help="maps for --html (default: the runs', which their JSON records;"
        " else beside their corpus files, else ../shared/corpus/sail/maps)",
    )
    parser.add_argument(
        "--shown",
        type=count,
        default=20,
        metavar="N",
        help="won/lost instructions listed on the terminal (default 20)",
    )


def io_paths(args):
    """What the guard compares (marco_asp/io/guard.py): the outputs and every input."""
    inputs = paths.files("report", [args.base, args.new]) + paths.folder("map", args.maps)
    return paths.outputs(args, "json", "markdown", folders={"html": ["index.html"]}), inputs


def run(args) -> int:
    # the comparison is the result, unless stdout carries the JSON (or the Markdown)
    out = result_stream(json=args.json, markdown=args.markdown)
    base, new = load_run(args.base), load_run(args.new)
    result = compare_reports(base, new, args.base, args.new)
    print(format_text(result, shown=max(0, args.shown)), end="", file=out)
    if args.json:
        write_json(args.json, result)
    if args.markdown:
        write_text(args.markdown, format_markdown(result))
    if args.html:
        note(f"wrote {write_html(result, base, new, args.html, args.maps)}")
    return 0
