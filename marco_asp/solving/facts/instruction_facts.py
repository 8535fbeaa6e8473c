"""Instruction facts: what a front end says a text asks for (sentences, readings,
steps and their arguments, view descriptions); ``docs/facts.md`` documents each."""

from __future__ import annotations

from .terms import StepId, Term, ViewId, What, term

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


@term("named", "instruction")
class Named(Term):
    """find: a described goal that is only a place or an object named alone ("the
    lamp.", "the corner of the blue and the wood halls."): the way on, searched for even
    with moves still to come (a route said tersely: "the lamp. left.")"""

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
VIEW_ARGS: dict[str, type] = {
    c.name: c for c in (Until, Path, Past, Toward, Away, Pre, Post, Expect)
}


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
    names = fact.field_names()
    first = getattr(fact, names[0]) if names else None
    if isinstance(first, int) and isinstance(fact, (Sentence, Reading)):
        return first
    if isinstance(first, (StepId, ViewId)):
        return first.s
    return None
