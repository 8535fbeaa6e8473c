"""A long text's chain of windows solved on two processes gives the plan one process
gives (marco_asp/solving/split_chain.py).

The map, a corridor with a side hall (tests/asp_maps.py, CORRIDOR):

    (0,0) --blue-- (1,0) --blue-- (2,0)        position 1 at (0,0)
                     |
                   grass
                     |
                   (1,1)
"""

from __future__ import annotations

import random
import time

import pytest

from asp_maps import corridor_file
from marco_asp.followers.asp import AspFollower
from marco_asp.language import parse_text
from marco_asp.solving import split_chain
from marco_asp.solving.planner import Planner
from marco_asp.solving.windows import long_text_windows, split_by_sentence
from marco_asp.world.simulator import Pose

SENTENCES = (
    "Turn left.",
    "Turn right.",
    "Turn around.",
    "Go forward one block.",
    "Go to the end of the hall.",
    "Walk down the blue hall.",
    "Take the grass hall.",
)
START = Pose((1, 0), 90)


@pytest.fixture
def corridor(tmp_path):
    return corridor_file(tmp_path)


def _text(sentences: int, seed: int = 7) -> str:
    """Invented route text: ``sentences`` moves drawn from SENTENCES (no two windows
    alike, so that the windows' memo does not do the helper's work)."""
    rng = random.Random(seed)
    return " ".join(rng.choice(SENTENCES) for _ in range(sentences))


def _solve(corridor, text: str, workers: int, monkeypatch=None, solved=None):
    planner = Planner(corridor, time_limit=60.0)
    planner.chain_workers = workers
    if solved is not None:
        real = split_chain.solve_window

        def counting(pl, s, part, pose, deadline):
            solved.append(s)  # in this process only: the helper has its own list
            return real(pl, s, part, pose, deadline)

        monkeypatch.setattr(split_chain, "solve_window", counting)
    return planner.solve(parse_text(text), START)


def _same(a, b) -> None:
    assert a.ok and b.ok, (a.reason, b.reason)
    assert [(st.term, st.begin, st.end) for st in a.steps] == [
        (st.term, st.begin, st.end) for st in b.steps
    ]
    assert (a.final, a.cost, a.chosen) == (b.final, b.cost, b.chosen)


def test_two_processes_give_the_plan_of_one_and_share_the_windows(corridor, monkeypatch):
    text = _text(100)
    windows = long_text_windows(split_by_sentence(parse_text(text).facts()))
    assert len(windows) >= 2 * split_chain.MIN_STRETCH
    alone = _solve(corridor, text, workers=1)

    class Finished(split_chain._Helper):
        """A helper that has solved its stretch before the chain asks it (as when it
        is faster): what it gives is then the same on any machine."""

        def plan_of(self, j, pose, deadline):
            while not self.done and time.perf_counter() < deadline:
                self._take(deadline - time.perf_counter())
            return super().plan_of(j, pose, deadline)

    monkeypatch.setattr(split_chain, "_Helper", Finished)
    solved: list[int] = []
    split = _solve(corridor, text, workers=2, monkeypatch=monkeypatch, solved=solved)
    _same(alone, split)
    # the helper solved some windows that this process then took as they were
    assert len(solved) < len(windows)


def test_a_helper_that_fails_leaves_its_windows_to_the_caller(corridor, monkeypatch):
    def broken(*args):
        raise RuntimeError("the helper breaks")

    text = _text(100, seed=11)
    alone = _solve(corridor, text, workers=1)
    monkeypatch.setattr(split_chain, "_solve_ahead", broken)
    _same(alone, _solve(corridor, text, workers=2))


def test_a_helper_plan_from_another_pose_is_not_taken(corridor, monkeypatch):
    """The helper starts from a guess; its windows are taken only where it began them
    from the pose the chain is at.  Guessing the opposite heading for a text of turns
    only, the helper's chain never meets the true one: every window is solved here."""

    class FacingBack(split_chain._Helper):
        def __init__(self, planner, parts, begin, guess, deadline):
            back = Pose(guess.place, (guess.heading + 180) % 360)
            super().__init__(planner, parts, begin, back, deadline)

    text = " ".join(["Turn left.", "Turn left.", "Turn right."] * 30)
    windows = long_text_windows(split_by_sentence(parse_text(text).facts()))
    alone = _solve(corridor, text, workers=1)
    monkeypatch.setattr(split_chain, "_Helper", FacingBack)
    solved: list[int] = []
    split = _solve(corridor, text, workers=2, monkeypatch=monkeypatch, solved=solved)
    _same(alone, split)
    assert len(solved) == len(windows)


def test_short_texts_are_not_split(corridor, monkeypatch):
    monkeypatch.setattr(split_chain, "_Helper", lambda *a: pytest.fail("a helper was started"))
    text = _text(2 * split_chain.MIN_STRETCH)  # about half as many windows
    assert _solve(corridor, text, workers=2).ok


def test_the_solver_process_gives_the_plan_of_one_process(corridor):
    """The command line's way: the solver process (bounded.py) splits the chain across
    the CPUs it may use (two on the project's machines)."""
    text = _text(100, seed=5)
    follower = AspFollower(time_limit=60.0, cache=False)
    through = follower.solve(follower.planner(corridor), parse_text(text).facts(), START)
    _same(_solve(corridor, text, workers=1), through)
