"""marco_asp/replay/executor.py: replaying plans as simple actions in the simulator.

The comb map (tests/asp_maps.py):

    A ---- B ---- L ---- Z ---- o ---- F        blue A..Z, brick Z..F
           |    (lamp) (easel)       (sofa)
           G             H (chair)              wood side halls south
"""

from __future__ import annotations

import clingo
import pytest

from asp_facts import STRICT, one_step
from asp_maps import MA, MB, MG, ML, MZ, comb
from marco_asp.replay.executor import execute, moves, turns
from marco_asp.solving.facts import StepId
from marco_asp.solving.plan import Plan, StepPlan
from marco_asp.solving.planner import Planner
from marco_asp.world.simulator import Pose, step

MAP = comb()


@pytest.fixture(scope="module")
def planner():
    return Planner(MAP, without=STRICT)


def replay(start: Pose, actions: list[dict]) -> list[Pose]:
    """The poses the actions pass through, checking each action's recorded 'from'."""
    pose, poses = start, [start]
    for a in actions:
        assert a["from"] == [pose.place[0], pose.place[1], pose.heading]
        pose = step(MAP, pose, a["action"])
        poses.append(pose)
    return poses


def check_reproduces(plan: Plan, start: Pose):
    """Executing the plan passes through every step's begin, mid and end pose."""
    ex = execute(MAP, plan, start)
    assert ex.error is None
    poses = replay(start, ex.actions)
    assert ex.final == plan.final == poses[-1]
    i = 0
    for st in plan.steps:
        own = [a for a in ex.actions if a["step"] == st.term]
        assert poses[i] == st.begin
        n_implicit = sum(1 for a in own if a["implicit"])
        assert poses[i + n_implicit] == st.mid
        i += len(own)
        assert poses[i] == st.end
    return ex


INSTRUCTIONS = {
    "implicit travel": (
        one_step("turn", "direction(K,right). pre(K,v(1,1,1)).", {1: "sees(V,obj(easel),here)."}),
        Pose(MA, 90),
    ),
    "implicit turn": (
        one_step("travel", "path(K,v(1,1,1)).", {1: "sees(V,floor(wood),front)."}),
        Pose(MB, 90),
    ),
    "explore": (
        one_step("turn", "until(K,v(1,1,1)).", {1: "sees(V,obj(chair),front)."}),
        Pose(MA, 90),
    ),
    "travel back": (one_step("travel", "direction(K,back). count(K,2)."), Pose(MB, 270)),
    "two sentences": (
        one_step("travel", "count(K,2).") + "sentence(2). reading(2,1,0). step(s(2,1,1),turn). "
        "direction(s(2,1,1),around).\n",
        Pose(MA, 90),
    ),
}


@pytest.mark.parametrize("name", INSTRUCTIONS)
def test_actions_reproduce_the_plans_poses(planner, name):
    facts, start = INSTRUCTIONS[name]
    check_reproduces(planner.solve(facts, start), start)


def test_implicit_travel_actions_are_marked(planner):
    facts, start = INSTRUCTIONS["implicit travel"]
    ex = execute(MAP, planner.solve(facts, start), start)
    assert [(a["action"], a["implicit"]) for a in ex.actions] == [
        ("forward", "implicit_travel")
    ] * 3 + [("right", None)]
    assert ex.final == Pose(MZ, 180)


def test_implicit_turn_actions_are_marked(planner):
    facts, start = INSTRUCTIONS["implicit turn"]
    ex = execute(MAP, planner.solve(facts, start), start)
    assert [(a["action"], a["implicit"]) for a in ex.actions] == [
        ("right", "implicit_turn"),
        ("forward", None),
    ]
    assert ex.final == Pose(MG, 180)


def test_explore_actions_are_marked(planner):
    facts, start = INSTRUCTIONS["explore"]
    ex = execute(MAP, planner.solve(facts, start), start)
    assert [(a["action"], a["implicit"]) for a in ex.actions] == [("forward", "explore")] * 3 + [
        ("right", None)
    ]


def test_travel_back_turns_around_then_goes(planner):
    facts, start = INSTRUCTIONS["travel back"]
    ex = execute(MAP, planner.solve(facts, start), start)
    assert [a["action"] for a in ex.actions] == ["right", "right", "forward", "forward"]
    assert ex.final == Pose(MZ, 90)


def test_verify_and_declare_are_actions(planner):
    facts = (
        one_step("verify", "expect(K,v(1,1,1)).", {1: "sees(V,path,front)."})
        + "sentence(2). reading(2,1,0). step(s(2,1,1),declare). goal(s(2,1,1),2).\n"
    )
    ex = execute(MAP, planner.solve(facts, Pose(MA, 90)), Pose(MA, 90))
    assert [(a["action"], a["sentence"]) for a in ex.actions] == [("verify", 1), ("declare", 2)]
    assert ex.declared and ex.final == Pose(MA, 90)


def test_each_verify_is_checked_with_its_own_views_only(planner, monkeypatch):
    """A check is handed the views its step expects, not every view of the text (which
    made replaying a long text quadratic), and judges them as before: a path ahead of
    A facing east holds, an easel at A does not.  Both checks are at A: one grounding
    there judges the two (never the travel's view)."""
    from marco_asp.replay import checker

    facts = (
        one_step("verify", "expect(K,v(1,1,1)).", {1: "sees(V,path,front)."})
        + "sentence(2). reading(2,1,0). step(s(2,1,1),verify). expect(s(2,1,1),v(2,1,1)).\n"
        "view(v(2,1,1)). sees(v(2,1,1),obj(easel),here).\n"
        + "sentence(3). reading(3,1,0). step(s(3,1,1),travel). path(s(3,1,1),v(3,1,1)).\n"
        "view(v(3,1,1)). sees(v(3,1,1),floor(wood),front).\n"
    )
    handed, grounded = [], []
    real, real_ground = checker.views_holding_at, checker._ground_holding

    def spy(m, asked, modules=None):
        handed.extend(sorted({str(f.v) for f in view_facts}) for _, view_facts in asked)
        return real(m, asked, modules)

    def spy_ground(perceived, place, view_facts, rules):
        grounded.append(sorted({str(f.v) for f in view_facts}))
        return real_ground(perceived, place, view_facts, rules)

    monkeypatch.setattr(checker, "views_holding_at", spy)
    monkeypatch.setattr(checker, "_ground_holding", spy_ground)
    monkeypatch.setattr(checker, "_VERDICTS", checker.LRU(8))
    start = Pose(MA, 90)
    ex = execute(MAP, planner.solve(facts, start), start, facts)
    assert handed == [["v(1,1,1)"], ["v(2,1,1)"]]
    assert grounded == [["v(1,1,1)", "v(2,1,1)"]]
    assert [v["holds"] for v in ex.verified] == [True, False]


def test_no_declare_no_goal(planner):
    ex = execute(MAP, planner.solve(one_step("travel", "count(K,1)."), Pose(MA, 90)), Pose(MA, 90))
    assert not ex.declared and ex.error is None


def test_turn_directions_become_simple_turns():
    assert turns(0, 270) == ["left"]
    assert turns(270, 0) == ["right"]
    assert turns(90, 270) == ["right", "right"]
    assert turns(90, 270, "left") == ["left", "left"]  # "turn around to the left"
    assert turns(180, 180) == []


def test_moves_between_poses():
    assert moves(Pose(MA, 270), Pose(ML, 90)) == ["right", "right", "forward", "forward"]
    assert moves(Pose(MB, 0), Pose(MG, 90)) == ["right", "right", "forward", "left"]


# -- inconsistent plans give an error, never an exception ------------------------------------


def _step(term, kind, begin, mid, end, direction=None, inferred=None) -> StepPlan:
    return StepPlan(
        step=StepId.from_symbol(clingo.parse_term(term)),
        kind=kind,
        direction=direction,
        begin=begin,
        mid=mid,
        end=end,
        inferred=inferred,
    )


def test_a_plan_through_a_wall_is_an_error():
    # two segments south of B: G is a dead end, the second segment does not exist
    plan = Plan(
        status="optimal",
        steps=[_step("s(1,1,1)", "travel", Pose(MB, 180), Pose(MB, 180), Pose((1, 2), 180))],
    )
    ex = execute(MAP, plan, Pose(MB, 180))
    assert ex.error is not None and ex.error.startswith("illegal plan:")
    assert "wall" in ex.error
    assert ex.final == Pose(MG, 180)  # where the follower got to


def test_a_plan_whose_steps_do_not_join_is_an_error():
    plan = Plan(
        status="optimal",
        steps=[
            _step("s(1,1,1)", "travel", Pose(MA, 90), Pose(MA, 90), Pose(MB, 90)),
            _step("s(2,1,1)", "turn", Pose(MZ, 90), Pose(MZ, 90), Pose(MZ, 180), "right"),
        ],
    )
    ex = execute(MAP, plan, Pose(MA, 90))
    assert ex.error is not None and "s(2,1,1) begins at" in ex.error
    assert ex.final == Pose(MB, 90)


def test_a_plan_from_another_start_is_an_error():
    plan = Plan(
        status="optimal",
        steps=[_step("s(1,1,1)", "turn", Pose(MB, 90), Pose(MB, 90), Pose(MB, 180), "right")],
    )
    assert "begins at" in execute(MAP, plan, Pose(MA, 90)).error


def test_a_diagonal_move_is_an_error():
    plan = Plan(
        status="optimal",
        steps=[
            _step(
                "s(1,1,1)",
                "travel",
                Pose(MA, 90),
                Pose(MG, 90),
                Pose(MG, 90),
                inferred="implicit_travel",
            )
        ],
    )
    ex = execute(MAP, plan, Pose(MA, 90))
    assert ex.error is not None and "diagonal" in ex.error
