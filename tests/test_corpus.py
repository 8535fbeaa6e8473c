"""Corpus loaders on the real development corpus and on small malformed files."""

from __future__ import annotations

from pathlib import Path

import pytest

from marco_asp.errors import CorpusError
from marco_asp.world.corpus import load_corpus, parse_name

DIRECTORS = {"EDA", "EMWC", "KLS", "KXP", "TJS", "WLH"}


@pytest.fixture(scope="module")
def sail(corpus_dir):
    d = corpus_dir / "sail"
    return {
        name: load_corpus(d / f"{name}.xml")
        for name in ("Paragraph.grid", "Paragraph.l", "SingleSentence.grid", "SingleSentence.l")
    }


@pytest.fixture(scope="module")
def oracle(corpus_dir):
    files = sorted((corpus_dir / "oracle").glob("*.ccgsettrc"))
    assert files, "no oracle files"
    return {f.name: load_corpus(f) for f in files}


def test_sail_counts_kinds_and_maps(sail):
    counts = {name: len(items) for name, items in sail.items()}
    assert counts == {
        "Paragraph.grid": 225,
        "Paragraph.l": 237,
        "SingleSentence.grid": 874,
        "SingleSentence.l": 1070,
    }
    for name, items in sail.items():
        kind = "paragraph" if name.startswith("Paragraph") else "single"
        assert {i.kind for i in items} == {kind}
        assert {i.map for i in items} == {name.split(".")[1]}
        assert {i.director for i in items} == DIRECTORS
        assert all(i.text and i.text == " ".join(i.text.split()) for i in items)


def test_sail_paragraph_entry(sail):
    ins = next(i for i in sail["Paragraph.grid"] if i.id == "2")
    assert (ins.start, ins.end, ins.start_heading, ins.end_heading) == ((3, 5), (1, 9), None, None)
    assert (ins.director, ins.start_position, ins.end_position) == ("WLH", 4, 7)
    assert ins.filename == "Cleaned-WLH_Grid0_4_7_Dirs_1.txt"
    assert ins.path[0] == (3, 5, -1) and ins.path[-1] == (1, 9, 180)
    assert ins.text.startswith("face the octagon carpet. move until")
    assert ins.sentences == [ins.text]


def test_sail_single_entries(sail):
    by_id = {i.id: i for i in sail["SingleSentence.l"]}
    first = by_id["3-1"]
    assert first.start == (23, 18) and first.start_heading is None
    assert first.end == (21, 21) and first.end_heading == 0
    second = by_id["11-2"]
    assert second.start_heading == 0 and second.end_heading == 270
    # the first sentence of a paragraph has an unknown start heading (and, where the
    # first sentence moves nowhere, the second: 300-2 and 828-2)
    unknown = [i for i in sail["SingleSentence.l"] if i.start_heading is None]
    assert len(unknown) == 238
    assert sorted(i.id for i in unknown if not i.id.endswith("-1")) == ["300-2", "828-2"]


def test_oracle_counts_and_fields(oracle, grid_map):
    assert sum(len(items) for items in oracle.values()) == 325
    everything = [i for items in oracle.values() for i in items]
    assert {i.map for i in everything} == {"grid", "l"}
    assert {i.director for i in everything} == DIRECTORS
    assert all(
        i.kind == "paragraph" and i.rating is not None and 1 <= i.rating <= 6 for i in everything
    )
    assert all(len(i.sentences) == len(i.implicit) >= 1 for i in everything)
    marks = sum(a.endswith("[I]") for i in everything for acts in i.implicit for a in acts)
    assert marks == 155 + 206 + 52  # FORWARD[I], LEFT[I], RIGHT[I] in the files

    ins = oracle["dev-fold0.ccgsettrc"][0]
    assert ins.id == "EDA_Grid0_5_3_Dirs_1" and ins.director == "EDA"
    assert (ins.rating, ins.human_success) == (4.6, 0.8)
    assert (ins.start_position, ins.end_position) == (5, 3)
    assert ins.start == (1, 11) and ins.start_heading == 0
    assert ins.end == grid_map.positions[3] == (0, 9)
    assert ins.sentences == [
        "turn so that the walls are on your right and back",
        "walk forward once",
        "turn right",
        "walk forward twice",
    ]
    assert ins.implicit == [["LEFT"], ["FORWARD"], ["RIGHT"], ["FORWARD", "FORWARD"]]
    assert ins.path == [(1, 11, 0), (1, 11, 270), (0, 11, 270), (0, 11, 0), (0, 10, 0), (0, 9, 0)]


def test_oracle_start_is_named_start_position(oracle, grid_map, l_map):
    maps = {"grid": grid_map, "l": l_map}
    for items in oracle.values():
        for ins in items:
            assert maps[ins.map].positions[ins.start_position] == ins.start, ins.id


def test_parse_name():
    assert parse_name("Cleaned-WLH_Grid0_4_7_Dirs_1.txt") == ("WLH", 4, 7)
    assert parse_name("EMWC_L0_5_4_Dirs_1") == ("EMWC", 5, 4)
    assert parse_name("whatever") == ("", None, None)


# -- malformed input -----------------------------------------------------------------

GOOD_EXAMPLE = """  <example end="(1, 9)" id="{id}" map="Grid" start="(3, 5)">
    <instruction filename="Cleaned-WLH_Grid0_4_7_Dirs_1.txt">{text}</instruction>
    <path>{path}</path>
  </example>"""


def _sail(tmp_path: Path, name: str, body: str) -> Path:
    p = tmp_path / name
    p.write_text(f'<?xml version="1.0"?>\n<examples>\n{body}\n</examples>\n')
    return p


def _expect_error(path: Path, *words: str, maps_dir=None) -> str:
    with pytest.raises(CorpusError) as err:
        load_corpus(path, maps_dir)
    msg = str(err.value)
    assert "\n" not in msg and str(path) in msg, msg
    for w in words:
        assert w in msg, msg
    return msg


def test_small_good_sail_file(tmp_path):
    p = _sail(
        tmp_path,
        "Paragraph.tiny.xml",
        GOOD_EXAMPLE.format(
            id="7", text=" walk \n  on ", path="[(3, 5, -1), (3, 5, 180), (3, 6, 180)]"
        ),
    )
    (ins,) = load_corpus(p)
    assert ins.text == "walk on" and ins.kind == "paragraph" and ins.path[-1] == (3, 6, 180)


@pytest.mark.parametrize(
    "path_text, words",
    [
        ("[(3, 5, -1), (3, 5, 45)]", ["entry 7", "pose 1", "heading"]),
        ("[(3, 5, 0), (3, 5, -1)]", ["entry 7", "pose 1"]),
        ("[(3, 5)]", ["entry 7", "no heading"]),
        ("[(3, 5, 0), oops]", ["entry 7", "oops"]),
        ("(3, 5, 0)", ["entry 7", "bad path"]),
        ("[]", ["entry 7", "empty path"]),
    ],
)
def test_malformed_sail_path(tmp_path, path_text, words):
    p = _sail(tmp_path, "Paragraph.bad.xml", GOOD_EXAMPLE.format(id="7", text="go", path=path_text))
    _expect_error(p, *words)


def test_malformed_sail_entries(tmp_path):
    ok_path = "[(3, 5, -1), (3, 5, 180)]"
    p = _sail(tmp_path, "Paragraph.a.xml", GOOD_EXAMPLE.format(id="", text="go", path=ok_path))
    _expect_error(p, "entry #1", "missing id")
    p = _sail(tmp_path, "Paragraph.b.xml", GOOD_EXAMPLE.format(id="4", text="  ", path=ok_path))
    _expect_error(p, "entry 4", "instruction")
    body = GOOD_EXAMPLE.format(id="4", text="go", path=ok_path)
    p = _sail(tmp_path, "Paragraph.c.xml", body + "\n" + body)
    _expect_error(p, "entry 4", "duplicate id")
    p = _sail(tmp_path, "Paragraph.d.xml", body.replace(' end="(1, 9)"', ""))
    _expect_error(p, "entry 4", "missing end")
    p = _sail(tmp_path, "Paragraph.e.xml", body.replace('start="(3, 5)"', 'start="(3; 5)"'))
    _expect_error(p, "entry 4", "bad start")
    p = _sail(tmp_path, "Paragraph.f.xml", body.replace('start="(3, 5)"', 'start="(2, 5)"'))
    _expect_error(p, "entry 4", "first place")
    p = _sail(tmp_path, "Paragraph.g.xml", body.replace("<path>" + ok_path + "</path>", ""))
    _expect_error(p, "entry 4", "missing <path>")


def test_single_kind_from_ids(tmp_path):
    body = GOOD_EXAMPLE.format(id="4-1", text="go", path="[(3, 5, -1), (3, 5, 90)]")
    (ins,) = load_corpus(_sail(tmp_path, "mine.xml", body.replace(' end="(1, 9)"', "")))
    assert ins.kind == "single" and ins.end == (3, 5) and ins.end_heading == 90


def test_unreadable_files(tmp_path):
    _expect_error(tmp_path / "missing.xml", "no such file")
    bad = tmp_path / "broken.xml"
    bad.write_text("<examples><example>")
    _expect_error(bad, "XML")
    other = tmp_path / "notes.txt"
    other.write_text("hello")
    _expect_error(other, "unknown corpus format")
    wrong_root = tmp_path / "map.xml"
    wrong_root.write_text("<map/>")
    _expect_error(wrong_root, "<map>")


ORACLE_OK = (
    "WLH_L0_5_4_Dirs_1\n"
    "map=l\tdirectionRating=(5.2,1.17)\ttargetFound=(1.0,0.0)\ty=5\tx=4\n"
    "with your back to the wall turn right\nyou:ps\n"
    "RIGHT[I](23,18,0);RIGHT(23,18,90);(23, 18, 180)\n"
    "go forward\nyou:ps\nFORWARD(23,18,180);(23, 19, 180)\n"
)


def _oracle(tmp_path: Path, text: str) -> Path:
    p = tmp_path / "tiny.ccgsettrc"
    p.write_text(text)
    return p


def test_small_good_oracle_file(tmp_path, maps_dir, l_map):
    (ins,) = load_corpus(_oracle(tmp_path, ORACLE_OK), maps_dir)
    assert ins.implicit == [["RIGHT[I]", "RIGHT"], ["FORWARD"]]
    assert ins.path == [(23, 18, 0), (23, 18, 90), (23, 18, 180), (23, 19, 180)]
    assert ins.end == l_map.positions[4] and ins.rating == 5.2 and ins.human_success == 1.0


@pytest.mark.parametrize(
    "old, new, words",
    [
        ("RIGHT(23,18,90)", "JUMP(23,18,90)", ["WLH_L0_5_4_Dirs_1", "sentence 1", "JUMP"]),
        ("\tx=4", "", ["WLH_L0_5_4_Dirs_1", "missing x="]),
        ("\tx=4", "\tx=99", ["WLH_L0_5_4_Dirs_1", "x=99"]),
        ("map=l", "map=moon", ["WLH_L0_5_4_Dirs_1", "moon"]),
        ("go forward\nyou:ps\n", "go forward\n", ["WLH_L0_5_4_Dirs_1", "triples"]),
        ("directionRating=(5.2,1.17)", "directionRating=high", ["directionRating"]),
        ("(23, 19, 180)", "(23, 19, 45)", ["sentence 2", "heading"]),
    ],
)
def test_malformed_oracle(tmp_path, maps_dir, old, new, words):
    assert old in ORACLE_OK
    _expect_error(_oracle(tmp_path, ORACLE_OK.replace(old, new)), *words, maps_dir=maps_dir)


def test_oracle_default_maps_dir_is_beside_oracle(corpus_dir):
    # no maps_dir given: the loader finds sail/maps next to the oracle/ folder
    items = load_corpus(corpus_dir / "oracle" / "dev-fold0.ccgsettrc")
    assert len(items) == 46
