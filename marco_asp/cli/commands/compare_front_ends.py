"""``marco-asp compare-front-ends``: the grammar, the CRF and the rule baseline in one table."""

from __future__ import annotations

import json
import sys

from ...errors import MarcoError
from ...experiments.front_ends import compare, format_markdown, format_text
from ...io.atomic import write_text
from ...io.limits import check_time_limit
from .. import paths
from ..options import add_jobs_option, add_limit_option
from ..outputs import result_stream


def add_arguments(parser) -> None:
    parser.add_argument("corpus", metavar="CORPUS", help="the corpus folder (with sail/)")
    add_jobs_option(parser)
    add_limit_option(parser)
    parser.add_argument(
        "--paragraph-limit",
        type=int,
        default=None,
        metavar="N",
        dest="paragraph_limit",
        help="only the first N paragraphs of each map (for every front end)",
    )
    parser.add_argument(
        "--ablation-limit",
        default=None,
        metavar="N[,M]",
        dest="ablation_limit",
        help="the explicit-only runs take only the first N single sentences"
        " (and M paragraphs, default N) of each file; inference's gain"
        " is measured on those items",
    )
    parser.add_argument(
        "--reuse-only",
        action="store_true",
        dest="reuse_only",
        help="table only what --store already holds; run nothing new",
    )
    parser.add_argument(
        "--store",
        metavar="DIR",
        help="keep the models, the consistent-label sets and every evaluation"
        " report in DIR, and reuse what is already there (a report when"
        " its options match; delete DIR after changing the code)",
    )
    parser.add_argument(
        "--without-ablation",
        action="store_true",
        dest="without_ablation",
        help="full rules only: leave out the explicit-only runs (the '+inference' figures)",
    )
    parser.add_argument(
        "--time-limit",
        type=float,
        default=None,
        metavar="SECONDS",
        dest="time_limit",
        help="per run, for every front end (default: the follower's); a"
        " wall-clock limit, so a loaded machine stops more runs",
    )
    parser.add_argument("--json", metavar="PATH", help="write the table's figures as JSON")
    parser.add_argument("--markdown", metavar="PATH", help="write the table as Markdown")


def io_paths(args):
    """What the guard compares (marco_asp/io/guard.py): the outputs and every input (the
    corpus folder's files; --store is read and written by design)."""
    return paths.outputs(args, "json", "markdown"), paths.folder(
        "corpus file", args.corpus, recursive=True
    )


def run(args) -> int:
    check_time_limit(args.time_limit)
    # the table is the result, unless stdout carries the JSON (or the Markdown)
    stream = result_stream(json=args.json, markdown=args.markdown)

    def progress(msg: str) -> None:
        print(f"compare-front-ends: {msg}", file=sys.stderr, flush=True)

    variants = ("full",) if args.without_ablation else ("full", "explicit_only")
    ablation = None
    if args.ablation_limit:
        try:
            parts = [int(x) for x in args.ablation_limit.split(",")]
        except ValueError:
            raise MarcoError(f"--ablation-limit {args.ablation_limit}: want N or N,M") from None
        if len(parts) > 2 or min(parts) < 0:
            raise MarcoError(f"--ablation-limit {args.ablation_limit}: want N or N,M (>= 0)")
        ablation = {"single": parts[0], "paragraph": parts[-1]}
    if args.reuse_only and not args.store:
        raise MarcoError("--reuse-only needs --store DIR")
    result = compare(
        args.corpus,
        jobs=args.jobs,
        limit=args.limit,
        store=args.store,
        progress=progress,
        variants=variants,
        paragraph_limit=args.paragraph_limit,
        ablation_limit=ablation,
        reuse_only=args.reuse_only,
        time_limit=args.time_limit,
    )
    print(format_text(result), end="", file=stream)
    if args.json:
        write_text(args.json, json.dumps(result, indent=1) + "\n")
    if args.markdown:
        write_text(args.markdown, format_markdown(result))
    return 0
