"""Text handling: clean raw text, split it into sentences, tokenise, read numbers.

Works on any string: non-ASCII letters are folded to ASCII, markup and control
characters are dropped, and very long inputs are cut into sentences of bounded length
so that later stages stay fast.  Nothing here raises.
"""

from __future__ import annotations

import re
import unicodedata

#: a sentence longer than this (in tokens) is cut: no real instruction is that long, and
#: the chunker's cost grows with length
MAX_SENTENCE_TOKENS = 80
#: the largest number read as one ("walk 3 blocks", "position 5", "the 2nd hall"): a
#: count of segments or a position beyond the places any map may have (limits.MAX_PLACES)
#: means nothing on a map, and beyond 2**31 clingo has no integer for it
MAX_NUMBER = 1000

_TAG = re.compile(r"<[^>]{0,200}>")
_CONTROL = re.compile(r"[\x00-\x08\x0b-\x1f\x7f]")
#: sentence ends: . ! ? ; and line breaks (commas stay inside: they join clauses)
#: (a full stop before a digit ends a sentence too, "take the 1st rt. 1st lft", except
#: after an abbreviation: "pos. 5", "no. 5")
_SENTENCE_END = re.compile(
    r"[!?;]+|\.+(?!\s*\d)"
    r"|(?<![Pp]os)(?<![Nn]o)(?<![Nn]um)(?<![Pp]t)(?<!\d)\.+(?=\s*\d)|[\r\n]+"
)
_TOKEN = re.compile(r"\d+(?:st|nd|rd|th)?|[a-z]+|,")
_CONTRACTIONS = [
    (re.compile(r"\b(\w+)n't\b"), r"\1 not"),
    (re.compile(r"\bcan't\b"), "can not"),
    (re.compile(r"\b(\w+)'ll\b"), r"\1 will"),
    (re.compile(r"\b(\w+)'re\b"), r"\1 are"),
    (re.compile(r"\b(\w+)'ve\b"), r"\1 have"),
    (re.compile(r"\b(that|it|there|here|what|where|this)'s\b"), r"\1 is"),
]
_ORDINAL_DIGITS = re.compile(r"^(\d+)(st|nd|rd|th)$")


def clean(text: str) -> str:
    """Fold to ASCII, drop markup and control characters, unify quotes and dashes."""
    if not isinstance(text, str):
        text = str(text)
    text = _TAG.sub(" ", text)
    text = text.replace("\u2019", "'").replace("\u2018", "'").replace("`", "'")
    text = unicodedata.normalize("NFKD", text).encode("ascii", "ignore").decode("ascii")
    text = _CONTROL.sub(" ", text)
    text = re.sub(r"&[a-z]+;|&#\d+;", " ", text)
    return text


def split_sentences(text: str) -> list[str]:
    """Split cleaned text into sentence strings (empty pieces dropped)."""
    text = clean(text)
    pieces = [p.strip() for p in _SENTENCE_END.split(text)]
    out = []
    for piece in pieces:
        if not piece or not re.search(r"[A-Za-z0-9]", piece):
            continue
        out += [" ".join(words) for words in _bounded(piece.split())]
    return out


#: words a clause begins with, where a runaway sentence is best cut ("... turn left |
#: and turn left ...")
_CLAUSE_OPENERS = frozenset(("and", "then", "or", "but"))


def _bounded(words: list[str]) -> list[list[str]]:
    """A runaway "sentence" (no punctuation in a huge text) cut into pieces of at most
    MAX_SENTENCE_TOKENS words, each cut between clauses where the second half of the
    piece has a clause boundary (before "and"/"then"/..., after a comma), so that no
    clause is split in two ("turn | left" would lose its direction)."""
    pieces = []
    start = 0
    while len(words) - start > MAX_SENTENCE_TOKENS:
        end = start + MAX_SENTENCE_TOKENS
        for cut in range(end, start + MAX_SENTENCE_TOKENS // 2, -1):
            if words[cut].lower() in _CLAUSE_OPENERS or words[cut - 1].endswith(","):
                end = cut
                break
        pieces.append(words[start:end])
        start = end
    pieces.append(words[start:])
    return pieces


def tokenize(sentence: str) -> list[str]:
    """Lower-case word tokens, digits and commas; hyphens and slashes split words."""
    s = clean(sentence).lower()
    for pattern, repl in _CONTRACTIONS:
        s = pattern.sub(repl, s)
    s = s.replace("'", " ")
    s = re.sub(r"[-/_]", " ", s)
    s = re.sub(r"(?<=[a-z]),(?=[a-z])", " , ", s)  # "hall,facing"
    return _TOKEN.findall(s)


def digit_value(token: str) -> tuple[str, int] | None:
    """("NUM", 2) for "2", ("ORD", 2) for "2nd"; None for other tokens, and for numbers
    above :data:`MAX_NUMBER` (the sentence is then modelled without them)."""
    if token.isdigit():
        kind, digits = "NUM", token
    else:
        m = _ORDINAL_DIGITS.match(token)
        if not m:
            return None
        kind, digits = "ORD", m.group(1)
    # the length first: int() of a 5,000-digit token is refused by Python itself
    if len(digits) > len(str(MAX_NUMBER)) or int(digits) > MAX_NUMBER:
        return None
    return kind, int(digits)
