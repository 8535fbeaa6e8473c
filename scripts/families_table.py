#!/usr/bin/env python3
"""Write docs/families.md from the paraphrase families of tests/families/ (the suite's
data), and the table of which rule modules and lexicon entries serve which families in
docs/results.md (between its two SERVES markers), so that the pages and the tests never
disagree:

    python3 scripts/families_table.py          # rewrite docs/families.md
    python3 scripts/families_table.py --check  # exit 1 if it is out of date
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))
DOC = ROOT / "docs" / "families.md"
RESULTS = ROOT / "docs" / "results.md"
SERVES_BEGIN = "<!-- serves: written by scripts/families_table.py -->"
SERVES_END = "<!-- end of serves -->"
#: a rule module, a lexicon file or a front-end module named in a family's "serves"
_SERVER = re.compile(r"\b(?:language/)?[a-z_]+\.(?:lp|yaml|py)\b")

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


def serves_table() -> str:
    """Rule modules, lexicon files and front-end modules, each with the families it serves
    (from the families' "serves" column)."""
    from families import ALL

    by: dict[str, list[str]] = {}
    for f in ALL:
        for name in dict.fromkeys(_SERVER.findall(f.serves)):
            by.setdefault(name, []).append(f.name)

    def kind(name: str) -> int:
        return {"lp": 0, "yaml": 1}.get(name.rsplit(".", 1)[1], 2)

    rows = [
        f"| `{n}` | {len(by[n])} | {'; '.join(by[n])} |"
        for n in sorted(by, key=lambda n: (kind(n), n))
    ]
    return (
        f"{SERVES_BEGIN}\n\n| rule module / lexicon file / front-end module | families |"
        " which |\n|---|---|---|\n" + "\n".join(rows) + f"\n\n{SERVES_END}"
    )


def results_text(current: str) -> str:
    """docs/results.md with its serves table rewritten (appended when missing)."""
    table = serves_table()
    if SERVES_BEGIN in current and SERVES_END in current:
        a = current.index(SERVES_BEGIN)
        b = current.index(SERVES_END) + len(SERVES_END)
        return current[:a] + table + current[b:]
    return current.rstrip("\n") + "\n\n" + table + "\n"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="only check that the page is current")
    args = ap.parse_args()
    results = RESULTS.read_text(encoding="utf-8")
    pages = {DOC: text(), RESULTS: results_text(results)}
    if args.check:
        stale = [
            str(path)
            for path, new in pages.items()
            if (path.read_text(encoding="utf-8") if path.exists() else "") != new
        ]
        if stale:
            print(
                f"{', '.join(stale)} out of date: run python3 scripts/families_table.py",
                file=sys.stderr,
            )
            return 1
        return 0
    for path, new in pages.items():
        path.write_text(new, encoding="utf-8")
        print(f"wrote {path}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
