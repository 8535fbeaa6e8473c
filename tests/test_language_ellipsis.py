"""Ellipsis, coordination and reference in the front end, followed on the HOOK map
(tests/asp_maps.py), each where the reading applies and where it must not:

        A ------- B ------- C ------- D         blue A..C, brick C..D
        |       (lamp)      |       (chair)
        E (wood)            F (sofa, grass)
"""

from __future__ import annotations

import pytest

from asp_facts import STRICT
from asp_maps import A, B, C, D, hook
from language_steps import follow, steps_of
from marco_asp.language import parse_text
from marco_asp.solving.planner import Planner
from marco_asp.world.simulator import Pose


@pytest.fixture(scope="module")
def planner():
    return Planner(hook(), without=STRICT)


def kinds(text):
    return [[kind for kind, _ in sentence or []] for sentence in steps_of(text)]


# -- ellipsis: a verb-less phrase continues the verb before -----------------------------


def test_then_a_bare_place_continues_the_travel(planner):
    assert kinds("walk to the lamp, then the chair") == [["travel", "travel"]]
    assert follow(planner, "walk to the lamp, then the chair", Pose(A, 90)).final == Pose(D, 90)
    # across sentences, after "then": "go down the blue hall. then the brick hall."
    assert kinds("go down the blue hall. then the brick hall.") == [["travel"], ["travel"]]


def test_a_description_after_then_is_not_a_travel():
    # "is", a side or a direction make it a check or a turn
    assert kinds("walk to the lamp, then the chair should be ahead") == [["travel", "verify"]]
    assert kinds("walk to the lamp. the chair is on your left.")[1] != ["travel"]
    # no travel before, but a hall after "then" is still the way on (issue 24, item 4:
    # "left. then blue."): down it; a hall said with "is" stays a check
    assert kinds("turn left. then the blue hall.")[1] == ["travel"]
    assert kinds("turn left. then the blue hall is ahead.")[1] == ["verify"]


# -- coordination: two verbs, one goal -------------------------------------------------------


def test_turn_and_walk_to_the_chair_turns_to_face_it_first(planner):
    steps = steps_of("turn and walk to the chair")[0]
    assert steps[0] == ("turn", {"until": (("sees", "obj(chair)", "ahead"),)})
    assert steps[1][0] == "travel"
    plan = follow(planner, "turn and walk to the chair", Pose(B, 270))
    assert plan.final == Pose(D, 90)
    assert plan.steps[0].kind == "turn" and plan.steps[0].inferred is None  # said, not inferred


def test_turn_and_walk_without_a_goal_makes_no_turn_of_its_own():
    assert kinds("turn and walk forward twice") == [["travel"]]


# -- reference: "this hall" is the hall just described ---------------------------------------


def test_this_hall_is_the_hall_described_before(planner):
    text = "go down the blue hall to the grass hall. turn right into this hall."
    facts = parse_text(text).facts_text()
    assert "sees(v(2,1,1),floor(grass),front)." in facts
    assert follow(planner, text, Pose(A, 90)).final == Pose(C, 180)


def test_this_hall_off_to_one_side_needs_the_turn(planner):
    text = "there is a grass hall to your right. take this hall."
    turn = steps_of(text)[1][0]
    assert turn[0] == "turn" and turn[1]["direction"] == "right"
    # taking it is first a turn onto it (the distance would come next)
    assert follow(planner, text, Pose(C, 90)).final == Pose(C, 180)
    # said of a hall straight ahead, "take this hall" needs no turn
    assert kinds("there is a grass hall in front of you. take this hall.")[1] == ["travel"]


def test_this_hall_after_an_object_stays_the_hall_one_is_in():
    # the last thing mentioned is the chair: "this hall" names no floor
    facts = parse_text(
        "go down the blue hall to the chair. follow this hall to the end."
    ).facts_text()
    second = [line for line in facts.splitlines() if line.startswith("sees(v(2,")]
    assert second == ["sees(v(2,1,1),end,here)."]


# -- "that intersection": the one just reached, or where the path turned onto opens -----------


def test_at_that_intersection_turn_onto_a_path_is_where_that_path_opens(planner):
    steps = steps_of("take a left onto the grass hall at that intersection")[0]
    assert ("sees", "floor(grass)", "left") in steps[0][1]["pre"]
    # from the chair (D) facing west: C is where the grass hall opens on the left
    plan = follow(planner, "take a left onto the grass hall at that intersection", Pose(D, 270))
    assert plan.final == Pose(C, 180)
    # "the intersection" (no reference back) names no floor
    steps = steps_of("at the intersection, take a left onto the grass hall")[0]
    assert steps[0][1]["pre"] == (("sees", "intersection", "here"),)


def test_at_that_intersection_stop_stops_where_one_is(planner):
    assert kinds("at that intersection stop") == [["declare"]]
    assert follow(planner, "at that intersection stop", Pose(C, 90)).final == Pose(C, 90)
    # "stop at the next intersection" still travels to it
    assert kinds("stop at the intersection") == [["travel", "declare"]]


# -- a colour or material alone names the hall with that floor ---------------------------------


def test_a_colour_alone_is_the_hall_of_that_floor(planner):
    assert steps_of("take the blue to the grass")[0] == [
        (
            "travel",
            {
                "path": (("sees", "floor(blue)", "front"),),
                "until": (("sees", "floor(grass)", "side"),),
            },
        )
    ]
    assert follow(planner, "take the blue to the grass", Pose(A, 90)).final == Pose(C, 90)
    # before an object the colour describes the object, not a hall
    assert steps_of("go to the blue lamp")[0] == [
        ("travel", {"until": (("sees", "obj(lamp)", "here"),)})
    ]
