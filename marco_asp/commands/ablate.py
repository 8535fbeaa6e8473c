"""``marco-asp ablate``: the MARCO paper's Table 1 for the rule-module variants."""

from __future__ import annotations

HELP = "run rule-module variants over corpus files: success by rating bin, paired test vs full"


def add_arguments(parser) -> None:
    parser.add_argument("files", nargs="+", metavar="FILE", help="corpus files (.xml, .ccgsettrc)")
    parser.add_argument("--maps", required=True, metavar="DIR",
                        help="folder with the maps (map-grid.xml, map-l.xml, ...)")
    parser.add_argument("--variants", metavar="A,B,...",
                        help="variants to run (default: full, no_implicit_travel, no_implicit_turn,"
                             " explicit_only); '+A,B' runs the defaults plus A and B")
    parser.add_argument("--rules", metavar="DIR", help="folder of (edited) rule modules")
    parser.add_argument("--jobs", type=int, default=None, metavar="N",
                        help="parallel worker processes per variant (default: number of cores)")
    parser.add_argument("--cluster", metavar="ADDRESS",
                        help="run on a Dask scheduler (tcp://HOST:PORT) instead of local processes;"
                             " local:N starts N workers on this machine (extra [cluster])")
    parser.add_argument("--limit", type=int, default=None, metavar="N",
                        help="only the first N instructions of each file (quick runs)")
    parser.add_argument("--json", metavar="PATH", help="write table, significance and summaries")
    parser.add_argument("--markdown", metavar="PATH", help="write the table as Markdown")
    parser.add_argument("--plot", metavar="PATH.png", help="success against rating, per variant")
    parser.add_argument("--save-runs", metavar="DIR", dest="save_runs",
                        help="also write each variant's full evaluation report to DIR/VARIANT.json"
                             " (input for marco-asp report)")
    parser.add_argument("--mode", choices=("joint", "stepwise"), help="planning mode")
    parser.add_argument("--time-limit", type=float, metavar="SECONDS", dest="time_limit",
                        help="time limit per run")
    parser.add_argument("--clingo-arg", action="append", metavar="ARG", dest="clingo_args",
                        help="an option passed to clingo (repeatable)")
    parser.add_argument("--no-cache", action="store_true", dest="no_cache",
                        help="recompute every run (ignore and do not fill the result cache)")
    parser.add_argument("--follower", default="asp", metavar="NAME",
                        help="follower to ablate (default: asp; stay/gold ignore variants)")
    from .evaluate import add_front_end_arguments

    add_front_end_arguments(parser)


def run(args) -> int:
    import sys
    from pathlib import Path

    from ..experiments.ablation import (format_markdown, format_text, known_variants,
        parse_variants, run_ablation)
    from ..io.atomic import write_json, write_text
    from ..errors import MarcoError

    if not Path(args.maps).is_dir():
        raise MarcoError(f"--maps {args.maps}: no such folder")
    for f in args.files:
        if not Path(f).is_file():
            raise MarcoError(f"{f}: no such corpus file")
    if args.rules and not Path(args.rules).is_dir():
        raise MarcoError(f"--rules {args.rules}: no such folder")
    if args.jobs is not None and args.jobs < 1:
        raise MarcoError(f"--jobs must be at least 1, not {args.jobs}")
    if args.plot and not args.plot.lower().endswith(".png"):
        raise MarcoError(f"--plot {args.plot}: want a .png path")
    from ..io.atomic import check_output
    from ..io.limits import check_time_limit

    # check outputs before hours of solving, not after
    for opt in ("json", "markdown", "plot"):
        check_output(getattr(args, opt), f"--{opt}", inputs=args.files)
    check_output(args.save_runs, "--save-runs", folder=True)
    check_time_limit(args.time_limit)
    options: dict = {}
    if args.mode:
        options["mode"] = args.mode
    if args.time_limit:
        options["time_limit"] = args.time_limit
    if args.no_cache:
        options["cache"] = False
    if args.clingo_args:
        options["clingo_args"] = args.clingo_args
    if args.front_end:
        options["front_end"] = args.front_end
    if args.crf_model:
        options["crf_model"] = args.crf_model
    known = known_variants(args.rules) if args.follower == "asp" else None
    variants = parse_variants(args.variants, known)

    def progress(msg: str) -> None:
        print(f"ablate: {msg}", file=sys.stderr, flush=True)

    result = run_ablation(args.files, args.maps, variants, jobs=args.jobs, limit=args.limit,
                          rules=args.rules, follower=args.follower, progress=progress,
                          keep_reports=bool(args.save_runs), config=options, cluster=args.cluster)
    full_reports = result.pop("full_reports", None)
    print(format_text(result["table"]), end="")
    if full_reports:
        for name, report in full_reports.items():
            write_json(Path(args.save_runs) / f"{name}.json", report)
    if args.json:
        write_json(args.json, result)
    if args.markdown:
        write_text(args.markdown, format_markdown(result["table"]))
    if args.plot:
        from ..experiments.plot import plot_ablation

        plot_ablation(result["table"], args.plot)
    if result["crashed"]:  # the results are written, but something went wrong
        from ..experiments.tables import crash_note

        print(crash_note(sum(result["crashed"].values()), "ablate") + ": "
              + ", ".join(f"{name} {n}" for name, n in result["crashed"].items()), file=sys.stderr)
        return 3
    return 0
