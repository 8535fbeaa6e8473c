"""Exact McNemar test and standard errors, against values worked out by hand and scipy."""

from __future__ import annotations

import math

import pytest
from scipy.stats import binomtest

from marco_asp import stats


def test_binomial_two_sided_known_values():
    # 2 of 12: 2 * (C(12,0) + C(12,1) + C(12,2)) / 2**12 = 2 * 79 / 4096
    assert stats.binom_two_sided_half(2, 12) == pytest.approx(158 / 4096)
    # all 5 discordant pairs one way: 2 / 32
    assert stats.binom_two_sided_half(0, 5) == pytest.approx(0.0625)
    assert stats.binom_two_sided_half(5, 5) == pytest.approx(0.0625)
    # a tie is no evidence at all
    assert stats.binom_two_sided_half(3, 6) == 1.0
    assert stats.binom_two_sided_half(0, 0) == 1.0


def test_binomial_matches_scipy():
    for n in (1, 2, 7, 20, 61):
        for k in range(n + 1):
            assert stats.binom_two_sided_half(k, n) == pytest.approx(
                binomtest(k, n, 0.5).pvalue, rel=1e-9), (k, n)


def test_large_n_does_not_underflow():
    p = stats.binom_two_sided_half(400, 1000)
    assert 0 < p < 1e-9
    assert p == pytest.approx(binomtest(400, 1000, 0.5).pvalue, rel=1e-6)


def test_bad_counts_are_refused():
    with pytest.raises(ValueError):
        stats.binom_two_sided_half(5, 3)


def test_mcnemar_uses_only_discordant_pairs():
    assert stats.mcnemar_exact(10, 2) == pytest.approx(158 / 4096)
    assert stats.mcnemar_exact(2, 10) == stats.mcnemar_exact(10, 2)


def test_paired_test_counts_cells_over_common_runs():
    base = {("f", "a", 0): True, ("f", "a", 90): True, ("f", "b", 0): False,
            ("f", "c", 0): True, ("f", "only-base", 0): True}
    var = {("f", "a", 0): True, ("f", "a", 90): False, ("f", "b", 0): True,
           ("f", "c", 0): False, ("f", "only-var", 0): False}
    t = stats.paired_test(var, base)
    assert (t["pairs"], t["both"], t["baseline_only"], t["variant_only"], t["neither"]) == \
        (4, 1, 2, 1, 0)
    assert t["p"] == pytest.approx(1.0)  # 1 vs 2 discordant
    t2 = stats.paired_test(var, base, keys=[("f", "a", 0), ("f", "a", 90)])
    assert (t2["pairs"], t2["baseline_only"]) == (2, 1)


def test_run_outcomes_keys_by_file_id_and_start():
    report = {"items": [
        {"file": "x", "id": "1", "runs": [{"start": [1, 2, 0], "success": True},
                                          {"start": [1, 2, 90], "success": False}]},
        {"file": "y", "id": "1", "runs": [{"start": [1, 2, 0], "success": 1}]},
    ]}
    out = stats.run_outcomes(report)
    assert out == {("x", "1", (1, 2, 0)): True, ("x", "1", (1, 2, 90)): False,
                   ("y", "1", (1, 2, 0)): True}


def test_standard_error():
    assert stats.standard_error([]) is None
    assert stats.standard_error([1.0]) == 0.0
    # values 0,1,0,1: sample sd = sqrt(1/3), se = sqrt(1/3)/2
    assert stats.standard_error([0, 1, 0, 1]) == pytest.approx(math.sqrt(1 / 3) / 2)
    assert stats.mean([0.5, 1.0]) == 0.75 and stats.mean([]) is None


def test_marker():
    assert stats.significance_marker(0.01) == "*"
    assert stats.significance_marker(0.05) == ""
    assert stats.significance_marker(None) == ""
