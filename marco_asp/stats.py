"""Small statistics for the ablations: exact McNemar tests and standard errors.

The ablation compares each variant with ``full`` over the *same* runs (one run = one
instruction from one start heading, success is binary), so the right test is a paired
one: McNemar's, exact form.  Only the discordant pairs carry information; under the
null hypothesis each is equally likely to favour either side, so the p-value is a
two-sided binomial test with p = 1/2 on them.  Written out here (a dozen lines, exact
integer arithmetic) rather than pulled from scipy so the numbers are easy to audit.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence

#: a run's identity across reports: (file, item id, start pose)
RunKey = tuple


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


def mcnemar_exact(b: int, c: int) -> float:
    """Exact McNemar p-value from the discordant counts ``b`` (only A succeeds) and ``c``."""
    return binom_two_sided_half(min(b, c), b + c)


def run_outcomes(report: Mapping) -> dict[RunKey, bool]:
    """Binary success of every run of an evaluation report, keyed so reports can be paired."""
    out: dict[RunKey, bool] = {}
    for item in report.get("items", ()):
        for i, run in enumerate(item.get("runs", ())):
            start = run.get("start")
            key = (item.get("file"), item.get("id"), tuple(start) if start else i)
            out[key] = bool(run.get("success"))
    return out


def paired_test(variant: Mapping[RunKey, bool], baseline: Mapping[RunKey, bool],
                keys: Iterable[RunKey] | None = None) -> dict:
    """McNemar's exact test of ``variant`` against ``baseline`` over their common runs.

    ``keys`` restricts the pairing (e.g. to the runs of one rating bin).  Returns the
    four cell counts, the number of pairs and the p-value.
    """
    common = set(variant) & set(baseline)
    if keys is not None:
        common &= set(keys)
    both = base_only = variant_only = neither = 0
    for k in common:
        v, b = variant[k], baseline[k]
        if v and b:
            both += 1
        elif b:
            base_only += 1
        elif v:
            variant_only += 1
        else:
            neither += 1
    return {
        "pairs": len(common),
        "both": both,
        "baseline_only": base_only,
        "variant_only": variant_only,
        "neither": neither,
        "p": mcnemar_exact(base_only, variant_only),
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
