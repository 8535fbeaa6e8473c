"""The follower options of the command line: one option group, shared by ``follow``,
``evaluate`` and ``ablate``, and the one place that turns it into a
:class:`~marco_asp.followers.config.FollowerConfig`; and the options of a run over
corpus files (``--maps``, ``--jobs``, ``--cluster``, ``--limit``), written once for the
commands that take them.

An option left out stays unset (argparse's default None), so that the config's own
default applies and an evaluation report lists only the options that were given.
"""

from __future__ import annotations

import argparse

from ..followers.config import MODES, FollowerConfig
from ..language.frontend import FRONT_ENDS
from ..solving.planner import DEFAULT_TIME_LIMIT
from .inputs import count

#: the arguments of the group that become options of the config, by argparse dest
CONFIG_OPTIONS = (
    "variant",
    "without",
    "rules",
    "mode",
    "time_limit",
    "clingo_args",
    "front_end",
    "crf_model",
)


def add_follower_options(
    parser: argparse.ArgumentParser, *, variant: bool = True, cache: bool = True
) -> None:
    """The follower option group: rule modules (``--variant`` and ``--without`` unless
    ``variant`` is False: ablate runs its own variants), ``--rules``, ``--mode``,
    ``--time-limit``, ``--clingo-arg``, ``--no-cache`` (unless ``cache`` is False: follow
    never caches) and the front end (``--front-end``, ``--crf-model``)."""
    group = parser.add_argument_group("follower options")
    if variant:
        group.add_argument(
            "--variant",
            metavar="NAME",
            help="named set of rule modules (asp/variants.yaml; default full)",
        )
        group.add_argument(
            "--without",
            action="append",
            metavar="MODULE",
            help="leave a rule module out (repeatable)",
        )
    group.add_argument("--rules", metavar="DIR", help="folder of (edited) rule modules")
    group.add_argument(
        "--mode",
        choices=MODES,
        help="planning mode: joint (a whole text at once, the default) or"
        " stepwise (sentence by sentence)",
    )
    group.add_argument(
        "--time-limit",
        type=float,
        metavar="SECONDS",
        dest="time_limit",
        help="time limit for grounding and solving a text (the start headings tried"
        " when it is unknown share it)"
        f" (default {DEFAULT_TIME_LIMIT:g})",
    )
    group.add_argument(
        "--clingo-arg",
        action="append",
        metavar="ARG",
        dest="clingo_args",
        help="an option passed to clingo, in place of the planner's own of that name,"
        " e.g. --clingo-arg=--opt-strategy=bb (repeatable)",
    )
    if cache:
        group.add_argument(
            "--no-cache",
            action="store_true",
            dest="no_cache",
            help="recompute every run (ignore and do not fill the result cache)",
        )
    group.add_argument(
        "--front-end",
        choices=FRONT_ENDS,
        dest="front_end",
        help="how the text is read: the rule grammar (default), the CRF"
        " tagger or the tagging rule baseline (docs/crf.md)",
    )
    group.add_argument(
        "--crf-model",
        metavar="PATH",
        dest="crf_model",
        help="model file for --front-end crf (marco-asp train-crf)",
    )


def follower_config(args: argparse.Namespace, **fixed) -> FollowerConfig:
    """The FollowerConfig of the options given on the command line (absent ones left
    unset), with ``fixed`` options on top (follow: ``cache=False``)."""
    given = {key: getattr(args, key, None) for key in CONFIG_OPTIONS}
    if getattr(args, "no_cache", False):
        given["cache"] = False
    return FollowerConfig.from_options(given, **fixed)


# -- the options of a run over corpus files ------------------------------------------


def add_maps_option(parser: argparse.ArgumentParser) -> None:
    """``--maps DIR``, the folder the corpus files' maps are read from (required)."""
    parser.add_argument(
        "--maps",
        required=True,
        metavar="DIR",
        help="folder with the maps (map-grid.xml, map-l.xml, ...)",
    )


def add_jobs_option(
    parser: argparse.ArgumentParser,
    help: str = "parallel worker processes (default: number of cores)",
) -> None:
    """``--jobs N`` (capped by the CPUs, and refused below 1, by cli/app.py)."""
    parser.add_argument("--jobs", type=int, default=None, metavar="N", help=help)


def add_cluster_option(parser: argparse.ArgumentParser) -> None:
    """``--cluster ADDRESS``: a Dask scheduler instead of the local pool."""
    parser.add_argument(
        "--cluster",
        metavar="ADDRESS",
        help="run on a Dask scheduler (tcp://HOST:PORT) instead of local processes;"
        " local:N starts N workers on this machine (extra [cluster])",
    )


def add_limit_option(parser: argparse.ArgumentParser) -> None:
    """``--limit N``: the first N instructions of each file."""
    parser.add_argument(
        "--limit",
        type=count,
        default=None,
        metavar="N",
        help="only the first N instructions of each file (quick runs)",
    )
