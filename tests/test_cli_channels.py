"""Every command keeps the README's conventions: a result on stdout, notes on stderr;
``--json -`` (and ``-o -``) puts that output alone on stdout; the exit status is one of
the README's table (0 done, 1 nothing to follow or no plan, 2 bad input in one line on
stderr, 3 crashed runs).

The walk below runs each command of the command table (marco_asp.cli.app.COMMANDS) on
invented input: the demo map, and the tiny corpus of tests/tiny_corpus.py::

    (0,0) --blue-- (1,0) lamp --blue-- (2,0)
                     | wood
                   (1,1)

written twice, as maps "grid" and "l" (compare-front-ends wants those names).
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass
from pathlib import Path

import pytest
import yaml

from marco_asp.cli import main
from marco_asp.cli.app import COMMANDS, EXIT_CODES
from tiny_corpus import write_corpus

REPO_ROOT = Path(__file__).resolve().parents[1]
TEXT = "Go down the blue hall to the lamp and turn left."

#: what a note on stderr starts with: a note, a warning, a file written, progress
NOTE = re.compile(r"^(note|warning|wrote|evaluate|ablate|compare-front-ends|marco-asp: clingo)\b")


@dataclass
class Case:
    """One run of a command: its arguments, the exit status and what stdout holds
    (``text``: the result; ``json``/``svg``/``yaml``: that output alone; ``empty``)."""

    name: str
    argv: list[str]
    status: int
    stdout: str
    #: files the run must (status 0) or must not (status 2) leave behind
    writes: tuple[Path, ...] = ()


@pytest.fixture(scope="module")
def where(tmp_path_factory):
    """The inputs: the tiny corpus, two evaluation reports of it, a folder for outputs."""
    root = tmp_path_factory.mktemp("walk")
    corpus = write_corpus(root / "corpus", ("grid", "l"))
    sail = corpus / "sail"
    reports = {}
    for follower in ("stay", "gold"):
        reports[follower] = root / f"{follower}.json"
        args = [str(sail / "SingleSentence.grid.xml"), "--maps", str(sail / "maps")]
        assert (
            main(
                ["evaluate", *args, "--follower", follower, "--jobs", "1"]
                + ["--json", str(reports[follower])]
            )
            == 0
        )
    out = root / "out"
    out.mkdir()
    return {"corpus": corpus, "sail": sail, "reports": reports, "out": out}


def cases(w) -> dict[str, list[Case]]:
    sail, out, reports = w["sail"], w["out"], w["reports"]
    single = str(sail / "SingleSentence.grid.xml")
    maps = str(sail / "maps")
    map_xml = str(sail / "maps" / "map-grid.xml")
    missing = str(out / "no such folder" / "x.json")
    on_demo = ["--map", "demo", "--start", "1", "--heading", "270"]
    corpus_run = [single, "--maps", maps, "--jobs", "1"]
    ablate = [*corpus_run, "--follower", "gold", "--variants", "full"]
    table = [str(w["corpus"]), "--reuse-only", "--store", str(out / "store")]
    table += ["--without-ablation", "--jobs", "1"]
    return {
        "follow": [
            Case("ok", ["follow", *on_demo, TEXT], 0, "text"),
            Case("json", ["follow", *on_demo, TEXT, "--json", "-"], 0, "json"),
            Case("nothing", ["follow", *on_demo, ""], 1, "empty"),
            Case("bad", ["follow", "--map", str(out / "none.yaml"), "--start", "1", TEXT], 2, ""),
        ],
        "evaluate": [
            Case("ok", ["evaluate", *corpus_run, "--follower", "gold"], 0, "text"),
            Case("json", ["evaluate", *corpus_run, "--follower", "gold", "--json", "-"], 0, "json"),
            Case("nothing", ["evaluate", *corpus_run, "--limit", "0"], 1, "empty"),
            Case("bad", ["evaluate", *corpus_run, "--json", missing], 2, "empty"),
        ],
        "ablate": [
            Case("ok", ["ablate", *ablate], 0, "text"),
            Case("json", ["ablate", *ablate, "--json", "-"], 0, "json"),
            Case("nothing", ["ablate", *ablate, "--limit", "0"], 1, "empty"),
            Case("bad", ["ablate", single, "--maps", str(out / "none")], 2, "empty"),
        ],
        "compare": [
            Case("ok", ["compare", str(reports["stay"]), str(reports["gold"])], 0, "text"),
            Case(
                "json",
                ["compare", str(reports["stay"]), str(reports["gold"]), "--json", "-"],
                0,
                "json",
            ),
            Case("bad", ["compare", str(reports["stay"]), single], 2, "empty"),
        ],
        "report": [
            Case(
                "ok",
                ["report", str(reports["stay"]), "-o", str(out / "page")],
                0,
                "empty",
                (out / "page" / "index.html",),
            ),
            Case("bad", ["report", single, "-o", str(out / "no-page")], 2, "empty"),
        ],
        "parse": [
            Case("ok", ["parse", TEXT], 0, "text"),
            Case("json", ["parse", TEXT, "--json", "-"], 0, "json"),
            Case("nothing", ["parse", ""], 1, "empty"),
            Case("bad", ["parse", TEXT, "--json", missing], 2, "empty"),
        ],
        "coverage": [
            Case("ok", ["coverage", single], 0, "text"),
            Case("json", ["coverage", single, "--json", "-"], 0, "json"),
            Case("bad", ["coverage", str(out / "none.xml")], 2, "empty"),
        ],
        "view": [
            Case("ok", ["view", "--map", "demo", "--at", "1", "--heading", "270"], 0, "text"),
            Case(
                "json",
                ["view", "--map", "demo", "--at", "1", "--heading", "270", "--json", "-"],
                0,
                "json",
            ),
            Case("bad", ["view", "--map", "demo", "--at", "1", "--heading", "45"], 2, "empty"),
        ],
        "render": [
            Case(
                "ok",
                ["render", "--map", map_xml, "--trace", "0,0,90;1,0,90", "-o", str(out / "r.svg")],
                0,
                "empty",
                (out / "r.svg",),
            ),
            Case(
                "svg", ["render", "--map", map_xml, "--trace", "0,0,90;1,0,90", "-o", "-"], 0, "svg"
            ),
            # a leg that no segment joins: the input route is bad (the picture, which
            # draws it dashed pink, is still written)
            Case(
                "illegal",
                ["render", "--map", map_xml, "--trace", "0,0,90;1,1,90", "-o", str(out / "i.svg")],
                2,
                "empty",
            ),
            Case(
                "bad",
                ["render", "--map", str(out / "none.xml"), "-o", str(out / "b.svg")],
                2,
                "empty",
            ),
        ],
        "import-map": [
            Case(
                "ok",
                ["import-map", map_xml, "-o", str(out / "m.yaml")],
                0,
                "empty",
                (out / "m.yaml",),
            ),
            Case("yaml", ["import-map", map_xml, "-o", "-"], 0, "yaml"),
            Case("bad", ["import-map", str(out / "m.yaml"), "-o", str(out / "n.yaml")], 2, "empty"),
        ],
        "train-crf": [
            Case(
                "ok",
                ["train-crf", single, "-o", str(out / "m.crfsuite")],
                0,
                "empty",
                (out / "m.crfsuite",),
            ),
            Case("bad", ["train-crf", single, "-o", missing], 2, "empty"),
        ],
        "compare-front-ends": [
            Case("ok", ["compare-front-ends", *table], 0, "text"),
            Case("json", ["compare-front-ends", *table, "--json", "-"], 0, "json"),
            Case("bad", ["compare-front-ends", str(out / "none")], 2, "empty"),
        ],
        # a server: its page is walked by tests/test_web_server.py and test_web_browser.py
        "serve": [Case("bad", ["serve", "--time-limit", "0"], 2, "empty")],
    }


def readme_exit_statuses() -> set[int]:
    """The exit statuses the README's table gives (**N** in its "Exit status" paragraph)."""
    text = (REPO_ROOT / "README.md").read_text(encoding="utf-8")
    paragraph = text[text.index("Exit status:") :].split("\n\n")[0]
    return {int(n) for n in re.findall(r"\*\*(\d+)\*\*", paragraph)}


def check(case: Case, rc: int, out: str, err: str) -> None:
    lines = err.splitlines()
    assert rc == case.status, f"exit {rc}, want {case.status}\n{err[-2000:]}"
    assert rc in readme_exit_statuses() and f"  {rc}  " in EXIT_CODES
    if rc == 2:  # bad input: one line naming it, nothing on stdout
        assert out == "", out[:300]
        assert len(lines) == 1 and lines[0].startswith("marco-asp: error: "), err[-2000:]
        for path in case.writes:
            assert not path.exists(), path
        return
    if rc == 1:  # nothing to follow: said in a line, no result
        assert out == "", out[:300]
        assert lines and lines[-1].startswith("marco-asp: nothing to "), err[-2000:]
        return
    # done: the result on stdout, every line on stderr a note (no error); where stdout
    # carries a file's output (--json -, -o -), the text result moves to stderr
    assert not [ln for ln in lines if ln.startswith("marco-asp: error")], err[-2000:]
    if case.stdout in ("text", "empty"):
        stray = [ln for ln in lines if not NOTE.match(ln) and not ln.startswith(" ")]
        assert not stray, stray
    for path in case.writes:
        assert path.is_file(), path
    if case.stdout == "empty":
        assert out == "", out[:300]
    elif case.stdout == "text":
        assert out.strip(), "no result on stdout"
        with pytest.raises(ValueError):
            json.loads(out)
    elif case.stdout == "json":
        json.loads(out)  # the JSON alone
    elif case.stdout == "svg":
        assert out.lstrip().startswith(("<?xml", "<svg")) and out.rstrip().endswith("</svg>")
    elif case.stdout == "yaml":
        assert yaml.safe_load(out)["places"]


def test_every_command_is_walked(where):
    walked = cases(where)
    assert set(walked) == set(COMMANDS)
    for command, runs in walked.items():
        statuses = {c.status for c in runs}
        assert 2 in statuses and (0 in statuses or command == "serve"), command


@pytest.mark.parametrize("command", list(COMMANDS))
def test_a_command_keeps_the_channels_and_the_exit_codes(command, where, capfd):
    for case in cases(where)[command]:
        capfd.readouterr()
        rc = main(case.argv)
        out, err = capfd.readouterr()
        try:
            check(case, rc, out, err)
        except AssertionError as exc:
            raise AssertionError(f"{command} ({case.name}): {exc}") from None


def test_the_readme_table_is_the_one_of_help():
    assert readme_exit_statuses() == {0, 1, 2, 3}
    for n in (0, 1, 2, 3):
        assert re.search(rf"^  {n}  \S", EXIT_CODES, re.M), n
