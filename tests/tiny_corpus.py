"""The smallest map and corpus the command tests run on (the safety tests of issue 23):

    (0,0) --blue-- (1,0)        position 1 at (0,0), a lamp at (1,0)

and one sentence, "turn left", from (0,0) facing 90: the gold pose (0,0,0).
"""

from __future__ import annotations

from pathlib import Path

TINY_YAML = (
    "name: tiny\nplaces:\n  - {at: [0, 0], position: 1}\n  - {at: [1, 0], object: lamp}\n"
    "segments:\n  - {from: [0, 0], to: [1, 0], floor: blue}\n"
)
CORPUS = (
    '<examples><example id="1-1" map="tiny"><instruction>turn left</instruction>'
    "<path>[(0, 0, 90), (0, 0, 0)]</path></example></examples>\n"
)


def write_tiny(folder: Path) -> Path:
    """Write tiny.yaml and SingleSentence.tiny.xml into ``folder``; the corpus file."""
    (folder / "tiny.yaml").write_text(TINY_YAML, encoding="utf-8")
    corpus = folder / "SingleSentence.tiny.xml"
    corpus.write_text(CORPUS, encoding="utf-8")
    return corpus
