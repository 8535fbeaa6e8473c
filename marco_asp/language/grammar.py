"""Verb-argument structure: a cascade of chunk grammars over the lexicon's tags.

Stage NP groups determiners, counts, modifiers and nouns ("the second red brick hall");
stage DIRP a counted direction ("the second left"); stage PP a condition word with its
object ("until the end", "to your left"); stage VP a verb with the arguments after it.
What is left at top level (conditions before the verb, "you should see ...", bare
phrases) is read by :mod:`.frames`.

The grammar is nltk's ``RegexpParser`` cascade; its trees are ``nltk.Tree`` objects.
"""

from __future__ import annotations

import functools

from .lexicon import Token

GRAMMAR = r"""
NP:   {<DET>?<ORD|NUM>?<MOD|NEG>*<FLOOR|FLOORN|PATH|PLACE|OBJ|PIC|PICN|UNIT|MOD>*<FLOOR|FLOORN|PATH|PLACE|OBJ|PIC|PICN|UNIT>}
      {<POSN><NUM|ORD>?}
      {<NUM><POSN>}
DIRP: {<DET>?<ORD|NUM>?<DIR>}
PP:   {<PREP>+<DET>?<NP|DIRP|SIDE|PRON|NUM>}
      {<SIDE>}
VP:   {<VERB><PRON>?<DIRP|NP|PP|TIMES|NUM|ENDPHRASE|TEEPHRASE>*}
"""


@functools.lru_cache(maxsize=1)
def parser():
    from nltk.chunk.regexp import RegexpParser

    return RegexpParser(GRAMMAR)


def chunk(tokens: list[Token]):
    """The chunk tree (an ``nltk.Tree``) of a tagged clause; leaves are (index, category)
    pairs."""
    leaves = [(str(i), t.cat) for i, t in enumerate(tokens)]
    if not leaves:
        from nltk.tree import Tree

        return Tree("S", [])
    return parser().parse(leaves)
