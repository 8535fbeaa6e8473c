"""The new module of docs/facts.md ("A new module, start to end") plugs in as the page
says: its files are taken from the page itself, its header says exactly what it reads
and defines, and on a drawn map it changes the plan as described.

The map, a hall with a lamp at its west end:

    (0,0) lamp --blue-- (1,0) --blue-- (2,0)

"you should see the lamp" at (2,0) facing 270 holds (the lamp is down the hall ahead);
facing 90 (a wall) it holds only after a look round.
"""

from __future__ import annotations

import re

import pytest

from asp_facts import STRICT, one_step
from asp_maps import make_map
from marco_asp import PROJECT_ROOT
from marco_asp.replay.executor import execute
from marco_asp.solving.planner import Planner
from marco_asp.world.simulator import Pose
from test_schema import header, interface

DOC = PROJECT_ROOT / "docs" / "facts.md"

#: "you should see the lamp"
SEE_THE_LAMP = one_step("verify", "expect(K,v(1,1,1)).", {1: "sees(V,obj(lamp),front)."})


def _example_files() -> tuple[str, str]:
    """The module and the variants.yaml of the page's worked example."""
    text = DOC.read_text(encoding="utf-8")
    part = text[text.index("### A new module, start to end") :]
    blocks = re.findall(r"```\n(.*?)```", part, re.DOTALL)
    return blocks[0], blocks[1]


@pytest.fixture
def rules(tmp_path):
    module, variants = _example_files()
    (tmp_path / "look_round.lp").write_text(module, encoding="utf-8")
    (tmp_path / "variants.yaml").write_text(variants, encoding="utf-8")
    return tmp_path


def _hall():
    return make_map(
        "lamp hall",
        {(0, 0): "lamp", (1, 0): None, (2, 0): None},
        [((0, 0), (1, 0), "blue", None), ((1, 0), (2, 0), "blue", None)],
    )


def test_the_example_module_header_says_what_it_reads_and_defines(rules):
    path = rules / "look_round.lp"
    want, said = interface(path, read_elsewhere=set()), header(path)
    for section in ("Reads", "Defines", "Helpers"):
        assert said[section] == want[section], section


def test_without_the_module_a_verify_facing_away_is_unmet():
    plan = Planner(_hall(), without=STRICT).solve(SEE_THE_LAMP, Pose((2, 0), 90))
    assert plan.steps[0].unmet == ["expect"] and plan.steps[0].inferred is None


def test_with_the_module_the_follower_looks_round_and_the_replay_agrees(rules):
    m = _hall()
    plan = Planner(m, without=STRICT, rules_dir=rules).solve(SEE_THE_LAMP, Pose((2, 0), 90))
    st = plan.steps[0]
    assert st.inferred == "look_round" and st.unmet == [] and st.mid == Pose((2, 0), 270)
    ex = execute(m, plan, Pose((2, 0), 90), SEE_THE_LAMP)
    assert ex.error is None
    assert [a["implicit"] for a in ex.actions if a["action"] in ("left", "right")] == [
        "look_round",
        "look_round",
    ]


def test_with_the_module_no_look_round_where_the_check_already_holds(rules):
    plan = Planner(_hall(), without=STRICT, rules_dir=rules).solve(SEE_THE_LAMP, Pose((2, 0), 270))
    assert plan.steps[0].inferred is None and plan.steps[0].unmet == []
