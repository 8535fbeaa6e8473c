"""The language stage: raw route-instruction text -> the instruction model.

Three front ends behind one interface (:mod:`.frontend`): the rule grammar, which
follows MARCO's linguistic stack (``text``: sentences, tokens, numbers; ``lexicon``:
concept tags, with ``spelling`` repair and the ``wordnet`` fallback for unknown words;
``grammar``: verb-argument chunks; ``frames``: clause and phrase frames; ``modeler``:
frames -> readings of steps), and the taggers of :mod:`.tagging` (a CRF and a rule
baseline).  All three build :mod:`.instructions`' model, whose ``ParseResult`` hands
the planner the instruction facts of ``docs/facts.md`` as typed terms.
:func:`parse_text` (the grammar) never raises on a string.
"""

from __future__ import annotations

from .nltk_import import import_nltk

# before any submodule imports a part of nltk (see nltk_import)
import_nltk()

# the front ends import nltk's parts: after import_nltk, hence below it
from .frontend import FRONT_ENDS, FrontEnd, GrammarFrontEnd, get_front_end  # noqa: E402
from .instructions import ParseResult, Reading, Sentence, Step, View  # noqa: E402
from .modeler import parse_text  # noqa: E402

__all__ = [
    "FRONT_ENDS",
    "FrontEnd",
    "GrammarFrontEnd",
    "ParseResult",
    "Reading",
    "Sentence",
    "Step",
    "View",
    "get_front_end",
    "parse_text",
]
