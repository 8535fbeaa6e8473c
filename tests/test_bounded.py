"""Issue 12, item 3: grounding and solving are bounded in time and memory, Ctrl-C is
honoured at once, and long texts are solved in windows of sentences.

The map, a corridor with a side hall:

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

from marco_asp.followers.asp import AspFollower
from marco_asp.maps import parse_yaml_map
from marco_asp.planner import JOINT_SENTENCES, JOINT_STEPS, sentence_windows, split_by_sentence
from marco_asp.simulator import Pose

MAP_YAML = ("name: corridor\nplaces:\n  - {at: [0, 0], position: 1}\n  - {at: [1, 0]}\n"
            "  - {at: [2, 0]}\n  - {at: [1, 1]}\nsegments:\n"
            "  - {from: [0, 0], to: [1, 0], floor: blue}\n"
            "  - {from: [1, 0], to: [2, 0], floor: blue}\n"
            "  - {from: [1, 0], to: [1, 1], floor: grass}\n")
RUNAWAY = "inf(0).\ninf(X+1) :- inf(X).\n"


@pytest.fixture
def corridor(tmp_path):
    path = tmp_path / "corridor.yaml"
    path.write_text(MAP_YAML, encoding="utf-8")
    return parse_yaml_map(MAP_YAML, path)


@pytest.fixture
def runaway_rules(tmp_path):
    rules = tmp_path / "rules"
    rules.mkdir()
    (rules / "inf.lp").write_text(RUNAWAY, encoding="utf-8")
    (rules / "variants.yaml").write_text("full: {base: full, add: [inf]}\n", encoding="utf-8")
    return rules


def test_item3_the_time_limit_covers_a_grounding_that_never_ends(corridor, runaway_rules):
    follower = AspFollower(rules=str(runaway_rules), time_limit=1.0, cache=False)
    planner = follower.planner(corridor)
    t0 = time.perf_counter()
    plan = follower.solve(planner, "sentence(1).\n", Pose((0, 0), 90))
    took = time.perf_counter() - t0
    assert not plan.ok and plan.stopped
    assert "time limit of 1 s" in plan.reason or "ground-size guard" in plan.reason
    assert took < 6, took
    # the next request gets a fresh solver process and is bounded again
    t0 = time.perf_counter()
    assert not follower.solve(planner, "sentence(1).\n", Pose((0, 0), 90)).ok
    assert time.perf_counter() - t0 < 6


def test_item3_the_ground_size_guard_stops_a_runaway_grounding(corridor, runaway_rules,
                                                              monkeypatch):
    from marco_asp import bounded

    monkeypatch.setattr(bounded, "MEMORY_BUDGET", 200 << 20)
    follower = AspFollower(rules=str(runaway_rules), time_limit=60.0, cache=False)
    planner = follower.planner(corridor)
    t0 = time.perf_counter()
    plan = follower.solve(planner, "sentence(1).\n", Pose((0, 0), 90))
    assert not plan.ok and "ground-size guard (200 MB)" in plan.reason, plan.reason
    assert time.perf_counter() - t0 < 30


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


@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs /proc")
def test_item3_ctrl_c_while_grounding_ends_follow_within_a_second(tmp_path, runaway_rules):
    import marco_asp

    (tmp_path / "corridor.yaml").write_text(MAP_YAML, encoding="utf-8")
    env = {**os.environ, "MARCO_ASP_CACHE": "off",
           "PYTHONPATH": str(Path(marco_asp.__file__).resolve().parents[1])}
    proc = subprocess.Popen(
        [sys.executable, "-m", "marco_asp.cli", "follow", "--map", str(tmp_path / "corridor.yaml"),
         "--start", "1", "--heading", "90", "--rules", str(runaway_rules), "--time-limit", "120",
         "turn left"], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=env,
        start_new_session=True)
    try:
        deadline = time.monotonic() + 60
        solver: set[int] = set()
        while not solver and time.monotonic() < deadline and proc.poll() is None:
            time.sleep(0.2)
            solver = _descendants(proc.pid)
        assert solver, "no solver process started"
        time.sleep(1.0)  # grounding is under way
        os.killpg(proc.pid, signal.SIGINT)  # what a terminal's Ctrl-C does
        t0 = time.monotonic()
        proc.wait(10)
        assert time.monotonic() - t0 < 1.5
        assert proc.returncode == 130
        err = proc.stderr.read().decode()
        assert "Traceback" not in err and "interrupted" in err, err
        time.sleep(0.3)
        assert not any(Path(f"/proc/{p}").exists() and
                       Path(f"/proc/{p}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
                       for p in solver), "the solver process outlived follow"
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()


def _facts(text: str) -> str:
    from marco_asp.language import parse_text

    return parse_text(text).facts_text()


def test_item3_a_long_text_is_solved_in_windows_with_the_pose_carried_across(corridor):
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


def test_item3_windows_chain_travel_across_their_boundary(corridor):
    # the window boundary falls inside a walk: each window starts where the last ended
    text = "Turn left. " * 20 + "Go forward one block. Turn around. Go forward one block."
    by_sentence = split_by_sentence(_facts(text))
    windows = sentence_windows(by_sentence)
    assert len(windows) >= 3
    follower = AspFollower(time_limit=30.0, cache=False)
    planner = follower.planner(corridor)
    plan = follower.solve(planner, _facts(text), Pose((0, 0), 90))
    assert plan.ok
    # 20 left turns from 90 face 90 again: forward to (1,0), around, back to (0,0)
    assert plan.final == Pose((0, 0), 270)


def test_item3_every_corpus_paragraph_is_one_window(corpus_dir):
    """The windows change nothing on the corpus: each paragraph is still solved jointly."""
    from marco_asp.corpus import load_corpus
    from marco_asp.language import parse_text

    for name in ("Paragraph.grid.xml", "Paragraph.l.xml"):
        for ins in load_corpus(corpus_dir / "sail" / name):
            facts = parse_text(ins.text).facts_text()
            windows = sentence_windows(split_by_sentence(facts), JOINT_STEPS, JOINT_SENTENCES)
            assert len(windows) == 1, ins.id


def test_item3_ctrl_c_reaches_python_while_clingo_grounds_in_process():
    """The static world is grounded in the follower's own process (once per map); a
    long grounding there is waited on in short joins, so Ctrl-C ends it at once."""
    import threading

    import clingo

    from marco_asp.bounded import interruptible

    def ground():
        ctl = clingo.Control(["-Wnone"])
        ctl.add("base", [], "n(1..3000). p(X,Y,Z) :- n(X), n(Y), Y < 30, n(Z), Z < 12.")
        ctl.ground([("base", [])])
        return "grounded"

    threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
    t0 = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        interruptible(ground)
    assert time.perf_counter() - t0 < 1.5
