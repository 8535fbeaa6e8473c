"""The CRF's features: Shimizu & Haas's Table 2, over tokens and their lexicon classes.

Node features of token j: the tokens x[j-4] .. x[j+3] (each with its offset), the same
window of lexicon classes (:attr:`Tok.lexclass`: the category for floors, objects and
pictures, so nothing names one map's things), and the pairs (x[j-1], x[j]) and
(x[j], x[j+1]) of tokens and of classes; a bias feature stands for "no
lexicalisation".  Transition features (label pairs) are the CRF's own.
"""

from __future__ import annotations

from .tokens import Tok

WINDOW = range(-4, 4)  # x[j-4] .. x[j+3]


def token_features(tokens: list[Tok], j: int) -> list[str]:
    n = len(tokens)

    def word(i: int) -> str:
        return tokens[i].word if 0 <= i < n else ("<s>" if i < 0 else "</s>")

    def cls(i: int) -> str:
        return tokens[i].lexclass if 0 <= i < n else ("<s>" if i < 0 else "</s>")

    feats = ["bias"]
    for d in WINDOW:
        feats.append(f"w[{d}]={word(j + d)}")
        feats.append(f"c[{d}]={cls(j + d)}")
    feats.append(f"w[-1,0]={word(j - 1)}|{word(j)}")
    feats.append(f"w[0,1]={word(j)}|{word(j + 1)}")
    feats.append(f"c[-1,0]={cls(j - 1)}|{cls(j)}")
    feats.append(f"c[0,1]={cls(j)}|{cls(j + 1)}")
    return feats


def sentence_features(tokens: list[Tok]) -> list[list[str]]:
    return [token_features(tokens, j) for j in range(len(tokens))]
