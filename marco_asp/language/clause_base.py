"""What every clause handler of the reading builder shares: the clause being modelled
(:class:`Clause`) and the helpers that turn its arguments into views and steps
(:class:`ClauseBase`).  The handlers themselves are in :mod:`.goals` (declare, find,
the goal described) and :mod:`.clauses` (turns, travels, checks, and the builder)."""

from __future__ import annotations

from dataclasses import dataclass

from .instructions import Sentence, Step, View
from .phrases import Arg, ClauseFrame, DirPhrase
from .travel import travel_step
from .views import PRE, arg_view, is_np, make_view


@dataclass
class Clause:
    """One clause being modelled: its frame and what the builder prepared from it."""

    frame: ClauseFrame
    verb: str | None
    pre_args: list  # arguments of a verb-less clause before ("at the chair, ...")
    rest: list  # the clause frames after this one in the sentence
    args: list  # the arguments without back-to and pre-conditions
    all_args: list  # ... with the pre-conditions
    pre: View | None  # where the step begins ("at the corner, turn left")
    dirs: list  # DirPhrase
    turn_dirs: list  # the dirs that turn: left, right, around
    steps: list  # steps already made (from "with your back to the wall")


class ClauseBase:
    """The sentence being modelled, what earlier sentences left in ``context``, and the
    helpers the clause handlers share."""

    def __init__(self, model: Sentence, context: dict | None = None):
        self.model = model
        #: "referent": the last object, path or place mentioned (this or an earlier
        #: sentence), what "it" / "there" / "that" stand for
        self.context = context if context is not None else {}
        self.turn_only_first = False  # set when reading 1 only turns, reading 2 travels

    def drop(self, what: str) -> None:
        if what and what not in self.model.dropped:
            self.model.dropped.append(what)

    def view_from(self, args: list[Arg], preps: set, role: str) -> View | None:
        atoms = []
        for a in args:
            if a.prep in preps:
                v = arg_view(a, role)
                if v is not None:
                    atoms.extend(v.atoms)
                elif is_np(a) and a.np.headcat not in ("PATH", "UNIT"):
                    self.drop(a.np.words)
        return make_view(atoms)

    def travel(self, f: ClauseFrame, args: list[Arg], dirs: list[DirPhrase]) -> Step:
        return travel_step(f, args, dirs, self.drop)

    @staticmethod
    def pre_count(args: list[Arg]) -> int | None:
        for a in args:
            if a.prep in PRE and is_np(a):
                n = a.np.ord
                if n and n > 1:
                    return n
        return None
