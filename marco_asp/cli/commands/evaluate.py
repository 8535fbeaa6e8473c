"""``marco-asp evaluate``: score a follower on corpus files by the standard protocol."""

from __future__ import annotations

import sys

from ...experiments.evaluation import evaluate_files, report_json
from ...experiments.tables import crash_note, format_markdown, format_tables
from ...io.limits import require_folder
from .. import paths
from ..inputs import corpus_paths, scratch_folder
from ..options import (
    add_cluster_option,
    add_follower_options,
    add_jobs_option,
    add_limit_option,
    add_maps_option,
    follower_config,
)
from ..outputs import (
    announce_user_modules,
    nothing_to_evaluate,
    result_stream,
    write_text_atomic,
)


def add_arguments(parser) -> None:
    parser.add_argument(
        "files",
        nargs="+",
        metavar="FILE",
        help="corpus files (.xml, .ccgsettrc; '-' reads one from stdin)",
    )
    add_maps_option(parser)
    parser.add_argument(
        "--follower", default="asp", metavar="NAME", help="asp, stay or gold (default: asp)"
    )
    add_jobs_option(parser)
    add_cluster_option(parser)
    parser.add_argument(
        "--json", metavar="PATH", help="write the full report as JSON ('-' for stdout)"
    )
    parser.add_argument("--markdown", metavar="PATH", help="write the tables as Markdown")
    add_limit_option(parser)
    add_follower_options(parser)


def io_paths(args):
    """What the guard compares (marco_asp/io/guard.py): the outputs and every input."""
    inputs = paths.files("corpus file", args.files) + paths.folder("map", args.maps)
    return paths.outputs(args, "json", "markdown"), inputs + paths.rule_inputs(args)


def run(args) -> int:
    require_folder(args.maps, "--maps")
    config = follower_config(args)
    # the tables are the result, unless stdout carries the JSON (or the Markdown)
    out = result_stream(json=args.json, markdown=args.markdown)
    if nothing_to_evaluate(args.limit):
        return 1
    if args.follower == "asp":
        announce_user_modules(config.rule_files(), args.rules)
    with scratch_folder() as scratch:
        report = evaluate_files(
            corpus_paths(args.files, scratch),
            args.maps,
            follower=args.follower,
            config=config,
            jobs=args.jobs,
            limit=args.limit,
            cluster=args.cluster,
        )
    print(format_tables(report), file=out)
    if args.json:
        write_text_atomic(args.json, report_json(report))
    if args.markdown:
        write_text_atomic(args.markdown, format_markdown(report))
    if report["crashed"]:  # the results are written, but something went wrong
        print(crash_note(report["crashed"]), file=sys.stderr)
        return 3
    return 0
