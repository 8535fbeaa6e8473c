"""The Python API (marco_asp/api.py): marco_asp.follow, marco_asp.Follower, load_map, the
Outcome and its JSON; the README's "Python API" examples are run as doctests.

The texts run on the shipped demo map (its drawing is at the top of maps/demo.yaml) and
on COMB (tests/asp_maps.py):

        x=0       x=1       x=2       x=3       x=4       x=5
 y=0    A ------- B ------- L ------- Z ------- o ------- F
          blue      blue      blue      brick     brick   (sofa)
                  |       (lamp)     |(easel)
                  | wood             | wood
 y=1              G                  H (chair)
"""

from __future__ import annotations

import doctest
import json
import subprocess
import sys
from pathlib import Path

import pytest

import marco_asp
import marco_asp.api
from asp_maps import MA, ML, comb
from marco_asp.errors import MarcoError
from marco_asp.followers import asp as asp_module

ROOT = Path(__file__).resolve().parents[1]
DEMO_TEXT = "Go down the blue hall to the lamp and turn left."


def test_follow_on_a_shipped_map_from_a_position_with_the_heading_unknown():
    o = marco_asp.follow(DEMO_TEXT, "demo", 1)
    # position 1 is (7, 0), the blue hall's east end: facing 270 fits the text best
    assert o.start == marco_asp.Pose((7, 0), 270)
    assert o.final == marco_asp.Pose((3, 0), 180)  # at the lamp (position 4), turned left
    assert [st.kind for st in o.plan.steps] == ["travel", "turn"]
    assert [a["action"] for a in o.actions] == ["forward"] * 4 + ["left"]
    assert o.success is None  # no target given
    assert o.error is None and o.cost_by_level == {"penalty": 0, "distance": 4, "turns": 1}


def test_the_outcome_as_json():
    o = marco_asp.follow(DEMO_TEXT, "demo", 1, heading=270, target=4)
    data = json.loads(json.dumps(o.to_json()))
    assert data["start"] == [7, 0, 270] and data["final"] == [3, 0, 180]
    assert data["success"] is True and data["error"] is None
    assert data["plan"]["status"] == "optimal"
    assert [st["kind"] for st in data["plan"]["steps"]] == ["travel", "turn"]
    assert data["plan"]["cost_by_level"] == {"penalty": 0, "distance": 4, "turns": 1}
    assert len(data["actions"]) == 5


def test_a_target_says_success_by_place_or_by_pose():
    demo = marco_asp.Follower("demo")
    assert demo.follow(DEMO_TEXT, 1, heading=270, target=4).success is True
    assert demo.follow(DEMO_TEXT, 1, heading=270, target=(3, 0)).success is True
    assert demo.follow(DEMO_TEXT, 1, heading=270, target=(3, 0, 180)).success is True
    assert demo.follow(DEMO_TEXT, 1, heading=270, target=(3, 0, 90)).success is False
    assert demo.follow(DEMO_TEXT, 1, heading=270, target=6).success is False


def test_a_loaded_map_and_a_place_as_start():
    # from A facing east, two segments to the lamp
    o = marco_asp.follow("walk to the lamp", comb(), MA, heading=90, target=ML)
    assert o.final == marco_asp.Pose(ML, 90) and o.success is True
    assert [a["action"] for a in o.actions] == ["forward", "forward"]


def test_load_map_takes_a_name_a_path_or_a_map():
    by_name = marco_asp.load_map("demo")
    by_path = marco_asp.load_map(ROOT / "maps" / "demo.yaml")
    assert by_name.places == by_path.places and by_name.positions[4] == (3, 0)
    assert marco_asp.load_map(by_name) is by_name


def test_a_follower_builds_its_planner_once_for_many_texts(monkeypatch):
    built = []

    class Counting(asp_module.Planner):
        def __init__(self, *args, **kwargs):
            built.append(1)
            super().__init__(*args, **kwargs)

    monkeypatch.setattr(asp_module, "Planner", Counting)
    follower = marco_asp.Follower(comb())
    first = follower.follow("walk to the lamp", MA, heading=90)
    second = follower.follow("walk forward one block", MA, heading=90)
    assert len(built) == 1
    assert first.final.place == ML and second.final.place == (1, 0)


def test_options_by_name_reach_the_planner():
    # facing 0 (a wall) at position 1, the hall is behind a turn the text leaves unsaid
    full = marco_asp.follow("go down the blue hall", "demo", 1, heading=0)
    assert full.actions[0]["implicit"] == "implicit_turn"
    explicit = marco_asp.follow(
        "go down the blue hall", "demo", 1, heading=0, variant="explicit_only"
    )
    assert not any(a["implicit"] for a in explicit.actions)
    assert explicit.final != full.final


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: marco_asp.follow(DEMO_TEXT, "no-such-map", 1), "no such map file"),
        (lambda: marco_asp.follow(DEMO_TEXT, "demo", 99), "no named position 99"),
        (lambda: marco_asp.follow(DEMO_TEXT, "demo", (40, 40)), "no place at 40,40"),
        (lambda: marco_asp.follow(DEMO_TEXT, "demo", 1, heading=45), "heading 45"),
        (lambda: marco_asp.follow(DEMO_TEXT, "demo", 1, varaint="full"), "unknown follower option"),
        (lambda: marco_asp.follow(DEMO_TEXT, "demo", 1, time_limit=-1), "--time-limit"),
    ],
)
def test_bad_input_is_one_clear_error(call, message):
    with pytest.raises(MarcoError, match=message):
        call()


def test_importing_the_package_loads_no_stage():
    code = (
        "import sys, marco_asp; marco_asp.ASP_DIR; "
        "print(sorted(m for m in ('clingo', 'nltk', 'marco_asp.api') if m in sys.modules))"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT
    ).stdout
    assert out.strip() == "[]"


def test_the_readme_python_api_examples_run():
    failed, attempted = doctest.testfile(
        str(ROOT / "README.md"), module_relative=False, optionflags=doctest.ELLIPSIS
    )
    assert attempted >= 3 and failed == 0


def test_the_api_docstring_examples_run():
    failed, attempted = doctest.testmod(marco_asp.api, optionflags=doctest.ELLIPSIS)
    assert attempted >= 3 and failed == 0
