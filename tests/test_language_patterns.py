"""General English patterns found by error analysis of the planner's failures:
descriptions are checks, the hall named in "the end of the X hall" is the one travelled,
"it"/"there" refer back, side descriptions, positions named as places ahead, counts that
start at a landmark, and turn-only readings of open-ended "onto"/"towards"."""

from language_steps import steps_of
from marco_asp.language import parse_text


def test_there_is_with_a_distance_is_a_check_ahead_not_a_travel():
    [steps] = steps_of("There is a bench two segments farther down the hall (in front of you)")
    assert steps == [("verify", {"expect": (("sees", "obj(barstool)", "front"),)})]
    [steps] = steps_of("you should see a chair two blocks ahead")
    assert steps == [("verify", {"expect": (("sees", "obj(chair)", "front"),)})]
    [steps] = steps_of("at the end of the hall there is a chair")
    assert steps == [("verify", {"expect": (("sees", "obj(chair)", "ahead"),)})]
    [steps] = steps_of("there is a lamp in this intersection")
    assert steps[0][0] == "verify" and ("sees", "obj(lamp)", "here") in steps[0][1]["expect"]


def test_end_of_a_named_hall_travels_that_hall_to_its_end():
    [steps] = steps_of("move to the end of the rock floor alley")
    assert steps == [
        (
            "travel",
            {"path": (("sees", "floor(gravel)", "front"),), "until": (("sees", "end", "here"),)},
        )
    ]
    [steps] = steps_of("go to the end of the hall")
    assert steps == [("travel", {"until": (("sees", "end", "here"),)})]


def test_it_and_there_refer_to_the_last_thing_mentioned():
    _, move = steps_of("face the chair. move to it")
    assert move == [("travel", {"until": (("sees", "obj(chair)", "here"),)})]
    _, go = steps_of("you will see a lamp. go there")
    assert go == [("travel", {"until": (("sees", "obj(lamp)", "here"),)})]
    seen, take = steps_of("an alley to your left. take it.")
    assert seen == [("verify", {"expect": (("sees", "path", "left"),)})]
    assert take == [("turn", {"direction": "left"}), ("travel", {})]
    # the coordinated object is what one moves to
    _, move = steps_of("you should be facing flowered carpet and an easel. move to it")
    assert move[0][0] == "travel" and ("sees", "obj(easel)", "here") in move[0][1]["until"]
    # without anything to refer to, the travel stays open
    [steps] = steps_of("move to it")
    assert steps == [("travel", {})]


def test_side_descriptions_are_checks_not_turns():
    [steps] = steps_of("to your left and right should be blue carpet")
    assert steps == [
        ("verify", {"expect": (("sees", "floor(blue)", "left"), ("sees", "floor(blue)", "right"))})
    ]
    [steps] = steps_of("to your left is gray floor")
    assert steps == [("verify", {"expect": (("sees", "floor(gravel)", "left"),)})]
    [steps] = steps_of("go to your left and turn right")  # a verb: still actions
    assert [k for k, _ in steps] == ["turn", "travel", "turn"]


def test_a_position_named_as_a_place_ahead_is_reached_first():
    [steps] = steps_of("the next junction is position 2")
    assert steps == [
        ("travel", {"count": 1, "until": (("sees", "intersection", "here"),)}),
        ("declare", {"goal": 2}),
    ]
    [steps] = steps_of("the end of this hall is 5")
    assert steps == [("travel", {"until": (("sees", "end", "here"),)}), ("declare", {"goal": 5})]
    [steps] = steps_of("one intersection past the lamp is 7")
    assert steps == [
        ("travel", {"until": (("sees", "obj(lamp)", "here"),)}),
        ("travel", {"count": 1, "until": (("sees", "intersection", "here"),)}),
        ("declare", {"goal": 7}),
    ]
    [steps] = steps_of("this is position 5")
    assert steps == [("declare", {"goal": 5})]
    [steps] = steps_of("three is at the intersection of the blue hall")
    assert steps[-1][0] == "declare" and steps[-1][1]["goal"] == 3


def test_count_past_a_landmark_starts_at_the_landmark():
    [steps] = steps_of("walk one alley past the chair")
    assert steps == [
        ("travel", {"until": (("sees", "obj(chair)", "here"),)}),
        ("travel", {"count": 1, "until": (("sees", "path", "side"),)}),
    ]
    # a distance in segments is not counted from the landmark
    [steps] = steps_of("Go forward two segments, passing the bench")
    assert steps == [("travel", {"count": 2, "past": (("sees", "obj(barstool)", "here"),)})]


def test_open_ended_onto_and_towards_prefer_the_turn():
    [turn] = steps_of("take a right onto the blue path")
    [both] = steps_of("take a right onto the blue path", reading=1)
    assert turn == [("turn", {"direction": "right", "post": (("sees", "floor(blue)", "front"),)})]
    assert both == [
        ("turn", {"direction": "right"}),
        ("travel", {"path": (("sees", "floor(blue)", "front"),)}),
    ]
    [turn] = steps_of("take the black path towards the red brick intersection")
    assert turn == [
        ("turn", {"until": (("sees", "floor(gravel)", "front"), ("sees", "floor(brick)", "ahead"))})
    ]
    # with an end of its own the travel is the only reading
    sm = parse_text("take a right onto the blue path until you reach the chair").sentences[0]
    assert len(sm.readings) == 1 and [s.kind for s in sm.readings[0].steps] == ["turn", "travel"]


def test_open_ended_sentence_travels_when_the_next_one_does_not():
    sentences = parse_text(
        "follow the plain cement towards the blue path intersection. this will be position 3."
    ).sentences
    assert [s.kind for s in sentences[0].readings[0].steps] == ["travel"]
    assert sentences[0].readings[0].cost == 0 and sentences[0].readings[1].cost == 1
    sentences = parse_text("take a right onto the blue path. follow it to the chair").sentences
    assert [s.kind for s in sentences[0].readings[0].steps] == ["turn"]


def test_pronouns_in_conditions_are_not_resolved():
    # "where there is ...", "until they intersect": subjects of a condition, not goals
    _, stop = steps_of(
        "move forward past the hatrack. stop at the alley where there is green octagon floor to your left"
    )
    assert all("obj(hatrack)" not in str(args) for _, args in stop)


def test_a_distance_to_one_side_turns_that_way_then_travels():
    # "one movement to the left": a run to one side, with or without a verb
    for text in ("then one movement to the left", "walk two spaces to the right"):
        [steps] = steps_of(text)
        side = "left" if "left" in text else "right"
        assert [s[0] for s in steps] == ["turn", "travel"]
        assert steps[0][1] == {"direction": side} and steps[1][1]["count"] == (
            2 if "two" in text else 1
        )
    # said of a thing ("is"), it stays a description, not a move
    assert steps_of("the lamp is one block to the left") == [None]
    # a counted turn ("the second left") is still a travel past one side path, then the turn
    [steps] = steps_of("take the second left")
    assert [s[0] for s in steps] == ["travel", "turn"]
