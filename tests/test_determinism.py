"""One plan per instruction, whatever runs it: every way of running an evaluation gives
identical items on a corpus sample that has ties (runs with several equally good
plans), because the planner takes the canonical one of them (marco_asp/solving/canonical.py).

Each comparison is against one reference evaluation, one process, cache off, of the
first Grid paragraphs.  The reformulation test has a twin without the canonical choice,
which shows that the sample's ties would otherwise fall differently.
"""

from __future__ import annotations

import pytest

from marco_asp.experiments.evaluation import evaluate_files
from marco_asp.followers.asp import instruction_text
from marco_asp.language import parse_text
from marco_asp.solving import grounding as grounding_module
from marco_asp.solving.planner import Planner
from marco_asp.world.maps import HEADINGS
from marco_asp.world.simulator import Pose
from run_items import comparable, plan_key, tied_runs
from test_canonical import reversed_rules

#: the first Grid paragraphs: 160 runs, of which a few dozen are tied
LIMIT = 40
#: seconds per solve: ample, so that a loaded machine does not cut a search short (a plan
#: "best found in time" is not the canonical one, and this is not a test of the limit)
TIME_LIMIT = 120


@pytest.fixture(scope="module")
def paragraphs(corpus_dir):
    return [str(corpus_dir / "sail" / "Paragraph.grid.xml")]


def _items(paragraphs, maps_dir, limit=LIMIT, **how):
    options = {"time_limit": TIME_LIMIT, **how.pop("options", {"cache": False})}
    return evaluate_files(
        paragraphs,
        str(maps_dir),
        follower="asp",
        config=options,
        limit=limit,
        progress=False,
        **how,
    )["items"]


@pytest.fixture(scope="module")
def reference(paragraphs, maps_dir):
    items = _items(paragraphs, maps_dir, jobs=1)
    assert tied_runs(items) >= 10, "the sample must have ties to test anything"
    return comparable(items)


def test_one_and_two_worker_processes_give_the_same_items(reference, paragraphs, maps_dir):
    assert comparable(_items(paragraphs, maps_dir, jobs=2)) == reference


def test_a_local_dask_cluster_gives_the_items_of_the_local_pool(reference, paragraphs, maps_dir):
    pytest.importorskip("distributed")
    assert comparable(_items(paragraphs, maps_dir, cluster="local:2")) == reference


def test_a_warm_cache_gives_the_items_of_a_cold_one(
    reference, paragraphs, maps_dir, monkeypatch, tmp_path
):
    monkeypatch.setenv("MARCO_ASP_CACHE", str(tmp_path / "cache"))
    cold = _items(paragraphs, maps_dir, jobs=2, options={})
    warm = _items(paragraphs, maps_dir, jobs=1, options={})
    assert comparable(cold) == reference
    assert comparable(warm) == reference


def test_rule_files_written_in_another_order_give_the_same_items(
    reference, paragraphs, maps_dir, tmp_path
):
    rules = reversed_rules(tmp_path / "rules")
    items = _items(paragraphs, maps_dir, jobs=2, options={"cache": False, "rules": str(rules)})
    assert comparable(items) == reference


def test_without_the_canonical_choice_those_rule_files_would_follow_other_plans(
    corpus_dir, grid_map, tmp_path, monkeypatch
):
    # clingo's first optimal model instead of the canonical one: the same sample's ties
    # fall differently under the reordered rules (this is why the tests above can fail)
    monkeypatch.setattr(
        grounding_module,
        "CLINGO_ARGS",
        [a for a in grounding_module.CLINGO_ARGS if a != "--project=show"],
    )
    monkeypatch.setattr(
        grounding_module,
        "CLINGO_ARGS",
        [
            "--opt-mode=opt" if a.startswith("--opt-mode") else a
            for a in grounding_module.CLINGO_ARGS
        ],
    )
    from marco_asp.world.corpus import load_corpus

    plain = Planner(grid_map)
    reordered = Planner(grid_map, rules_dir=reversed_rules(tmp_path / "rules"))
    differ = 0
    # the whole sample: which of its ties fall differently depends on the rules (since
    # asp/routes.lp, the first ten paragraphs' all fall alike; paragraph 18's do not)
    for ins in load_corpus(corpus_dir / "sail" / "Paragraph.grid.xml")[:LIMIT]:
        facts = parse_text(instruction_text(ins))
        for h in HEADINGS:
            start = Pose(ins.start, h)
            differ += plan_key(plain.solve(facts, start)) != plan_key(reordered.solve(facts, start))
    assert differ > 0
