"""Error analysis: one self-contained HTML page listing the failures of an evaluation run.

Input is the JSON report of ``marco-asp evaluate`` (or one of ``ablate --save-runs``).
For every instruction with a failed run the page shows the text, the instruction facts,
each failed run's plan with the implicit actions marked, and the map with the gold
path and the follower's paths drawn (via :func:`marco_asp.replay.render.render_svg`).  A table
of the most frequent failure kinds heads the page; select boxes filter by director,
map and failure kind.  No server and no network: CSS, JS and SVG are inline.

Failure kinds are read off the run record alone (see :func:`failure_kinds`): a run
gets one *outcome* kind (why it ended where it did) and any number of *symptom* kinds
(what the follower reported skipping or leaving unmet on the way).
"""

from __future__ import annotations

import difflib
import json
import re
from collections import Counter
from collections.abc import Mapping, Sequence
from pathlib import Path

from ..errors import MarcoError
from ..io.atomic import write_text
from ..replay.render import DASHES, ROLE_COLORS, render_svg, role_trace
from ..solving.explain import step_words, unmet_words
from ..world.maps import STEP, find_map
from .pages import (
    CSS,
    actions_table,
    escape,
    inline_svg,
    is_pose,
    load_run,
    plan_pre,
    pose_text,
    resolve_maps_dir,
    run_plan_lines,
    walked_poses,
)

# outcome kinds (exactly one per failed run)
NO_PLAN = "no plan"
ILLEGAL = "illegal move"
ERROR = "error"
WRONG_HEADING = "right place, wrong heading"
STAYED = "stayed"
OVERSHOT = "passed the target"
WRONG_PLACE = "wrong place"
# symptom kinds (zero or more)
SKIPPED = "skipped step"
UNMET = "unmet condition"
OUTCOME_KINDS = (NO_PLAN, ILLEGAL, ERROR, WRONG_HEADING, STAYED, OVERSHOT, WRONG_PLACE)
KIND_HELP = {
    NO_PLAN: "the solver found no plan (unsatisfiable or timed out)",
    ILLEGAL: "the plan tried a move the simulator refused (e.g. into a wall)",
    ERROR: "the follower failed with an error",
    WRONG_HEADING: "single sentence: ended at the right place facing the wrong way",
    STAYED: "never moved from the start place",
    OVERSHOT: "went through the target place but ended elsewhere",
    WRONG_PLACE: "moved, but never reached the target place",
    SKIPPED: "the follower skipped part of the instruction (details.skipped)",
    UNMET: "a condition of the instruction did not hold (details.unmet)",
}

GOLD_COLOR = ROLE_COLORS["gold"]
FOLLOWER_COLOR = ROLE_COLORS["follower"]
#: instructions whose map is drawn; the rest are listed without a picture (page size)
DEFAULT_MAX_PICTURES = 500


# -- reading the run ---------------------------------------------------------------


# -- failure kinds -------------------------------------------------------------------


def _places_passed(run: Mapping) -> list[tuple[int, int]]:
    return [tuple(a["from"][:2]) for a in run.get("actions") or ()]


def failure_kinds(item: Mapping, run: Mapping) -> list[str]:
    """The kinds of a failed run: its outcome kind first, then its symptoms."""
    kinds: list[str] = []
    error = run.get("error")
    final = tuple(run["final"])
    start = tuple(run.get("start") or item.get("start") or final)
    target = item.get("target") or []
    moved = any(a.get("action") == "forward" for a in run.get("actions") or ())
    if error:
        # the kind the run carries (followers.ERROR_KINDS), never the message's words
        kinds.append({"no_plan": NO_PLAN, "illegal": ILLEGAL}.get(run.get("error_kind"), ERROR))
    elif (
        item.get("task") == "single"
        and len(target) == 3
        and final[:2] == tuple(target[:2])
        and final[2] != target[2]
    ):
        kinds.append(WRONG_HEADING)
    elif not moved and final[:2] == start[:2]:
        kinds.append(STAYED)
    elif len(target) >= 2 and tuple(target[:2]) in _places_passed(run)[1:]:
        kinds.append(OVERSHOT)
    else:
        kinds.append(WRONG_PLACE)
    details = run.get("details") or {}
    if details.get("skipped"):
        kinds.append(SKIPPED)
    if details.get("unmet"):
        kinds.append(UNMET)
    return kinds


def failures(report: Mapping) -> list[tuple[dict, list[tuple[dict, list[str]]]]]:
    """(item, [(failed run, kinds)]) for every item with at least one failed run."""
    out = []
    for item in report.get("items", ()):
        failed = [(run, failure_kinds(item, run)) for run in item["runs"] if not run["success"]]
        if failed:
            out.append((item, failed))
    return out


def kind_counts(failed: Sequence) -> list[tuple[str, int, int]]:
    """(kind, failed runs, instructions) by decreasing number of runs."""
    runs: Counter = Counter()
    items: Counter = Counter()
    for _item, fr in failed:
        seen = set()
        for _run, kinds in fr:
            runs.update(kinds)
            seen.update(kinds)
        items.update(seen)
    return sorted(((k, runs[k], items[k]) for k in runs), key=lambda t: (-t[1], t[0]))


def off_route_sentence(item: Mapping, run: Mapping) -> tuple[int | None, list[int]] | None:
    """Where the run first left the gold route: (sentence index or None, place), if it did."""
    gold = {tuple(p[:2]) for p in item.get("gold_path") or ()}
    if not gold:
        return None
    for a in run.get("actions") or ():
        if a.get("action") != "forward":
            continue
        x, y, h = a["from"]
        dx, dy = STEP.get(h % 360, (0, 0))
        if (x + dx, y + dy) not in gold:
            return a.get("sentence"), [x, y]
    return None


# -- finding the maps --------------------------------------------------------------------


# -- the page ------------------------------------------------------------------------------


def _slug(kind: str) -> str:
    return kind.replace(",", "").replace(" ", "-")


#: the first pose of a plan line ("travel: (1, 6, 90) -> ...")
_FIRST_POSE = re.compile(r"\((-?\d+), (-?\d+), -?\d+\)")


def _plan_without_start(plan: list, run: Mapping) -> list[str]:
    """A plan's lines with the start heading left out: without a first implicit turn
    away from the start pose, and the heading the first move begins with written "*".
    Runs from the four headings of one place often differ by that alone."""
    lines = [p if isinstance(p, str) else json.dumps(p) for p in plan]
    start = run.get("start")
    for i, text in enumerate(lines[:2]):
        body = text.strip()
        if (
            start
            and body.startswith("[implicit_turn]")
            and body.split("]", 1)[1].strip().startswith(pose_text(start))
        ):
            lines = lines[:i] + lines[i + 1 :]
            break
    for i, text in enumerate(lines):
        if "->" in text:
            lines[i] = _FIRST_POSE.sub(r"(\1, \2, *)", text, count=1)
            break
    return lines


def run_groups(failed) -> list[tuple[list, list]]:
    """The failed runs of one instruction grouped where they tell the same story: the
    same plan (but for a first turn away from the start heading), final pose, error and
    kinds.  Returns (start headings, [(run, kinds)]) per group, first group first."""
    groups: dict[tuple, list] = {}
    for run, kinds in failed:
        details = run.get("details") or {}
        key = (
            json.dumps(_plan_without_start(details.get("plan") or [], run)),
            tuple(run["final"]),
            run.get("error"),
            tuple(kinds),
        )
        groups.setdefault(key, []).append((run, kinds))
    return [
        ([(r.get("start") or [None, None, "?"])[2] for r, _k in members], members)
        for members in groups.values()
    ]


def _picture(item: Mapping, failed, maps: dict, maps_dir: Path) -> str:
    name = str(item["map"])
    if name not in maps:
        maps[name] = find_map(name, maps_dir)
    traces = []
    gold = [tuple(p) for p in item.get("gold_path") or ()]
    if gold:
        traces.append(role_trace(gold, "gold", label="gold path"))
    # one line per block of runs (run_groups), in that block's line style
    for n, (headings, members) in enumerate(run_groups(failed)):
        # short: the legend keeps about 22 characters
        label = "follower from " + ",".join(str(h) for h in headings)
        traces.append(
            role_trace(
                walked_poses(members[0][0]), "follower", label=label, dash=DASHES[n % len(DASHES)]
            )
        )
    target = item.get("target")
    target = tuple(target) if target and tuple(target[:2]) in maps[name].places else None
    # every failed run's start heading gets its arrow, not only the drawn walks'
    starts = [tuple(r["start"]) for r, _k in failed if is_pose(r.get("start"))]
    return inline_svg(
        render_svg(
            maps[name],
            traces,
            target=target,
            starts=starts or None,
            title=f"{item['id']} on {maps[name].name}",
        )
    )


def _plan(run: Mapping) -> str:
    """The follower's plan listing (``details.plan``), implicit steps highlighted."""
    lines = run_plan_lines(run)
    return ('<div class="plan"><b>plan</b>' + plan_pre(lines) + "</div>") if lines else ""


def _plan_difference(base: list[str], other: list[str]) -> str:
    """Only the lines where ``other`` differs from ``base`` (- base, + other)."""
    changed = [d for d in difflib.ndiff(base, other) if d[:2] in ("- ", "+ ")]
    if not changed:
        return '<p class="muted">same plan</p>'
    return (
        "<pre>"
        + "\n".join(
            f'<span class="{"del" if d[0] == "-" else "ins"}">{escape(d)}</span>' for d in changed
        )
        + "</pre>"
    )


def _list_block(title: str, values, words=None) -> str:
    if not values:
        return ""

    def text(v):
        if not isinstance(v, str):
            return json.dumps(v)
        return words(v) if words else v

    items = "".join(f"<li>{escape(text(v))}</li>" for v in values)
    return f'<div class="lst"><b>{escape(title)}</b><ul>{items}</ul></div>'


def _headings(headings) -> str:
    return ("start heading " if len(headings) == 1 else "start headings ") + ", ".join(
        str(h) for h in headings
    )


def _group_block(n: int, item: Mapping, headings, members, base_plan) -> str:
    """One block for a group of runs: what they did, once; after the first block the
    plan only where it differs from the first block's."""
    run, kinds = members[0]
    tags = "".join(f'<span class="tag k-{escape(_slug(k))}">{escape(k)}</span>' for k in kinds)
    off = off_route_sentence(item, run)
    off_txt = ""
    if off:
        sent, place = off
        where = f"{pose_text(place)}" + ("" if sent is None else f" (sentence {escape(sent)})")
        off_txt = f'<div class="muted">first move off the gold route: from {where}</div>'
    err = f'<div class="err">{escape(run.get("error"))}</div>' if run.get("error") else ""
    details = run.get("details") or {}
    lines = run_plan_lines(run)
    if n == 0 or not lines:
        plan = _plan(run)
    else:
        plan = (
            '<div class="plan"><b>plan, where it differs from the first block</b>'
            + _plan_difference(base_plan or [], lines)
            + "</div>"
        )
    acts = "".join(
        f"<details><summary>actions from heading {escape((r.get('start') or [0, 0, '?'])[2])}"
        f" ({len(r.get('actions') or [])})</summary>{actions_table(r)}</details>"
        for r, _k in members
    )
    # the line style of this block's walk in the picture (DASHES: solid, dashed, ...)
    style = ("solid", "dashed", "dotted", "double")[n % len(DASHES)]
    swatch = f'<span class="swatch" style="border-top:3px {style} {FOLLOWER_COLOR}"></span>'
    start = run.get("start") or [None, None]
    return (
        f'<div class="run"><div class="runhead">{swatch} {escape(_headings(headings))}'
        f" at {escape(pose_text(start[:2]))} &rarr; final {escape(pose_text(run.get('final')))} {tags}"
        f"{' <span class=muted>(declared goal)</span>' if run.get('declared') else ''}"
        f"</div>{err}{off_txt}"
        + '<div class="rundetail">'
        + plan
        + "</div>"
        + acts
        + _list_block("skipped steps", details.get("skipped"), step_words)
        + _list_block("conditions that did not hold", details.get("unmet"), unmet_words)
        + "</div>"
    )


def _item_block(item: Mapping, failed, picture: str | None) -> str:
    kinds = sorted({k for _r, ks in failed for k in ks})
    # the start headings of one instruction in one block where their runs agree
    groups = run_groups(failed)
    base = run_plan_lines(groups[0][1][0][0]) if groups else None
    warnings = list(
        dict.fromkeys(
            w for run, _k in failed for w in (run.get("details") or {}).get("warnings") or ()
        )
    )
    facts = None
    for run, _k in failed:
        facts = (run.get("details") or {}).get("facts") or facts
    rating = item.get("rating")
    meta = [
        f"{escape(item.get('task', ''))}",
        f"map {escape(item['map'])}",
        f"director {escape(item.get('director', ''))}",
        f"start {escape(pose_text(item.get('start')))}",
        f"target {escape(pose_text(item.get('target')))}",
        f"success {100 * float(item.get('success') or 0):.0f}%",
    ]
    if rating is not None:
        meta.append(f"rating {float(rating):.2f}")
    if item.get("human_success") is not None:
        meta.append(f"humans {100 * float(item['human_success']):.0f}%")
    facts_html = (
        f"<details><summary>facts</summary><pre>{escape(facts)}</pre></details>"
        if facts
        else '<p class="muted">no facts recorded</p>'
    )
    if picture is not None:
        pic = (
            '<details class="map"><summary>map: gold path (black), follower (red; a line'
            " style per block), start (green ring, an arrow per heading), target (purple"
            f" rings)</summary><template>{picture}</template></details>"
        )
    else:
        pic = '<p class="muted">map not drawn (picture limit; see --max-pictures)</p>'
    return (
        f'<section class="item" data-director="{escape(item.get("director", ""))}"'
        f' data-map="{escape(item["map"])}" data-kinds="{escape("|".join(kinds))}">'
        f'<h3>{escape(item["id"])}</h3><div class="meta">{" &middot; ".join(meta)}</div>'
        f"<blockquote>{escape(item.get('text', ''))}</blockquote>{facts_html}"
        + "".join(
            _group_block(n, item, hs, members, base) for n, (hs, members) in enumerate(groups)
        )
        + _list_block("warnings (the same text, so the same for every run)", warnings)
        + pic
        + "</section>"
    )


JS = """
(function(){
  var sel = {director: document.getElementById('f-director'),
             map: document.getElementById('f-map'), kind: document.getElementById('f-kind')};
  var items = Array.prototype.slice.call(document.querySelectorAll('section.item'));
  function apply(){
    var d = sel.director.value, m = sel.map.value, k = sel.kind.value, shown = 0;
    items.forEach(function(it){
      var ok = (!d || it.dataset.director === d) && (!m || it.dataset.map === m) &&
               (!k || it.dataset.kinds.split('|').indexOf(k) >= 0);
      it.style.display = ok ? '' : 'none';
      if (ok) shown++;
    });
    document.getElementById('shown').textContent = shown;
  }
  // the filters live in the URL hash (#director=EDA&kind=stayed) so a view can be shared
  function fromHash(){
    location.hash.replace(/^#/, '').split('&').forEach(function(kv){
      var p = kv.split('='), s = sel[p[0]];
      if (s && p.length === 2) s.value = decodeURIComponent(p[1]);
    });
  }
  function toHash(){
    var parts = Object.keys(sel).filter(function(k){ return sel[k].value; })
      .map(function(k){ return k + '=' + encodeURIComponent(sel[k].value); });
    history.replaceState(null, '', parts.length ? '#' + parts.join('&') : location.pathname);
  }
  Object.keys(sel).forEach(function(k){
    sel[k].addEventListener('change', function(){ apply(); toHash(); });
  });
  Array.prototype.forEach.call(document.querySelectorAll('#kinds a[data-kind]'), function(a){
    a.addEventListener('click', function(){ sel.kind.value = a.dataset.kind; apply(); toHash(); });
  });
  // draw a map only when its box is opened: hundreds of inline SVGs slow a page down
  function draw(d){
    var t = d.querySelector('template');
    if (d.open && t) { d.appendChild(t.content.cloneNode(true)); t.remove(); }
  }
  Array.prototype.forEach.call(document.querySelectorAll('details.map'), function(d){
    d.addEventListener('toggle', function(){ draw(d); });
    draw(d);
  });
  fromHash();
  apply();
})();
"""


def _select(ident: str, label: str, values: Sequence[str]) -> str:
    opts = "".join(f'<option value="{escape(v)}">{escape(v)}</option>' for v in values)
    return (
        f'<label>{escape(label)} <select id="{ident}"><option value="">all</option>'
        f"{opts}</select></label> "
    )


def build_html(
    report: Mapping,
    maps_dir: Path,
    source: str = "",
    max_pictures: int | None = DEFAULT_MAX_PICTURES,
) -> str:
    """The whole page as text."""
    failed = failures(report)
    n_runs = sum(len(it["runs"]) for it in report.get("items", ()))
    n_failed = sum(len(fr) for _it, fr in failed)
    counts = kind_counts(failed)
    maps: dict = {}
    blocks = []
    for i, (item, fr) in enumerate(failed):
        pic = (
            _picture(item, fr, maps, maps_dir) if max_pictures is None or i < max_pictures else None
        )
        blocks.append(_item_block(item, fr, pic))
    rows = "".join(
        f'<tr><td><a data-kind="{escape(k)}">{escape(k)}</a></td><td class="num">{r}</td>'
        f'<td class="num">{100 * r / n_failed:.1f}%</td><td class="num">{it}</td>'
        f'<td class="muted">{escape(KIND_HELP.get(k, ""))}</td></tr>'
        for k, r, it in counts
    )
    directors = sorted({str(it.get("director", "")) for it, _ in failed})
    map_names = sorted({str(it["map"]) for it, _ in failed})
    kinds = [k for k, _r, _i in counts]
    options = report.get("options") or {}
    title = f"Failures of {report.get('follower', '?')}" + (
        f" ({', '.join(f'{k}={v}' for k, v in options.items())})" if options else ""
    )
    files = ", ".join(str(f) for f in report.get("files") or ())
    summary = (
        f"<p>{n_failed} failed runs of {n_runs}, in {len(failed)} of "
        f"{len(report.get('items', ()))} instructions. Source: {escape(source)}; corpus: "
        f"{escape(files)}.</p>"
    )
    kinds_table = (
        (
            "<table id=kinds><thead><tr><th>failure kind</th><th>runs</th>"
            "<th>share of failed runs</th><th>instructions</th><th>meaning</th></tr>"
            f"</thead><tbody>{rows}</tbody></table>"
            '<p class="muted">A run has one outcome kind and may have symptoms '
            "(skipped step, unmet condition), so shares can add up to more than 100%."
            " Click a kind to filter.</p>"
        )
        if counts
        else "<p>No failures.</p>"
    )
    filters = (
        '<div id="filters">'
        + _select("f-director", "director", directors)
        + _select("f-map", "map", map_names)
        + _select("f-kind", "failure kind", kinds)
        + f' <span class="muted">showing <span id="shown">{len(failed)}</span> of '
        f"{len(failed)} instructions</span></div>"
    )
    return (
        "<!DOCTYPE html>\n<html lang=en><head><meta charset=utf-8>"
        f"<title>{escape(title)}</title><style>{CSS}</style></head><body>"
        f"<h1>{escape(title)}</h1>{summary}<h2>Most frequent failure kinds</h2>{kinds_table}"
        f"{filters}" + "\n".join(blocks) + f"<script>{JS}</script></body></html>\n"
    )


def write_report(
    run_path: str | Path,
    out_dir: str | Path,
    maps_dir: str | Path | None = None,
    max_pictures: int | None = DEFAULT_MAX_PICTURES,
) -> Path:
    """Read ``run_path`` and write ``out_dir/index.html`` (atomically); returns its path."""
    report = load_run(run_path)
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise MarcoError(f"-o {out_dir}: exists and is not a folder")
    page = build_html(
        report, resolve_maps_dir(report, maps_dir), source=str(run_path), max_pictures=max_pictures
    )
    return write_text(out / "index.html", page)
