"""asp/cas_conditions.lp and asp/verify.lp: pre/post/toward/away/until/while costs
visible in a step's ``unmet``, Verify's expected view, Declare-goal.

Maps and their drawings: tests/asp_maps.py.
"""

from __future__ import annotations

import pytest

from asp_facts import STRICT, one_step
from asp_maps import CX, MA, MB, MF, ML, comb
from marco_asp.solving.planner import Planner
from marco_asp.world.simulator import Pose


@pytest.fixture(scope="module")
def on_comb_explicit():
    return Planner(comb(), without=STRICT, variant="explicit_only")


def test_pre_unmet_when_no_place_ahead_matches(on_comb):
    # "at the barstool, turn right": there is no barstool; the turn is still made here
    facts = one_step(
        "turn", "direction(K,right). pre(K,v(1,1,1)).", {1: "sees(V,obj(barstool),here)."}
    )
    plan = on_comb.solve(facts, Pose(MA, 90))
    st = plan.steps[0]
    assert st.unmet == ["pre"]
    assert st.inferred is None and plan.final == Pose(MA, 180)


def test_pre_unmet_without_implicit_travel(on_comb_explicit):
    facts = one_step(
        "turn", "direction(K,right). pre(K,v(1,1,1)).", {1: "sees(V,obj(easel),here)."}
    )
    assert on_comb_explicit.solve(facts, Pose(MA, 90)).steps[0].unmet == ["pre"]


def test_pre_met_where_the_step_starts(on_comb):
    facts = one_step(
        "turn", "direction(K,right). pre(K,v(1,1,1)).", {1: "sees(V,intersection,here)."}
    )
    plan = on_comb.solve(facts, Pose(MB, 90))
    assert plan.steps[0].unmet == [] and plan.final == Pose(MB, 180)


def test_post_unmet_and_met(on_cross):
    # "turn left so that you face the lamp": facing 0 at X, left is the chair's hall
    facts = one_step(
        "turn", "direction(K,left). post(K,v(1,1,1)).", {1: "sees(V,obj(lamp),front)."}
    )
    plan = on_cross.solve(facts, Pose(CX, 0))
    assert plan.final == Pose(CX, 270) and plan.steps[0].unmet == ["post"]
    assert plan.cost[0] == 3  # weight(post,3)
    # "turn right so that you face the brick hall": met
    facts = one_step(
        "turn", "direction(K,right). post(K,v(1,1,1)).", {1: "sees(V,floor(brick),front)."}
    )
    plan = on_cross.solve(facts, Pose(CX, 0))
    assert plan.final == Pose(CX, 90) and plan.steps[0].unmet == [] and plan.cost[0] == 0


def test_until_of_a_turn_with_a_direction(on_cross):
    # "turn right to face the blue hall": right from 0 is 90 (brick); the direction wins
    facts = one_step(
        "turn", "direction(K,right). until(K,v(1,1,1)).", {1: "sees(V,floor(blue),front)."}
    )
    plan = on_cross.solve(facts, Pose(CX, 0))
    assert plan.final == Pose(CX, 90) and plan.steps[0].unmet == ["until"]


TOWARD_SOFA = one_step("travel", "toward(K,v(1,1,1)).", {1: "sees(V,obj(sofa),front)."})
AWAY_SOFA = one_step("travel", "away(K,v(1,1,1)).", {1: "sees(V,obj(sofa),front)."})


def test_toward_unmet_when_not_faced(on_comb_explicit):
    # at B facing west, "walk toward the sofa" (east); no implicit turn in explicit_only
    plan = on_comb_explicit.solve(TOWARD_SOFA, Pose(MB, 270))
    assert plan.steps[0].unmet == ["toward"]
    assert plan.final == Pose(MA, 270)


def test_toward_met_by_turning_first(on_comb):
    plan = on_comb.solve(TOWARD_SOFA, Pose(MB, 270))
    st = plan.steps[0]
    assert st.unmet == [] and st.mid == Pose(MB, 90) and plan.final.heading == 90


def test_away_unmet_and_met(on_comb, on_comb_explicit):
    # at B facing east (the sofa ahead), "walk away from the sofa"
    plan = on_comb_explicit.solve(AWAY_SOFA, Pose(MB, 90))
    assert plan.steps[0].unmet == ["away"] and plan.final == Pose(ML, 90)
    plan = on_comb.solve(AWAY_SOFA, Pose(MB, 90))
    assert plan.steps[0].unmet == [] and plan.final == Pose(MA, 270)


def test_while_unmet_when_the_travel_leaves_the_path(on_comb):
    # "follow the blue hall to the sofa": the last two segments are brick
    facts = one_step(
        "travel",
        "path(K,v(1,1,1)). until(K,v(1,1,2)).",
        {1: "sees(V,floor(blue),front).", 2: "sees(V,obj(sofa),here)."},
    )
    plan = on_comb.solve(facts, Pose(MA, 90))
    assert plan.final == Pose(MF, 90)
    assert plan.steps[0].unmet == ["while"]


def test_path_unmet_when_it_cannot_be_faced(on_comb_explicit):
    facts = one_step("travel", "path(K,v(1,1,1)).", {1: "sees(V,floor(wood),front)."})
    plan = on_comb_explicit.solve(facts, Pose(MB, 90))
    assert "path" in plan.steps[0].unmet


@pytest.mark.parametrize("heading, unmet, cost", [(270, [], 0), (0, ["expect"], 3)])
def test_verify_expect(on_cross, heading, unmet, cost):
    # "you should see a chair in front of you": the chair is one segment west of X
    facts = one_step("verify", "expect(K,v(1,1,1)).", {1: "sees(V,obj(chair),front)."})
    plan = on_cross.solve(facts, Pose(CX, heading))
    st = plan.steps[0]
    assert st.kind == "verify" and st.unmet == unmet and plan.cost[0] == cost
    assert plan.final == Pose(CX, heading)  # verifying does not move


def test_declare_sets_declared(on_cross):
    plan = on_cross.solve(one_step("declare", "goal(K,4)."), Pose(CX, 0))
    assert plan.declared and plan.steps[0].kind == "declare"
    assert plan.final == Pose(CX, 0)


def test_no_declare_no_goal(on_cross):
    assert not on_cross.solve(one_step("turn", "direction(K,left)."), Pose(CX, 0)).declared
