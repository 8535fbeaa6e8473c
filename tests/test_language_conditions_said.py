"""Conditions said in other words (frames.py, ``_condition_idioms``) and pictures said
of a hall's walls, followed on two maps of tests/asp_maps.py, each where the reading
applies and where it must not.

COMB (travels and what ends them)::

        A ------- B ------- L ------- Z ------- o ------- F
          blue      blue      blue      brick     brick   (sofa)
                  |       (lamp)     |(easel)
                  | wood             | wood
                  G                  H (chair)

HOOK (pictures along the halls)::

        A --------------- B --------------- C --------------- D
        |   blue, fish     (lamp) blue,      |     brick        (chair)
        |                         tower      |
        | wood                               | grass, butterfly
        E                                    F (sofa)
"""

from __future__ import annotations

from asp_facts import STRICT
from asp_maps import MA, MB, ML, MZ, A, B, C, F
from language_steps import follow, steps_of
from marco_asp.solving.planner import Planner
from marco_asp.world.simulator import Pose


def until_of(text):
    return steps_of(text)[0][-1][1].get("until")


# -- "until it intersects with X": the hall met ends the travel -----------------------


def test_until_it_intersects_with_a_hall_stops_where_that_hall_opens(on_comb):
    text = "go down the blue hall until it intersects with the wood hall"
    assert until_of(text) == (("sees", "floor(wood)", "side"),)
    assert follow(on_comb, text, Pose(MA, 90)).final == Pose(MB, 90)
    # "crosses" without "with" says the same
    assert until_of("follow the blue hall until it crosses the wood") == (
        ("sees", "floor(wood)", "side"),
    )


def test_what_the_meeting_place_has_is_part_of_the_condition(on_comb):
    # the first wood hall (at B) has no easel: the travel goes on to Z
    text = "go down the blue hall until it intersects with the wood hall and has an easel"
    assert until_of(text) == (("sees", "floor(wood)", "side"), ("sees", "obj(easel)", "here"))
    assert follow(on_comb, text, Pose(MA, 90)).final == Pose(MZ, 90)


def test_a_meeting_said_of_you_is_not_a_hall_met(on_comb):
    # "until you meet the easel": the follower arrives at the easel (no hall met)
    assert until_of("go down the blue hall until you meet the easel") == (
        ("sees", "obj(easel)", "here"),
    )
    assert follow(
        on_comb, "go down the blue hall until you meet the easel", Pose(MA, 90)
    ).final == Pose(MZ, 90)


# -- "until you look to the right and see X": X on that side --------------------------


def test_look_to_a_side_and_see_names_that_side(on_comb):
    text = "go down the blue hall until you can look to the right and see a wood hall"
    assert until_of(text) == (("sees", "floor(wood)", "right"),)
    assert follow(on_comb, text, Pose(MA, 90)).final == Pose(MB, 90)
    # "stop when you look right and see ..." travels there and stops
    steps = steps_of("walk forward. stop when you look to the right and see a wood hall")[1]
    assert [k for k, _ in steps] == ["travel", "declare"]
    assert steps[0][1]["until"] == (("sees", "floor(wood)", "right"),)


def test_a_look_and_see_without_a_condition_word_is_no_travel_condition():
    # nothing is travelled until: it stays a description of the view
    assert [k for k, _ in steps_of("look to the right and see a wood hall")[0]] == ["verify"]


# -- "the hall where you can see X" is the hall with X ----------------------------------


def test_where_you_see_describes_the_hall_named(on_comb):
    text = "face the blue hall where you can see an easel"
    turn = steps_of(text)[0][0]
    assert turn[0] == "turn" and ("sees", "obj(easel)", "ahead") in turn[1]["until"]
    # both ways at B are blue; only the east one leads to the easel
    assert follow(on_comb, text, Pose(MB, 0)).final == Pose(MB, 90)


def test_where_you_see_after_a_turn_stays_a_condition():
    # no noun before "where": it says when to turn, not what a hall has
    turn = steps_of("turn left where you see the lamp")[0][-1]
    assert turn[0] == "turn" and turn[1]["direction"] == "left"
    assert "with" not in str(turn)


# -- pictures on the walls of a hall ----------------------------------------------------


def test_the_walls_pictures_hang_on_are_not_a_wall_to_face(on_hook):
    text = "turn to face the blue hall with the towers on both sides of the walls"
    view = steps_of(text)[0][0][1]["until"]
    assert ("sees", "wall", "front") not in view
    assert ("sees", "floor(blue)", "front") in view and ("sees", "pic(tower)", "ahead") in view
    # at B the east hall has the towers; at A they are further down the same hall
    assert follow(on_hook, text, Pose(B, 0)).final == Pose(B, 90)
    assert follow(on_hook, text, Pose(A, 180)).final == Pose(A, 90)


def test_the_nearest_pictures_are_those_in_front(on_hook):
    view = steps_of("turn to face the walls with the immediate tower pictures")[0][0][1]["until"]
    assert view == (("sees", "pic(tower)", "front"),)
    # at A the towers are only further down: the immediate pictures are fish
    plan = follow(on_hook, "turn to face the walls with the immediate fish pictures", Pose(A, 180))
    assert plan.final == Pose(A, 90)


def test_a_wall_is_still_a_wall_without_pictures():
    assert steps_of("face the wall")[0][0][1]["until"] == (("sees", "wall", "front"),)
    assert ("sees", "wall", "back") in steps_of("turn so that the wall is behind you")[0][0][1][
        "until"
    ]


def test_what_is_said_after_a_coordinated_phrase_is_said_of_it(on_hook):
    text = "turn so that you are facing the fish, and the towers are on the walls behind you"
    view = steps_of(text)[0][0][1]["until"]
    assert ("sees", "pic(tower)", "back") in view and ("sees", "pic(fish)", "back") not in view
    assert follow(on_hook, text, Pose(B, 90)).final == Pose(B, 270)


# -- an object to one side: seen down the corridor that way -------------------------------


def test_until_an_object_is_on_your_right_looks_down_the_side_hall(on_comb):
    text = "walk down the blue hall until the chair is on your right"
    assert until_of(text) == (("sees", "obj(chair)", "right"),)
    # the chair stands at H, down the side hall south of Z: facing east it is on the right
    assert follow(on_comb, text, Pose(MA, 90)).final == Pose(MZ, 90)
    # "you see a chair on the left" names the other side: walking west it is on the left
    assert until_of("keep going until you see a chair on the left") == (
        ("sees", "obj(chair)", "left"),
    )


def test_an_object_said_aside_in_a_description_is_not_checked():
    # "the chair is on your right" said in passing is no check (as before)
    assert steps_of("the chair is on your right")[0] is None


# -- the ways one can go, said in a when-clause ------------------------------------------
#
# On HOOK, facing 0 at C the hall ends (wall ahead) and one can only go left (the blue
# hall to B) or right (the brick hall to D): a T.


def test_the_ways_one_can_go_onto_a_hall_are_that_hall_to_a_side(on_hook):
    text = "go all the way until the end where you can only turn right or left onto a blue path"
    assert until_of(text) == (("sees", "tee", "here"), ("sees", "floor(blue)", "side"))
    assert follow(on_hook, text, Pose(F, 0)).final == Pose(C, 0)


def test_when_you_can_only_go_left_or_right_you_are_there(on_hook):
    text = "when you can either turn only right or left onto a brick path, you are at position 4"
    steps = steps_of(text)[0]
    assert steps == [
        ("declare", {"pre": (("sees", "tee", "here"), ("sees", "floor(brick)", "side")), "goal": 4})
    ]
    plan = follow(on_hook, text, Pose(F, 0))
    assert plan.final == Pose(C, 0) and plan.declared


def test_the_verb_inside_a_when_clause_is_the_conditions_own():
    # "when you are at the lamp, turn left": where to turn, not a check made first
    assert steps_of("when you are at the lamp, turn left")[0] == [
        ("turn", {"direction": "left", "pre": (("sees", "obj(lamp)", "here"),)})
    ]
    # said as a statement it stays a check
    assert [k for k, _ in steps_of("you are at the lamp. turn left.")[0]] == ["verify"]


# -- away from an object; the longer end of a hall ----------------------------------------


def test_away_from_an_object_leaves_it_behind(on_comb):
    text = "go one space away from the easel"
    assert steps_of(text)[0][0][1]["away"] == (("sees", "obj(easel)", "front"),)
    # facing the easel (at Z) from L, the step away is back west, not onto the easel
    assert follow(on_comb, text, Pose(ML, 90)).final == Pose(MB, 270)


def test_to_the_longer_end_of_the_hall_starts_facing_that_way():
    from asp_maps import BM, BW, BX, BZ, branch

    planner = Planner(branch(), without=STRICT)
    steps = steps_of("go to the longer end of the hallway")[0]
    assert steps == [
        ("travel", {"toward": (("sees", "long", "front"),), "until": (("sees", "end", "here"),)})
    ]
    # at M the hall runs 3 segments east and 1 west; at X 3 west and 1 east.  (At M the
    # one-segment branch south is as short as the way west: "the shorter end" has two
    # equally good plans there, so it is asked at X, where the hall has no branch.)
    assert follow(planner, "go to the longer end of the hallway", Pose(BM, 270)).final == Pose(
        BZ, 90
    )
    assert follow(planner, "go to the shorter end of the hallway", Pose(BX, 270)).final == Pose(
        BZ, 90
    )
    assert follow(planner, "go to the longer end of the hallway", Pose(BX, 90)).final == Pose(
        BW, 270
    )
    # "the end of the hall" with no length said has no way of its own
    assert "toward" not in steps_of("go to the end of the hallway")[0][0][1]


def test_a_hall_faced_with_no_floor_of_a_kind_is_not_that_floor():
    from asp_maps import CX, cross

    planner = Planner(cross(), without=STRICT)
    view = steps_of("face the hall with no wood floor")[0][0][1]["until"]
    assert view == (("unsees", "floor(wood)", "front"),)
    # at X the wood hall runs north: facing it, the follower turns away from it
    assert follow(planner, "face the hall with no wood floor", Pose(CX, 0)).final.heading != 0
    assert follow(planner, "face the hall with the wood floor", Pose(CX, 90)).final == Pose(CX, 0)
    # "no furniture" names no floor, but no object at all down that hall (generic.lp)
    assert steps_of("face the hall with no furniture")[0] == [
        ("turn", {"until": (("unsees", "obj(thing)", "front"), ("sees", "path", "front"))})
    ]


def test_a_distance_said_with_a_side_goes_that_way(on_comb):
    assert steps_of("then two movements to the right")[0] == [
        ("turn", {"direction": "right"}),
        ("travel", {"count": 2}),
    ]
    # at A facing north (a wall), one movement to the right is the segment east to B
    assert follow(on_comb, "one movement to the right", Pose(MA, 0)).final == Pose(MB, 90)
    # where something is ("the lamp is two blocks to your right") makes no turn
    assert not any(
        k == "turn" for k, _ in (steps_of("the lamp is two blocks to your right")[0] or [])
    )
