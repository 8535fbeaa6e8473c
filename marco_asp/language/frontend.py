"""The front ends: the one interface by which a text becomes the instruction model.

A :class:`FrontEnd` has a ``name``, the rule ``modules`` it brings to the planner (a
tagger's decoding module) and ``parse(text) -> ParseResult``.  Three are registered
(:data:`FRONT_ENDS`): ``grammar``, the rule grammar of :mod:`.modeler` (MARCO's
linguistic stack; the default), and the taggers ``crf`` and ``baseline`` of
:mod:`.tagging` (``docs/crf.md``).  All three build the same model
(:mod:`.instructions`), so the follower treats them alike.
"""

from __future__ import annotations

import functools
from typing import Protocol

from ..errors import MarcoError
from .instructions import ParseResult
from .modeler import parse_text
from .tagging.tagger import DECODING_MODULES, BaselineFrontEnd, CrfFrontEnd

#: the front ends by name, the default first
FRONT_ENDS = ("grammar", "crf", "baseline")
#: texts whose grammar parse is kept per process (a paragraph is followed from four
#: start headings, and an ablation follows every text once per variant)
GRAMMAR_CACHE = 512


class FrontEnd(Protocol):
    """What the follower needs of a front end."""

    #: the name it is registered under (FRONT_ENDS)
    name: str
    #: the rule modules (asp/NAME.lp) it brings to the planner
    modules: tuple[str, ...]

    def parse(self, text: str) -> ParseResult:
        """The instruction model of ``text`` (any string; never raises on one)."""
        ...


@functools.lru_cache(maxsize=GRAMMAR_CACHE)
def _grammar_parse(text: str) -> ParseResult:
    return parse_text(text)


class GrammarFrontEnd:
    """The rule grammar: tokens, lexicon, chunk grammar, frames, modeler
    (:func:`marco_asp.language.modeler.parse_text`); parses are kept by text."""

    name = "grammar"
    modules: tuple[str, ...] = ()

    def parse(self, text: str) -> ParseResult:
        return _grammar_parse(text)


def front_end_modules(name: str) -> tuple[str, ...]:
    """The rule modules the front end ``name`` brings (without building it: a CRF front
    end loads its model file)."""
    check_front_end(name)
    return () if name == "grammar" else DECODING_MODULES


def check_front_end(name: str) -> None:
    """MarcoError naming the known front ends unless ``name`` is one."""
    if name not in FRONT_ENDS:
        raise MarcoError(f"unknown front end '{name}' (known: {', '.join(FRONT_ENDS)})")


def get_front_end(name: str = "grammar", crf_model=None) -> FrontEnd:
    """The front end ``name``; ``crf`` needs ``crf_model``, the path of a model file
    (``marco-asp train-crf``)."""
    check_front_end(name)
    if name == "baseline":
        return BaselineFrontEnd()
    if name == "crf":
        if not crf_model:
            raise MarcoError(
                "--front-end crf needs --crf-model PATH (train one with marco-asp train-crf)"
            )
        return CrfFrontEnd(crf_model)
    return GrammarFrontEnd()
