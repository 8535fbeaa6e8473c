"""Grounding and solving are bounded in time and memory, Ctrl-C is honoured at once,
and long texts are solved in windows of sentences.

The map, a corridor with a side hall (tests/asp_maps.py, CORRIDOR):

    (0,0) --blue-- (1,0) --blue-- (2,0)        position 1 at (0,0)
                     |
                   grass
                     |
                   (1,1)
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from asp_maps import corridor_file
from marco_asp.followers.asp import AspFollower
from marco_asp.solving.planner import Planner
from marco_asp.solving.windows import (
    JOINT_SENTENCES,
    JOINT_STEPS,
    WINDOW_SENTENCES,
    WINDOW_STEPS,
    long_text_windows,
    sentence_windows,
    split_by_sentence,
)
from marco_asp.world.simulator import Pose

RUNAWAY = "inf(0).\ninf(X+1) :- inf(X).\n"
#: a grounding that runs for hours in a few MB (10^10 pairs tried, none kept): only the
#: time limit (or Ctrl-C) can end it, never the ground-size guard
ENDLESS = "n(1..100000).\nnever :- n(X), n(Y), X + Y < 0.\n"
#: what the hang guards below allow: far beyond any bound under test (so that a loaded
#: machine does not fail them) and far below the hours the grounding would take
HANG_GUARD = 120.0


@pytest.fixture
def corridor(tmp_path):
    return corridor_file(tmp_path)


def _rules(tmp_path, text: str) -> Path:
    rules = tmp_path / "rules"
    rules.mkdir()
    (rules / "inf.lp").write_text(text, encoding="utf-8")
    (rules / "variants.yaml").write_text("full: {base: full, add: [inf]}\n", encoding="utf-8")
    return rules


@pytest.fixture
def runaway_rules(tmp_path):
    return _rules(tmp_path, RUNAWAY)


@pytest.fixture
def endless_rules(tmp_path):
    return _rules(tmp_path, ENDLESS)


def _alive(pid: int) -> bool:
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def test_the_time_limit_covers_a_grounding_that_never_ends(corridor, endless_rules):
    """The grounding would run for hours in a few MB: the time limit alone ends it, by
    killing the solver process, and the next request is bounded again by a new one.
    (What is tested is which bound ended the grounding, not how fast: the wall time is
    only guarded against a hang.)"""
    follower = AspFollower(rules=str(endless_rules), time_limit=1.0, cache=False)
    planner = follower.planner(corridor)
    t0 = time.perf_counter()
    plan = follower.solve(planner, "sentence(1).\n", Pose((0, 0), 90))
    solver = follower._solvers[id(planner)]
    assert not plan.ok and plan.stopped
    assert plan.reason == "grounding and solving did not end within the time limit of 1 s"
    assert solver.pid is None  # the child was killed
    again = follower.solve(planner, "sentence(1).\n", Pose((0, 0), 90))
    assert again.stopped and again.reason == plan.reason
    assert time.perf_counter() - t0 < HANG_GUARD
    solver.stop()


def test_the_ground_size_guard_stops_a_runaway_grounding(corridor, runaway_rules, monkeypatch):
    """With a time limit of an hour, only the guard can have ended it."""
    from marco_asp.solving import bounded

    monkeypatch.setattr(bounded, "MEMORY_BUDGET", 200 << 20)
    follower = AspFollower(rules=str(runaway_rules), time_limit=3600.0, cache=False)
    planner = follower.planner(corridor)
    plan = follower.solve(planner, "sentence(1).\n", Pose((0, 0), 90))
    assert not plan.ok and plan.stopped
    assert plan.reason == "grounding exceeded the ground-size guard (200 MB)", plan.reason


def _descendants(pid: int) -> set[int]:
    kids = set()
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                ppid = int((entry / "stat").read_text().rsplit(")", 1)[1].split()[1])
            except (OSError, IndexError, ValueError):
                continue
            if ppid == pid:
                kids.add(int(entry.name))
    return kids


def _forks(pid: int) -> set[int]:
    """The children of ``pid`` that are forks of it (the solver process), not programs
    it runs for a moment (git, for the run record)."""

    def cmdline(p: int) -> bytes:
        try:
            return Path(f"/proc/{p}/cmdline").read_bytes()
        except OSError:
            return b""

    own = cmdline(pid)
    return {p for p in _descendants(pid) if own and cmdline(p) == own}


@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs /proc")
def test_ctrl_c_while_grounding_ends_follow(tmp_path, endless_rules):
    """Ctrl-C during a grounding that would take hours (time limit: an hour) ends
    follow with exit 130, one line and no traceback, and the solver process goes too.
    The interrupt is honoured at once by design (0.1 s polls); the test checks that it
    is honoured, with a hang guard, not how fast a loaded machine gets there."""
    import marco_asp

    corridor_file(tmp_path)
    env = {
        **os.environ,
        "MARCO_ASP_CACHE": "off",
        "PYTHONPATH": str(Path(marco_asp.__file__).resolve().parents[1]),
    }
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "marco_asp.cli",
            "follow",
            "--map",
            str(tmp_path / "corridor.yaml"),
            "--start",
            "1",
            "--heading",
            "90",
            "--rules",
            str(endless_rules),
            "--time-limit",
            "3600",
            "turn left",
        ],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        env=env,
        start_new_session=True,
    )
    try:
        deadline = time.monotonic() + 60
        solver: set[int] = set()
        while not solver and time.monotonic() < deadline and proc.poll() is None:
            time.sleep(0.2)
            # still a fork of follow half a second later: the solver, not a program
            # (git) caught between its fork and its exec
            candidates = _forks(proc.pid)
            time.sleep(0.5)
            solver = candidates & _forks(proc.pid)
        assert solver, "no solver process started"
        time.sleep(1.0)  # grounding is under way
        assert proc.poll() is None and all(_alive(p) for p in solver)
        os.killpg(proc.pid, signal.SIGINT)  # what a terminal's Ctrl-C does
        proc.wait(HANG_GUARD)
        assert proc.returncode == 130
        err = proc.stderr.read().decode()
        assert "Traceback" not in err and "interrupted" in err, err
        deadline = time.monotonic() + HANG_GUARD  # the child is reaped by follow or init
        while any(_alive(p) for p in solver) and time.monotonic() < deadline:
            time.sleep(0.1)
        assert not any(_alive(p) for p in solver), "the solver process outlived follow"
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()


def _facts(text: str) -> str:
    from marco_asp.language import parse_text

    return parse_text(text).facts_text()


def test_a_long_text_is_solved_in_windows_with_the_pose_carried_across(corridor):
    # 41 sentences: more than one window; 41 left turns end facing 90 - 41*90 = 0 (mod 360)
    text = "Turn left. " * 41
    by_sentence = split_by_sentence(_facts(text))
    assert len(sentence_windows(by_sentence, JOINT_STEPS, JOINT_SENTENCES)) > 1
    follower = AspFollower(time_limit=30.0, cache=False)
    planner = follower.planner(corridor)
    plan = follower.solve(planner, _facts(text), Pose((1, 0), 90))
    assert plan.ok, plan.reason
    assert [st.sentence for st in plan.steps] == list(range(1, 42))
    assert plan.final == Pose((1, 0), (90 - 41 * 90) % 360)


def test_windows_chain_travel_across_their_boundary(corridor):
    # the window boundary falls inside a walk: each window starts where the last ended
    text = "Turn left. " * 20 + "Go forward one block. Turn around. Go forward one block."
    by_sentence = split_by_sentence(_facts(text))
    windows = long_text_windows(by_sentence)
    assert len(windows) >= 3
    follower = AspFollower(time_limit=30.0, cache=False)
    planner = follower.planner(corridor)
    plan = follower.solve(planner, _facts(text), Pose((0, 0), 90))
    assert plan.ok
    # 20 left turns from 90 face 90 again: forward to (1,0), around, back to (0,0)
    assert plan.final == Pose((0, 0), 270)


def test_a_window_is_sized_by_the_steps_that_move(corridor):
    """Sentences that only check a view or declare the goal ride along with their
    neighbours; a run of sentences without a step starts no window of its own."""
    checks = "You should see a wall in front of you. This is position 1. " * 6
    text = ("Turn left. " * WINDOW_SENTENCES + checks + "Zorp blick. " * 3) * 3
    windows = long_text_windows(split_by_sentence(_facts(text)))
    assert len(windows) == 3
    assert all(
        sum(1 for f in part if type(f).__name__ == "Step" and f.kind == "turn") == WINDOW_SENTENCES
        for _, part in windows
    )
    assert WINDOW_STEPS >= WINDOW_SENTENCES


def test_windows_are_numbered_from_one_and_a_repeated_window_is_solved_once(corridor, monkeypatch):
    """Each window is grounded with its sentences numbered from 1 (so that windows far
    into a text make no new clingo symbols), the plan keeps the text's numbers, and the
    same window from the same pose is solved once: 40 left turns are 10 windows of 4
    turns, each ending where it began."""
    planner = Planner(corridor, time_limit=30.0)
    seen = []
    real = planner.solve_from

    def spy(symbols, start, deadline):
        seen.append(sorted(sym.arguments[0].number for sym in symbols if sym.name == "sentence"))
        return real(symbols, start, deadline)

    monkeypatch.setattr(planner, "solve_from", spy)
    plan = planner.solve(_facts("Turn left. " * 40 + "This is position 1."), Pose((1, 0), 90))
    assert plan.ok and plan.status == "optimal", plan.reason
    # numbered from 1; solved once, the rest remembered; the last window has the
    # declaring sentence too (it does not move)
    assert seen == [[1, 2, 3, 4], [1, 2, 3, 4, 5]]
    assert [st.sentence for st in plan.steps] == list(range(1, 42))
    assert plan.final == Pose((1, 0), 90) and plan.declared
    assert len(plan.cost) == 3 and plan.cost[2] == 40  # a turn costs 1 at level 0, 40 turns


def test_a_text_without_steps_solves_nothing(corridor, monkeypatch):
    planner = Planner(corridor, time_limit=30.0)
    monkeypatch.setattr(planner, "solve_from", lambda *a: pytest.fail("solved"))
    monkeypatch.setattr(planner, "_solve_one", lambda *a: pytest.fail("solved"))
    plan = planner.solve(_facts("Zorp blick. " * (JOINT_SENTENCES + 5)), Pose((1, 0), 90))
    assert plan.ok and not plan.steps and plan.final == Pose((1, 0), 90)


def test_every_corpus_paragraph_is_one_window(corpus_dir):
    """The windows change nothing on the corpus: each paragraph is still solved jointly."""
    from marco_asp.language import parse_text
    from marco_asp.world.corpus import load_corpus

    for name in ("Paragraph.grid.xml", "Paragraph.l.xml"):
        for ins in load_corpus(corpus_dir / "sail" / name):
            facts = parse_text(ins.text).facts_text()
            windows = sentence_windows(split_by_sentence(facts), JOINT_STEPS, JOINT_SENTENCES)
            assert len(windows) == 1, ins.id


def test_ctrl_c_reaches_python_while_clingo_grounds_in_process():
    """The static world is grounded in the follower's own process (once per map); a
    long grounding there is waited on in short joins, so Ctrl-C ends the wait while
    clingo is still grounding.  The grounding is held open by the test (a term that
    calls back into Python and blocks), so "still grounding" is a fact, not a race."""
    import threading

    import clingo

    from marco_asp.solving.bounded import interruptible

    release, grounded = threading.Event(), threading.Event()

    class Context:
        def hold(self, x):
            release.wait(HANG_GUARD)
            return x

    def ground():
        ctl = clingo.Control(["-Wnone"])
        ctl.add("base", [], "p(@hold(1)).")
        ctl.ground([("base", [])], context=Context())
        grounded.set()
        return "grounded"

    threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
    try:
        with pytest.raises(KeyboardInterrupt):
            interruptible(ground)
        assert not grounded.is_set()  # interrupted while clingo was grounding
    finally:
        release.set()
    assert grounded.wait(HANG_GUARD)  # and the grounding itself was sound
