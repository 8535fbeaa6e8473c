"""Honest failures (issue 23, defects 9-12): one error line and exit 2 instead of a
traceback, a hidden 0% or a silently ignored key, and messages that say what is wrong.

The map of the runs (the corpus is one sentence, "turn left", from (0,0) facing 90):

    (0,0) --blue-- (1,0)        position 1 at (0,0), a lamp at (1,0)
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from marco_asp import ASP_DIR
from marco_asp.cli import main
from tiny_corpus import CORPUS, write_tiny

REPO = Path(__file__).resolve().parents[1]


@pytest.fixture
def tiny(tmp_path):
    return tmp_path, write_tiny(tmp_path)


def _one_error(capsys) -> str:
    err = capsys.readouterr().err
    lines = [ln for ln in err.splitlines() if ln.startswith("marco-asp: error: ")]
    assert len(lines) == 1 and "Traceback" not in err, err
    return lines[0]


def _shell(command: str, cwd: Path) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(REPO), "MARCO_ASP_MALLOC": "system"}
    return subprocess.run(
        ["bash", "-c", command], cwd=cwd, capture_output=True, text=True, env=env, timeout=120
    )


# -- 9: tracebacks -------------------------------------------------------------------------


@pytest.mark.parametrize("redirect", [">/dev/full", ">&-"])
def test_a_full_or_closed_standard_output_is_one_line_and_exit_2(tiny, redirect):
    folder, _ = tiny
    done = _shell(
        f"{sys.executable} -m marco_asp follow --map tiny.yaml --start 1 'turn left' {redirect}",
        folder,
    )
    assert done.returncode == 2, done.stderr
    assert "Traceback" not in done.stderr
    errors = [ln for ln in done.stderr.splitlines() if ln.startswith("marco-asp: error: ")]
    assert len(errors) == 1 and "standard output" in errors[0], done.stderr


def test_train_crf_onto_a_folder_fails_before_training(tiny, capsys, monkeypatch):
    from marco_asp.cli.commands import train_crf

    folder, corpus = tiny
    monkeypatch.setattr(train_crf, "labelled_corpus", lambda *a: pytest.fail("trained"))
    (folder / "model").mkdir()
    argv = ["train-crf", "--maps", str(folder), "-o", str(folder / "model"), str(corpus)]
    assert main(argv) == 2
    assert "is a folder" in _one_error(capsys)


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes into read-only folders")
def test_train_crf_into_a_read_only_folder_fails_before_training(tiny, capsys, monkeypatch):
    from marco_asp.cli.commands import train_crf

    folder, corpus = tiny
    monkeypatch.setattr(train_crf, "labelled_corpus", lambda *a: pytest.fail("trained"))
    ro = folder / "ro"
    ro.mkdir()
    ro.chmod(0o555)
    argv = ["train-crf", "--maps", str(folder), "-o", str(ro / "m.crf"), str(corpus)]
    assert main(argv) == 2
    assert "not writable" in _one_error(capsys)


@pytest.mark.parametrize("address", ["garbage", "tcp://", "local:x", "host:port"])
def test_a_malformed_cluster_address_is_one_line(tiny, capsys, address):
    folder, corpus = tiny
    argv = ["evaluate", str(corpus), "--maps", str(folder), "--cluster", address]
    assert main(argv) == 2
    assert "--cluster" in _one_error(capsys)


@pytest.mark.parametrize("encoding", ["UTF-7", "UTF-16", "no-such-encoding"])
def test_a_corpus_in_an_encoding_expat_cannot_read_is_one_line(tiny, capsys, encoding):
    folder, corpus = tiny
    corpus.write_text(f'<?xml version="1.0" encoding="{encoding}"?>\n' + CORPUS, "utf-8")
    assert main(["evaluate", str(corpus), "--maps", str(folder)]) == 2
    assert str(corpus) in _one_error(capsys)


# -- 10: evaluate and broken or degenerate rules ----------------------------------------


def _rules(folder: Path, module: str, extra: str, replace: bool = False) -> Path:
    rules = folder / "rules"
    rules.mkdir(exist_ok=True)
    text = "" if replace else (ASP_DIR / f"{module}.lp").read_text(encoding="utf-8")
    (rules / f"{module}.lp").write_text(text + extra, encoding="utf-8")
    return rules


def test_evaluate_names_an_unsafe_variable_once_with_file_and_line(tiny, capsys):
    folder, corpus = tiny
    rules = _rules(folder, "prefer", "\nbad(X) :- step(S, K).\n")
    argv = ["evaluate", str(corpus), "--maps", str(folder), "--jobs", "1"]
    assert main(argv + ["--rules", str(rules), "--json", str(folder / "r.json")]) == 2
    line = _one_error(capsys)
    assert "prefer.lp:" in line and "unsafe" in line
    assert not (folder / "r.json").exists()


@pytest.mark.parametrize(
    "how",
    ["empty steps module", "without steps"],
)
def test_evaluate_refuses_rules_that_make_no_steps(tiny, capsys, how):
    folder, corpus = tiny
    argv = ["evaluate", str(corpus), "--maps", str(folder), "--jobs", "1"]
    if how == "without steps":
        argv += ["--without", "steps"]
    else:
        argv += ["--rules", str(_rules(folder, "steps", "", replace=True))]
    assert main(argv) == 2
    assert "no step" in _one_error(capsys)


def test_evaluate_refuses_a_variant_with_no_modules(tiny, capsys):
    folder, corpus = tiny
    rules = folder / "rules"
    rules.mkdir()
    (rules / "variants.yaml").write_text("nothing:\n  modules: []\n", encoding="utf-8")
    argv = ["evaluate", str(corpus), "--maps", str(folder), "--rules", str(rules)]
    assert main(argv + ["--variant", "nothing", "--jobs", "1"]) == 2
    _one_error(capsys)


def test_evaluate_refuses_rules_whose_grounding_never_ends(tiny, capsys):
    folder, corpus = tiny
    rules = _rules(folder, "prefer", "\nn(0).\nn(X + 1) :- n(X).\n")
    argv = ["evaluate", str(corpus), "--maps", str(folder), "--jobs", "1", "--time-limit", "1"]
    assert main(argv + ["--rules", str(rules)]) == 2
    assert "time limit" in _one_error(capsys)


def test_evaluate_refuses_a_run_where_every_run_stopped_at_the_time_limit(tiny, capsys):
    from marco_asp.experiments.evaluation import check_not_all_stopped
    from marco_asp.followers.config import FollowerConfig

    stopped = {"error": "no plan: time", "details": {"stopped": True}}
    planned = {"error": None, "details": {"stopped": True}}  # best found in time
    config = FollowerConfig()
    from marco_asp.errors import MarcoError

    with pytest.raises(MarcoError, match="not a 0% result"):
        check_not_all_stopped({0: [stopped, stopped], 1: [stopped]}, config)
    check_not_all_stopped({0: [stopped, planned]}, config)  # one planned: a result
    check_not_all_stopped({}, config)


# -- 11: map keys ------------------------------------------------------------------------


@pytest.mark.parametrize(
    "place, segment, key, near",
    [
        ("{at: [1, 0], objet: lamp}", "{from: [0, 0], to: [1, 0], floor: blue}", "objet", "object"),
        (
            "{at: [1, 0]}",
            "{from: [0, 0], to: [1, 0], floor: blue, pictur: fish}",
            "pictur",
            "picture",
        ),
        ("{at: [1, 0], colour: red}", "{from: [0, 0], to: [1, 0], floor: blue}", "colour", None),
    ],
)
def test_an_unknown_map_key_is_exit_2_naming_the_nearest(
    tmp_path, capsys, place, segment, key, near
):
    m = tmp_path / "m.yaml"
    m.write_text(
        f"name: m\nplaces:\n  - {{at: [0, 0], position: 1}}\n  - {place}\nsegments:\n  - {segment}\n",
        encoding="utf-8",
    )
    assert main(["view", "--map", str(m), "--at", "1", "--heading", "90"]) == 2
    line = _one_error(capsys)
    assert f"'{key}'" in line
    assert (f"did you mean '{near}'" in line) if near else ("known:" in line)


def test_a_duplicate_map_key_is_exit_2_with_its_line(tmp_path, capsys):
    m = tmp_path / "m.yaml"
    m.write_text(
        "name: m\nplaces:\n  - {at: [0, 0], position: 1}\n  - {at: [1, 0]}\n"
        "segments:\n  - {from: [0, 0], to: [1, 0], floor: blue}\nplaces:\n  - {at: [5, 5]}\n",
        encoding="utf-8",
    )
    assert main(["view", "--map", str(m), "--at", "1", "--heading", "90"]) == 2
    line = _one_error(capsys)
    assert "line 7" in line and "'places' given twice" in line


# -- 12: messages ------------------------------------------------------------------------


def test_a_huge_start_value_is_not_echoed_whole(tiny, capsys):
    folder, _ = tiny
    argv = ["follow", "--map", str(folder / "tiny.yaml"), "--start", "9" * 100_000, "turn left"]
    assert main(argv) == 2
    assert len(_one_error(capsys)) < 400


def test_a_dangling_symlink_is_said_to_be_one(tiny, capsys):
    folder, corpus = tiny
    (folder / "maps").symlink_to(folder / "gone")
    assert main(["evaluate", str(corpus), "--maps", str(folder / "maps")]) == 2
    assert "symbolic link" in _one_error(capsys)


def test_a_crf_model_that_is_a_device_is_not_called_missing(tiny, capsys):
    folder, _ = tiny
    argv = ["follow", "--map", str(folder / "tiny.yaml"), "--start", "1", "turn left"]
    assert main(argv + ["--front-end", "crf", "--crf-model", "/dev/zero"]) == 2
    line = _one_error(capsys)
    assert "no such file" not in line and "character device" in line


def test_standard_input_given_twice_is_one_clear_error(tiny, capsys, monkeypatch):
    import io

    folder, _ = tiny
    monkeypatch.setattr(sys, "stdin", io.StringIO(CORPUS))
    assert main(["evaluate", "-", "-", "--maps", str(folder)]) == 2
    line = _one_error(capsys)
    assert "standard input" in line and "tmp" not in line


def test_the_same_corpus_file_twice_is_read_once_with_a_note(tiny, capsys):
    folder, corpus = tiny
    out = folder / "r.json"
    argv = ["evaluate", str(corpus), str(folder / "." / corpus.name), "--maps", str(folder)]
    assert main(argv + ["--jobs", "1", "--json", str(out)]) == 0
    assert "read once" in capsys.readouterr().err
    import json

    assert len(json.loads(out.read_text(encoding="utf-8"))["items"]) == 1


@pytest.mark.parametrize("command", ["coverage --top -1", "compare --shown -5"])
def test_negative_counts_are_refused(tiny, capsys, command):
    folder, corpus = tiny
    name, option, value = command.split()
    files = [str(corpus)] if name == "coverage" else [str(corpus), str(corpus)]
    with pytest.raises(SystemExit) as exit_:
        main([name, *files, f"{option}={value}"])
    assert exit_.value.code == 2
    assert "want a whole number >= 0" in capsys.readouterr().err
