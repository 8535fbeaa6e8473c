"""``marco-asp ablate``: the MARCO paper's Table 1 for the rule-module variants."""

from __future__ import annotations

import sys
from pathlib import Path

from ...errors import MarcoError
from ...experiments.ablation import (
    format_markdown,
    format_text,
    known_variants,
    parse_variants,
    run_ablation,
)
from ...experiments.plot import plot_ablation
from ...experiments.tables import crash_note
from ...io.atomic import write_json, write_text
from ...io.limits import require_folder
from .. import paths
from ..options import (
    add_cluster_option,
    add_follower_options,
    add_jobs_option,
    add_limit_option,
    add_maps_option,
    follower_config,
)
from ..outputs import nothing_to_evaluate, result_stream


def add_arguments(parser) -> None:
    parser.add_argument("files", nargs="+", metavar="FILE", help="corpus files (.xml, .ccgsettrc)")
    add_maps_option(parser)
    parser.add_argument(
        "--variants",
        metavar="A,B,...",
        help="variants to run (default: full, no_implicit_travel, no_implicit_turn,"
        " explicit_only); '+A,B' runs the defaults plus A and B",
    )
    add_jobs_option(parser, "parallel worker processes per variant (default: number of cores)")
    add_cluster_option(parser)
    add_limit_option(parser)
    parser.add_argument("--json", metavar="PATH", help="write table, significance and summaries")
    parser.add_argument("--markdown", metavar="PATH", help="write the table as Markdown")
    parser.add_argument("--plot", metavar="PATH.png", help="success against rating, per variant")
    parser.add_argument(
        "--save-runs",
        metavar="DIR",
        dest="save_runs",
        help="also write each variant's full evaluation report to DIR/VARIANT.json"
        " (input for marco-asp report)",
    )
    parser.add_argument(
        "--follower",
        default="asp",
        metavar="NAME",
        help="follower to ablate (default: asp; stay/gold ignore variants)",
    )
    # the variants come from --variants, every other follower option from the group
    add_follower_options(parser, variant=False)


def io_paths(args):
    """What the guard compares (marco_asp/io/guard.py): the outputs and every input."""
    inputs = paths.files("corpus file", args.files) + paths.folder("map", args.maps)
    outputs = paths.outputs(args, "json", "markdown", "plot", folders={"save_runs": ["*.json"]})
    return outputs, inputs + paths.rule_inputs(args)


def run(args) -> int:
    require_folder(args.maps, "--maps")
    for f in args.files:
        if not Path(f).is_file():
            raise MarcoError(f"{f}: no such corpus file")
    if args.rules:
        require_folder(args.rules, "--rules")
    if args.plot and not args.plot.lower().endswith(".png"):
        raise MarcoError(f"--plot {args.plot}: want a .png path")
    # the table is the result, unless stdout carries the JSON (or the Markdown)
    out = result_stream(json=args.json, markdown=args.markdown)
    config = follower_config(args)
    known = known_variants(args.rules) if args.follower == "asp" else None
    variants = parse_variants(args.variants, known)
    if nothing_to_evaluate(args.limit):
        return 1

    def progress(msg: str) -> None:
        print(f"ablate: {msg}", file=sys.stderr, flush=True)

    result = run_ablation(
        args.files,
        args.maps,
        variants,
        jobs=args.jobs,
        limit=args.limit,
        rules=args.rules,
        follower=args.follower,
        progress=progress,
        keep_reports=bool(args.save_runs),
        config=config,
        cluster=args.cluster,
    )
    full_reports = result.pop("full_reports", None)
    print(format_text(result["table"]), end="", file=out)
    if full_reports:
        for name, report in full_reports.items():
            write_json(Path(args.save_runs) / f"{name}.json", report)
    if args.json:
        write_json(args.json, result)
    if args.markdown:
        write_text(args.markdown, format_markdown(result["table"]))
    if args.plot:
        plot_ablation(result["table"], args.plot)
    if result["crashed"]:  # the results are written, but something went wrong
        print(
            crash_note(sum(result["crashed"].values()), "ablate")
            + ": "
            + ", ".join(f"{name} {n}" for name, n in result["crashed"].items()),
            file=sys.stderr,
        )
        return 3
    return 0
