"""Drawn maps of the paraphrase families, beside those of tests/asp_maps.py.

``DRAWN`` names every drawn map a family may use.  A map added for a family is drawn in
a comment above its builder, as in tests/asp_maps.py.
"""

from __future__ import annotations

from asp_maps import comb, cross, hall, hook

DRAWN = {"comb": comb, "cross": cross, "hall": hall, "hook": hook}
