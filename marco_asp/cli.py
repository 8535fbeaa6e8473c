"""The ``marco-asp`` command line: one subcommand per module in :mod:`marco_asp.commands`.

Each command module defines ``HELP`` (one line), ``add_arguments(parser)`` and
``run(args) -> int``.  Heavy imports (clingo, nltk) belong inside ``run`` so that
``--help`` stays instant.  A :class:`~marco_asp.errors.MarcoError` becomes one line on
stderr and exit status 2; nothing else is caught, so real bugs still show a traceback.
"""

from __future__ import annotations

import argparse
import importlib
import sys

from .errors import MarcoError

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
}


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="marco-asp",
        description="Follow route instructions with an answer-set planner (MARCO rebuilt).",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name, module_name in COMMANDS.items():
        try:
            module = importlib.import_module(f"marco_asp.commands.{module_name}")
        except ModuleNotFoundError as exc:
            if exc.name != f"marco_asp.commands.{module_name}":
                raise
            continue  # command not built yet
        p = sub.add_parser(name, help=module.HELP, description=module.HELP)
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
