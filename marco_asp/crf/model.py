"""The linear-chain CRF (python-crfsuite): training, saving, loading, n-best labellings.

crfsuite's tagger gives only the best labelling; the map-constrained decoding needs
the n best, so :meth:`CrfModel.nbest` scores label sequences with the model's own
weights (state features + transitions, read from the model file) by a k-best Viterbi.
Its first sequence is crfsuite's own answer (a test checks it).
"""

from __future__ import annotations

import heapq
import os
import tempfile
from collections import defaultdict
from pathlib import Path

from ..errors import MarcoError
from .features import sentence_features
from .tokens import Tok

#: L1/L2 regularisation and iterations (crfsuite's L-BFGS); defaults of CRF chunkers
TRAIN_PARAMS = {"c1": 0.1, "c2": 0.01, "max_iterations": 100,
                "feature.possible_transitions": True}


def train(examples, path: str | Path, params: dict | None = None) -> "CrfModel":
    """Train on (tokens, labels) pairs and write the model to ``path`` (atomically)."""
    import pycrfsuite

    path = Path(path)
    if not path.resolve().parent.is_dir():
        raise MarcoError(f"{path}: folder {path.parent} does not exist")
    trainer = pycrfsuite.Trainer(verbose=False)
    n = 0
    for tokens, labels in examples:
        if tokens:
            trainer.append(sentence_features(tokens), list(labels))
            n += 1
    if n == 0:
        raise MarcoError("no training sentences")
    trainer.set_params({**TRAIN_PARAMS, **(params or {})})
    fd, tmp = tempfile.mkstemp(dir=path.resolve().parent, prefix=f".{path.name}.", suffix=".tmp")
    os.close(fd)
    try:
        trainer.train(tmp)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
    return CrfModel.load(path)


class CrfModel:
    def __init__(self, tagger, path: Path):
        self.tagger = tagger
        self.path = path
        info = tagger.info()
        self.labels = list(tagger.labels())
        self.transitions = dict(info.transitions)        # (from, to) -> weight
        self.state = defaultdict(dict)                    # attribute -> {label: weight}
        for (attr, label), w in info.state_features.items():
            self.state[attr][label] = w

    @classmethod
    def load(cls, path: str | Path) -> "CrfModel":
        """A saved model; a missing or unreadable file is one clear MarcoError line."""
        import pycrfsuite

        path = Path(path)
        if not path.is_file():
            raise MarcoError(f"CRF model {path}: no such file (train one with marco-asp train-crf)")
        tagger = pycrfsuite.Tagger()
        try:
            tagger.open(str(path))
            if not tagger.labels():
                raise ValueError("no labels")
        except (OSError, ValueError, RuntimeError) as exc:
            raise MarcoError(f"CRF model {path}: not a crfsuite model file ({exc})") from None
        return cls(tagger, path)

    def tag(self, tokens: list[Tok]) -> list[str]:
        """crfsuite's own best labelling."""
        return list(self.tagger.tag(sentence_features(tokens))) if tokens else []

    def _node_scores(self, tokens: list[Tok]) -> list[dict[str, float]]:
        rows = []
        for feats in sentence_features(tokens):
            row = dict.fromkeys(self.labels, 0.0)
            for attr in feats:
                for label, w in self.state.get(attr, {}).items():
                    row[label] += w
            rows.append(row)
        return rows

    def nbest(self, tokens: list[Tok], n: int = 10) -> list[tuple[list[str], float]]:
        """The ``n`` best (labels, score) by the model's score, best first (k-best Viterbi)."""
        if not tokens:
            return [([], 0.0)]
        nodes = self._node_scores(tokens)
        labels = self.labels
        # beams[y] = the n best (score, sequence) ending in label y
        beams = {y: [(nodes[0][y], (y,))] for y in labels}
        for t in range(1, len(tokens)):
            new = {}
            for y in labels:
                cands = []
                for yp, items in beams.items():
                    tr = self.transitions.get((yp, y), 0.0)
                    for score, seq in items:
                        cands.append((score + tr + nodes[t][y], seq + (y,)))
                new[y] = heapq.nlargest(n, cands)
            beams = new
        final = heapq.nlargest(n, (item for items in beams.values() for item in items))
        return [(list(seq), score) for score, seq in final]
