"""asp/prefer.lp and the choice of readings: among equally good plans the shortest
wins; joint solving lets a later sentence settle an earlier one, stepwise does not.

Maps and their drawings: tests/asp_maps.py.
"""

from __future__ import annotations

import pytest

from asp_facts import STRICT, one_step
from asp_maps import CX, MA, MB, comb, cross, hall
from marco_asp.solving.planner import Planner
from marco_asp.world.simulator import Pose

TO_THE_LAMP = one_step("travel", "until(K,v(1,1,1)).", {1: "sees(V,obj(lamp),here)."})


@pytest.fixture(scope="module")
def on_hall():
    return Planner(hall(), without=STRICT)


@pytest.mark.parametrize(
    "start, end",
    [
        (Pose((2, 0), 0), Pose((0, 0), 270)),  # west lamp 2 segments away, east one 3
        (Pose((2, 0), 180), Pose((0, 0), 270)),
        (Pose((3, 0), 0), Pose((5, 0), 90)),  # the other way round
        (Pose((3, 0), 180), Pose((5, 0), 90)),
    ],
)
def test_the_nearer_of_two_equal_goals_wins(on_hall, start, end):
    # facing the wall, either lamp needs one implicit turn (same cost): distance decides
    plan = on_hall.solve(TO_THE_LAMP, start)
    assert plan.final == end
    assert plan.steps[0].inferred == "implicit_turn"
    assert plan.cost[:2] == [1, 2]  # [penalties, segments travelled]


def test_open_ended_travel_takes_one_block_rather_than_the_whole_hall():
    # "go forward": one segment and the hall's end cost the same, one segment is shorter
    plan = Planner(comb(), without=STRICT).solve(one_step("travel"), Pose(MA, 90))
    assert plan.final == Pose(MB, 90)


def test_preferred_reading_wins_when_nothing_else_differs():
    facts = (
        "sentence(1). reading(1,1,0). reading(1,2,1). "
        "step(s(1,1,1),turn). direction(s(1,1,1),left). "
        "step(s(1,2,1),turn). direction(s(1,2,1),right).\n"
    )
    plan = Planner(cross(), without=STRICT).solve(facts, Pose(CX, 0))
    assert plan.chosen == {1: 1} and plan.final == Pose(CX, 270)


# Sentence 1 is ambiguous: "turn left" (reading 1, preferred) or "turn right"
# (reading 2, cost 1).  Sentence 2: "you should see the chair in front of you".
# Facing 180 at X the chair (west, 270) is to the right.
AMBIGUOUS_THEN_SETTLED = """
sentence(1). reading(1,1,0). reading(1,2,1).
step(s(1,1,1),turn). direction(s(1,1,1),left).
step(s(1,2,1),turn). direction(s(1,2,1),right).
sentence(2). reading(2,1,0).
step(s(2,1,1),verify). expect(s(2,1,1),v(2,1,1)).
view(v(2,1,1)). sees(v(2,1,1),obj(chair),front).
"""


def test_joint_mode_lets_the_second_sentence_settle_the_first(on_cross):
    plan = on_cross.solve(AMBIGUOUS_THEN_SETTLED, Pose(CX, 180), mode="joint")
    assert plan.chosen == {1: 2, 2: 1}
    assert plan.final == Pose(CX, 270)
    assert all(st.unmet == [] for st in plan.steps)


def test_stepwise_mode_commits_to_the_preferred_reading(on_cross):
    plan = on_cross.solve(AMBIGUOUS_THEN_SETTLED, Pose(CX, 180), mode="stepwise")
    assert plan.chosen == {1: 1, 2: 1}
    assert plan.final == Pose(CX, 90)
    assert [st.unmet for st in plan.steps] == [[], ["expect"]]


def test_unknown_mode_is_an_error(on_cross):
    from marco_asp.errors import MarcoError

    with pytest.raises(MarcoError, match="unknown mode 'both'"):
        on_cross.solve(AMBIGUOUS_THEN_SETTLED, Pose(CX, 180), mode="both")
