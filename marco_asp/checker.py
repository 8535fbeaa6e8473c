"""An independent check of Verify steps: does the expected view hold where the
follower actually stands, judged from the *simulator's* perception?

The planner derives what is seen from map facts with ``asp/perception.lp``; this
checker derives the same perception atoms from :func:`marco_asp.simulator.view`
(the Python perception model, written separately) -- the views of all four headings at
the follower's place, as turning in place shows them -- and evaluates the instruction's
view descriptions with ``asp/views.lp`` and ``asp/shapes.lp``.  A Verify that the plan believes met but the
simulator's view contradicts points at a perception bug on one side or the other.
"""

from __future__ import annotations

import clingo

from . import ASP_DIR
from .maps import HEADINGS, Map
from .simulator import Pose, View, left_of, right_of, view
from .world_facts import place_term


def _dirsee(lines: list[str], place, heading: int, rel: str, floor: str | None,
            picture: str | None) -> None:
    p = place_term(place)
    if floor is None:
        lines.append(f"dirsee({p},{heading},{rel},wall).")
        return
    lines.append(f"dirsee({p},{heading},{rel},path).")
    lines.append(f"dirsee({p},{heading},{rel},floor({floor})).")
    if picture:
        lines.append(f"dirsee({p},{heading},{rel},pic({picture})).")


def place_facts(m: Map, pose: Pose) -> str:
    """The perception atoms for a pose and what turning in place there shows: the views
    of all four headings at the place (shapes.lp looks round: "a dead end to your
    left", "between the lamp and the chair"), and the relative directions."""
    lines = []
    for h in HEADINGS:
        for rel, h2 in (("front", h), ("left", left_of(h)), ("right", right_of(h)),
                        ("back", (h + 180) % 360)):
            lines.append(f"rel({h},{rel},{h2}).")
    views = [view(m, Pose(pose.place, h)) for h in HEADINGS]
    return "\n".join(lines) + "\n" + "".join(perception_facts(m, v) for v in views)


def perception_facts(m: Map, v: View) -> str:
    """The perception atoms views.lp reads, for one pose, from the simulator's view."""
    h = v.pose.heading
    here = v.pose.place
    lines = [f"pose({place_term(here)},{h}).", f"heading({h})."]
    previous = None
    for pv in v.places:
        q = place_term(pv.place)
        lines.append(f"ahead({place_term(here)},{h},{pv.distance},{q}).")
        if pv.object:
            lines.append(f"objsee({q},{pv.object}).")
        # pictures of side paths are seen only from the place itself (distance 0)
        side = (lambda d: m.segment_towards(pv.place, d)) if pv.distance == 0 else (lambda d: None)
        seg_l, seg_r = side(left_of(h)), side(right_of(h))
        _dirsee(lines, pv.place, h, "front", pv.floor_ahead, pv.picture_ahead)
        _dirsee(lines, pv.place, h, "left", pv.left, seg_l.picture if seg_l else None)
        _dirsee(lines, pv.place, h, "right", pv.right, seg_r.picture if seg_r else None)
        if pv.distance == 0:
            behind = m.segment_towards(here, (h + 180) % 360)
            _dirsee(lines, here, h, "back", v.behind, behind.picture if behind else None)
            back_open = v.behind is not None
        else:
            # the segment the view came along
            _dirsee(lines, pv.place, h, "back", previous.floor_ahead, previous.picture_ahead)
            back_open = True
        open_dirs = {d for d, x in (("front", pv.floor_ahead), ("left", pv.left),
                                    ("right", pv.right)) if x is not None}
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
        lines += [f"pk({q},{h},{k})." for k in kinds]
        previous = pv
    # how far the corridor runs that way: the last place seen
    lines.append(f"stretch({place_term(here)},{h},{v.places[-1].distance}).")
    return "\n".join(lines) + "\n"


#: the modules that say when a view description holds (not how the follower plans)
VIEW_MODULES = ("views", "shapes", "fuzzy")


def views_holding(m: Map, pose: Pose, view_facts: str, modules=None) -> set[str]:
    """The view descriptions (as strings, e.g. ``v(3,1,1)``) that hold at ``pose``.

    ``modules``: the rule files of the planner's variant; those among VIEW_MODULES
    are used (default: the shipped views.lp and shapes.lp)."""
    ctl = clingo.Control(["-Wnone"])
    ctl.add("base", [], place_facts(m, pose) + view_facts)
    files = [f for f in (modules or []) if f.stem in VIEW_MODULES] or \
        [ASP_DIR / "views.lp", ASP_DIR / "shapes.lp"]
    for f in files:
        ctl.load(str(f))
    ctl.ground([("base", [])])
    held: set[str] = set()
    p = place_term(pose.place)
    with ctl.solve(yield_=True) as handle:
        for model in handle:
            for sym in model.symbols(atoms=True):
                if sym.name == "holds" and str(sym.arguments[1]) == p \
                        and sym.arguments[2].number == pose.heading:
                    held.add(str(sym.arguments[0]))
    return held
