"""WordNet fallback: map a word the lexicon does not know to the nearest known concept.

MARCO sends unknown words to the nearest known concept through WordNet synonyms and
hypernyms ("futon" -> a couch-like concept).  This module does that with nltk's own
WordNet reader over the WordNet 3.0 database that ``scripts/setup.sh`` installs
(Debian's ``wordnet-base``, placed for nltk by :mod:`.wordnet_setup`).

The data is looked for in nltk's data path (``<dir>/corpora/wordnet`` with a
``lexnames`` file); failing that, Debian's ``/usr/share/wordnet`` is copied into a
private temporary directory with ``lexnames`` (nltk's reader will not follow symlinks
out of its root) and read from there.  When neither exists (or
``MARCO_WORDNET=off``) the fallback is off: :func:`available` is False,
:func:`nearest_concept` returns None and one warning is issued per process.

Two levels of cost: :func:`known_word` needs only the lemmas and the exception files
and is what spelling repair uses; :func:`nearest_concept` needs the full reader.  With
the compact lemma index the set-up writes (:mod:`.wordnet_index`) both look lemmas up
in it (the reader loads in about 15 ms); without it they read WordNet's index files
(about 0.1 s for the word lists and 1-2 s for the reader, once per process, on first
use).

The search (:func:`concept_candidates`): from the word's first senses in its likely
parts of speech (:func:`readings`), breadth-first up to :data:`MAX_DISTANCE` steps
along hypernyms and holonyms, adjective similarity and derivation, with at most one
step down to a hyponym under a specific synset; the first synset one of whose lemma
names is a concept word, in a main sense of that word, gives the concept.
"""

from __future__ import annotations

import atexit
import hashlib
import os
import shutil
import sys
import tempfile
import threading
import warnings
from collections.abc import Mapping
from functools import lru_cache
from pathlib import Path

from .wordnet_index import LemmaIndex, open_index
from .wordnet_setup import (
    DEBIAN_WORDNET_DIR,
    OPTIONAL_FILES,
    REQUIRED_FILES,
    load_reader,
    populate,
    source_complete,
)

MAX_DISTANCE = 3
"""Relation steps from the word to a concept beyond which a word counts as unrelated."""

WORD_SENSES = 3
"""How many of the word's senses per part of speech to start from (WordNet orders them
commonest first; "dog" sense 5 is a pawl, which would lead to "stop")."""

CONCEPT_SENSES = 3
"""A synset counts as a concept word's meaning only when it is among that word's first
senses: "blue" names the sky in a late sense, and "sky" must not become blue."""

MIN_DEPTH_TO_DESCEND = 8
"""A search path may step down to a hyponym only from a synset at least this deep in
the noun hierarchy (entity 0, artifact 4, furniture 7, seat 8, bed 9): siblings under a
general synset are too unlike to count as near (a table is no lamp, although both are
furniture), siblings under a specific one are alike (a futon's bed is a couch's)."""

# Morphy's rules of detachment (WordNet's morph(7WN)), as used by nltk's reader.
_SUFFIXES = {
    "noun": (
        ("s", ""),
        ("ses", "s"),
        ("ves", "f"),
        ("xes", "x"),
        ("zes", "z"),
        ("ches", "ch"),
        ("shes", "sh"),
        ("men", "man"),
        ("ies", "y"),
    ),
    "verb": (
        ("s", ""),
        ("ies", "y"),
        ("es", "e"),
        ("es", ""),
        ("ed", "e"),
        ("ed", ""),
        ("ing", "e"),
        ("ing", ""),
    ),
    "adj": (("er", ""), ("est", ""), ("er", "e"), ("est", "e")),
    "adv": (),
}


class WordNetUnavailableWarning(UserWarning):
    """WordNet's data files are missing: the unknown-word fallback is off."""


_lock = threading.RLock()
_root: Path | None = None
_located = False
_warned = False
_lemmas: dict[str, frozenset[str] | _IndexedLemmas] | None = None
_exceptions: dict[str, dict[str, tuple[str, ...]]] | None = None
_reader = None
_concept_cache: dict[tuple[str, frozenset], str | None] = {}


def _nltk_paths() -> list[str]:
    """Where nltk looks for data (a function so that tests can point it elsewhere).

    nltk's own list when nltk is loaded; otherwise the same list built the way
    ``nltk.data`` builds it, because importing nltk only to read it costs about 3 s
    (nltk pulls in scipy) and spelling repair asks on its first unknown word."""
    nltk = sys.modules.get("nltk")
    if nltk is not None and hasattr(nltk, "data"):
        return list(nltk.data.path)
    paths = [os.path.expanduser(d) for d in os.environ.get("NLTK_DATA", "").split(os.pathsep) if d]
    if "APPENGINE_RUNTIME" not in os.environ and os.path.expanduser("~/") != "~/":
        paths.append(os.path.expanduser("~/nltk_data"))
    paths += [
        os.path.join(sys.prefix, "nltk_data"),
        os.path.join(sys.prefix, "share", "nltk_data"),
        os.path.join(sys.prefix, "lib", "nltk_data"),
        "/usr/share/nltk_data",
        "/usr/local/share/nltk_data",
        "/usr/lib/nltk_data",
        "/usr/local/lib/nltk_data",
    ]
    return paths


def _debian_dir() -> Path:
    return DEBIAN_WORDNET_DIR


def _usable_dir(path: Path) -> bool:
    return (path / "lexnames").is_file() and source_complete(path)


def _locate() -> Path | None:
    """The directory to read WordNet from, or None; computed once per process."""
    global _root, _located
    with _lock:
        if _located:
            return _root
        _located = True
        if os.environ.get("MARCO_WORDNET", "").lower() in ("off", "0", "no", "false"):
            _root = None
        else:
            _root = next(
                (
                    Path(p) / "corpora" / "wordnet"
                    for p in _nltk_paths()
                    if _usable_dir(Path(p) / "corpora" / "wordnet")
                ),
                None,
            )
            if _root is None and source_complete(_debian_dir()):
                _root = _temp_view_of(_debian_dir())
        if _root is None:
            _warn_once()
        return _root


def _temp_view_of(source: Path) -> Path | None:
    """A private temp copy of ``source`` plus ``lexnames``, removed at exit."""
    tmp = Path(tempfile.mkdtemp(prefix="marco-wordnet-"))
    atexit.register(shutil.rmtree, tmp, ignore_errors=True)
    try:
        populate(source, tmp)
    except OSError:
        return None
    return tmp


def _warn_once(problem: str = "WordNet data not found") -> None:
    global _warned
    if not _warned:
        _warned = True
        warnings.warn(
            f"{problem} (run scripts/setup.sh, or python3 -m "
            "marco_asp.language.wordnet_setup): unknown words get no WordNet fallback",
            WordNetUnavailableWarning,
            stacklevel=3,
        )


def reset() -> None:
    """Forget where WordNet is and everything read from it (for tests)."""
    global _root, _located, _warned, _lemmas, _exceptions, _reader
    with _lock:
        _root, _located, _warned, _lemmas, _exceptions, _reader = (
            None,
            False,
            False,
            None,
            None,
            None,
        )
        _concept_cache.clear()
        _readings.cache_clear()


def available() -> bool:
    """True when WordNet's data files can be read."""
    return _locate() is not None


def data_dir() -> Path | None:
    """The directory WordNet is read from, or None when it is missing."""
    return _locate()


_DIGEST: dict[tuple, str] = {}


def data_digest() -> str | None:
    """sha256 over the WordNet files the front end reads (names and contents), from the
    folder it reads them from; None when WordNet is off or missing.  A copy that lacks
    a word parses a text differently, so this is part of every result-cache key.  The
    files (about 36 MB) are hashed once per process, again only when one changes."""
    root = _locate()
    if root is None:
        return None
    names = [n for n in (*REQUIRED_FILES, *OPTIONAL_FILES) if (root / n).is_file()]
    try:
        stamp = (str(root),) + tuple(
            (n, (st := os.stat(root / n)).st_size, st.st_mtime_ns) for n in names
        )
        hit = _DIGEST.get(stamp)
        if hit is None:
            h = hashlib.sha256()
            for n in names:
                h.update(n.encode() + b"\0")
                with open(root / n, "rb") as fh:
                    h.update(hashlib.file_digest(fh, "sha256").digest())
            hit = _DIGEST[stamp] = h.hexdigest()
    except OSError as exc:
        return f"unreadable: {exc.strerror}"
    return hit


# --- cheap word list: is this a word WordNet knows? -------------------------------


def _load_word_lists() -> None:
    global _lemmas, _exceptions
    root = _locate()
    lemmas: dict[str, frozenset[str] | _IndexedLemmas] = {}
    exceptions: dict[str, dict[str, tuple[str, ...]]] = {}
    if root is not None:
        try:
            _read_word_lists(root, lemmas, exceptions)
        except (OSError, UnicodeDecodeError, ValueError) as exc:
            lemmas, exceptions = {}, {}
            _warn_once(f"WordNet data in {root} unreadable ({exc})")
    _lemmas, _exceptions = lemmas, exceptions


class _IndexedLemmas:
    """The lemmas of one part of speech, looked up in the set-up's lemma index
    (:mod:`.wordnet_index`) instead of read from the index file."""

    def __init__(self, index: LemmaIndex, pos: str):
        self.index, self.pos = index, pos

    def __contains__(self, lemma) -> bool:
        return self.index.has(lemma, self.pos)


_POS_LETTER = {"noun": "n", "verb": "v", "adj": "a", "adv": "r"}


def _read_word_lists(root: Path, lemmas: dict, exceptions: dict) -> None:
    index = open_index(root)
    for pos in _SUFFIXES:
        if index is not None:
            lemmas[pos] = _IndexedLemmas(index, _POS_LETTER[pos])
        else:
            words = set()
            with open(root / f"index.{pos}", encoding="utf-8") as fp:
                for line in fp:
                    if not line.startswith(" "):  # the licence header is indented
                        words.add(line[: line.find(" ")])
            lemmas[pos] = frozenset(words)
        exc: dict[str, tuple[str, ...]] = {}
        with open(root / f"{pos}.exc", encoding="utf-8") as fp:
            for line in fp:
                inflected, *bases = line.split()
                exc[inflected] = tuple(bases)
        exceptions[pos] = exc


def base_forms(word: str) -> list[tuple[str, str]]:
    """(lemma, pos) pairs WordNet knows for ``word`` after morphy's inflection rules.

    pos is one of noun, verb, adj, adv.  Empty when WordNet is off or the word unknown.
    """
    with _lock:
        if _lemmas is None:
            _load_word_lists()
    assert _lemmas is not None and _exceptions is not None
    form = word.lower().replace(" ", "_")
    found: list[tuple[str, str]] = []
    for pos, suffixes in _SUFFIXES.items():
        known = _lemmas.get(pos, frozenset())
        candidates = [form, *_exceptions.get(pos, {}).get(form, ())]
        candidates += [form[: -len(old)] + new for old, new in suffixes if form.endswith(old)]
        for lemma in dict.fromkeys(candidates):
            if lemma and lemma in known:
                found.append((lemma, pos))
    return found


def known_word(word: str) -> bool:
    """True when WordNet has ``word`` (in any inflection) as a noun, verb, adj or adv."""
    return bool(base_forms(word))


# --- nearest concept ------------------------------------------------------------


def reader():
    """nltk's WordNetCorpusReader over the located data, loaded once; None if missing."""
    global _reader, _root
    with _lock:
        if _reader is None:
            root = _locate()
            if root is None:
                return None
            try:
                _reader = load_reader(root)
            except (OSError, ValueError, LookupError, AssertionError) as exc:
                # Damaged or foreign files: switch the fallback off rather than crash.
                _root = None
                _forget_word_lists()
                _warn_once(f"WordNet data in {root} unreadable ({exc})")
                return None
        return _reader


def _forget_word_lists() -> None:
    global _lemmas, _exceptions
    _lemmas, _exceptions = {}, {}


def _key(name: str) -> str:
    """WordNet's spelling of a lemma: lower case, underscores between words."""
    return "_".join(name.lower().replace("-", " ").split())


def _neighbours(synset, descended: bool):
    """(next synset, steps down so far) one relation away from ``synset``.

    Paths go up (hypernyms, holonyms: a mattress is part of a bed) and then at most
    one step down (hyponyms): "futon" -> mattress -> bed -> couch.  Adjectives also
    move to similar adjectives and to the nouns they derive from ("wooden" -> woody
    -> wood).
    """
    if not descended:
        for nxt in (
            synset.hypernyms()
            + synset.instance_hypernyms()
            + synset.part_holonyms()
            + synset.substance_holonyms()
        ):
            yield nxt, False
        if synset.pos() in "as":
            for nxt in synset.similar_tos():
                yield nxt, False
            for lemma in synset.lemmas():
                for related in lemma.derivationally_related_forms() + lemma.pertainyms():
                    yield related.synset(), False
        if synset.pos() == "n" and synset.min_depth() >= MIN_DEPTH_TO_DESCEND:
            for nxt in synset.hyponyms() + synset.instance_hyponyms():
                yield nxt, True


def _main_sense(wn, lemma_name: str, synset) -> bool:
    """True when ``synset`` is a main meaning of the concept word ``lemma_name``.

    That is: among its first CONCEPT_SENSES senses, in a part of speech the word is
    commonly read as ("bear" in "bear left" is a verb: a dog is no bear).
    """
    pos = "a" if synset.pos() == "s" else synset.pos()
    return synset in wn.synsets(lemma_name, pos)[:CONCEPT_SENSES] and pos in _readings(
        _key(lemma_name)
    )


def readings(word: str) -> list[str]:
    """The parts of speech (``n``, ``a``, ``v``) to read ``word`` as, likeliest first.

    A word that is itself a WordNet lemma is read only as such ("rose" the flower, not
    the past of "rise"); inflected forms are read through their base forms.  Parts of
    speech whose sense-tagged frequency (WordNet's SemCor counts) is under a quarter of
    the commonest one are dropped: "dog" is a noun, and its rare verb sense (to chase)
    must not lead to "go".
    """
    return list(_readings(_key(word)))


@lru_cache(maxsize=8192)
def _readings(form: str) -> tuple[str, ...]:
    wn = reader()
    if wn is None:
        return ()
    forms = base_forms(form)
    exact = {pos for lemma, pos in forms if lemma == form}
    wanted = exact or {pos for _, pos in forms}
    counts: dict[str, int] = {}
    for name, pos in (("noun", "n"), ("adj", "a"), ("verb", "v")):
        if name not in wanted:
            continue
        lemmas = {lemma for lemma, p in forms if p == name and (lemma == form or not exact)}
        counts[pos] = sum(
            sense.count()
            for lemma in lemmas
            for sense in wn.lemmas(lemma, pos)
            if sense.name().lower() == lemma
        )
    top = max(counts.values(), default=0)
    keep = [pos for pos, n in counts.items() if 4 * n >= top]
    return tuple(sorted(keep, key=lambda pos: -counts[pos]))  # stable: n, a, v


def concept_candidates(
    word: str, concept_words: Mapping[str, str], pos: str, max_distance: int = MAX_DISTANCE
) -> list[tuple[str, int, int]]:
    """Concepts reachable from ``word`` read as ``pos`` within ``max_distance`` steps.

    Returns (concept, distance, sense) triples, nearest first, where ``sense`` numbers
    the word's synset the path starts from (WordNet's order, commonest first).
    ``concept_words`` maps a lexicon word ("couch", "coat rack") to its concept
    ("sofa", "hatrack").
    """
    wn = reader()
    if wn is None:
        return []
    index: dict[str, str] = {_key(w): c for w, c in concept_words.items()}
    form = _key(word)
    results: dict[str, tuple[int, int]] = {}
    # Breadth-first, level by level, so a near sense of a rare reading beats a far
    # sense of a common one.  Entries: (synset, stepped down yet, sense it came from).
    senses = wn.synsets(form, pos)[:WORD_SENSES]
    frontier = [(s, False, i) for i, s in enumerate(senses)]
    seen = set(senses)
    for distance in range(max_distance + 1):
        for synset, _, sense in frontier:
            for name in synset.lemma_names():
                concept = index.get(name.lower())
                if concept is not None and concept not in results and _main_sense(wn, name, synset):
                    results[concept] = (distance, sense)
        if distance == max_distance:
            break
        next_frontier = []
        for synset, descended, sense in frontier:
            for nxt, down in _neighbours(synset, descended):
                if nxt not in seen:
                    seen.add(nxt)
                    next_frontier.append((nxt, descended or down, sense))
        frontier = next_frontier
    ranked = sorted(results.items(), key=lambda item: item[1])
    return [(concept, distance, sense) for concept, (distance, sense) in ranked]


def nearest_concept(
    word: str, concept_words: Mapping[str, str], pos: str | None = None
) -> str | None:
    """The concept of ``concept_words`` nearest to ``word`` through WordNet, or None.

    ``pos`` ("n", "a" or "v") says how the caller's grammar reads the word; by default
    the word's likeliest readings (:func:`readings`) are tried in turn, and the first
    that reaches any concept decides.  A word (or its inflection) that is itself a key
    of ``concept_words`` maps to its concept directly.

    None when WordNet is missing, the word is unknown to it, nothing is within
    :data:`MAX_DISTANCE` steps ("sky"), or two concepts are equally near through the
    same sense (an "ottoman" is as much a chair as a sofa): a guess there would be a
    coin toss, and the caller's drop-the-constituent is safer.
    """
    if not available():
        return None
    cache_key = (word.lower(), pos, frozenset(concept_words.items()))
    with _lock:
        if cache_key in _concept_cache:
            return _concept_cache[cache_key]
    result = _nearest(word, concept_words, pos)
    with _lock:
        _concept_cache[cache_key] = result
    return result


def _nearest(word: str, concept_words: Mapping[str, str], pos: str | None) -> str | None:
    index = {_key(w): c for w, c in concept_words.items()}
    form = _key(word)
    if form in index:
        return index[form]
    for lemma, _ in base_forms(form):  # an inflected concept word: "sofas"
        if lemma in index:
            return index[lemma]
    for reading in [pos] if pos else readings(form):
        candidates = concept_candidates(form, concept_words, reading)
        if candidates:
            best, distance, sense = candidates[0]
            tied = {c for c, d, s in candidates if (d, s) == (distance, sense)}
            return best if len(tied) == 1 else None
    return None
