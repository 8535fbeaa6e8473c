"""Paraphrase families (tests/families/): every member of a family ends where the family
says, on its small drawn map and on its development map.

On the drawn maps seats are read strictly (asp_facts.STRICT: the comb's chair and sofa are
two landmarks there); on the development maps the full variant is used, as by evaluate.
"""

from __future__ import annotations

import pytest

from asp_facts import STRICT
from families import ALL, Where
from families.maps import DRAWN
from marco_asp.language import parse_text
from marco_asp.solving.planner import Planner
from marco_asp.world.maps import find_map
from marco_asp.world.simulator import Pose

CASES = [
    pytest.param(family.name, where, text, id=f"{family.name}|{where.map}|{text}")
    for family in ALL
    for where in (family.drawn, family.development)
    for text in where.members
]


@pytest.fixture(scope="module")
def planners(request):
    made: dict[str, Planner] = {}

    def planner(name: str) -> Planner:
        if name not in made:
            if name in DRAWN:
                made[name] = Planner(DRAWN[name](), without=STRICT)
            else:
                maps_dir = request.getfixturevalue("maps_dir")
                made[name] = Planner(find_map(name, maps_dir))
        return made[name]

    return planner


def test_every_family_has_five_members_on_both_maps():
    assert len({f.name for f in ALL}) == len(ALL)
    for family in ALL:
        assert family.drawn.map in DRAWN, family.name
        assert family.development.map in ("grid", "l"), family.name
        for where in (family.drawn, family.development):
            assert len(set(where.members)) >= 5, family.name


@pytest.mark.parametrize(("family", "where", "text"), CASES)
def test_a_member_ends_where_its_family_does(planners, family: str, where: Where, text: str):
    x, y, h = where.start
    plan = planners(where.map).solve(parse_text(text), Pose((x, y), h))
    assert plan.ok, f"{text!r}: {plan.reason}"
    final = (plan.final.place[0], plan.final.place[1], plan.final.heading)
    assert final[: len(where.end)] == tuple(where.end), f"{text!r} on {where.map}: {final}"


def test_docs_families_md_is_written_from_the_suite():
    import subprocess
    import sys
    from pathlib import Path

    script = Path(__file__).resolve().parents[1] / "scripts" / "families_table.py"
    done = subprocess.run([sys.executable, str(script), "--check"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
