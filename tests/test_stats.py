"""The exact sign-flip test over instructions and standard errors, against values worked
out by hand, full enumeration, an integer reference and scipy."""

from __future__ import annotations

import itertools
import math
import random
from fractions import Fraction

import pytest
from scipy.stats import binomtest, permutation_test

from marco_asp.experiments import stats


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
                binomtest(k, n, 0.5).pvalue, rel=1e-9
            ), (k, n)


def test_large_n_does_not_underflow():
    p = stats.binom_two_sided_half(400, 1000)
    assert 0 < p < 1e-9
    assert p == pytest.approx(binomtest(400, 1000, 0.5).pvalue, rel=1e-6)


def test_bad_counts_are_refused():
    with pytest.raises(ValueError):
        stats.binom_two_sided_half(5, 3)


def _enumerate_p(diffs):
    """Reference: the sign-flip p-value by listing all 2^n sign patterns (exact fractions)."""
    diffs = [Fraction(d) for d in diffs]
    observed = abs(sum(diffs))
    hits = sum(
        abs(sum(s * d for s, d in zip(signs, diffs))) >= observed
        for signs in itertools.product((1, -1), repeat=len(diffs))
    )
    return hits / 2 ** len(diffs)


def _dp_exact_p(diffs):
    """Reference for many instructions: the distribution of sums with Python integers
    (exact counts, slow), one instruction at a time."""
    diffs = [Fraction(d) for d in diffs if d]
    scale = math.lcm(*(d.denominator for d in diffs))
    ints = [abs(int(d * scale)) for d in diffs]
    observed = abs(sum(int(d * scale) for d in diffs))
    counts = {0: 1}
    for a in ints:
        nxt = {}
        for s, c in counts.items():
            nxt[s + a] = nxt.get(s + a, 0) + c
            nxt[s - a] = nxt.get(s - a, 0) + c
        counts = nxt
    return Fraction(sum(c for s, c in counts.items() if abs(s) >= observed), 2 ** len(ints))


def test_sign_flip_with_one_magnitude_is_the_sign_test():
    # 10 instructions better with the baseline, 2 with the variant, all by a whole run
    diffs = [-1] * 10 + [1] * 2 + [0] * 30
    assert stats.sign_flip_p(diffs) == pytest.approx(158 / 4096)
    assert stats.sign_flip_p(diffs) == pytest.approx(binomtest(2, 12, 0.5).pvalue, rel=1e-12)
    # quarters all of one size are the same sign test
    assert stats.sign_flip_p([Fraction(-1, 4)] * 10 + [Fraction(1, 4)] * 2) == pytest.approx(
        158 / 4096
    )


def test_sign_flip_by_hand():
    # differences -1 and -3/4: sums of the four sign patterns are +-7/4, +-1/4; |T| = 7/4
    assert stats.sign_flip_p([-1, Fraction(-3, 4)]) == pytest.approx(0.5)
    # -1, -1/2, +1/4: |T| = 5/4; patterns reaching |sum| >= 5/4: (+-)(1 + 1/2 - 1/4)... 4 of 8
    assert stats.sign_flip_p([-1, Fraction(-1, 2), Fraction(1, 4)]) == pytest.approx(
        _enumerate_p([-1, Fraction(-1, 2), Fraction(1, 4)])
    )
    assert stats.sign_flip_p([]) == 1.0 and stats.sign_flip_p([0, 0]) == 1.0
    assert stats.sign_flip_p([Fraction(1, 2), Fraction(-1, 2)]) == 1.0


def test_sign_flip_matches_enumeration_and_scipy_on_small_samples():
    rng = random.Random(13)
    quarters = [Fraction(k, 4) for k in range(-4, 5)]
    for _ in range(40):
        n = rng.randint(1, 11)
        diffs = [rng.choice(quarters) for _ in range(n)]
        assert stats.sign_flip_p(diffs) == pytest.approx(_enumerate_p(diffs), rel=1e-12), diffs
    for _ in range(5):
        n = rng.randint(6, 10)
        base = [Fraction(rng.randint(0, 4), 4) for _ in range(n)]
        var = [Fraction(rng.randint(0, 4), 4) for _ in range(n)]
        ref = permutation_test(
            ([float(v) for v in var], [float(b) for b in base]),
            lambda x, y: sum(x) - sum(y),
            permutation_type="samples",
            n_resamples=2**n,
            alternative="two-sided",
        )
        assert stats.sign_flip_p([v - b for v, b in zip(var, base)]) == pytest.approx(
            ref.pvalue, rel=1e-9
        )


def test_sign_flip_large_samples_are_exact_and_tiny():
    rng = random.Random(7)
    sizes = [Fraction(k, 4) for k in (1, 2, 3, 4)]
    # 300 instructions, most better with the baseline: a p-value far below 1e-9
    diffs = [-rng.choice(sizes) if rng.random() < 0.8 else rng.choice(sizes) for _ in range(300)]
    p = stats.sign_flip_p(diffs)
    ref = _dp_exact_p(diffs)
    assert 0 < p < 1e-9
    assert p == pytest.approx(float(ref), rel=1e-9)
    # symmetric in the direction, blind to ties
    assert stats.sign_flip_p([-d for d in diffs] + [0] * 50) == pytest.approx(p, rel=1e-12)


def test_sign_flip_copes_with_thousands_of_instructions():
    diffs = [Fraction(-k % 4 + 1, 4) * (1 if k % 3 else -1) for k in range(4000)]
    p = stats.sign_flip_p(diffs)
    assert 0 < p < 1e-30


def test_paired_test_pairs_instructions_and_counts_wins():
    base = {
        ("f", "a", (1, 1, -1)): Fraction(1),
        ("f", "b", (1, 1, -1)): Fraction(1, 4),
        ("f", "c", (1, 1, -1)): Fraction(1, 2),
        ("f", "only-base", (1, 1, -1)): Fraction(1),
    }
    var = {
        ("f", "a", (1, 1, -1)): Fraction(1, 2),
        ("f", "b", (1, 1, -1)): Fraction(1),
        ("f", "c", (1, 1, -1)): Fraction(1, 2),
        ("f", "only-var", (1, 1, -1)): Fraction(0),
    }
    t = stats.paired_test(var, base)
    assert (t["unit"], t["n"], t["won"], t["lost"], t["tied"]) == ("instruction", 3, 1, 1, 1)
    assert t["mean_difference"] == pytest.approx((-0.5 + 0.75) / 3)
    assert t["p"] == pytest.approx(_enumerate_p([Fraction(-1, 2), Fraction(3, 4)]))
    t2 = stats.paired_test(var, base, keys=[("f", "a", (1, 1, -1))])
    assert (t2["n"], t2["lost"], t2["p"]) == (1, 1, 1.0)


def test_instruction_outcomes_are_exact_means_over_headings():
    report = {
        "items": [
            {
                "file": "/some/dir/x.xml",
                "id": "1",
                "start": [1, 2, -1],
                "runs": [
                    {"start": [1, 2, 0], "success": True},
                    {"start": [1, 2, 90], "success": False},
                    {"start": [1, 2, 180], "success": True},
                    {"start": [1, 2, 270], "success": True},
                ],
            },
            {"file": "y.xml", "id": "1", "start": [1, 2, 0], "runs": [{"success": 1}]},
        ]
    }
    out = stats.instruction_outcomes(report)
    assert out == {("x.xml", "1", (1, 2, -1)): Fraction(3, 4), ("y.xml", "1", (1, 2, 0)): 1}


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
