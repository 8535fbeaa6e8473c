#!/usr/bin/env python3
"""Write docs/families.md from the paraphrase families of tests/families/ (the suite's
data), so that the page and the tests never disagree:

    python3 scripts/families_table.py          # rewrite docs/families.md
    python3 scripts/families_table.py --check  # exit 1 if it is out of date
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))
DOC = ROOT / "docs" / "families.md"

HEAD = """# Paraphrase families

One meaning written at least five ways (all invented, none taken from the corpus), one
final pose: `tests/test_paraphrase_families.py` follows every member on a small drawn map
(`tests/asp_maps.py`, `tests/families/maps.py`) and on a development map, and each must
end where its family does (the place, and the heading where the meaning fixes it). A
member that fails is a reading to repair. This page is written from the suite's data
(`tests/families/`) by `python3 scripts/families_table.py`.

| family | meaning | drawn map: start -> end | development map: start -> end | served by |
|---|---|---|---|---|
"""


def text() -> str:
    from families import ALL

    rows, details = [], []
    for f in ALL:
        d, v = f.drawn, f.development
        rows.append(
            f"| {f.name} | {f.meaning} | {d.map} {d.start} -> {d.end} |"
            f" {v.map} {v.start} -> {v.end} | {f.serves} |"
        )
        details.append(f"\n## {f.name}\n\n{f.meaning}.\n")
        for where in (d, v):
            details.append(f"\n{where.map}, from {where.start} to {where.end}:\n")
            details.extend(f"- {m}" for m in where.members)
    return HEAD + "\n".join(rows) + "\n" + "\n".join(details) + "\n"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="only check that the page is current")
    args = ap.parse_args()
    new = text()
    if args.check:
        current = DOC.read_text(encoding="utf-8") if DOC.exists() else ""
        if current != new:
            print(f"{DOC} is out of date: run python3 scripts/families_table.py", file=sys.stderr)
            return 1
        return 0
    DOC.write_text(new, encoding="utf-8")
    print(f"wrote {DOC}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
