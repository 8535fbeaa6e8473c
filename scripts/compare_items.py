#!/usr/bin/env python3
"""Compare the plans of two evaluation reports (``evaluate --json``): every run of every
item must have the same final pose and the same actions (action, from, implicit,
sentence, step).  Prints the differences and exits 1 when there are any:

    python3 scripts/compare_items.py /work/baseline/s.json s.json
"""

from __future__ import annotations

import argparse
import json
import sys


def _runs(report: dict) -> dict:
    out = {}
    for it in report["items"]:
        for run in it["runs"]:
            out[(it["file"].split("/")[-1], it["id"], tuple(run["start"]))] = (it["text"], run)
    return out


def compare(old: dict, new: dict) -> list[str]:
    a, b = _runs(old), _runs(new)
    diffs = []
    for key in sorted(set(a) | set(b)):
        if key not in a or key not in b:
            diffs.append(f"{key}: only in {'new' if key in b else 'old'}")
            continue
        (text, ra), (_, rb) = a[key], b[key]
        for part in ("final", "actions"):
            if ra[part] != rb[part]:
                diffs.append(
                    f"{key} {text[:70]!r}: {part} differs: {ra[part] if part == 'final' else len(ra[part])} "
                    f"-> {rb[part] if part == 'final' else len(rb[part])}"
                )
    return diffs


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("old")
    ap.add_argument("new")
    args = ap.parse_args(argv)
    with open(args.old, encoding="utf-8") as f:
        old = json.load(f)
    with open(args.new, encoding="utf-8") as f:
        new = json.load(f)
    diffs = compare(old, new)
    for d in diffs:
        print(d)
    n = sum(len(it["runs"]) for it in new["items"])
    print(f"{n} runs compared, {len(diffs)} differ")
    return 1 if diffs else 0


if __name__ == "__main__":
    sys.exit(main())
