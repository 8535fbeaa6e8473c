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


def _kinds(text):
    return [[k for k, _ in steps] if steps is not None else None for steps in steps_of(text)]


def test_a_goal_subject_makes_every_phrasing_one_described_goal():
    # the goal is the subject, whatever the words of the description: a described find
    # of the description and the goal declared there
    corner = {
        ("sees", "corner", "here"),
        ("sees", "floor(wood)", "any"),
        ("sees", "floor(blue)", "any"),
    }
    for text in (
        "position 3 is at the corner of the wood and the blue halls",
        "pos 3 will be at the corner of the wood and the blue halls",
        "then 3 is at the corner of the wood and the blue halls",
        "but position three is the corner of the wood and the blue halls",
        "the corner of the wood and the blue halls is position 3",
    ):
        [steps] = steps_of(text)
        assert [k for k, _ in steps] == ["find", "declare"], text
        assert steps[0][1]["described"] is True and steps[1][1] == {"goal": 3}, text
        assert corner <= set(steps[0][1]["until"]), text


def test_your_goal_is_the_goal_named_as_a_noun():
    # "goal", "destination", "target" name the goal: "your goal is X" = "position ? is X"
    for text in ("your goal is the sofa", "the destination is the sofa", "your target is the sofa"):
        [steps] = steps_of(text)
        assert steps == [
            ("find", {"until": (("sees", "obj(sofa)", "here"),), "described": True}),
            ("declare", {}),
        ], text
    # ... and "this is your goal" is where the route leads, as "this is position 2"
    assert _kinds("this is your destination") == [["declare"]]


def test_the_subject_is_decided_clause_by_clause():
    # "..., but 2 is at X", "go forward, and it is at X": the goal subject opens a clause
    # of its own, not only the sentence
    [steps] = steps_of("from there I am not sure, but 2 is at the sofa")
    assert [k for k, _ in steps] == ["find", "declare"]
    [steps] = steps_of("go forward one segment, and it is at the sofa")
    assert [k for k, _ in steps] == ["travel", "find"]
    # "after that" joins; the subject "it" follows it
    [steps] = steps_of("after that it is at the sofa")
    assert [k for k, _ in steps] == ["find"]


def test_two_halls_named_apart_meet_where_the_goal_is():
    # "3 is where the blue hall meets the wood hall": each hall on some side of the
    # place, not both faced at once
    [steps] = steps_of("3 is where the blue hall meets the wood hall")
    assert steps[0] == (
        "find",
        {
            "until": (("sees", "floor(blue)", "any"), ("sees", "floor(wood)", "any")),
            "described": True,
        },
    )
    # "the corner where the blue and the wood floors meet." alone names the goal too
    [steps] = steps_of("the corner where the blue and the wood floors meet.")
    assert steps[0][0] == "find" and ("sees", "corner", "here") in steps[0][1]["until"]


def test_a_place_or_object_alone_is_the_goal_but_not_a_phrase_listed_after_a_clause():
    assert _kinds("the intersection with the lamp.") == [["find"]]
    assert _kinds("the sofa.") == [["find"]]
    # a phrase after "then" continues the clause before it: a check here, not a goal
    assert _kinds("you see a sofa and then a lamp") == [["verify", "verify"]]
    # ordered or counted, it is a route fragment ("first intersection.")
    assert _kinds("first intersection.") == [["verify"]]


def test_the_goal_where_the_route_ends_is_not_searched_for():
    # "this is position 5" and "at X is position N" put the goal where the route leads:
    # a declare (with X where it starts), never a search elsewhere
    assert _kinds("at the end of this hall is position 3") == [["declare"]]
    [steps] = steps_of("at the corner with the sofa, this is position 2")
    assert [k for k, _ in steps] == ["declare"] and "pre" in steps[0][1]
    assert _kinds("this intersection is position 2") == [["declare"]]
    # a place further on named as the position is still a travel there
    assert _kinds("position 5 is at the end of the brick hall") == [["travel", "declare"]]
    assert _kinds("the next intersection is position 6") == [["travel", "declare"]]


def test_a_number_is_a_position_only_as_a_subject():
    # "3 is at ...", "1 has a bench": the number is the goal; "2 more blocks" counts
    assert _kinds("then 1 has a bench") == [["find", "declare"]]
    assert "declare" not in (_kinds("2 more blocks")[0] or [])
