"""Route pictures: render_svg's SVG, trace parsing, and the render command."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from marco_asp.cli import main
from marco_asp.errors import MarcoError
from marco_asp.replay.render import (
    CELL,
    MARGIN,
    ROLE_COLORS,
    TOP,
    Mark,
    Trace,
    illegal_moves,
    parse_trace,
    render_svg,
    role_trace,
)
from marco_asp.world.maps import FLOORS, load_map

DEMO = Path(__file__).resolve().parents[1] / "maps" / "demo.yaml"
NS = {"s": "http://www.w3.org/2000/svg"}

#: position 1 down the blue hall to the lamp, turn left (the README's first instruction)
README_ROUTE = [(7, 0, 270), (6, 0, 270), (5, 0, 270), (4, 0, 270), (3, 0, 270), (3, 0, 180)]
#: the pixel of place (0, 0) on the demo map (its places start at x=0, y=0)
MARGIN_X, TOP_Y = MARGIN, TOP + MARGIN


@pytest.fixture(scope="module")
def demo():
    return load_map(DEMO)


def _points(poly: ET.Element) -> list[tuple[float, float]]:
    return [tuple(float(v) for v in p.split(",")) for p in poly.get("points").split()]


def _traces(root: ET.Element) -> list[ET.Element]:
    return root.findall(".//s:g[@class='trace']", NS)


def test_map_only_svg_is_valid_and_complete(demo):
    root = ET.fromstring(render_svg(demo))
    assert root.tag == "{http://www.w3.org/2000/svg}svg"
    floors = [
        el
        for el in root.iter("{http://www.w3.org/2000/svg}line")
        if (el.get("class") or "").startswith("floor-")
    ]
    assert len(floors) == len(demo.segments) == 33
    blue = [el for el in floors if el.get("class") == "floor-blue"]
    assert len(blue) == 6
    assert len(root.findall(".//s:g[@class='picture']", NS)) >= sum(
        1 for s in demo.segments.values() if s.picture
    )
    texts = [t.text for t in root.iter("{http://www.w3.org/2000/svg}text")]
    for floor in FLOORS:  # the legend names all eight floors
        assert floor in texts
    for obj in ("lamp", "sofa", "hatrack"):
        assert obj in texts
    positions = root.findall(".//s:g[@class='position']", NS)
    assert sorted(int(g.find("s:text", NS).text) for g in positions) == [1, 2, 3, 4, 5, 6, 7]
    assert _traces(root) == []


def test_trace_polyline_and_marks(demo):
    svg = render_svg(demo, [Trace(README_ROUTE, label="follower")], title="demo route")
    root = ET.fromstring(svg)
    (trace,) = _traces(root)
    route = trace.find("s:polyline[@class='route']", NS)
    pts = _points(route)
    assert len(pts) == 5  # five places; the turn at the lamp adds no point
    # one grid step west per point, in pixels
    assert all(b[0] - a[0] == -CELL and b[1] == a[1] for a, b in zip(pts, pts[1:]))
    marks = root.find(".//s:g[@class='trace-marks']", NS)
    ring = root.find(".//s:g[@class='start']/s:circle[@class='start-ring']", NS)
    assert (float(ring.get("cx")), float(ring.get("cy"))) == pts[0]  # one trace: no offset
    arrow = marks.find("s:polygon[@class='end']", NS)
    tip = _points(arrow)[0]
    assert tip[0] == pts[-1][0] and tip[1] > pts[-1][1]  # final heading 180 points down
    assert "follower" in [t.text for t in root.iter("{http://www.w3.org/2000/svg}text")]
    assert root.find("s:title", NS).text == "demo route"


def test_unknown_final_heading_ends_in_a_square(demo):
    root = ET.fromstring(render_svg(demo, [Trace([(7, 0, -1), (6, 0, -1)])]))
    end = root.find(".//s:g[@class='trace-marks']/s:rect[@class='end']", NS)
    assert end is not None


def test_two_traces_are_offset_and_coloured_apart(demo):
    a = Trace(README_ROUTE, label="a", color="#d62728")
    b = Trace(README_ROUTE, label="b", color="#111111")
    root = ET.fromstring(render_svg(demo, [a, b]))
    routes = [t.find("s:polyline[@class='route']", NS) for t in _traces(root)]
    pa, pb = (_points(r) for r in routes)
    assert len(pa) == len(pb) and all(p != q for p, q in zip(pa, pb))
    assert [r.get("stroke") for r in routes] == ["#d62728", "#111111"]


def test_labels_and_titles_are_escaped(demo):
    svg = render_svg(demo, [Trace(README_ROUTE, label="<a & b>")], title='x "<y>"')
    root = ET.fromstring(svg)  # parses: nothing unescaped
    texts = [t.text for t in root.iter("{http://www.w3.org/2000/svg}text")]
    assert "<a & b>" in texts and 'x "<y>"' in texts


def test_a_trace_off_the_map_is_an_error(demo):
    with pytest.raises(MarcoError, match=r"gold: pose 2 \(9, 9, 90\): no place 9,9"):
        render_svg(demo, [Trace([(7, 0, 270), (9, 9, 90)], label="gold")])


@pytest.mark.parametrize(
    "text, poses, label",
    [
        ("7,0,270;6,0,270", [(7, 0, 270), (6, 0, 270)], ""),
        ("7,0; 6,0,270 ;", [(7, 0, -1), (6, 0, 270)], ""),
        (
            "gold: [(3, 5, -1), (3, 5, 180), (3, 6, 180)]",
            [(3, 5, -1), (3, 5, 180), (3, 6, 180)],
            "gold",
        ),
        ("[(3, 5), (3, 6, 180)]", [(3, 5, -1), (3, 6, 180)], ""),
    ],
)
def test_parse_trace(text, poses, label):
    t = parse_trace(text)
    assert t.poses == poses and t.label == label


@pytest.mark.parametrize(
    "text, words",
    [
        ("7,0,270;6,x", "pose 2 '6,x'"),
        ("7,0,45", "heading 45"),
        ("7", "pose 1 '7'"),
        ("", "no poses"),
        ("[(3, 5, 0), junk]", "cannot read poses"),
    ],
)
def test_parse_trace_errors(text, words):
    with pytest.raises(MarcoError, match=words) as err:
        parse_trace(text, where="--trace 1")
    assert str(err.value).startswith("--trace 1: ")


def test_render_command_writes_svg(tmp_path, capsys):
    routes = tmp_path / "routes.txt"
    routes.write_text(
        "# gold and follower\n\ngold: 7,0,270;6,0,270\n[(7, 0, 270), (6, 0, 270), (5, 0, 270)]\n",
        encoding="utf-8",
    )
    out = tmp_path / "out.svg"
    assert (
        main(
            [
                "render",
                "--map",
                str(DEMO),
                "--trace",
                "7,0,270;6,0,270;5,0,270;4,0,270;3,0,270;3,0,180",
                "--trace-file",
                str(routes),
                "-o",
                str(out),
            ]
        )
        == 0
    )
    said = capsys.readouterr()
    # the picture is the result, the summary a note
    assert said.out == "" and f"wrote {out}: map" in said.err and "3 route(s)" in said.err
    root = ET.parse(out).getroot()
    routes_drawn = [t.find("s:polyline[@class='route']", NS) for t in _traces(root)]
    assert len(routes_drawn) == 3
    assert len({r.get("stroke") for r in routes_drawn}) == 3  # distinct colours
    names = [t.find("s:title", NS).text for t in _traces(root)]
    assert names == ["trace 1", "gold", "trace 3"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.svg", "routes.txt"]


def test_render_command_on_a_sail_map(tmp_path, maps_dir):
    out = tmp_path / "grid.svg"
    assert (
        main(
            [
                "render",
                "--map",
                str(maps_dir / "map-grid.xml"),
                "--trace",
                "[(3, 5, -1), (3, 5, 180), (3, 6, 180)]",
                "-o",
                str(out),
            ]
        )
        == 0
    )
    root = ET.parse(out).getroot()
    assert len(_traces(root)) == 1


@pytest.mark.parametrize(
    "extra, words",
    [
        (["--trace", "7,0,270;6,0,44"], "--trace 1: pose 2"),
        (["--trace", "7,0,270;9,9,0"], "no place 9,9"),
        (["--trace-file", "MISSING"], "cannot read"),
    ],
)
def test_render_command_errors_write_nothing(tmp_path, capsys, extra, words):
    extra = [str(tmp_path / "missing.txt") if e == "MISSING" else e for e in extra]
    out = tmp_path / "out.svg"
    assert main(["render", "--map", str(DEMO), *extra, "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and words in err and "Traceback" not in err
    assert list(tmp_path.iterdir()) == []


def test_render_command_trace_file_error_names_the_line(tmp_path, capsys):
    routes = tmp_path / "routes.txt"
    routes.write_text("7,0,270\n\n7,0,270;6,0,bad\n", encoding="utf-8")
    assert (
        main(
            [
                "render",
                "--map",
                str(DEMO),
                "--trace-file",
                str(routes),
                "-o",
                str(tmp_path / "o.svg"),
            ]
        )
        == 2
    )
    assert f"{routes}:3: pose 2" in capsys.readouterr().err
    assert not (tmp_path / "o.svg").exists()


def test_the_start_pose_is_drawn_with_its_heading(demo):
    root = ET.fromstring(render_svg(demo, [Trace(README_ROUTE)]))
    (start,) = root.findall(".//s:g[@class='start']", NS)
    (arrow,) = start.findall("s:polygon[@class='start-heading']", NS)
    assert arrow.get("data-heading") == "270"
    ring = start.find("s:circle[@class='start-ring']", NS)
    tip = _points(arrow)[0]
    assert tip[0] < float(ring.get("cx")) and tip[1] == float(ring.get("cy"))  # 270 = left
    assert arrow.get("fill") == ROLE_COLORS["start"]


def test_runs_from_one_place_share_one_start_ring_with_an_arrow_per_heading(demo):
    runs = [Trace([(7, 0, h), (7, 0, 270)]) for h in (0, 90, 180, 270)]
    root = ET.fromstring(render_svg(demo, runs))
    (start,) = root.findall(".//s:g[@class='start']", NS)
    heads = start.findall("s:polygon[@class='start-heading']", NS)
    assert sorted(a.get("data-heading") for a in heads) == ["0", "180", "270", "90"]


def test_the_target_is_marked(demo):
    root = ET.fromstring(render_svg(demo, [Trace(README_ROUTE)], target=(3, 0, 180)))
    target = root.find(".//s:g[@class='target']", NS)
    assert target is not None and "target 3,0, heading 180" in target.find("s:title", NS).text
    assert target.find("s:polygon[@class='target-heading']", NS) is not None
    assert "target place" in [t.text for t in root.iter("{http://www.w3.org/2000/svg}text")]
    with pytest.raises(MarcoError, match="no place 9,9"):
        render_svg(demo, [], target=(9, 9))


def test_an_illegal_move_is_drawn_and_listed_as_an_error(demo):
    # (6,0) -> (6,3): two places no segment joins, a walk through the wall
    jump = role_trace([(7, 0, 270), (6, 0, 270), (6, 3, 180)], "follower")
    assert illegal_moves(demo, jump) == [(2, (6, 0), (6, 3))]
    root = ET.fromstring(render_svg(demo, [jump]))
    (illegal,) = root.findall(".//s:g[@class='illegal']", NS)
    assert "6,0 -> 6,3" in illegal.find("s:title", NS).text
    errors = [t.text for t in root.findall(".//s:g[@class='errors']/s:text[@class='error']", NS)]
    assert errors == ["illegal move in follower: pose 2, 6,0 -> 6,3 (no segment joins them)"]
    # a legal route has neither
    legal = ET.fromstring(render_svg(demo, [Trace(README_ROUTE)]))
    assert legal.find(".//s:g[@class='illegal']", NS) is None
    assert legal.find(".//s:g[@class='errors']", NS) is None


def test_roles_keep_their_colours(demo):
    gold = role_trace(README_ROUTE, "gold")
    follower = role_trace(README_ROUTE, "follower")
    root = ET.fromstring(render_svg(demo, [gold, follower]))
    routes = [t.find("s:polyline[@class='route']", NS) for t in _traces(root)]
    assert [r.get("stroke") for r in routes] == [ROLE_COLORS["gold"], ROLE_COLORS["follower"]]


def test_render_command_colours_by_label_and_reports_illegal_moves(tmp_path, capsys):
    out = tmp_path / "r.svg"
    rc = main(
        [
            "render",
            "--map",
            str(DEMO),
            "--trace",
            "gold: 7,0,270;6,0,270",
            "--trace",
            "follower: 7,0,270;6,0,270;6,3,180",
            "--target",
            "4",
            "-o",
            str(out),
        ]
    )
    # a route through a wall is bad input (exit 2, one line); it is drawn all the same
    assert rc == 2
    err = capsys.readouterr().err
    (error,) = [ln for ln in err.splitlines() if ln.startswith("marco-asp: error: ")]
    assert "illegal move in follower: pose 2, 6,0 -> 6,3" in error
    root = ET.fromstring(out.read_text())
    strokes = [t.find("s:polyline[@class='route']", NS).get("stroke") for t in _traces(root)]
    assert strokes == [ROLE_COLORS["gold"], ROLE_COLORS["follower"]]
    assert root.find(".//s:g[@class='target']", NS) is not None


def test_every_place_dot_names_its_place(demo):
    root = ET.fromstring(render_svg(demo))
    dots = root.findall(".//s:g[@class='places']/s:circle", NS)
    assert sorted(d.get("data-place") for d in dots) == sorted(f"{x},{y}" for x, y in demo.places)
    position = root.find(".//s:g[@class='position']", NS)
    assert position.get("data-place") in {d.get("data-place") for d in dots}


def test_marks_tag_a_place_and_halo_a_leg(demo):
    turn = Mark(
        places=[(7, 0)],
        text="implicit_turn",
        title="turned before the travel",
        data={"module": "implicit_turn"},
    )
    walk = Mark(places=[(5, 0), (5, 1), (5, 2)], text="find", data={"module": "find"})
    unmet = Mark(places=[(3, 0)], text="unmet: path", kind="unmet")
    root = ET.fromstring(render_svg(demo, [Trace(README_ROUTE)], marks=[turn, walk, unmet]))
    tags = root.findall(".//s:g[@class='marks']/s:g[@class='mark']", NS)
    assert [t.get("data-kind") for t in tags] == ["implicit", "implicit", "unmet"]
    assert [t.get("data-module") for t in tags] == ["implicit_turn", "find", None]
    assert tags[0].find("s:title", NS).text == "turned before the travel"
    assert "implicit_turn" in [t.text for t in tags[0].iter("{http://www.w3.org/2000/svg}text")]
    (leg,) = root.findall(".//s:polyline[@class='mark-leg']", NS)
    assert _points(leg) == [
        (MARGIN_X + 5 * CELL, TOP_Y + 0 * CELL),
        (MARGIN_X + 5 * CELL, TOP_Y + 1 * CELL),
        (MARGIN_X + 5 * CELL, TOP_Y + 2 * CELL),
    ]
    # the halo lies under the route, the tags above it
    order = [
        el.get("class") for el in root.iter() if el.get("class") in ("mark-leg", "route", "marks")
    ]
    assert order == ["mark-leg", "route", "marks"]
    # the legend explains the kinds drawn, and only those
    legend = [
        t.text
        for t in root.find(".//s:g[@class='legend']", NS).iter("{http://www.w3.org/2000/svg}text")
    ]
    assert "implicit action (module)" in legend and "condition not met" in legend
    assert "skipped step" not in legend


def test_a_mark_off_the_map_or_of_an_unknown_kind_is_an_error(demo):
    with pytest.raises(MarcoError, match="no place 9,9"):
        render_svg(demo, marks=[Mark(places=[(9, 9)], text="x")])
    with pytest.raises(MarcoError, match="kind 'odd' is not one of implicit"):
        render_svg(demo, marks=[Mark(places=[(7, 0)], text="x", kind="odd")])


def test_without_marks_the_picture_has_no_mark_layer(demo):
    svg = render_svg(demo, [Trace(README_ROUTE)])
    assert 'class="marks"' not in svg and "mark-leg" not in svg
