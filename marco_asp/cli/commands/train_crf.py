"""``marco-asp train-crf``: train the CRF action tagger on SingleSentence files."""

from __future__ import annotations

import time
from collections import Counter
from pathlib import Path

from ...errors import MarcoError
from ...io.limits import require_folder
from ...language.tagging.derive import labelled_corpus
from ...language.tagging.inventory import chunks
from ...language.tagging.model import train
from .. import paths
from ..outputs import note


def add_arguments(parser) -> None:
    parser.add_argument("files", nargs="+", metavar="FILE", help="SingleSentence .xml files")
    parser.add_argument(
        "-o",
        "--output",
        required=True,
        metavar="MODEL",
        help="where to write the model (e.g. model.crfsuite)",
    )
    parser.add_argument(
        "--maps",
        default=None,
        metavar="DIR",
        help="folder with the maps (default: sail/maps beside the files)",
    )


def io_paths(args):
    """What the guard compares (marco_asp/io/guard.py): the model, the corpus and maps."""
    return paths.outputs(args, "output"), paths.files("corpus file", args.files) + paths.folder(
        "map", _maps(args)
    )


def _maps(args) -> str:
    """The maps folder: --maps, else sail/maps beside the first file."""
    return args.maps or str(Path(args.files[0]).resolve().parent / "maps")


def run(args) -> int:
    maps = args.maps or str(Path(args.files[0]).resolve().parent / "maps")
    require_folder(maps, "--maps")
    out = Path(args.output)
    if not out.resolve().parent.is_dir():
        raise MarcoError(f"-o {out}: folder {out.parent} does not exist")
    t0 = time.perf_counter()
    data = labelled_corpus(args.files, maps)
    t1 = time.perf_counter()
    train(((d.tokens, d.labels) for d in data), out)
    t2 = time.perf_counter()
    counts = Counter(c.action for d in data for c in chunks(d.labels))
    # the model file is the result: what is said about it is a note
    note(
        f"wrote {out}: trained on {len(data)} sentences ({sum(counts.values())} action chunks: "
        + ", ".join(f"{a} {n}" for a, n in counts.most_common())
        + f"); labels derived in {t1 - t0:.1f} s, CRF trained in {t2 - t1:.1f} s"
    )
    return 0
