"""The failure report: failure kinds from run data, the HTML page, bad input."""

from __future__ import annotations

import json
import re

import pytest

from marco_asp.cli import main
from marco_asp.experiments import report as rp


def _act(action, x, y, h, implicit=None, sentence=None):
    return {"action": action, "from": [x, y, h], "implicit": implicit, "sentence": sentence}


def _run(
    final, actions=(), success=False, error=None, start=(0, 0, 90), error_kind=None, **details
):
    if error and error_kind is None:
        error_kind = "no_plan" if error.startswith("no plan") else "crash"
    return {
        "start": list(start),
        "final": list(final),
        "success": success,
        "declared": False,
        "error": error,
        "error_kind": error_kind,
        "actions": list(actions),
        "details": details,
        "ms": 1.0,
    }


def test_outcome_kinds():
    para = {"task": "paragraph", "target": [2, 0], "start": [0, 0, -1]}
    single = {"task": "single", "target": [1, 0, 90], "start": [0, 0, 90]}
    moved = [_act("forward", 0, 0, 90)]
    assert rp.failure_kinds(para, _run([0, 0, 90], error="no plan: unsatisfiable")) == ["no plan"]
    assert rp.failure_kinds(
        para, _run([0, 0, 90], error="travel into a wall at (0, 0, 0)", error_kind="illegal")
    ) == ["illegal move"]
    # the kind is the run's data, not its words
    assert rp.failure_kinds(
        para, _run([0, 0, 90], error="no plan, says the text", error_kind="crash")
    ) == ["error"]
    assert rp.failure_kinds(para, _run([0, 0, 90], error="KeyError: 'x'")) == ["error"]
    assert rp.failure_kinds(single, _run([1, 0, 0], moved + [_act("left", 1, 0, 90)])) == [
        "right place, wrong heading"
    ]
    assert rp.failure_kinds(para, _run([0, 0, 0], [_act("left", 0, 0, 90)])) == ["stayed"]
    # went 0,0 -> 1,0 -> 2,0 (the target) -> 3,0
    through = [_act("forward", 0, 0, 90), _act("forward", 1, 0, 90), _act("forward", 2, 0, 90)]
    assert rp.failure_kinds(para, _run([3, 0, 90], through)) == ["passed the target"]
    assert rp.failure_kinds(para, _run([1, 0, 90], moved)) == ["wrong place"]


def test_symptom_kinds_follow_the_outcome():
    para = {"task": "paragraph", "target": [2, 0]}
    kinds = rp.failure_kinds(
        para,
        _run([1, 0, 90], [_act("forward", 0, 0, 90)], skipped=["sentence 2"], unmet=["view(lamp)"]),
    )
    assert kinds == ["wrong place", "skipped step", "unmet condition"]


def _report():
    items = [
        {
            "id": "A<1>",
            "task": "paragraph",
            "map": "grid",
            "director": "EDA",
            "file": "x",
            "text": "go to the <lamp> & stop",
            "rating": 4.0,
            "human_success": 1.0,
            "start": [0, 11, -1],
            "target": [0, 9],
            "success": 0.5,
            "gold_path": [[0, 11, -1], [0, 11, 0], [0, 10, 0], [0, 9, 0]],
            "runs": [
                _run(
                    [0, 9, 0],
                    [_act("forward", 0, 11, 0), _act("forward", 0, 10, 0)],
                    success=True,
                    start=(0, 11, 0),
                ),
                _run(
                    [0, 11, 90],
                    [_act("right", 0, 11, 0, implicit="infer_turn", sentence=0)],
                    start=(0, 11, 0),
                    facts="verb(1,go).\ngoal(1,lamp).",
                    plan=["turn(1,right) % implicit: infer_turn"],
                ),
            ],
        },
        {
            "id": "B",
            "task": "paragraph",
            "map": "l",
            "director": "KXP",
            "file": "x",
            "text": "walk",
            "rating": None,
            "human_success": None,
            "start": [24, 21, -1],
            "target": [21, 23],
            "success": 0.0,
            "gold_path": [],
            "runs": [_run([24, 21, 0], error="no plan: <unsat>", start=(24, 21, 0))],
        },
        {
            "id": "C",
            "task": "paragraph",
            "map": "l",
            "director": "KXP",
            "file": "x",
            "text": "fine",
            "start": [24, 21, -1],
            "target": [24, 21],
            "success": 1.0,
            "runs": [_run([24, 21, 0], success=True, start=(24, 21, 0))],
        },
    ]
    return {"follower": "asp", "options": {"variant": "full"}, "files": ["x"], "items": items}


def test_failures_and_counts():
    failed = rp.failures(_report())
    assert [it["id"] for it, _ in failed] == ["A<1>", "B"]
    assert [len(fr) for _, fr in failed] == [1, 1]
    assert rp.kind_counts(failed) == [("no plan", 1, 1), ("stayed", 1, 1)]


def test_page_lists_failures_escaped_with_filters_and_maps(tmp_path, maps_dir):
    path = tmp_path / "run.json"
    path.write_text(json.dumps(_report()))
    out = rp.write_report(path, tmp_path / "rep", maps_dir)
    page = out.read_text()
    assert out == tmp_path / "rep" / "index.html"
    # escaped: no raw markup from the data reaches the page
    assert "go to the &lt;lamp&gt; &amp; stop" in page and "<lamp>" not in page
    assert "A&lt;1&gt;" in page and "no plan: &lt;unsat&gt;" in page
    # filters with the directors, maps and kinds that occur
    for ident in ("f-director", "f-map", "f-kind"):
        assert f'id="{ident}"' in page
    assert '<option value="KXP">' in page and '<option value="l">' in page
    assert 'data-kinds="stayed"' in page and 'data-kinds="no plan"' in page
    # facts, the plan and the implicit action are shown
    assert "goal(1,lamp)." in page and "implicit: infer_turn" in page
    assert 'class="implicit"' in page
    # one map per failed instruction, gold and follower traces drawn, self-contained
    assert page.count("<svg") == 2 and "<?xml" not in page
    assert "gold path" in page and "follower from 0" in page
    assert not re.search(r'(src|href)="https?://', page)
    # the passing instruction is not listed
    assert 'data-map="l" data-kinds=""' not in page and "<h3>C</h3>" not in page
    assert "2 failed runs of 4, in 2 of 3 instructions" in page


def test_picture_limit(tmp_path, maps_dir):
    page = rp.build_html(_report(), maps_dir, max_pictures=1)
    assert page.count("<svg") == 1 and "picture limit" in page


def test_command_on_a_real_evaluation_run(tmp_path, corpus_dir, maps_dir, capsys):
    run_json = tmp_path / "stay.json"
    oracle = corpus_dir / "oracle" / "dev-fold2.ccgsettrc"
    assert (
        main(
            [
                "evaluate",
                str(oracle),
                "--maps",
                str(maps_dir),
                "--follower",
                "stay",
                "--limit",
                "6",
                "--jobs",
                "1",
                "--json",
                str(run_json),
            ]
        )
        == 0
    )
    assert main(["report", str(run_json), "-o", str(tmp_path / "out")]) == 0
    page = (tmp_path / "out" / "index.html").read_text()
    data = json.loads(run_json.read_text())
    n_failed = sum(1 for it in data["items"] for r in it["runs"] if not r["success"])
    assert n_failed > 0
    assert f"{n_failed} failed runs of" in page
    # the stay follower never moves: every failure is of that kind
    assert re.search(rf'<a data-kind="stayed">stayed</a></td><td class="num">{n_failed}<', page)
    capsys.readouterr()


@pytest.mark.parametrize(
    "content, message",
    [
        (None, "cannot read"),
        ("{not json", "not JSON"),
        ('{"follower": "asp"}', "not an evaluation report"),
        ('{"items": [{"id": "x", "map": "grid"}]}', "items[0]: missing 'runs'"),
        (
            '{"items": [{"id": "x", "map": "grid", "runs": [{"success": false, "final": [1, 2]}]}]}',
            "runs[0].final",
        ),
    ],
)
def test_bad_input_is_one_line_and_writes_nothing(tmp_path, content, message, capsys):
    path = tmp_path / "run.json"
    if content is not None:
        path.write_text(content)
    assert main(["report", str(path), "-o", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert message in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "out").exists()


def test_unknown_map_and_bad_maps_dir(tmp_path, maps_dir, capsys):
    data = _report()
    data["items"][0]["map"] = "jelly"
    path = tmp_path / "run.json"
    path.write_text(json.dumps(data))
    assert main(["report", str(path), "-o", str(tmp_path / "o"), "--maps", str(maps_dir)]) == 2
    assert "no map named 'jelly'" in capsys.readouterr().err
    assert main(["report", str(path), "-o", str(tmp_path / "o"), "--maps", "/no/such"]) == 2
    assert "--maps /no/such: no such folder" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()


def test_first_move_off_the_gold_route():
    item = {"gold_path": [[0, 0, 90], [1, 0, 90], [1, 0, 180], [1, 1, 180]]}
    on = _run(
        [1, 1, 180],
        [
            _act("forward", 0, 0, 90, sentence=1),
            _act("right", 1, 0, 90),
            _act("forward", 1, 0, 180, sentence=2),
        ],
    )
    assert rp.off_route_sentence(item, on) is None
    off = _run(
        [2, 0, 90], [_act("forward", 0, 0, 90, sentence=1), _act("forward", 1, 0, 90, sentence=2)]
    )
    assert rp.off_route_sentence(item, off) == (2, [1, 0])
    assert rp.off_route_sentence({"gold_path": []}, off) is None


def _four_headings_item(plans):
    """A paragraph run from the four start headings at (0, 11); ``plans`` per heading."""
    runs = []
    for h, plan in zip((0, 90, 180, 270), plans):
        actions = ([_act("left", 0, 11, h, implicit="implicit_turn")] if h != 0 else []) + [
            _act("forward", 0, 11, 0),
            _act("forward", 0, 10, 0),
        ]
        runs.append(
            _run(
                [0, 9, 0],
                actions,
                start=(0, 11, h),
                plan=plan,
                unmet=["s(2,1,1):path"],
                skipped=["s(3,1,1)"],
                warnings=["sentence 3: dropped 'by the sofa'"],
            )
        )
    return {
        "id": "P",
        "task": "paragraph",
        "map": "grid",
        "director": "EDA",
        "file": "x",
        "text": "go on. then go on.",
        "start": [0, 11, -1],
        "target": [0, 8],
        "success": 0.0,
        "gold_path": [[0, 11, 0], [0, 10, 0], [0, 9, 0], [0, 8, 0]],
        "runs": runs,
    }


def _plan_from(h):
    turn = [] if h == 0 else [f"  [implicit_turn] (0, 11, {h}) -> (0, 11, 0)"]
    return ["sentence 1 (reading 1): go on"] + turn + ["  travel: (0, 11, 0) -> (0, 9, 0)"]


def test_the_start_headings_of_one_instruction_share_a_block(maps_dir):
    item = _four_headings_item([_plan_from(h) for h in (0, 90, 180, 270)])
    page = rp.build_html({"follower": "asp", "files": [], "items": [item]}, maps_dir)
    # the four runs differ only by the turn away from the start heading: one block
    assert page.count('<div class="run">') == 1
    assert "start headings 0, 90, 180, 270 at (0, 11)" in page
    # conditions and steps in words, warnings once
    assert "sentence 2, step 1: the hall it travels" in page and "s(2,1,1):path" not in page
    assert "<li>sentence 3, step 1</li>" in page
    assert page.count("dropped &#x27;by the sofa&#x27;") == 1
    # one start ring with an arrow per heading, the target marked
    assert page.count('class="start-heading"') == 4 and page.count('<g class="start">') == 1
    assert '<g class="target">' in page


def test_a_heading_whose_plan_differs_shows_only_the_difference(maps_dir):
    plans = [_plan_from(h) for h in (0, 90, 180)] + [
        ["sentence 1 (reading 1): go on", "  travel: (0, 11, 270) -> (0, 10, 270)  (relaxed)"]
    ]
    item = _four_headings_item(plans)
    page = rp.build_html({"follower": "asp", "files": [], "items": [item]}, maps_dir)
    assert page.count('<div class="run">') == 2
    assert "plan, where it differs from the first block" in page
    # the differing block lists the changed lines, not the common first line again
    second = page.split("plan, where it differs from the first block", 1)[1]
    second = second.split('<div class="run">')[0]
    assert "(relaxed)" in second and "sentence 1 (reading 1)" not in second


def test_plan_text_wraps():
    assert "white-space:pre-wrap" in rp.CSS


def test_report_and_compare_html_of_a_run_made_in_another_folder(tmp_path, monkeypatch, capsys):
    """An evaluation run from its corpus folder with relative paths is read from another
    folder: its JSON records the corpus files and the maps folder absolute (report and
    compare --html said "no maps folder found", or took another corpus's map)."""
    from tiny_corpus import write_corpus

    made = write_corpus(tmp_path / "made", ("tiny",))
    monkeypatch.chdir(made)
    for follower in ("stay", "gold"):
        args = ["sail/SingleSentence.tiny.xml", "--maps", "sail/maps", "--jobs", "1"]
        assert main(["evaluate", *args, "--follower", follower, "--json", f"{follower}.json"]) == 0
    data = json.loads((made / "stay.json").read_text())
    assert data["files"] == [str(made / "sail" / "SingleSentence.tiny.xml")]
    assert data["maps"] == str(made / "sail" / "maps")
    assert all(it["file"] == data["files"][0] for it in data["items"])
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    monkeypatch.chdir(elsewhere)
    capsys.readouterr()
    assert main(["report", str(made / "stay.json"), "-o", "page"]) == 0, capsys.readouterr().err
    # the stay follower fails every sentence: each is drawn on the tiny map
    assert "<svg" in (elsewhere / "page" / "index.html").read_text()
    rc = main(["compare", str(made / "stay.json"), str(made / "gold.json"), "--html", "cmp"])
    assert rc == 0, capsys.readouterr().err
    assert "<svg" in (elsewhere / "cmp" / "index.html").read_text()
