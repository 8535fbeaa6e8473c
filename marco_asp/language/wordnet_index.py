"""A compact index of WordNet's lemmas, written once by the set-up, read by look-up.

Why: nltk's WordNet reader reads all four lemma index files (about 148,000 lemmas)
into a dictionary, and the adjective data file for its satellites, every time a
process loads it: about 1 s of a process that needs WordNet for a handful of unknown
words (9 in the whole development corpus).  The lemma -> part of speech -> synset
offsets map it builds depends only on the WordNet files, so
:mod:`marco_asp.language.wordnet_setup` writes it once, next to them, as one sorted
text file; a process then looks lemmas up in it by binary search (a few reads per
word, nothing read in advance), through :class:`LemmaIndex`, which stands in for the
reader's dictionary.

The file (``marco-lemma-index``): a first line ``marco-asp wordnet lemma index 1 SIZES``
(SIZES: the byte sizes of the WordNet files it was made from, so that an index of other
files is never used), then one line per lemma in byte order:
``lemma<TAB>pos:offset,offset<TAB>pos:...``, the parts of speech and offsets in nltk's
order (``s``, the adjective satellites, may have none: ``s:``).  ``MARCO_WORDNET_INDEX=off``
ignores an index (WordNet's own files are read, as without one).
"""

from __future__ import annotations

import mmap
import os
from collections.abc import Iterator, Mapping
from pathlib import Path

from ..errors import MarcoError
from ..io.atomic import write_bytes

NAME = "marco-lemma-index"
FORMAT = "marco-asp wordnet lemma index 1"
#: the files whose content the index holds (the lemma indexes, and data.adj for the
#: satellites)
SOURCES = ("index.noun", "index.verb", "index.adj", "index.adv", "data.adj")


def fingerprint(root: Path) -> str:
    """The sizes of the WordNet files at ``root`` an index is made from."""
    return ",".join(f"{name}={(root / name).stat().st_size}" for name in SOURCES)


def write_index(lemma_map: Mapping, root: Path) -> Path:
    """Write the index of ``lemma_map`` (nltk's ``_lemma_pos_offset_map``: lemma -> pos
    -> offsets) for the WordNet files at ``root``; returns its path."""
    lines = [f"{FORMAT} {fingerprint(root)}\n"]
    for lemma in sorted(lemma_map, key=lambda w: w.encode("utf-8")):
        parts = [
            f"{pos}:{','.join(map(str, offsets))}" for pos, offsets in lemma_map[lemma].items()
        ]
        lines.append(lemma + "\t" + "\t".join(parts) + "\n")
    path = root / NAME
    try:
        write_bytes(path, "".join(lines).encode("utf-8"))  # temp file + rename: never half-written
        os.chmod(path, 0o644)  # public data, like the WordNet files beside it
    except MarcoError as exc:  # an unwritable folder: the caller goes on without an index
        raise OSError(str(exc)) from None
    return path


def usable(root: Path) -> bool:
    """Whether ``root`` holds an index made from the WordNet files there."""
    try:
        with open(root / NAME, "rb") as fh:
            head = fh.readline().decode("utf-8").rstrip("\n")
        return head == f"{FORMAT} {fingerprint(root)}"
    except (OSError, UnicodeDecodeError):
        return False


class LemmaIndex(Mapping):
    """lemma -> {pos: [offsets]} read from the index file by binary search; a lemma
    WordNet does not have gives ``{}`` (as nltk's defaultdict does)."""

    def __init__(self, path: Path):
        with open(path, "rb") as fh:
            self._data = mmap.mmap(fh.fileno(), 0, access=mmap.ACCESS_READ)
        self._start = self._data.find(b"\n") + 1  # after the header line
        self._cache: dict[str, dict[str, list[int]]] = {}

    def _line_at(self, pos: int) -> tuple[int, int]:
        """(start, end) of the line holding byte ``pos``."""
        start = self._data.rfind(b"\n", self._start - 1, pos) + 1
        end = self._data.find(b"\n", pos)
        return start, (len(self._data) if end < 0 else end)

    def _find(self, lemma: str) -> dict[str, list[int]] | None:
        key = lemma.encode("utf-8") + b"\t"
        lo, hi = self._start, len(self._data)
        while lo < hi:
            mid = (lo + hi) // 2
            start, end = self._line_at(mid)
            line = self._data[start:end]
            word = line[: line.find(b"\t") + 1]
            if word == key:
                return _entry(line[len(key) :])
            if word < key:
                lo = end + 1
            else:
                hi = start
        return None

    def lookup(self, lemma: str) -> dict[str, list[int]]:
        if lemma not in self._cache:
            self._cache[lemma] = self._find(lemma) or {}
        return self._cache[lemma]

    def __getitem__(self, lemma: str) -> dict[str, list[int]]:
        return self.lookup(lemma)

    def __contains__(self, lemma) -> bool:
        return isinstance(lemma, str) and bool(self.lookup(lemma))

    def __iter__(self) -> Iterator[str]:
        """Every lemma (reads the whole file: nltk's all_lemma_names; not used here)."""
        for lemma, _ in self.entries():
            yield lemma

    def entries(self) -> Iterator[tuple[str, dict[str, list[int]]]]:
        """(lemma, {pos: offsets}) for every lemma, in file order, read through."""
        for line in self._data[self._start :].split(b"\n"):
            if line:
                tab = line.find(b"\t")
                yield line[:tab].decode("utf-8"), _entry(line[tab + 1 :])

    def __len__(self) -> int:
        return self._data[self._start :].count(b"\n")

    def has(self, lemma: str, pos: str) -> bool:
        """Whether ``lemma`` is a lemma of the part of speech ``pos`` (n, v, a, r)."""
        return pos in self.lookup(lemma)


def _entry(rest: bytes) -> dict[str, list[int]]:
    out: dict[str, list[int]] = {}
    for part in rest.decode("utf-8").split("\t"):
        pos, _, offsets = part.partition(":")
        out[pos] = [int(o) for o in offsets.split(",")] if offsets else []
    return out


def open_index(root: Path) -> LemmaIndex | None:
    """The index at ``root`` when it was made from the files there, else None."""
    if os.environ.get("MARCO_WORDNET_INDEX", "").lower() in ("off", "0", "no", "false"):
        return None
    return LemmaIndex(root / NAME) if usable(root) else None
