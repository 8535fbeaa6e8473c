"""marco_asp/solving/recovery.py: a text is first solved without the recovery moves of
asp/recover.lp, and that plan is kept only where no plan with one could be as good.

On the comb map (tests/asp_maps.py):

    A ------- B ------- L ------- Z ------- o ------- F
      blue      blue      blue      brick     brick   (sofa)
              |       (lamp)     |(easel)
              G                  H (chair)

there is no barstool anywhere: "go to the barstool" has no plan without recovery (the
whole program relaxes it to the end of the hall), "face the barstool" is skipped, while
"go two blocks" and "go to the sofa" cost nothing and are settled without recovery.
"""

from __future__ import annotations

import time

import clingo
import pytest

from asp_facts import STRICT, one_step
from asp_maps import MA, comb
from marco_asp.solving import facts as F
from marco_asp.solving.planner import Planner
from marco_asp.solving.recovery import RecoveryCut
from marco_asp.world.simulator import Pose

START = Pose(MA, 90)
TO_THE_BARSTOOL = one_step("travel", "until(K,v(1,1,1)).", {1: "sees(V,obj(barstool),here)."})
FACE_THE_BARSTOOL = one_step("turn", "until(K,v(1,1,1)).", {1: "sees(V,obj(barstool),front)."})
TWO_BLOCKS = one_step("travel", "count(K,2).")
TO_THE_SOFA = one_step("travel", "until(K,v(1,1,1)).", {1: "sees(V,obj(sofa),here)."})
TEXTS = {
    "to the barstool": (TO_THE_BARSTOOL, False),
    "face the barstool": (FACE_THE_BARSTOOL, False),
    "two blocks": (TWO_BLOCKS, True),
    "to the sofa": (TO_THE_SOFA, True),
}

#: asp/recover.lp as shipped, its weights written as {relaxed_end}, {relaxed}, {skip}
RECOVER = """\
offer_main(K,P,H,Q,T,relaxed) :- step(K,travel), main_begin(K,P,H), travel_heading(K,H,T),
                                 ahead(P,T,D,Q), D >= 1.
offer_main(K,P,H,P,H,skip) :- step(K,turn), main_begin(K,P,H).
offer_main(K,P,H,P,H,skip) :- step(K,travel), main_begin(K,P,H).
offer_main(K,P,H,P,H,skip) :- step(K,find), main_begin(K,P,H).
penalty(K,relaxed,{relaxed_end}) :- main_move(K,_,_,Q,T,relaxed), pk(Q,T,end).
{relaxed_rule}
penalty(K,skip,{skip}) :- main_move(K,_,_,_,_,skip).
"""
RELAXED_ELSEWHERE = "penalty(K,relaxed,{relaxed}) :- main_move(K,_,_,Q,T,relaxed), not pk(Q,T,end)."


def recover_lp(relaxed_end=6, relaxed=7, skip=10, covered=True) -> str:
    rule = RELAXED_ELSEWHERE.format(relaxed=relaxed) if covered else ""
    return RECOVER.format(relaxed_end=relaxed_end, relaxed_rule=rule, skip=skip)


def planner_with(tmp_path, recover: str | None = None, extra: str | None = None) -> Planner:
    """A planner on the comb map with an edited recover.lp and/or an added module."""
    if recover is not None:
        (tmp_path / "recover.lp").write_text(recover, encoding="utf-8")
    if extra is not None:
        (tmp_path / "mine.lp").write_text(extra, encoding="utf-8")
        (tmp_path / "variants.yaml").write_text(
            "full: {base: full, add: [mine]}\n", encoding="utf-8"
        )
    return Planner(comb(), without=STRICT, rules_dir=tmp_path)


@pytest.fixture(scope="module")
def planner():
    p = Planner(comb(), without=STRICT)
    # a planner's first text is grounded whole (clingo's messages about the rule files
    # as written): the cut begins with its second
    assert p.solve(TWO_BLOCKS, START).ok
    return p


def test_the_shipped_rules_allow_the_cut(planner):
    cut = planner.recovery_cut
    assert cut is not None
    # relaxed costs 6 at the end of a hall, 7 elsewhere; a skip 10: the least is 6,
    # charged at prefer.lp's penalty level 2
    assert (cut.floor, cut.level) == (6, 2)


def test_the_floor_follows_the_modules_weights(tmp_path):
    cut = planner_with(tmp_path, recover_lp(relaxed_end=4, relaxed=3, skip=5)).recovery_cut
    assert cut is not None and cut.floor == 3


def test_a_recovery_move_no_charge_covers_switches_the_cut_off(tmp_path):
    # a relaxed travel that does not end at the end of a hall would cost nothing
    assert planner_with(tmp_path, recover_lp(covered=False)).recovery_cut is None


def test_a_negative_weight_switches_the_cut_off(tmp_path):
    extra = "penalty(K,bonus,-1) :- step(K,travel).\n"
    assert planner_with(tmp_path, extra=extra).recovery_cut is None


def test_a_module_that_reads_the_offers_switches_the_cut_off(tmp_path):
    # what could be skipped would change without recover.lp
    extra = "penalty(K,skippable,1) :- offer_main(K,_,_,_,_,skip).\n"
    assert planner_with(tmp_path, extra=extra).recovery_cut is None


def test_costs_that_are_no_number_are_not_charged():
    cut = RecoveryCut(floor=6, level=2, weight_sources=((("penalty", 3), 2),), priorities=(2, 1, 0))

    def ground(text: str) -> clingo.Control:
        ctl = clingo.Control(["-Wnone"])
        ctl.add("base", [], text)
        ctl.ground([("base", [])])
        return ctl

    # a penalty from a #min over nothing (cas_travel.lp's best_stop was one, once)
    assert cut.costs_nonnegative(ground("{b}. penalty(a,stop,#sup) :- b."))
    assert not cut.costs_nonnegative(ground("{b}. penalty(a,gain,-1) :- b."))


@pytest.mark.parametrize("name", list(TEXTS))
def test_a_plan_without_recovery_is_kept_only_when_final(planner, name):
    text, settles = TEXTS[name]
    symbols = tuple(F.symbols(F.as_facts(text)))
    first = planner._without_recovery_plan(symbols, START, time.perf_counter() + 10)
    assert first is not None and first[1] == settles


@pytest.mark.parametrize("name", list(TEXTS))
def test_the_plan_is_the_whole_programs(planner, name):
    whole = Planner(comb(), without=STRICT)
    whole.recovery_cut = None  # always the whole program
    text, _ = TEXTS[name]
    for heading in (0, 90, 180, 270):
        start = Pose(MA, heading)
        got, want = planner.solve(text, start), whole.solve(text, start)
        assert (got.status, got.final, got.cost, got.optimal_plans) == (
            want.status,
            want.final,
            want.cost,
            want.optimal_plans,
        )
        assert [(s.step, s.mid, s.end, s.skipped, s.relaxed) for s in got.steps] == [
            (s.step, s.mid, s.end, s.skipped, s.relaxed) for s in want.steps
        ]


def test_without_pruning_the_cut_gives_the_same_plans():
    unpruned = Planner(comb(), without=STRICT, prune=False)
    whole = Planner(comb(), without=STRICT, prune=False)
    whole.recovery_cut = None
    for text, _ in TEXTS.values():
        got, want = unpruned.solve(text, START), whole.solve(text, START)
        assert (got.status, got.final, got.cost) == (want.status, want.final, want.cost)
    # from the second text on, a text is tried without recovery: the whole program's
    # statements less recover.lp's
    first = unpruned._without_recovery_plan(
        tuple(F.symbols(F.as_facts(TWO_BLOCKS))), START, time.perf_counter() + 10
    )
    assert first is not None and first[1]
    assert first[0].final == whole.solve(TWO_BLOCKS, START).final
