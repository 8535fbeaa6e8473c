"""The words directors use for the shapes of places (asp/shapes.lp), followed end to
end -- invented sentences, front end and planner -- on small drawn maps, each where the
reading applies and where it must not.

BRANCH (tests/asp_maps.py): a blue hall with a one-segment grass branch to a dead end

        W ------- M ------- N ------- X ------- Z        walls beyond W and Z
     (lamp)       |                 (chair)
                  S                                      dead end

HOOK: A -- B (lamp) -- C -- D (chair), with E below A and F (sofa) below C; facing
north at C the follower faces a wall with paths left and right (a T).
"""

from __future__ import annotations

from asp_maps import BM, BN, BW, BX, BZ, C, F
from language_steps import follow, steps_of
from marco_asp.language import parse_text
from marco_asp.world.simulator import Pose

# -- the long and the short way of a hall --------------------------------------------


def test_the_longer_end_of_the_hall_is_the_way_it_runs_further(on_branch):
    # at X the hall runs three segments west and one east
    assert follow(on_branch, "face the longer end of the hall", Pose(BX, 90)).final == Pose(BX, 270)
    assert follow(on_branch, "face the shorter end of the hall", Pose(BX, 270)).final == Pose(
        BX, 90
    )
    # at M, facing the branch (a wall behind), the longer end is the hall's east way
    assert follow(on_branch, "face the longer end of the hall", Pose(BM, 180)).final == Pose(BM, 90)


def test_going_down_the_longer_end_starts_facing_it(on_branch):
    plan = follow(on_branch, "go down the longer end of the hall to the chair", Pose(BM, 270))
    assert plan.final == Pose(BX, 90)
    # said of the other end, the chair is not down it: the start condition is unmet
    plan = follow(on_branch, "go down the shorter end of the hall to the chair", Pose(BM, 270))
    assert any("toward" in st.unmet for st in plan.steps)


def test_a_short_alley_to_the_right_is_the_branch(on_branch):
    facts = parse_text("to your right is a short alley").facts_text()
    assert "sees(v(1,1,1),short,right)." in facts
    at_m = on_branch.solve(facts, Pose(BM, 90))  # the branch is on the right
    assert at_m.steps[0].unmet == []
    facing_west = on_branch.solve(facts, Pose(BM, 270))  # right is a wall
    assert facing_west.steps[0].unmet == ["expect"]


# -- a dead end seen down a side corridor ------------------------------------------------


def test_until_there_is_a_dead_end_to_your_right(on_branch):
    plan = follow(on_branch, "walk until there is a dead end to your right", Pose(BW, 90))
    assert plan.final == Pose(BM, 90)
    # facing west from Z the branch is on the left: no place has a dead end on the right
    plan = follow(on_branch, "walk until there is a dead end to your right", Pose(BZ, 270))
    assert plan.final.place != BM


def test_you_can_go_left_or_towards_a_dead_end(on_branch):
    # walking west, at M the branch opens on the left and the hall ends at W, a dead end
    text = "go straight until you can either go left or towards a dead end"
    assert follow(on_branch, text, Pose(BZ, 270)).final == Pose(BM, 270)
    other = "go straight until you can either go right or towards a dead end"
    assert follow(on_branch, other, Pose(BZ, 270)).final != Pose(BM, 270)


# -- a T named by the ways one can go ---------------------------------------------------


def test_at_the_end_you_can_only_go_left_or_right_is_checked_at_the_end(on_hook):
    steps = steps_of("at the end of the hall, you can only go left or right")[0]
    assert steps == [
        ("verify", {"expect": (("sees", "tee", "here"),), "pre": (("sees", "end", "here"),)})
    ]
    # from the sofa (F) facing north the hall ends at C, a T
    assert follow(
        on_hook, "at the end of the hall, you can only go left or right", Pose(F, 0)
    ).final == Pose(C, 0)
    # without a place named the ways are those where the follower stands: no move
    assert follow(on_hook, "you can only go left or right", Pose(F, 0)).final == Pose(F, 0)


# -- inside a hall; between two things -----------------------------------------------------


def test_position_in_the_middle_of_the_hall(on_branch):
    text = "position 2 is in the middle of the hall"
    assert follow(on_branch, text, Pose(BW, 90)).final == Pose(BM, 90)  # W is its end
    assert follow(on_branch, text, Pose(BN, 90)).final == Pose(BN, 90)  # already inside


def test_until_you_get_between_the_lamp_and_the_chair(on_branch):
    text = "go forward until you get between the lamp and the chair"
    assert follow(on_branch, text, Pose(BZ, 270)).final == Pose(BN, 270)  # X holds the chair
    facts = parse_text("position 4 is between the lamp and the chair").facts_text()
    assert "sees(v(1,1,1),between(obj(lamp),obj(chair)),here)." in facts
    assert on_branch.solve(facts, Pose(BN, 0)).final == Pose(BN, 0)
    # one object named twice is no "between": nothing is modelled as one
    assert "between" not in parse_text("position 4 is between the lamp").facts_text()


def test_an_intersection_with_a_dead_end_has_a_dead_end_branch(on_branch):
    # M is the intersection where the branch to the dead end S opens
    text = "walk until you reach an intersection with a dead end"
    assert ("sees", "deadend", "side") in steps_of(text)[0][0][1]["until"]
    assert follow(on_branch, text, Pose(BZ, 270)).final == Pose(BM, 270)
    # "a dead end" said alone is the place itself: walking west from N, W
    assert follow(on_branch, "walk until you reach a dead end", Pose(BN, 270)).final == Pose(
        BW, 270
    )
