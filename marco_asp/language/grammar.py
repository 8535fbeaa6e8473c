"""Verb-argument structure: a cascade of chunk grammars over the lexicon's tags.

Stage NP groups determiners, counts, modifiers and nouns ("the second red brick hall");
stage DIRP a counted direction ("the second left"); stage PP a condition word with its
object ("until the end", "to your left"); stage VP a verb with the arguments after it.
What is left at top level (conditions before the verb, "you should see ...", bare
phrases) is read by :mod:`.frames`.

The grammar is written in nltk's ``RegexpParser`` notation and is applied the way nltk
applies it (each stage's rules rewrite a ``<TAG><TAG>...`` string, marking chunks with
braces outside existing chunks), but by the few lines of :class:`CascadeChunker`
instead of nltk itself: importing nltk costs about 3 s (it pulls in scipy), which was
most of the front end's start-up.  ``tests/test_language_grammar.py`` checks that both
give the same trees on the whole corpus.
"""

from __future__ import annotations

import functools
import re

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


class Tree(list):
    """A chunk: a labelled list of children (leaves are (index, category) pairs, or
    nested chunks).  The subset of ``nltk.Tree`` that :mod:`.frames` uses."""

    def __init__(self, node_label: str, children=()):
        super().__init__(children)
        self._label = node_label

    def label(self) -> str:
        return self._label

    def leaves(self) -> list:
        out = []
        for child in self:
            if isinstance(child, Tree):
                out.extend(child.leaves())
            else:
                out.append(child)
        return out

    def __repr__(self) -> str:
        return f"({self._label} {' '.join(map(repr, self))})"


#: outside any existing chunk: no closing brace before the next opening one (nltk's
#: ChunkString.IN_STRIP_PATTERN)
_OUTSIDE_CHUNK = r"(?=[^\}]*(\{|$))"


def _tag_regex(pattern: str) -> str:
    """nltk's tag_pattern2re_pattern for patterns without '.': '<' and '>' become
    groups, so that '<A|B>?' repeats or alternates whole tags."""
    pattern = re.sub(r"\s", "", pattern)
    return pattern.replace("<", "(<(").replace(">", ")>)")


class CascadeChunker:
    """Chunk stages applied in order, each over the previous stage's output."""

    def __init__(self, grammar: str):
        self.stages: list[tuple[str, list[re.Pattern]]] = []
        label = None
        for line in grammar.splitlines():
            line = line.split("#", 1)[0].strip()
            if not line:
                continue
            if ":" in line.split("{", 1)[0]:
                label, line = (x.strip() for x in line.split(":", 1))
                self.stages.append((label, []))
            for rule in re.findall(r"\{([^{}]*)\}", line):
                self.stages[-1][1].append(
                    re.compile(f"(?P<chunk>{_tag_regex(rule)}){_OUTSIDE_CHUNK}"))

    def parse(self, leaves: list) -> Tree:
        pieces = list(leaves)
        for label, rules in self.stages:
            pieces = self._stage(pieces, label, rules)
        return Tree("S", pieces)

    @staticmethod
    def _stage(pieces: list, label: str, rules: list[re.Pattern]) -> list:
        if not pieces:
            return pieces
        tags = [p.label() if isinstance(p, Tree) else p[1] for p in pieces]
        s = "<" + "><".join(tags) + ">"
        for rule in rules:
            s = rule.sub(r"{\g<chunk>}", s).replace("{}", "")
        out, index, inside = [], 0, False
        for part in re.split("[{}]", s):
            n = part.count("<")
            group = pieces[index:index + n]
            if inside:
                out.append(Tree(label, group))
            else:
                out.extend(group)
            index += n
            inside = not inside
        return out


@functools.lru_cache(maxsize=1)
def parser() -> CascadeChunker:
    return CascadeChunker(GRAMMAR)


def chunk(tokens: list[Token]) -> Tree:
    """The chunk tree of a tagged clause; leaves are (index, category) pairs."""
    return parser().parse([(str(i), t.cat) for i, t in enumerate(tokens)])
