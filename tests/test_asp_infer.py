"""asp/infer_turn.lp, asp/infer_travel.lp, asp/explore.lp: the implicit actions.

The comb map (tests/asp_maps.py):

    A ---- B ---- L ---- Z ---- o ---- F        blue A..Z, brick Z..F
           |    (lamp) (easel)       (sofa)     B, Z intersections
           G             H (chair)              wood side halls south
"""

from __future__ import annotations

import pytest

from asp_facts import STRICT, one_step
from asp_maps import MA, MB, MF, MG, MH, ML, MZ, comb
from marco_asp.replay.executor import execute
from marco_asp.solving import facts as F
from marco_asp.solving.planner import Planner
from marco_asp.world.simulator import Pose

DOWN_THE_WOOD_HALL = one_step("travel", "path(K,v(1,1,1)).", {1: "sees(V,floor(wood),front)."})
AT_THE_EASEL_TURN_RIGHT = one_step(
    "turn", "direction(K,right). pre(K,v(1,1,1)).", {1: "sees(V,obj(easel),here)."}
)
FACE_THE_CHAIR = one_step("turn", "until(K,v(1,1,1)).", {1: "sees(V,obj(chair),front)."})


@pytest.fixture(scope="module")
def planner():
    return Planner(comb(), without=STRICT)


# -- infer_turn ------------------------------------------------------------------------


@pytest.mark.parametrize("heading", [0, 90, 270])
def test_travel_down_a_hall_not_faced_turns_first(planner, heading):
    plan = planner.solve(DOWN_THE_WOOD_HALL, Pose(MB, heading))
    st = plan.steps[0]
    assert st.inferred == "implicit_turn"
    assert st.mid == Pose(MB, 180)
    assert plan.final == Pose(MG, 180)
    assert st.unmet == []


def test_no_implicit_turn_when_already_facing(planner):
    st = planner.solve(DOWN_THE_WOOD_HALL, Pose(MB, 180)).steps[0]
    assert st.inferred is None and st.end == Pose(MG, 180)


def test_travel_from_a_dead_end_facing_the_wall_turns_first(planner):
    # at A facing west (wall): "go two blocks" can only go east
    plan = planner.solve(one_step("travel", "count(K,2)."), Pose(MA, 270))
    assert plan.steps[0].inferred == "implicit_turn"
    assert plan.final == Pose((2, 0), 90)


# -- infer_travel ------------------------------------------------------------------------


def test_at_the_easel_turn_right_travels_there_first(planner):
    plan = planner.solve(AT_THE_EASEL_TURN_RIGHT, Pose(MA, 90))
    st = plan.steps[0]
    assert st.inferred == "implicit_travel"
    assert st.mid == Pose(MZ, 90)
    assert plan.final == Pose(MZ, 180)
    assert st.unmet == []


@pytest.mark.parametrize("n, place", [(1, MB), (2, MZ)])
def test_at_the_nth_intersection_turn_right(planner, n, place):
    facts = one_step(
        "turn",
        f"direction(K,right). count(K,{n}). pre(K,v(1,1,1)).",
        {1: "sees(V,intersection,here)."},
    )
    plan = planner.solve(facts, Pose(MA, 90))
    assert plan.steps[0].inferred == "implicit_travel"
    assert plan.final == Pose(place, 180)


def test_implicit_travel_before_a_travel(planner):
    # "at the intersection, go on one block": first to B, then one segment
    facts = one_step("travel", "pre(K,v(1,1,1)).", {1: "sees(V,intersection,here)."})
    plan = planner.solve(facts, Pose(MA, 90))
    st = plan.steps[0]
    assert st.inferred == "implicit_travel" and st.mid == Pose(MB, 90)
    assert plan.final == Pose((2, 0), 90) and st.unmet == []


def test_turn_towards_a_wall_travels_to_the_next_opening(planner):
    # at A facing east the right is a wall: "turn right" happens at B, the next opening
    plan = planner.solve(one_step("turn", "direction(K,right)."), Pose(MA, 90))
    st = plan.steps[0]
    assert st.inferred == "implicit_travel"
    assert st.mid == Pose(MB, 90)
    assert plan.final == Pose(MB, 180)


def test_turn_to_an_open_side_needs_no_travel(planner):
    st = planner.solve(one_step("turn", "direction(K,right)."), Pose(MB, 90)).steps[0]
    assert st.inferred is None and st.end == Pose(MB, 180)


# -- explore -------------------------------------------------------------------------------


def test_face_a_view_only_visible_from_elsewhere(planner):
    # "face the chair": no heading at A shows it; walking east, Z facing south does
    plan = planner.solve(FACE_THE_CHAIR, Pose(MA, 90))
    st = plan.steps[0]
    assert st.inferred == "explore"
    assert st.mid == Pose(MZ, 90)
    assert plan.final == Pose(MZ, 180)
    assert not st.skipped


def test_explore_turns_onto_another_path(planner):
    # at B facing the dead-end side hall south: the search goes east along the hall
    plan = planner.solve(FACE_THE_CHAIR, Pose(MB, 180))
    st = plan.steps[0]
    assert st.inferred == "explore"
    assert st.mid == Pose(MZ, 90) and plan.final == Pose(MZ, 180)


def test_no_exploration_when_a_heading_here_shows_the_view(planner):
    facts = one_step("turn", "until(K,v(1,1,1)).", {1: "sees(V,obj(sofa),front)."})
    plan = planner.solve(facts, Pose(MA, 270))
    assert plan.steps[0].inferred is None and plan.final == Pose(MA, 90)


def test_without_explore_the_facing_is_skipped():
    plan = Planner(comb(), without=STRICT + ("explore",)).solve(FACE_THE_CHAIR, Pose(MA, 90))
    assert plan.steps[0].skipped and plan.final == Pose(MA, 90)


def test_the_sofa_at_the_end_needs_no_implicit_action(planner):
    facts = one_step("travel", "until(K,v(1,1,1)).", {1: "sees(V,obj(sofa),here)."})
    plan = planner.solve(facts, Pose(MA, 90))
    assert plan.steps[0].inferred is None and plan.final == Pose(MF, 90)


# -- find: a described place round a corner -------------------------------------------
#
# comb: A ---- B ---- L ---- Z ---- o ---- F      the chair stands at H, down the side
#              |    (lamp) (easel)                 hall that leaves Z to the south
#              G             H (chair)

AT_THE_CHAIR_DECLARE = one_step("declare", "pre(K,v(1,1,1)).", {1: "sees(V,obj(chair),here)."})


def test_find_walks_round_a_corner_to_the_described_place(planner):
    start = Pose(MA, 90)
    plan = planner.solve(AT_THE_CHAIR_DECLARE, start)
    st = plan.steps[0]
    assert st.inferred == "find" and st.mid.place == MH and st.unmet == []
    ex = execute(comb(), plan, start)
    assert ex.error is None and ex.final.place == MH and ex.declared
    assert all(a["implicit"] == "find" for a in ex.actions if a["action"] != "declare")


def test_without_find_the_place_round_the_corner_is_not_reached():
    plan = Planner(comb(), without=STRICT + ("find",)).solve(AT_THE_CHAIR_DECLARE, Pose(MA, 90))
    assert plan.final.place != MH and plan.steps[0].unmet == ["pre"]


def test_the_search_for_a_precondition_offers_only_the_nearest_poses(planner):
    # "at the intersection, turn left" from G facing B: B is straight ahead (one leg,
    # an implicit travel); the search offers Z facing east (two legs: up to B, along
    # the hall), not the poses three legs away (Z facing west, B facing east or west)
    facts = one_step(
        "turn", "direction(K,left). pre(K,v(1,1,1)).", {1: "sees(V,intersection,here)."}
    )
    ctl, _ = planner._control(tuple(F.symbols(F.as_facts(facts))), Pose(MG, 0))
    offered = {
        (tuple(a.number for a in sa.symbol.arguments[3].arguments), sa.symbol.arguments[4].number)
        for sa in ctl.symbolic_atoms.by_signature("offer_implicit", 6)
        if str(sa.symbol.arguments[5]) == "find" and str(sa.symbol.arguments[1]) == "p(1,1)"
    }
    assert offered == {(MZ, 90)}


# -- find: a travel whose goal is not in sight ---------------------------------------
#
# comb: A ---- B ---- L ---- Z ---- o ---- F      from A no hall shows the chair (it
#              |    (lamp) (easel)                 stands down the side hall at Z); from
#              G             H (chair)             G (facing B) the lamp is round the
#                                                  corner at B; nothing shows a barstool

#: "walk to the chair"
TO_THE_CHAIR = one_step("travel", "until(K,v(1,1,1)).", {1: "sees(V,obj(chair),here)."})
#: "walk to the lamp"
TO_THE_LAMP = one_step("travel", "until(K,v(1,1,1)).", {1: "sees(V,obj(lamp),here)."})
#: "walk to the barstool"
TO_THE_BARSTOOL = one_step("travel", "until(K,v(1,1,1)).", {1: "sees(V,obj(barstool),here)."})


def test_travel_to_a_goal_out_of_sight_searches_and_travels_the_last_segment(planner):
    start = Pose(MA, 90)
    plan = planner.solve(TO_THE_CHAIR, start)
    st = plan.steps[0]
    # searched to the place before the chair (Z, facing it), then the travel itself
    assert st.inferred == "find" and st.mid == Pose(MZ, 180) and st.end == Pose(MH, 180)
    assert st.unmet == [] and not st.relaxed
    ex = execute(comb(), plan, start, TO_THE_CHAIR)
    assert ex.error is None and ex.final == Pose(MH, 180)


def test_travel_searches_round_a_corner_from_a_side_hall(planner):
    plan = planner.solve(TO_THE_LAMP, Pose(MG, 0))
    assert plan.steps[0].inferred == "find" and plan.final.place == ML


def test_travel_to_a_goal_in_sight_does_not_search(planner):
    # the lamp is straight down the hall from A: an ordinary travel
    plan = planner.solve(TO_THE_LAMP, Pose(MA, 90))
    assert plan.steps[0].inferred is None and plan.final == Pose(ML, 90)
    # ... and in sight behind the follower: a turn, not a search
    plan = planner.solve(TO_THE_LAMP, Pose(MZ, 90))
    assert plan.steps[0].inferred == "implicit_turn" and plan.final == Pose(ML, 270)


def test_a_goal_place_in_sight_is_not_searched_for_though_its_sides_show_on_arrival(planner):
    # "walk to where a wood hall is on your side" from G facing B: B is in sight, its
    # wood hall lies behind the follower there (on a side only facing east or west)
    facts = one_step("travel", "until(K,v(1,1,1)).", {1: "sees(V,floor(wood),side)."})
    assert planner.solve(facts, Pose(MG, 0)).steps[0].inferred != "find"


def test_travel_to_a_goal_seen_nowhere_does_not_search(planner):
    plan = planner.solve(TO_THE_BARSTOOL, Pose(MA, 90))
    assert plan.steps[0].inferred is None and plan.steps[0].relaxed


def test_travel_with_a_count_does_not_search(planner):
    # "walk to the second chair": the count says how far down this hall; no search
    facts = TO_THE_CHAIR.replace(
        "until(s(1,1,1),v(1,1,1)).", "until(s(1,1,1),v(1,1,1)). count(s(1,1,1),2)."
    )
    assert planner.solve(facts, Pose(MA, 90)).steps[0].inferred != "find"


def test_without_find_a_goal_out_of_sight_is_not_reached():
    plan = Planner(comb(), without=STRICT + ("find",)).solve(TO_THE_CHAIR, Pose(MA, 90))
    assert plan.final.place != MH and plan.steps[0].relaxed


# -- find: a travel down a hall that no heading here faces ---------------------------
#
# comb: A ---- B ---- L ---- Z ---- o ---- F      wood halls leave B (to G) and Z (to H);
#              |                  |                from A no heading faces a wood hall,
#              G                  H (chair)        from B facing east one turn does


def test_travel_down_a_hall_out_of_sight_searches_and_turns_onto_it(planner):
    start = Pose(MA, 90)
    plan = planner.solve(DOWN_THE_WOOD_HALL, start)
    st = plan.steps[0]
    # a wood hall one leg away (B or Z, both straight down the hall from A): on to
    # it, turn onto it, down it to its dead end
    assert st.inferred == "find" and (st.mid, st.end) in {
        (Pose(MB, 180), Pose(MG, 180)),
        (Pose(MZ, 180), Pose(MH, 180)),
    }
    assert st.unmet == []
    ex = execute(comb(), plan, start, DOWN_THE_WOOD_HALL)
    assert ex.error is None and ex.final == st.end


def test_travel_down_a_hall_a_turn_away_does_not_search(planner):
    st = planner.solve(DOWN_THE_WOOD_HALL, Pose(MB, 90)).steps[0]
    assert st.inferred == "implicit_turn" and st.end == Pose(MG, 180)


def test_a_counted_travel_down_a_hall_out_of_sight_does_not_search(planner):
    # "go one block down the wood hall": the count is measured from here
    facts = DOWN_THE_WOOD_HALL.replace(
        "path(s(1,1,1),v(1,1,1)).", "path(s(1,1,1),v(1,1,1)). count(s(1,1,1),1)."
    )
    assert planner.solve(facts, Pose(MA, 90)).steps[0].inferred != "find"
