"""The conventions of a command-line program: --version, ``python -m marco_asp``, the
shipped data found from any folder, maps by name, documented exit codes."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

import marco_asp
from marco_asp.cli import main
from marco_asp.errors import MapError
from marco_asp.world.maps import load_map, shipped_map

REPO_ROOT = Path(__file__).resolve().parents[1]


def test_version_from_python_dash_m(tmp_path):
    env = dict(os.environ, PYTHONPATH=str(REPO_ROOT))
    done = subprocess.run(
        [sys.executable, "-m", "marco_asp", "--version"],
        cwd=tmp_path,
        env=env,
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == f"marco-asp {marco_asp.__version__}"


def test_shipped_data_folders_exist():
    # in a checkout these are the top-level folders; in a wheel, marco_asp/_data/NAME
    assert (marco_asp.ASP_DIR / "variants.yaml").is_file()
    assert (marco_asp.LEXICON_DIR / "objects.yaml").is_file()
    assert (marco_asp.MAPS_DIR / "demo.yaml").is_file()


def test_a_shipped_map_is_reachable_by_name_from_any_folder(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert shipped_map("demo") == marco_asp.MAPS_DIR / "demo.yaml"
    assert load_map("demo").places
    # a file of that name in the working folder wins over the shipped map
    (tmp_path / "demo").write_text("x")
    assert shipped_map("demo") is None


def test_an_unknown_map_name_lists_the_shipped_maps(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(MapError, match=r"dmo: no such map file.*shipped: .*demo"):
        load_map("dmo")


def test_help_documents_the_exit_codes(capsys):
    with pytest.raises(SystemExit):
        main(["follow", "--help"])
    out = capsys.readouterr().out
    assert "exit status:" in out and "  2  bad input" in out


# -- follow, parse, view: streams, JSON, exit codes --------------------------------

TEXT = "Go down the blue hall to the lamp and turn left. This is position 4."


def run_cli(capsys, *args):
    rc = main(list(args))
    out, err = capsys.readouterr()
    return rc, out, err


def test_follow_json_on_stdout_records_the_run(capsys):
    import json

    rc, out, err = run_cli(
        capsys, "follow", "--map", "demo", "--start", "1", "--heading", "270", TEXT, "--json", "-"
    )
    assert rc == 0, err
    record = json.loads(out)  # stdout holds the JSON alone
    run = record["run"]
    assert run["variant"] == "full" and run["mode"] == "joint" and run["time_limit"] == 10.0
    assert run["version"] == marco_asp.__version__
    assert {m["module"] for m in run["modules"]} >= {"steps", "prefer"}
    assert all(len(m["sha256"]) == 64 for m in run["modules"])
    assert record["outcome"]["final"] == [3, 0, 180] and record["outcome"]["declared"]
    assert record["plan"]["cost_by_level"] == {"penalty": 0, "distance": 4, "turns": 1}
    assert "plan (optimal, cost penalty 0, distance 4, turns 1)" in err


def test_follow_names_the_cost_levels_and_sends_notes_to_stderr(capsys):
    rc, out, err = run_cli(capsys, "follow", "--map", "demo", "--start", "1", TEXT)
    assert rc == 0
    assert out.startswith("plan (optimal, cost penalty 0, distance 4, turns 1):")
    assert "start heading unknown" in err and "start heading unknown" not in out


def test_follow_an_empty_text_exits_1_with_one_line(capsys, monkeypatch):
    import io

    monkeypatch.setattr("sys.stdin", io.StringIO("\n"))
    rc, out, err = run_cli(capsys, "follow", "--map", "demo", "--start", "1", "-")
    assert rc == 1 and out == ""
    assert err.strip().splitlines() == ["marco-asp: nothing to follow: the text is empty"]


def test_follow_without_steps_is_nothing_to_follow(capsys):
    rc, out, err = run_cli(
        capsys,
        "follow",
        "--map",
        "demo",
        "--start",
        "1",
        "--heading",
        "270",
        "--without",
        "steps",
        TEXT,
    )
    assert rc == 1 and "nothing to follow" in err


def test_follow_a_bad_map_exits_2(capsys, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("just a string\n")
    rc, out, err = run_cli(capsys, "follow", "--map", str(bad), "--start", "1", TEXT)
    assert rc == 2 and out == "" and str(bad) in err and err.count("\n") == 1


def test_follow_says_which_modules_came_from_the_rules_folder(capsys, tmp_path):
    import shutil

    shutil.copy(marco_asp.ASP_DIR / "prefer.lp", tmp_path / "prefer.lp")
    rc, out, err = run_cli(
        capsys,
        "follow",
        "--map",
        "demo",
        "--start",
        "1",
        "--heading",
        "270",
        "--rules",
        str(tmp_path),
        TEXT,
    )
    assert rc == 0
    assert "prefer.lp (replaces the shipped module)" in err


def test_parse_json_on_stdout_and_stdin_text(capsys, monkeypatch):
    import io
    import json

    monkeypatch.setattr("sys.stdin", io.StringIO("go two blocks and turn left\n"))
    rc, out, err = run_cli(capsys, "parse", "-", "--json", "-")
    assert rc == 0
    record = json.loads(out)
    assert record["sentences"][0]["readings"][0]["steps"] == ["travel 2 segments", "turn left"]
    assert "count(" in record["facts"]


def test_parse_of_nothing_exits_1(capsys):
    rc, out, err = run_cli(capsys, "parse", "")
    assert rc == 1 and "nothing to follow" in err


def test_view_json(capsys):
    import json

    rc, out, err = run_cli(
        capsys, "view", "--map", "demo", "--at", "1", "--heading", "270", "--json", "-"
    )
    assert rc == 0
    record = json.loads(out)
    assert record["position"] == 1 and record["places"][0]["place"] == [7, 0]


def test_coverage_json_on_stdout_from_a_corpus_on_stdin(capsys, monkeypatch, corpus_dir):
    import io
    import json

    text = (corpus_dir / "sail" / "SingleSentence.grid.xml").read_text(encoding="utf-8")
    head = text[: text.index("</example>", text.index("<example")) + len("</example>")]
    monkeypatch.setattr("sys.stdin", io.StringIO(head + "\n</examples>\n"))
    rc, out, err = run_cli(capsys, "coverage", "-", "--json", "-")
    assert rc == 0
    record = json.loads(out)
    assert record["sentences"] == 1 and record["version"] == marco_asp.__version__


def test_evaluate_json_records_the_run(capsys, tmp_path, corpus_dir):
    import json

    sail = corpus_dir / "sail"
    out = tmp_path / "r.json"
    rc = main(
        [
            "evaluate",
            str(sail / "SingleSentence.grid.xml"),
            "--maps",
            str(sail / "maps"),
            "--limit",
            "2",
            "--jobs",
            "1",
            "--no-cache",
            "--json",
            str(out),
        ]
    )
    assert rc == 0
    report = json.loads(out.read_text())
    assert report["follower"] == "asp"  # the default
    run = report["run"]
    assert run["variant"] == "full" and run["cache"] == "off (--no-cache)" and run["modules"]
    assert run["version"] == marco_asp.__version__ and "git_commit" in run


def test_an_error_quoting_an_input_with_a_line_break_is_one_line(capsys, tmp_path):
    """(found by the fuzzing suite: a --trace of '0<newline>0' gave a two-line error)"""
    assert (
        main(["render", "--map", "demo", "--trace", "0\n0", "-o", str(tmp_path / "out.svg")]) == 2
    )
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "'0\\n0'" in err, err
    assert not (tmp_path / "out.svg").exists()


def test_one_line_escapes_control_characters_and_keeps_the_rest():
    from marco_asp.errors import one_line

    assert one_line("a\nb\tc\x00 é 日本 ") == "a\\nb\\tc\\x00 é 日本"


def test_json_to_stdout_is_the_json_alone_on_compare_ablate_and_compare_front_ends(
    tmp_path, capsys
):
    """They printed their text table on stdout before the JSON (tests/tiny_corpus.py's
    invented corpus; the walk of every command is tests/test_cli_channels.py)."""
    import json

    from tiny_corpus import write_corpus

    sail = write_corpus(tmp_path / "corpus", ("grid", "l")) / "sail"
    single = [str(sail / "SingleSentence.grid.xml"), "--maps", str(sail / "maps"), "--jobs", "1"]
    for follower in ("stay", "gold"):
        argv = ["evaluate", *single, "--follower", follower, "--json", str(tmp_path / follower)]
        assert main(argv) == 0
    runs = {
        "compare": ["compare", str(tmp_path / "stay"), str(tmp_path / "gold")],
        "ablate": ["ablate", *single, "--follower", "gold", "--variants", "full"],
        "compare-front-ends": ["compare-front-ends", str(tmp_path / "corpus"), "--reuse-only"]
        + ["--store", str(tmp_path / "store"), "--without-ablation", "--jobs", "1"],
    }
    for command, argv in runs.items():
        capsys.readouterr()
        rc, out, err = run_cli(capsys, *argv, "--json", "-")
        assert rc == 0, (command, err)
        assert isinstance(json.loads(out), dict), command  # the JSON alone
        assert err.strip(), command  # the table went to stderr
