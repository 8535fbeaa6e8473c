"""The scoring protocol of ``../shared/corpus/README.md``: which start headings a run
takes, what counts as success, the Table 1 bins of human rating, and the instructions
and maps of corpus files, checked against each other.

- single sentence: success when the final pose (x, y, heading) equals the last gold
  pose; where the start heading is unknown (-1) the four start headings are run and
  the item scores the mean;
- paragraph: success when the final place is the intended destination ``end``; the
  four start headings are always run and the item scores the mean.
"""

from __future__ import annotations

from ..errors import CorpusError, MarcoError
from ..world.corpus import Instruction, load_corpus
from ..world.maps import HEADINGS, Map, find_map
from ..world.simulator import Pose

TASKS = ("single", "paragraph")
TASK_TITLES = {"single": "single sentences", "paragraph": "paragraphs"}

#: the MARCO paper's Table 1 bins of mean human rating: x < rating <= y.  The scale's
#: floor (a mean of exactly 1) belongs to the first bin, as nothing lies below it.
RATING_BINS = (("1-2.5", 1.0, 2.5), ("2.5-3.5", 2.5, 3.5), ("3.5-5", 3.5, 5.0), ("5-6", 5.0, 6.0))


def rating_bin(rating: float | None) -> str | None:
    """The bin name of a mean human rating (x < rating <= y), None outside 1..6."""
    if rating is None:
        return None
    if rating == RATING_BINS[0][1]:
        return RATING_BINS[0][0]
    for name, low, high in RATING_BINS:
        if low < rating <= high:
            return name
    return None


def start_headings(ins: Instruction) -> tuple[int, ...]:
    """The start headings the protocol runs for ``ins``."""
    if ins.kind == "single" and ins.start_heading is not None:
        return (ins.start_heading,)
    return HEADINGS


def target_of(ins: Instruction) -> list[int]:
    """The report's target: [x, y] for paragraphs, [x, y, h] (h = -1 unknown) for singles."""
    if ins.kind == "paragraph":
        return [ins.end[0], ins.end[1]]
    return [ins.end[0], ins.end[1], -1 if ins.end_heading is None else ins.end_heading]


def is_success(ins: Instruction, start: Pose, final: Pose) -> bool:
    if ins.kind == "paragraph":
        return final.place == ins.end
    # A last gold pose with unknown heading only occurs on one-pose paths (the
    # sentence moves nowhere): the gold pose is then the run's own start pose.
    heading = start.heading if ins.end_heading is None else ins.end_heading
    return final.place == ins.end and final.heading == heading


def load_instructions(paths, maps_dir, limit) -> tuple[list[Instruction], dict[str, Map]]:
    """The instructions of the corpus files ``paths`` (the first ``limit`` of each) and
    their maps from ``maps_dir``, each entry checked on its map (:func:`check_on_map`)."""
    instructions: list[Instruction] = []
    for p in paths:
        items = load_corpus(p, maps_dir)
        instructions.extend(items[:limit] if limit is not None else items)
    maps: dict[str, Map] = {}
    for ins in instructions:
        if ins.map not in maps:
            try:
                maps[ins.map] = find_map(ins.map, maps_dir)
            except MarcoError as exc:
                raise CorpusError(f"{ins.source}: entry {ins.id}: {exc}") from None
        check_on_map(ins, maps[ins.map])
    return instructions, maps


def check_on_map(ins: Instruction, m: Map) -> None:
    """An entry's start, end and gold path must lie on its map, and the gold path must
    move only along segments: else scoring against it means nothing."""

    def fail(what: str):
        raise CorpusError(f"{ins.source}: entry {ins.id}: {what} (map {ins.map})")

    if ins.start not in m.places:
        fail(f"start {ins.start} is not a place on the map")
    if ins.end not in m.places:
        fail(f"end {ins.end} is not a place on the map")
    for i, pose in enumerate(ins.path):
        if pose[:2] not in m.places:
            fail(f"gold path pose {i} {pose} is not on the map")
        if (
            i
            and pose[:2] != ins.path[i - 1][:2]
            and m.segment(ins.path[i - 1][:2], pose[:2]) is None
        ):
            fail(f"gold path step {i} {ins.path[i - 1]} -> {pose} does not follow a segment")
