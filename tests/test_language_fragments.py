"""English patterns found by error analysis, continued: verb-less travel fragments, what is
behind after a turn, descriptions attached to the noun they describe, and "right" that
means correct, not a side."""

from language_steps import steps_of
from marco_asp.language import parse_text
from marco_asp.solving.facts import Floor, Thing


def test_verbless_path_to_path_is_a_travel():
    [steps] = steps_of("yellow hall to blue hall")
    assert steps == [
        (
            "travel",
            {
                "path": (("sees", "floor(yellow)", "front"),),
                "until": (("sees", "floor(blue)", "side"),),
            },
        )
    ]
    [steps] = steps_of("down the grassy hall till you hit the yellow hall")
    assert steps == [
        (
            "travel",
            {
                "path": (("sees", "floor(grass)", "front"),),
                "until": (("sees", "floor(yellow)", "side"),),
            },
        )
    ]
    [steps] = steps_of("then the grassy hall to the yellow hall until they intersect")
    assert steps[0][0] == "travel" and steps[0][1]["path"] == (("sees", "floor(grass)", "front"),)


def test_a_continuation_with_until_travels():
    [first, second] = steps_of("go down the blue hall. until you get to a dead end.")
    assert second == [("travel", {"until": (("sees", "deadend", "here"),)})]


def test_descriptions_without_a_goal_stay_checks():
    # is/should be, or no goal named: a view, not a move
    [steps] = steps_of("the blue hall is to your left")
    assert steps[0][0] == "verify"
    [steps] = steps_of("a grey hall to your right")
    assert steps is None or steps[0][0] != "travel"


def test_right_meaning_correct_is_not_a_turn():
    [steps] = steps_of(
        "if you are in the right place you should be at the intersection of black and yellow"
    )
    assert [k for k, _ in steps] == ["verify"]
    assert ("sees", "intersection", "here") in steps[0][1]["expect"]


def test_what_is_at_your_back_inside_a_description_is_behind():
    [steps] = steps_of(
        "Orient yourself along the stone hall with the end of the hall containing the easel at your back"
    )
    assert steps == [
        (
            "turn",
            {
                "until": (("sees", "floor(gravel)", "front"),),
                "away": (("sees", "obj(easel)", "ahead"),),
            },
        )
    ]


def test_at_the_end_of_it_describes_the_hall_faced():
    [steps] = steps_of("turn to face the black hallway with the easel at the end of it")
    assert steps == [
        ("turn", {"until": (("sees", "floor(gravel)", "front"), ("sees", "obj(easel)", "ahead"))})
    ]


def test_where_after_a_goal_describes_the_goal():
    [steps] = steps_of(
        "take a right onto the green path all the way to the end of the hall "
        "where the green and yellow paths meet in a corner"
    )
    turn, travel = steps
    assert turn == ("turn", {"direction": "right"})  # no precondition: no implicit travel
    assert travel[0] == "travel" and ("sees", "end", "here") in travel[1]["until"]
    assert ("sees", "floor(yellow)", "any") in travel[1]["until"]


def test_face_away_and_back_against_structures():
    [steps] = steps_of("Face away from the dead end")
    assert steps == [("turn", {"until": (("sees", "path", "front"), ("sees", "wall", "back"))})]
    [steps] = steps_of("face away from the easel")  # behind, down the corridor
    assert steps == [("turn", {"away": (("sees", "obj(easel)", "front"),)})]
    [steps] = steps_of("Place your back against the 'T' intersection")
    assert steps == [
        (
            "turn",
            {
                "until": (
                    ("sees", "wall", "back"),
                    ("sees", "path", "left"),
                    ("sees", "path", "right"),
                )
            },
        )
    ]
    [steps] = steps_of("turn so that your back is to the wall")
    assert steps == [("turn", {"until": (("sees", "wall", "back"),)})]


def test_a_full_stop_before_a_digit_ends_a_sentence_except_after_an_abbreviation():
    from marco_asp.language.text import split_sentences

    assert split_sentences("take the 1st rt. 1st lft.") == ["take the 1st rt", "1st lft"]
    assert split_sentences("go to pos. 5") == ["go to pos. 5"]
    assert split_sentences("this is position no. 4") == ["this is position no. 4"]
    # the second sentence's turn is no longer lost
    kinds = [
        [s.kind for s in sm.readings[0].steps] for sm in parse_text("1st rt. 1st lft.").sentences
    ]
    assert kinds == [["travel", "turn"], ["travel", "turn"]]


def test_towards_an_intersection_named_by_its_path_can_travel_to_it():
    sm = parse_text("take the wood path towards the red brick intersection").sentences[0]
    turn, travel = sm.readings
    assert [s.kind for s in turn.steps] == ["turn"]  # alone: only the orientation
    [step] = travel.steps
    assert (
        step.kind == "travel"
        and ("sees", Thing("intersection"), "here") in step.args["until"].atoms
    )
    # followed by a sentence that does not travel ("this will be position 3"): it goes there
    first = parse_text(
        "follow the plain cement towards the blue path intersection. this will be position 3."
    ).sentences[0]
    assert ("sees", Floor("blue"), "side") in first.readings[0].steps[0].args["until"].atoms


def test_digits_with_times_repeat():
    [steps] = steps_of("walk forward 3 times")
    assert steps == [("travel", {"count": 3})]


def test_pictures_of_an_of_phrase_are_where_the_head_noun_is():
    [steps] = steps_of("turn so that the pics of towers are to your back")
    assert steps == [("turn", {"until": (("sees", "pic(tower)", "back"),)})]
