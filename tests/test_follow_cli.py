"""``marco-asp follow`` on the demo map (maps/demo.yaml, drawn in maps/README.md).

The front end is still being finished, so these tests use plain sentences and
assert on the final pose, the goal and the error handling, not on the parse.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from marco_asp.cli import main

REPO_ROOT = Path(__file__).resolve().parents[1]
TEXT = "Go down the blue hall to the lamp and turn left. This is position 4."


@pytest.fixture(autouse=True)
def at_repo_root(monkeypatch):
    # the command is documented with the relative path maps/demo.yaml
    monkeypatch.chdir(REPO_ROOT)


def follow(capsys, *args):
    rc = main(["follow", *args])
    out, err = capsys.readouterr()
    return rc, out, err


def test_follow_prints_plan_final_pose_and_goal(capsys):
    rc, out, err = follow(capsys, "--map", "maps/demo.yaml", "--start", "1", TEXT)
    assert rc == 0, err
    assert "plan (optimal" in out
    assert "final pose: (3, 0, 180) (position 4)" in out
    assert "goal declared" in out.splitlines()
    assert "actions:" in out


def test_follow_with_a_heading_that_needs_an_implicit_turn(capsys):
    # position 1 (7,0) is a dead end whose only path goes west: facing north the
    # follower has to turn before going down the blue hall
    rc, out, err = follow(capsys, "--map", "maps/demo.yaml", "--start", "1", "--heading", "0", TEXT)
    assert rc == 0, err
    assert "final pose: (3, 0, 180)" in out
    assert "[implicit_turn]" in out


def test_follow_start_as_a_place(capsys):
    rc, out, _ = follow(
        capsys, "--map", "maps/demo.yaml", "--start", "7,0", "--heading", "270", TEXT
    )
    assert rc == 0 and "final pose: (3, 0, 180)" in out


def test_follow_stepwise_mode(capsys):
    rc, out, _ = follow(
        capsys, "--map", "maps/demo.yaml", "--start", "1", "--mode", "stepwise", TEXT
    )
    assert rc == 0 and "final pose: (3, 0, 180)" in out


def one_line_error(rc, out, err, *words):
    assert rc == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert lines[0].startswith("marco-asp: error: ")
    assert "Traceback" not in err
    for w in words:
        assert w in lines[0]


def test_bad_map_path(capsys):
    one_line_error(
        *follow(capsys, "--map", "maps/nosuch.yaml", "--start", "1", TEXT), "maps/nosuch.yaml"
    )


@pytest.mark.parametrize(
    "start, word", [("9", "no named position 9"), ("9,9", "no place at 9,9"), ("north", "'north'")]
)
def test_bad_start(capsys, start, word):
    rc, out, err = follow(capsys, "--map", "maps/demo.yaml", "--start", start, TEXT)
    one_line_error(rc, out, err, word)
    assert out == ""


def test_unknown_variant(capsys):
    one_line_error(
        *follow(capsys, "--map", "maps/demo.yaml", "--start", "1", "--variant", "fullest", TEXT),
        "fullest",
    )


def test_unknown_module_to_leave_out(capsys):
    one_line_error(
        *follow(capsys, "--map", "maps/demo.yaml", "--start", "1", "--without", "telepathy", TEXT),
        "--without telepathy",
    )


def test_rules_folder_that_does_not_exist(capsys, tmp_path):
    one_line_error(
        *follow(
            capsys,
            "--map",
            "maps/demo.yaml",
            "--start",
            "1",
            "--rules",
            str(tmp_path / "nope"),
            TEXT,
        ),
        "no such folder",
    )


# -- the tagging front ends (docs/crf.md) ------------------------------------------------

#: a CRF's training set, invented: (sentence, its action chunks as (label, first, end))
CRF_TRAINING = [
    ("turn left", [("TURN_LEFT", 0, 2)]),
    ("turn right", [("TURN_RIGHT", 0, 2)]),
    ("walk forward two blocks", [("TRAVEL_COUNT", 0, 4)]),
    ("turn left and walk forward one block", [("TURN_LEFT", 0, 2), ("TRAVEL_COUNT", 3, 7)]),
]


@pytest.mark.parametrize("front_end", ["crf", "baseline"])
def test_follow_reads_with_a_tagging_front_end(capsys, tmp_path, front_end):
    """follow reads the text with the CRF or the rule baseline as evaluate does (it
    crashed on the tagger's sentences, which have no readings of their own), and names
    the cost levels, the decoder's included.  Demo map: at position 1 (7,0), the east
    end of the blue hall, facing north, "turn left" faces down the hall (270)."""
    from marco_asp.language.tagging.inventory import bio
    from marco_asp.language.tagging.model import train
    from marco_asp.language.tagging.tokens import sentence_tokens

    model = []
    if front_end == "crf":
        examples = []
        for text, spans in CRF_TRAINING:
            toks = sentence_tokens(text)
            examples.append((toks, bio(len(toks), spans)))
        train(examples, tmp_path / "m.crfsuite")
        model = ["--crf-model", str(tmp_path / "m.crfsuite")]
    rc, out, err = follow(
        capsys,
        "--map",
        "demo",
        "--start",
        "1",
        "--heading",
        "0",
        "--front-end",
        front_end,
        *model,
        "turn left",
    )
    assert rc == 0, err
    assert "final pose: (7, 0, 270) (position 1)" in out
    assert "cost illegal 0, penalty 0, distance 0, turns 1" in out
    assert "Traceback" not in err


# -- clingo's options --------------------------------------------------------------------


def test_the_clingo_arg_example_of_the_help_works(capsys):
    """The example of ``follow --help`` (clingo refused it: the planner's own
    --opt-strategy was given too) changes the search, not the plan."""
    import argparse
    import re

    from marco_asp.cli.options import add_follower_options

    parser = argparse.ArgumentParser()
    add_follower_options(parser)
    (help_text,) = [a.help for a in parser._actions if a.dest == "clingo_args"]
    example = re.search(r"e\.g\. (--clingo-arg=\S+)", help_text).group(1)
    assert example == "--clingo-arg=--opt-strategy=bb"
    base = follow(capsys, "--map", "demo", "--start", "1", "--heading", "270", TEXT)
    rc, out, err = follow(
        capsys, "--map", "demo", "--start", "1", "--heading", "270", example, TEXT
    )
    assert rc == 0, err
    assert out == base[1]


def test_a_users_clingo_option_replaces_the_planners_of_that_name():
    from marco_asp.solving.grounding import CLINGO_ARGS, clingo_options

    assert "--opt-strategy=usc,oll" in CLINGO_ARGS
    mine = clingo_options(["--opt-strategy=bb", "-n", "1", "-Wnone"])
    assert "--opt-strategy=usc,oll" not in mine and "--models=0" not in mine
    assert mine[-4:] == ["--opt-strategy=bb", "-n", "1", "-Wnone"]
    # the warning switches add up: the planner's stays
    assert "-Wno-operation-undefined" in mine
    assert clingo_options() == CLINGO_ARGS


# -- clingo's messages -------------------------------------------------------------------


def _follow_process(*args, cwd=REPO_ROOT):
    """follow in a process of its own: clingo's messages are shown once per process, and
    the planner's solving child writes to the real stderr."""
    import os
    import subprocess
    import sys

    env = dict(os.environ, PYTHONPATH=str(REPO_ROOT))
    return subprocess.run(
        [sys.executable, "-m", "marco_asp", "follow", *args],
        cwd=cwd,
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
    )


def test_clingo_info_about_the_shipped_modules_is_collected_not_shown():
    """Without cas_travel.lp, cas_conditions.lp and recover.lp read travel_heading/3,
    which no rule then defines: clingo's info messages (six lines on stderr before) are
    kept, not printed."""
    from marco_asp.language import parse_text
    from marco_asp.solving import grounding
    from marco_asp.solving.planner import Planner
    from marco_asp.world.maps import load_map
    from marco_asp.world.simulator import Pose

    done = _follow_process(
        "--map", "demo", "--start", "1", "--heading", "270", "--without", "cas_travel", "go on"
    )
    assert done.returncode == 0, done.stderr
    assert "clingo" not in done.stderr and "info:" not in done.stderr, done.stderr
    Planner(load_map("demo"), without=("cas_travel",)).solve(parse_text("go on"), Pose((7, 0), 270))
    assert any("travel_heading(K,H,T)" in m for m in grounding.clingo_messages())


def test_clingo_info_about_a_users_module_is_shown_once(tmp_path):
    """An atom that no rule defines, in the user's own module, is most often a typo."""
    rules = tmp_path / "my_rules"
    rules.mkdir()
    (rules / "variants.yaml").write_text("full: {base: full, add: [mine]}\n")
    (rules / "mine.lp").write_text(
        "% mine.lp -- a test module: a penalty for a travel that reads a misspelt atom\n"
        "penalty(K,mine,1) :- step(K,travel), trvael(K).\n"
    )
    done = _follow_process(
        "--map", "demo", "--start", "1", "--heading", "270", "--rules", str(rules), "go on"
    )
    assert done.returncode == 0, done.stderr
    shown = [ln for ln in done.stderr.splitlines() if "info: atom does not occur" in ln]
    assert len(shown) == 1 and "mine.lp:2:" in shown[0], done.stderr


def test_a_relaxed_travel_says_how_far_it_walks(capsys):
    """Demo map: from position 2 (0,5) facing north the grass hall ends after 2 segments
    at the corner (0,3); "five blocks" is relaxed there.  The cost's distance level is 0
    (a relaxed travel is charged in the penalty), the plan line says the 2 segments."""
    rc, out, err = follow(
        capsys, "--map", "demo", "--start", "2", "--heading", "0", "go forward five blocks"
    )
    assert rc == 0, err
    assert "  travel: (0, 5, 0) -> (0, 3, 0), 2 segments  (relaxed)" in out.splitlines()
    assert "actions: forward forward" in out
