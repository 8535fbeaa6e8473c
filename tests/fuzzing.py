"""What the fuzzing suites share (tests/test_fuzz.py, tests/test_fuzz_guards.py): the
profile, hypothesis settings per property, the per-example bound and the report.

CI runs a fixed, derandomised profile (seeded, a fixed number of examples per
property); ``MARCO_ASP_FUZZ=long`` runs many more examples, and
``MARCO_ASP_FUZZ_EXAMPLES=N`` sets the count.  With ``MARCO_ASP_FUZZ_REPORT=FILE`` the
suites write, per property, the examples run and the slowest example's time, and the
peak memory seen (this process, solver children).

The map the fuzzed texts are followed on:

    (0,0) --blue-- (1,0) --brick-- (2,0)      position 1 at (0,0); a lamp at (2,0)
                     |
                   grass
                     |
                   (1,1)  a chair
"""

from __future__ import annotations

import json
import os
import resource
import time
from pathlib import Path

import pytest
from hypothesis import HealthCheck, settings

from marco_asp.errors import MarcoError

PROFILE = os.environ.get("MARCO_ASP_FUZZ", "ci")
_COUNTS = {
    "ci": {"text": 30, "map": 150, "corpus": 150, "cli": 25, "alias": 30, "entry": 120, "args": 40},
    "long": {
        "text": 600,
        "map": 3000,
        "corpus": 3000,
        "cli": 300,
        "alias": 600,
        "entry": 3000,
        "args": 800,
    },
}
#: a generous bound per example (the machine may be shared); the follower's own time
#: limit for a text is 2 s
BOUND_S = 20.0
MAX_ERROR_CHARS = 400

MAP_YAML = (
    "name: fuzz\nplaces:\n  - {at: [0, 0], position: 1}\n  - {at: [1, 0]}\n"
    "  - {at: [2, 0], object: lamp}\n  - {at: [1, 1], object: chair}\nsegments:\n"
    "  - {from: [0, 0], to: [1, 0], floor: blue}\n"
    "  - {from: [1, 0], to: [2, 0], floor: brick}\n"
    "  - {from: [1, 0], to: [1, 1], floor: grass}\n"
)

_STATS: dict[str, dict] = {}


def _examples(prop: str) -> int:
    return int(
        os.environ.get("MARCO_ASP_FUZZ_EXAMPLES") or _COUNTS.get(PROFILE, _COUNTS["ci"])[prop]
    )


def _settings(prop: str):
    return settings(
        max_examples=_examples(prop),
        derandomize=PROFILE == "ci",
        deadline=None,
        database=None,
        print_blob=True,
        suppress_health_check=[
            HealthCheck.too_slow,
            HealthCheck.filter_too_much,
            HealthCheck.data_too_large,
        ],
    )


class _Watch:
    """Times one example against the bound and keeps the property's figures."""

    def __init__(self, prop: str):
        self.prop = prop

    def __enter__(self):
        self.t0 = time.perf_counter()
        return self

    def __exit__(self, *exc):
        took = time.perf_counter() - self.t0
        s = _STATS.setdefault(self.prop, {"examples": 0, "worst_s": 0.0})
        s["examples"] += 1
        s["worst_s"] = round(max(s["worst_s"], took), 3)
        assert took < BOUND_S, f"{self.prop}: one example took {took:.1f} s"
        return False


def _one_line(exc: MarcoError) -> None:
    text = str(exc)
    assert "\n" not in text.strip(), text[:500]
    assert 0 < len(text) <= MAX_ERROR_CHARS, text[:500]
    assert "Traceback" not in text


def _tree(folder: Path) -> dict[str, tuple[int, int]]:
    return {
        str(p.relative_to(folder)): (p.stat().st_size, p.stat().st_mtime_ns)
        for p in folder.rglob("*")
        if p.is_file()
    }


@pytest.fixture(scope="module", autouse=True)
def fuzz_report():
    yield
    path = os.environ.get("MARCO_ASP_FUZZ_REPORT")
    if path:
        peak = {
            "self_max_rss_mb": round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, 1),
            "children_max_rss_mb": round(
                resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024, 1
            ),
        }
        Path(path).write_text(
            json.dumps({"profile": PROFILE, "properties": _STATS, **peak}, indent=1) + "\n",
            encoding="utf-8",
        )
