"""Terse routes (issue 24, item 4): a distance alone, a number before "more" and its unit,
a hall named after "then", a place named alone as the way on, "arrive at", and a turn at
the N-th place counted from ahead -- each with the sentence it must not change.  On the
COMB (tests/asp_maps.py):

       x=0       x=1       x=2       x=3       x=4       x=5
y=0    A ------- B ------- L ------- Z ------- o ------- F
         blue      blue      blue      brick     brick   (sofa)
                 |       (lamp)     |(easel)
                 | wood             | wood
y=1              G                  H (chair)

Every sentence here is invented."""

from __future__ import annotations

import pytest

from asp_facts import STRICT
from asp_maps import MA, MB, MF, MG, ML, comb
from language_steps import steps_of
from marco_asp.language import parse_text
from marco_asp.solving.planner import Planner
from marco_asp.world.simulator import Pose


@pytest.fixture(scope="module")
def planner():
    return Planner(comb(), without=STRICT)


def _end(planner, text, start):
    plan = planner.solve(parse_text(text), start)
    assert plan.ok, plan.reason
    return plan.final.place, plan.final.heading


def test_a_distance_alone_is_a_travel_but_not_with_is():
    assert steps_of("then one segment") == [[("travel", {"count": 1})]]
    assert steps_of("three blocks") == [[("travel", {"count": 3})]]
    # a distance said with "is" describes, it does not move
    [steps] = steps_of("the lamp is one segment ahead")
    assert steps is None or all(kind != "travel" or "count" not in a for kind, a in steps)


def test_a_number_before_more_counts_the_unit():
    assert steps_of("2 more blocks") == [[("travel", {"count": 2})]]
    assert steps_of("go two more segments") == [[("travel", {"count": 2})]]
    # a bare number beside "is" stays a position
    [steps] = steps_of("2 is at the sofa")
    assert steps[-1] == ("declare", {"goal": 2})


def test_a_hall_after_then_is_the_way_on_even_without_a_travel_before(planner):
    # G north to B, left (west), then blue: down the blue hall to its end A
    assert _end(planner, "go forward one segment. left. then blue.", Pose(MG, 0)) == (MA, 270)
    # without "then" a bare floor is what is seen, not a move
    assert _end(planner, "go forward one segment. left. blue.", Pose(MG, 0)) == (MB, 270)


def test_a_place_named_alone_is_the_way_on_a_statement_of_it_is_a_check(planner):
    # "the lamp." then a turn: walk to the lamp first
    assert _end(planner, "the lamp. turn around.", Pose(MA, 90)) == (ML, 270)
    # "it is at the lamp." with a move after it: said in passing (a check), no search
    assert _end(planner, "it is at the lamp. turn around.", Pose(MA, 90)) == (MA, 270)


def test_until_you_arrive_at_ends_the_travel(planner):
    [steps] = steps_of("walk forward until you arrive at the sofa")
    assert steps == [("travel", {"until": (("sees", "obj(sofa)", "here"),)})]
    assert _end(planner, "walk forward till you arrive at the sofa.", Pose(MA, 90))[0] == MF
    # "at the sofa" with no arriving verb is where the step starts
    [steps] = steps_of("at the sofa walk forward")
    assert "pre" in steps[0][1]


def test_the_second_intersection_is_not_the_one_stood_at(planner):
    # from F facing west the first intersection ahead is Z, the second B
    assert _end(planner, "turn left at the second intersection.", Pose(MF, 270)) == (MB, 180)
    assert _end(planner, "make a left at the second intersection.", Pose(MF, 270)) == (MB, 180)
    assert _end(planner, "go left at the 2nd intersection.", Pose(MF, 270))[0] == MG
    # the first intersection ahead of F is Z
    assert _end(planner, "turn left at the first intersection.", Pose(MF, 270)) == ((3, 0), 180)
