"""The typed fact layer: one class per predicate that passes between Python and the
rules under ``asp/`` (the schema ``docs/facts.md`` is generated from these classes).

Every fact and every compound term is a small frozen dataclass whose fields are
integers, constants (``str``) or other terms; ``symbol()`` makes the clingo symbol
(``clingo.Function`` / ``clingo.Number``), ``from_symbol()`` reads one back, and
:func:`decode` reads any symbol of a declared predicate.  So Python never formats
or splits ASP text: the map, the start pose and the instruction go to clingo as
symbols, and the plan comes back as symbols read into these classes.  Text appears
only at the edges (:func:`facts_text` for ``--facts`` and reports, :func:`from_text`
for facts written by hand, e.g. in the rule tests).

Why not clorm (potassco's ORM, which does the same): measured on this machine,
making a clorm fact and its symbol took about twice as long as building the
``clingo.Function`` directly (35 vs 17 us), and clorm's ``unify`` of plan symbols
about three times as long as reading their arguments (48 vs 15 us per symbol); a
paragraph's plan has a few hundred shown atoms, read on every run.  This module is
the small equivalent: declared fields, typed construction and reading, no query
language (nothing here needs one).

Another front end (e.g. a statistical tagger) makes instruction facts either by
building the language front end's ``SentenceModel``/``Step``/``View`` objects and a
``ParseResult`` (see :mod:`marco_asp.language.modeler`), or directly from the
classes of the ``instruction`` group here; :meth:`marco_asp.planner.Planner.solve`
accepts a ``ParseResult``, a sequence of these facts, or clingo symbols.
"""

from __future__ import annotations

import dataclasses
import typing
from collections.abc import Iterable
from dataclasses import dataclass
from typing import ClassVar

import clingo
from clingo import Function, Number, SymbolType

from .errors import MarcoError
from .world.maps import HEADINGS, ROTATIONS, Map

#: the groups of predicates, in the order docs/facts.md lists them
GROUPS = {
    "map": "Map facts (made from a map by `map_facts`; read by `asp/world.lp` and `asp/perception.lp`)",
    "start": "Start facts (an external atom of the planner: one grounding serves four start headings)",
    "instruction": "Instruction facts (made by the language front end)",
    "perception": "Perception atoms (defined by `asp/perception.lp` from the map facts; "
                  "made by `marco_asp/checker.py` from the simulator's own view)",
    "plan": "Plan atoms (shown by `asp/show.lp`, read by `marco_asp/planner.py`)",
}

#: (name, arity) -> class, of every declared predicate
PREDICATES: dict[tuple[str, int], type] = {}


class FactError(MarcoError):
    """A symbol or text that is not a fact of the schema."""


# -- the machinery ----------------------------------------------------------------------

def _const_symbol(value: str) -> clingo.Symbol:
    return Function(value)


def _const_value(sym: clingo.Symbol) -> str:
    if sym.type != SymbolType.Function or sym.arguments:
        raise FactError(f"want a constant, got {sym}")
    return sym.name


def _int_value(sym: clingo.Symbol) -> int:
    if sym.type != SymbolType.Number:
        raise FactError(f"want an integer, got {sym}")
    return sym.number


def _codec(tp):
    """(to symbol, from symbol) for a field of type ``tp``."""
    if tp is int:
        return Number, _int_value
    if tp is str:
        return _const_symbol, _const_value
    if isinstance(tp, type) and issubclass(tp, Term):
        return (lambda v: v.symbol()), tp.from_symbol
    raise TypeError(f"no clingo form for field type {tp!r}")


class Term:
    """A typed clingo term (a compound term, or a fact when declared a predicate)."""

    name: ClassVar[str] = ""
    group: ClassVar[str | None] = None
    _codecs: ClassVar[tuple] = ()

    def symbol(self) -> clingo.Symbol:
        return Function(self.name, [to(getattr(self, f)) for f, to, _ in self._codecs])

    @classmethod
    def from_symbol(cls, sym: clingo.Symbol):
        codecs = cls._codecs
        if sym.type != SymbolType.Function or sym.name != cls.name or len(sym.arguments) != len(codecs):
            raise FactError(f"{sym} is not {cls.signature()}")
        return cls(*[frm(a) for (_, _, frm), a in zip(codecs, sym.arguments)])

    @classmethod
    def signature(cls) -> str:
        """``link(P,H,Q)``: the name with the fields as variables."""
        if not cls._codecs:
            return cls.name
        return f"{cls.name}({','.join(_variable(f) for f, _, _ in cls._codecs)})"

    def __str__(self) -> str:
        return str(self.symbol())


def _variable(field_name: str) -> str:
    """How docs/facts.md writes a field: K, H2, Kind, Phase."""
    return field_name.upper() if len(field_name) <= 2 else field_name.capitalize()


def term(name: str, group: str | None = None):
    """Declare a dataclass as the term (or, with a ``group``, the predicate) ``name``."""

    def wrap(cls):
        cls = dataclass(frozen=True)(cls)
        hints = typing.get_type_hints(cls)
        cls.name = name
        cls.group = group
        cls._codecs = tuple((f.name, *_codec(hints[f.name])) for f in dataclasses.fields(cls))
        if group is not None:
            if group not in GROUPS:
                raise ValueError(f"unknown group {group!r}")
            PREDICATES[(name, len(cls._codecs))] = cls
        return cls

    return wrap


# -- terms --------------------------------------------------------------------------------

@term("p")
class Place(Term):
    x: int
    y: int

    @classmethod
    def of(cls, place) -> Place:
        return cls(place[0], place[1])

    @property
    def xy(self) -> tuple[int, int]:
        return (self.x, self.y)


@term("s")
class StepId(Term):
    """Step I (1, 2, ...) of reading R of sentence S."""

    s: int
    r: int
    i: int


@term("v")
class ViewId(Term):
    """View description J (numbered within the reading) of reading R of sentence S."""

    s: int
    r: int
    j: int


class What(Term):
    """What a view expects: an object, a floor, a picture, a kind of thing (path, wall,
    intersection, corner, deadend, tee, end, middle, long, short), or something between
    two things."""

    @classmethod
    def from_symbol(cls, sym: clingo.Symbol) -> What:
        if cls is not What:   # a kind of What reads its own form
            return super().from_symbol.__func__(cls, sym)
        if sym.type == SymbolType.Function and not sym.arguments:
            return Thing(sym.name)
        kind = _WHAT.get(sym.name) if sym.type == SymbolType.Function else None
        if kind is None:
            raise FactError(f"{sym} is not an obj/floor/pic term or a constant")
        return kind.from_symbol(sym)


@term("obj")
class Obj(What):
    o: str


@term("floor")
class Floor(What):
    f: str


@term("pic")
class Pic(What):
    w: str


@term("between")
class Between(What):
    """X down the corridor one way and Y the opposite way (asp/shapes.lp)."""

    x: What
    y: What


@dataclass(frozen=True)
class Thing(What):
    """A constant What: ``path``, ``wall``, ``intersection``, ``corner``, ``deadend``,
    ``tee``, ``end``, ``middle``, ``long``, ``short``."""

    thing: str

    def symbol(self) -> clingo.Symbol:
        return Function(self.thing)

    @classmethod
    def from_symbol(cls, sym: clingo.Symbol) -> Thing:
        return cls(_const_value(sym))


_WHAT = {"obj": Obj, "floor": Floor, "pic": Pic, "between": Between}
THINGS = ("path", "wall", "intersection", "corner", "deadend", "tee", "end", "middle", "long", "short")


# -- map facts -------------------------------------------------------------------------------

@term("place", "map")
class IsPlace(Term):
    """P is a place of the map"""

    p: Place


@term("link", "map")
class Link(Term):
    """travelling one segment from P with heading H reaches Q"""

    p: Place
    h: int
    q: Place


@term("floor", "map")
class SegmentFloor(Term):
    """the segment between P and Q has floor F (both directions listed)"""

    p: Place
    q: Place
    f: str


@term("picture", "map")
class SegmentPicture(Term):
    """the segment between P and Q has wall picture W (both directions)"""

    p: Place
    q: Place
    w: str


@term("object", "map")
class ObjectAt(Term):
    """object O stands at place P"""

    p: Place
    o: str


@term("heading", "map")
class Heading(Term):
    """H is a heading (0 moves to y-1, 90 to x+1, 180 to y+1, 270 to x-1)"""

    h: int


@term("rotate", "map")
class Rotate(Term):
    """turning D (`left`, `right`, `around`, `none`) from heading H gives H2"""

    h: int
    d: str
    h2: int


def map_facts(m: Map) -> list[Term]:
    """The map facts of ``m``: headings, rotations, places, objects, links, floors and
    pictures (every segment in both directions)."""
    out: list[Term] = [Heading(h) for h in HEADINGS]
    out += [Rotate(h, d, (h + r) % 360) for h in HEADINGS for d, r in ROTATIONS.items()]
    for p, obj in sorted(m.places.items()):
        out.append(IsPlace(Place.of(p)))
        if obj:
            out.append(ObjectAt(Place.of(p), obj))
    for p in sorted(m.places):
        for h in HEADINGS:
            q = m.neighbour(p, h)
            if q is None:
                continue
            seg = m.segment(p, q)
            out.append(Link(Place.of(p), h, Place.of(q)))
            out.append(SegmentFloor(Place.of(p), Place.of(q), seg.floor))
            if seg.picture:
                out.append(SegmentPicture(Place.of(p), Place.of(q), seg.picture))
    return out


# -- start facts -------------------------------------------------------------------------------

@term("start", "start")
class Start(Term):
    """the follower starts at place P with heading H"""

    p: Place
    h: int


# -- instruction facts ---------------------------------------------------------------------------

@term("sentence", "instruction")
class Sentence(Term):
    """sentence S exists (also for sentences with no model: they are skipped)"""

    s: int


@term("reading", "instruction")
class Reading(Term):
    """sentence S has reading R with preference cost C (0 = preferred; integers)"""

    s: int
    r: int
    c: int


@term("step", "instruction")
class Step(Term):
    """K = `s(S,R,I)` is the I-th step of reading R of sentence S; Kind is `turn`,
    `travel`, `verify` or `declare` (also a plan atom: the chosen readings' steps)"""

    k: StepId
    kind: str


@term("direction", "instruction")
class Direction(Term):
    """turn: D = `left`, `right` or `around`; travel: D = `forward` (default) or `back`
    (turn around, then travel) (also a plan atom, for the chosen steps)"""

    k: StepId
    d: str


@term("count", "instruction")
class Count(Term):
    """travel: to the N-th place where the `until` view holds, or N segments without
    `until`; turn with `pre`: turn at the N-th place where `pre` holds"""

    k: StepId
    n: int


@term("goal", "instruction")
class Goal(Term):
    """declare: the text names the goal's number ("this is position 5"); informative only"""

    k: StepId
    n: int


@term("winding", "instruction")
class Winding(Term):
    """travel: the hall travelled winds ("all the way down the winding hall"): follow it
    round its corners (`asp/winding.lp`)"""

    k: StepId


@term("described", "instruction")
class Described(Term):
    """find: the find is a goal described, not commanded ("it is at the corner of the
    yellow and the grass floors"): searched for only when no later step moves"""

    k: StepId


class ViewArg(Term):
    """A step argument that is a view description: ``until(K,V)``, ``pre(K,V)`` ..."""


@term("until", "instruction")
class Until(ViewArg):
    """travel: stop at the first place (after at least one segment) where V holds; turn:
    turn until V holds ("turn to face the blue hall")"""

    k: StepId
    v: ViewId


@term("path", "instruction")
class Path(ViewArg):
    """travel along the path that V describes ("down the brick hall"): face it first
    (implicit Turn if needed), the segments travelled match it"""

    k: StepId
    v: ViewId


@term("past", "instruction")
class Past(ViewArg):
    """travel: V holds at some place strictly between the start and the end"""

    k: StepId
    v: ViewId


@term("toward", "instruction")
class Toward(ViewArg):
    """travel, turn: V is seen ahead before the step (face it first)"""

    k: StepId
    v: ViewId


@term("away", "instruction")
class Away(ViewArg):
    """travel, turn: V is behind after the step ("away from the easel")"""

    k: StepId
    v: ViewId


@term("pre", "instruction")
class Pre(ViewArg):
    """all kinds: V must hold where the step starts ("at the corner, turn left"):
    implicit Travel to reach it"""

    k: StepId
    v: ViewId


@term("post", "instruction")
class Post(ViewArg):
    """all kinds: V should hold after the step ("turn left so that you face the lamp")"""

    k: StepId
    v: ViewId


@term("expect", "instruction")
class Expect(ViewArg):
    """verify: V should hold at the current pose ("you should see a chair in front of you")"""

    k: StepId
    v: ViewId


#: step argument name -> its view-argument class
VIEW_ARGS: dict[str, type] = {c.name: c for c in (Until, Path, Past, Toward, Away, Pre, Post, Expect)}


@term("view", "instruction")
class View(Term):
    """V is a view description: the conjunction of its sees/unsees atoms"""

    v: ViewId


@term("sees", "instruction")
class Sees(Term):
    """V expects What at Where"""

    v: ViewId
    what: What
    where: str


@term("unsees", "instruction")
class Unsees(Term):
    """V expects What not to be at Where"""

    v: ViewId
    what: What
    where: str


WHERES = ("here", "front", "left", "right", "back", "side", "ahead", "any")


def sentence_of(fact: Term) -> int | None:
    """The sentence an instruction fact belongs to (its S, or the S of its step or
    view term), None for other facts."""
    first = getattr(fact, fact._codecs[0][0]) if fact._codecs else None
    if isinstance(first, int) and isinstance(fact, (Sentence, Reading)):
        return first
    if isinstance(first, (StepId, ViewId)):
        return first.s
    return None


# -- perception atoms ---------------------------------------------------------------------------

@term("pose", "perception")
class PoseAt(Term):
    """(P,H) is a pose (perception.lp: every place and heading; the checker: the pose judged)"""

    p: Place
    h: int


@term("ahead", "perception")
class Ahead(Term):
    """from pose (P,H), place Q is D segments down the corridor ahead (D = 0: P itself)"""

    p: Place
    h: int
    d: int
    q: Place


@term("objsee", "perception")
class ObjSee(Term):
    """object O is seen at place P"""

    p: Place
    o: str


@term("dirsee", "perception")
class DirSee(Term):
    """at place P facing H, in the relative direction R (front, left, right, back) there
    is X: `path` or `wall`, `floor(F)`, `pic(W)`"""

    p: Place
    h: int
    r: str
    x: What


@term("pk", "perception")
class PlaceKind(Term):
    """at place P seen facing H, the place is of kind T (intersection, corner, deadend,
    tee, end)"""

    p: Place
    h: int
    t: str


@term("stretch", "perception")
class Stretch(Term):
    """the corridor ahead of (P,H) runs N segments to its end wall"""

    p: Place
    h: int
    n: int


@term("rel", "perception")
class Rel(Term):
    """facing H, the relative direction R (front, left, right, back) is heading H2"""

    h: int
    r: str
    h2: int


# -- plan atoms ------------------------------------------------------------------------------------

@term("chosen", "plan")
class Chosen(Term):
    """reading R was chosen for sentence S"""

    s: int
    r: int


@term("begin", "plan")
class Begin(Term):
    """step K begins at pose (P,H)"""

    k: StepId
    p: Place
    h: int


@term("do", "plan")
class Do(Term):
    """after the phase Phase of step K the follower is at pose (P,H); phases in order:
    `implicit` (inferred actions before the step), `main` (the step itself)"""

    k: StepId
    phase: str
    p: Place
    h: int


@term("inferred", "plan")
class Inferred(Term):
    """the implicit phase of K was inferred by Module (`implicit_turn`, `implicit_travel`,
    `explore`, `find`, `winding`)"""

    k: StepId
    module: str


@term("skipped", "plan")
class Skipped(Term):
    """step K could not be carried out and was skipped (recovery)"""

    k: StepId


@term("relaxed", "plan")
class Relaxed(Term):
    """step K was carried out relaxed (its travel's condition loosened; recovery)"""

    k: StepId


@term("unmet", "plan")
class Unmet(Term):
    """a soft condition What of K (`until`, `post`, `expect`, ...) does not hold in the plan"""

    k: StepId
    what: str


@term("penalty", "plan")
class Penalty(Term):
    """step K costs W for C (a skipped step, an unmet condition, an implicit action)"""

    k: StepId
    c: str
    w: int


@term("declared", "plan")
class Declared(Term):
    """the plan declares the goal"""


@term("final", "plan")
class Final(Term):
    """the plan ends at pose (P,H)"""

    p: Place
    h: int


# -- reading symbols and text (the edges) -----------------------------------------------------------

def decode(sym: clingo.Symbol) -> Term:
    """The fact a symbol of a declared predicate stands for."""
    cls = PREDICATES.get((sym.name, len(sym.arguments))) if sym.type == SymbolType.Function else None
    if cls is None:
        raise FactError(f"{sym}: no predicate {sym.name}/{len(sym.arguments) if sym.type == SymbolType.Function else 0} "
                        "in the fact schema (docs/facts.md)")
    try:
        return cls.from_symbol(sym)
    except FactError as exc:
        raise FactError(f"{sym}: {exc}") from None


def symbols(facts: Iterable) -> list[clingo.Symbol]:
    """Symbols of facts (typed facts or symbols already)."""
    return [f if isinstance(f, clingo.Symbol) else f.symbol() for f in facts]


def as_facts(facts) -> list[Term]:
    """Typed facts from what a front end hands over: a ``ParseResult`` (anything with a
    ``facts()`` method), typed facts, clingo symbols, or ASP text written by hand."""
    if isinstance(facts, str):
        return from_text(facts)
    if callable(getattr(facts, "symbols", None)):
        facts = facts.symbols()
    elif callable(getattr(facts, "facts", None)):
        facts = facts.facts()
        if isinstance(facts, str):
            return from_text(facts)
    return [decode(f) if isinstance(f, clingo.Symbol) else f for f in facts]


def from_text(text: str, where: str = "facts") -> list[Term]:
    """The facts written in ``text`` (ASP facts, as in ``docs/facts.md``), read by
    clingo's own parser and checked against the schema; a rule, a non-ground atom or an
    undeclared predicate is a clear error naming it."""
    from clingo import ast

    out: list[Term] = []
    problems: list[str] = []

    def add(stm):
        if stm.ast_type in (ast.ASTType.Program, getattr(ast.ASTType, "Comment", None)):
            return
        if stm.ast_type != ast.ASTType.Rule or stm.body or stm.head.ast_type != ast.ASTType.Literal:
            problems.append(f"{where}: line {stm.location.begin.line}: not a fact: {stm}")
            return
        try:
            sym = clingo.parse_term(str(stm.head))
        except RuntimeError:
            problems.append(f"{where}: line {stm.location.begin.line}: not a ground fact: {stm}")
            return
        try:
            out.append(decode(sym))
        except FactError as exc:
            problems.append(f"{where}: line {stm.location.begin.line}: {exc}")

    try:
        ast.parse_string(text, add, logger=lambda code, msg: problems.append(f"{where}: {msg.strip()}"))
    except RuntimeError:
        pass
    if problems:
        raise FactError(problems[0].splitlines()[0])
    return out


def facts_text(facts: Iterable) -> str:
    """``facts`` as ASP text, one fact a line (the edge: ``--facts``, reports)."""
    lines = [f"{f}." for f in facts]
    return "\n".join(lines) + ("\n" if lines else "")
