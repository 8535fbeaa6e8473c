"""asp/cas_travel.lp through Planner.solve: counted travel, travel until a view,
past a landmark, open-ended travel along a path, travelling back.

The comb map (tests/asp_maps.py):

    A ---- B ---- L ---- Z ---- o ---- F        blue A..Z, brick Z..F
           |    (lamp) (easel)       (sofa)
           G             H (chair)              wood side halls
"""

from __future__ import annotations

import pytest

from asp_facts import STRICT, one_step
from asp_maps import M4, MA, MB, MF, MG, ML, MZ, comb
from marco_asp.solving.planner import Planner
from marco_asp.world.simulator import Pose

EAST = 90


@pytest.fixture(scope="module")
def planner():
    return Planner(comb(), without=STRICT)


@pytest.mark.parametrize("n, place", [(1, MB), (2, ML), (3, MZ), (4, M4), (5, MF)])
def test_travel_count_segments(planner, n, place):
    # sentence(1). reading(1,1,0). step(s(1,1,1),travel). count(s(1,1,1),N).
    plan = planner.solve(one_step("travel", f"count(K,{n})."), Pose(MA, EAST))
    assert plan.status == "optimal"
    assert plan.final == Pose(place, EAST)
    st = plan.steps[0]
    assert (st.kind, st.inferred, st.skipped, st.relaxed, st.unmet) == (
        "travel",
        None,
        False,
        False,
        [],
    )


@pytest.mark.parametrize("n, place", [(1, MB), (2, MZ)])
def test_travel_to_the_nth_intersection(planner, n, place):
    facts = one_step(
        "travel", f"count(K,{n}). until(K,v(1,1,1)).", {1: "sees(V,intersection,here)."}
    )
    plan = planner.solve(facts, Pose(MA, EAST))
    assert plan.final == Pose(place, EAST)
    assert plan.cost[0] == 0


def test_second_intersection_counting_the_one_you_stand_in(planner):
    # from B only one intersection lies ahead (Z): reading B itself as the first
    # is the costlier reading (stop cost 1), better than giving up on the count
    facts = one_step("travel", "count(K,2). until(K,v(1,1,1)).", {1: "sees(V,intersection,here)."})
    plan = planner.solve(facts, Pose(MB, EAST))
    assert plan.final == Pose(MZ, EAST)
    assert plan.cost[0] == 1 and not plan.steps[0].relaxed


def test_travel_until_an_object(planner):
    facts = one_step("travel", "until(K,v(1,1,1)).", {1: "sees(V,obj(easel),here)."})
    assert planner.solve(facts, Pose(MA, EAST)).final == Pose(MZ, EAST)


def test_travel_until_a_side_path_on_the_right(planner):
    # "the second right": facing east the side halls are on the right, at B and Z
    facts = one_step("travel", "count(K,2). until(K,v(1,1,1)).", {1: "sees(V,path,right)."})
    assert planner.solve(facts, Pose(MA, EAST)).final == Pose(MZ, EAST)


def test_travel_past_a_landmark_stops_just_after_it(planner):
    # "walk past the lamp": the lamp is at L, the next place is Z
    facts = one_step("travel", "past(K,v(1,1,1)).", {1: "sees(V,obj(lamp),here)."})
    plan = planner.solve(facts, Pose(MA, EAST))
    assert plan.final == Pose(MZ, EAST)
    assert plan.steps[0].unmet == []


def test_open_ended_travel_along_a_path_stops_where_the_floor_changes(planner):
    # "go down the blue hall": the blue floor runs A..Z, then brick
    facts = one_step("travel", "path(K,v(1,1,1)).", {1: "sees(V,floor(blue),front)."})
    plan = planner.solve(facts, Pose(MA, EAST))
    assert plan.final == Pose(MZ, EAST)
    assert plan.steps[0].unmet == []


def test_open_ended_travel_along_the_brick_path_runs_to_its_end(planner):
    facts = one_step("travel", "path(K,v(1,1,1)).", {1: "sees(V,floor(brick),front)."})
    assert planner.solve(facts, Pose(MZ, EAST)).final == Pose(MF, EAST)


def test_open_ended_travel_down_a_side_hall(planner):
    facts = one_step("travel", "path(K,v(1,1,1)).", {1: "sees(V,floor(wood),front)."})
    assert planner.solve(facts, Pose(MB, 180)).final == Pose(MG, 180)


def test_travel_back_turns_around_first(planner):
    # facing west at B, "go back two blocks": turn around, two segments east
    plan = planner.solve(one_step("travel", "direction(K,back). count(K,2)."), Pose(MB, 270))
    assert plan.final == Pose(MZ, EAST)


def test_travel_stays_in_the_corridor_it_sees():
    # the chair stands down the side hall at H: a single travel east cannot reach it,
    # so recovery relaxes the travel to the end of the hall rather than leave the view
    # (the search for a goal out of sight is find.lp's: tests/test_asp_infer.py)
    facts = one_step("travel", "until(K,v(1,1,1)).", {1: "sees(V,obj(chair),here)."})
    plan = Planner(comb(), without=STRICT + ("find",)).solve(facts, Pose(MA, EAST))
    assert plan.final == Pose(MF, EAST)
    assert plan.steps[0].relaxed


def test_past_with_until_stops_at_the_first_match_after_the_landmark(planner):
    facts = one_step(
        "travel",
        "past(K,v(1,1,1)). until(K,v(1,1,2)).",
        {1: "sees(V,obj(lamp),here).", 2: "sees(V,intersection,here)."},
    )
    plan = planner.solve(facts, Pose(MA, EAST))
    assert plan.final == Pose(MZ, EAST)
    assert plan.steps[0].unmet == []


def test_a_count_past_a_landmark_is_counted_from_it_when_it_is_not_on_the_way(planner):
    # "walk one block past the lamp" from A: the lamp (L, two segments on) is not passed
    # within one block, so the block is counted from the lamp: stop at Z
    facts = one_step("travel", "count(K,1). past(K,v(1,1,1)).", {1: "sees(V,obj(lamp),here)."})
    plan = planner.solve(facts, Pose(MA, EAST))
    assert plan.final == Pose(MZ, EAST)
    assert plan.steps[0].unmet == []


def test_a_count_that_passes_the_landmark_on_the_way_is_counted_from_the_start(planner):
    # "walk three blocks, passing the lamp": A -> Z passes L
    facts = one_step("travel", "count(K,3). past(K,v(1,1,1)).", {1: "sees(V,obj(lamp),here)."})
    assert planner.solve(facts, Pose(MA, EAST)).final == Pose(MZ, EAST)
