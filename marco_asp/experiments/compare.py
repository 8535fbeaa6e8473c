"""Comparing two evaluation runs instruction by instruction (``marco-asp compare``).

The loop this serves: edit a rule module, run ``evaluate --rules DIR --json NEW.json``,
and ask what the edit won and lost against ``BASE.json``.  Instructions are paired by
(corpus file name, item id, start pose); each side's success is the mean over the start
headings, as everywhere.  The test is the one ``ablate`` uses (:func:`stats.paired_test`,
the exact sign-flip test over instructions), so ``compare full.json variant.json`` gives
the p-value that ``ablate`` reports for the same pair.

Two runs are comparable only when they ran the same corpus files, the same instructions
and the same start headings of each (the protocol); anything else is refused with one
line.  Differences of follower or options (variant, modules and their digests, front
end, ...) are allowed (they are what is being compared) and listed.

:func:`compare_reports` is pure (reports in, a JSON-able result out); the formatters
and :func:`build_html` only read its result and the two reports.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from pathlib import Path

from ..errors import MarcoError
from ..io.atomic import write_text
from ..replay.render import DASHES, render_svg, role_trace
from ..world.maps import find_map
from . import stats
from .pages import (
    CSS,
    actions_table,
    escape,
    inline_svg,
    plan_pre,
    pose_text,
    resolve_maps_dir,
    run_plan_lines,
    walked_poses,
)

ALL = "all"
TEXT_WIDTH = 90  # characters of instruction text kept in the won/lost lists


def _names(report: Mapping) -> list[str]:
    return sorted({Path(str(f)).name for f in report.get("files") or ()})


def _headings(item: Mapping) -> list:
    return sorted((r.get("start") or [None, None, None])[2] for r in item.get("runs") or ())


def check_comparable(
    base: Mapping, new: Mapping, base_name: str = "BASE", new_name: str = "NEW"
) -> None:
    """MarcoError (one line) unless both runs follow the same protocol on the same corpus."""
    where = f"{new_name} is not comparable with {base_name}"
    if _names(base) != _names(new):
        raise MarcoError(
            f"{where}: different corpus files ({', '.join(_names(base)) or '-'}"
            f" vs {', '.join(_names(new)) or '-'})"
        )
    b_items = {stats.item_key(it): it for it in base.get("items", ())}
    n_items = {stats.item_key(it): it for it in new.get("items", ())}
    missing = [k for k in b_items if k not in n_items] + [k for k in n_items if k not in b_items]
    if missing:
        f, i, _ = missing[0]
        raise MarcoError(
            f"{where}: {len(missing)} instruction(s) in only one of them (first:"
            f" {f} {i}; {len(b_items)} vs {len(n_items)} instructions: was --limit"
            " different?)"
        )
    for k, it in b_items.items():
        other = n_items[k]
        if it.get("task") != other.get("task") or _headings(it) != _headings(other):
            raise MarcoError(
                f"{where}: protocol differs on {k[0]} {k[1]} (start headings "
                f"{_headings(it)} vs {_headings(other)})"
            )


def _flatten(value, prefix: str = "") -> dict[str, object]:
    if isinstance(value, Mapping):
        out: dict[str, object] = {}
        for k, v in value.items():
            out.update(_flatten(v, f"{prefix}.{k}" if prefix else str(k)))
        return out
    return {prefix: value}


def option_differences(base: Mapping, new: Mapping) -> list[str]:
    """'key: base -> new' for the follower and every option (nested ones dotted) that differ."""
    a = {"follower": base.get("follower"), **_flatten(base.get("options") or {})}
    b = {"follower": new.get("follower"), **_flatten(new.get("options") or {})}
    out = []
    for k in sorted(set(a) | set(b)):
        if a.get(k) != b.get(k):
            out.append(
                f"{k}: {trim(str(a.get(k, '(unset)')), 40)} -> {trim(str(b.get(k, '(unset)')), 40)}"
            )
    return out


def trim(text: str | None, width: int = TEXT_WIDTH) -> str:
    """One line of at most ``width`` characters (whitespace folded, '…' where cut)."""
    flat = re.sub(r"\s+", " ", text or "").strip()
    return flat if len(flat) <= width else flat[: width - 1].rstrip() + "…"


def _group(task: str, map_name: str, director: str, keys: Sequence, b: Mapping, n: Mapping) -> dict:
    test = stats.paired_test(n, b, keys)
    count = len(keys)
    base_s = sum(b[k] for k in keys) / count if count else 0
    new_s = sum(n[k] for k in keys) / count if count else 0
    return {
        "task": task,
        "map": map_name,
        "director": director,
        "n": count,
        "base": float(base_s),
        "new": float(new_s),
        "difference": float(new_s - base_s),
        "won": test["won"],
        "lost": test["lost"],
        "p": test["p"],
    }


def _flip(item: Mapping, b, n) -> dict:
    return {
        "file": Path(str(item.get("file"))).name,
        "id": item.get("id"),
        "start": item.get("start"),
        "task": item.get("task"),
        "map": item.get("map"),
        "director": item.get("director"),
        "text": trim(item.get("text")),
        "base": float(b),
        "new": float(n),
    }


def compare_reports(
    base: Mapping, new: Mapping, base_name: str = "BASE", new_name: str = "NEW"
) -> dict:
    """The comparison of ``new`` against ``base`` (see the module doc)::

    {"base": {"path", "follower", "options"}, "new": {...},
     "option_differences": ["variant: full -> no_implicit_travel", ...],
     "test": {stats.paired_test over all instructions, "unit": "instruction"},
     "groups": [{"task", "map", "director", "n", "base", "new", "difference",
                 "won", "lost", "p"}, ...],    per map (director "all"), per director
     "won": [{"file", "id", "start", "task", "map", "director", "text", "base",
              "new"}, ...], "lost": [...]}
    """
    check_comparable(base, new, base_name, new_name)
    b = stats.instruction_outcomes(base)
    n = stats.instruction_outcomes(new)
    items = list(base.get("items", ()))
    groups = []
    for task in ("single", "paragraph"):
        t_items = [it for it in items if it.get("task") == task]
        if not t_items:
            continue
        for m in sorted({str(it.get("map")) for it in t_items}) + [ALL]:
            keys = [stats.item_key(it) for it in t_items if m == ALL or str(it.get("map")) == m]
            groups.append(_group(task, m, ALL, keys, b, n))
        for d in sorted({str(it.get("director")) for it in t_items}):
            keys = [stats.item_key(it) for it in t_items if str(it.get("director")) == d]
            groups.append(_group(task, ALL, d, keys, b, n))
    won, lost = [], []
    for it in items:
        k = stats.item_key(it)
        if n[k] > b[k]:
            won.append(_flip(it, b[k], n[k]))
        elif n[k] < b[k]:
            lost.append(_flip(it, b[k], n[k]))
    return {
        "base": {
            "path": base_name,
            "follower": base.get("follower"),
            "options": base.get("options") or {},
        },
        "new": {
            "path": new_name,
            "follower": new.get("follower"),
            "options": new.get("options") or {},
        },
        "option_differences": option_differences(base, new),
        "test": stats.paired_test(n, b),
        "groups": groups,
        "won": won,
        "lost": lost,
    }


# -- text and Markdown ----------------------------------------------------------------


def _pct(x: float) -> str:
    return f"{100 * x:.1f}%"


def _diff(x: float) -> str:
    return f"{100 * x:+.1f}"


def _group_cells(result: Mapping) -> tuple[list[str], list[list[str]]]:
    header = ["task", "map", "director", "n", "base", "new", "diff (points)", "won", "lost", "p"]
    body = [
        [
            g["task"],
            g["map"],
            g["director"],
            str(g["n"]),
            _pct(g["base"]),
            _pct(g["new"]),
            _diff(g["difference"]),
            str(g["won"]),
            str(g["lost"]),
            stats.format_p(g["p"]) + stats.significance_marker(g["p"]),
        ]
        for g in result["groups"]
    ]
    return header, body


def _flip_line(f: Mapping) -> str:
    return (
        f"{f['task']} {f['map']} {f['director']} {f['id']}: {_pct(f['base'])} -> "
        f'{_pct(f["new"])}  "{f["text"]}"'
    )


def _test_line(result: Mapping) -> str:
    t = result["test"]
    return (
        f"paired by instruction: n = {t['n']}, won {t['won']}, lost {t['lost']}, tied "
        f"{t['tied']}, mean difference {_diff(t['mean_difference'])} points, p = "
        f"{stats.format_p(t['p'])}{stats.significance_marker(t['p'])} ({stats.TEST})"
    )


def format_text(result: Mapping, shown: int = 20) -> str:
    out = [f"base {result['base']['path']}  vs  new {result['new']['path']}"]
    if result["option_differences"]:
        out.append("options differ: " + "; ".join(result["option_differences"]))
    else:
        out.append("options: the same")
    header, body = _group_cells(result)
    widths = [max(len(r[i]) for r in [header, *body]) for i in range(len(header))]
    out.append("")
    for line in [header, *body]:
        out.append(
            "  ".join(
                c.ljust(w) if i < 3 else c.rjust(w) for i, (c, w) in enumerate(zip(line, widths))
            ).rstrip()
        )
    out += ["", _test_line(result)]
    for title, flips in (("won", result["won"]), ("lost", result["lost"])):
        out += ["", f"{title} ({len(flips)} instructions):"]
        out += [f"  {_flip_line(f)}" for f in flips[:shown]]
        if len(flips) > shown:
            out.append(f"  ... and {len(flips) - shown} more (all in --markdown / --json)")
    return "\n".join(out) + "\n"


def _md(text: str) -> str:
    return text.replace("|", "\\|")


def format_markdown(result: Mapping) -> str:
    out = [f"# Comparison: `{result['new']['path']}` against `{result['base']['path']}`", ""]
    if result["option_differences"]:
        out += ["Options that differ:", ""]
        out += [f"- `{d}`" for d in result["option_differences"]]
    else:
        out.append("The two runs' options are the same.")
    header, body = _group_cells(result)
    out += [
        "",
        "| " + " | ".join(header) + " |",
        "|" + "|".join("---" if i < 3 else "---:" for i in range(len(header))) + "|",
    ]
    out += ["| " + " | ".join(r) + " |" for r in body]
    out += ["", _test_line(result) + "; * p < 0.05"]
    for title, flips in (("Won", result["won"]), ("Lost", result["lost"])):
        out += ["", f"## {title} ({len(flips)} instructions)", ""]
        if flips:
            out += [
                "| task | map | director | id | base | new | text |",
                "|---|---|---|---|---:|---:|---|",
            ]
            out += [
                f"| {f['task']} | {f['map']} | {f['director']} | {_md(str(f['id']))} | "
                f"{_pct(f['base'])} | {_pct(f['new'])} | {_md(f['text'])} |"
                for f in flips
            ]
    return "\n".join(out) + "\n"


# -- the HTML page of the flipped instructions ------------------------------------------

CSS_EXTRA = """
.sides{display:flex;gap:1em;flex-wrap:wrap;align-items:flex-start}
body{max-width:1500px}
.side{flex:1;min-width:28em;border:1px solid #eee;border-radius:4px;padding:.4em}
.side svg{max-width:100%;height:auto}
.won h3::before{content:"won  ";color:#1a7f37} .lost h3::before{content:"lost  ";color:#b00}
"""


def _side(label: str, report_item: Mapping, runs: Sequence[Mapping], map_obj, title: str) -> str:
    """One side of a flipped instruction: its changed runs on the map (gold path, walks,
    start and target drawn as the failure report draws them) and their plans."""
    traces = []
    gold = [tuple(p) for p in report_item.get("gold_path") or ()]
    if gold:
        traces.append(role_trace(gold, "gold", label="gold path"))
    blocks = []
    for n, r in enumerate(runs):
        traces.append(
            role_trace(
                walked_poses(r),
                "follower",
                label=f"{label} from {r['start'][2]}",
                dash=DASHES[n % len(DASHES)],
            )
        )
        err = f'<div class="err">{escape(r.get("error"))}</div>' if r.get("error") else ""
        plan = run_plan_lines(r)
        blocks.append(
            f'<div class="run"><b>start {escape(pose_text(r.get("start")))} &rarr; final '
            f"{escape(pose_text(r.get('final')))}: {'success' if r.get('success') else 'failure'}"
            f"</b>{err}" + (plan_pre(plan) if plan else actions_table(r)) + "</div>"
        )
    target = report_item.get("target")
    target = tuple(target) if target and tuple(target[:2]) in map_obj.places else None
    svg = inline_svg(render_svg(map_obj, traces, title=title, target=target))
    return f'<div class="side"><h4>{escape(label)}</h4>{svg}' + "".join(blocks) + "</div>"


def build_html(result: Mapping, base: Mapping, new: Mapping, maps_dir: Path) -> str:
    """One page: each won or lost instruction with the runs that changed, the base plan
    and the new plan side by side, each drawn on the map with the gold path."""
    b_items = {stats.item_key(it): it for it in base.get("items", ())}
    n_items = {stats.item_key(it): it for it in new.get("items", ())}
    maps: dict = {}
    sections = []
    for kind in ("won", "lost"):
        for f in result[kind]:
            key = (f["file"], f["id"], tuple(f["start"]) if f["start"] is not None else None)
            b_item, n_item = b_items[key], n_items[key]
            name = str(b_item["map"])
            if name not in maps:
                maps[name] = find_map(name, maps_dir)
            n_runs = {r["start"][2]: r for r in n_item["runs"]}
            # the start headings whose outcome changed (the item's mean changed, so one did)
            b_changed = [
                r
                for r in b_item["runs"]
                if bool(r["success"]) != bool(n_runs[r["start"][2]]["success"])
            ]
            n_changed = [n_runs[r["start"][2]] for r in b_changed]
            title = f"{f['id']} on {maps[name].name}"
            meta = (
                f"{escape(f['task'])} &middot; map {escape(f['map'])} &middot; director "
                f"{escape(f['director'])} &middot; start {escape(pose_text(f['start']))} &middot; "
                f"success {_pct(f['base'])} &rarr; {_pct(f['new'])}"
            )
            sections.append(
                f'<section class="item {kind}"><h3>{escape(f["id"])}</h3><div class="meta">{meta}'
                f'</div><blockquote>{escape(b_item.get("text", ""))}</blockquote><div class="sides">'
                + _side("base", b_item, b_changed, maps[name], title)
                + _side("new", n_item, n_changed, maps[name], title)
                + "</div></section>"
            )
    diffs = "".join(f"<li><code>{escape(d)}</code></li>" for d in result["option_differences"])
    head = (
        f"<h1>{escape(result['new']['path'])} against {escape(result['base']['path'])}</h1>"
        f"<p>{escape(_test_line(result))}</p>"
        + (
            f"<p>Options that differ:</p><ul>{diffs}</ul>"
            if diffs
            else "<p>The options are the same.</p>"
        )
        + f"<p>base: <code>{escape(result['base']['path'])}</code>, new: <code>"
        f"{escape(result['new']['path'])}</code>. {len(result['won'])} instructions won, "
        f"{len(result['lost'])} lost; each shows the start headings whose outcome changed,"
        " the base run on the left, the new one on the right.</p>"
    )
    return (
        "<!DOCTYPE html>\n<html lang=en><head><meta charset=utf-8><title>compare "
        f"{escape(result['new']['path'])}</title><style>{CSS}{CSS_EXTRA}</style></head><body>"
        + head
        + "\n".join(sections)
        + "</body></html>\n"
    )


def write_html(
    result: Mapping,
    base: Mapping,
    new: Mapping,
    out_dir: str | Path,
    maps_dir: str | Path | None = None,
) -> Path:
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise MarcoError(f"--html {out_dir}: exists and is not a folder")
    page = build_html(result, base, new, resolve_maps_dir(base, maps_dir))
    return write_text(out / "index.html", page)
