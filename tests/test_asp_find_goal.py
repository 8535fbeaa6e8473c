"""asp/find_goal.lp: a goal described, not routed (MARCO's Find).

The comb map (tests/asp_maps.py):

    A ---- B ---- L ---- Z ---- o ---- F        blue A..Z, brick Z..F
           |    (lamp) (easel)       (sofa)     B, Z intersections
           G             H (chair)              wood side halls south

and the hall map, one blue hall with a lamp at each end:

    L ---- o ---- o ---- o ---- o ---- L        x = 0 .. 5
"""

from __future__ import annotations

import pytest

from asp_facts import STRICT, one_step
from asp_maps import MA, MB, MF, MG, MH, ML, MZ, comb, hall, make_map
from marco_asp.replay.executor import execute
from marco_asp.solving.planner import Planner
from marco_asp.world.simulator import Pose

#: "find the chair"
FIND_THE_CHAIR = one_step("find", "until(K,v(1,1,1)).", {1: "sees(V,obj(chair),here)."})
#: "find the lamp"
FIND_THE_LAMP = one_step("find", "until(K,v(1,1,1)).", {1: "sees(V,obj(lamp),here)."})
#: "look for the easel where the wood hall is"
EASEL_AND_WOOD = one_step(
    "find", "until(K,v(1,1,1)).", {1: "sees(V,obj(easel),here). sees(V,floor(wood),any)."}
)
#: "it is at the chair" (a described goal)
IT_IS_AT_THE_CHAIR = one_step(
    "find", "until(K,v(1,1,1)). described(K).", {1: "sees(V,obj(chair),here)."}
)


def two_sentences(first: str, second: str) -> str:
    """Sentence 1 from ``first`` (one_step facts) followed by a second sentence."""
    return first + second + "\n"


#: "... turn left." as sentence 2
THEN_TURN_LEFT = "sentence(2). reading(2,1,0). step(s(2,1,1),turn). direction(s(2,1,1),left)."


@pytest.fixture(scope="module")
def planner():
    return Planner(comb(), without=STRICT)


def test_find_walks_a_route_to_the_described_place(planner):
    m = comb()
    plan = planner.solve(FIND_THE_CHAIR, Pose(MA, 90))
    st = plan.steps[0]
    assert st.kind == "find" and st.end.place == MH and st.unmet == []
    ex = execute(m, plan, Pose(MA, 90), FIND_THE_CHAIR)
    assert ex.error is None and ex.final == plan.final
    # the walk goes round the corner at Z: forwards, a turn, forwards
    acts = [a["action"] for a in ex.actions]
    assert acts.count("forward") == 4 and "right" in acts


def test_find_stays_where_the_description_already_holds(planner):
    plan = planner.solve(FIND_THE_LAMP, Pose(ML, 270))
    assert plan.final == Pose(ML, 270)
    assert execute(comb(), plan, Pose(ML, 270), FIND_THE_LAMP).actions == []


#: "at the lamp, look for the sofa"
AT_THE_LAMP_FIND_THE_SOFA = one_step(
    "find",
    "until(K,v(1,1,1)). pre(K,v(1,1,2)).",
    {1: "sees(V,obj(sofa),here).", 2: "sees(V,obj(lamp),here)."},
)


def test_a_find_with_a_precondition_starts_there_and_ends_at_what_it_looks_for(planner):
    # from A: to the lamp at L first (where the search starts), then on to the sofa at F
    plan = planner.solve(AT_THE_LAMP_FIND_THE_SOFA, Pose(MA, 90))
    st = plan.steps[0]
    assert st.mid.place == ML and st.end.place == MF and st.unmet == []


def test_where_a_precondition_holds_is_not_what_a_find_looks_for():
    # a hall with a lamp, and a sofa in a room no path joins to it:
    #
    #     (0,0) lamp ---- (1,0) ---- (2,0)      blue hall
    #
    #     (0,2) sofa                            no segment
    #
    # "at the lamp, look for the sofa" from the lamp: the sofa cannot be reached, so the
    # search is skipped (recover.lp); the lamp, where the precondition holds, is not a
    # place the search may end at as if it had found the sofa
    m = make_map(
        "room",
        {(0, 0): "lamp", (1, 0): None, (2, 0): None, (0, 2): "sofa"},
        [((0, 0), (1, 0), "blue", None), ((1, 0), (2, 0), "blue", None)],
    )
    plan = Planner(m, without=STRICT).solve(AT_THE_LAMP_FIND_THE_SOFA, Pose((0, 0), 90))
    assert plan.steps[0].skipped


@pytest.mark.parametrize("start, lamp", [((2, 0), (0, 0)), ((3, 0), (5, 0))])
def test_find_prefers_the_nearest_place(start, lamp):
    plan = Planner(hall(), without=STRICT).solve(FIND_THE_LAMP, Pose(start, 90))
    assert plan.final.place == lamp


def test_find_goes_where_most_parts_of_the_description_hold(planner):
    # B has a wood hall but no easel; Z has both: the search leaves B for Z
    plan = planner.solve(EASEL_AND_WOOD, Pose(MB, 90))
    assert plan.final.place == MZ and plan.steps[0].unmet == []


def test_find_goes_to_a_partial_match_when_nothing_holds_fully():
    # "the easel where the wood hall is" on a map whose easel stands at L (no wood):
    # the nearest place with the easel or a wood hall is taken (one part unmet)
    from asp_maps import make_map

    m = make_map(
        "comb-easel-at-l",
        {MA: None, MB: None, ML: "easel", MZ: None, MG: None},
        [
            (MA, MB, "blue", None),
            (MB, ML, "blue", None),
            (ML, MZ, "blue", None),
            (MB, MG, "wood", None),
        ],
    )
    plan = Planner(m, without=STRICT).solve(EASEL_AND_WOOD, Pose(MZ, 270))
    assert plan.final.place == ML
    assert "expect" in plan.steps[0].unmet


def test_described_goal_said_last_is_searched_for(planner):
    plan = planner.solve(IT_IS_AT_THE_CHAIR, Pose(MA, 90))
    assert plan.final.place == MH


def test_described_goal_with_a_move_to_come_is_a_check_in_passing(planner):
    facts = two_sentences(IT_IS_AT_THE_CHAIR, THEN_TURN_LEFT)
    plan = planner.solve(facts, Pose(MA, 90))
    assert plan.steps[0].end == Pose(MA, 90)  # not searched for
    assert plan.steps[0].unmet == ["expect"]
    assert plan.final == Pose(MA, 0)


def test_find_command_with_a_move_to_come_still_searches(planner):
    facts = two_sentences(FIND_THE_CHAIR, THEN_TURN_LEFT)
    plan = planner.solve(facts, Pose(MA, 90))
    assert plan.steps[0].end.place == MH


def test_without_find_goal_the_find_step_is_not_done():
    plan = Planner(comb(), without=STRICT + ("find_goal",)).solve(FIND_THE_CHAIR, Pose(MA, 90))
    assert plan.ok and plan.final == Pose(MA, 90) and plan.steps[0].skipped


def test_no_find_goal_variant_lists_every_module_but_find_goal():
    from marco_asp.solving.rules import load_variants

    v = load_variants()
    assert "find_goal" in v["full"]
    assert v["no_find_goal"] == [x for x in v["full"] if x != "find_goal"]


def test_nothing_seen_anywhere_stays(planner):
    # "find the barstool": there is none on the comb map
    facts = one_step("find", "until(K,v(1,1,1)).", {1: "sees(V,obj(barstool),here)."})
    plan = planner.solve(facts, Pose(MG, 0))
    assert plan.final == Pose(MG, 0) and plan.steps[0].unmet == ["expect"]
