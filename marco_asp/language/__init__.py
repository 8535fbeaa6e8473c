"""The language front end: raw route-instruction text -> compound action specifications.

``parse_text(text)`` never raises on a string; it returns a :class:`ParseResult` whose
``facts()`` are the instruction facts of ``docs/facts.md``.  The submodules follow
MARCO's linguistic stack: ``text`` (sentences, tokens, numbers), ``lexicon`` (concept
tags), ``grammar`` (verb-argument chunks), ``frames`` (clause and phrase frames) and
``modeler`` (frames -> steps -> facts).  ``spelling`` and ``wordnet`` (repair and
fallback for unknown words) are written separately and imported lazily.
"""

from __future__ import annotations

from .nltk_import import import_nltk

# before any submodule imports a part of nltk (see nltk_import)
import_nltk()


def parse_text(text):
    """Model ``text`` (any string) as sentences, readings and steps; see :mod:`.modeler`."""
    from .modeler import parse_text as _parse_text

    return _parse_text(text)


__all__ = ["parse_text"]
