"""The typed fact layer: the contract between the stages and the rules under ``asp/``.

One class per predicate that passes between Python and the rules (``docs/facts.md``
lists them), grouped by who makes and who reads them: :mod:`.terms` (the machinery and
the compound terms), :mod:`.map_facts` (map and start), :mod:`.instruction_facts` (what
the front ends make), :mod:`.perception_atoms`, :mod:`.plan_atoms`, and
:mod:`.conversion` (symbols and text, the edges).  Every name is re-exported here, so
``from marco_asp.solving import facts as F`` reads ``F.Step``, ``F.as_facts`` ...

The front ends build the instruction model of :mod:`marco_asp.language.instructions`,
whose ``ParseResult`` hands over these facts; :meth:`marco_asp.solving.planner.Planner.solve`
accepts a ``ParseResult``, a sequence of these facts, or clingo symbols.  The language
stage may import this package (the contract), and nothing else of solving.
"""

from .conversion import as_facts, decode, facts_text, from_text, symbols
from .instruction_facts import (
    VIEW_ARGS,
    WHERES,
    Away,
    Count,
    Described,
    Direction,
    Expect,
    Goal,
    Past,
    Path,
    Post,
    Pre,
    Reading,
    Sees,
    Sentence,
    Step,
    Toward,
    Unsees,
    Until,
    View,
    ViewArg,
    Winding,
    sentence_of,
)
from .map_facts import (
    Heading,
    IsPlace,
    Link,
    ObjectAt,
    Rotate,
    SegmentFloor,
    SegmentPicture,
    Start,
    map_facts,
)
from .perception_atoms import Ahead, DirSee, ObjSee, PlaceKind, PoseAt, Rel, Stretch
from .plan_atoms import (
    Begin,
    Chosen,
    Declared,
    Do,
    Final,
    Inferred,
    Penalty,
    Relaxed,
    Skipped,
    Unmet,
)
from .terms import (
    GROUPS,
    PREDICATES,
    THINGS,
    Between,
    FactError,
    Floor,
    Obj,
    Pic,
    Place,
    StepId,
    Term,
    Thing,
    ViewId,
    What,
    term,
)

__all__ = [
    "GROUPS", "PREDICATES", "FactError", "Term", "term", "Place", "StepId", "ViewId", "What", "Obj",
    "Floor", "Pic", "Between", "Thing", "THINGS", "IsPlace", "Link", "SegmentFloor",
    "SegmentPicture", "ObjectAt", "Heading", "Rotate", "map_facts", "Start", "Sentence", "Reading",
    "Step", "Direction", "Count", "Goal", "Winding", "Described", "ViewArg", "Until", "Path",
    "Past", "Toward", "Away", "Pre", "Post", "Expect", "VIEW_ARGS", "View", "Sees", "Unsees",
    "WHERES", "sentence_of", "PoseAt", "Ahead", "ObjSee", "DirSee", "PlaceKind", "Stretch", "Rel",
    "Chosen", "Begin", "Do", "Inferred", "Skipped", "Relaxed", "Unmet", "Penalty", "Declared",
    "Final", "decode", "symbols", "as_facts", "from_text", "facts_text",
]
