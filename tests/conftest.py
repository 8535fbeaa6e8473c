"""Shared fixtures: the read-only development corpus and its maps.

The corpus lives outside the repository (``../shared/corpus`` from the repo root) and
must never be copied in.  Tests that need it fail loudly when it is missing rather than
being skipped silently, since every developer machine and CI has it.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

REPO_ROOT = Path(__file__).resolve().parents[1]
CORPUS_DIR = REPO_ROOT.parent / "shared" / "corpus"


@pytest.fixture(scope="session", autouse=True)
def private_cache(tmp_path_factory):
    """Every test (and every command a test runs in a subprocess) caches results in a
    temporary folder, never in the user's real cache folder."""
    folder = tmp_path_factory.mktemp("marco-asp-cache")
    saved = os.environ.get("MARCO_ASP_CACHE")
    os.environ["MARCO_ASP_CACHE"] = str(folder)
    yield folder
    if saved is None:
        os.environ.pop("MARCO_ASP_CACHE", None)
    else:
        os.environ["MARCO_ASP_CACHE"] = saved


@pytest.fixture(scope="session")
def corpus_dir() -> Path:
    """``../shared/corpus`` (holds ``sail/`` and ``oracle/``)."""
    assert CORPUS_DIR.is_dir(), f"corpus not found at {CORPUS_DIR}"
    return CORPUS_DIR


@pytest.fixture(scope="session")
def maps_dir(corpus_dir: Path) -> Path:
    """The SAIL maps folder (``map-grid.xml``, ``map-l.xml``)."""
    return corpus_dir / "sail" / "maps"


@pytest.fixture(scope="session")
def grid_map(maps_dir: Path):
    from marco_asp.world.maps import find_map

    return find_map("grid", maps_dir)


@pytest.fixture(scope="session")
def l_map(maps_dir: Path):
    from marco_asp.world.maps import find_map

    return find_map("l", maps_dir)


# -- planners on the small drawn maps of asp_maps.py ---------------------------------------
# (strict rules: asp_facts.STRICT; one planner per test module, as each module had its own)


def _strict_planner(make_map):
    from asp_facts import STRICT
    from marco_asp.solving.planner import Planner

    return Planner(make_map(), without=STRICT)


@pytest.fixture(scope="module")
def on_comb():
    from asp_maps import comb

    return _strict_planner(comb)


@pytest.fixture(scope="module")
def on_cross():
    from asp_maps import cross

    return _strict_planner(cross)


@pytest.fixture(scope="module")
def on_hook():
    from asp_maps import hook

    return _strict_planner(hook)


@pytest.fixture(scope="module")
def on_branch():
    from asp_maps import branch

    return _strict_planner(branch)
