"""asp/find_goal.lp: a goal described, not routed (MARCO's Find).

The comb map (tests/asp_maps.py):

    A ---- B ---- L ---- Z ---- o ---- F        blue A..Z, brick Z..F
           |    (lamp) (easel)       (sofa)     B, Z intersections
           G             H (chair)              wood side halls south

and the hall map, one blue hall with a lamp at each end:

    L ---- o ---- o ---- o ---- o ---- L        x = 0 .. 5

and the hook map (B a lamp between a fish-walled and a tower-walled stretch of blue):

    A ---- B ---- C ---- D                      A-B blue, fish; B-C blue, tower
    |    (lamp)   |   (chair)
    E             F (sofa)
"""

from __future__ import annotations

import pytest

from asp_facts import STRICT, one_step
from asp_maps import MA, MB, MF, MG, MH, ML, MZ, comb, hall, hook, make_map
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


# -- after a route: stay where its end meets the description, else let the costs choose --


def described_as_sentence(n: int, parts: str) -> str:
    """Sentence ``n``: a described goal whose view has the ``parts`` (written with V)."""
    k, v = f"s({n},1,1)", f"v({n},1,1)"
    return (
        f"sentence({n}). reading({n},1,0). step({k},find). until({k},{v}). view({v}). "
        + parts.replace("V", v)
        + f" described({k}).\n"
    )


#: "go forward one segment." (sentence 1)
ONE_SEGMENT = one_step("travel", "count(K,1).")
#: "walk to the lamp." (sentence 1)
TO_THE_LAMP = one_step("travel", "until(K,v(1,1,1)).", {1: "sees(V,obj(lamp),here)."})


def test_after_a_route_that_clearly_misses_the_goal_it_is_searched_for(planner):
    # "go forward one segment. it is at the chair.": B has no chair; H has
    facts = ONE_SEGMENT + described_as_sentence(2, "sees(V,obj(chair),here).")
    plan = planner.solve(facts, Pose(MA, 90))
    assert plan.steps[0].end.place == MB and plan.final.place == MH


def test_after_a_route_whose_end_meets_the_goal_the_follower_stays(planner):
    # "walk to the lamp. it is at the lamp, where the blue hall is."
    facts = TO_THE_LAMP + described_as_sentence(
        2, "sees(V,obj(lamp),here). sees(V,floor(blue),any)."
    )
    plan = planner.solve(facts, Pose(MA, 90))
    assert plan.final == Pose(ML, 90)


def test_the_hall_arrived_along_does_not_say_which_end_of_the_route():
    # HOOK: "walk to the lamp. it is the lamp in the fish hall." from A: the follower
    # arrives at B facing 90 with the fish hall behind it (the hall it walked): the end
    # meets the description, it stays, facing as it arrived; from C (facing 270, the
    # fish hall ahead) it stays too
    lamp_in_the_fish_hall = described_as_sentence(
        2, "sees(V,obj(lamp),here). sees(V,pic(fish),front)."
    )
    p = Planner(hook(), without=STRICT)
    plan = p.solve(TO_THE_LAMP + lamp_in_the_fish_hall, Pose((0, 0), 90))
    assert plan.final == Pose((1, 0), 90) and plan.steps[-1].kind == "find"
    plan = p.solve(TO_THE_LAMP + lamp_in_the_fish_hall, Pose((2, 0), 270))
    assert plan.final == Pose((1, 0), 270)
    # with no route before it, the same description from B facing 90 turns to face
    # the fish hall: there it holds best
    plan = p.solve(
        one_step(
            "find",
            "until(K,v(1,1,1)). described(K).",
            {1: "sees(V,obj(lamp),here). sees(V,pic(fish),front)."},
        ),
        Pose((1, 0), 90),
    )
    assert plan.final == Pose((1, 0), 270)


def test_after_a_route_a_goal_that_holds_nowhere_well_is_not_searched_for(planner):
    # "go forward one segment. it is at the barstool with the sofa and the lamp.": the
    # best places (F, L) hold one part of three; staying (a failed check, 3) costs less
    # than a search that misses two parts (2 + 2)
    three = "sees(V,obj(barstool),here). sees(V,obj(sofa),here). sees(V,obj(lamp),here)."
    plan = planner.solve(ONE_SEGMENT + described_as_sentence(2, three), Pose(MA, 90))
    assert plan.final.place == MB and plan.steps[-1].unmet == ["expect"]
    # with no route before it, the same goal is searched for: the nearest part-match
    plan = planner.solve(
        one_step("find", "until(K,v(1,1,1)). described(K).", {1: three}), Pose(MA, 90)
    )
    assert plan.final.place == ML


def test_a_check_before_a_described_goal_is_no_route(planner):
    # "you see a wall ahead. it is at the barstool with the sofa and the lamp." from A
    # facing 270: a check moves nothing, so the goal is searched for as if said first
    three = "sees(V,obj(barstool),here). sees(V,obj(sofa),here). sees(V,obj(lamp),here)."
    check = one_step("verify", "expect(K,v(1,1,1)).", {1: "sees(V,wall,front)."})
    plan = planner.solve(check + described_as_sentence(2, three), Pose(MA, 270))
    assert plan.final.place == ML


# -- a search ends facing the way it walked ------------------------------------------


def test_a_search_ends_facing_the_way_it_last_walked(planner):
    # "find the chair" from A facing 90: east to Z, then south to H: it arrives facing
    # 180, not as it set out
    plan = planner.solve(FIND_THE_CHAIR, Pose(MA, 90))
    assert plan.final == Pose(MH, 180)
    assert execute(comb(), plan, Pose(MA, 90), FIND_THE_CHAIR).final == plan.final


# ZIG: two shortest walks from S to the chair at T, one with a single turn, one zigzag
#
#        x=0       x=1       x=2
# y=0    S ------- a
#        |         |
# y=1    b         c ------- d
#        |                   |
# y=2    e ------- f ------- T (chair)
#
# All floors wood.  S-b-e-f-T turns once (arriving facing 90); S-a-c-d-T turns three
# times (arriving facing 180).  Both are four segments.
def zig():
    places = {(0, 0): None, (1, 0): None, (0, 1): None, (1, 1): None, (2, 1): None}
    places |= {(0, 2): None, (1, 2): None, (2, 2): "chair"}
    pairs = [((0, 0), (0, 1)), ((0, 1), (0, 2)), ((0, 2), (1, 2)), ((1, 2), (2, 2))]
    pairs += [((0, 0), (1, 0)), ((1, 0), (1, 1)), ((1, 1), (2, 1)), ((2, 1), (2, 2))]
    return make_map("zig", places, [(a, b, "wood", None) for a, b in pairs])


@pytest.mark.parametrize("heading", [0, 90, 180, 270])
def test_a_search_takes_the_walk_with_the_fewest_turns(heading):
    plan = Planner(zig(), without=STRICT).solve(FIND_THE_CHAIR, Pose((0, 0), heading))
    assert plan.final == Pose((2, 2), 90)
