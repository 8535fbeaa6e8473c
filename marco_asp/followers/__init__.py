"""The followers: the interface (:mod:`.interface`: a :class:`Task` in, an
:class:`Outcome` out), the ASP follower (:mod:`.asp`), the basic followers
(:mod:`.basic`: stay, gold), the registry (:mod:`.registry`), the configuration they
share (:mod:`.config`) and the result cache (:mod:`.cache`)."""

from .config import FollowerConfig
from .interface import ERROR_KINDS, Outcome, Task, TaskFollower, action_record
from .registry import FOLLOWER_NAMES, FOLLOWERS, get_follower

__all__ = [
    "ERROR_KINDS",
    "FOLLOWERS",
    "FOLLOWER_NAMES",
    "FollowerConfig",
    "Outcome",
    "Task",
    "TaskFollower",
    "action_record",
    "get_follower",
]
