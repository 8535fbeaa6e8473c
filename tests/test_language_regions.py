"""The front end's regions and generic things (language/regions.py, language/generic.py):
which words name a region or any object, and the views they become.  Invented sentences."""

from __future__ import annotations

from language_steps import steps_of

IN_BRICK = ("sees", "region(floor(brick))", "here")


def test_a_region_word_with_a_floor_names_a_region_and_entering_it_comes_from_outside():
    for text in ("go to the brick area.", "walk until you are in the brick room."):
        assert steps_of(text)[0] == [
            ("travel", {"until": (IN_BRICK, ("unsees", "floor(brick)", "back"))})
        ], text


def test_a_region_said_of_an_object_is_part_of_its_description():
    (travel,) = steps_of("go to the sofa in the brick area.")[0]
    assert travel[1]["until"] == (("sees", "obj(sofa)", "here"), IN_BRICK)


def test_not_in_a_region_and_outside_it_are_negated():
    for text in (
        "go to the sofa that is not in the brick area.",
        "find the sofa outside the brick area.",
    ):
        view = steps_of(text)[0][0][1]["until"]
        assert ("unsees", "region(floor(brick))", "here") in view, text


def test_this_area_is_the_region_named_before_and_this_hallway_the_hall_travelled():
    steps = steps_of("enter the brick zone. find the sofa in this area.")
    assert steps[1][0][1]["until"] == (("sees", "obj(sofa)", "here"), IN_BRICK)
    steps = steps_of("go down the blue hall. find the sofa in this hallway.")
    assert steps[1][0][1]["until"] == (
        ("sees", "obj(sofa)", "here"),
        ("sees", "region(floor(blue))", "here"),
    )


def test_a_section_is_a_segment_only_after_a_count():
    assert steps_of("go forward two sections.")[0] == [("travel", {"count": 2})]
    assert steps_of("go one more section.")[0] == [("travel", {"count": 1})]
    until = steps_of("walk to the brick section.")[0][0][1]["until"]
    assert IN_BRICK in until


def test_the_end_and_the_middle_of_a_region():
    assert steps_of("go to the end of the blue area.")[0] == [
        ("travel", {"until": (("sees", "region_end(floor(blue))", "here"),)})
    ]
    until = steps_of("walk to the middle of the brick room.")[0][0][1]["until"]
    assert until == (("sees", "region_middle(floor(brick))", "here"),)


def test_generic_words_name_any_object():
    for text in (
        "walk until you reach a piece of furniture.",
        "go forward until you come to an object.",
        "walk until you get to something.",
        "walk until you reach furniture.",
    ):
        assert steps_of(text)[0] == [("travel", {"until": (("sees", "obj(thing)", "here"),)})], text
    # a piece of something else is still a segment after a count
    assert steps_of("go forward one piece.")[0] == [("travel", {"count": 1})]


def test_past_two_objects_is_to_the_second_and_on_past_it():
    assert steps_of("walk past the two objects.")[0] == [
        ("travel", {"until": (("sees", "obj(thing)", "here"),), "count": 2}),
        ("travel", {"count": 1}),
    ]
    # one landmark passed stays a condition on the way
    assert steps_of("walk past the lamp.")[0] == [
        ("travel", {"past": (("sees", "obj(lamp)", "here"),)})
    ]


def test_a_hall_with_no_furniture_is_a_side_hall_with_no_object_down_it():
    want = [
        (
            "turn",
            {
                "pre": (("unsees", "obj(thing)", "side"), ("sees", "path", "side")),
                "until": (("unsees", "obj(thing)", "front"), ("sees", "path", "front")),
            },
        )
    ]
    for text in (
        "turn into the side hall with no furniture.",
        "take the empty side hall.",
        "turn down the hall with nothing in it.",
        "go into the hall without any furniture.",
    ):
        assert steps_of(text)[0] == want, text
    # a named object negated says nothing about where to go
    assert steps_of("turn into the hall with no sofa.")[0] != want


def test_no_tiles_is_the_plain_floor():
    assert steps_of("go down the hall with no tiles.")[0] == [
        ("travel", {"path": (("sees", "floor(concrete)", "front"),)})
    ]
