"""A result cache for follower runs, keyed by everything that can change a result.

A run's result depends on the instruction text, the map, the start pose, the mode,
the *contents* of the rule files that the variant loads, and the code that turns text
into facts (lexicon and language front end) and plans into walks.  The key is a
sha256 over a canonical JSON of exactly those parts, with files replaced by the hash of
their contents (not their paths: an edited copy of a module in another folder that
is byte-identical to the original hits the same entries).  So editing one rule module
recomputes only the runs of variants that load it; the others stay cached.

Storage: one JSON file per key, ``DIR/ab/abcdef....json``, written atomically (temp
file + rename), so parallel workers can share one cache without locks.  Nothing on disk
is trusted: links are never followed, only this user's files are read, folders are
private, and an entry is read back only when it parses within a depth limit, carries
its key and a digest of its value that match (:func:`seal`), and meets the stored
run's schema (:mod:`.stored`); anything else is a miss, never an error, and is
rewritten.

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
import itertools
import json
import os
import re
import secrets
import shutil
import stat
import sys
import tempfile
from collections.abc import Iterable, Mapping
from pathlib import Path

import clingo

from ..errors import MarcoError
from ..language import wordnet
from ..package import LEXICON_DIR, PROJECT_ROOT

#: bump to invalidate every entry when the stored value's format changes
CACHE_FORMAT = 2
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


def wordnet_version() -> str | None:
    """The digest of the WordNet data the front end reads (None: none): a copy that
    lacks a word gives other parses, so it is part of every key."""
    return wordnet.data_digest() if wordnet.available() else None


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
        digests are read again only when a file changes; what they ``#include`` comes
        with ``rules_closure=Planner.rules_digest``); the digest of the WordNet data
        read, the clingo version, the front end's and the solving code's digests are
        part of the key; ``extra`` holds any further option that changes results
        (e.g. solver limits).
        """
        return self.key(
            text=text,
            map=map,
            start=start,
            mode=mode,
            rules=[Path(f) for f in rule_files],
            wordnet=wordnet_version(),
            clingo=clingo.__version__,
            front_end=front_end_version(),
            engine=engine_version(),
            **extra,
        )

    # -- storage ---------------------------------------------------------------------
    # Trust nothing on disk: the folder may be shared, and anyone who can write it can
    # plant a link or a file.  Subfolders and entries are opened relative to the folder
    # above them and never through a symlink (O_NOFOLLOW), only regular files owned by
    # this user are read, folders are made private (0700), and an entry is written to a
    # fresh temporary file and renamed over the entry's name (which replaces a planted
    # link itself, never its target).
    def _path(self, key: str) -> Path:
        if len(key) < 3 or not all(c in "0123456789abcdef" for c in key):
            raise ValueError(f"not a cache key: {key!r}")
        return self.directory / key[:2] / f"{key}.json"

    def _subfolder(self, key: str, create: bool) -> int | None:
        """An open descriptor of the entry's two-letter folder (made, private, with
        ``create``), or None where it is missing or not a folder of this user's."""
        self._path(key)  # validates the key
        try:
            if create:
                self.directory.mkdir(mode=0o700, parents=True, exist_ok=True)
            top = os.open(self.directory, os.O_RDONLY | os.O_DIRECTORY)
        except OSError:
            if create:
                raise
            return None
        try:
            if create:
                try:
                    os.mkdir(key[:2], 0o700, dir_fd=top)
                except FileExistsError:
                    pass
            try:
                sub = os.open(key[:2], os.O_RDONLY | os.O_DIRECTORY | _NOFOLLOW, dir_fd=top)
            except OSError:  # missing, a symlink, or no folder
                if create:
                    raise MarcoError(f"{self.directory / key[:2]}: not a folder of the cache")
                return None
        finally:
            os.close(top)
        if not _owned(os.fstat(sub)):
            os.close(sub)
            if create:
                raise MarcoError(f"{self.directory / key[:2]}: belongs to another user")
            return None
        return sub

    def read(self, key: str) -> bytes | None:
        """The entry's bytes, or None: missing, not a regular file of this user's (a
        symlink, a FIFO, a folder), larger than MAX_ENTRY_BYTES, or unreadable."""
        sub = self._subfolder(key, create=False)
        if sub is None:
            return None
        try:
            fd = os.open(f"{key}.json", os.O_RDONLY | _NOFOLLOW | os.O_NONBLOCK, dir_fd=sub)
        except OSError:
            return None
        finally:
            os.close(sub)
        try:
            st = os.fstat(fd)
            if not stat.S_ISREG(st.st_mode) or not _owned(st) or st.st_size > MAX_ENTRY_BYTES:
                return None
            with os.fdopen(fd, "rb") as fh:
                fd = -1
                data = fh.read(MAX_ENTRY_BYTES + 1)
        except OSError:
            return None
        finally:
            if fd >= 0:
                os.close(fd)
        return data if len(data) <= MAX_ENTRY_BYTES else None

    def get(self, key: str, validate=None):
        """The value stored under ``key``: a dict, or ``validate(dict)`` when given; None
        (a miss) for anything that is missing, unsafe to read, not JSON, nested deeper
        than MAX_ENTRY_DEPTH, not sealed for this key (:func:`seal`: an entry moved
        from another key, or changed by a byte) or failing ``validate`` (a ValueError
        from it)."""
        data = self.read(key)
        if data is None:
            return None
        try:
            value = unseal(key, parse_entry(data))
        except ValueError:
            return None  # half-written by a crashed writer, or planted: a miss
        if validate is None:
            return value
        try:
            return validate(value)
        except ValueError:
            return None

    def put(self, key: str, value: dict) -> None:
        """Store ``value`` (replacing a bad entry: a repair).  A cache that cannot be
        written (read-only, full, a regular file where the folder should be) is an
        optimisation lost, not a failed run: one warning, and the cache is off."""
        if not isinstance(value, dict):
            raise TypeError("cache values are dicts")
        if self.broken:
            return
        data = json.dumps(seal(key, value), ensure_ascii=False, separators=(",", ":"))
        try:
            self._store(key, data.encode("utf-8"))
        except (MarcoError, OSError) as exc:
            self.disable(str(exc))

    def _store(self, key: str, data: bytes) -> None:
        sub = self._subfolder(key, create=True)
        assert sub is not None
        tmp = f".{key}.{os.getpid()}.{secrets.token_hex(4)}.tmp"
        try:
            fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | _NOFOLLOW, 0o600, dir_fd=sub)
            try:
                with os.fdopen(fd, "wb") as fh:
                    fh.write(data)
                # rename replaces whatever has the entry's name, a planted link included
                os.replace(tmp, f"{key}.json", src_dir_fd=sub, dst_dir_fd=sub)
            except BaseException:
                try:
                    os.unlink(tmp, dir_fd=sub)
                except OSError:
                    pass
                raise
        finally:
            os.close(sub)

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
        try:
            self.directory.mkdir(mode=0o700, parents=True, exist_ok=True)
            probe = tempfile.NamedTemporaryFile(dir=self.directory, prefix=".probe-")
            probe.close()
        except (MarcoError, OSError) as exc:
            self.disable(str(exc))
            return False
        return True

    def __contains__(self, key: str) -> bool:
        return self.read(key) is not None

    def __len__(self) -> int:
        return sum(1 for _ in self._entries())

    def _subfolders(self):
        """The cache's own two-letter folders (real folders, no links)."""
        if not self.directory.is_dir():
            return
        for sub in self.directory.iterdir():
            if (
                len(sub.name) == 2
                and all(c in "0123456789abcdef" for c in sub.name)
                and stat.S_ISDIR(sub.lstat().st_mode)
            ):
                yield sub

    def _entries(self):
        for sub in self._subfolders():
            for entry in sub.glob("*.json"):
                if stat.S_ISREG(entry.lstat().st_mode):
                    yield entry

    def clear(self) -> None:
        """Remove every entry (only the cache's own two-letter folders are touched;
        rmtree does not follow links)."""
        for sub in list(self._subfolders()):
            shutil.rmtree(sub, ignore_errors=True)


#: the largest cache entry read (a stored run of a 10,000-word text is about 5 MB)
MAX_ENTRY_BYTES = 64 << 20
#: how deep an entry may nest (a stored run nests 4 deep)
MAX_ENTRY_DEPTH = 16
_NOFOLLOW = getattr(os, "O_NOFOLLOW", 0)
_STRINGS = re.compile(rb'"(?:[^"\\]|\\.)*"')
_BRACKETS = re.compile(rb"[^\[\]{}]")
_DEPTH_STEP = {ord("["): 1, ord("{"): 1, ord("]"): -1, ord("}"): -1}


def parse_entry(data: bytes):
    """A cache entry's JSON, refusing (ValueError) nesting deeper than MAX_ENTRY_DEPTH
    before parsing: the depth is counted over the brackets outside strings, so a
    100,000-deep list costs a scan, not a RecursionError."""
    brackets = _BRACKETS.sub(b"", _STRINGS.sub(b"", data))
    if brackets and max(itertools.accumulate(_DEPTH_STEP[b] for b in brackets)) > MAX_ENTRY_DEPTH:
        raise ValueError("nested too deeply")
    try:
        return json.loads(data.decode("utf-8"))
    except (UnicodeDecodeError, RecursionError) as exc:
        raise ValueError(str(exc)) from None


def _value_digest(key: str, value: dict) -> str:
    text = json.dumps(value, ensure_ascii=False, separators=(",", ":"))
    return hashlib.sha256(key.encode() + b"\0" + text.encode("utf-8")).hexdigest()


def seal(key: str, value: dict) -> dict:
    """The entry stored for ``value`` under ``key``: the value with the key and a
    sha256 over both, so that a changed byte, a truncated copy or an entry copied from
    another key is a miss rather than a wrong result."""
    return {"key": key, "sha256": _value_digest(key, value), "value": value}


def unseal(key: str, entry) -> dict:
    """The value of a sealed ``entry`` of ``key``; ValueError when it is not one."""
    if not isinstance(entry, dict) or set(entry) != {"key", "sha256", "value"}:
        raise ValueError("not a sealed entry")
    value = entry["value"]
    if entry["key"] != key or not isinstance(value, dict):
        raise ValueError("an entry of another key")
    if entry["sha256"] != _value_digest(key, value):
        raise ValueError("the entry's digest does not match its value")
    return value


def _owned(st: os.stat_result) -> bool:
    """Whether a cache file or folder is this user's (root reads root's only, too)."""
    return not hasattr(os, "getuid") or st.st_uid == os.getuid()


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
