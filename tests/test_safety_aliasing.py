"""No command writes over a file it reads (issue 23, defect 1): every output is compared
with every input before any work, by resolved path and by same file, two outputs may
not share a path and ``-`` is standard output once.  A violation is one error line,
exit 2, and every file is left byte-identical.

The map of the runs (the corpus is one sentence, "turn left", from (0,0) facing 90):

    (0,0) --blue-- (1,0)        position 1 at (0,0), a lamp at (1,0)
"""

from __future__ import annotations

import importlib
import os
import shutil
from pathlib import Path

import pytest

from marco_asp import ASP_DIR
from marco_asp.cli import main
from marco_asp.cli.app import COMMANDS
from tiny_corpus import write_tiny


@pytest.fixture
def tiny(tmp_path):
    return tmp_path, write_tiny(tmp_path)


def _tree(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in folder.rglob("*") if p.is_file()}


def _refused(capsys, argv: list[str], folder: Path) -> str:
    """Run ``argv``: exit 2, one error line, and not one byte changed under ``folder``."""
    before = _tree(folder)
    assert main(argv) == 2
    err = capsys.readouterr().err
    lines = [ln for ln in err.splitlines() if ln.startswith("marco-asp: error: ")]
    assert len(lines) == 1, err
    assert _tree(folder) == before
    return lines[0]


def _evaluate(folder: Path, corpus: Path, out: Path) -> None:
    argv = ["evaluate", str(corpus), "--maps", str(folder), "--jobs", "1", "--json", str(out)]
    assert main(argv) == 0


def test_compare_refuses_to_write_its_json_over_a_report_it_compares(tiny, capsys):
    folder, corpus = tiny
    a, b = folder / "a.json", folder / "b.json"
    _evaluate(folder, corpus, a)
    shutil.copy(a, b)
    capsys.readouterr()
    line = _refused(capsys, ["compare", str(a), str(b), "--json", str(a)], folder)
    assert "is also an input" in line and "a.json" in line


def test_train_crf_refuses_to_write_its_model_over_the_corpus(tiny, capsys):
    folder, corpus = tiny
    _refused(capsys, ["train-crf", "--maps", str(folder), "-o", str(corpus), str(corpus)], folder)


def test_report_refuses_a_folder_whose_page_is_the_report_it_reads(tiny, capsys):
    folder, corpus = tiny
    rep = folder / "rep"
    rep.mkdir()
    _evaluate(folder, corpus, rep / "index.html")
    capsys.readouterr()
    argv = ["report", "-o", str(rep), str(rep / "index.html"), "--maps", str(folder)]
    _refused(capsys, argv, folder)


def test_report_writes_beside_an_unrelated_report_in_its_folder(tiny, capsys):
    folder, corpus = tiny
    run = folder / "run.json"
    _evaluate(folder, corpus, run)
    assert main(["report", "-o", str(folder), str(run), "--maps", str(folder)]) == 0
    assert (folder / "index.html").is_file()


def test_evaluate_refuses_to_write_over_a_map_of_its_maps_folder(tiny, capsys):
    folder, corpus = tiny
    argv = ["evaluate", str(corpus), "--maps", str(folder), "--json", str(folder / "tiny.yaml")]
    assert "map" in _refused(capsys, argv, folder)


def test_follow_refuses_to_write_over_a_rule_file_of_its_rules_folder(tiny, capsys):
    folder, _ = tiny
    rules = folder / "rules"
    rules.mkdir()
    shutil.copy(ASP_DIR / "steps.lp", rules / "steps.lp")
    argv = ["follow", "--map", str(folder / "tiny.yaml"), "--start", "1", "turn left"]
    line = _refused(
        capsys, argv + ["--rules", str(rules), "--json", str(rules / "steps.lp")], folder
    )
    assert "rule file" in line


def test_follow_refuses_a_file_its_rules_include(tiny, capsys):
    folder, _ = tiny
    rules = folder / "rules"
    rules.mkdir()
    (folder / "extra.lp").write_text("% nothing yet\n", encoding="utf-8")  # outside rules/
    (rules / "prefer.lp").write_text(
        (ASP_DIR / "prefer.lp").read_text(encoding="utf-8")
        + f'\n#include "{folder / "extra.lp"}".\n',
        encoding="utf-8",
    )
    argv = ["follow", "--map", str(folder / "tiny.yaml"), "--start", "1", "turn left"]
    _refused(capsys, argv + ["--rules", str(rules), "--json", str(folder / "extra.lp")], folder)


def test_an_output_that_is_a_link_to_an_input_or_a_hard_link_is_refused(tiny, capsys):
    folder, corpus = tiny
    (folder / "soft.xml").symlink_to(corpus)
    os.link(corpus, folder / "hard.xml")
    for alias in ("soft.xml", "hard.xml", "./x/../SingleSentence.tiny.xml"):
        argv = ["coverage", str(corpus), "--json", str(folder / alias)]
        if alias.startswith("./x"):
            (folder / "x").mkdir(exist_ok=True)
            argv[-1] = str(folder) + "/" + alias
        _refused(capsys, argv, folder)


def test_two_outputs_on_one_path_are_refused(tiny, capsys):
    folder, _ = tiny
    out = str(folder / "x.out")
    argv = ["follow", "--map", str(folder / "tiny.yaml"), "--start", "1", "turn left"]
    assert "the same path" in _refused(capsys, argv + ["--json", out, "--render", out], folder)


def test_standard_output_carries_one_output_only(tiny, capsys):
    folder, corpus = tiny
    argv = ["evaluate", str(corpus), "--maps", str(folder), "--json", "-", "--markdown", "-"]
    assert "standard output" in _refused(capsys, argv, folder)


def test_an_empty_output_path_is_an_error_not_silence(tiny, capsys):
    folder, _ = tiny
    argv = ["view", "--map", str(folder / "tiny.yaml"), "--at", "1", "--heading", "0"]
    assert "empty path" in _refused(capsys, argv + ["--json", ""], folder)


@pytest.mark.parametrize("command", sorted(COMMANDS))
def test_every_command_says_what_it_reads_and_writes(command):
    """The guard runs for every command: each command module lists its paths."""
    module = importlib.import_module(f"marco_asp.cli.commands.{COMMANDS[command][0]}")
    assert callable(getattr(module, "io_paths", None)), command
