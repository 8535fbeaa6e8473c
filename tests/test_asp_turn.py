"""asp/cas_turn.lp through Planner.solve: turning a direction, turning until a view.

Maps and their drawings: tests/asp_maps.py.  Instruction facts per docs/facts.md.
"""

from __future__ import annotations

import pytest

from asp_facts import STRICT, one_step
from asp_maps import CX, MB
from marco_asp.solving.planner import Planner
from marco_asp.world.simulator import Pose

HEADINGS = (0, 90, 180, 270)


@pytest.mark.parametrize("heading", HEADINGS)
@pytest.mark.parametrize("direction, degrees", [("left", -90), ("right", 90), ("around", 180)])
def test_turn_a_direction(on_cross, heading, direction, degrees):
    plan = on_cross.solve(one_step("turn", f"direction(K,{direction})."), Pose(CX, heading))
    assert plan.status == "optimal"
    assert plan.final == Pose(CX, (heading + degrees) % 360)
    (st,) = plan.steps
    assert (st.kind, st.direction, st.inferred, st.skipped, st.unmet) == (
        "turn",
        direction,
        None,
        False,
        [],
    )
    assert st.begin == st.mid == Pose(CX, heading)


@pytest.mark.parametrize("heading", HEADINGS)
def test_face_the_blue_hall_from_each_heading(on_cross, heading):
    # "turn to face the blue hall": the blue hall leaves X westwards (heading 270)
    facts = one_step("turn", "until(K,v(1,1,1)).", {1: "sees(V,floor(blue),front)."})
    plan = on_cross.solve(facts, Pose(CX, heading))
    assert plan.final == Pose(CX, 270)
    assert plan.steps[0].unmet == [] and not plan.steps[0].skipped


@pytest.mark.parametrize("heading", HEADINGS)
def test_back_to_the_wall_from_each_heading(on_comb, heading):
    # "turn so that the wall is at your back": B has a wall only to the north (0)
    facts = one_step("turn", "until(K,v(1,1,1)).", {1: "sees(V,wall,back)."})
    assert on_comb.solve(facts, Pose(MB, heading)).final == Pose(MB, 180)


def test_turn_toward_an_object_seen_down_a_hall(on_cross):
    # "turn toward the lamp": the lamp stands one segment south of X
    facts = one_step("turn", "toward(K,v(1,1,1)).", {1: "sees(V,obj(lamp),front)."})
    assert on_cross.solve(facts, Pose(CX, 0)).final == Pose(CX, 180)


def test_turn_away_from_an_object(on_cross):
    # "turn away from the chair" (west of X): the chair ends up behind, facing east
    facts = one_step("turn", "away(K,v(1,1,1)).", {1: "sees(V,obj(chair),front)."})
    assert on_cross.solve(facts, Pose(CX, 0)).final == Pose(CX, 90)


def test_bare_turn_changes_heading_and_avoids_the_wall(on_comb):
    # "turn" at B facing east: north is a wall (costly), west and south are open
    plan = on_comb.solve(one_step("turn"), Pose(MB, 90))
    assert plan.final.place == MB
    assert plan.final.heading in (180, 270)


def test_turn_to_face_a_wall_is_done_but_costs(on_comb):
    # "turn left" at B facing east faces the north wall: still done (nothing else is
    # on offer; no later place opens to the left), at the facing_wall cost of 2
    plan = on_comb.solve(one_step("turn", "direction(K,left)."), Pose(MB, 90))
    assert plan.final == Pose(MB, 0)
    assert plan.cost[0] == 2
    # the same turn to an open side costs nothing
    plan = on_comb.solve(one_step("turn", "direction(K,right)."), Pose(MB, 90))
    assert plan.final == Pose(MB, 180) and plan.cost[0] == 0


# -- the longer stretch ------------------------------------------------------------------
#
#        x=0        x=1        x=2        x=3
# y=0    W -------- S -------- T -------- E         brick all along
#
# From S the brick runs one segment west and two east: "face the brick hall" means east.


def test_face_a_hall_that_runs_both_ways_faces_its_longer_stretch():
    from asp_maps import make_map

    places = {(0, 0): None, (1, 0): None, (2, 0): None, (3, 0): None}
    segs = [
        ((0, 0), (1, 0), "brick", None),
        ((1, 0), (2, 0), "brick", None),
        ((2, 0), (3, 0), "brick", None),
    ]
    planner = Planner(make_map("stretch", places, segs), without=STRICT)
    facts = one_step("turn", "until(K,v(1,1,1)).", {1: "sees(V,floor(brick),front)."})
    for h in (0, 90, 180, 270):
        assert planner.solve(facts, Pose((1, 0), h)).final == Pose((1, 0), 90), h
