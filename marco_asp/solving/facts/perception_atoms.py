"""Perception atoms: what is seen from a pose.  Defined by ``asp/perception.lp`` from
the map facts; made by ``marco_asp/replay/checker.py`` from the simulator's own view."""

from __future__ import annotations

from .terms import Place, Term, What, term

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
