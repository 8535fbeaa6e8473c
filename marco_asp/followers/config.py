"""How a follower is configured: one typed object, built once and handed down.

A :class:`FollowerConfig` says which rule modules a follower plans with (variant,
modules left out, a folder of edited modules), how it plans (mode, time limit, clingo's
options), how it reads (front end, CRF model), and whether results are cached and
one-sentence texts batched.  The command line builds it from one shared option group
(:mod:`marco_asp.cli.options`), the Python API from keyword arguments; workers, the
Dask cluster and the ablation receive it as it is (it pickles).

It owns what follows from it: the rule files (:meth:`FollowerConfig.rule_files`), the
provenance record a run's JSON carries (:meth:`FollowerConfig.provenance`: the package
version, the git commit of the checkout, the modules with their digests, ...) and the
parts of a run's cache key that come from the configuration
(:meth:`FollowerConfig.cache_key_parts`).  It also remembers which options were given
(:meth:`FollowerConfig.options`, the ``options`` of an evaluation report), so that a
report says what was asked for, not every default.
"""

from __future__ import annotations

import dataclasses
import functools
import os
import subprocess
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..errors import MarcoError
from ..io.limits import check_time_limit, trim
from ..language.frontend import check_front_end, front_end_modules
from ..package import ASP_DIR, PROJECT_ROOT, __version__
from ..solving.planner import DEFAULT_TIME_LIMIT
from ..solving.rules import module_files, user_modules
from .cache import default_cache, file_digest

#: the modes of planning: a whole text at once, or sentence by sentence
MODES = ("joint", "stepwise")


@dataclass(frozen=True)
class FollowerConfig:
    """The options of a follower (the ``asp`` follower reads them all; ``stay`` and
    ``gold`` none)."""

    #: named set of rule modules (asp/variants.yaml)
    variant: str = "full"
    #: modules left out of the variant
    without: tuple[str, ...] = ()
    #: a folder of edited or new rule modules (``--rules DIR``)
    rules: str | None = None
    #: ``joint`` (a paragraph at once) or ``stepwise`` (sentence by sentence, as MARCO)
    mode: str = "joint"
    #: seconds per solve of a text (grounding and search)
    time_limit: float = DEFAULT_TIME_LIMIT
    #: how the text is read: ``grammar``, ``crf`` or ``baseline`` (language.frontend)
    front_end: str = "grammar"
    #: the model file of the ``crf`` front end
    crf_model: str | None = None
    #: options passed through to clingo, after the planner's own
    clingo_args: tuple[str, ...] = ()
    #: results kept in the result cache (followers/cache.py)
    cache: bool = True
    #: one-sentence texts planned in batches (the same plans; off to time them alone)
    batch: bool = True
    #: the names of the options that were given, in order (for reports)
    given: tuple[str, ...] = field(default=(), compare=False, repr=False)

    def __post_init__(self):
        check_time_limit(self.time_limit)
        check_front_end(self.front_end)
        if not self.given:  # built directly: the options that differ from the defaults
            object.__setattr__(
                self,
                "given",
                tuple(
                    f.name
                    for f in dataclasses.fields(self)
                    if f.name != "given" and getattr(self, f.name) != f.default
                ),
            )

    @classmethod
    def from_options(
        cls, options: Mapping | None = None, *, ignore_unknown: bool = False, **more
    ) -> FollowerConfig:
        """A config from options by name (``options`` and keyword arguments): None, an
        empty list or "" leaves an option unset.  An unknown name is a MarcoError naming
        it, unless ``ignore_unknown`` (one command line serves every follower)."""
        given = {**(options or {}), **more}
        unknown = [k for k in given if k not in OPTIONS]
        if unknown and not ignore_unknown:
            raise MarcoError(
                f"unknown follower option {trim(unknown[0])} (known: {', '.join(OPTIONS)})"
            )
        return cls().replace(**{k: v for k, v in given.items() if k in OPTIONS})

    def replace(self, **changes) -> FollowerConfig:
        """This config with ``changes`` (option name -> value) given as well; None, an
        empty list or "" unsets an option (back to its default)."""
        values: dict[str, Any] = {}
        given = list(self.given)
        for name, value in changes.items():
            if value is None or (isinstance(value, (list, tuple, str)) and not value):
                values[name] = _DEFAULTS[name]
                given = [g for g in given if g != name]
                continue
            values[name] = _typed(name, value)
            given = [g for g in given if g != name] + [name]
        return dataclasses.replace(self, **values, given=tuple(given))

    def options(self) -> dict:
        """The options that were given, JSON-ready (lists for sequences, paths absolute:
        a report is read from other folders), in order."""
        return {
            name: list(v) if isinstance(v := getattr(self, name), tuple) else _absolute(name, v)
            for name in self.given
        }

    # -- what follows from it ----------------------------------------------------------
    def rule_files(self) -> list[Path]:
        """The rule files a solve loads, in load order: the variant's modules (after
        ``without`` and ``rules``), then those the front end brings."""
        return module_files(self.variant, self.without, self.rules) + [
            ASP_DIR / f"{m}.lp" for m in front_end_modules(self.front_end)
        ]

    @property
    def cacheable(self) -> bool:
        """Whether runs may use the result cache: asked for, and read by the grammar (the
        cache key knows the grammar's code, not a CRF model file)."""
        return self.cache and self.front_end == "grammar"

    def cache_key_parts(self) -> dict:
        """What a run's cache key takes from the configuration, besides the rule files'
        contents: the mode, the time limit and clingo's options (when any)."""
        return {
            "mode": self.mode,
            "time_limit": self.time_limit,
            **({"clingo_args": list(self.clingo_args)} if self.clingo_args else {}),
        }

    def provenance(self, follower: str = "asp") -> dict:
        """What a run's JSON records about how it was made, so that a figure can be
        traced back: the package version, the git commit of the checkout (when it is
        one), the follower, and for ``asp`` the variant and the rule modules loaded with
        their digests, the mode, the time limit, clingo's options, the cache, the front
        end."""
        git = git_commit()
        record = {
            "version": __version__,
            "git_commit": git["commit"] if git else None,
            "git_dirty": git["dirty"] if git else None,
            "follower": follower,
        }
        if follower == "asp":
            record.update(
                {
                    "variant": self.variant,
                    "without": list(self.without),
                    "rules": _absolute("rules", self.rules),
                    "modules": module_records(self.rule_files(), self.rules),
                    "mode": self.mode,
                    "time_limit": self.time_limit,
                    "clingo_args": list(self.clingo_args),
                    "cache": self._cache_in_use(),
                    "front_end": self.front_end,
                    "crf_model": _absolute("crf_model", self.crf_model),
                }
            )
        return record

    def _cache_in_use(self) -> str:
        """Where results were cached: a folder, or why not at all."""
        if not self.cache:
            return "off (--no-cache)"
        cache = default_cache()
        return str(cache.directory) if cache is not None else "off (MARCO_ASP_CACHE)"


_DEFAULTS = {f.name: f.default for f in dataclasses.fields(FollowerConfig)}
#: the names of the options, in the order of the fields
OPTIONS = tuple(name for name in _DEFAULTS if name != "given")


def _absolute(name: str, value):
    """A path option's value as a run's JSON records it: absolute (else as it is)."""
    return os.path.abspath(value) if name in ("rules", "crf_model") and value else value


def _typed(name: str, value):
    """An option's value as the config holds it: sequences as tuples of text, the time
    limit a float, paths as text."""
    if name in ("without", "clingo_args"):
        if isinstance(value, str):
            raise MarcoError(f"follower option {name}: want a list, not {trim(value)}")
        return tuple(str(v) for v in value)
    if name == "time_limit":
        check_time_limit(value)
        return float(value)
    if name in ("rules", "crf_model"):
        return str(value)
    return value


@functools.lru_cache(maxsize=1)
def git_commit() -> dict | None:
    """{"commit": sha, "dirty": bool} of the checkout the package runs from; None for an
    installed wheel (no .git beside the package) or when git is not at hand."""
    if not (PROJECT_ROOT / ".git").exists():
        return None
    try:
        sha = subprocess.run(
            ["git", "-C", str(PROJECT_ROOT), "rev-parse", "HEAD"],
            capture_output=True,
            text=True,
            timeout=10,
        )
        if sha.returncode != 0:
            return None
        status = subprocess.run(
            ["git", "-C", str(PROJECT_ROOT), "status", "--porcelain", "--untracked-files=no"],
            capture_output=True,
            text=True,
            timeout=10,
        )
    except (OSError, subprocess.SubprocessError):
        return None
    return {"commit": sha.stdout.strip(), "dirty": bool(status.stdout.strip())}


def module_records(files: Iterable, rules_dir: str | Path | None = None) -> list[dict]:
    """What a run's JSON says about its rule modules: name, file, sha256, origin."""
    files = list(files)
    mine = {Path(f) for f, _ in user_modules(files, rules_dir)}
    return [
        {
            "module": Path(f).stem,
            "file": os.path.abspath(f),
            # the cache key's digest: each file read once
            "sha256": file_digest(f),
            "from": "rules folder" if Path(f) in mine else "shipped",
        }
        for f in files
    ]
