"""The most frequent sentence shapes of the corpus (counted over the tag sequences of
both SingleSentence files): each sentence's facts, exactly.  The expected facts were
checked by hand against docs/facts.md and the gold paths (what the follower did)."""

import pytest

from marco_asp.language import parse_text


def facts_of(text):
    return {f"{fact}." for fact in parse_text(text).facts()}


CASES = {
    "walk forward twice": [
        "count(s(1,1,1),2).",
        "reading(1,1,0).",
        "sentence(1).",
        "step(s(1,1,1),travel).",
    ],
    "turn left": [
        "direction(s(1,1,1),left).",
        "reading(1,1,0).",
        "sentence(1).",
        "step(s(1,1,1),turn).",
    ],
    "turn right": [
        "direction(s(1,1,1),right).",
        "reading(1,1,0).",
        "sentence(1).",
        "step(s(1,1,1),turn).",
    ],
    "Go forward one segment to the intersection with a bare concrete hall": [
        "count(s(1,1,1),1).",
        "post(s(1,1,1),v(1,1,1)).",
        "reading(1,1,0).",
        "sees(v(1,1,1),floor(concrete),side).",
        "sees(v(1,1,1),intersection,here).",
        "sentence(1).",
        "step(s(1,1,1),travel).",
        "view(v(1,1,1)).",
    ],
    "turn so that the wall is on your left": [
        "reading(1,1,0).",
        "sees(v(1,1,1),wall,left).",
        "sentence(1).",
        "step(s(1,1,1),turn).",
        "until(s(1,1,1),v(1,1,1)).",
        "view(v(1,1,1)).",
    ],
    "turn to face the green hallway": [
        "reading(1,1,0).",
        "sees(v(1,1,1),floor(grass),front).",
        "sentence(1).",
        "step(s(1,1,1),turn).",
        "until(s(1,1,1),v(1,1,1)).",
        "view(v(1,1,1)).",
    ],
    "Place your back against the wall of the 'T' intersection": [
        "reading(1,1,0).",
        "sees(v(1,1,1),wall,back).",
        "sentence(1).",
        "step(s(1,1,1),turn).",
        "until(s(1,1,1),v(1,1,1)).",
        "view(v(1,1,1)).",
    ],
    "Go forward one segment": [
        "count(s(1,1,1),1).",
        "reading(1,1,0).",
        "sentence(1).",
        "step(s(1,1,1),travel).",
    ],
    "take a left": [
        "direction(s(1,1,1),left).",
        "direction(s(1,2,1),left).",
        "reading(1,1,0).",
        "reading(1,2,1).",
        "sentence(1).",
        "step(s(1,1,1),turn).",
        "step(s(1,2,1),turn).",
        "step(s(1,2,2),travel).",
    ],
    "move to the easel": [
        "reading(1,1,0).",
        "sees(v(1,1,1),obj(easel),here).",
        "sentence(1).",
        "step(s(1,1,1),travel).",
        "until(s(1,1,1),v(1,1,1)).",
        "view(v(1,1,1)).",
    ],
    "This intersection contains a hatrack": [
        "expect(s(1,1,1),v(1,1,1)).",
        "reading(1,1,0).",
        "sees(v(1,1,1),intersection,here).",
        "sees(v(1,1,1),obj(hatrack),here).",
        "sentence(1).",
        "step(s(1,1,1),verify).",
        "view(v(1,1,1)).",
    ],
    "Go forward two segments to the intersection with the pink-flowered carpet hall": [
        "count(s(1,1,1),2).",
        "post(s(1,1,1),v(1,1,1)).",
        "reading(1,1,0).",
        "sees(v(1,1,1),floor(flower),side).",
        "sees(v(1,1,1),intersection,here).",
        "sentence(1).",
        "step(s(1,1,1),travel).",
        "view(v(1,1,1)).",
    ],
    "turn to the left": [
        "direction(s(1,1,1),left).",
        "reading(1,1,0).",
        "sentence(1).",
        "step(s(1,1,1),turn).",
    ],
    "with your back to the wall turn left": [
        "direction(s(1,1,2),left).",
        "reading(1,1,0).",
        "sees(v(1,1,1),wall,back).",
        "sentence(1).",
        "step(s(1,1,1),turn).",
        "step(s(1,1,2),turn).",
        "until(s(1,1,1),v(1,1,1)).",
        "view(v(1,1,1)).",
    ],
    "go straight": [
        "reading(1,1,0).",
        "sentence(1).",
        "step(s(1,1,1),travel).",
    ],
    # no distance: turning to face it is preferred, turn + open travel is the other reading
    "Go toward the hatrack": [
        "reading(1,1,0).",
        "reading(1,2,1).",
        "sees(v(1,1,1),obj(hatrack),ahead).",
        "sees(v(1,2,1),obj(hatrack),ahead).",
        "sentence(1).",
        "step(s(1,1,1),turn).",
        "step(s(1,2,1),travel).",
        "toward(s(1,2,1),v(1,2,1)).",
        "until(s(1,1,1),v(1,1,1)).",
        "view(v(1,1,1)).",
        "view(v(1,2,1)).",
    ],
    "go down 1 block": [
        "count(s(1,1,1),1).",
        "reading(1,1,0).",
        "sentence(1).",
        "step(s(1,1,1),travel).",
    ],
    "There is an easel in this intersection": [
        "expect(s(1,1,1),v(1,1,1)).",
        "reading(1,1,0).",
        "sees(v(1,1,1),intersection,here).",
        "sees(v(1,1,1),obj(easel),here).",
        "sentence(1).",
        "step(s(1,1,1),verify).",
        "view(v(1,1,1)).",
    ],
    "Face the yellow-tiled hall": [
        "reading(1,1,0).",
        "sees(v(1,1,1),floor(yellow),front).",
        "sentence(1).",
        "step(s(1,1,1),turn).",
        "until(s(1,1,1),v(1,1,1)).",
        "view(v(1,1,1)).",
    ],
    "make the first right": [
        "count(s(1,1,1),1).",
        "direction(s(1,1,2),right).",
        "reading(1,1,0).",
        "sees(v(1,1,1),path,right).",
        "sentence(1).",
        "step(s(1,1,1),travel).",
        "step(s(1,1,2),turn).",
        "until(s(1,1,1),v(1,1,1)).",
        "view(v(1,1,1)).",
    ],
    "take the wood path towards the chair": [
        "path(s(1,2,1),v(1,2,1)).",
        "reading(1,1,0).",
        "reading(1,2,1).",
        "sees(v(1,1,1),floor(wood),front).",
        "sees(v(1,1,1),obj(chair),ahead).",
        "sees(v(1,2,1),floor(wood),front).",
        "sees(v(1,2,2),obj(chair),ahead).",
        "sentence(1).",
        "step(s(1,1,1),turn).",
        "step(s(1,2,1),travel).",
        "toward(s(1,2,1),v(1,2,2)).",
        "until(s(1,1,1),v(1,1,1)).",
        "view(v(1,1,1)).",
        "view(v(1,2,1)).",
        "view(v(1,2,2)).",
    ],
    "you should see blue carpet": [
        "expect(s(1,1,1),v(1,1,1)).",
        "reading(1,1,0).",
        "sees(v(1,1,1),floor(blue),any).",
        "sentence(1).",
        "step(s(1,1,1),verify).",
        "view(v(1,1,1)).",
    ],
    "turn so the wall is on your right and back": [
        "reading(1,1,0).",
        "sees(v(1,1,1),wall,back).",
        "sees(v(1,1,1),wall,right).",
        "sentence(1).",
        "step(s(1,1,1),turn).",
        "until(s(1,1,1),v(1,1,1)).",
        "view(v(1,1,1)).",
    ],
    "move forward one alley": [
        "count(s(1,1,1),1).",
        "reading(1,1,0).",
        "sees(v(1,1,1),path,side).",
        "sentence(1).",
        "step(s(1,1,1),travel).",
        "until(s(1,1,1),v(1,1,1)).",
        "view(v(1,1,1)).",
    ],
    "turn left walk forward three times": [
        "count(s(1,1,2),3).",
        "direction(s(1,1,1),left).",
        "reading(1,1,0).",
        "sentence(1).",
        "step(s(1,1,1),turn).",
        "step(s(1,1,2),travel).",
    ],
    "take the green path to the red brick intersection": [
        "path(s(1,1,1),v(1,1,1)).",
        "reading(1,1,0).",
        "sees(v(1,1,1),floor(grass),front).",
        "sees(v(1,1,2),floor(brick),side).",
        "sees(v(1,1,2),intersection,here).",
        "sentence(1).",
        "step(s(1,1,1),travel).",
        "until(s(1,1,1),v(1,1,2)).",
        "view(v(1,1,1)).",
        "view(v(1,1,2)).",
    ],
    "Go forward two segments, passing the bench": [
        "count(s(1,1,1),2).",
        "past(s(1,1,1),v(1,1,1)).",
        "reading(1,1,0).",
        "sees(v(1,1,1),obj(barstool),here).",
        "sentence(1).",
        "step(s(1,1,1),travel).",
        "view(v(1,1,1)).",
    ],
    # no end given: turning onto it is preferred (gold paths of such sentences stop
    # there; the next sentence gives the distance), turn + travel is the other reading
    "go left onto the red brick": [
        "direction(s(1,1,1),left).",
        "direction(s(1,2,1),left).",
        "path(s(1,2,2),v(1,2,1)).",
        "post(s(1,1,1),v(1,1,1)).",
        "reading(1,1,0).",
        "reading(1,2,1).",
        "sees(v(1,1,1),floor(brick),front).",
        "sees(v(1,2,1),floor(brick),front).",
        "sentence(1).",
        "step(s(1,1,1),turn).",
        "step(s(1,2,1),turn).",
        "step(s(1,2,2),travel).",
        "view(v(1,1,1)).",
        "view(v(1,2,1)).",
    ],
    "keep going": [
        "reading(1,1,0).",
        "sentence(1).",
        "step(s(1,1,1),travel).",
    ],
    "there is an easel in front of you": [
        "expect(s(1,1,1),v(1,1,1)).",
        "reading(1,1,0).",
        "sees(v(1,1,1),obj(easel),ahead).",
        "sentence(1).",
        "step(s(1,1,1),verify).",
        "view(v(1,1,1)).",
    ],
    "turn so the wall is on your back": [
        "reading(1,1,0).",
        "sees(v(1,1,1),wall,back).",
        "sentence(1).",
        "step(s(1,1,1),turn).",
        "until(s(1,1,1),v(1,1,1)).",
        "view(v(1,1,1)).",
    ],
    "turn left and walk forward once": [
        "count(s(1,1,2),1).",
        "direction(s(1,1,1),left).",
        "reading(1,1,0).",
        "sentence(1).",
        "step(s(1,1,1),turn).",
        "step(s(1,1,2),travel).",
    ],
    "go to the end": [
        "reading(1,1,0).",
        "sees(v(1,1,1),end,here).",
        "sentence(1).",
        "step(s(1,1,1),travel).",
        "until(s(1,1,1),v(1,1,1)).",
        "view(v(1,1,1)).",
    ],
    "move until you see red brick floor to your right": [
        "reading(1,1,0).",
        "sees(v(1,1,1),floor(brick),right).",
        "sentence(1).",
        "step(s(1,1,1),travel).",
        "until(s(1,1,1),v(1,1,1)).",
        "view(v(1,1,1)).",
    ],
    "at the end of the hall, turn right": [
        "direction(s(1,1,1),right).",
        "pre(s(1,1,1),v(1,1,1)).",
        "reading(1,1,0).",
        "sees(v(1,1,1),end,here).",
        "sentence(1).",
        "step(s(1,1,1),turn).",
        "view(v(1,1,1)).",
    ],
    "turn left at the second intersection": [
        "count(s(1,1,1),2).",
        "direction(s(1,1,1),left).",
        "pre(s(1,1,1),v(1,1,1)).",
        "reading(1,1,0).",
        "sees(v(1,1,1),intersection,here).",
        "sentence(1).",
        "step(s(1,1,1),turn).",
        "view(v(1,1,1)).",
    ],
    "take the second right": [
        "count(s(1,1,1),2).",
        "direction(s(1,1,2),right).",
        "reading(1,1,0).",
        "sees(v(1,1,1),path,right).",
        "sentence(1).",
        "step(s(1,1,1),travel).",
        "step(s(1,1,2),turn).",
        "until(s(1,1,1),v(1,1,1)).",
        "view(v(1,1,1)).",
    ],
    "this is position 5": [
        "goal(s(1,1,1),5).",
        "reading(1,1,0).",
        "sentence(1).",
        "step(s(1,1,1),declare).",
    ],
    "stop at the chair": [
        "reading(1,1,0).",
        "sees(v(1,1,1),obj(chair),here).",
        "sentence(1).",
        "step(s(1,1,1),travel).",
        "step(s(1,1,2),declare).",
        "until(s(1,1,1),v(1,1,1)).",
        "view(v(1,1,1)).",
    ],
    "you will be at a T intersection": [
        "expect(s(1,1,1),v(1,1,1)).",
        "reading(1,1,0).",
        "sees(v(1,1,1),tee,here).",
        "sentence(1).",
        "step(s(1,1,1),verify).",
        "view(v(1,1,1)).",
    ],
}


@pytest.mark.parametrize("text", list(CASES))
def test_shape_facts(text):
    assert facts_of(text) == set(CASES[text])


def test_at_least_thirty_shapes():
    assert len(CASES) >= 30


def test_case_and_punctuation_do_not_matter():
    assert facts_of("TURN LEFT!!") == facts_of("turn left")
    assert facts_of("Walk forward, twice.") == facts_of("walk forward twice")


def test_numbers_as_digits_words_and_ordinals():
    for text in ("go forward 2 segments", "go forward two segments", "walk forward twice"):
        assert "count(s(1,1,1),2)." in facts_of(text), text
    for text in ("take the 2nd right", "take the second right"):
        assert "count(s(1,1,1),2)." in facts_of(text) and "sees(v(1,1,1),path,right)." in facts_of(
            text
        )
    assert "count(s(1,1,1),1)." in facts_of("walk forward once")


def test_run_on_clauses_become_steps_in_order():
    facts = facts_of("turn left then walk forward twice and then turn right, go to the end")
    assert {
        "step(s(1,1,1),turn).",
        "direction(s(1,1,1),left).",
        "step(s(1,1,2),travel).",
        "count(s(1,1,2),2).",
        "step(s(1,1,3),turn).",
        "direction(s(1,1,3),right).",
        "step(s(1,1,4),travel).",
        "sees(v(1,1,1),end,here).",
    } <= facts


def test_several_sentences_are_numbered():
    result = parse_text("Turn left. Walk forward once. This is position 3.")
    assert [sm.index for sm in result.sentences] == [1, 2, 3]
    facts = result.facts_text()
    assert "step(s(2,1,1),travel)." in facts and "goal(s(3,1,1),3)." in facts


def test_floor_names():
    expect = {
        "octagon carpet": "yellow",
        "pink flowered carpet": "flower",
        "red brick": "brick",
        "stone hall": "gravel",
        "grey hall": "gravel",
        "bare concrete hall": "concrete",
        "plain cement": "concrete",
        "grassy hall": "grass",
        "wooden hall": "wood",
        "blue tiled hall": "blue",
        "black path": "gravel",
        "yellow hall": "yellow",
        "green octagon carpet": "yellow",
        "rose hall": "flower",
    }
    for words, floor in expect.items():
        assert f"sees(v(1,1,1),floor({floor}),front)." in facts_of(f"face the {words}"), words


def test_object_names_and_colour_of_objects():
    for words, obj in {
        "coat rack": "hatrack",
        "bench": "barstool",
        "stool": "barstool",
        "easel": "easel",
        "couch": "sofa",
        "lamp": "lamp",
        "chair": "chair",
    }.items():
        assert f"sees(v(1,1,1),obj({obj}),here)." in facts_of(f"move to the {words}"), words
    # "black easel": a colour describing the object, not a floor
    assert not any("floor(" in f for f in facts_of("go until you reach a black easel"))


def test_turn_into_hall_has_two_readings():
    result = parse_text("turn left into the blue hall")
    readings = result.sentences[0].readings
    assert [r.cost for r in readings] == [0, 1]
    assert [s.kind for s in readings[0].steps] == ["turn"]
    assert [s.kind for s in readings[1].steps] == ["turn", "travel"]
    assert len(readings) <= 3


def test_describe_is_readable():
    step = (
        parse_text("move until you see red brick floor to your right")
        .sentences[0]
        .readings[0]
        .steps[0]
    )
    assert step.kind == "travel" and "until" in step.args
    assert step.describe() == "travel until [floor brick on right]"
