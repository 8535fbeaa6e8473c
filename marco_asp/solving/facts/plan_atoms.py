"""Plan atoms: what a plan shows (``asp/show.lp``), read back into a Plan by
``marco_asp/solving/plan.py``."""

from __future__ import annotations

from .terms import Place, StepId, Term, term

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
