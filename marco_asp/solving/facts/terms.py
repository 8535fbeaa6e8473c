"""The machinery of the typed fact layer, and the compound terms every group uses.

One class per predicate that passes between Python and the rules under ``asp/`` (the
schema ``docs/facts.md`` lists them).  Every fact and every compound term is a small
frozen dataclass whose fields are integers, constants (``str``) or other terms;
``symbol()`` makes the clingo symbol (``clingo.Function`` / ``clingo.Number``),
``from_symbol()`` reads one back, and :func:`term` declares a class as the term (or,
with a group, the predicate) of a name.  So Python never formats or splits ASP text:
the map, the start pose and the instruction go to clingo as symbols, and the plan comes
back as symbols read into these classes.  Text appears only at the edges
(:mod:`.conversion`).

Why not clorm (potassco's ORM, which does the same): measured on this machine,
making a clorm fact and its symbol took about twice as long as building the
``clingo.Function`` directly (35 vs 17 us), and clorm's ``unify`` of plan symbols
about three times as long as reading their arguments (48 vs 15 us per symbol); a
paragraph's plan has a few hundred shown atoms, read on every run.  This package is
the small equivalent: declared fields, typed construction and reading, no query
language (nothing here needs one).
"""

from __future__ import annotations

import dataclasses
import typing
from dataclasses import dataclass
from typing import ClassVar, TypeVar, dataclass_transform

import clingo
from clingo import Function, Number, SymbolType

from ...errors import MarcoError

#: the groups of predicates, in the order docs/facts.md lists them
GROUPS = {
    "map": "Map facts (made from a map by `map_facts`; read by `asp/world.lp`, `asp/perception.lp` and `asp/routes.lp`)",
    "start": "Start facts (an external atom of the planner: one grounding serves four start headings)",
    "instruction": "Instruction facts (made by the language front end)",
    "perception": "Perception atoms (defined by `asp/perception.lp` from the map facts; "
    "made by `marco_asp/replay/checker.py` from the simulator's own view)",
    "plan": "Plan atoms (shown by `asp/show.lp`, read by `marco_asp/solving/planner.py`)",
}

#: (name, arity) -> class, of every declared predicate
PREDICATES: dict[tuple[str, int], type[Term]] = {}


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
        if (
            sym.type != SymbolType.Function
            or sym.name != cls.name
            or len(sym.arguments) != len(codecs)
        ):
            raise FactError(f"{sym} is not {cls.signature()}")
        return cls(*[frm(a) for (_, _, frm), a in zip(codecs, sym.arguments)])

    @classmethod
    def field_names(cls) -> tuple[str, ...]:
        """The names of the term's fields, in order: its arguments."""
        return tuple(name for name, _, _ in cls._codecs)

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


T = TypeVar("T", bound=type)


# the decorated classes are frozen dataclasses: said so for type checkers (PEP 681)
@dataclass_transform(frozen_default=True)
def term(name: str, group: str | None = None) -> typing.Callable[[T], T]:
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
    intersection, corner, deadend, tee, end, middle, long, short), something between
    two things, or a region (its end, its middle)."""

    @classmethod
    def from_symbol(cls, sym: clingo.Symbol) -> What:
        if cls is not What:  # a kind of What reads its own form
            return super().from_symbol(sym)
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


@term("region")
class Region(What):
    """The region of a floor, a picture or an object: the places that share it, as the
    follower sees them (asp/regions.lp)."""

    x: What


@term("region_end")
class RegionEnd(What):
    """Where the region of X ends, walking through it: X behind, not ahead."""

    x: What


@term("region_middle")
class RegionMiddle(What):
    """Inside the region of X: X ahead and behind."""

    x: What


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


_WHAT: dict[str, type[What]] = {
    "obj": Obj,
    "floor": Floor,
    "pic": Pic,
    "between": Between,
    "region": Region,
    "region_end": RegionEnd,
    "region_middle": RegionMiddle,
}
THINGS = (
    "path",
    "wall",
    "intersection",
    "corner",
    "deadend",
    "tee",
    "end",
    "middle",
    "long",
    "short",
)
