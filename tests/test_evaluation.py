"""The evaluation harness: scoring rules, gold replay over the dev corpus, reports, CLI."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from marco_asp.cli import main
from marco_asp.errors import MarcoError
from marco_asp.experiments.evaluation import evaluate_files
from marco_asp.experiments.protocol import rating_bin
from marco_asp.experiments.tables import summary_rows
from marco_asp.followers import registry
from marco_asp.followers.interface import Outcome, TaskFollower
from marco_asp.followers.registry import get_follower

# A single-sentence file on the Grid map: 1-1 starts with unknown heading and turns to
# 180; 1-2 starts known (180) and moves one segment on.  Place (3, 5) and its link
# south to (3, 6) are on map-grid.xml (Paragraph.grid.xml's first path uses them).
SINGLES = """<?xml version="1.0"?>
<examples>
  <example id="1-1" map="Grid"><instruction filename="Cleaned-WLH_Grid0_4_7_Dirs_1.txt">
    face the octagon carpet</instruction><path>[(3, 5, -1), (3, 5, 180)]</path></example>
  <example id="1-2" map="Grid"><instruction filename="Cleaned-WLH_Grid0_4_7_Dirs_1.txt">
    move one</instruction><path>[(3, 5, 180), (3, 6, 180)]</path></example>
  <example id="2-1" map="Grid"><instruction filename="Cleaned-KLS_Grid0_4_7_Dirs_1.txt">
    this is it</instruction><path>[(3, 5, -1)]</path></example>
</examples>
"""
PARAGRAPHS = """<?xml version="1.0"?>
<examples>
  <example end="(3, 5)" id="1" map="Grid" start="(3, 5)">
    <instruction filename="Cleaned-EDA_Grid0_4_4_Dirs_1.txt">stay here</instruction>
    <path>[(3, 5, -1)]</path></example>
  <example end="(3, 6)" id="2" map="Grid" start="(3, 5)">
    <instruction filename="Cleaned-EDA_Grid0_4_7_Dirs_1.txt">go south one</instruction>
    <path>[(3, 5, -1), (3, 5, 180), (3, 6, 180)]</path></example>
</examples>
"""


@pytest.fixture()
def small_files(tmp_path):
    s = tmp_path / "SingleSentence.tiny.xml"
    s.write_text(SINGLES)
    p = tmp_path / "Paragraph.tiny.xml"
    p.write_text(PARAGRAPHS)
    return s, p


def _items(report):
    return {it["id"]: it for it in report["items"]}


def test_rating_bin_edges():
    assert rating_bin(None) is None
    assert rating_bin(0.9) is None and rating_bin(6.01) is None
    assert rating_bin(1.0) == "1-2.5"  # the scale's floor
    assert rating_bin(2.5) == "1-2.5"
    assert rating_bin(2.5000001) == "2.5-3.5"
    assert rating_bin(3.5) == "2.5-3.5"
    assert rating_bin(3.51) == "3.5-5"
    assert rating_bin(5.0) == "3.5-5"
    assert rating_bin(5.01) == "5-6"
    assert rating_bin(6.0) == "5-6"


def test_unknown_heading_scores_mean_of_four(small_files, maps_dir):
    singles, paragraphs = small_files
    report = evaluate_files([singles, paragraphs], maps_dir, follower="stay", jobs=1)
    items = _items(report)
    # unknown start heading: four runs, stay ends facing 180 in exactly one of them
    assert [r["start"][2] for r in items["1-1"]["runs"]] == [0, 90, 180, 270]
    assert items["1-1"]["success"] == 0.25
    assert [r["success"] for r in items["1-1"]["runs"]] == [False, False, True, False]
    # known start heading: one run; staying does not reach (3, 6)
    assert len(items["1-2"]["runs"]) == 1 and items["1-2"]["success"] == 0.0
    # one-pose path with unknown heading: the gold pose is the run's own start pose
    assert items["2-1"]["success"] == 1.0 and items["2-1"]["target"] == [3, 5, -1]
    # paragraphs: always four runs, success by place only
    assert len(items["1"]["runs"]) == 4 and items["1"]["success"] == 1.0
    assert items["2"]["success"] == 0.0 and items["2"]["target"] == [3, 6]
    summary = {(r["task"], r["map"]): r for r in report["summary"]}
    assert summary[("single", "all")]["n"] == 3
    assert summary[("single", "all")]["success"] == pytest.approx((0.25 + 0 + 1) / 3)
    assert summary[("paragraph", "grid")]["success"] == 0.5


def test_gold_turns_from_any_start_heading(small_files, maps_dir):
    singles, paragraphs = small_files
    report = evaluate_files([singles, paragraphs], maps_dir, follower="gold", jobs=1)
    items = _items(report)
    assert all(it["success"] == 1.0 for it in items.values())
    runs = items["2"]["runs"]
    assert [[a["action"] for a in r["actions"]] for r in runs] == [
        ["right", "right", "forward"],
        ["right", "forward"],
        ["forward"],
        ["left", "forward"],
    ]
    assert runs[0]["actions"][0]["from"] == [3, 5, 0]


def test_gold_replay_is_legal_over_the_dev_corpus(corpus_dir, maps_dir):
    sail = corpus_dir / "sail"
    files = [
        sail / f
        for f in (
            "SingleSentence.grid.xml",
            "SingleSentence.l.xml",
            "Paragraph.grid.xml",
            "Paragraph.l.xml",
        )
    ]
    files += sorted((corpus_dir / "oracle").glob("*.ccgsettrc"))
    report = evaluate_files(files, maps_dir, follower="gold", jobs=2)
    singles = [it for it in report["items"] if it["task"] == "single"]
    assert len(singles) == 874 + 1070
    assert all(it["success"] == 1.0 and not any(r["error"] for r in it["runs"]) for it in singles)
    errors = {
        (it["file"], it["id"]) for it in report["items"] if any(r["error"] for r in it["runs"])
    }
    # the one known glitch: L path 807 moves north while its heading says east
    assert errors == {(str(sail / "Paragraph.l.xml"), "807")}
    for it in report["items"]:
        if it["task"] == "paragraph" and it["id"] != "807":
            # every other paragraph fails exactly when its gold path ends elsewhere
            ends_at_target = it["gold_path"][-1][:2] == it["target"]
            assert it["success"] == (1.0 if ends_at_target else 0.0), it["id"]
    failed = {}
    for it in report["items"]:
        if it["task"] == "paragraph" and it["success"] < 1:
            key = "oracle" if it["file"].endswith(".ccgsettrc") else it["map"]
            failed[key] = failed.get(key, 0) + 1
    # README: 4 Grid and 7 L paths end away from the destination (+ 807)
    assert failed["grid"] == 4 and failed["l"] == 7 + 1
    assert failed["oracle"] > 0


def test_report_keys(small_files, maps_dir):
    singles, paragraphs = small_files
    report = evaluate_files(
        [singles, paragraphs], maps_dir, follower="gold", config={"mode": "joint"}, jobs=1
    )
    assert list(report) == [
        "follower",
        "options",
        "files",
        "maps",
        "run",
        "summary",
        "by_director",
        "by_rating",
        "crashed",
        "timing",
        "items",
    ]
    assert report["follower"] == "gold" and report["options"] == {"mode": "joint"}
    assert report["files"] == [str(singles), str(paragraphs)]
    assert report["maps"] == str(maps_dir)
    assert set(report["timing"]) == {"wall_s", "single", "paragraph"}
    assert set(report["timing"]["single"]) == {"median_ms", "p95_ms", "n"}
    assert report["timing"]["single"]["n"] == 4 + 1 + 4
    item = report["items"][0]
    assert set(item) == {
        "id",
        "task",
        "map",
        "director",
        "file",
        "text",
        "rating",
        "human_success",
        "start",
        "target",
        "success",
        "gold_path",
        "runs",
    }
    assert item["start"] == [3, 5, -1] and item["gold_path"] == [[3, 5, -1], [3, 5, 180]]
    assert set(item["runs"][0]) == {
        "start",
        "final",
        "success",
        "declared",
        "error",
        "error_kind",
        "actions",
        "details",
        "ms",
    }
    assert set(item["runs"][0]["actions"][0]) == {"action", "from", "implicit", "sentence"}
    assert set(report["summary"][0]) == {"task", "map", "n", "success"}
    assert set(report["by_director"][0]) == {"task", "map", "director", "n", "success"}
    json.dumps(report)  # serialisable as it stands


def test_oracle_rating_rows(corpus_dir, maps_dir):
    report = evaluate_files(
        [corpus_dir / "oracle" / "dev-fold0.ccgsettrc"], maps_dir, follower="stay", jobs=1
    )
    rows = [r for r in report["by_rating"] if r["map"] == "all"]
    assert sum(r["n"] for r in rows) == 46
    assert [r["bin"] for r in rows] == sorted(
        (r["bin"] for r in rows), key=["1-2.5", "2.5-3.5", "3.5-5", "5-6"].index
    )
    for r in rows:
        sel = [it for it in report["items"] if rating_bin(it["rating"]) == r["bin"]]
        assert r["human_success"] == pytest.approx(
            sum(it["human_success"] for it in sel) / len(sel)
        )


def test_summary_rows_on_hand_made_items():
    items = [
        {"task": "single", "map": "grid", "director": "EDA", "success": 1.0},
        {"task": "single", "map": "l", "director": "EDA", "success": 0.0},
        {"task": "single", "map": "l", "director": "KLS", "success": 0.5},
        {
            "task": "paragraph",
            "map": "l",
            "director": "KLS",
            "success": 1.0,
            "rating": 5.5,
            "human_success": 0.8,
        },
    ]
    rows = summary_rows(items)
    summary = {(r["task"], r["map"]): (r["n"], r["success"]) for r in rows["summary"]}
    assert summary == {
        ("single", "grid"): (1, 1.0),
        ("single", "l"): (2, 0.25),
        ("single", "all"): (3, 0.5),
        ("paragraph", "l"): (1, 1.0),
        ("paragraph", "all"): (1, 1.0),
    }
    eda = {
        r["map"]: r["success"]
        for r in rows["by_director"]
        if r["task"] == "single" and r["director"] == "EDA"
    }
    assert eda == {"grid": 1.0, "l": 0.0, "all": 0.5}
    assert rows["by_rating"] == [
        {
            "task": "paragraph",
            "map": "l",
            "bin": "5-6",
            "n": 1,
            "success": 1.0,
            "human_success": 0.8,
        },
        {
            "task": "paragraph",
            "map": "all",
            "bin": "5-6",
            "n": 1,
            "success": 1.0,
            "human_success": 0.8,
        },
    ]


class CrashyFollower(TaskFollower):
    """Raises on start heading 90, returns a non-Outcome on 180, stays otherwise."""

    name = "crashy"

    def follow(self, task):
        if task.start.heading == 90:
            raise RuntimeError("boom\nsecond line")
        if task.start.heading == 180:
            return "not an outcome"
        return Outcome(final=task.start, details={"seen": self.options.get("mode")})


@pytest.mark.parametrize("jobs", [1, 2])
def test_follower_exception_is_recorded_not_fatal(small_files, maps_dir, monkeypatch, jobs):
    monkeypatch.setitem(registry.FOLLOWERS, "crashy", f"{__name__}:CrashyFollower")
    singles, paragraphs = small_files
    report = evaluate_files(
        [singles, paragraphs], maps_dir, follower="crashy", config={"mode": "stepwise"}, jobs=jobs
    )
    runs = {r["start"][2]: r for r in _items(report)["1"]["runs"]}
    assert runs[90]["error"] == "RuntimeError: boom" and runs[90]["success"] is False
    assert "not an Outcome" in runs[180]["error"] and runs[180]["success"] is False
    assert runs[0]["error"] is None and runs[0]["success"] is True
    assert runs[0]["details"] == {"seen": "stepwise"}
    assert _items(report)["1"]["success"] == 0.5


def test_crashed_runs_are_counted_and_evaluate_exits_3(
    small_files, maps_dir, monkeypatch, tmp_path, capsys
):
    """A run on which the follower crashed is a failure in the tables (not an
    instruction followed badly) and is counted apart; the report is still written, and
    the exit status says something went wrong."""
    monkeypatch.setitem(registry.FOLLOWERS, "crashy", f"{__name__}:CrashyFollower")
    singles, paragraphs = small_files
    out_json = tmp_path / "r.json"
    code = main(
        [
            "evaluate",
            str(singles),
            str(paragraphs),
            "--maps",
            str(maps_dir),
            "--follower",
            "crashy",
            "--jobs",
            "1",
            "--json",
            str(out_json),
        ]
    )
    captured = capsys.readouterr()
    report = json.loads(out_json.read_text())
    crashes = [r for it in report["items"] for r in it["runs"] if r["error_kind"] == "crash"]
    assert report["crashed"] == len(crashes) > 0
    assert code == 3
    assert f"{len(crashes)} run(s) crashed" in captured.err
    assert f"{len(crashes)} of them a crash" in captured.out
    assert [line for line in captured.err.splitlines() if "crash" in line] == [
        f"marco-asp evaluate: {len(crashes)} run(s) crashed (the follower failed with an error;"
        " they count as failures in the tables, and the report lists them)"
    ]
    assert "Traceback" not in captured.err


def test_runs_that_find_no_plan_are_not_crashes(small_files, maps_dir, tmp_path):
    singles, paragraphs = small_files
    code = main(
        [
            "evaluate",
            str(singles),
            str(paragraphs),
            "--maps",
            str(maps_dir),
            "--follower",
            "stay",
            "--jobs",
            "1",
            "--json",
            str(tmp_path / "r.json"),
        ]
    )
    assert code == 0
    assert json.loads((tmp_path / "r.json").read_text())["crashed"] == 0


def test_follower_registry(monkeypatch):
    with pytest.raises(MarcoError, match="unknown follower 'nope'"):
        get_follower("nope")
    monkeypatch.setitem(registry.FOLLOWERS, "asp", "marco_asp.followers._not_there:AspFollower")
    with pytest.raises(MarcoError, match="follower 'asp' is not available"):
        get_follower("asp")
    assert get_follower("stay", variant="full", unknown_option=1).name == "stay"


def test_limit(corpus_dir, maps_dir):
    sail = corpus_dir / "sail"
    report = evaluate_files(
        [sail / "Paragraph.grid.xml", sail / "SingleSentence.l.xml"], maps_dir, limit=3, jobs=1
    )
    assert [it["id"] for it in report["items"]] == ["2", "13", "20", "3-1", "11-1", "11-2"]


def test_cli_writes_reports(small_files, maps_dir, tmp_path, capsys):
    singles, paragraphs = small_files
    out_json, out_md = tmp_path / "r.json", tmp_path / "r.md"
    code = main(
        [
            "evaluate",
            str(singles),
            str(paragraphs),
            "--maps",
            str(maps_dir),
            "--follower",
            "gold",
            "--jobs",
            "1",
            "--json",
            str(out_json),
            "--markdown",
            str(out_md),
            "--without",
            "a",
            "--without",
            "b",
            "--time-limit",
            "5",
        ]
    )
    assert code == 0
    printed = capsys.readouterr().out
    assert "single sentences by map" in printed and "paragraphs by director" in printed
    report = json.loads(out_json.read_text())
    assert report["options"] == {"without": ["a", "b"], "time_limit": 5.0}
    assert report["summary"][-1] == {"task": "paragraph", "map": "all", "n": 2, "success": 1.0}
    md = out_md.read_text()
    assert "| map | n | success |" in md and "| all | 2 | 100.0% |" in md
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]  # no temp left


def test_cli_bad_input_is_one_line(tmp_path, maps_dir):
    bad = tmp_path / "Paragraph.bad.xml"
    bad.write_text("<examples><example id='1'>")
    out_json = tmp_path / "r.json"
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "marco_asp.cli",
            "evaluate",
            str(bad),
            "--maps",
            str(maps_dir),
            "--json",
            str(out_json),
        ],
        capture_output=True,
        text=True,
        timeout=60,
        cwd=Path(__file__).resolve().parents[1],
    )
    assert proc.returncode == 2
    assert proc.stderr.count("\n") == 1 and "Traceback" not in proc.stderr
    assert str(bad) in proc.stderr
    assert not out_json.exists()


def test_progress_only_when_asked(small_files, maps_dir, capsys):
    singles, _ = small_files
    evaluate_files([singles], maps_dir, jobs=1, progress=False)
    assert capsys.readouterr().err == ""
    evaluate_files([singles], maps_dir, jobs=1, progress=True)
    assert "9/9 runs" in capsys.readouterr().err


def test_cli_report_into_missing_folder(small_files, maps_dir, tmp_path, capsys):
    singles, _ = small_files
    code = main(
        [
            "evaluate",
            str(singles),
            "--maps",
            str(maps_dir),
            "--jobs",
            "1",
            "--json",
            str(tmp_path / "nowhere" / "r.json"),
        ]
    )
    assert code == 2
    assert "nowhere" in capsys.readouterr().err


def test_progress_off_a_terminal_is_a_periodic_line_with_rate_and_eta(
    small_files, maps_dir, capsys, monkeypatch
):
    import marco_asp.experiments.evaluation as evaluation

    monkeypatch.setattr(evaluation, "PROGRESS_EVERY_S", 0.0)
    singles, _ = small_files
    evaluate_files([singles], maps_dir, jobs=1)  # progress by default, stderr not a terminal
    lines = capsys.readouterr().err.splitlines()
    assert len(lines) == 9 and lines[0].startswith("evaluate: 1/9 runs (11%)")
    assert all("runs/s" in line and "ETA" in line for line in lines)


def test_evaluate_defaults_to_the_asp_follower_and_has_no_cache_option():
    from marco_asp.cli.app import build_parser
    from marco_asp.cli.options import follower_config

    args = build_parser().parse_args(["evaluate", "x.xml", "--maps", ".", "--no-cache"])
    assert args.follower == "asp"
    assert follower_config(args).options() == {"cache": False}


def test_the_timing_has_a_stage_breakdown_per_task(small_files, maps_dir):
    # the ASP follower reports where a run's time went; evaluate sums it per task
    singles, _ = small_files
    report = evaluate_files([singles], maps_dir, follower="asp", jobs=1, limit=2)
    stages = report["timing"]["single"]["stages"]
    assert set(stages) == {"parse", "ground", "solve", "replay"}
    for figures in stages.values():
        assert set(figures) == {"total_s", "median_ms", "p95_ms"}
        assert figures["total_s"] >= 0 and figures["p95_ms"] >= figures["median_ms"] >= 0
    run = report["items"][0]["runs"][0]
    assert {"parse_ms", "ground_ms", "solve_ms", "replay_ms"} <= set(run["details"])


def test_runs_are_grouped_in_order_without_splitting_an_instruction():
    from marco_asp.experiments.runs import group_runs

    runs = [(0, 0), (0, 90), (1, 0), (2, 0), (2, 90), (2, 180), (2, 270), (3, 0), (4, 0)]
    groups = group_runs(runs, lambda index: 2 if index < 3 else 1)
    assert [run for group in groups for run in group] == runs
    assert groups == [
        [(0, 0), (0, 90)],
        [(1, 0), (2, 0), (2, 90), (2, 180), (2, 270)],
        [(3, 0)],
        [(4, 0)],
    ]
