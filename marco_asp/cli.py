"""The ``marco-asp`` command line: one subcommand per module in :mod:`marco_asp.commands`.

Each command module defines ``HELP`` (one line), ``add_arguments(parser)`` and
``run(args) -> int``.  Heavy imports (clingo, nltk) belong inside ``run`` so that
``--help`` stays instant.  A :class:`~marco_asp.errors.MarcoError` becomes one line on
stderr and exit status 2; nothing else is caught, so real bugs still show a traceback.

Conventions every command keeps: results on stdout, notes, warnings and progress on
stderr; ``-`` for an input reads stdin and ``--json -`` writes the JSON to stdout;
exit status as in :data:`EXIT_CODES`.
"""

from __future__ import annotations

import argparse
import importlib
import sys

from . import __version__
from .errors import MarcoError

#: what the exit status means (printed at the end of every --help)
EXIT_CODES = """exit status:
  0  done: a plan was found and carried out (follow), the command's output is written
  1  nothing to follow (an empty text, no steps), or no plan
  2  bad input: an unreadable or malformed file, option or value (one line on stderr)"""

#: Subcommand name -> module under marco_asp.commands (kept in the order of --help).
COMMANDS = {
    "follow": "follow",
    "evaluate": "evaluate",
    "ablate": "ablate",
    "report": "report",
    "parse": "parse",
    "coverage": "coverage",
    "view": "view",
    "render": "render",
    "import-map": "import_map",
    "train-crf": "train_crf",
}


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
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "_run", None):
        parser.print_help()
        return 2
    try:
        return int(args._run(args) or 0)
    except MarcoError as exc:
        print(f"marco-asp: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("marco-asp: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return 0


if __name__ == "__main__":
    sys.exit(main())
