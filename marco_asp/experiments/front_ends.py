"""The three front ends in one table: the rule grammar, the CRF tagger, the rule baseline.

For each development map as the test map, the CRF is trained on the *other* map
(Grid -> L, L -> Grid: what it makes of a map it was not trained on is its real
figure), and every front end is measured on the test map:

* **exact / overlap match** (Shimizu & Haas's chunk F1) against the derived labels of
  the test map's single sentences whose labels are consistent with their gold path
  (the "annotated" set); for the CRF, the labelling the map-constrained decoding
  chose (from the run starting at the segment's own heading); the baseline marks no
  chunk starts of its own, so only its overlap is given (as in their Table 4); the
  grammar does not label tokens;
* **follow-through**: on the same sentences, the share reaching the gold segment's
  final place, started from the segment's own pose;
* **single-sentence and paragraph success** by the corpus README's protocol (all
  sentences and paragraphs of the test map), each with the full rule set and with
  explicit actions only: the difference is what implicit-action inference adds.

The taggers solve paragraphs sentence by sentence (``stepwise``; a joint solve over n
labellings of every sentence was too slow here); the grammar keeps its joint solve.
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
from pathlib import Path

from ..errors import MarcoError
from ..io.atomic import write_text
from ..language import instructions
from ..language.tagging import derive
from ..language.tagging.baseline import baseline_labels
from ..language.tagging.derive import labelled_corpus, start_pose
from ..language.tagging.measures import match_scores
from ..language.tagging.model import train
from ..language.tagging.tagger import CrfFrontEnd, labelled_result
from ..language.tagging.tokens import Tok
from ..package import ASP_DIR, LEXICON_DIR
from ..solving.planner import Planner
from ..world.maps import find_map
from .evaluation import evaluate_files, report_json
from .tables import summary_rows

MAPS = ("grid", "l")
FRONT_ENDS = ("grammar", "crf", "baseline")
VARIANTS = ("full", "explicit_only")


def _files(corpus: Path) -> tuple[dict, dict, Path]:
    sail = corpus / "sail" if (corpus / "sail").is_dir() else corpus
    maps = sail / "maps"
    singles = {m: sail / f"SingleSentence.{m}.xml" for m in MAPS}
    paragraphs = {m: sail / f"Paragraph.{m}.xml" for m in MAPS}
    for f in [*singles.values(), *paragraphs.values(), maps]:
        if not f.exists():
            raise MarcoError(f"{f}: not found (want the corpus folder with sail/)")
    return singles, paragraphs, maps


def _derivation_digest(singles: dict) -> str:
    """What the derived labels and their consistency depend on: the derivation's code,
    the rule modules, the lexicon and the corpus files."""
    h = hashlib.sha256()
    here = Path(derive.__file__).parent
    files = (
        [here / f"{n}.py" for n in ("derive", "steps", "inventory", "tokens")]
        + [Path(instructions.__file__)]
        + sorted(ASP_DIR.glob("*.lp"))
        + sorted(LEXICON_DIR.glob("*.yaml"))
        + [Path(singles[m]) for m in MAPS]
    )
    for f in files:
        h.update(f.name.encode() + b"\0" + f.read_bytes())
    return h.hexdigest()


def consistent(planner, tokens: list[Tok], labels: list[str], path) -> bool:
    """Do the labels' steps, planned from the segment's start (derive.start_pose), end
    at its final pose?  (The planner gets the labelling's parse: typed facts.)"""
    plan = planner.solve(labelled_result([(tokens, [(labels, 0)])]), start_pose(path))
    if not plan.ok or plan.final is None:
        return False
    x, y, h = path[-1]
    return plan.final.place == (x, y) and (h == -1 or plan.final.heading == h)


def derived_sets(singles: dict, maps: Path, limit=None, progress=print, store=None) -> dict:
    """Per map: the labelled sentences and the ids whose labels fit their gold path
    (kept in ``store``/consistent.json, reused while nothing they depend on changed)."""
    saved = Path(store) / "consistent.json" if store else None
    digest = _derivation_digest(singles)
    known = {}
    if saved and saved.exists():
        data = json.loads(saved.read_text())
        if data.get("digest") == digest and data.get("limit") == limit:
            known = data["consistent"]
    out = {}
    for m in MAPS:
        data = labelled_corpus([singles[m]], maps)
        if limit is not None:
            data = data[:limit]
        if m in known:
            ok = set(known[m])
        else:
            planner = Planner(find_map(m, maps))
            ok = {
                d.instruction.id
                for d in data
                if consistent(planner, d.tokens, d.labels, d.instruction.path)
            }
        progress(
            f"{m}: derived labels of {len(data)} sentences, {len(ok)} consistent "
            "with their gold path"
        )
        out[m] = {"data": data, "consistent": ok}
    if saved:
        write_text(
            saved,
            json.dumps(
                {
                    "digest": digest,
                    "limit": limit,
                    "consistent": {m: sorted(out[m]["consistent"]) for m in MAPS},
                }
            )
            + "\n",
        )
    return out


def _evaluate(
    path,
    maps,
    options,
    jobs,
    limit,
    store: Path | None,
    name: str,
    progress,
    reuse_only: bool = False,
):
    saved = store / f"{name}.json" if store else None
    if saved and saved.exists():
        report = json.loads(saved.read_text())
        if report.get("options") == options:
            progress(f"{name}: reusing {saved}")
            return report
    if reuse_only:
        progress(f"{name}: not in the store, left out")
        return None
    progress(f"{name}: evaluating")
    report = evaluate_files(
        [str(path)],
        str(maps),
        follower="asp",
        config=options,
        jobs=jobs,
        limit=limit,
        progress=False,
    )
    if saved:
        write_text(saved, report_json(report))
    return report


def _other(m: str) -> str:
    return next(x for x in MAPS if x != m)


def _success(report) -> float:
    return next(r["success"] for r in report["summary"] if r["map"] == "all")


def stopped_runs(report) -> int:
    """Runs a bound stopped (the run's ``stopped`` flag): no plan in time, the best plan
    found in time (a wall-clock limit: on a loaded machine more runs reach it), or the
    ground-size guard."""
    return sum(1 for it in report["items"] for r in it["runs"] if r["details"].get("stopped"))


def _own_start_runs(report, data) -> dict:
    """id -> the run started from the segment's own pose (derive.start_pose)."""
    paths = {d.instruction.id: d.instruction.path for d in data}
    out = {}
    for it in report["items"]:
        if it["id"] not in paths:
            continue
        h = start_pose(paths[it["id"]]).heading
        out[it["id"]] = next((r for r in it["runs"] if r["start"][2] == h), it["runs"][0])
    return out


def _first(report: dict, n: int) -> dict:
    """The report restricted to its first ``n`` items (what ``--limit n`` would run)."""
    items = report["items"][:n]
    out = {
        k: v for k, v in report.items() if k not in ("items", "summary", "by_director", "by_rating")
    }
    out.update(summary_rows(items))
    out["items"] = items
    return out


def compare(
    corpus,
    jobs=None,
    limit=None,
    store=None,
    progress=print,
    variants=VARIANTS,
    paragraph_limit=None,
    ablation_limit=None,
    reuse_only=False,
    time_limit=None,
) -> dict:
    corpus = Path(corpus)
    singles, paragraphs, maps = _files(corpus)
    store = Path(store) if store else None
    if store:
        store.mkdir(parents=True, exist_ok=True)
    sets = derived_sets(singles, maps, limit, progress, store)
    model_dir = store or Path(tempfile.mkdtemp(prefix="marco-crf-"))
    models = {}
    for m in MAPS:
        models[m] = model_dir / f"crf-{m}.crfsuite"
        if store and models[m].exists():
            # the stored runs were made with this very model file
            progress(f"reusing the CRF trained on {m}: {models[m]}")
            continue
        train(((d.tokens, d.labels) for d in sets[m]["data"]), models[m])
        progress(f"trained the CRF on {m}: {models[m]}")

    def options(fe: str, test: str, variant: str, task: str) -> dict:
        opts = {} if fe == "grammar" else {"front_end": fe}
        if fe == "crf":
            # absolute, as a report records it (a stored report is reused when they match)
            opts["crf_model"] = os.path.abspath(models[_other(test)])
        opts["variant"] = variant
        if time_limit is not None:
            opts["time_limit"] = time_limit
        if task == "paragraph" and fe != "grammar":
            opts["mode"] = "stepwise"
        return opts

    def how_many(task: str, variant: str) -> int | None:
        """The first how many items a run takes (None: all)."""
        ablation = ablation_limit.get(task) if isinstance(ablation_limit, dict) else ablation_limit
        caps = [
            c
            for c in (
                limit,
                paragraph_limit if task == "paragraph" else None,
                ablation if variant != "full" else None,
            )
            if c is not None
        ]
        return min(caps) if caps else None

    # every full-rules run first, so that the main figures come before the ablation's
    reports = {}
    for variant in variants:
        for test in ("l", "grid"):
            for fe in FRONT_ENDS:
                for task, files in (("single", singles), ("paragraph", paragraphs)):
                    name = f"{fe}-{test}-{task}-{variant}"
                    opts = options(fe, test, variant, task)
                    n = how_many(task, variant)
                    if n is not None and n != limit:
                        whole = store / f"{name}.json" if store else None
                        if (
                            whole
                            and whole.exists()
                            and json.loads(whole.read_text()).get("options") == opts
                        ):
                            # the first n items of a stored whole run: the same runs
                            reports[name] = _first(json.loads(whole.read_text()), n)
                            continue
                        report = _evaluate(
                            files[test],
                            maps,
                            opts,
                            jobs,
                            n,
                            store,
                            f"{name}-first{n}",
                            progress,
                            reuse_only,
                        )
                    else:
                        report = _evaluate(
                            files[test], maps, opts, jobs, n, store, name, progress, reuse_only
                        )
                    if report is not None:
                        reports[name] = report
    rows = []
    for test in ("l", "grid"):
        data = sets[test]["data"]
        ok = sets[test]["consistent"]
        annotated = [d for d in data if d.instruction.id in ok]
        for fe in FRONT_ENDS:
            row = {
                "test_map": test,
                "front_end": fe,
                "trained_on": _other(test) if fe == "crf" else None,
                "annotated": len(annotated),
                "sentences": len(data),
            }
            for task in ("single", "paragraph"):
                full = reports.get(f"{fe}-{test}-{task}-full")
                row[f"{task}_full"] = _success(full) if full else None
                row[f"{task}_n"] = len(full["items"]) if full else 0
                if full is None:
                    continue
                row[f"{task}_runs"] = sum(len(it["runs"]) for it in full["items"])
                row[f"{task}_stopped"] = stopped_runs(full)
                ablated = reports.get(f"{fe}-{test}-{task}-explicit_only")
                if ablated:
                    # inference's gain over the very items the explicit-only run took
                    same = _first(full, len(ablated["items"]))
                    row[f"{task}_explicit_only"] = _success(ablated)
                    row[f"{task}_inference_gain"] = _success(same) - _success(ablated)
                    row[f"{task}_ablation_n"] = len(ablated["items"])
                    row[f"{task}_ablation_stopped"] = stopped_runs(ablated)
            if f"{fe}-{test}-single-full" not in reports:
                row["follow_through"] = None
                rows.append(row)
                continue
            runs = _own_start_runs(reports[f"{fe}-{test}-single-full"], annotated)
            reached = [
                tuple(runs[d.instruction.id]["final"][:2]) == tuple(d.instruction.path[-1][:2])
                for d in annotated
            ]
            row["follow_through"] = sum(reached) / len(reached) if reached else 0.0
            if fe == "crf":
                tagger = CrfFrontEnd(models[_other(test)])
                viterbi, decoded = [], []
                for d in annotated:
                    best = tagger.model.tag(d.tokens)
                    viterbi.append((d.labels, best))
                    r = runs[d.instruction.id]["details"].get("chosen", {}).get("1")
                    pick = best  # reading 1 is the best labelling
                    if r and r > 1 and len(tagger.parse(d.instruction.text).sentences) == 1:
                        cands = tagger.label(d.tokens)
                        pick = cands[r - 1][0] if r <= len(cands) else best
                    decoded.append((d.labels, pick))
                row["match"] = match_scores(decoded)
                row["match_viterbi"] = match_scores(viterbi)
            elif fe == "baseline":
                row["match"] = match_scores(
                    (d.labels, baseline_labels(d.tokens)) for d in annotated
                )
                row["match"]["exact"] = None
            rows.append(row)
    consistency = {
        m: {"sentences": len(sets[m]["data"]), "consistent": len(sets[m]["consistent"])}
        for m in MAPS
    }
    return {
        "consistency": consistency,
        "rows": rows,
        "limit": limit,
        "paragraph_limit": paragraph_limit,
        "ablation_limit": ablation_limit,
        "variants": list(variants),
        "time_limit": time_limit,
    }


def _pct(x) -> str:
    return "-" if x is None else f"{100 * x:.1f}%"


def _gain(row: dict, task: str) -> str:
    gain = row.get(f"{task}_inference_gain")
    if row.get(f"{task}_full") is None:
        return "-"
    text = f"{_pct(row[f'{task}_full'])} ({row[f'{task}_n']})"
    if gain is None:
        return text
    n = row[f"{task}_ablation_n"]
    return text + f" {100 * gain:+.1f}" + ("" if n == row[f"{task}_n"] else f" [first {n}]")


def _ablated(result: dict) -> bool:
    """Whether the explicit-only runs were made (not --without-ablation): the
    '+inference' figures exist."""
    return "explicit_only" in result.get("variants", VARIANTS)


def table_rows(result: dict) -> tuple[list[str], list[list[str]]]:
    gain = " +inference" if _ablated(result) else ""
    header = [
        "test map",
        "front end",
        "exact F1",
        "overlap F1",
        "follow-through",
        f"single (n){gain}",
        f"paragraph (n){gain}",
    ]
    body = []
    for r in result["rows"]:
        match = r.get("match") or {}
        exact = match.get("exact")
        overlap = match.get("overlap")
        name = r["front_end"] + (f" (trained on {r['trained_on']})" if r["trained_on"] else "")
        body.append(
            [
                r["test_map"],
                name,
                _pct(exact["f1"]) if exact else "-",
                _pct(overlap["f1"]) if overlap else "-",
                _pct(r["follow_through"]),
                _gain(r, "single"),
                _gain(r, "paragraph"),
            ]
        )
    return header, body


def _notes(result: dict) -> list[str]:
    c = result["consistency"]
    lines = [
        "derived labels consistent with their gold path: "
        + ", ".join(f"{m} {c[m]['consistent']}/{c[m]['sentences']}" for m in MAPS)
        + " (match and follow-through are measured on these)",
    ]
    if _ablated(result):
        lines.append(
            "+inference: success with the full rules minus with explicit actions only"
            " (variant explicit_only), in points, on the items the explicit-only run took"
        )
    if result.get("paragraph_limit") is not None:
        lines.append(
            f"paragraphs: the first {result['paragraph_limit']} of each map's file, "
            "for every front end"
        )
    stopped = [
        f"{r['test_map']} {r['front_end']} {task} {r[f'{task}_stopped']}"
        + (
            f" (+{r[f'{task}_ablation_stopped']} explicit-only)"
            if r.get(f"{task}_ablation_stopped")
            else ""
        )
        for r in result["rows"]
        for task in ("single", "paragraph")
        if r.get(f"{task}_stopped") or r.get(f"{task}_ablation_stopped")
    ]
    limit = result.get("time_limit")
    lines.append(
        f"runs stopped by the time limit ({'%g s' % limit if limit else 'the default'}"
        f", wall clock): " + (", ".join(stopped) if stopped else "none")
    )
    for r in result["rows"]:
        if r.get("match_viterbi"):
            v = r["match_viterbi"]
            lines.append(
                f"{r['test_map']} crf without the map (Viterbi best): exact F1 "
                f"{_pct(v['exact']['f1'])}, overlap F1 {_pct(v['overlap']['f1'])}"
            )
    return lines


def format_text(result: dict) -> str:
    header, body = table_rows(result)
    widths = [max(len(x) for x in col) for col in zip(header, *body)]
    out = ["  ".join(c.ljust(w) for c, w in zip(line, widths)).rstrip() for line in [header] + body]
    return "\n".join(out + [""] + _notes(result)) + "\n"


def format_markdown(result: dict) -> str:
    header, body = table_rows(result)
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(line) + " |" for line in body]
    return "\n".join(out + [""] + [f"- {n}" for n in _notes(result)]) + "\n"
