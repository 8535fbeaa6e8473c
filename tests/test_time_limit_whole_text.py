"""``--time-limit`` bounds a whole text (issue 23, defect 8): where the start heading is
unknown, the four headings tried share the text's one deadline; and so a given heading
never turns a text that gets a plan into "no plan".

Why it did: a long text is a chain of windows, and a window solved optimally from a
pose is remembered.  With the heading unknown each heading had the whole time limit,
and the later headings reached the poses of the earlier ones and found their windows
remembered, so they got further; a given heading had one time limit only, with nothing
remembered, and stopped at the deadline.

The solver is replaced by a model of that chain on a clock the test controls: the text
is a number of windows, each costs one second unless remembered, the first window
depends on the heading and the others are shared.  The map (only its places matter):

    (0,0) --blue-- (1,0)
"""

from __future__ import annotations

import pytest

from marco_asp.followers.asp import AspFollower
from marco_asp.solving.plan import Plan
from marco_asp.world.maps import parse_yaml_map

TINY_YAML = (
    "name: tiny\nplaces:\n  - {at: [0, 0], position: 1}\n  - {at: [1, 0]}\n"
    "segments:\n  - {from: [0, 0], to: [1, 0], floor: blue}\n"
)
LIMIT = 10.0


class ChainModel:
    """A solver whose time is the windows it has not solved before."""

    def __init__(self, follower: AspFollower, windows: int = 12):
        self.windows = windows
        self.now = 0.0
        self.memo: set = set()
        self.budgets: list[float] = []
        self.follower = follower

    def clock(self) -> float:
        return self.now

    def solve(self, planner, facts, start, mode=None, time_limit=None) -> Plan:
        budget = self.follower.config.time_limit if time_limit is None else time_limit
        self.budgets.append(budget)
        spent = 0.0
        for w in range(self.windows):
            window = (w, start.heading if w == 0 else None)
            if window in self.memo:
                continue
            if spent + 1.0 > budget:
                self.now += budget
                return Plan(status="no plan", final=start, timed_out=True, reason="time")
            spent += 1.0
            self.memo.add(window)
        self.now += spent
        return Plan(status="optimal", final=start, cost=[0, 0, 0])


@pytest.fixture
def follower(monkeypatch, tmp_path):
    f = AspFollower(time_limit=LIMIT, cache=False)
    m = parse_yaml_map(TINY_YAML, tmp_path / "tiny.yaml")
    model = ChainModel(f)
    monkeypatch.setattr(f, "solve", model.solve)
    import marco_asp.followers.asp as asp_module

    monkeypatch.setattr(asp_module.time, "monotonic", model.clock)
    return f, f.planner(m), model


def test_the_headings_tried_share_the_texts_time(follower):
    f, planner, model = follower
    f.plan_from(planner, [], (0, 0), None)
    assert model.now <= LIMIT + 0.1, model.budgets


@pytest.mark.parametrize("windows", [6, 9, 12, 20])
def test_a_given_heading_plans_whatever_the_unknown_heading_plans(follower, windows):
    f, planner, model = follower
    model.windows = windows
    start, unknown = f.plan_from(planner, [], (0, 0), None)
    assert unknown.ok == (windows <= LIMIT)  # within the limit, or not at all
    for heading in (0, 90, 180, 270):
        model.memo.clear()  # a new run: nothing remembered
        model.now = 0.0
        _, given = f.plan_from(planner, [], (0, 0), heading)
        assert given.ok or not unknown.ok, heading
