"""asp/winding.lp: a travel said of a winding hall follows it round its corners, on the
WIND map (tests/asp_maps.py):

        A ------- B                 A, G, E dead ends; B, D corners; C a T
                  |
        G ------- C ------- D
                            |
                            E (chair)
"""

from __future__ import annotations

import pytest

from asp_facts import STRICT
from asp_maps import WA, WB, WC, WD, WE, wind
from marco_asp.language import parse_text
from marco_asp.replay.executor import execute
from marco_asp.solving.planner import Planner
from marco_asp.world.simulator import Pose


@pytest.fixture(scope="module")
def planner():
    return Planner(wind(), without=STRICT)


def follow(planner, text, start):
    facts = parse_text(text).facts_text()
    plan = planner.solve(facts, start)
    run = execute(planner.map, plan, start, facts)
    assert run.error is None and run.final == plan.final
    return plan


def test_a_winding_hall_is_followed_round_its_corners_to_where_it_branches(planner):
    plan = follow(planner, "go all the way down the winding hall", Pose(WA, 90))
    # round the corner at B; C is a T (the hall branches), so the hall's end is there
    assert plan.final == Pose(WC, 180)
    assert plan.steps[0].inferred == "winding"


def test_from_the_t_the_winding_hall_goes_round_d_to_the_dead_end(planner):
    plan = follow(planner, "follow the winding hall until you reach the dead end", Pose(WC, 90))
    assert plan.final == Pose(WE, 180)
    plan = follow(planner, "follow the winding hall to the chair", Pose(WC, 90))
    assert plan.final == Pose(WE, 180)


def test_a_hall_not_said_to_wind_stops_at_the_first_corner(planner):
    assert follow(planner, "go all the way down the hall", Pose(WA, 90)).final == Pose(WB, 90)
    assert follow(
        planner, "follow the hall until you reach the dead end", Pose(WC, 90)
    ).final != Pose(WE, 180)


def test_without_the_module_a_winding_hall_is_a_straight_travel():
    plain = Planner(wind(), without=STRICT + ("winding",))
    plan = plain.solve(
        parse_text("go all the way down the winding hall").facts_text(), Pose(WA, 90)
    )
    assert plan.final == Pose(WB, 90)


def test_as_far_as_it_will_go_follows_the_hall_round_its_corners(planner):
    # "as far as it (will) go(es)": the hall's own extent, round its corners
    plan = follow(planner, "follow this hall for as far as it will go", Pose(WC, 90))
    assert plan.final == Pose(WE, 180)
    plan = follow(planner, "keep going down this hallway for as long as it will go", Pose(WA, 90))
    assert plan.final == Pose(WC, 180)
    # "as far as you can" is the end of the straight stretch, as before
    assert follow(planner, "go as far as you can", Pose(WC, 90)).final == Pose(WD, 90)
