"""Shared fixtures: the read-only development corpus and its maps.

The corpus lives outside the repository (``../shared/corpus`` from the repo root) and
must never be copied in.  A clone without it still runs the suite: every test that needs
the corpus takes it through the ``corpus_dir`` fixture (or the maps fixtures built on
it), which skips the test, saying where the corpus was looked for, when it is absent.
The rest of the suite uses invented sentences on small drawn maps and runs anywhere.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

REPO_ROOT = Path(__file__).resolve().parents[1]
CORPUS_DIR = REPO_ROOT.parent / "shared" / "corpus"


def need_corpus() -> Path:
    """The corpus folder, or skip the calling test, saying why, when it is absent: what
    the ``corpus_dir`` fixture returns, for tests that reach the corpus otherwise too."""
    if not (CORPUS_DIR / "sail").is_dir():
        pytest.skip(f"needs the SAIL corpus at {CORPUS_DIR} (beside the checkout): absent")
    return CORPUS_DIR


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
    """``../shared/corpus`` (holds ``sail/`` and ``oracle/``); the test is skipped, with
    the reason, where the corpus is absent."""
    return need_corpus()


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
