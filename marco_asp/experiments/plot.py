"""The rating plot: success against mean human rating per variant (the paper's Figure 5).

One line per variant (and the human followers), one point per rating bin at the mean
rating of the instructions in that bin, with standard-error bars over instructions and a
star where the table has one (the per-instruction paired test against the baseline).
Files without ratings (SAIL) have no bins: then the plot is a bar chart of overall
success with the same bars and stars.
matplotlib runs headless (Agg); the PNG is written to a temporary file and renamed, so
a failed plot never leaves half a file behind.
"""

from __future__ import annotations

import io
from collections.abc import Mapping, Sequence
from pathlib import Path

from ..errors import MarcoError
from ..io.atomic import write_bytes
from .ablation import ALL, BINS, HUMAN
from .protocol import RATING_BINS

#: bin -> its centre, used when a bin has no mean rating recorded
BIN_CENTRES = {name: (low + high) / 2 for name, low, high in RATING_BINS}


def _x(row: Mapping) -> float:
    """A bin's x position: the mean rating of its instructions, else the bin centre."""
    return row["mean_rating"] if row["mean_rating"] is not None else BIN_CENTRES[row["bin"]]


def _series(rows: Sequence[Mapping]) -> dict[str, list[Mapping]]:
    out: dict[str, list[Mapping]] = {}
    for r in rows:
        out.setdefault(r["variant"], []).append(r)
    return out


def _stars(ax, xs, tops, flags, color) -> None:
    """A '*' above each point whose paired test against the baseline is significant:
    the same marker, from the same per-instruction test, as the table's cells."""
    for x, top, flag in zip(xs, tops, flags):
        if flag:
            ax.annotate(
                "*",
                (x, top),
                textcoords="offset points",
                xytext=(0, 1),
                ha="center",
                va="bottom",
                color=color,
                fontsize=13,
                fontweight="bold",
            )


def _bin_counts(ax, rows: Sequence[Mapping]) -> None:
    """n (instructions) per rating bin along the top of the plot; where the series differ
    (the human row may have fewer instructions with a human figure) each n is given."""
    for b in BINS:
        cells = [r for r in rows if r["bin"] == b and r["n"]]
        if not cells:
            continue
        ns = list(dict.fromkeys(r["n"] for r in cells))
        x = sum(_x(r) for r in cells) / len(cells)
        ax.annotate(
            "n=" + "/".join(map(str, ns)),
            (x, 108),
            textcoords="offset points",
            xytext=(0, -2),
            ha="center",
            va="top",
            fontsize=8,
            color="0.3",
        )


def plot_ablation(rows: Sequence[Mapping], path: str | Path, title: str | None = None) -> Path:
    """Draw the ablation table ``rows`` (from :func:`ablation_table`) into a PNG at ``path``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    path = Path(path)
    if not rows:
        raise MarcoError(f"{path}: nothing to plot (no ablation rows)")
    series = _series(rows)
    rated = any(r["bin"] != ALL and r["n"] for r in rows)
    fig, ax = plt.subplots(figsize=(7, 4.5), dpi=110)
    try:
        if rated:
            for k, (name, rs) in enumerate(series.items()):
                # a small sideways dodge per series keeps equal lines and bars apart
                dodge = 0.04 * (k - (len(series) - 1) / 2)
                pts = sorted(
                    (
                        _x(r) + dodge,
                        100 * r["success"],
                        100 * (r["se"] or 0.0),
                        bool(r.get("significant")),
                    )
                    for r in rs
                    if r["bin"] in BINS and r["n"]
                )
                if not pts:
                    continue
                xs, ys, es, stars = zip(*pts)
                style = (
                    dict(color="black", linestyle="--", marker="s")
                    if name == HUMAN
                    else dict(marker="o")
                )
                line = ax.errorbar(xs, ys, yerr=es, capsize=3, label=name, clip_on=False, **style)
                _stars(ax, xs, [y + e for y, e in zip(ys, es)], stars, line[0].get_color())
            _bin_counts(ax, rows)
            ax.set_xlabel(
                "mean human rating of the instructions (bin mean); n = instructions in the bin"
            )
            ax.set_xlim(1, 6)
            for edge in [high for _, _, high in RATING_BINS][:-1]:
                ax.axvline(edge, color="0.85", linewidth=0.8, zorder=0)
        else:
            names = [n for n, rs in series.items() if any(r["bin"] == ALL for r in rs)]
            alls = [next(r for r in series[n] if r["bin"] == ALL) for n in names]
            ys = [100 * (r["success"] or 0) for r in alls]
            es = [100 * (r["se"] or 0) for r in alls]
            ax.bar(
                range(len(names)),
                ys,
                yerr=es,
                capsize=4,
                color=["0.4" if n == HUMAN else "C0" for n in names],
            )
            for k, r in enumerate(alls):  # n on each bar, also on a bar of height 0
                ax.annotate(
                    f"n={r['n']}",
                    (k, 0),
                    textcoords="offset points",
                    xytext=(0, 3),
                    ha="center",
                    va="bottom",
                    fontsize=8,
                    color="white" if ys[k] > 8 else "black",
                )
            _stars(
                ax,
                range(len(names)),
                [y + e for y, e in zip(ys, es)],
                [bool(r.get("significant")) for r in alls],
                "black",
            )
            ax.set_xticks(range(len(names)), names, rotation=20, ha="right")
            ax.set_xlabel("variant (no ratings in these files: overall success)")
        ax.set_ylabel("success (%)")
        # a little room below 0 and above 100: points at 0 (or 100) stay whole
        ax.set_ylim(-6, 108)
        ax.axhline(0, color="0.6", linewidth=0.8, zorder=0)
        ax.grid(axis="y", color="0.9")
        ax.set_title(
            title
            or ("Success by instruction rating" if rated else "Overall success")
            + "\nerror bars: standard error over instructions;"
            " * paired test against the baseline, p < 0.05",
            fontsize="medium",
        )
        if rated:
            # lower right: success grows with the rating, so that corner stays empty
            ax.legend(loc="lower right", fontsize="small", framealpha=0.9)
        fig.tight_layout()
        buf = io.BytesIO()
        fig.savefig(buf, format="png")
        write_bytes(path, buf.getvalue())
    finally:
        plt.close(fig)
    return path
