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
