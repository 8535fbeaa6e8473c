"""The tables of an evaluation report: success by map, by director and by mean human
rating (:func:`summary_rows`, recomputed from any subset of items: the ablation uses
that), printed as text (:func:`format_tables`) or Markdown (:func:`format_markdown`), and
the lines about crashed runs and the cluster."""

from __future__ import annotations

import json

from .protocol import RATING_BINS, TASK_TITLES, TASKS, rating_bin


def _mean(values) -> float:
    values = list(values)
    return sum(values) / len(values) if values else 0.0


def summary_rows(items: list[dict]) -> dict:
    """The report's ``summary``, ``by_director`` and ``by_rating`` rows for ``items``."""
    summary, by_director, by_rating = [], [], []
    for task in TASKS:
        task_items = [it for it in items if it["task"] == task]
        if not task_items:
            continue
        maps = sorted({it["map"] for it in task_items}) + ["all"]

        def pick(rows, m):
            return rows if m == "all" else [it for it in rows if it["map"] == m]

        for m in maps:
            sel = pick(task_items, m)
            summary.append(
                {
                    "task": task,
                    "map": m,
                    "n": len(sel),
                    "success": _mean(it["success"] for it in sel),
                }
            )
        for director in sorted({it["director"] for it in task_items}):
            d_items = [it for it in task_items if it["director"] == director]
            for m in maps:
                sel = pick(d_items, m)
                if sel:
                    by_director.append(
                        {
                            "task": task,
                            "map": m,
                            "director": director,
                            "n": len(sel),
                            "success": _mean(it["success"] for it in sel),
                        }
                    )
        rated = [it for it in task_items if rating_bin(it.get("rating")) is not None]
        for name, _, _ in RATING_BINS:
            b_items = [it for it in rated if rating_bin(it["rating"]) == name]
            for m in maps:
                sel = pick(b_items, m)
                if sel:
                    hs = [it["human_success"] for it in sel if it.get("human_success") is not None]
                    by_rating.append(
                        {
                            "task": task,
                            "map": m,
                            "bin": name,
                            "n": len(sel),
                            "success": _mean(it["success"] for it in sel),
                            "human_success": _mean(hs) if hs else None,
                        }
                    )
    return {"summary": summary, "by_director": by_director, "by_rating": by_rating}


def _pct(x: float | None) -> str:
    return "-" if x is None else f"{100 * x:.1f}%"


def _tables(report: dict) -> list[tuple[str, list[str], list[list[str]]]]:
    """(title, header, rows) of every table in the report."""
    tables = []
    for task in TASKS:
        rows = [r for r in report["summary"] if r["task"] == task]
        if not rows:
            continue
        title = TASK_TITLES[task]
        tables.append(
            (
                f"{title} by map",
                ["map", "n", "success"],
                [[r["map"], str(r["n"]), _pct(r["success"])] for r in rows],
            )
        )
        maps = [r["map"] for r in rows]
        d_rows = [r for r in report["by_director"] if r["task"] == task]
        cells = {(r["director"], r["map"]): r for r in d_rows}
        directors = sorted({r["director"] for r in d_rows})
        body = []
        for d in directors + ["all"]:
            line = [d or "?"]
            for m in maps:
                r = cells.get((d, m)) if d != "all" else next(x for x in rows if x["map"] == m)
                line.append(f"{_pct(r['success'])} ({r['n']})" if r else "-")
            body.append(line)
        tables.append((f"{title} by director: success (n)", ["director"] + maps, body))
        b_rows = [r for r in report["by_rating"] if r["task"] == task and r["map"] == "all"]
        if b_rows:
            tables.append(
                (
                    f"{title} by mean human rating (x < rating <= y)",
                    ["rating", "n", "success", "human success"],
                    [
                        [r["bin"], str(r["n"]), _pct(r["success"]), _pct(r["human_success"])]
                        for r in b_rows
                    ],
                )
            )
    return tables


def format_tables(report: dict) -> str:
    out = [
        f"follower {report['follower']}"
        + (f" {json.dumps(report['options'], sort_keys=True)}" if report["options"] else "")
        + f", {len(report['items'])} instructions, {report['timing']['wall_s']:.1f} s"
    ]
    for title, header, rows in _tables(report):
        widths = [max(len(str(c)) for c in col) for col in zip(header, *rows)]
        out.append("")
        out.append(title)
        for line in [header] + rows:
            out.append(
                "  "
                + "  ".join(
                    c.ljust(w) if i == 0 else c.rjust(w)
                    for i, (c, w) in enumerate(zip(line, widths))
                )
            )
    if report.get("cluster"):
        out += ["", cluster_line(report["cluster"])]
    out += _error_lines(report)
    return "\n".join(out)


def cluster_line(c: dict) -> str:
    """Where the runs ran and how many a lost worker made Dask run again."""
    return (
        f"cluster {c['address']}: {c['workers']} workers, {c['batches']} batches; "
        f"{c['lost_workers']} worker(s) lost, {c['retried_batches']} batches "
        f"({c['retried_runs']} runs) retried"
    )


def crashed_runs(items) -> int:
    """How many runs crashed: the follower failed with an error (followers.ERROR_KINDS
    "crash") rather than carrying out the instruction or finding no plan for it."""
    return sum(1 for it in items for r in it["runs"] if r.get("error_kind") == "crash")


def crash_note(crashed: int, command: str = "evaluate") -> str:
    """The line a command prints on stderr (and exits 3 with) when runs crashed."""
    return (
        f"marco-asp {command}: {crashed} run(s) crashed (the follower failed with an error;"
        " they count as failures in the tables, and the report lists them)"
    )


def _error_lines(report: dict, shown: int = 10) -> list[str]:
    """A count of runs that ended with an error and the first few, one item a line."""
    errors = sum(1 for it in report["items"] for r in it["runs"] if r["error"])
    if not errors:
        return []
    crashed = crashed_runs(report["items"])
    lines = [
        "",
        f"{errors} run(s) ended with an error"
        + (f", {crashed} of them a crash" if crashed else "")
        + " (all are in the JSON report's runs):",
    ]
    failed = [it for it in report["items"] if any(r["error"] for r in it["runs"])]
    for it in failed[:shown]:
        runs = [r for r in it["runs"] if r["error"]]
        lines.append(
            f"  {it['task']} {it['map']} {it['id']} ({len(runs)} of {len(it['runs'])}"
            f" runs): {runs[0]['error']}"
        )
    if len(failed) > shown:
        lines.append(f"  ... and {len(failed) - shown} more item(s)")
    return lines


def format_markdown(report: dict) -> str:
    out = [f"# Evaluation: follower `{report['follower']}`", ""]
    if report["options"]:
        out += [f"Options: `{json.dumps(report['options'], sort_keys=True)}`", ""]
    out += ["Files: " + ", ".join(f"`{f}`" for f in report["files"]), ""]
    for title, header, rows in _tables(report):
        out += [
            f"## {title[0].upper()}{title[1:]}",
            "",
            "| " + " | ".join(header) + " |",
            "|" + "|".join("---" if i == 0 else "---:" for i in range(len(header))) + "|",
        ]
        out += ["| " + " | ".join(line) + " |" for line in rows]
        out.append("")
    return "\n".join(out)
