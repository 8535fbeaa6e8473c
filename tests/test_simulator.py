"""The simulator: turning, travel and its legality, MARCO's perception, gold-path steps."""

from __future__ import annotations

import ast
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from marco_asp.cli import main
from marco_asp.errors import IllegalMove
from marco_asp.world.maps import load_map
from marco_asp.world.simulator import (
    Pose,
    Simulator,
    actions_between,
    left_of,
    right_of,
    step,
    view,
)

DEMO = Path(__file__).resolve().parents[1] / "maps" / "demo.yaml"


def test_pose_rejects_a_bad_heading():
    with pytest.raises(ValueError):
        Pose((0, 0), 45)


@pytest.mark.parametrize(
    "heading, left, right", [(0, 270, 90), (90, 0, 180), (180, 90, 270), (270, 180, 0)]
)
def test_turning(grid_map, heading, left, right):
    pose = Pose((1, 6), heading)
    assert step(grid_map, pose, "left") == Pose((1, 6), left)
    assert step(grid_map, pose, "right") == Pose((1, 6), right)
    assert (left_of(heading), right_of(heading)) == (left, right)
    p = pose
    for _ in range(4):
        p = step(grid_map, p, "right")
    assert p == pose


@pytest.mark.parametrize(
    "start, heading, end",
    [
        ((1, 6), 180, (1, 7)),  # down the brick hall (y+1)
        ((1, 6), 0, (1, 5)),  # up (y-1)
        ((1, 6), 90, (2, 6)),  # along the flower hall (x+1)
        ((1, 6), 270, (0, 6)),
    ],
)
def test_legal_travel(grid_map, start, heading, end):
    assert step(grid_map, Pose(start, heading), "forward") == Pose(end, heading)


@pytest.mark.parametrize(
    "start, heading",
    [
        ((1, 10), 180),  # no edge 1,10 - 1,11 in map-grid.xml
        ((0, 5), 0),  # north edge of the map
        ((0, 5), 270),  # west edge
        ((3, 7), 90),  # 4,7 exists but no edge 3,7 - 4,7
    ],
)
def test_travel_into_a_wall_is_illegal(grid_map, start, heading):
    with pytest.raises(IllegalMove, match="wall"):
        step(grid_map, Pose(start, heading), "forward")


def test_verify_and_declare_keep_the_pose_and_unknown_actions_fail(grid_map):
    pose = Pose((1, 6), 90)
    assert step(grid_map, pose, "verify") == pose
    assert step(grid_map, pose, "declare") == pose
    with pytest.raises(IllegalMove, match="unknown action 'jump'"):
        step(grid_map, pose, "jump")


def test_view_on_grid_checked_by_hand(grid_map):
    """From position 1 (1,6) facing 180, down the brick hall (map-grid.xml by hand)."""
    v = view(grid_map, Pose((1, 6), 180))
    rows = [
        (pv.distance, pv.place, pv.object, pv.left, pv.right, pv.floor_ahead, pv.picture_ahead)
        for pv in v.places
    ]
    # facing 180 (y+1), left is 90 (x+1) and right is 270 (x-1)
    assert rows == [
        (0, (1, 6), "easel", "flower", "flower", "brick", "fish"),
        (1, (1, 7), "lamp", "wood", "wood", "brick", "tower"),
        (2, (1, 8), None, "gravel", "gravel", "brick", "butterfly"),
        (3, (1, 9), None, "concrete", "concrete", "brick", "butterfly"),
        (4, (1, 10), "chair", "concrete", "concrete", None, None),  # end wall: no 1,10-1,11
    ]
    assert v.behind == "brick"  # the segment to 1,5


def test_view_with_walls_on_the_sides(grid_map):
    """From position 4 (3,5) facing 180 down the yellow hall."""
    v = view(grid_map, Pose((3, 5), 180))
    rows = [(pv.place, pv.object, pv.left, pv.right, pv.floor_ahead) for pv in v.places]
    assert rows == [
        ((3, 5), None, None, "grass", "yellow"),  # nothing at 4,5: a wall on the left
        ((3, 6), "sofa", None, "flower", "yellow"),
        ((3, 7), None, None, "wood", "yellow"),  # 4,7 is a place, but no segment to it
        ((3, 8), "easel", "gravel", "gravel", None),
    ]
    assert v.behind is None


def test_view_text_is_readable(grid_map):
    text = view(grid_map, Pose((1, 6), 180)).text()
    lines = text.splitlines()
    assert lines[0].startswith("view from 1,6 facing 180")
    assert "easel" in lines[2] and lines[2].split()[0] == "here"
    assert "wall (end of the view)" in lines[-2] and "chair" in lines[-2]
    assert lines[-1] == "behind: brick floor"
    # the columns line up: "object" header starts where each object name starts
    col = lines[1].index("object")
    assert lines[2][col:].startswith("easel") and lines[3][col:].startswith("lamp")


@pytest.mark.parametrize(
    "a, b, expected",
    [
        (Pose((1, 6), 0), Pose((1, 6), 90), ["right"]),
        (Pose((1, 6), 0), Pose((1, 6), 270), ["left"]),
        (Pose((1, 6), 90), Pose((1, 6), 270), ["right", "right"]),
        (Pose((1, 6), 90), Pose((1, 6), 90), []),
        (Pose((1, 6), 180), Pose((1, 7), 180), ["forward"]),
        (Pose((1, 6), 180), Pose((1, 5), 180), None),  # backwards
        (Pose((1, 6), 90), Pose((1, 7), 180), None),  # move and turn at once
        (Pose((1, 6), 180), Pose((1, 8), 180), None),  # two places
        (Pose((1, 10), 180), Pose((1, 11), 180), None),  # through a wall
    ],
)
def test_actions_between(grid_map, a, b, expected):
    assert actions_between(grid_map, a, b) == expected


@pytest.mark.parametrize("name, glitches", [("grid", set()), ("l", {"807"})])
def test_every_gold_path_step_is_one_action(maps_dir, corpus_dir, name, glitches):
    """The simulator agrees with every human path in the corpus (but the known glitch)."""
    m = load_map(maps_dir / f"map-{name}.xml")
    root = ET.parse(corpus_dir / "sail" / f"Paragraph.{name}.xml").getroot()
    failing, checked = set(), 0
    for example in root:
        path = ast.literal_eval(example.find("path").text.strip())
        for a, b in zip(path, path[1:]):
            if a[2] == -1 or b[2] == -1:  # unknown start heading
                continue
            checked += 1
            if actions_between(m, Pose(a[:2], a[2]), Pose(b[:2], b[2])) is None:
                failing.add(example.get("id"))
    assert checked > 1000
    assert failing == glitches


def test_simulator_walks_and_records(grid_map):
    sim = Simulator(grid_map, Pose((1, 6), 180))
    for action in ("forward", "forward", "left", "forward", "declare"):
        sim.do(action)
    assert sim.pose == Pose((2, 8), 90)
    assert sim.declared
    assert [a for a, _ in sim.trace] == ["forward", "forward", "left", "forward", "declare"]
    assert sim.trace[2] == ("left", Pose((1, 8), 180))  # each action with the pose it starts from
    assert sim.view().places[0].place == (2, 8)
    with pytest.raises(IllegalMove):
        Simulator(grid_map, Pose((9, 9), 0))


def test_illegal_move_leaves_the_simulator_unchanged(grid_map):
    sim = Simulator(grid_map, Pose((1, 10), 180))
    with pytest.raises(IllegalMove):
        sim.do("forward")
    assert sim.pose == Pose((1, 10), 180) and sim.trace == []


def test_view_command_on_the_demo_map(capsys):
    assert main(["view", "--map", str(DEMO), "--at", "1", "--heading", "270"]) == 0
    out = capsys.readouterr().out
    assert "named position 1" in out
    lamp_row = next(line for line in out.splitlines() if "lamp" in line)
    assert lamp_row.split()[:5] == ["+4", "3,0", "lamp", "wood", "wall"]
    assert main(["view", "--map", str(DEMO), "--at", "3,4", "--heading", "0"]) == 0
    assert "sofa" in capsys.readouterr().out


@pytest.mark.parametrize(
    "argv, words",
    [
        (["--at", "1", "--heading", "45"], "--heading '45'"),
        (["--at", "1", "--heading", "north"], "--heading 'north'"),
        (["--at", "8", "--heading", "0"], "no named position 8"),
        (["--at", "9,9", "--heading", "0"], "no place at 9,9"),
    ],
)
def test_view_command_rejects_bad_poses(capsys, argv, words):
    assert main(["view", "--map", str(DEMO)] + argv) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and words in err and "Traceback" not in err


def test_view_command_with_a_missing_map(tmp_path, capsys):
    missing = tmp_path / "none.yaml"
    assert main(["view", "--map", str(missing), "--at", "1", "--heading", "0"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and str(missing) in err and "cannot read" in err
