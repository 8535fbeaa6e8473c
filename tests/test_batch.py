"""marco_asp/solving/batch.py: one-sentence texts planned in one grounding get the plans they
get alone; a text with several optimal plans is given back to be planned alone.

The map (tests/asp_maps.py, HOOK):

       x=0              x=1              x=2              x=3
y=0    A --------------- B --------------- C --------------- D
       |   blue, fish     (lamp) blue,      |     brick        (chair)
       |                         tower      |
       | wood                               | grass, butterfly
y=1    E                                    F (sofa)
"""

from __future__ import annotations

import time

import clingo
import pytest
from clingo import ast

from asp_facts import STRICT
from asp_maps import A, B, C, E, F, hook
from marco_asp.followers.asp import AspFollower
from marco_asp.followers.interface import Task
from marco_asp.language import parse_text
from marco_asp.solving import facts as F_
from marco_asp.solving.batch import Batcher, Unbatchable, batch_program, tagged_statements
from marco_asp.solving.grounding import Facts, RuleFile, rule_file
from marco_asp.solving.planner import Planner
from marco_asp.world.simulator import Pose
from run_items import plan_key, tied_runs

#: invented sentences, from several poses: turns, travels, goals, a verify, nonsense
SENTENCES = [
    "turn left",
    "turn around",
    "go forward one segment",
    "walk to the lamp",
    "go down the blue hall",
    "take the wood hall",
    "face the chair",
    "go to the end of the hall",
    "the sofa should be on your left",
    "walk to the intersection",
    "stop at the sofa",
    "xyzzy plugh",
]
POSES = [Pose(A, 90), Pose(B, 270), Pose(C, 0), Pose(E, 0), Pose(F, 0)]


def _module(text: str) -> RuleFile:
    """A rule module written in the test, parsed."""
    statements = []
    ast.parse_string(text, statements.append)
    return RuleFile(path=None, digest="", statements=tuple(statements))


@pytest.fixture(scope="module")
def jobs():
    return [
        (tuple(F_.symbols(F_.as_facts(parse_text(s)))), pose) for s in SENTENCES for pose in POSES
    ]


def _optimal_plans(planner, symbols, start) -> int:
    """How many different optimal plans (shown atoms) the text has alone: clingo's
    optimal-model enumeration, independent of the batch's check."""
    begin = F_.Start(F_.Place.of(start.place), start.heading).symbol()
    ctl = clingo.Control(["--opt-mode=optN", "--project=show", "--models=0", "-Wnone"])
    with ast.ProgramBuilder(ctl) as builder:
        for part in planner.static_facts:
            builder.add(part.statement)
        builder.add(Facts(list(symbols) + [begin]).statement)
        for rf in planner.dynamic_rules:
            for stm in rf.statements:
                builder.add(stm)
    ctl.ground([("base", [])])
    plans = set()
    with ctl.solve(yield_=True) as handle:
        for model in handle:
            if model.optimality_proven:
                plans.add(frozenset(model.symbols(shown=True)))
    return len(plans)


def test_a_batch_gives_each_text_its_own_plan_or_gives_it_back_when_tied(on_hook, jobs):
    batcher = Batcher(on_hook)
    assert batcher.usable, batcher.why_not
    batcher.warned = True  # the first text would go alone (clingo's warnings)
    result = batcher.solve(jobs, time.perf_counter() + 60)
    assert len(result.plans) == len(jobs)
    given_back = 0
    for (symbols, start), plan in zip(jobs, result.plans):
        alone = on_hook._solve_one(list(F_.as_facts(symbols)), start)
        optimal = _optimal_plans(on_hook, symbols, start)
        if plan is None:
            given_back += 1
            assert optimal > 1, f"{start}: given back, but it has one optimal plan"
        else:
            assert optimal == 1, f"{start}: {optimal} optimal plans, yet not given back"
            assert plan_key(plan) == plan_key(alone)
            assert plan.ground_ms > 0 and plan.solve_ms > 0
    # the check is not vacuous: some texts here have several optimal plans, most one
    assert 0 < given_back < len(jobs) // 2


def test_the_same_text_from_the_same_pose_is_planned_once(on_hook, jobs):
    batcher = Batcher(on_hook)
    batcher.warned = True
    twice = [jobs[0], jobs[0], jobs[7]]
    plans = batcher.solve(twice, time.perf_counter() + 60).plans
    assert plans[0] is not None and plan_key(plans[0]) == plan_key(plans[1])


def test_the_first_text_goes_alone_so_that_clingo_warnings_are_shown(on_hook, jobs):
    result = Batcher(on_hook).solve(jobs[:3], time.perf_counter() + 60)
    assert result.plans[0] is None and result.plans[1] is not None


def test_a_text_with_no_plan_gives_the_whole_batch_back(jobs, tmp_path):
    # a module that forbids left turns: "turn left" has no plan, and a batch of the
    # whole program no answer set, so every text is planned alone (where only that one
    # fails); first, without recovery moves (solving/recovery.py), it gives up alone
    # (batch_escape) and the texts settled there keep their plans
    no_left = tmp_path / "no_left.lp"
    no_left.write_text(":- step(K,turn), direction(K,left).\n", encoding="utf-8")
    planner = Planner(hook(), without=STRICT, extra_files=[no_left])
    turn_left = jobs[0]
    assert SENTENCES[0] == "turn left"
    assert not planner._solve_one(list(F_.as_facts(turn_left[0])), turn_left[1]).ok
    batcher = Batcher(planner)
    batcher.warned = True
    assert batcher.cut_program is not None
    plans = batcher.solve([jobs[7], turn_left, jobs[12]], time.perf_counter() + 60).plans
    assert plans[1] is None
    alone = planner._solve_one(list(F_.as_facts(jobs[7][0])), jobs[7][1])
    assert plans[0] is not None and (plans[0].final, plans[0].cost) == (alone.final, alone.cost)
    batcher.cut_program = None  # the whole program's batch alone
    plans = batcher.solve([jobs[7], turn_left, jobs[12]], time.perf_counter() + 60).plans
    assert plans == [None, None, None]
    assert batcher.solve([jobs[7], jobs[12]], time.perf_counter() + 60).plans[0] is not None


@pytest.mark.parametrize(
    "module, why",
    [
        ("#external e(1).\n", "External"),
        ("ahead(p(9,9),0,1,p(9,8)) :- step(K,turn).\n", "static predicate ahead"),
        ("#show ahead/4.\n", "static predicate ahead/4"),
        ("#program later(t).\nq(t).\n", "#program later"),
    ],
)
def test_a_module_the_transform_does_not_model_leaves_batching_off(module, why):
    with pytest.raises(Unbatchable, match=why):
        tagged_statements([_module(module)], {("ahead", 4)})


def test_tagging_keeps_the_texts_apart_and_the_world_shared():
    rf = _module("seen(K,X) :- step(K,look), thing(X).\n#show seen/2.\n")
    text = "\n".join(str(s) for s in tagged_statements([rf], {("thing", 1)}))
    assert "seen(BATCH_N,K,X) :- step(BATCH_N,K,look); thing(X); batch_text(BATCH_N)." in text
    assert "batch_shown(BATCH_N,seen(BATCH_X0,BATCH_X1)) :- seen(BATCH_N,BATCH_X0,BATCH_X1)" in text


def test_the_batch_program_is_made_once_per_content_and_is_the_transform(tmp_path):
    one = tmp_path / "one.lp"
    one.write_text("seen(K,X) :- step(K,look), thing(X).\n#show seen/2.\n")
    rf = rule_file(one)
    program, why = batch_program([rf], {("thing", 1)})
    assert why == "" and program is not None
    assert [str(s) for s in program.statements] == [
        str(s) for s in tagged_statements([rf], {("thing", 1)})
    ]
    # the same content and static predicates: the same program, not made again
    assert batch_program([rf], {("thing", 1)})[0] is program
    # other static predicates, or an edited file: made anew
    assert batch_program([rf], {("thing", 1), ("step", 2)})[0] is not program
    one.write_text("seen(K,X) :- step(K,see), thing(X).\n#show seen/2.\n")
    edited = batch_program([rule_file(one)], {("thing", 1)})[0]
    assert edited is not None and "see" in "\n".join(str(s) for s in edited.statements)
    # a module the transform does not model: no program, and why
    bad = tmp_path / "bad.lp"
    bad.write_text("#external e(1).\n")
    assert batch_program([rule_file(bad)], set()) == (None, "a External statement")


def test_a_prepared_follower_has_made_the_batch_program_before_any_run():
    m = hook()
    follower = AspFollower(cache=False, without=list(STRICT))
    follower.prepare([m])
    planner = follower.planner(m)
    assert planner._batcher is not None and planner._batcher.usable
    # a second planner of the same modules (a forked worker's) reuses it
    other = Planner(m, files=planner.files)
    assert other.batcher().program is planner._batcher.program


def test_follow_many_gives_the_outcomes_of_follow():
    m = hook()
    follower = AspFollower(cache=False, without=list(STRICT))

    class _Ins:  # what instruction_text reads
        def __init__(self, text):
            self.text, self.sentences = text, [text]

    tasks = [
        Task(instruction=_Ins(s), map=m, start=pose) for s in SENTENCES[:6] for pose in POSES[:3]
    ]
    one_by_one = [follower.follow(t) for t in tasks]
    together = follower.follow_many(tasks)
    assert sum("batch" in o.details for o in together) > len(tasks) // 2
    for a, b in zip(one_by_one, together):
        assert (a.final, a.actions, a.error) == (b.final, b.actions, b.error)


def test_a_tied_text_goes_back_alone_and_its_untied_headings_stay_in_the_batch(on_hook):
    # alone, the planner takes the canonical one of a text's optimal plans, whatever its
    # grounding solved before: so only the tied runs go back, and each untied heading
    # from the same place keeps the batch's plan, which is its plan alone
    batcher = Batcher(on_hook)
    batcher.warned = True
    checked = 0
    for sentence in SENTENCES:
        symbols = tuple(F_.symbols(F_.as_facts(parse_text(sentence))))
        family = [(symbols, Pose(C, h)) for h in (0, 90, 180, 270)]
        counts = [_optimal_plans(on_hook, s, p) for s, p in family]
        if max(counts) > 1 and min(counts) == 1:
            plans = batcher.solve(family + [(symbols, Pose(A, 90))], time.perf_counter() + 60).plans
            for (_s, pose), n, plan in zip(family, counts, plans):
                if n > 1:
                    assert plan is None
                else:
                    assert plan is not None and plan.optimal_plans == 1
                    alone = Planner(hook(), without=STRICT).solve(parse_text(sentence), pose)
                    assert plan_key(plan) == plan_key(alone)
            checked += 1
    assert checked, "no sentence here has a tied and an untied heading at C"


def test_an_evaluation_gives_the_same_items_batched_and_alone(corpus_dir, maps_dir, monkeypatch):
    # the first 60 Grid sentences: several start headings each, and ties among them
    from marco_asp.experiments.evaluation import evaluate_files

    monkeypatch.setenv("MARCO_ASP_CACHE", "off")
    files = [corpus_dir / "sail" / "SingleSentence.grid.xml"]
    reports = {}
    for batch in (True, False):
        report = evaluate_files(
            files,
            maps_dir,
            follower="asp",
            config={"batch": batch},
            jobs=1,
            limit=60,
            progress=False,
        )
        reports[batch] = [
            (it["id"], r["start"], r["final"], r["actions"], r["error"])
            for it in report["items"]
            for r in it["runs"]
        ]
        batched = sum("batch" in r["details"] for it in report["items"] for r in it["runs"])
        assert (batched > 0) == batch
        assert tied_runs(report["items"]) > 0, "the sample must have ties to test anything"
    assert reports[True] == reports[False]
