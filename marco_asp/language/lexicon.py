"""The lexicon: YAML files under ``lexicon/`` mapping words and phrases to concepts, and
the tagger that gives every token of a sentence a (category, concept) tag.

A file holds one or more YAML documents ``{category: CAT, concepts: {id: [phrase...]}}``.
Lookup is longest-match over multi-word phrases.  A word the lexicon does not know is
tried, in order, as an inflected form ("walking" -> "walk"), through the spelling
helper's ``repair`` ("intesection" -> "intersection") and through WordNet's
``nearest_concept``; failing all three it is tagged ``UNK`` and reported.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from pathlib import Path

import yaml

from ..errors import MarcoError
from ..package import LEXICON_DIR
from . import wordnet
from .spelling import MAX_REPAIR_LENGTH, repair
from .text import digit_value, tokenize

#: files in lookup priority: when one phrase has senses in several files, the first wins
#: unless a context rule in :func:`tag` says otherwise
FILE_ORDER = (
    "conditions",
    "directions",
    "numbers",
    "verbs",
    "objects",
    "floors",
    "pictures",
    "structures",
    "function_words",
)
#: categories whose words WordNet may map unknown words onto (content words only:
#: mapping an unknown word onto "the" or "and" would only add noise)
WORDNET_CATEGORIES = ("FLOOR", "OBJ", "PIC", "PATH", "PLACE", "UNIT", "VERB")


@dataclass(frozen=True)
class Sense:
    cat: str
    concept: str


@dataclass
class Token:
    """One tagged token (or multi-word phrase) of a sentence."""

    word: str  # the word(s) as written (normalised)
    cat: str  # category: FLOOR, OBJ, VERB, PREP, ... or UNK
    concept: str  # concept id within the category ("blue", "turn", "2")
    source: str = "lexicon"  # lexicon | inflection | spelling | wordnet | digits | unknown
    senses: tuple = ()

    def __str__(self) -> str:
        return f"{self.word}/{self.cat}:{self.concept}"


class Lexicon:
    def __init__(self, directory: Path = LEXICON_DIR):
        self.directory = Path(directory)
        self.phrases: dict[tuple[str, ...], list[Sense]] = {}
        self.max_len = 1
        names = [n for n in FILE_ORDER if (self.directory / f"{n}.yaml").exists()]
        names += sorted(p.stem for p in self.directory.glob("*.yaml") if p.stem not in names)
        if not names:
            raise MarcoError(f"{self.directory}: no lexicon files (*.yaml)")
        for name in names:
            self._load(self.directory / f"{name}.yaml")
        self.vocabulary = sorted({p[0] for p in self.phrases if len(p) == 1 and p[0].isalpha()})
        #: words that occur inside some phrase ("coat" of "coat rack"): not unknown
        self.phrase_words = {w for p in self.phrases for w in p}

    def _load(self, path: Path) -> None:
        try:
            docs = list(yaml.safe_load_all(path.read_text()))
        except (OSError, yaml.YAMLError) as exc:
            raise MarcoError(f"{path}: cannot read lexicon file: {str(exc).splitlines()[0]}")
        for n, doc in enumerate(docs, 1):
            if (
                not isinstance(doc, dict)
                or "category" not in doc
                or not isinstance(doc.get("concepts"), dict)
            ):
                raise MarcoError(f"{path}: document {n} needs 'category' and a 'concepts' mapping")
            cat = str(doc["category"])
            for concept, phrases in doc["concepts"].items():
                if isinstance(concept, bool):
                    raise MarcoError(f"{path}: {cat}: concept {concept!r} must be quoted")
                if not isinstance(phrases, list):
                    raise MarcoError(f"{path}: {cat}/{concept}: phrases must be a list")
                for phrase in phrases:
                    if not isinstance(phrase, (str, int)) or isinstance(phrase, bool):
                        # YAML reads a bare on/off/yes/no as a boolean: it must be quoted
                        raise MarcoError(
                            f"{path}: {cat}/{concept}: phrase {phrase!r} is not a "
                            f'string (quote words like "on", "no")'
                        )
                    words = tuple(tokenize(str(phrase)))
                    if not words:
                        raise MarcoError(f"{path}: {cat}/{concept}: empty phrase {phrase!r}")
                    senses = self.phrases.setdefault(words, [])
                    sense = Sense(cat, str(concept))
                    if sense not in senses:
                        senses.append(sense)
                    self.max_len = max(self.max_len, len(words))

    def concept_words(self, categories=WORDNET_CATEGORIES) -> dict[str, str]:
        """Single lexicon words -> "CAT:concept" ids (for the WordNet fallback)."""
        out = {}
        for words, senses in self.phrases.items():
            if len(words) == 1 and senses[0].cat in categories:
                out[words[0]] = f"{senses[0].cat}:{senses[0].concept}"
        return out

    def lookup(self, word: str) -> list[Sense] | None:
        return self.phrases.get((word,))


@functools.lru_cache(maxsize=1)
def default_lexicon() -> Lexicon:
    return Lexicon()


def _inflections(word: str):
    """Candidate base forms of an inflected word, most likely first."""
    if word.endswith("ies") and len(word) > 4:
        yield word[:-3] + "y"
    for suffix in ("s", "es", "ed", "d", "ing", "ly", "er", "ers"):
        if word.endswith(suffix) and len(word) - len(suffix) >= 3:
            base = word[: -len(suffix)]
            yield base
            if suffix in ("ed", "ing") and len(base) > 2 and base[-1] == base[-2]:
                yield base[:-1]  # "stopped" -> "stop"
            if suffix in ("ed", "ing", "er"):
                yield base + "e"  # "moving" -> "move"


@functools.lru_cache(maxsize=1)
def _helpers():
    """The spelling helper's ``repair``, and WordNet's ``nearest_concept`` where
    WordNet's data is installed (None otherwise)."""
    nearest = None
    try:
        if wordnet.available():
            nearest = wordnet.nearest_concept
    except Exception:  # noqa: BLE001 - a broken WordNet install only switches the fallback off
        nearest = None
    return repair, nearest


@functools.lru_cache(maxsize=4096)
def _resolve_unknown(word: str) -> tuple[str, str] | None:
    """(resolved word or "CAT:concept", source) for a word not in the lexicon, or None."""
    lex = default_lexicon()
    for base in _inflections(word):
        if lex.lookup(base):
            return base, "inflection"
    if len(word) > MAX_REPAIR_LENGTH:
        return None  # no lexicon or WordNet word is that long (spelling.MAX_REPAIR_LENGTH)
    repair, nearest = _helpers()
    if repair is not None and len(word) >= 3:
        try:
            fixed = repair(word, lex.vocabulary)
        except Exception:  # noqa: BLE001 - a failed repair leaves the word unknown
            fixed = None
        if fixed and lex.lookup(fixed):
            return fixed, "spelling"
    if nearest is not None and len(word) >= 3:
        try:
            cid = nearest(word, lex.concept_words())
        except Exception:  # noqa: BLE001 - a failed WordNet look-up leaves the word unknown
            cid = None
        if cid and ":" in cid:
            return cid, "wordnet"
    return None


def tag(words: list[str], lexicon: Lexicon | None = None) -> list[Token]:
    """Tag a token list: longest lexicon phrase first, then unknown-word fallbacks."""
    lex = lexicon or default_lexicon()
    # resolve unknown single words first so that repaired words can join phrases
    # ("coat rak" -> "coat rack")
    norm: list[tuple[str, str]] = []
    for w in words:
        if w == "," or digit_value(w) or lex.lookup(w) or w in lex.phrase_words:
            norm.append((w, "lexicon"))
            continue
        resolved = _resolve_unknown(w)
        if resolved is None:
            norm.append((w, "unknown"))
        elif resolved[1] == "wordnet":
            norm.append((resolved[0], "wordnet"))
        else:
            norm.append((resolved[0], resolved[1]))
    tokens: list[Token] = []
    i = 0
    while i < len(norm):
        w, source = norm[i]
        if w == ",":
            tokens.append(Token(",", "COMMA", ",", "lexicon"))
            i += 1
            continue
        dv = digit_value(w)
        if dv and dv[0] == "NUM" and i + 1 < len(words) and words[i + 1] in ("times", "time"):
            # "walk forward 3 times": digits with "times" repeat, like "three times"
            tokens.append(Token(f"{w} {words[i + 1]}", "TIMES", str(dv[1]), "digits"))
            i += 2
            continue
        if dv:
            tokens.append(Token(w, dv[0], str(dv[1]), "digits"))
            i += 1
            continue
        if source == "wordnet":
            cat, concept = w.split(":", 1)
            tokens.append(Token(words[i], cat, concept, "wordnet"))
            i += 1
            continue
        if source == "unknown":
            tokens.append(Token(w, "UNK", w, "unknown"))
            i += 1
            continue
        match = None
        for n in range(min(lex.max_len, len(norm) - i), 0, -1):
            seq = tuple(x for x, _ in norm[i : i + n])
            if seq in lex.phrases and all(
                s not in ("unknown", "wordnet") for _, s in norm[i : i + n]
            ):
                match = (n, seq, lex.phrases[seq])
                break
        if match is None:  # a word known only inside phrases ("coat" without "rack")
            tokens.append(Token(w, "UNK", w, "unknown"))
            i += 1
            continue
        n, seq, senses = match
        written = " ".join(words[i : i + n])
        tokens.append(
            Token(
                written,
                senses[0].cat,
                senses[0].concept,
                source if n == 1 else "lexicon",
                tuple(senses),
            )
        )
        i += n
    _disambiguate(tokens)
    return tokens


#: words that count what follows them ("another section", "one more section")
_COUNT_WORDS = {"another", "more", "each", "every"}
_NOMINAL = {"UNIT", "PATH", "PLACE", "FLOOR", "FLOORN", "OBJ", "PIC", "PICN", "DIR", "MOD", "ORD"}


def _sense(tok: Token, cat: str) -> bool:
    """Switch ``tok`` to its sense in ``cat`` if it has one."""
    for s in tok.senses:
        if s.cat == cat:
            tok.cat, tok.concept = s.cat, s.concept
            return True
    return False


def _disambiguate(tokens: list[Token]) -> None:
    """Context rules for the few words with senses in several categories."""
    for i, tok in enumerate(tokens):
        prev = tokens[i - 1] if i else None
        nxt = tokens[i + 1] if i + 1 < len(tokens) else None
        w = tok.word
        if w == "one":
            # "one segment", "position one" are counts; "the blue one" is a pronoun
            if (
                (nxt and nxt.cat in _NOMINAL)
                or (prev and prev.cat == "POSN")
                or nxt is None
                and prev
                and prev.cat == "BE"
            ):
                _sense(tok, "NUM")
            else:
                _sense(tok, "PRON")
        elif w == "once":
            # "once you reach the end, ..." is a condition; "walk forward once" a count
            at_start = prev is None or prev.cat in ("COMMA", "CONJ")
            if at_start and nxt is not None and nxt.cat in ("PRON", "DET", "BE", "PREP", "VERB"):
                _sense(tok, "PREP")
            else:
                _sense(tok, "TIMES")
        elif w == "next":
            if nxt is not None and nxt.cat in _NOMINAL - {"MOD"}:
                _sense(tok, "ORD")
            else:
                _sense(tok, "CONJ")
        elif tok.cat in ("UNIT", "PLACE") and {s.cat for s in tok.senses} >= {"UNIT", "PLACE"}:
            # "two sections", "another section" are counted segments; "the section with
            # the butterflies", "the brick section" a region
            counted = prev is not None and (prev.cat in ("NUM", "ORD") or prev.word in _COUNT_WORDS)
            _sense(tok, "UNIT" if counted else "PLACE")
        elif tok.cat == "VERB" and tok.concept == "go" and w in ("keep", "pass", "passes"):
            pass
