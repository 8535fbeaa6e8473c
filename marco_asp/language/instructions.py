"""The instruction model: what every front end makes of a text, and the facts it hands on.

All three front ends build these (the rule grammar in :mod:`.modeler`, the CRF tagger
and the rule baseline in :mod:`.tagging`): a text is :class:`Sentence` s, each with
its :class:`Reading` s (alternatives with a preference cost), each reading a list of
:class:`Step` s (compound action specifications: turn, travel, verify, declare, find)
whose conditions are :class:`View` descriptions.  A :class:`ParseResult` holds the
sentences and the warnings, and hands the planner the instruction facts
(``docs/facts.md``) as typed terms of :mod:`marco_asp.solving.facts`: nothing goes
through ASP text on the way.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ..solving import facts as F
from ..solving.facts import Between, Floor, Obj, Pic, Thing, What


@dataclass(frozen=True)
class View:
    """A conjunction of (polarity, what, where) atoms: ("sees", Floor("brick"), "right");
    polarity is "sees" or "unsees", what a :class:`marco_asp.solving.facts.What`, where one of
    :data:`marco_asp.solving.facts.WHERES`."""

    atoms: tuple

    def __post_init__(self):
        for atom in self.atoms:
            if not isinstance(atom[1], What):
                raise TypeError(
                    f"a view's What is a marco_asp.solving.facts.What (Thing, Obj, Floor, ...),"
                    f" not {atom[1]!r}"
                )

    def describe(self) -> str:
        parts = []
        for pol, what, where in self.atoms:
            w = {
                Obj: lambda: what.o,
                Floor: lambda: f"floor {what.f}",
                Pic: lambda: f"picture {what.w}",
                Thing: lambda: what.thing,
                Between: lambda: str(what),
            }.get(type(what), lambda: str(what))()
            parts.append(
                ("not " if pol == "unsees" else "")
                + f"{w} {'at ' if where in ('here',) else 'on ' if where in ('left', 'right', 'side', 'back') else ''}{where}"
            )
        return "[" + ", ".join(parts) + "]"


@dataclass
class Step:
    kind: str  # turn | travel | verify | declare | find
    args: dict = field(default_factory=dict)
    #: a travel whose end is only the place it goes towards ("take the path towards the
    #: brick intersection"): a reading that only turns to face it remains
    toward_goal: bool = field(default=False, compare=False)

    def describe(self) -> str:
        a = self.args
        words = [self.kind]
        if "direction" in a:
            words.append(a["direction"])
        # the count says which place, or how many segments (docs/facts.md): written
        # out, never "x2", which reads as "do it twice"
        count = a.get("count")
        counted = "until" if self.kind == "travel" else "pre"
        if count is not None and counted not in a:
            words.append(f"{count} segment{'s' if str(count) != '1' else ''}")
        if a.get("winding"):
            words.append("round the corners")
        for key in ("pre", "path", "toward", "past", "away", "until", "post", "expect"):
            if key in a:
                nth = (
                    f" (the {_ordinal(count)} place where it holds)"
                    if count is not None and key == counted
                    else ""
                )
                words.append(f"{key} {a[key].describe()}{nth}")
        if "goal" in a:
            words.append(f"goal {a['goal']}")
        if a.get("described"):
            words.append("(described goal)")
        return " ".join(words)


def _ordinal(n) -> str:
    n = int(n)
    suffix = "th" if 10 <= n % 100 <= 20 else {1: "st", 2: "nd", 3: "rd"}.get(n % 10, "th")
    return f"{n}{suffix}"


@dataclass
class Reading:
    cost: int
    steps: list


@dataclass
class Sentence:
    index: int
    text: str
    tokens: list = field(default_factory=list)
    frames: list = field(default_factory=list)
    readings: list = field(default_factory=list)
    dropped: list = field(default_factory=list)
    unknown: list = field(default_factory=list)
    error: str | None = None
    #: reading 1 only turns ("go towards the lamp"), reading 2 also travels
    turn_only_first: bool = False


#: the step arguments that are not views: name -> fact class
_VALUE_ARGS = {"direction": F.Direction, "count": F.Count, "goal": F.Goal}
#: the step arguments that are flags (True): name -> fact class
_FLAG_ARGS = {"winding": F.Winding, "described": F.Described, "named": F.Named}
_POLARITY = {"sees": F.Sees, "unsees": F.Unsees}


class ParseResult:
    """What a front end makes of a text: the sentences, the warnings, and the
    instruction facts (``docs/facts.md``) as typed facts of :mod:`marco_asp.solving.facts`;
    :meth:`marco_asp.solving.planner.Planner.solve` takes it as it is."""

    def __init__(self, sentences: list[Sentence], warnings: list[str]):
        self.sentences = sentences
        self.warnings = warnings
        self._lines: list[list[F.Term]] | None = None
        self._text: str | None = None

    def fact_lines(self) -> list[list[F.Term]]:
        """The facts grouped as ``facts_text`` prints them (a view argument with its
        ``view`` fact on one line)."""
        if self._lines is None:
            self._lines = []
            for sm in self.sentences:
                S = sm.index
                self._lines.append([F.Sentence(S)])
                for r, reading in enumerate(sm.readings, 1):
                    self._lines.append([F.Reading(S, r, reading.cost)])
                    j = 0
                    for i, step in enumerate(reading.steps, 1):
                        K = F.StepId(S, r, i)
                        self._lines.append([F.Step(K, step.kind)])
                        for key, value in step.args.items():
                            if isinstance(value, View):
                                j += 1
                                V = F.ViewId(S, r, j)
                                self._lines.append([F.VIEW_ARGS[key](K, V), F.View(V)])
                                self._lines += [
                                    [_POLARITY[pol](V, what, where)]
                                    for pol, what, where in value.atoms
                                ]
                            elif value is True:
                                self._lines.append([_FLAG_ARGS[key](K)])  # winding(K)
                            else:
                                self._lines.append([_VALUE_ARGS[key](K, value)])
        return self._lines

    def facts(self) -> list[F.Term]:
        """The instruction facts, in order."""
        return [fact for line in self.fact_lines() for fact in line]

    def facts_text(self) -> str:
        """The instruction facts as ASP text (for people: ``--facts``, ``parse``; and
        each run's details, four per text in an evaluation: made once, like the facts)."""
        if self._text is None:
            lines = [" ".join(f"{fact}." for fact in line) for line in self.fact_lines()]
            self._text = "\n".join(lines) + ("\n" if lines else "")
        return self._text
