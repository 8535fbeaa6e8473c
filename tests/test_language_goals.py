"""Goals described, not routed: the readings that make find steps for
asp/find_goal.lp -- find/look-for commands, "it is at ..." and a place alone as the
goal described, "position N has ..." -- and the sentences that must stay what they
were (a check, a travel).  Every sentence here is invented."""

from language_steps import steps_of
from marco_asp.language import parse_text


def test_find_and_look_for_are_searches_for_the_place_described():
    [steps] = steps_of("find the sofa")
    assert steps == [("find", {"until": (("sees", "obj(sofa)", "here"),)})]
    [steps] = steps_of("look for the stone hall")
    assert steps == [("find", {"until": (("sees", "floor(gravel)", "front"),)})]
    # the walls the pictures are on are not a place of their own
    [steps] = steps_of("locate the corridor with towers on the walls")
    assert steps == [("find", {"until": (("sees", "pic(tower)", "front"),)})]


def test_a_place_looked_for_has_its_floors_on_any_side():
    [steps] = steps_of("search for the corner where the wood and the blue floors meet")
    kind, args = steps[0]
    assert kind == "find"
    assert ("sees", "floor(wood)", "any") in args["until"] and (
        "sees",
        "floor(blue)",
        "any",
    ) in args["until"]


def test_until_you_find_still_ends_a_travel():
    [steps] = steps_of("walk forward until you find the lamp")
    assert steps == [("travel", {"until": (("sees", "obj(lamp)", "here"),)})]


def test_it_is_at_a_place_is_the_goal_described():
    [steps] = steps_of("it is at the intersection of the brick and the wood halls, with a sofa")
    kind, args = steps[0]
    assert kind == "find" and args["described"] is True
    assert {
        ("sees", "intersection", "here"),
        ("sees", "obj(sofa)", "here"),
        ("sees", "floor(brick)", "any"),
        ("sees", "floor(wood)", "any"),
    } <= set(args["until"])
    [steps] = steps_of("it's where the stone hall crosses a hall with a lamp")
    assert steps[0][0] == "find" and ("sees", "obj(lamp)", "here") in steps[0][1]["until"]


def test_a_place_alone_is_the_goal_described():
    [steps] = steps_of("at the corner of the grey and the blue halls.")
    assert steps[0][0] == "find" and steps[0][1]["described"] is True


def test_position_has_an_object_is_found_there_then_declared():
    [steps] = steps_of("position 4 has a lamp")
    assert steps == [
        ("find", {"until": (("sees", "obj(lamp)", "here"),), "described": True}),
        ("declare", {"goal": 4}),
    ]


def test_descriptions_that_are_not_the_goal_stay_checks():
    # "there is", "you are at": what the follower sees, not where the goal is
    [steps] = steps_of("there is a sofa at this corner")
    assert steps[0][0] == "verify"
    [steps] = steps_of("you are at the corner of the grey and the blue halls")
    assert steps[0][0] == "verify"
    # "it is on your left" is a thing mentioned before, off to one side
    steps = steps_of("a hall opens ahead. it is on your left")
    assert steps[1][0][0] != "find"


def test_the_next_place_named_as_a_position_is_still_a_travel():
    [steps] = steps_of("the next intersection is position 6")
    assert [k for k, _ in steps] == ["travel", "declare"]


def test_described_flag_becomes_a_unary_fact():
    facts = parse_text("it is at the lamp").facts_text()
    assert "step(s(1,1,1),find)." in facts and "described(s(1,1,1))." in facts
