"""The rating plot: n per point, points at 0 kept whole."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from marco_asp.experiments.plot import plot_ablation


def _rows():
    rows = []
    for variant, successes in (
        ("full", (0.5, 0.6, 0.7, 0.8)),
        ("explicit_only", (0.0, 0.2, 0.3, 0.4)),
    ):
        for (b, x), s in zip(
            (("1-2.5", 2.0), ("2.5-3.5", 3.0), ("3.5-5", 4.2), ("5-6", 5.5)), successes
        ):
            rows.append(
                {
                    "variant": variant,
                    "bin": b,
                    "n": 7,
                    "success": s,
                    "se": 0.1,
                    "mean_rating": x,
                    "significant": False,
                }
            )
    return rows


def _figure(tmp_path, monkeypatch, rows):
    figures = []
    monkeypatch.setattr(plt, "close", lambda fig=None: figures.append(fig))
    plot_ablation(rows, tmp_path / "p.png")
    assert (tmp_path / "p.png").stat().st_size > 0
    return figures[0].axes[0]


def test_points_at_zero_stay_visible_and_n_is_shown(tmp_path, monkeypatch):
    ax = _figure(tmp_path, monkeypatch, _rows())
    low, high = ax.get_ylim()
    assert low < 0 and high > 100  # a point at 0 % (or 100 %) is drawn whole
    labels = [t.get_text() for t in ax.texts]
    assert labels.count("n=7") == 4  # one per rating bin: both variants ran the same 7


def test_the_bar_chart_shows_n_on_every_bar(tmp_path, monkeypatch):
    rows = [
        {
            "variant": v,
            "bin": "all",
            "n": n,
            "success": s,
            "se": 0.0,
            "mean_rating": None,
            "significant": False,
        }
        for v, n, s in (("full", 9, 0.5), ("explicit_only", 9, 0.0))
    ]
    ax = _figure(tmp_path, monkeypatch, rows)
    assert [t.get_text() for t in ax.texts].count("n=9") == 2
