"""marco_asp/solving/canonical.py: among equally good plans, the planner follows the first in an
order that depends only on the plans, never on the ground program.

The maps (tests/asp_maps.py):

HALL, one straight blue hall with a lamp at each end:

       x=0      x=1      x=2      x=3      x=4      x=5
y=0    L ------ o ------ o ------ o ------ o ------ L

HOOK:

       x=0              x=1              x=2              x=3
y=0    A --------------- B --------------- C --------------- D
       |   blue, fish     (lamp) blue,      |     brick        (chair)
       | wood                   tower      | grass, butterfly
y=1    E                                    F (sofa)
"""

from __future__ import annotations

from pathlib import Path

import pytest
from clingo import ast

from asp_facts import STRICT
from asp_maps import A, B, C, E, F, hall, hook
from marco_asp.language import parse_text
from marco_asp.solving.canonical import move_key, walk_key
from marco_asp.solving.planner import Planner
from marco_asp.solving.rules import module_files
from marco_asp.world.maps import HEADINGS
from marco_asp.world.simulator import Pose
from run_items import plan_key

#: invented sentences, several of which have equally good plans on HOOK
SENTENCES = [
    "go forward one segment",
    "walk to the lamp",
    "go down the blue hall",
    "go to the end of the hall",
    "walk to the intersection",
    "go down the hall",
    "face the blue hall",
    "walk forward",
    "go to a dead end",
    "turn left",
    "take the wood hall",
    "stop at the sofa",
]
POSES = [Pose(place, h) for place in (A, B, C, E, F) for h in HEADINGS]


def test_the_least_change_of_course_comes_first():
    here = Pose((2, 2), 90)  # facing east (x+1)
    stay, turn_right, turn_left, turn_round = (here.turned(d) for d in (0, 90, -90, 180))
    assert (
        move_key(here, stay)
        < move_key(here, turn_right)
        < move_key(here, turn_left)
        < move_key(here, turn_round)
    )
    ahead1, ahead2 = Pose((3, 2), 90), Pose((4, 2), 90)
    right, left, back = Pose((2, 3), 180), Pose((2, 1), 0), Pose((1, 2), 270)
    assert (
        move_key(here, stay)
        < move_key(here, ahead1)
        < move_key(here, ahead2)
        < move_key(here, right)
        < move_key(here, left)
        < move_key(here, back)
    )


def test_a_walk_is_seen_move_by_move_from_where_the_follower_stands():
    # the same turn right is the same key whatever the absolute heading
    for h in HEADINGS:
        start = Pose((0, 0), h)
        assert walk_key(start, [start.turned(90)]) == walk_key(Pose((5, 5), 0), [Pose((5, 5), 90)])
    # different walks from one start never share a key
    start = Pose((1, 1), 0)
    walks = [
        [Pose((1, 1), h), Pose(p, h)] for h in HEADINGS for p in ((1, 0), (2, 1), (1, 2), (0, 1))
    ]
    assert len({walk_key(start, w) for w in walks}) == len(walks)


def test_facing_a_wall_with_two_equal_ways_the_follower_turns_right():
    # HALL from (2,0) facing 0 (a wall): one segment east or one west cost the same
    planner = Planner(hall(), without=STRICT)
    plan = planner.solve(parse_text("go forward one segment"), Pose((2, 0), 0))
    assert plan.status == "optimal" and plan.optimal_plans == 2 and plan.ties_complete
    assert plan.final == Pose((3, 0), 90)  # turned right, then ahead
    plan = planner.solve(parse_text("go forward one segment"), Pose((2, 0), 180))
    assert plan.optimal_plans == 2 and plan.final == Pose((1, 0), 270)  # right again


def test_an_untied_plan_says_it_is_the_only_optimal_one(on_hook):
    plan = on_hook.solve(parse_text("turn left"), Pose(B, 90))
    assert plan.optimal_plans == 1 and plan.final == Pose(B, 0)


@pytest.fixture(scope="module")
def tied_cases(on_hook):
    cases = []
    for sentence in SENTENCES:
        for pose in POSES:
            plan = on_hook.solve(parse_text(sentence), pose)
            cases.append((sentence, pose, plan_key(plan), plan.optimal_plans))
    assert sum(n > 1 for *_, n in cases) >= 10, "want a sample with ties"
    return cases


def test_the_plan_does_not_depend_on_what_the_grounding_solved_before(tied_cases):
    # one planner solving the headings in reverse order, against a fresh planner each
    backwards = Planner(hook(), without=STRICT)
    for sentence, pose, key, _n in reversed(tied_cases):
        assert plan_key(backwards.solve(parse_text(sentence), pose)) == key, (sentence, pose)
    for sentence, pose, key, n in tied_cases:
        if n > 1:
            fresh = Planner(hook(), without=STRICT)
            assert plan_key(fresh.solve(parse_text(sentence), pose)) == key, (sentence, pose)


def reversed_rules(folder: Path) -> Path:
    """Every dynamic rule module of the full variant written to ``folder`` with its
    statements in reverse order: the same program, another ground numbering."""
    folder.mkdir(parents=True, exist_ok=True)
    for path in module_files("full"):
        if path.stem in ("world", "perception"):
            continue
        statements: list = []
        ast.parse_files([str(path)], statements.append)
        body = [str(s) for s in statements if s.ast_type != ast.ASTType.Program]
        (folder / path.name).write_text("\n".join(reversed(body)) + "\n", encoding="utf-8")
    return folder


def test_an_equivalent_rule_file_gives_the_same_plans(tied_cases, tmp_path):
    # (on these small programs clingo happens to meet the same first optimum either
    # way; tests/test_determinism.py shows the corpus sample where it does not)
    planner = Planner(hook(), without=STRICT, rules_dir=reversed_rules(tmp_path / "rules"))
    for sentence, pose, key, _n in tied_cases:
        assert plan_key(planner.solve(parse_text(sentence), pose)) == key, (sentence, pose)


def test_stepwise_and_windowed_chains_take_the_canonical_plan_of_each_part():
    # HALL from (2,0) facing a wall: the first sentence has two equal ways, the rest one
    text = "Go forward one segment. Turn around. Go forward one segment."
    for mode in ("joint", "stepwise"):
        plan = Planner(hall(), without=STRICT).solve(parse_text(text), Pose((2, 0), 0), mode)
        assert plan.optimal_plans == 2 and plan.ties_complete, mode
        assert [str(st.end) for st in plan.steps] == ["(3, 0, 90)", "(3, 0, 270)", "(2, 0, 270)"]
    # 20 sentences: beyond the joint bound, so solved in windows
    long_text = " ".join(["Go forward one segment. Turn around."] * 10)
    warmed = Planner(hall(), without=STRICT)
    warmed.solve(parse_text(long_text), Pose((2, 0), 180))  # another solve first
    plans = [
        p.solve(parse_text(long_text), Pose((2, 0), 0))
        for p in (Planner(hall(), without=STRICT), warmed)
    ]
    assert plans[0].optimal_plans >= 2 and plan_key(plans[0]) == plan_key(plans[1])
    assert plans[0].steps[0].end == Pose((3, 0), 90)
