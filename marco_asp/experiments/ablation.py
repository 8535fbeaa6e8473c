"""Ablations: run rule-module variants over a corpus and lay out the MARCO paper's Table 1.

One row per variant (plus a first "human" row when the files carry human success, as the
Oracle files do); one column for all instructions and one per mean-rating bin (1-2.5,
2.5-3.5, 3.5-5, 5-6, x < rating <= y).  A cell is the success rate over the
instructions in it (each instruction's success is already the mean over its start
headings) with the number of instructions.  Each variant is tested against the baseline
(``full``) with the exact sign-flip test of :mod:`marco_asp.experiments.stats` over the very same
instructions (the unit is the instruction, not the instruction x start heading run).

:func:`ablation_table` is pure (reports in, rows out) so it can be tested on hand-made
reports; :func:`run_ablation` runs the evaluations.
"""

from __future__ import annotations

import contextlib
import os
from collections.abc import Callable, Mapping, Sequence

from ..errors import MarcoError
from ..followers.config import FollowerConfig
from ..solving.rules import load_variants
from . import stats
from .cluster import Cluster
from .evaluation import as_config, check_followers, evaluate_files
from .protocol import RATING_BINS, rating_bin

DEFAULT_VARIANTS = ("full", "no_implicit_travel", "no_implicit_turn", "explicit_only")
#: the mean-rating bins of the MARCO paper's Table 1, in column order (the one
#: definition is evaluation.RATING_BINS)
BINS = tuple(name for name, _, _ in RATING_BINS)
HUMAN = "human"
ALL = "all"


def _bins_present(items: Sequence[Mapping]) -> list[str]:
    present = {rating_bin(it.get("rating")) for it in items}
    return [b for b in BINS if b in present]


def _cell(
    variant: str, bin_name: str, values: Sequence[float], ratings: Sequence[float], runs: int
) -> dict:
    return {
        "variant": variant,
        "bin": bin_name,
        "n": len(values),
        "runs": runs,
        "success": stats.mean(values),
        "se": stats.standard_error(values),
        "mean_rating": stats.mean(ratings) if ratings else None,
        "p": None,
        "significant": False,
    }


def ablation_table(reports: Mapping[str, Mapping], baseline: str | None = None) -> list[dict]:
    """Table 1 rows from evaluation reports (variant name -> report), in report order.

    Each row: ``{"variant", "bin" ("all" or a rating bin), "n" (instructions), "runs",
    "success" (0..1), "se" (standard error over instructions), "mean_rating", "p" (exact
    sign-flip test against the baseline over the cell's instructions; None for the
    baseline and the human row), "significant" (p < 0.05)}``.  A "human" row comes first when any item
    has ``human_success``.  Bins appear only where some item has a rating in them.
    """
    if not reports:
        return []
    names = list(reports)
    if baseline is None:
        baseline = "full" if "full" in reports else names[0]
    if baseline not in reports:
        raise MarcoError(f"baseline variant '{baseline}' was not run (ran: {', '.join(names)})")
    ref_items = list(reports[baseline].get("items", ()))
    bins = _bins_present(ref_items)
    base_outcomes = stats.instruction_outcomes(reports[baseline])

    rows: list[dict] = []
    human_items = [it for it in ref_items if it.get("human_success") is not None]
    if human_items:
        for b in [ALL, *bins]:
            sel = [it for it in human_items if b == ALL or rating_bin(it.get("rating")) == b]
            rows.append(
                _cell(
                    HUMAN,
                    b,
                    [float(it["human_success"]) for it in sel],
                    [it["rating"] for it in sel if it.get("rating") is not None],
                    0,
                )
            )
    for name in names:
        items = list(reports[name].get("items", ()))
        outcomes = stats.instruction_outcomes(reports[name])
        for b in [ALL, *bins]:
            sel = [it for it in items if b == ALL or rating_bin(it.get("rating")) == b]
            keys = [stats.item_key(it) for it in sel]
            row = _cell(
                name,
                b,
                [float(it.get("success") or 0.0) for it in sel],
                [it["rating"] for it in sel if it.get("rating") is not None],
                sum(len(it.get("runs", ())) for it in sel),
            )
            if name != baseline:
                test = stats.paired_test(outcomes, base_outcomes, keys)
                row["p"] = test["p"]
                row["significant"] = bool(stats.significance_marker(test["p"]))
            rows.append(row)
    return rows


def significance(reports: Mapping[str, Mapping], baseline: str | None = None) -> dict:
    """Per variant: the exact sign-flip test against the baseline over all paired
    instructions (``"unit": "instruction"``, ``"n"`` instructions; see stats.paired_test)."""
    if not reports:
        return {}
    if baseline is None:
        baseline = "full" if "full" in reports else next(iter(reports))
    base = stats.instruction_outcomes(reports[baseline])
    out = {}
    for name, report in reports.items():
        if name == baseline:
            continue
        test = stats.paired_test(stats.instruction_outcomes(report), base)
        out[name] = {"against": baseline, **test}
    return out


# -- formatting --------------------------------------------------------------------


def _columns(rows: Sequence[Mapping]) -> list[str]:
    seen = {r["bin"] for r in rows}
    return [ALL] + [b for b in BINS if b in seen]


def _fmt_cell(row: Mapping | None) -> str:
    if row is None or not row["n"]:
        return "-"
    return f"{100 * row['success']:.1f}% ({row['n']}){stats.significance_marker(row['p'])}"


def _fmt_p(row: Mapping | None) -> str:
    if row is None or row["p"] is None:
        return ""
    return stats.format_p(row["p"]) + stats.significance_marker(row["p"])


def table_cells(rows: Sequence[Mapping]) -> tuple[list[str], list[list[str]]]:
    """Header and body cells: variant, one column per bin, the p-value of the All column."""
    cols = _columns(rows)
    header = ["variant"] + [("All" if c == ALL else c) for c in cols] + ["p vs baseline"]
    by = {(r["variant"], r["bin"]): r for r in rows}
    variants = list(dict.fromkeys(r["variant"] for r in rows))
    body = []
    for v in variants:
        body.append([v] + [_fmt_cell(by.get((v, c))) for c in cols] + [_fmt_p(by.get((v, ALL)))])
    return header, body


NOTE = (
    "success over instructions (each the mean over its start headings), n in brackets; "
    "p: exact sign-flip test of the per-instruction differences against the baseline, "
    "* p < 0.05"
)


def format_text(rows: Sequence[Mapping]) -> str:
    header, body = table_cells(rows)
    widths = [max(len(r[i]) for r in [header, *body]) for i in range(len(header))]
    lines = [
        "  ".join(
            c.ljust(w) if i == 0 else c.rjust(w) for i, (c, w) in enumerate(zip(r, widths))
        ).rstrip()
        for r in [header, *body]
    ]
    lines.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(lines + ["", NOTE]) + "\n"


def format_markdown(rows: Sequence[Mapping]) -> str:
    header, body = table_cells(rows)
    lines = [
        "| " + " | ".join(header) + " |",
        "|" + "|".join(["---"] + ["---:"] * (len(header) - 1)) + "|",
    ]
    lines += ["| " + " | ".join(r) + " |" for r in body]
    return "\n".join(lines + ["", NOTE]) + "\n"


# -- running -------------------------------------------------------------------------


def parse_variants(spec: str | None, known: Sequence[str] | None = None) -> list[str]:
    """``--variants`` -> names.  None: the four defaults; "a,b": exactly those;
    "+a,b": the defaults plus a and b.  Unknown names fail when ``known`` is given."""
    if spec is None or not spec.strip():
        names = list(DEFAULT_VARIANTS)
    else:
        text = spec.strip()
        extra = text.startswith("+")
        names = [n.strip() for n in text.lstrip("+").split(",") if n.strip()]
        if extra:
            names = list(DEFAULT_VARIANTS) + [n for n in names if n not in DEFAULT_VARIANTS]
        names = list(dict.fromkeys(names))
        if not names:
            raise MarcoError(f"--variants '{spec}': no variant named")
    if known is not None:
        unknown = [n for n in names if n not in known]
        if unknown:
            raise MarcoError(f"unknown variant '{unknown[0]}' (known: {', '.join(sorted(known))})")
    return names


def known_variants(rules: str | None = None) -> list[str]:
    """Variant names defined in the rules (``asp/variants.yaml``, and a ``--rules``
    folder's)."""
    return list(load_variants(rules))


def _summary_of(report: Mapping) -> dict:
    return {
        k: report[k]
        for k in ("options", "run", "summary", "by_director", "by_rating", "timing", "cluster")
        if k in report
    }


def run_ablation(
    paths: Sequence[str],
    maps_dir: str,
    variants: Sequence[str],
    jobs: int | None = None,
    limit: int | None = None,
    rules: str | None = None,
    follower: str = "asp",
    progress: Callable[[str], None] | None = None,
    keep_reports: bool = False,
    config: FollowerConfig | Mapping | None = None,
    cluster: str | None = None,
) -> dict:
    """Evaluate each variant (one after the other, each with the whole process pool, or
    with the whole Dask ``cluster``: one connection, or one LocalCluster, for them all).

    Returns ``{"follower", "files", "variants", "baseline", "table", "significance",
    "reports": {variant: {options, summary, by_director, by_rating, timing}},
    "crashed": {variant: runs that crashed, for variants with any}}``;
    with ``keep_reports`` also ``"full_reports"`` (the complete evaluation reports).
    ``config`` goes to the follower with every variant (e.g. mode, time_limit, cache).
    """
    if not variants:
        raise MarcoError("no variant to run")
    config = as_config(config)

    def config_of(name: str) -> FollowerConfig:
        return config.replace(variant=name, **({"rules": str(rules)} if rules else {}))

    # every variant's rules are checked before the first one runs
    check_followers(paths, maps_dir, follower, [config_of(n) for n in variants], limit)
    reports: dict[str, dict] = {}
    with contextlib.ExitStack() as stack:
        if cluster is not None:
            cluster = stack.enter_context(Cluster(cluster))
        for i, name in enumerate(variants, 1):
            if progress:
                progress(f"variant {name} ({i}/{len(variants)})")
            reports[name] = evaluate_files(
                list(paths),
                maps_dir,
                follower=follower,
                config=config_of(name),
                jobs=jobs,
                limit=limit,
                cluster=cluster,
            )
    baseline = "full" if "full" in reports else list(reports)[0]
    result = {
        "follower": follower,
        "files": [os.path.abspath(p) for p in paths],
        "variants": list(variants),
        "baseline": baseline,
        "table": ablation_table(reports, baseline),
        "significance": significance(reports, baseline),
        "reports": {name: _summary_of(r) for name, r in reports.items()},
        # runs on which a variant's follower failed with an error (evaluation.crashed_runs)
        "crashed": {name: r["crashed"] for name, r in reports.items() if r.get("crashed")},
    }
    if keep_reports:
        result["full_reports"] = reports
    return result
