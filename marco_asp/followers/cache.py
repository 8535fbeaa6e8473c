"""A result cache for follower runs, keyed by everything that can change a result.

A run's result depends on the instruction text, the map, the start pose, the mode,
the *contents* of the rule files that the variant loads, and the code that turns text
into facts (lexicon and language front end) and plans into walks.  The key is a
sha256 over a canonical JSON of exactly those parts, with files replaced by the hash of
their contents (not their paths: an edited copy of a module in another folder that
is byte-identical to the original hits the same entries).  So editing one rule module
recomputes only the runs of variants that load it; the others stay cached.

Storage: one JSON file per key, ``DIR/ab/abcdef....json``, written atomically (temp
file + rename), so parallel workers can share one cache without locks.  A corrupt or
unreadable entry is a miss, never an error.

Use::

    cache = default_cache()            # None when MARCO_ASP_CACHE=off
    key = cache.run_key(text=..., map=m, start=(x, y, h), mode="paragraph",
                        rule_files=module_files(variant))
    hit = cache.get(key)
    if hit is None:
        hit = compute(); cache.put(key, hit)
"""

from __future__ import annotations

import functools
import hashlib
import json
import os
import shutil
import sys
from collections.abc import Iterable, Mapping
from pathlib import Path

from ..errors import MarcoError
from ..io.atomic import write_bytes
from ..language import wordnet
from ..package import LEXICON_DIR, PROJECT_ROOT

#: bump to invalidate every entry when the stored value's format changes
CACHE_FORMAT = 1
ENV_VAR = "MARCO_ASP_CACHE"
#: the cache's folder under the user's cache folder ($XDG_CACHE_HOME, else ~/.cache)
CACHE_NAME = "marco-asp"

#: files whose contents are the language front end's version (text -> facts): the code
#: under the package root, the lexicon wherever it lives (checkout or installed wheel)
FRONT_END_GLOBS = ("marco_asp/language/**/*.py",)
LEXICON_GLOBS = ("**/*.yaml",)
#: the Python side of a run after the facts: map facts, solving (the fact layer, rules,
#: grounding, planner, canonical choice, windows, batch, bounded solving), executing,
#: scoring
ENGINE_GLOBS = (
    "marco_asp/solving/**/*.py",
    "marco_asp/replay/executor.py",
    "marco_asp/replay/checker.py",
    "marco_asp/world/simulator.py",
    "marco_asp/world/maps.py",
    "marco_asp/followers/**/*.py",
)


_DIGESTS: dict[str, tuple[tuple[int, int], str]] = {}


def file_digest(path: str | Path) -> str:
    """sha256 of a file's contents; a missing file is a clear error, not a silent miss.
    The file is read again only when its size or modification time changed (a key is
    made for every run, over every rule file of the variant)."""
    try:
        st = os.stat(path)
        stamp = (st.st_mtime_ns, st.st_size)
        hit = _DIGESTS.get(str(path))
        if hit is not None and hit[0] == stamp:
            return hit[1]
        digest = hashlib.sha256(Path(path).read_bytes()).hexdigest()
    except OSError as exc:
        raise MarcoError(f"{path}: cannot read for the cache key: {exc.strerror}") from None
    _DIGESTS[str(path)] = (stamp, digest)
    return digest


def wordnet_available() -> bool:
    """Whether the front end has its WordNet fallback: a text parsed without it can
    model an unknown word differently, so it is part of every key."""
    return wordnet.available()


def tree_digest(globs: Iterable[str], root: str | Path = PROJECT_ROOT) -> str:
    """One hash over every file matching ``globs`` under ``root`` (relative names + contents)."""
    root = Path(root)
    files = sorted({p for g in globs for p in root.glob(g) if p.is_file()})
    h = hashlib.sha256()
    for p in files:
        h.update(p.relative_to(root).as_posix().encode() + b"\0")
        h.update(file_digest(p).encode() + b"\n")
    return h.hexdigest()


@functools.lru_cache(maxsize=None)
def front_end_version() -> str:
    """Hash of lexicon/*.yaml and marco_asp/language/*.py (fixed for the life of a process)."""
    return front_end_digest(PROJECT_ROOT, LEXICON_DIR)


def front_end_digest(root: str | Path, lexicon_dir: str | Path) -> str:
    """One hash over the front end's code under ``root`` and the lexicon files in
    ``lexicon_dir`` (a separate folder: inside the package in a wheel, beside it in a
    checkout)."""
    h = hashlib.sha256()
    h.update(tree_digest(FRONT_END_GLOBS, root).encode())
    h.update(tree_digest(LEXICON_GLOBS, lexicon_dir).encode())
    return h.hexdigest()


@functools.lru_cache(maxsize=None)
def engine_version() -> str:
    """Hash of the Python code between facts and a scored walk (world facts, executor ...)."""
    return tree_digest(ENGINE_GLOBS)


def map_digest(m) -> str:
    """Content hash of a :class:`~marco_asp.world.maps.Map`, whatever file format it came from."""
    return hashlib.sha256(m.to_yaml().encode("utf-8")).hexdigest()


def _canonical(value):
    """JSON-ready form of a key part: paths become content hashes, maps their digest."""
    if isinstance(value, Path):
        return {"file": value.name, "sha256": file_digest(value)}
    if hasattr(value, "to_yaml") and hasattr(value, "segments"):
        return {"map": map_digest(value)}
    if isinstance(value, Mapping):
        return {str(k): _canonical(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_canonical(v) for v in value]
    if isinstance(value, (set, frozenset)):
        return sorted((_canonical(v) for v in value), key=lambda v: json.dumps(v, sort_keys=True))
    if value is None or isinstance(value, (str, int, float, bool)):
        return value
    if hasattr(value, "place") and hasattr(value, "heading"):  # simulator.Pose
        return [value.place[0], value.place[1], value.heading]
    raise TypeError(f"cache key part of unsupported type {type(value).__name__}: {value!r}")


class ResultCache:
    """Results on disk, one JSON file per key."""

    def __init__(self, directory: str | Path):
        self.directory = Path(directory)

    def __repr__(self) -> str:
        return f"ResultCache({str(self.directory)!r})"

    # -- keys ---------------------------------------------------------------------
    @staticmethod
    def key(**parts) -> str:
        """Stable sha256 over the canonical JSON of ``parts`` (pathlib.Path values are
        replaced by their contents' hash, Maps by their content digest)."""
        payload = {"cache_format": CACHE_FORMAT, **{k: _canonical(v) for k, v in parts.items()}}
        text = json.dumps(payload, sort_keys=True, separators=(",", ":"), ensure_ascii=False)
        return hashlib.sha256(text.encode("utf-8")).hexdigest()

    def run_key(
        self, *, text: str, map, start, mode: str | None, rule_files: Iterable, **extra
    ) -> str:
        """The key of one follower run: everything that can change its result.

        ``map`` is a Map or its digest (``Planner.map_digest``, computed once per map);
        ``rule_files`` are the variant's module files in load order (their contents'
        digests are read again only when a file changes); whether WordNet is available
        is part of the key; ``extra`` holds any further option that changes results
        (e.g. solver limits).
        """
        return self.key(
            text=text,
            map=map,
            start=start,
            mode=mode,
            rules=[Path(f) for f in rule_files],
            wordnet=wordnet_available(),
            front_end=front_end_version(),
            engine=engine_version(),
            **extra,
        )

    # -- storage ---------------------------------------------------------------------
    def _path(self, key: str) -> Path:
        if len(key) < 3 or not all(c in "0123456789abcdef" for c in key):
            raise ValueError(f"not a cache key: {key!r}")
        return self.directory / key[:2] / f"{key}.json"

    def get(self, key: str) -> dict | None:
        path = self._path(key)
        try:
            data = json.loads(path.read_text(encoding="utf-8"))
        except (OSError, ValueError):
            return None  # missing, unreadable or half-written by a crashed writer: a miss
        return data if isinstance(data, dict) else None

    def put(self, key: str, value: dict) -> None:
        """Store ``value`` (replacing a bad entry: a repair).  A cache that cannot be
        written (read-only, full, a regular file where the folder should be) is an
        optimisation lost, not a failed run: one warning, and the cache is off."""
        if not isinstance(value, dict):
            raise TypeError("cache values are dicts")
        if self.broken:
            return
        data = json.dumps(value, ensure_ascii=False, separators=(",", ":")).encode("utf-8")
        try:
            write_bytes(self._path(key), data)
        except (MarcoError, OSError) as exc:
            self.disable(str(exc))

    #: set once the cache could not be written: later puts are skipped
    broken = False

    def disable(self, why: str) -> None:
        self.broken = True
        _warn_once(
            f"marco-asp: warning: result cache {self.directory} cannot be written"
            f" ({why}); running without it"
        )

    def writable(self) -> bool:
        """Probe the cache folder once (for the main process, before workers start):
        False, with the one warning, when entries could not be stored there."""
        if self.broken:
            return False
        probe = self.directory / "probe"
        try:
            write_bytes(probe, b"")
            probe.unlink()
        except (MarcoError, OSError) as exc:
            self.disable(str(exc))
            return False
        return True

    def __contains__(self, key: str) -> bool:
        return self._path(key).is_file()

    def __len__(self) -> int:
        return sum(1 for _ in self._entries())

    def _entries(self):
        if not self.directory.is_dir():
            return
        for sub in self.directory.iterdir():
            if sub.is_dir() and len(sub.name) == 2:
                yield from sub.glob("*.json")

    def clear(self) -> None:
        """Remove every entry (only the cache's own two-letter folders are touched)."""
        if not self.directory.is_dir():
            return
        for sub in list(self.directory.iterdir()):
            if (
                sub.is_dir()
                and len(sub.name) == 2
                and all(c in "0123456789abcdef" for c in sub.name)
            ):
                shutil.rmtree(sub, ignore_errors=True)


_WARNED: set[str] = set()


def _warn_once(message: str) -> None:
    if message not in _WARNED:
        _WARNED.add(message)
        print(message, file=sys.stderr, flush=True)


def default_cache_dir() -> Path:
    """The user's cache folder for marco-asp: ``$XDG_CACHE_HOME/marco-asp``, else
    ``~/.cache/marco-asp`` (never the folder the command happens to run from)."""
    base = os.environ.get("XDG_CACHE_HOME", "").strip()
    # the XDG spec: a relative $XDG_CACHE_HOME is invalid and to be ignored
    root = Path(base) if base and Path(base).is_absolute() else Path.home() / ".cache"
    return root / CACHE_NAME


def default_cache() -> ResultCache | None:
    """The cache the followers use: ``$MARCO_ASP_CACHE`` (a directory, or "off" for none),
    else :func:`default_cache_dir`."""
    value = os.environ.get(ENV_VAR, "").strip()
    if value.lower() in ("off", "0", "no", "none", "false"):
        return None
    return ResultCache(value or default_cache_dir())
