"""asp/fuzzy.lp: a seat named (chair, sofa, barstool) is met by any seat.

The comb map (tests/asp_maps.py):

    A ---- B ---- L ---- Z ---- o ---- F        blue A..Z, brick Z..F
           |    (lamp) (easel)       (sofa)
           G             H (chair)              wood side halls south

There is no barstool on it.
"""

from __future__ import annotations

import pytest

from asp_facts import STRICT, one_step
from asp_maps import MA, MF, MZ, comb
from marco_asp.solving.planner import Planner
from marco_asp.world.simulator import Pose

TO_THE_STOOL = one_step("travel", "until(K,v(1,1,1)).", {1: "sees(V,obj(barstool),here)."})
TO_THE_EASEL = one_step("travel", "until(K,v(1,1,1)).", {1: "sees(V,obj(easel),here)."})
SEE_A_CHAIR = one_step("verify", "expect(K,v(1,1,1)).", {1: "sees(V,obj(chair),front)."})


@pytest.fixture(scope="module")
def fuzzy():
    return Planner(comb())


@pytest.fixture(scope="module")
def strict():
    return Planner(comb(), without=STRICT)


def test_the_stool_named_is_the_sofa_when_there_is_no_stool(fuzzy, strict):
    plan = fuzzy.solve(TO_THE_STOOL, Pose(MA, 90))
    assert plan.final == Pose(MF, 90) and not plan.steps[0].relaxed
    # read strictly, no barstool is ever seen: the travel is relaxed
    assert strict.solve(TO_THE_STOOL, Pose(MA, 90)).steps[0].relaxed


def test_only_seats_are_alike(fuzzy):
    # an easel is not a seat: the travel stops at the easel, not at the sofa
    assert fuzzy.solve(TO_THE_EASEL, Pose(MA, 90)).final == Pose(MZ, 90)


def test_a_verify_of_a_chair_ahead_is_met_by_the_sofa(fuzzy, strict):
    assert fuzzy.solve(SEE_A_CHAIR, Pose(MZ, 90)).steps[0].unmet == []
    assert strict.solve(SEE_A_CHAIR, Pose(MZ, 90)).steps[0].unmet == ["expect"]


def test_the_executor_judges_verifies_with_the_same_fuzzy_meanings(fuzzy):
    from marco_asp.replay.executor import execute

    start = Pose(MZ, 90)
    plan = fuzzy.solve(SEE_A_CHAIR, start)
    ex = execute(comb(), plan, start, SEE_A_CHAIR, fuzzy.files)
    assert ex.error is None
    assert [v["holds"] for v in ex.verified] == [True]
