"""marco-asp: route instructions -> logic facts -> answer-set plans -> simulated walks.

The Python API (:mod:`marco_asp.api`): ``marco_asp.follow(text, map, start)`` follows a
route instruction in one call, ``marco_asp.Follower(map)`` follows many on one map,
``marco_asp.load_map`` reads a map; each returns or takes the types named in
:data:`__all__`.  The version and the data folders come from :mod:`marco_asp.package`.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

from .package import ASP_DIR, LEXICON_DIR, MAPS_DIR, PACKAGE_DIR, PROJECT_ROOT, __version__

if TYPE_CHECKING:
    from .api import Follower, FollowerConfig, Map, Outcome, Pose, follow, load_map

#: the names of the Python API, imported from marco_asp.api on first use
API = ("Follower", "FollowerConfig", "Map", "Outcome", "Pose", "follow", "load_map")

__all__ = [
    "ASP_DIR",
    "LEXICON_DIR",
    "MAPS_DIR",
    "PACKAGE_DIR",
    "PROJECT_ROOT",
    "__version__",
    "Follower",
    "FollowerConfig",
    "Map",
    "Outcome",
    "Pose",
    "follow",
    "load_map",
]


def __getattr__(name: str):
    # the API on first use, not on "import marco_asp": it loads the stages (clingo, nltk),
    # which the command line's --help and the package's data folders do without
    if name in API:
        return getattr(importlib.import_module(f"{__name__}.api"), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(API))
