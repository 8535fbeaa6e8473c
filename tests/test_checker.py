"""marco_asp/replay/checker.py: the simulator's perception, fed to views.lp, judges every view
description exactly as the planner's own perception (asp/perception.lp) does.

Two independent derivations of what the follower sees -- Python (simulator.view) and
ASP (perception.lp over map facts) -- must agree on every pose of both corpus maps.
"""

from __future__ import annotations

import itertools

import clingo
import pytest

from marco_asp import ASP_DIR
from marco_asp.replay.checker import views_holding
from marco_asp.solving.facts import ViewId, facts_text, map_facts
from marco_asp.world.simulator import Pose

WHATS = [
    "obj(chair)",
    "obj(barstool)",
    "obj(lamp)",
    "floor(blue)",
    "floor(brick)",
    "floor(concrete)",
    "pic(fish)",
    "pic(tower)",
    "path",
    "wall",
    "intersection",
    "corner",
    "deadend",
    "tee",
    "end",
    "middle",
    "long",
    "short",
    "between(obj(lamp),obj(chair))",
    "between(intersection,intersection)",
    "between(obj(sofa),end)",
    "region(floor(blue))",
    "region(floor(brick))",
    "region(pic(fish))",
    "region(pic(butterfly))",
    "region(obj(lamp))",
    "region(obj(easel))",
    "region_end(floor(blue))",
    "region_end(pic(tower))",
    "region_middle(floor(brick))",
    "region_middle(pic(fish))",
    "obj(thing)",
    "between(obj(thing),obj(thing))",
]
WHERES = ["here", "front", "left", "right", "back", "side", "ahead", "any"]
VIEWS = {
    f"v(1,1,{i})": f"sees(v(1,1,{i}),{what},{where})."
    for i, (what, where) in enumerate(itertools.product(WHATS, WHERES), 1)
}
VIEW_FACTS = "\n".join(f"view({v}). {fact}" for v, fact in VIEWS.items())


def planner_holds(m, view_modules) -> dict[tuple, set[str]]:
    ctl = clingo.Control(["-Wnone"])
    ctl.add("base", [], facts_text(map_facts(m)) + VIEW_FACTS)
    for name in ("world", "perception") + view_modules:
        ctl.load(str(ASP_DIR / f"{name}.lp"))
    ctl.ground([("base", [])])
    out: dict[tuple, set[str]] = {}
    with ctl.solve(yield_=True) as handle:
        for model in handle:
            for s in model.symbols(atoms=True):
                if s.name == "holds":
                    v, p, h = s.arguments
                    key = ((p.arguments[0].number, p.arguments[1].number), h.number)
                    out.setdefault(key, set()).add(str(v))
    return out


@pytest.mark.parametrize(
    "view_modules",
    [("views",), ("views", "shapes", "fuzzy"), ("views", "shapes", "fuzzy", "regions", "generic")],
)
@pytest.mark.parametrize("which", ["grid_map", "l_map"])
def test_simulator_and_planner_perception_agree_on_every_pose(which, view_modules, request):
    m = request.getfixturevalue(which)
    expected = planner_holds(m, view_modules)
    files = [ASP_DIR / f"{name}.lp" for name in view_modules]
    for place in m.places:
        for h in (0, 90, 180, 270):
            held = views_holding(m, Pose(place, h), VIEW_FACTS, files)
            assert {str(v) for v in held} == expected.get((place, h), set()), (place, h)


def test_a_view_that_fails_is_reported_as_failing(grid_map):
    # (3,5) facing 180 looks down the yellow hall: yellow ahead, no blue in front
    facts = "view(v(1,1,1)). sees(v(1,1,1),floor(yellow),front). view(v(1,1,2)). sees(v(1,1,2),floor(blue),front)."
    assert views_holding(grid_map, Pose((3, 5), 180), facts) == {ViewId(1, 1, 1)}


def test_a_view_judged_once_is_not_grounded_again(grid_map, monkeypatch, tmp_path):
    # the same description under another name at the same pose reuses the verdict, and
    # so does another heading at the same place (one grounding judges every heading
    # there); another description or edited view rules are grounded afresh
    from marco_asp.replay import checker

    grounded = []
    real = checker._ground_holding

    def spy(perceived, place, view_facts, rules):
        grounded.append((place, len(view_facts)))
        return real(perceived, place, view_facts, rules)

    monkeypatch.setattr(checker, "_ground_holding", spy)
    monkeypatch.setattr(checker, "_VERDICTS", checker.LRU(8))
    yellow = "view(v({n},1,1)). sees(v({n},1,1),floor(yellow),front)."
    blue = "view(v(3,1,2)). sees(v(3,1,2),floor(blue),front)."
    pose = Pose((3, 5), 180)
    assert views_holding(grid_map, pose, yellow.format(n=1)) == {ViewId(1, 1, 1)}
    assert views_holding(grid_map, pose, yellow.format(n=2)) == {ViewId(2, 1, 1)}
    assert len(grounded) == 1
    # only the description not judged yet is grounded
    assert views_holding(grid_map, pose, yellow.format(n=3) + blue) == {ViewId(3, 1, 1)}
    assert grounded[-1] == (pose.place, 2)
    # facing the other way down the same hall: judged by the same grounding, and as a
    # grounding for that heading alone judges it
    assert views_holding(grid_map, Pose((3, 5), 0), yellow.format(n=1)) == set()
    assert len(grounded) == 2
    monkeypatch.setattr(checker, "_VERDICTS", checker.LRU(8))
    assert views_holding(grid_map, Pose((3, 5), 0), yellow.format(n=1)) == set()
    assert len(grounded) == 3
    # an edited views.lp is new rule content: judged again, by its own rules
    for name in ("defined", "shapes"):
        (tmp_path / f"{name}.lp").write_text((ASP_DIR / f"{name}.lp").read_text())
    views = (ASP_DIR / "views.lp").read_text()
    (tmp_path / "views.lp").write_text(views + "\nholds(V,P,H) :- view(V), pose(P,H).\n")
    files = [tmp_path / f"{name}.lp" for name in ("defined", "views", "shapes")]
    assert views_holding(grid_map, Pose((3, 5), 0), yellow.format(n=1), files) == {ViewId(1, 1, 1)}
    assert len(grounded) == 4
