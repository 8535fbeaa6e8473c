"""What solving returns: a :class:`Plan` of :class:`StepPlan` steps, read from the plan
atoms of a model, and a :class:`BatchResult` (a batch's plans).

Where the time of a solve goes is kept in :class:`Plan`: ``ground_ms`` (adding the
facts and rules and grounding) and ``solve_ms`` (search and optimisation).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ..world.simulator import Pose
from . import facts as F


@dataclass
class StepPlan:
    """What the plan does for one step (compound action specification)."""

    step: F.StepId
    kind: str
    direction: str | None
    begin: Pose
    mid: Pose  # after the implicit phase
    end: Pose
    inferred: str | None = None  # module that inferred the implicit phase
    skipped: bool = False
    relaxed: bool = False
    unmet: list[str] = field(default_factory=list)

    @property
    def sentence(self) -> int:
        return self.step.s

    @property
    def reading(self) -> int:
        return self.step.r

    @property
    def index(self) -> int:
        return self.step.i

    @property
    def term(self) -> str:
        """The step's term as written in the facts, ``s(S,R,I)`` (for reports)."""
        return str(self.step)


@dataclass
class Plan:
    status: str  # "optimal", "best found in time", "no plan"
    reason: str = ""
    steps: list[StepPlan] = field(default_factory=list)
    chosen: dict[int, int] = field(default_factory=dict)
    declared: bool = False
    final: Pose | None = None
    cost: list[int] = field(default_factory=list)
    ground_ms: float = 0.0
    solve_ms: float = 0.0
    #: ended by a bound (time limit over grounding, ground-size guard): the same text
    #: from another start heading would end the same way
    stopped: bool = False
    #: the time limit cut the search (no plan in time, or the best plan found in time)
    timed_out: bool = False
    #: how many optimal plans the solve found (the plan is the first of them in the
    #: canonical order, marco_asp.solving.canonical); for a chain of windows or sentences, the
    #: product over its parts; 0 when no plan was proven optimal
    optimal_plans: int = 0
    #: every optimal plan was enumerated (False: the time limit or MAX_TIED came first,
    #: and the plan is the first among those found)
    ties_complete: bool = True

    @property
    def ok(self) -> bool:
        return self.status != "no plan"

    @property
    def canonical(self) -> bool:
        """Whether this is the canonical plan of its program: optimal, with every tied
        optimal plan enumerated, within the time limit (so another process, or another
        solve, gives the same one)."""
        return self.status == "optimal" and self.ties_complete and not self.timed_out


def _pose(place: F.Place, heading: int) -> Pose:
    return Pose(place.xy, heading)


def walk(plan: Plan) -> list[Pose]:
    """The poses a plan passes through: each step's after its implicit phase, then after
    the step itself, in step order."""
    return [pose for st in plan.steps for pose in (st.mid, st.end)]


#: a plan atom -> its typed fact (None: not a predicate of facts.PREDICATES), for every
#: atom read so far in this process, up to MAX_READ of them.  A plan has a hundred or so
#: atoms, each read through a dozen calls into clingo (name, arguments, their types):
#: 1.5 ms a plan.  The same atoms come back in every plan of a text (four start
#: headings, tied plans) and in the next texts (steps are numbered the same), and the
#: facts are frozen, so each is read once.
_READ: dict = {}
MAX_READ = 50_000
_UNREAD = object()


def _fact(sym):
    fact = _READ.get(sym, _UNREAD)
    if fact is _UNREAD:
        cls = F.PREDICATES.get((sym.name, len(sym.arguments)))
        fact = None if cls is None else cls.from_symbol(sym)
        if len(_READ) >= MAX_READ:
            _READ.clear()
        _READ[sym] = fact
    return fact


def read_plan(symbols, start: Pose) -> Plan:
    chosen: dict[int, int] = {}
    kinds: dict[F.StepId, str] = {}
    dirs: dict[F.StepId, str] = {}
    begins: dict[F.StepId, Pose] = {}
    mids: dict[F.StepId, Pose] = {}
    ends: dict[F.StepId, Pose] = {}
    inferred: dict[F.StepId, str] = {}
    skipped: set[F.StepId] = set()
    relaxed: set[F.StepId] = set()
    unmet: dict[F.StepId, list[str]] = {}
    declared, final = False, None
    for sym in symbols:
        fact = _fact(sym)
        if fact is None:
            continue  # an atom an added module shows for its own reasons
        if isinstance(fact, F.Chosen):
            chosen[fact.s] = fact.r
        elif isinstance(fact, F.Step):
            kinds[fact.k] = fact.kind
        elif isinstance(fact, F.Direction):
            dirs[fact.k] = fact.d
        elif isinstance(fact, F.Begin):
            begins[fact.k] = _pose(fact.p, fact.h)
        elif isinstance(fact, F.Do):
            target = mids if fact.phase == "implicit" else ends
            target[fact.k] = _pose(fact.p, fact.h)
        elif isinstance(fact, F.Inferred):
            inferred[fact.k] = fact.module
        elif isinstance(fact, F.Skipped):
            skipped.add(fact.k)
        elif isinstance(fact, F.Relaxed):
            relaxed.add(fact.k)
        elif isinstance(fact, F.Unmet):
            unmet.setdefault(fact.k, []).append(fact.what)
        elif isinstance(fact, F.Declared):
            declared = True
        elif isinstance(fact, F.Final):
            final = _pose(fact.p, fact.h)
    steps = []
    for k, kind in kinds.items():
        begin = begins.get(k, start)
        steps.append(
            StepPlan(
                step=k,
                kind=kind,
                direction=dirs.get(k),
                begin=begin,
                mid=mids.get(k, begin),
                end=ends.get(k, begin),
                inferred=inferred.get(k),
                skipped=k in skipped,
                relaxed=k in relaxed,
                unmet=sorted(unmet.get(k, [])),
            )
        )
    steps.sort(key=lambda st: (st.sentence, st.index))
    return Plan(
        status="optimal",
        steps=steps,
        chosen=chosen,
        declared=declared,
        final=final or (steps[-1].end if steps else start),
    )


@dataclass
class BatchResult:
    """A Plan per job, or None for a job to be planned alone; and each job's share of
    the batch's grounding and solving time (ms), already in the plans given."""

    plans: list
    ground_ms: float = 0.0
    solve_ms: float = 0.0

    @classmethod
    def given_back(cls, count: int, ground_ms: float = 0.0, solve_ms: float = 0.0) -> BatchResult:
        """Every job to be planned alone (with its share of the time the batch took)."""
        return cls([None] * count, ground_ms, solve_ms)
