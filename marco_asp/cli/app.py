"""The ``marco-asp`` command line: one subcommand per module in :mod:`marco_asp.cli.commands`.

Each command module defines ``add_arguments(parser)`` and ``run(args) -> int`` (and may
define ``EPILOG``); its one line of help is in :data:`COMMANDS`, and the module is
imported only when its command runs, so that ``--help`` stays quick.  A :class:`~marco_asp.errors.MarcoError` becomes one line on
stderr and exit status 2; runs that crashed in evaluate or ablate 3; Ctrl-C is 130, ``kill`` 143, a closed standard output 141;
nothing else is caught, so real bugs still show a traceback.

Conventions every command keeps: results on stdout, notes, warnings and progress on
stderr; ``-`` for an input reads stdin and ``--json -`` writes the JSON to stdout;
exit status as in :data:`EXIT_CODES`.
"""

from __future__ import annotations

import argparse
import importlib
import signal
import sys
import threading
from collections.abc import Iterable

from ..errors import MarcoError, one_line
from ..io.atomic import flush_stdout, guard_stdout, stdout_lost, stdout_open
from ..io.guard import guard_outputs
from ..io.limits import cap_jobs
from ..package import __version__
from .allocator import use_fast_allocator

#: what the exit status means (printed at the end of every --help)
EXIT_CODES = """exit status:
  0  done: a plan was found and carried out (follow), the command's output is written
  1  nothing to follow (an empty text, no steps; evaluate, ablate: --limit 0), or no plan
  2  bad input: an unreadable or malformed file, option or value (one line on stderr;
     render: a route through a wall, drawn in the picture all the same)
  3  some runs crashed (evaluate, ablate): the follower failed with an error; the
     results are written and count them as failures
  130 interrupted (Ctrl-C); 143 terminated (kill); 141 standard output was closed"""

#: command -> (its module under marco_asp.cli.commands, one line of help), in the order
#: of --help.  A command's module (with the stages it runs: clingo, nltk) is imported
#: only when that command runs, so that ``marco-asp --help`` stays quick.
COMMANDS = {
    "follow": (
        "follow",
        "follow a route instruction on a map: print the plan, the final pose and the goal",
    ),
    "evaluate": (
        "evaluate",
        "score a follower on corpus files (SAIL .xml, Oracle .ccgsettrc) by the standard protocol",
    ),
    "ablate": (
        "ablate",
        "run rule-module variants over corpus files: success by rating bin, paired test vs full",
    ),
    "compare": (
        "compare",
        "compare two evaluation runs instruction by instruction: won/lost, paired exact test",
    ),
    "report": (
        "report",
        "write DIR/index.html listing the failed runs of an evaluation JSON report",
    ),
    "parse": (
        "parse",
        "show the tokens, frames, steps and facts the language front end makes of TEXT",
    ),
    "coverage": (
        "coverage",
        "run the language front end over corpus files and report its coverage",
    ),
    "view": ("view", "print what the follower sees from a pose (MARCO's perception model)"),
    "render": ("render", "draw a map (and routes on it) as an SVG picture"),
    "import-map": ("import_map", "convert a SAIL XML map to the project's YAML map format"),
    "train-crf": (
        "train_crf",
        "train the CRF action tagger on SingleSentence files (labels derived from gold paths)",
    ),
    "compare-front-ends": (
        "compare_front_ends",
        "train the CRF on one development map, test"
        " on the other (both ways), and table it"
        " against the rule grammar and the rule"
        " baseline",
    ),
    "serve": (
        "serve",
        "serve a local web page: follow an instruction on a drawn map, switch modules off, compare",
    ),
}

#: commands that ground and solve many programs (many texts, or a long text's chain of
#: windows): started from the command line, they re-execute themselves once with a
#: faster allocator (marco_asp/cli/allocator.py).  For follow this halves a 10,000-word
#: text (46.4 s -> 23.6 s, scripts/bench_long.py) and costs one exec for a short one.
BATCH_COMMANDS = ("follow", "evaluate", "ablate", "compare-front-ends")


def build_parser(commands: Iterable[str] | None = None) -> argparse.ArgumentParser:
    """The command line's parser.  Every command is listed; the arguments are added of
    ``commands`` only (None: of every command), whose modules are imported for it."""
    parser = argparse.ArgumentParser(
        prog="marco-asp",
        description="Follow route instructions with an answer-set planner (MARCO rebuilt).",
        epilog=EXIT_CODES,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("--version", action="version", version=f"marco-asp {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    wanted = set(COMMANDS if commands is None else commands)
    for name, (module_name, help_line) in COMMANDS.items():
        p = sub.add_parser(
            name,
            help=help_line,
            description=help_line,
            epilog=EXIT_CODES,
            formatter_class=argparse.RawDescriptionHelpFormatter,
        )
        if name not in wanted:
            continue
        module = importlib.import_module(f"{__package__}.commands.{module_name}")
        epilog = getattr(module, "EPILOG", "")
        p.epilog = (epilog + "\n\n" if epilog else "") + EXIT_CODES
        module.add_arguments(p)
        p.set_defaults(_run=module.run, _io_paths=module.io_paths)
    return parser


def command_of(argv: list[str]) -> str | None:
    """The command named on the command line ``argv`` (its first word that is not an
    option: the top level has only --help and --version), if any."""
    return next((a for a in argv if not a.startswith("-")), None)


def main(argv: list[str] | None = None) -> int:
    if not stdout_open():
        print(
            "marco-asp: error: standard output is closed; give it a file or /dev/null",
            file=sys.stderr,
        )
        return 2
    words = sys.argv[1:] if argv is None else argv
    command = command_of(words)
    if argv is None and command in BATCH_COMMANDS and not {"-h", "--help"} & set(words):
        # before the command's module is imported (clingo, nltk), which would be paid
        # twice; returns only where it does nothing
        use_fast_allocator()
    parser = build_parser([command] if command else [])
    args = parser.parse_args(argv)
    if not getattr(args, "_run", None):
        parser.print_help()
        return 2
    saved = sys.stdout
    guard_stdout()  # a closed stdout (`| head`) must not cost the file outputs
    previous = _terminate_as_interrupt()
    try:
        if getattr(args, "jobs", None) is not None:
            args.jobs = cap_jobs(args.jobs)
        # before any work: no output over an input, no two outputs on one path
        guard_outputs(*args._io_paths(args))
        status = int(args._run(args) or 0)
        flush_stdout()  # a full disk behind stdout is said here, in one line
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
        print(
            "marco-asp: standard output was closed: what was printed there is lost", file=sys.stderr
        )
        return 141  # what a shell reports for a writer ended by SIGPIPE
    return status


class Terminated(KeyboardInterrupt):
    """SIGTERM, raised where Ctrl-C would be so that the same clean-up runs."""


def _terminate_as_interrupt():
    """SIGTERM (``kill``) ends the command the way Ctrl-C does, so that ``with Pool``
    blocks terminate their workers instead of orphaning them."""
    if threading.current_thread() is not threading.main_thread():
        return None

    def handler(signum, frame):
        raise Terminated

    try:
        return signal.signal(signal.SIGTERM, handler)
    except (ValueError, OSError):
        return None


def _restore(previous) -> None:
    if previous is not None:
        try:
            signal.signal(signal.SIGTERM, previous)
        except (ValueError, OSError):
            pass


if __name__ == "__main__":
    sys.exit(main())
