"""asp/recover.lp: an impossible step is skipped or relaxed with the full variant;
without the module the same instruction has no plan, with a reason, and fast.

The comb map (tests/asp_maps.py) has no barstool anywhere.
"""

from __future__ import annotations

import pytest

from asp_facts import PIGEONS, STRICT, one_step
from asp_maps import MA, MF, ML, comb
from marco_asp.solving.planner import Planner
from marco_asp.world.simulator import Pose

FACE_THE_BARSTOOL = one_step("turn", "until(K,v(1,1,1)).", {1: "sees(V,obj(barstool),front)."})
TO_THE_BARSTOOL = one_step("travel", "until(K,v(1,1,1)).", {1: "sees(V,obj(barstool),here)."})
START = Pose(MA, 90)


@pytest.fixture(scope="module")
def full():
    return Planner(comb(), without=STRICT)


@pytest.fixture(scope="module")
def no_recover():
    return Planner(comb(), without=STRICT + ("recover",))


def test_impossible_turn_is_skipped(full):
    plan = full.solve(FACE_THE_BARSTOOL, START)
    assert plan.status == "optimal"
    st = plan.steps[0]
    assert st.skipped and not st.relaxed
    assert plan.final == START
    assert plan.cost[0] == 10  # penalty(K,skip,10)


def test_unreachable_travel_goal_is_relaxed_to_the_hall_end(full):
    plan = full.solve(TO_THE_BARSTOOL, START)
    st = plan.steps[0]
    assert st.relaxed and not st.skipped
    assert plan.final == Pose(MF, 90)
    assert plan.cost[0] == 6  # penalty(K,relaxed,6): relaxed to the end of the hall


def test_the_rest_is_followed_after_a_skipped_sentence(full):
    facts = FACE_THE_BARSTOOL + (
        "sentence(2). reading(2,1,0). step(s(2,1,1),travel). count(s(2,1,1),2).\n"
    )
    plan = full.solve(facts, START)
    assert [st.skipped for st in plan.steps] == [True, False]
    assert plan.final == Pose(ML, 90)


@pytest.mark.parametrize("facts", [FACE_THE_BARSTOOL, TO_THE_BARSTOOL], ids=["turn", "travel"])
def test_without_recover_there_is_no_plan(no_recover, facts):
    plan = no_recover.solve(facts, START)
    # proven impossible, not given up on at the time limit
    assert plan.status == "no plan" and not plan.ok and not plan.timed_out
    assert "cannot be carried out" in plan.reason
    assert plan.steps == [] and plan.final == START


def test_without_recover_a_possible_instruction_still_plans(no_recover):
    plan = no_recover.solve(one_step("travel", "count(K,2)."), START)
    assert plan.ok and plan.final == Pose(ML, 90)


def test_stepwise_reports_which_sentence_has_no_plan(no_recover):
    facts = one_step("travel", "count(K,2).") + (
        "sentence(2). reading(2,1,0). step(s(2,1,1),turn). until(s(2,1,1),v(2,1,1)). "
        "view(v(2,1,1)). sees(v(2,1,1),obj(barstool),front).\n"
    )
    plan = no_recover.solve(facts, START, mode="stepwise")
    assert plan.status == "no plan" and plan.reason.startswith("sentence 2:")


def test_the_time_limit_ends_a_search_that_would_run_for_minutes(tmp_path):
    hard = tmp_path / "pigeons.lp"
    hard.write_text(PIGEONS, encoding="utf-8")
    planner = Planner(comb(), without=STRICT, time_limit=0.5, extra_files=[hard])
    plan = planner.solve(one_step("travel", "count(K,2)."), START)
    assert plan.status == "no plan" and plan.timed_out
    assert plan.reason == "no plan found within 0.5 s"
    # the same text without the hard module: solved, and not cut
    plain = Planner(comb(), without=STRICT, time_limit=0.5).solve(
        one_step("travel", "count(K,2)."), START
    )
    assert plain.status == "optimal" and not plain.timed_out and plain.final == Pose(ML, 90)


@pytest.mark.parametrize("mode", ["joint", "stepwise"])
def test_a_sentence_with_no_reading_is_passed_over(full, mode):
    # sentence 2 could not be modelled (sentence(2) without readings): 1 and 3 are followed
    facts = one_step("travel", "count(K,1).") + (
        "sentence(2). sentence(3). reading(3,1,0). step(s(3,1,1),turn). "
        "direction(s(3,1,1),right).\n"
    )
    plan = full.solve(facts, START, mode=mode)
    assert plan.ok and plan.chosen == {1: 1, 3: 1}
    assert [st.sentence for st in plan.steps] == [1, 3]
    assert plan.final == Pose((1, 0), 180)


def test_no_instruction_stays_put(full):
    plan = full.solve("", START)
    assert plan.ok and plan.steps == [] and plan.final == START
