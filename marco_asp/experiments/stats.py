"""Paired statistics over instructions: the exact sign-flip test and standard errors.

Two runs of the corpus (an ablation variant against ``full``, or ``compare``'s two
reports) are paired by *instruction*.  The start headings of one instruction are not
independent trials (one text, one map, one route), so the unit is the instruction and
its success is the mean over its start headings: 0, 1/4, ..., 1 for a paragraph.

The test is the exact two-sided **sign-flip permutation test** on the per-instruction
differences d_i = variant_i - baseline_i.  Under the null hypothesis (the change makes
no difference) the sign of each d_i is equally likely + or -, independently; the
statistic is T = sum d_i and the p-value is P(|T*| >= |T|) over all 2^n sign flips.
Instructions with d_i = 0 flip to themselves and carry no information.  When every
non-zero |d_i| is the same (e.g. single sentences, one heading each) this is exactly
the sign test, i.e. McNemar's exact test, and is computed with integer arithmetic.
Otherwise the null distribution of T is built exactly by convolving, for each distinct
|d| (differences are exact fractions, scaled to integers), the binomial distribution
of how many of its instructions flip: no sampling and no normal approximation, only
float64 rounding of probabilities (all terms positive, so no cancellation).
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Iterable, Mapping, Sequence
from fractions import Fraction
from pathlib import Path

#: what the test's JSON entries say about themselves
UNIT = "instruction"
TEST = "exact sign-flip permutation test on per-instruction differences (two-sided)"

#: an instruction's identity across reports: (corpus file name, item id, start pose)
ItemKey = tuple


def binom_two_sided_half(k: int, n: int) -> float:
    """Two-sided exact binomial p-value of ``k`` successes in ``n`` trials with p = 1/2.

    With p = 1/2 the distribution is symmetric, so the two-sided p-value is twice the
    smaller tail, capped at 1.
    """
    if n < 0 or k < 0 or k > n:
        raise ValueError(f"need 0 <= k <= n, got k={k}, n={n}")
    if n == 0:
        return 1.0
    low = min(k, n - k)
    tail = sum(math.comb(n, i) for i in range(low + 1))
    # exact rational arithmetic until the very end: no underflow for large n
    return min(1.0, 2 * tail / 2**n)


def item_key(item: Mapping) -> ItemKey:
    """Key of a report item: the file's *name* (runs made from other folders still pair),
    the item id and the start pose (x, y, heading or -1)."""
    start = item.get("start")
    return (
        Path(str(item.get("file"))).name,
        item.get("id"),
        tuple(start) if start is not None else None,
    )


def item_success(item: Mapping) -> Fraction:
    """An item's success as an exact fraction: successful runs / runs."""
    runs = item.get("runs") or ()
    if runs:
        return Fraction(sum(bool(r.get("success")) for r in runs), len(runs))
    # a report without runs: its recorded mean, read back as the fraction it was
    return Fraction(float(item.get("success") or 0.0)).limit_denominator(64)


def instruction_outcomes(report: Mapping) -> dict[ItemKey, Fraction]:
    """Success of every instruction of an evaluation report, keyed so reports can be paired."""
    return {item_key(it): item_success(it) for it in report.get("items", ())}


def sign_flip_p(diffs: Iterable[Fraction | int]) -> float:
    """Two-sided p-value of the exact sign-flip permutation test on paired ``diffs``."""
    values = [Fraction(d) for d in diffs if d]
    if not values:
        return 1.0
    scale = math.lcm(*(v.denominator for v in values))
    ints = [int(v * scale) for v in values]
    common = math.gcd(*ints)
    ints = [v // common for v in ints]
    observed = abs(sum(ints))
    if observed == 0:
        return 1.0
    sizes = Counter(abs(v) for v in ints)
    if len(sizes) == 1:
        # one magnitude: T is determined by how many are positive, the sign test
        return binom_two_sided_half(sum(v > 0 for v in ints), len(ints))
    import numpy as np

    # distribution of T + total over 0..2*total (T = sum of +-a): one binomial per size a
    dist = np.ones(1)
    total = 0
    for a, m in sorted(sizes.items()):
        pmf = np.array([math.comb(m, k) / 2**m for k in range(m + 1)])
        spread = np.zeros(2 * a * m + 1)
        spread[:: 2 * a] = pmf  # k of the m flip to +a: T moves by a * (2k - m)
        dist = np.convolve(dist, spread)
        total += a * m
    # symmetric about 0: P(|T| >= t) = 2 P(T >= t) for t > 0
    return float(min(1.0, 2.0 * dist[total + observed :].sum()))


def paired_test(
    variant: Mapping[ItemKey, Fraction],
    baseline: Mapping[ItemKey, Fraction],
    keys: Iterable[ItemKey] | None = None,
) -> dict:
    """The exact sign-flip test of ``variant`` against ``baseline`` over their common
    instructions (``keys`` restricts them, e.g. to one rating bin).

    Returns ``{"unit": "instruction", "test", "n" (instructions paired), "won" (variant
    better), "lost" (baseline better), "tied", "mean_difference" (variant - baseline, in
    success 0..1), "p"}``.
    """
    common = set(variant) & set(baseline)
    if keys is not None:
        common &= set(keys)
    diffs = [Fraction(variant[k]) - Fraction(baseline[k]) for k in common]
    return {
        "unit": UNIT,
        "test": TEST,
        "n": len(diffs),
        "won": sum(d > 0 for d in diffs),
        "lost": sum(d < 0 for d in diffs),
        "tied": sum(d == 0 for d in diffs),
        "mean_difference": float(sum(diffs) / len(diffs)) if diffs else 0.0,
        "p": sign_flip_p(diffs),
    }


def mean(values: Sequence[float]) -> float | None:
    return sum(values) / len(values) if values else None


def standard_error(values: Sequence[float]) -> float | None:
    """Standard error of the mean (sample standard deviation / sqrt(n)); 0 for one value."""
    n = len(values)
    if n == 0:
        return None
    if n == 1:
        return 0.0
    m = sum(values) / n
    var = sum((v - m) ** 2 for v in values) / (n - 1)
    return math.sqrt(var / n)


def significance_marker(p: float | None, alpha: float = 0.05) -> str:
    """'*' where the difference is significant at ``alpha``, '' otherwise."""
    return "*" if p is not None and p < alpha else ""


def format_p(p: float | None) -> str:
    """A p-value as the tables print it: 2 significant digits below 0.001, else 3 places."""
    if p is None:
        return ""
    return f"{p:.2g}" if p < 0.001 else f"{p:.3f}"
