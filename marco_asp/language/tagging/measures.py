"""Shimizu & Haas's chunk measures: exact match and overlap match (recall, precision, F1).

Only action chunks count (``O`` tokens do not).  *Exact*: a predicted chunk is right
when a reference chunk has the same action and the same first and last token.
*Overlap* (lenient): a predicted chunk is right when it shares a token with a
reference chunk of the same action; recall counts the reference chunks some
predicted chunk of the same action overlaps.
"""

from __future__ import annotations

from .inventory import chunks


def _prf(hit_p: int, n_p: int, hit_r: int, n_r: int) -> dict:
    p = hit_p / n_p if n_p else 0.0
    r = hit_r / n_r if n_r else 0.0
    f = 2 * p * r / (p + r) if p + r else 0.0
    return {"precision": p, "recall": r, "f1": f, "predicted": n_p, "reference": n_r}


def match_scores(pairs) -> dict:
    """{"exact": {...}, "overlap": {...}} over (reference labels, predicted labels) pairs."""
    n_p = n_r = exact = ov_p = ov_r = 0
    for ref, pred in pairs:
        rc, pc = chunks(ref), chunks(pred)
        n_p += len(pc)
        n_r += len(rc)
        rset = {(c.action, c.start, c.end) for c in rc}
        exact += sum((c.action, c.start, c.end) in rset for c in pc)

        def overlaps(a, b):
            return a.action == b.action and a.start < b.end and b.start < a.end

        ov_p += sum(any(overlaps(c, r) for r in rc) for c in pc)
        ov_r += sum(any(overlaps(r, c) for c in pc) for r in rc)
    return {"exact": _prf(exact, n_p, exact, n_r), "overlap": _prf(ov_p, n_p, ov_r, n_r)}
