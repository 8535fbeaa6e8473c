"""Place Debian's WordNet 3.0 where nltk's WordNet reader looks for it.

``python3 -m marco_asp.language.wordnet_setup`` copies the database files of Debian's
``wordnet-base`` (and ``wordnet-sense-index``) from ``/usr/share/wordnet`` into
``<nltk data dir>/corpora/wordnet/`` and adds the ``lexnames`` file that nltk's reader
needs but Debian does not ship.  The nltk data dir is the first entry of ``NLTK_DATA``
when that is set, else ``~/nltk_data`` (both are on nltk's default search path).
``nltk.download()`` cannot be used here: the machines reach no data hub.

It then writes a compact index of WordNet's lemmas there (:mod:`.wordnet_index`), so
that a process looks up the few words it needs instead of reading all of them when the
reader loads.

Safe to run again: files already in place with the same size are left alone.  When the
Debian files are absent it prints a warning and exits 0, so the WordNet fallback simply
stays off.
"""

from __future__ import annotations

import os
import sys
import warnings
from pathlib import Path

from ..errors import MarcoError
from ..io.atomic import write_bytes
from . import wordnet_index

DEBIAN_WORDNET_DIR = Path("/usr/share/wordnet")
DEBIAN_LICENSE = Path("/usr/share/doc/wordnet-base/copyright")

# The files nltk's WordNetCorpusReader opens (its _FILES), except lexnames, which we write.
# index.sense comes from the separate wordnet-sense-index package and is only needed for
# sense-key look-ups, so it is optional.
REQUIRED_FILES = (
    "data.adj",
    "data.adv",
    "data.noun",
    "data.verb",
    "index.adj",
    "index.adv",
    "index.noun",
    "index.verb",
    "adj.exc",
    "adv.exc",
    "noun.exc",
    "verb.exc",
)
OPTIONAL_FILES = ("index.sense", "cntlist.rev")

# WordNet 3.0's 45 lexicographer files (lexnames(5WN)): number, name, syntactic category
# (1 noun, 2 verb, 3 adjective, 4 adverb).  The data files refer to them by number only.
LEXNAMES = (
    "adj.all",
    "adj.pert",
    "adv.all",
    "noun.Tops",
    "noun.act",
    "noun.animal",
    "noun.artifact",
    "noun.attribute",
    "noun.body",
    "noun.cognition",
    "noun.communication",
    "noun.event",
    "noun.feeling",
    "noun.food",
    "noun.group",
    "noun.location",
    "noun.motive",
    "noun.object",
    "noun.person",
    "noun.phenomenon",
    "noun.plant",
    "noun.possession",
    "noun.process",
    "noun.quantity",
    "noun.relation",
    "noun.shape",
    "noun.state",
    "noun.substance",
    "noun.time",
    "verb.body",
    "verb.change",
    "verb.cognition",
    "verb.communication",
    "verb.competition",
    "verb.consumption",
    "verb.contact",
    "verb.creation",
    "verb.emotion",
    "verb.motion",
    "verb.perception",
    "verb.possession",
    "verb.social",
    "verb.stative",
    "verb.weather",
    "adj.ppl",
)
_CATEGORY = {"noun": 1, "verb": 2, "adj": 3, "adv": 4}


def lexnames_text() -> str:
    """The contents of WordNet's ``lexnames`` file: ``NN<TAB>name<TAB>category`` lines."""
    return "".join(
        f"{number:02d}\t{name}\t{_CATEGORY[name.split('.')[0]]}\n"
        for number, name in enumerate(LEXNAMES)
    )


def nltk_target_dir() -> Path:
    """``<nltk data dir>/corpora/wordnet``: NLTK_DATA's first entry, else ~/nltk_data."""
    env = os.environ.get("NLTK_DATA", "")
    first = next((p for p in env.split(os.pathsep) if p), None)
    base = Path(first) if first else Path.home() / "nltk_data"
    return base / "corpora" / "wordnet"


def source_complete(source: Path = DEBIAN_WORDNET_DIR) -> bool:
    """True when ``source`` holds every database file nltk's reader needs."""
    return all((source / name).is_file() for name in REQUIRED_FILES)


def populate(source: Path, target: Path) -> list[str]:
    """Fill ``target`` with WordNet files from ``source`` plus ``lexnames``.

    Copies each file not already there with the same size; returns the names it
    wrote.  Copies, not symlinks: nltk's reader refuses files whose real path lies
    outside its root.  Each copy goes to a temp file first and is renamed, so an
    interrupted run leaves no truncated database file behind.
    """
    target.mkdir(parents=True, exist_ok=True)
    written: list[str] = []
    names = list(REQUIRED_FILES) + [n for n in OPTIONAL_FILES if (source / n).is_file()]
    for name in names:
        src, dst = source / name, target / name
        if dst.exists() and dst.stat().st_size == src.stat().st_size:
            continue
        _atomic_copy(src, dst)
        written.append(name)
    lexnames = lexnames_text()
    dst = target / "lexnames"
    if not dst.is_file() or dst.read_text() != lexnames:
        _atomic_write(dst, lexnames)
        written.append("lexnames")
    if DEBIAN_LICENSE.is_file() and not (target / "LICENSE").exists():
        _atomic_copy(DEBIAN_LICENSE, target / "LICENSE")
        written.append("LICENSE")
    return written


def _atomic_write_bytes(dst: Path, data: bytes) -> None:
    """Through the project's one atomic writer (temp file + rename); the database is
    public data, readable by all.  An unwritable folder is an OSError here, which the
    callers treat as "no WordNet"."""
    try:
        write_bytes(dst, data)
        os.chmod(dst, 0o644)
    except MarcoError as exc:
        raise OSError(str(exc)) from None


def _atomic_copy(src: Path, dst: Path) -> None:
    _atomic_write_bytes(dst, src.read_bytes())


def _atomic_write(dst: Path, text: str) -> None:
    _atomic_write_bytes(dst, text.encode("utf-8"))


def load_reader(root: Path, use_index: bool = True):
    """nltk's WordNet reader over ``root``; no multilingual (OMW) data is attached.

    With the lemma index the set-up writes there (:mod:`.wordnet_index`) the reader
    looks lemmas up in it instead of reading every lemma at load (``use_index``
    False: read them, as nltk does; the set-up makes the index from that).
    nltk (3.9+) reads only below the directories of ``nltk.data.path``, so ``root``
    is added there first when it is not below one already.
    """
    import nltk

    if str(root) not in nltk.data.path:
        nltk.data.path.append(str(root))
    index = wordnet_index.open_index(Path(root)) if use_index else None
    with warnings.catch_warnings():
        # The reader warns that multilingual functions are off without OMW: expected.
        warnings.simplefilter("ignore")
        return _reader_class(index)(str(root), None)


#: WordNet files nltk's reader reads from start to end, once, when it loads
SEQUENTIAL_FILES = frozenset(
    [f"index.{pos}" for pos in ("noun", "verb", "adj", "adv")]
    + [f"{pos}.exc" for pos in ("noun", "verb", "adj", "adv")]
    + ["lexnames"]
)


def _reader_class(index=None):
    from nltk.corpus.reader.wordnet import WordNetCorpusReader

    class LocalWordNetReader(WordNetCorpusReader):
        """nltk's reader without the WordNet-version map that only OMW data uses.

        nltk builds that map on every load by reading ``index.sense`` twice, the
        second time from whatever ``corpora/wordnet`` its data path finds: half the
        load time, and a LookupError when the data sits only in a private directory.
        With ``index`` (a :class:`.wordnet_index.LemmaIndex`) the lemma map is the
        index, looked up lemma by lemma, and the satellites (which only that map
        needs) are not scanned.
        """

        def map_wn(self, version="wordnet"):
            return None

        def _scan_satellites(self):
            if index is None:
                super()._scan_satellites()

        def _load_lemma_pos_offset_map(self):
            if index is None:
                super()._load_lemma_pos_offset_map()
            else:
                self._lemma_pos_offset_map = index

        def open(self, fileid):
            """The files the reader only reads through at load (the four lemma
            indexes, the exception lists, lexnames) as plain text files: nltk's own
            seekable stream reads them a line at a time in Python, two thirds of the
            reader's load time (0.8 of 1.1 s here).  The data files and index.sense,
            which are searched by seeking, stay nltk's."""
            if fileid in SEQUENTIAL_FILES:
                return open(os.path.join(self._root.path, fileid), encoding=self._encoding)
            return super().open(fileid)

    return LocalWordNetReader


def main(argv: list[str] | None = None) -> int:
    source = DEBIAN_WORDNET_DIR
    if not source_complete(source):
        print(
            f"wordnet_setup: warning: no WordNet database in {source} "
            "(Debian packages wordnet-base, wordnet-sense-index): WordNet fallback stays off",
            file=sys.stderr,
        )
        return 0
    target = nltk_target_dir()
    try:
        written = populate(source, target)
        if not wordnet_index.usable(target):
            # the lemma map as nltk reads it, written once for every later process
            full = load_reader(target, use_index=False)
            wordnet_index.write_index(full._lemma_pos_offset_map, target)
            written.append(wordnet_index.NAME)
        reader = load_reader(target)
        if not reader.synsets("dog"):
            raise RuntimeError("no synsets for 'dog'")
    except (OSError, RuntimeError, ValueError, LookupError) as exc:
        print(
            f"wordnet_setup: warning: WordNet in {target} unusable ({exc}): "
            "WordNet fallback stays off",
            file=sys.stderr,
        )
        return 0
    what = f"wrote {', '.join(written)}" if written else "already in place"
    print(
        f"wordnet_setup: WordNet 3.0 from {source} in {target}: {what}; verified (dog: "
        f"{len(reader.synsets('dog'))} synsets)"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
