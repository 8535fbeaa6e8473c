"""marco_asp/solving/pruning.py: a grounding gets only the statements its text can fire, and the
plans are the same as with every statement.

The comb map (tests/asp_maps.py):

    A ---- B ---- L ---- Z ---- o ---- F        blue A..Z, brick Z..F
           |    (lamp) (easel)       (sofa)     B, Z intersections
           G             H (chair)              wood side halls south
"""

from __future__ import annotations

import pytest
from clingo import ast

from asp_facts import STRICT, one_step
from asp_maps import MA, MB, MZ, comb
from marco_asp.solving import facts as F
from marco_asp.solving.grounding import rule_file
from marco_asp.solving.planner import Planner
from marco_asp.solving.pruning import Pruner
from marco_asp.world.simulator import Pose

TURN_LEFT = one_step("turn", "direction(K,left).")
TO_THE_SOFA = one_step("travel", "until(K,v(1,1,1)).", {1: "sees(V,obj(sofa),here)."})
AT_THE_CHAIR_TURN_LEFT = one_step(
    "turn", "direction(K,left). pre(K,v(1,1,1)).", {1: "sees(V,obj(chair),here)."}
)
FIND_THE_CHAIR = one_step("find", "until(K,v(1,1,1)).", {1: "sees(V,obj(chair),here)."})
#: "go to the easel. you should see the lamp behind you. turn around."
TWO_SENTENCES = (
    one_step("travel", "until(K,v(1,1,1)).", {1: "sees(V,obj(easel),here)."})
    + "sentence(2). reading(2,1,0). step(s(2,1,1),verify). expect(s(2,1,1),v(2,1,1))."
    " view(v(2,1,1)). sees(v(2,1,1),obj(lamp),back)."
    " sentence(3). reading(3,1,0). reading(3,2,1). step(s(3,1,1),turn)."
    " direction(s(3,1,1),around). step(s(3,2,1),travel).\n"
)
TEXTS = [TURN_LEFT, TO_THE_SOFA, AT_THE_CHAIR_TURN_LEFT, FIND_THE_CHAIR, TWO_SENTENCES]


@pytest.fixture(scope="module")
def planners():
    pruned, whole = Planner(comb(), without=STRICT), Planner(comb(), without=STRICT, prune=False)
    pruned.solve(TURN_LEFT, Pose(MA, 90))  # a planner's first grounding keeps every statement
    return pruned, whole


def _plan(plan):
    return (
        plan.status,
        plan.cost,
        plan.final,
        plan.optimal_plans,
        [
            (st.step, st.begin, st.mid, st.end, st.inferred, st.skipped, st.relaxed, st.unmet)
            for st in plan.steps
        ],
    )


@pytest.mark.parametrize("text", TEXTS)
@pytest.mark.parametrize("start", [Pose(MA, 90), Pose(MB, 180), Pose(MZ, 270)])
def test_the_pruned_program_has_the_same_optimal_plans(planners, text, start):
    pruned, whole = planners
    assert _plan(pruned.solve(text, start)) == _plan(whole.solve(text, start))


def _rules_of(statements, module: str) -> list:
    """The rules with a body among ``statements`` that come from ``module``."""
    return [
        stm
        for stm in statements
        if stm.ast_type == ast.ASTType.Rule
        and stm.body
        and stm.location.begin.filename.endswith("/" + module)
    ]


def _select(planner, text):
    start = F.Start(F.Place.of(MA), 90).symbol()
    return planner.pruner.select(F.symbols(F.as_facts(text)), [start])


def test_a_text_without_a_find_step_fires_nothing_of_find_goal(planners):
    pruned, _ = planners
    turn, _ = _select(pruned, TURN_LEFT)
    find, _ = _select(pruned, FIND_THE_CHAIR)
    assert not _rules_of(turn, "find_goal.lp") and _rules_of(find, "find_goal.lp")
    # a step that is a turn: cas_turn.lp's rules, not cas_travel.lp's
    assert _rules_of(turn, "cas_turn.lp") and not _rules_of(turn, "cas_travel.lp")
    assert len(turn) < len(pruned.pruner.statements)


def test_the_static_atoms_handed_on_are_those_the_statements_left_read(planners):
    pruned, _ = planners
    _, turn = _select(pruned, TURN_LEFT)
    _, find = _select(pruned, FIND_THE_CHAIR)
    assert ("walk_dist", 3) in find and ("walk_dist", 3) not in turn
    assert ("ahead", 4) in turn


def test_a_construct_the_analysis_does_not_model_keeps_every_statement(tmp_path):
    lp = tmp_path / "parts.lp"
    lp.write_text("#program later(t).\nq(t) :- p(t).\n", encoding="utf-8")
    pruner = Pruner([rule_file(lp)], [])
    assert not pruner.usable and "#program later" in pruner.why_not


def test_the_first_grounding_of_a_planner_keeps_every_statement():
    planner = Planner(comb(), without=STRICT)
    symbols = F.symbols(F.as_facts(TURN_LEFT))
    _, first, quiet = planner.program(symbols)
    assert first == planner.dynamic_rules and not quiet  # clingo's warnings shown once
    _, later, quiet = planner.program(symbols)
    assert len(later[0].statements) < sum(len(rf.statements) for rf in first) and quiet
