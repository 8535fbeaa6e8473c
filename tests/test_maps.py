"""Maps: the YAML and SAIL-XML readers, their rejections, import-map, and the demo map."""

from __future__ import annotations

from pathlib import Path

import pytest

from marco_asp.cli import main
from marco_asp.errors import MapError
from marco_asp.world.maps import FLOORS, OBJECTS, PICTURES, Map, load_map, load_yaml_map

REPO = Path(__file__).resolve().parents[1]
DEMO = REPO / "maps" / "demo.yaml"

# A tiny valid map in each format; each malformed case below edits one thing in it.
#   (0,0) -blue- (1,0)
#                  |wood
#                (1,1)
GOOD_YAML = """\
name: Tiny
places:
  - {at: [0, 0], position: 1}
  - {at: [1, 0], object: lamp}
  - {at: [1, 1], position: 2}
segments:
  - {from: [0, 0], to: [1, 0], floor: blue, picture: fish}
  - {from: [1, 0], to: [1, 1], floor: wood}
"""

GOOD_XML = """\
<?xml version="1.0"?>
<map name="Tiny" xplus="90" xminus="270" yminus="0" yplus="180">
  <node x="0" y="0" id="1" item="" />
  <node x="1" y="0" item="lamp" />
  <node x="1" y="1" id="2" item="" />
  <edge node1="0,0" node2="1,0" wall="fish" floor="blue" />
  <edge node1="1,0" node2="1,1" wall="" floor="wood" />
</map>
"""

# name -> (old, new, words the one-line message must contain)
YAML_CASES = {
    "unknown floor": ("floor: wood", "floor: carpet", ["segments[1]", "unknown floor 'carpet'"]),
    "unknown picture": ("picture: fish", "picture: cat", ["segments[0]", "unknown picture 'cat'"]),
    "unknown object": ("object: lamp", "object: table", ["places[1]", "unknown object 'table'"]),
    "missing place": ("to: [1, 1]", "to: [1, 9]", ["segments[1]", "missing place 1,9"]),
    "duplicate place": (
        "{at: [1, 1], position: 2}",
        "{at: [1, 0]}",
        ["places[2]", "duplicate place 1,0"],
    ),
    "not one step": (
        "from: [1, 0], to: [1, 1]",
        "from: [0, 0], to: [1, 1]",
        ["segments[1]", "not one grid step"],
    ),
    "syntax error": (
        "- {at: [0, 0], position: 1}",
        "- {at: [0, 0, position: 1}",
        ["line 3", "YAML syntax error"],
    ),
    "boolean position": ("position: 2", "position: true", ["places[2]", "position must be"]),
}

XML_CASES = {
    "unknown floor": (
        'floor="wood"',
        'floor="carpet"',
        ["<edge node1='1,0' node2='1,1'>", "unknown floor 'carpet'"],
    ),
    "unknown picture": (
        'wall="fish"',
        'wall="cat"',
        ["<edge node1='0,0' node2='1,0'>", "unknown picture 'cat'"],
    ),
    "unknown object": (
        'item="lamp"',
        'item="table"',
        ["<node x='1' y='0'>", "unknown object 'table'"],
    ),
    "missing place": (
        'node2="1,1"',
        'node2="1,9"',
        ["<edge node1='1,0' node2='1,9'>", "missing place 1,9"],
    ),
    "duplicate place": (
        '<node x="1" y="1" id="2" item="" />',
        '<node x="1" y="0" item="" />',
        ["<node x='1' y='0'>", "duplicate place 1,0"],
    ),
    "not one step": (
        'node1="1,0" node2="1,1"',
        'node1="0,0" node2="1,1"',
        ["<edge node1='0,0' node2='1,1'>", "not one grid step"],
    ),
    "syntax error": (
        '<node x="1" y="0" item="lamp" />',
        '<node x="1" y="0" item="lamp">',
        ["XML syntax error", "line"],
    ),
}


def _write(tmp_path: Path, name: str, text: str) -> Path:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def _malformed(tmp_path: Path, good: str, case: tuple, suffix: str) -> Path:
    old, new, _ = case
    assert old in good, f"case edits text that is not in the good map: {old!r}"
    return _write(tmp_path, "bad" + suffix, good.replace(old, new, 1))


def test_good_tiny_maps_load_alike(tmp_path):
    a = load_map(_write(tmp_path, "t.yaml", GOOD_YAML))
    b = load_map(_write(tmp_path, "t.xml", GOOD_XML))
    for m in (a, b):
        assert m.name == "Tiny"
        assert m.places == {(0, 0): None, (1, 0): "lamp", (1, 1): None}
        assert m.positions == {1: (0, 0), 2: (1, 1)}
        assert m.segment((1, 0), (0, 0)).floor == "blue"
        assert m.segment((0, 0), (1, 0)).picture == "fish"
        assert m.segment((1, 1), (1, 0)).picture is None
        assert m.segment((0, 0), (1, 1)) is None


@pytest.mark.parametrize("case", sorted(YAML_CASES))
def test_malformed_yaml_is_one_line_naming_file_and_element(tmp_path, case):
    path = _malformed(tmp_path, GOOD_YAML, YAML_CASES[case], ".yaml")
    with pytest.raises(MapError) as err:
        load_map(path)
    msg = str(err.value)
    assert "\n" not in msg
    assert msg.startswith(str(path) + ":")
    for words in YAML_CASES[case][2]:
        assert words in msg


@pytest.mark.parametrize("case", sorted(XML_CASES))
def test_malformed_xml_is_one_line_naming_file_and_element(tmp_path, case):
    path = _malformed(tmp_path, GOOD_XML, XML_CASES[case], ".xml")
    with pytest.raises(MapError) as err:
        load_map(path)
    msg = str(err.value)
    assert "\n" not in msg
    assert msg.startswith(str(path) + ":")
    for words in XML_CASES[case][2]:
        assert words in msg


def _assert_cli_error(capsys, argv: list[str], must_contain: list[str]) -> str:
    assert main(argv) == 2
    captured = capsys.readouterr()
    err = captured.err
    assert err.count("\n") == 1 and err.startswith("marco-asp: error: "), err
    assert "Traceback" not in err
    for words in must_contain:
        assert words in err
    return err


@pytest.mark.parametrize("case", sorted(XML_CASES))
def test_import_map_rejects_malformed_xml_and_writes_nothing(tmp_path, capsys, case):
    path = _malformed(tmp_path, GOOD_XML, XML_CASES[case], ".xml")
    out = tmp_path / "out.yaml"
    _assert_cli_error(
        capsys, ["import-map", str(path), "-o", str(out)], [str(path)] + XML_CASES[case][2]
    )
    assert not out.exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.xml"]  # no temp file left


@pytest.mark.parametrize("case", sorted(YAML_CASES))
def test_commands_reject_malformed_yaml_and_write_nothing(tmp_path, capsys, case):
    path = _malformed(tmp_path, GOOD_YAML, YAML_CASES[case], ".yaml")
    out = tmp_path / "out.svg"
    _assert_cli_error(
        capsys, ["render", "--map", str(path), "-o", str(out)], [str(path)] + YAML_CASES[case][2]
    )
    assert not out.exists()
    _assert_cli_error(
        capsys, ["view", "--map", str(path), "--at", "1", "--heading", "90"], YAML_CASES[case][2]
    )


def test_import_map_failure_keeps_an_existing_output(tmp_path, capsys):
    bad = _malformed(tmp_path, GOOD_XML, XML_CASES["unknown floor"], ".xml")
    out = _write(tmp_path, "out.yaml", "old contents\n")
    _assert_cli_error(capsys, ["import-map", str(bad), "-o", str(out)], ["unknown floor"])
    assert out.read_text() == "old contents\n"


def test_import_map_refuses_a_non_xml_source(tmp_path, capsys):
    src = _write(tmp_path, "t.yaml", GOOD_YAML)
    out = tmp_path / "out.yaml"
    _assert_cli_error(capsys, ["import-map", str(src), "-o", str(out)], [str(src), ".xml"])
    assert not out.exists()


def test_import_map_into_missing_directory_is_one_line(tmp_path, capsys):
    src = _write(tmp_path, "t.xml", GOOD_XML)
    _assert_cli_error(
        capsys, ["import-map", str(src), "-o", str(tmp_path / "no" / "x.yaml")], ["cannot write"]
    )


@pytest.mark.parametrize("fixture, places, segments", [("grid_map", 28, 40), ("l_map", 34, 40)])
def test_sail_maps_load(request, fixture, places, segments):
    m: Map = request.getfixturevalue(fixture)
    assert len(m.places) == places
    assert len(m.segments) == segments
    assert sorted(m.positions) == [1, 2, 3, 4, 5, 6, 7]
    assert all(s.floor in FLOORS for s in m.segments.values())
    assert all(s.picture in PICTURES for s in m.segments.values())
    assert all(o is None or o in OBJECTS for o in m.places.values())


def test_grid_map_details_match_the_xml(grid_map):
    # checked by hand against map-grid.xml
    assert grid_map.positions[1] == (1, 6) and grid_map.object_at((1, 6)) == "easel"
    assert grid_map.positions[4] == (3, 5) and grid_map.object_at((3, 5)) is None
    seg = grid_map.segment((0, 5), (0, 6))
    assert (seg.floor, seg.picture) == ("blue", "fish")
    assert grid_map.segment((1, 10), (1, 11)) is None  # no edge there: a wall


@pytest.mark.parametrize("name", ["grid", "l"])
def test_import_map_round_trip(tmp_path, capsys, maps_dir, name):
    src = maps_dir / f"map-{name}.xml"
    out = tmp_path / f"{name}.yaml"
    assert main(["import-map", str(src), "-o", str(out)]) == 0
    said = capsys.readouterr()  # the map file is the result, the summary a note
    assert said.out == "" and f"wrote {out}: " in said.err and "segments" in said.err
    original, back = load_map(src), load_yaml_map(out)
    assert back.name == original.name
    assert back.places == original.places  # places and their objects
    assert back.positions == original.positions
    assert back.segments == original.segments  # ends, floors, pictures
    # and the YAML writer is stable: writing the re-read map gives the same text
    assert back.to_yaml() == out.read_text(encoding="utf-8")


def test_to_yaml_quotes_an_awkward_name(tmp_path):
    m = load_map(_write(tmp_path, "t.yaml", GOOD_YAML))
    m.name = "Hall: west"
    back = load_map(_write(tmp_path, "u.yaml", m.to_yaml()))
    assert back.name == "Hall: west"
    assert back.places == m.places and back.segments == m.segments


def test_resolve_place(tmp_path):
    m = load_map(_write(tmp_path, "t.yaml", GOOD_YAML))
    assert m.resolve_place("2") == (1, 1)
    assert m.resolve_place("1,0") == (1, 0)
    assert m.resolve_place("(1, 0)") == (1, 0)
    for bad, words in [
        ("9", "no named position 9"),
        ("5,5", "no place at 5,5"),
        ("north", "neither a named position"),
    ]:
        with pytest.raises(MapError, match=words):
            m.resolve_place(bad)


# -- the demo map -------------------------------------------------------------------


@pytest.fixture(scope="module")
def demo() -> Map:
    return load_map(DEMO)


def test_demo_map_shape(demo):
    assert len(demo.places) == 30 and len(demo.segments) == 33
    assert sorted(demo.positions) == [1, 2, 3, 4, 5, 6, 7]
    assert sorted(o for o in demo.places.values() if o) == sorted(OBJECTS)
    assert {s.floor for s in demo.segments.values()} == set(FLOORS)


def test_demo_halls_have_one_floor_along_their_length(demo):
    def floors(cells):
        return {demo.segment(a, b).floor for a, b in zip(cells, cells[1:])}

    assert floors([(x, 0) for x in range(1, 8)]) == {"blue"}
    assert floors([(x, 3) for x in range(0, 8)]) == {"brick"}
    assert floors([(3, y) for y in range(0, 6)]) == {"wood"}
    assert floors([(5, y) for y in range(0, 6)]) == {"concrete"}


def test_demo_supports_the_readme_instruction(demo):
    """'Go down the blue hall to the lamp and turn left. This is position 4.'"""
    start = demo.positions[1]
    exits = [h for h in (0, 90, 180, 270) if demo.neighbour(start, h)]
    assert exits == [270], "the blue hall is the only hall at position 1"
    assert demo.segment_towards(start, 270).floor == "blue"
    lamps = [p for p, o in demo.places.items() if o == "lamp"]
    assert lamps == [demo.positions[4]]
    place, walked = start, []
    while demo.object_at(place) != "lamp":  # down the blue hall to the lamp
        assert demo.segment_towards(place, 270).floor == "blue"
        place = demo.neighbour(place, 270)
        walked.append(place)
    assert place == demo.positions[4] and len(walked) == 4
    assert demo.neighbour(place, (270 - 90) % 360) is not None  # turning left faces a path


def test_import_map_output_is_an_ordinary_file(tmp_path, capsys, maps_dir):
    import os

    out = tmp_path / "grid.yaml"
    assert main(["import-map", str(maps_dir / "map-grid.xml"), "-o", str(out)]) == 0
    umask = os.umask(0)
    os.umask(umask)
    assert out.stat().st_mode & 0o777 == 0o666 & ~umask  # not mkstemp's private 0600
    capsys.readouterr()
    _assert_cli_error(
        capsys,
        ["import-map", str(maps_dir / "map-grid.xml"), "-o", str(tmp_path)],
        ["cannot write"],
    )
    assert sorted(p.name for p in tmp_path.iterdir()) == ["grid.yaml"]
