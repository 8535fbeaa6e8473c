"""``marco-asp evaluate``: score a follower on corpus files by the standard protocol."""

from __future__ import annotations

HELP = "score a follower on corpus files (SAIL .xml, Oracle .ccgsettrc) by the standard protocol"


def add_arguments(parser) -> None:
    parser.add_argument("files", nargs="+", metavar="FILE",
                        help="corpus files (.xml, .ccgsettrc; '-' reads one from stdin)")
    parser.add_argument("--maps", required=True, metavar="DIR",
                        help="folder with the maps (map-grid.xml, map-l.xml, ...)")
    parser.add_argument("--follower", default="asp", metavar="NAME",
                        help="asp, stay or gold (default: asp)")
    parser.add_argument("--jobs", type=int, default=None, metavar="N",
                        help="parallel worker processes (default: number of cores)")
    parser.add_argument("--cluster", metavar="ADDRESS",
                        help="run on a Dask scheduler (tcp://HOST:PORT) instead of local processes;"
                             " local:N starts N workers on this machine (extra [cluster])")
    parser.add_argument("--json", metavar="PATH",
                        help="write the full report as JSON ('-' for stdout)")
    parser.add_argument("--markdown", metavar="PATH", help="write the tables as Markdown")
    parser.add_argument("--limit", type=int, default=None, metavar="N",
                        help="only the first N instructions of each file (quick runs)")
    follower = parser.add_argument_group("follower options (passed on to the follower)")
    follower.add_argument("--variant", metavar="NAME", help="named set of rule modules")
    follower.add_argument("--without", action="append", metavar="MODULE",
                          help="leave a rule module out (repeatable)")
    follower.add_argument("--rules", metavar="DIR", help="folder of (edited) rule modules")
    follower.add_argument("--mode", choices=("joint", "stepwise"), help="planning mode")
    follower.add_argument("--time-limit", type=float, metavar="SECONDS", dest="time_limit",
                          help="time limit per run")
    follower.add_argument("--clingo-arg", action="append", metavar="ARG", dest="clingo_args",
                          help="an option passed to clingo (repeatable)")
    follower.add_argument("--no-cache", action="store_true", dest="no_cache",
                          help="recompute every run (ignore and do not fill the result cache)")
    add_front_end_arguments(follower)


def add_front_end_arguments(parser) -> None:
    """--front-end and --crf-model (shared by follow, evaluate and ablate)."""
    parser.add_argument("--front-end", choices=("grammar", "crf", "baseline"), dest="front_end",
                        help="how the text is read: the rule grammar (default), the CRF"
                             " tagger or the tagging rule baseline (docs/crf.md)")
    parser.add_argument("--crf-model", metavar="PATH", dest="crf_model",
                        help="model file for --front-end crf (marco-asp train-crf)")


def follower_options(args) -> dict:
    """The follower options given on the command line (absent ones left out)."""
    options = {}
    for key in ("variant", "without", "rules", "mode", "time_limit", "clingo_args",
                "front_end", "crf_model"):
        value = getattr(args, key, None)
        if value not in (None, [], ""):
            options[key] = value
    if getattr(args, "no_cache", False):
        options["cache"] = False
    return options


def run(args) -> int:
    import sys
    from pathlib import Path

    from ..errors import MarcoError
    from ..experiments.evaluation import evaluate_files, report_json
    from ..experiments.tables import format_markdown, format_tables
    from ._input import corpus_paths, scratch_folder
    from ._output import write_text_atomic

    if not Path(args.maps).is_dir():
        raise MarcoError(f"--maps {args.maps}: no such folder")
    if args.jobs is not None and args.jobs < 1:
        raise MarcoError(f"--jobs must be at least 1, not {args.jobs}")
    from ..io.atomic import check_output
    from ..io.limits import check_time_limit

    check_time_limit(args.time_limit)
    # outputs are checked before the (possibly long) run, not after it
    check_output(args.json, "--json", inputs=args.files)
    check_output(args.markdown, "--markdown", inputs=args.files)
    options = follower_options(args)
    if args.follower == "asp":
        from ..solving.rules import module_files
        from .follow import announce_user_modules

        announce_user_modules(module_files(options.get("variant") or "full",
                                           tuple(options.get("without") or ()), args.rules),
                              args.rules)
    with scratch_folder() as scratch:
        report = evaluate_files(corpus_paths(args.files, scratch), args.maps,
                                follower=args.follower, config=options, jobs=args.jobs,
                                limit=args.limit, cluster=args.cluster)
    # the tables are the result, unless stdout carries the JSON
    print(format_tables(report), file=sys.stderr if "-" in (args.json, args.markdown) else sys.stdout)
    if args.json:
        write_text_atomic(args.json, report_json(report))
    if args.markdown:
        write_text_atomic(args.markdown, format_markdown(report))
    if report["crashed"]:  # the results are written, but something went wrong
        from ..experiments.tables import crash_note

        print(crash_note(report["crashed"]), file=sys.stderr)
        return 3
    return 0
