"""Edit distance between two words (Levenshtein, optionally with Damerau's
transpositions of two letters, "teh" -> "the").

The same algorithm as nltk's ``nltk.metrics.distance.edit_distance`` (unit costs; the
transposition case of the Wikipedia Damerau-Levenshtein pseudo-code), kept here so that
spelling repair need not import nltk: that import costs about 3 s (nltk pulls in scipy)
and was most of the front end's start-up.  ``tests/test_language_grammar.py`` checks
both agree.
"""

from __future__ import annotations


def edit_distance(s1: str, s2: str, transpositions: bool = False) -> int:
    len1, len2 = len(s1), len(s2)
    lev = [[0] * (len2 + 1) for _ in range(len1 + 1)]
    for i in range(len1 + 1):
        lev[i][0] = i
    for j in range(len2 + 1):
        lev[0][j] = j
    # where each letter was last seen in s1 (for transpositions)
    last_left_t = dict.fromkeys(set(s1) | set(s2), 0)
    for i in range(1, len1 + 1):
        c1 = s1[i - 1]
        last_right_buf = 0
        row, prev = lev[i], lev[i - 1]
        for j in range(1, len2 + 1):
            c2 = s2[j - 1]
            last_left = last_left_t[c2]
            last_right = last_right_buf
            if c1 == c2:
                last_right_buf = j
            sub = prev[j - 1] + (c1 != c2)
            best = min(prev[j] + 1, row[j - 1] + 1, sub)
            if transpositions and last_left > 0 and last_right > 0:
                best = min(best, lev[last_left - 1][last_right - 1]
                           + i - last_left + j - last_right - 1)
            row[j] = best
        last_left_t[c1] = i
    return lev[len1][len2]
