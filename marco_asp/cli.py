"""The ``marco-asp`` command line: one subcommand per module in :mod:`marco_asp.commands`.

Each command module defines ``HELP`` (one line), ``add_arguments(parser)`` and
``run(args) -> int``.  Heavy imports (clingo, nltk) belong inside ``run`` so that
``--help`` stays instant.  A :class:`~marco_asp.errors.MarcoError` becomes one line on
stderr and exit status 2; runs that crashed in evaluate or ablate 3; Ctrl-C is 130, ``kill`` 143, a closed standard output 141;
nothing else is caught, so real bugs still show a traceback.

Conventions every command keeps: results on stdout, notes, warnings and progress on
stderr; ``-`` for an input reads stdin and ``--json -`` writes the JSON to stdout;
exit status as in :data:`EXIT_CODES`.
"""

from __future__ import annotations

import argparse
import importlib
import sys

from .package import __version__
from .errors import MarcoError, one_line

#: what the exit status means (printed at the end of every --help)
EXIT_CODES = """exit status:
  0  done: a plan was found and carried out (follow), the command's output is written
  1  nothing to follow (an empty text, no steps), or no plan
  2  bad input: an unreadable or malformed file, option or value (one line on stderr)
  3  some runs crashed (evaluate, ablate): the follower failed with an error; the
     results are written and count them as failures
  130 interrupted (Ctrl-C); 143 terminated (kill); 141 standard output was closed"""

#: Subcommand name -> module under marco_asp.commands (kept in the order of --help).
COMMANDS = {
    "follow": "follow",
    "evaluate": "evaluate",
    "ablate": "ablate",
    "compare": "compare",
    "report": "report",
    "parse": "parse",
    "coverage": "coverage",
    "view": "view",
    "render": "render",
    "import-map": "import_map",
    "train-crf": "train_crf",
    "compare-front-ends": "compare_front_ends",
}

#: commands that ground and solve many programs (many texts, or a long text's chain of
#: windows): started from the command line, they re-execute themselves once with a
#: faster allocator (marco_asp/allocator.py).  For follow this halves a 10,000-word
#: text (46.4 s -> 23.6 s, scripts/bench_long.py) and costs one exec for a short one.
BATCH_COMMANDS = ("follow", "evaluate", "ablate", "compare-front-ends")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="marco-asp",
        description="Follow route instructions with an answer-set planner (MARCO rebuilt).",
        epilog=EXIT_CODES, formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("--version", action="version", version=f"marco-asp {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name, module_name in COMMANDS.items():
        try:
            module = importlib.import_module(f"marco_asp.commands.{module_name}")
        except ModuleNotFoundError as exc:
            if exc.name != f"marco_asp.commands.{module_name}":
                raise
            continue  # command not built yet
        epilog = getattr(module, "EPILOG", "")
        p = sub.add_parser(name, help=module.HELP, description=module.HELP,
                           epilog=(epilog + "\n\n" if epilog else "") + EXIT_CODES,
                           formatter_class=argparse.RawDescriptionHelpFormatter)
        module.add_arguments(p)
        p.set_defaults(_run=module.run)
    return parser


def main(argv: list[str] | None = None) -> int:
    from .io.atomic import guard_stdout, stdout_lost

    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "_run", None):
        parser.print_help()
        return 2
    if argv is None and args.command in BATCH_COMMANDS:
        from .allocator import use_fast_allocator

        use_fast_allocator()  # returns only where it does nothing
    saved = sys.stdout
    guard_stdout()  # a closed stdout (`| head`) must not cost the file outputs
    previous = _terminate_as_interrupt()
    try:
        status = int(args._run(args) or 0)
    except MarcoError as exc:
        print(f"marco-asp: error: {one_line(str(exc))}", file=sys.stderr)
        status = 2
    except Terminated:
        print("marco-asp: terminated", file=sys.stderr)
        status = 143
    except KeyboardInterrupt:
        print("marco-asp: interrupted", file=sys.stderr)
        status = 130
    except RecursionError:
        print("marco-asp: error: input nested too deeply", file=sys.stderr)
        status = 2
    finally:
        sys.stdout = saved
        _restore(previous)
    if stdout_lost():
        print("marco-asp: standard output was closed: what was printed there is lost",
              file=sys.stderr)
        return 141  # what a shell reports for a writer ended by SIGPIPE
    return status


class Terminated(KeyboardInterrupt):
    """SIGTERM, raised where Ctrl-C would be so that the same clean-up runs."""


def _terminate_as_interrupt():
    """SIGTERM (``kill``) ends the command the way Ctrl-C does, so that ``with Pool``
    blocks terminate their workers instead of orphaning them."""
    import signal
    import threading

    if threading.current_thread() is not threading.main_thread():
        return None

    def handler(signum, frame):
        raise Terminated

    try:
        return signal.signal(signal.SIGTERM, handler)
    except (ValueError, OSError):
        return None


def _restore(previous) -> None:
    import signal

    if previous is not None:
        try:
            signal.signal(signal.SIGTERM, previous)
        except (ValueError, OSError):
            pass


if __name__ == "__main__":
    sys.exit(main())
