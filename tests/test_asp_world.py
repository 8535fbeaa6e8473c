"""asp/world.lp on hand-made maps: poses, how many paths leave a place, straight halls.

Maps and their drawings: tests/asp_maps.py.
"""

from __future__ import annotations

import pytest

from asp_facts import atoms, p
from asp_maps import CX, A, B, C, D, E, F, cross, hook


@pytest.fixture(scope="module")
def hook_atoms():
    return atoms(hook(), ("world",))


def test_every_place_has_four_poses(hook_atoms):
    poses = {a for a in hook_atoms if a.startswith("pose(")}
    assert len(poses) == 6 * 4
    for place in (A, B, C, D, E, F):
        for h in (0, 90, 180, 270):
            assert f"pose({p(place)},{h})" in hook_atoms


@pytest.mark.parametrize("place, n", [(A, 2), (B, 2), (C, 3), (D, 1), (E, 1), (F, 1)])
def test_open_paths_counts_the_paths_leaving_a_place(hook_atoms, place, n):
    assert f"open_paths({p(place)},{n})" in hook_atoms
    # exactly one count per place
    assert sum(a.startswith(f"open_paths({p(place)},") for a in hook_atoms) == 1


def test_open_paths_four_way():
    assert f"open_paths({p(CX)},4)" in atoms(cross(), ("world",))


@pytest.mark.parametrize(
    "place, is_straight",
    [
        (A, False),  # corner: east and south
        (B, True),  # west and east
        (C, True),  # west and east (plus the side path south)
        (D, False),
        (E, False),
        (F, False),  # dead ends
    ],
)
def test_straight_needs_two_opposite_paths(hook_atoms, place, is_straight):
    assert (f"straight({p(place)})" in hook_atoms) is is_straight
