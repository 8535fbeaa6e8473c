"""What the HTML pages of runs share (the failure report, :mod:`.report`, and the
comparison of two runs, :mod:`.compare`): reading a run's JSON report, finding its maps,
and the pieces of a page (escaping, poses, inline pictures, a run's plan and actions,
the style sheet).  No server and no network: CSS and SVG are inline."""

from __future__ import annotations

import html
import json
from collections.abc import Mapping
from pathlib import Path

from ..errors import MarcoError
from ..io.limits import load_json, read_text, require_folder
from ..package import PROJECT_ROOT

# -- reading the run ---------------------------------------------------------------


def load_run(path: str | Path) -> dict:
    """Read and check an evaluation JSON report; MarcoError naming file and item if not one."""
    path = Path(path)
    data = load_json(read_text(path, "report"), path)
    if not isinstance(data, dict) or not isinstance(data.get("items"), list):
        raise MarcoError(
            f"{path}: not an evaluation report (no 'items' list; "
            "an ablation's per-variant runs come from ablate --save-runs)"
        )
    for i, item in enumerate(data["items"]):
        where = f"{path}: items[{i}]"
        if not isinstance(item, dict):
            raise MarcoError(f"{where}: not an object")
        for key in ("id", "map", "runs"):
            if key not in item:
                raise MarcoError(f"{where}: missing '{key}'")
        if not isinstance(item["runs"], list):
            raise MarcoError(f"{where} ({item['id']}): 'runs' is not a list")
        for j, run in enumerate(item["runs"]):
            if not isinstance(run, dict) or "success" not in run or "final" not in run:
                raise MarcoError(f"{where} ({item['id']}): runs[{j}]: want success and final")
            for k, a in enumerate(run.get("actions") or ()):
                if not isinstance(a, dict) or not is_pose(a.get("from")):
                    raise MarcoError(
                        f"{where} ({item['id']}): runs[{j}].actions[{k}]:"
                        " want {action, from: [x, y, h], ...}"
                    )
            if not is_pose(run["final"]):
                raise MarcoError(f"{where} ({item['id']}): runs[{j}].final is not [x, y, h]")
    return data


def is_pose(value) -> bool:
    return (
        isinstance(value, list)
        and len(value) == 3
        and all(isinstance(v, int) and not isinstance(v, bool) for v in value)
    )


def resolve_maps_dir(report: Mapping, given: str | Path | None) -> Path:
    """``--maps`` if given; else the report's own maps folder (an evaluation's JSON records
    it); else beside the report's corpus files; else the shared corpus."""
    if given is not None:
        d = Path(given)
        if not d.is_dir():
            require_folder(given, "--maps")
        return d
    candidates = [Path(str(report["maps"]))] if report.get("maps") else []
    for f in report.get("files") or ():
        p = Path(str(f))
        candidates += [p.parent / "maps", p.parent.parent / "sail" / "maps"]
    candidates += [
        Path("../shared/corpus/sail/maps"),
        PROJECT_ROOT.parent / "shared" / "corpus" / "sail" / "maps",
    ]
    for d in candidates:
        if d.is_dir():
            return d
    raise MarcoError(
        "no maps folder found beside the report's corpus files or in "
        "../shared/corpus/sail/maps: give --maps DIR"
    )


# -- pieces of a page -----------------------------------------------------------------


def escape(value) -> str:
    return html.escape("" if value is None else str(value), quote=True)


def pose_text(p) -> str:
    if not p:
        return "?"
    return "(" + ", ".join(str(v) for v in p) + ")"


def inline_svg(svg: str) -> str:
    # an inline <svg> in HTML must not carry the XML declaration
    if svg.startswith("<?xml"):
        svg = svg.split("?>", 1)[1].lstrip()
    return svg


def walked_poses(run: Mapping) -> tuple:
    """The poses a run walked through (its actions' start poses and its final pose)."""
    return tuple(tuple(a["from"]) for a in run.get("actions") or ()) + (tuple(run["final"]),)


def actions_table(run: Mapping) -> str:
    actions = run.get("actions") or []
    if not actions:
        return '<p class="muted">no actions</p>'
    with_step = any("step" in a for a in actions)
    rows = []
    for i, a in enumerate(actions, 1):
        implicit = a.get("implicit")
        cls = ' class="implicit"' if implicit else ""
        mark = f'<span class="tag imp">implicit: {escape(implicit)}</span>' if implicit else ""
        sent = "" if a.get("sentence") is None else escape(a["sentence"])
        step = f"<td>{escape(a.get('step'))}</td>" if with_step else ""
        rows.append(
            f"<tr{cls}><td>{i}</td><td>{escape(a.get('action'))}</td>"
            f"<td>{escape(pose_text(a.get('from')))}</td><td>{sent}</td>{step}<td>{mark}</td></tr>"
        )
    head = "<th>step</th>" if with_step else ""
    return (
        '<table class="acts"><thead><tr><th>#</th><th>action</th><th>from</th>'
        f"<th>sentence</th>{head}<th></th></tr></thead><tbody>" + "".join(rows) + "</tbody></table>"
    )


def run_plan_lines(run: Mapping) -> list[str]:
    return [
        p if isinstance(p, str) else json.dumps(p)
        for p in (run.get("details") or {}).get("plan") or ()
    ]


def plan_pre(lines: list[str]) -> str:
    out = []
    for text in lines:
        cls = "implicit" if "implicit" in text or text.lstrip().startswith("[") else ""
        out.append(f'<span class="{cls}">{escape(text)}</span>')
    return "<pre>" + "\n".join(out) + "</pre>"


CSS = """
body{font-family:system-ui,Arial,sans-serif;margin:1.5em;color:#222;max-width:1100px}
h1{font-size:1.4em} h3{margin:.2em 0;font-size:1.05em}
table{border-collapse:collapse} td,th{border:1px solid #ccc;padding:2px 8px;text-align:left}
th{background:#f3f3f3} .num{text-align:right}
.item{border:1px solid #ddd;border-radius:6px;padding:.6em 1em;margin:1em 0}
.meta,.muted{color:#666;font-size:.9em}
blockquote{background:#f8f8f0;border-left:4px solid #cc9;margin:.5em 0;padding:.4em .8em}
pre{background:#f4f4f4;padding:.5em;font-size:.85em;white-space:pre-wrap;
  overflow-wrap:anywhere}
details pre{max-height:24em;overflow:auto}
span.del{color:#a00} span.ins{color:#060}
.run{border-top:1px dashed #ccc;margin-top:.5em;padding-top:.4em}
.swatch{display:inline-block;width:2.2em;vertical-align:middle}
.tag{display:inline-block;background:#eee;border-radius:3px;padding:0 5px;margin-left:4px;
  font-size:.85em} .tag.imp{background:#fde8b0}
tr.implicit td,span.implicit{background:#fff4d6}
.acts td{font-size:.85em;padding:1px 6px}
.rundetail{display:flex;gap:1em;align-items:flex-start;flex-wrap:wrap}
.rundetail .plan{flex:1;min-width:20em} .rundetail pre{margin:.2em 0}
.err{color:#a00;font-family:monospace;font-size:.9em}
#filters{position:sticky;top:0;background:#fff;padding:.5em 0;border-bottom:1px solid #ddd}
#kinds td a{cursor:pointer;color:#0645ad}
"""
