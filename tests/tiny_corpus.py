"""A corpus folder of invented instructions on a map small enough to draw, for the tests
of the commands that read corpus files (evaluate, ablate, compare, report, coverage,
train-crf, compare-front-ends) where the SAIL corpus is not needed, or absent.

The map, in SAIL's XML (headings: 0 towards y-1, 90 towards x+1, 180 towards y+1)::

    (0,0) --blue-- (1,0) lamp --blue-- (2,0)
                     | wood
                   (1,1)

``write_corpus(folder, names)`` writes it as ``sail/maps/map-NAME.xml`` for each name,
with ``sail/SingleSentence.NAME.xml`` and ``sail/Paragraph.NAME.xml`` on it: the layout
of ``../shared/corpus`` (compare-front-ends wants the names ``grid`` and ``l``).

``write_tiny(folder)`` writes the smallest map and corpus of the safety tests::

    (0,0) --blue-- (1,0)        position 1 at (0,0), a lamp at (1,0)

as ``tiny.yaml`` with one sentence, "turn left", from (0,0) facing 90: the gold pose (0,0,0).
"""

from __future__ import annotations

from pathlib import Path

MAP_XML = """<map name="{name}" xplus="90" xminus="270" yminus="0" yplus="180">
  <node x="0" y="0" item="" /> <node x="1" y="0" item="lamp" /> <node x="2" y="0" item="" />
  <node x="1" y="1" item="" />
  <edge node1="0,0" node2="1,0" wall="" floor="blue" />
  <edge node1="1,0" node2="2,0" wall="" floor="blue" />
  <edge node1="1,0" node2="1,1" wall="" floor="wood" />
</map>
"""

#: single sentences: (text, gold path)
SENTENCES = [
    ("walk forward one block", [(0, 0, 90), (1, 0, 90)]),
    ("turn right", [(1, 0, 90), (1, 0, 180)]),
    ("go to the lamp and turn right", [(0, 0, 90), (1, 0, 90), (1, 0, 180)]),
    ("walk forward two blocks", [(0, 0, 90), (1, 0, 90), (2, 0, 90)]),
    ("turn left", [(1, 1, 0), (1, 1, 270)]),
]
#: paragraphs: (text, gold path); the start heading is unknown (-1)
PARAGRAPHS = [
    (
        "go to the lamp. turn right. walk forward one block.",
        [(0, 0, -1), (0, 0, 90), (1, 0, 90), (1, 0, 180), (1, 1, 180)],
    ),
    ("walk to the end of the hall.", [(0, 0, -1), (0, 0, 90), (1, 0, 90), (2, 0, 90)]),
]


def _poses(path) -> str:
    return "[" + ", ".join(f"({x}, {y}, {h})" for x, y, h in path) + "]"


def write_corpus(folder: Path, names=("tiny",)) -> Path:
    """The corpus folder (holding ``sail/``) written under ``folder``; returns ``folder``."""
    sail = folder / "sail"
    (sail / "maps").mkdir(parents=True, exist_ok=True)
    for name in names:
        title = name.capitalize()
        (sail / "maps" / f"map-{name}.xml").write_text(MAP_XML.format(name=title))
        single = "".join(
            f'  <example id="1-{i}" map="{title}">'
            f'<instruction filename="Cleaned-ABC_{title}0_1_2_Dirs_1.txt">{text}</instruction>'
            f"<path>{_poses(path)}</path></example>\n"
            for i, (text, path) in enumerate(SENTENCES, 1)
        )
        (sail / f"SingleSentence.{name}.xml").write_text(f"<examples>\n{single}</examples>\n")
        paragraphs = "".join(
            f'  <example id="{i}" map="{title}" start="({path[0][0]}, {path[0][1]})"'
            f' end="({path[-1][0]}, {path[-1][1]})">'
            f'<instruction filename="Cleaned-ABC_{title}0_1_2_Dirs_1.txt">{text}</instruction>'
            f"<path>{_poses(path)}</path></example>\n"
            for i, (text, path) in enumerate(PARAGRAPHS, 1)
        )
        (sail / f"Paragraph.{name}.xml").write_text(f"<examples>\n{paragraphs}</examples>\n")
    return folder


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
