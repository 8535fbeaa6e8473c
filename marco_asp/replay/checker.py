"""An independent check of Verify steps: does the expected view hold where the
follower actually stands, judged from the *simulator's* perception?

The planner derives what is seen from map facts with ``asp/perception.lp``; this
checker derives the same perception atoms from :func:`marco_asp.world.simulator.view`
(the Python perception model, written separately) -- the views of all four headings at
the follower's place, as turning in place shows them -- and evaluates the instruction's
view descriptions with the view modules (``VIEW_MODULES``: views.lp, shapes.lp, fuzzy.lp,
regions.lp, generic.lp).  A Verify that the plan believes met but the
simulator's view contradicts points at a perception bug on one side or the other.
"""

from __future__ import annotations

import weakref
from dataclasses import replace

from ..lru import LRU
from ..package import ASP_DIR
from ..solving import facts as F
from ..solving.grounding import Facts, ground_program, rule_file
from ..world.maps import HEADINGS, Map
from ..world.simulator import Pose, View, left_of, right_of, view


def _dirsee(
    out: list, place, heading: int, rel: str, floor: str | None, picture: str | None
) -> None:
    p = F.Place.of(place)
    if floor is None:
        out.append(F.DirSee(p, heading, rel, F.Thing("wall")))
        return
    out.append(F.DirSee(p, heading, rel, F.Thing("path")))
    out.append(F.DirSee(p, heading, rel, F.Floor(floor)))
    if picture:
        out.append(F.DirSee(p, heading, rel, F.Pic(picture)))


def place_facts(m: Map, pose: Pose) -> list[F.Term]:
    """The perception atoms for a pose and what turning in place there shows: the views
    of all four headings at the place (shapes.lp looks round: "a dead end to your
    left", "between the lamp and the chair"), and the relative directions."""
    out: list[F.Term] = []
    for h in HEADINGS:
        for rel, h2 in (
            ("front", h),
            ("left", left_of(h)),
            ("right", right_of(h)),
            ("back", (h + 180) % 360),
        ):
            out.append(F.Rel(h, rel, h2))
    for h in HEADINGS:
        out += perception_facts(m, view(m, Pose(pose.place, h)))
    return out


def perception_facts(m: Map, v: View) -> list[F.Term]:
    """The perception atoms views.lp reads, for one pose, from the simulator's view."""
    h = v.pose.heading
    here = F.Place.of(v.pose.place)
    out: list[F.Term] = [F.PoseAt(here, h), F.Heading(h)]
    previous = None
    for pv in v.places:
        q = F.Place.of(pv.place)
        out.append(F.Ahead(here, h, pv.distance, q))
        if pv.object:
            out.append(F.ObjSee(q, pv.object))
        # pictures of side paths are seen only from the place itself (distance 0)
        side = (lambda d: m.segment_towards(pv.place, d)) if pv.distance == 0 else (lambda d: None)
        seg_l, seg_r = side(left_of(h)), side(right_of(h))
        _dirsee(out, pv.place, h, "front", pv.floor_ahead, pv.picture_ahead)
        _dirsee(out, pv.place, h, "left", pv.left, seg_l.picture if seg_l else None)
        _dirsee(out, pv.place, h, "right", pv.right, seg_r.picture if seg_r else None)
        if pv.distance == 0:
            behind = m.segment_towards(v.pose.place, (h + 180) % 360)
            _dirsee(out, v.pose.place, h, "back", v.behind, behind.picture if behind else None)
            back_open = v.behind is not None
        else:
            # the segment the view came along
            _dirsee(out, pv.place, h, "back", previous.floor_ahead, previous.picture_ahead)
            back_open = True
        open_dirs = {
            d
            for d, x in (("front", pv.floor_ahead), ("left", pv.left), ("right", pv.right))
            if x is not None
        }
        if back_open:
            open_dirs.add("back")
        kinds = []
        corner = len(open_dirs) == 2 and open_dirs not in ({"front", "back"}, {"left", "right"})
        if len(open_dirs) >= 3 or corner:
            kinds.append("intersection")
        if len(open_dirs) == 1:
            kinds.append("deadend")
        if corner:
            kinds.append("corner")
        if pv.floor_ahead is None:
            kinds.append("end")
            if pv.left is not None and pv.right is not None:
                kinds.append("tee")
        out += [F.PlaceKind(q, h, k) for k in kinds]
        previous = pv
    # how far the corridor runs that way: the last place seen
    out.append(F.Stretch(here, h, v.places[-1].distance))
    return out


#: the modules that say when a view description holds (not how the follower plans),
#: with defined.lp, which declares the inputs a text may leave without facts (unsees/3)
VIEW_MODULES = ("defined", "views", "shapes", "fuzzy", "regions", "generic")


class _Perceived:
    """The perception atoms at one place (:func:`place_facts`), hashed once: they are a
    verdict's key (:data:`_VERDICTS`), and hashing their hundred-odd facts for every
    check cost about as much as making them.  With them, as the facts of a grounding
    (:meth:`grounding_facts`, made on the first check there: about 2.5 ms of its 10)."""

    __slots__ = ("facts", "_hash", "_grounding_facts")

    def __init__(self, facts: tuple[F.Term, ...]):
        self.facts = facts
        self._hash = hash(facts)
        self._grounding_facts: Facts | None = None

    def grounding_facts(self) -> Facts:
        if self._grounding_facts is None:
            self._grounding_facts = Facts(F.symbols(self.facts))
        return self._grounding_facts

    def __hash__(self) -> int:
        return self._hash

    def __eq__(self, other) -> bool:
        return isinstance(other, _Perceived) and (
            other is self or (other._hash == self._hash and other.facts == self.facts)
        )


#: per map (by identity, while it lives): place -> its perception atoms.  A map is not
#: changed once built, and the simulator's view of a place depends on the map alone
_PERCEIVED: dict[int, tuple[weakref.ref, dict]] = {}


def _perceived_at(m: Map, pose: Pose) -> _Perceived:
    """:func:`place_facts` at ``pose``'s place, made once per map and place."""
    entry = _PERCEIVED.get(id(m))
    if entry is None or entry[0]() is not m:
        entry = (weakref.ref(m, lambda _ref, key=id(m): _PERCEIVED.pop(key, None)), {})
        _PERCEIVED[id(m)] = entry
    by_place = entry[1]
    seen = by_place.get(pose.place)
    if seen is None:
        seen = by_place[pose.place] = _Perceived(tuple(place_facts(m, pose)))
    return seen


#: a stand-in name for a view description in a verdict's key: what a view expects, not
#: what the text calls it, decides where it holds
_ANY_VIEW = F.ViewId(0, 0, 0)

#: verdicts already reached, per (place, the perception there, the view rule files):
#: (heading, one view description's atoms under _ANY_VIEW) -> whether it holds there.
#: The four start headings of an instruction mostly end where the others did, and
#: directors describe the same few views, so a replay often asks again what was
#: already grounded (about 11 ms a grounding, three in four asked before over the Grid
#: paragraphs).
_VERDICTS: LRU[tuple, dict[tuple[int, frozenset], bool]] = LRU(512)


def views_holding(m: Map, pose: Pose, view_facts, modules=None) -> set[F.ViewId]:
    """The view descriptions that hold at ``pose``.

    ``view_facts``: the instruction's view/sees/unsees facts (typed, symbols, or text);
    ``modules``: the rule files of the planner's variant; those among VIEW_MODULES
    are used (default: the shipped views.lp and shapes.lp).  Each view description
    holds or not by its own atoms (views.lp), so each is judged once per perception,
    rule content and atoms (_VERDICTS); only views not judged before are grounded."""
    return views_holding_at(m, [(pose, view_facts)], modules)[0]


def views_holding_at(m: Map, asked, modules=None) -> list[set[F.ViewId]]:
    """For each (pose, view facts) of ``asked``, the view descriptions that hold there
    (:func:`views_holding`); the views not judged before are grounded once per place,
    all those asked there together: a replay's checks at a place it passes again are one
    grounding (the 10,000 words' 127 checks: 0.78 -> 0.3 s)."""
    if not asked:  # a plan without Verify steps: no rule file to read
        return []
    files = [f for f in (modules or []) if f.stem in VIEW_MODULES] or [
        ASP_DIR / "views.lp",
        ASP_DIR / "shapes.lp",
    ]
    if not any(f.stem == "defined" for f in files):
        files = [ASP_DIR / "defined.lp"] + files
    rules = [rule_file(f) for f in files]
    digests = tuple(r.digest for r in rules)
    answers: list[tuple[dict, dict]] = []
    # per place to ground: the verdicts known there, its perception, the place, and its
    # views not judged yet (one view per description: another name for the same atoms
    # has its verdict)
    todo: dict[tuple, tuple[dict, _Perceived, object, dict[frozenset, list[F.Term]]]] = {}
    for pose, view_facts in asked:
        perceived = _perceived_at(m, pose)
        by_view: dict[F.ViewId, list[F.Term]] = {}
        for fact in F.as_facts(view_facts):
            if isinstance(fact, (F.View, F.Sees, F.Unsees)):
                by_view.setdefault(fact.v, []).append(fact)
        # the perception is the place's (all four headings): the pose says which one faces
        where = (pose.place, perceived, digests)
        judged = _VERDICTS.get(where)
        if judged is None:
            judged = {}
            _VERDICTS.put(where, judged)
        content = {
            v: (pose.heading, frozenset(replace(f, v=_ANY_VIEW) for f in fs))
            for v, fs in by_view.items()
        }
        answers.append((judged, content))
        for v, key in content.items():
            if key not in judged:
                views = todo.setdefault(where, (judged, perceived, pose.place, {}))[3]
                views.setdefault(key[1], by_view[v])
    for judged, perceived, place, views in todo.values():
        facts = [f for fs in views.values() for f in fs]
        held = _ground_holding(perceived.grounding_facts(), place, facts, rules)
        # the grounding judged them facing every way: the other headings' verdicts too
        for body, fs in views.items():
            v = fs[0].v
            for h in HEADINGS:
                judged[(h, body)] = (h, v) in held
    return [{v for v, key in content.items() if judged[key]} for judged, content in answers]


def _ground_holding(perceived: Facts, place, view_facts, rules) -> set[tuple[int, F.ViewId]]:
    """(heading, view) for each view among ``view_facts`` that holds at ``place``
    facing that heading, grounded with the place's perception atoms (``perceived``:
    the views of all four headings) and the view ``rules``."""
    ctl = ground_program([perceived, Facts(F.symbols(view_facts))], rules)
    held: set[tuple[int, F.ViewId]] = set()
    p = F.Place.of(place).symbol()
    with ctl.solve(yield_=True) as handle:
        for model in handle:
            for sym in model.symbols(atoms=True):
                if sym.name == "holds" and len(sym.arguments) == 3 and sym.arguments[1] == p:
                    held.add((sym.arguments[2].number, F.ViewId.from_symbol(sym.arguments[0])))
    return held
