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
from itertools import islice
from pathlib import Path

from ...errors import MarcoError
from ...io.limits import why_not
from .features import sentence_features
from .tokens import Tok

#: L1/L2 regularisation and iterations (crfsuite's L-BFGS); defaults of CRF chunkers
TRAIN_PARAMS = {"c1": 0.1, "c2": 0.01, "max_iterations": 100, "feature.possible_transitions": True}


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
        self.transitions = dict(info.transitions)  # (from, to) -> weight
        self.state = defaultdict(dict)  # attribute -> {label: weight}
        for (attr, label), w in info.state_features.items():
            self.state[attr][label] = w
        self._label_index = {y: i for i, y in enumerate(self.labels)}
        #: _trans[j][i]: the weight of the transition labels[j] -> labels[i]
        self._trans = [
            [self.transitions.get((a, b), 0.0) for b in self.labels] for a in self.labels
        ]

    @classmethod
    def load(cls, path: str | Path) -> "CrfModel":
        """A saved model; a missing or unreadable file is one clear MarcoError line."""
        import pycrfsuite

        path = Path(path)
        if not path.is_file():
            raise MarcoError(
                f"CRF model {path}: {why_not(path)} (want a model file: marco-asp train-crf)"
            )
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

    def _node_scores(self, tokens: list[Tok]) -> list[list[float]]:
        """Per token, the state score of every label (in ``self.labels``' order)."""
        index = self._label_index
        rows = []
        for feats in sentence_features(tokens):
            row = [0.0] * len(index)
            for attr in feats:
                for label, w in self.state.get(attr, {}).items():
                    row[index[label]] += w
            rows.append(row)
        return rows

    def nbest(self, tokens: list[Tok], n: int = 10) -> list[tuple[list[str], float]]:
        """The ``n`` best (labels, score) by the model's score, best first (k-best Viterbi).

        ``beams[y]`` holds the n best (score, sequence) ending in label y, best first.
        A sequence's extension by y adds the same amount to every item of one
        predecessor's beam, so each beam stays sorted and the n best ending in y are
        a lazy merge of the predecessors' beams (n + labels steps, not n x labels)."""
        if not tokens:
            return [([], 0.0)]
        nodes = self._node_scores(tokens)
        labels = self.labels
        trans = self._trans
        beams = [[(nodes[0][i], (y,))] for i, y in enumerate(labels)]
        for t in range(1, len(tokens)):
            row = nodes[t]
            new = []
            for i, y in enumerate(labels):
                node = row[i]
                moved = [_extended(beam, trans[j][i], node) for j, beam in enumerate(beams)]
                best = islice(heapq.merge(*moved, reverse=True), n)
                new.append([(score, seq + (y,)) for score, seq in best])
            beams = new
        final = islice(heapq.merge(*beams, reverse=True), n)
        return [(list(seq), score) for score, seq in final]


def _extended(beam, transition: float, node: float):
    """A beam's items extended by one label, lazily (their order is the beam's)."""
    for score, seq in beam:
        yield score + transition + node, seq
