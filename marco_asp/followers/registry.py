"""The followers by name: ``stay`` (does nothing), ``gold`` (replays the gold path) and
``asp`` (this project's), and :func:`get_follower`, which builds one.

A follower's module is imported only when the follower is asked for, so that the ASP
follower's heavy imports (clingo, nltk) stay out of the others' runs; a test or a user
registers another follower by adding its "module:Class" to :data:`FOLLOWERS`.
"""

from __future__ import annotations

import importlib

from ..errors import MarcoError
from .config import FollowerConfig
from .interface import TaskFollower

FOLLOWER_NAMES = ("stay", "gold", "asp")

#: name -> "module:Class" of every follower
FOLLOWERS = {
    "stay": "marco_asp.followers.basic:StayFollower",
    "gold": "marco_asp.followers.basic:GoldFollower",
    "asp": "marco_asp.followers.asp:AspFollower",
}


def get_follower(name: str, config: FollowerConfig | None = None, **options) -> TaskFollower:
    """The follower ``name`` with ``config`` (or with options by name; unknown ones are
    ignored, as one command line serves every follower)."""
    target = FOLLOWERS.get(name)
    if target is None:
        raise MarcoError(f"unknown follower '{name}' (known: {', '.join(FOLLOWER_NAMES)})")
    module_name, class_name = target.split(":")
    try:
        module = importlib.import_module(module_name)
    except ModuleNotFoundError as exc:
        if exc.name != module_name:
            raise  # a real missing dependency inside the module: show it
        raise MarcoError(f"follower '{name}' is not available") from None
    cls = getattr(module, class_name, None)
    if cls is None:
        raise MarcoError(f"follower '{name}' is not available ({module_name} has no {class_name})")
    return cls(config, **options)
