"""Travel clauses -> travel steps: how far a travel goes and what ends it, and the
shapes of text around a travel (a turn onto a path, "one alley past the chair", a
verb-less "grassy hall to blue hall", the place ahead that "is position 7")."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

from ..solving.facts import Thing
from .instructions import Step
from .phrases import Arg, ClauseFrame, DirPhrase
from .regions import OUT, features, is_region
from .views import (
    STRUCT_AT_HERE,
    UNTIL,
    between_view,
    count_of,
    is_np,
    make_view,
    view_of,
    where_of,
)


def travel_step(
    f: ClauseFrame, args: list[Arg], dirs: list[DirPhrase], drop: Callable[[str], None]
) -> Step:
    """The travel a clause asks for: its direction, its distance or count, what ends
    it (``until``), the hall it goes along (``path``), what it passes, goes toward or
    away from; ``drop`` is told each phrase that no slot takes."""
    s = Step("travel")
    if any(d.dir == "back" for d in dirs):
        s.args["direction"] = "back"
    distance = f.times
    until_atoms, count = [], None
    toward_goal = []  # until atoms that come only from "towards the X intersection"
    # "until you can (either) go left or towards a dead end": the ways one can go
    # where the travel ends
    options = [
        a.np.dir
        for a in args
        if a.prep in ("until", "when") and a.np.kind == "dirp" and a.np.dir in ("left", "right")
    ]
    until_atoms += [("sees", Thing("path"), d) for d in options]
    for a in args:
        np, prep = a.np, a.prep
        if np.kind != "np":
            continue
        if prep == "between":
            v = between_view(np)
            if v is not None:
                until_atoms.extend(v.atoms)
            else:
                drop(f"{prep} {np.words}")
            continue
        if (
            is_region(np)
            and features(np)
            and (prep in ("on", OUT) or (prep is None and f.verb in ("go", "reach")))
        ):
            # "walk until you are in the brick room", "head for the brick section",
            # "walk out of the blue area": the travel ends in the region (or out of it)
            v = view_of(np, "until")
            if v is not None:
                until_atoms.extend(v.atoms)
            continue
        if options and prep == "toward" and np.headcat == "PLACE" and np.head in STRUCT_AT_HERE:
            until_atoms.append(("sees", Thing(STRUCT_AT_HERE[np.head]), "front"))
            continue
        if np.headcat == "UNIT" and prep in (None, "for", "along"):
            distance = count_of(np) or 1
            continue
        if prep is None and np.headcat == "PATH" and (np.num or np.ord) and not np.floors:
            # "move two alleys": the N-th side path
            count = count_of(np)
            until_atoms.append(("sees", Thing("path"), where_of(np, "side")))
            continue
        if (
            prep in UNTIL
            and np.headcat == "PLACE"
            and np.head == "end"
            and not np.floors
            and not np.objs
            and (np.attached or np.size)
            and all(
                w.kind == "np"
                and (w.headcat in ("PATH", "FLOORN", "FLOOR") or (np.size and is_region(w)))
                for w in np.attached
            )
        ):
            # "to the end of the blue hall": the hall named is the one travelled, to its
            # end; "to the longer end (of the hall, of the pink area)": the travel starts
            # facing that way, along the region's floor
            if np.attached:
                hall = replace(np.attached[0], where=None, attached=list(np.attached[1:]))
                v = view_of(hall, "path")
                if v is not None and "path" not in s.args:
                    s.args["path"] = v
            if np.size:
                toward = s.args.get("toward")
                s.args["toward"] = make_view(
                    (toward.atoms if toward else ()) + (("sees", Thing(np.size), "front"),)
                )
            until_atoms.append(("sees", Thing("end"), "here"))
            continue
        if prep in UNTIL or (prep is None and f.verb == "reach"):
            if (
                np.headcat == "PATH"
                and not np.floors
                and not np.pics
                and not np.attached
                and not np.ord
                and np.where is None
            ):
                if prep in ("into", "onto"):
                    continue
                until_atoms.append(
                    ("sees", Thing("end"), "here")
                )  # "to the end of the hall" / "to the hall's end"
                continue
            role = (
                "path"
                if prep in ("onto", "into") and np.headcat in ("PATH", "FLOORN", "FLOOR")
                else "until"
            )
            v = view_of(np, role)
            if v is None:
                drop(np.words)
                continue
            if role == "path":
                s.args["path"] = v
                continue
            until_atoms.extend(v.atoms)
            n = np.ord
            if n and n > 0:
                count = n
        elif prep in ("along", "on", None, "from"):
            v = view_of(np, "path")
            if np.winding and prep != "from":
                s.args["winding"] = True  # "down the winding hall": round its corners
            if np.size and prep != "from":
                # "go down the longer end of the hall": the travel starts facing that way
                toward = s.args.get("toward")
                s.args["toward"] = make_view(
                    (toward.atoms if toward else ()) + (("sees", Thing(np.size), "front"),)
                )
            if v is not None and prep != "from":
                s.args["path"] = v
            elif v is None and np.headcat not in ("PATH",) and not np.size:
                drop(np.words)
        elif prep == "past" and passed_count(np):
            # "walk past the two objects": to the second, then on past it (past_beyond)
            v = view_of(np, "until")
            if v is not None:
                until_atoms.extend(v.atoms)
                count = passed_count(np)
        elif prep == "past":
            v = view_of(np, "past")
            if v is not None:
                s.args["past"] = v
        elif prep in ("toward",):
            v = view_of(np, "toward")
            if v is not None:
                s.args["toward"] = v
            if (
                np.headcat == "PLACE"
                and np.head in ("intersection", "corner", "tee")
                and (np.floors or np.attached)
                and f.verb in ("take", "follow", "go")
            ):
                # "take the wood path towards the red brick intersection": a place named
                # by its crossing path is where the travel goes ("once here, ...")
                u = view_of(np, "until")
                if u is not None:
                    until_atoms.extend(u.atoms)
                    toward_goal.extend(u.atoms)
        elif prep == "away":
            v = view_of(np, "away")
            if v is not None:
                s.args["away"] = v
        elif prep == "facing":
            v = view_of(np, "face")
            if v is not None:
                s.args["post"] = v
        else:
            drop(f"{prep} {np.words}")
    if f.end and not until_atoms:
        until_atoms.append(("sees", Thing("end"), "here"))
    if f.whole:
        s.args["winding"] = (
            True  # "follow this for as far as it will go": the hall, round its corners
        )
    view = make_view(until_atoms)
    s.toward_goal = bool(toward_goal) and len(toward_goal) == len(until_atoms)
    if distance and not count:
        s.args["count"] = distance
        if view is not None:
            s.args["post"] = view  # "one segment to the intersection": a distance, then a check
    elif view is not None:
        s.args["until"] = view
        if count:
            s.args["count"] = count
    return s


def passed_count(np) -> int | None:
    """How many things "past the two objects", "past both lamps" counts (two or more
    objects named with a number): the travel goes on past the last of them."""
    n = np.num if np.kind == "np" and np.objs else None
    return n if n and n >= 2 else None


def past_beyond(f: ClauseFrame, travel: Step) -> list[Step]:
    """After a travel to the last of the things counted past ("walk past the two
    objects"), the segment that takes the follower past it."""
    if any(a.prep == "past" and passed_count(a.np) for a in f.args) and "until" in travel.args:
        return [Step("travel", {"count": 1})]
    return []


def turn_onto(turn: Step, travel: Step) -> list[Step] | None:
    """ "take a right onto the blue path", "go left onto the red brick" with no end
    given: the reading that only turns (so that the path is in front), the distance
    coming in the next sentence; None when the travel has an end of its own.  (Also
    for "take a left down the red hall": measured, excluding "down" loses more
    single sentences than it wins.)"""
    if (
        any(k in travel.args for k in ("until", "count", "past", "toward", "direction"))
        or "path" not in travel.args
    ):
        return None
    return [Step("turn", dict(turn.args) | {"post": travel.args["path"]})]


def split_past(travel: Step) -> list[Step]:
    """ "walk one alley past the chair": the count starts at the landmark, so first a
    travel to it (returned), then ``travel`` (changed in place) counts on from there."""
    # only a count of places ("one alley", "two intersections"): "two segments,
    # passing the bench" is a distance with the bench on the way
    if "past" not in travel.args or "count" not in travel.args or "until" not in travel.args:
        return []
    first = Step(
        "travel", {k: v for k, v in travel.args.items() if k in ("path", "pre", "direction")}
    )
    first.args["until"] = travel.args.pop("past")
    travel.args.pop("pre", None)
    travel.args.pop("direction", None)
    return [first]


def fragment_travel(f: ClauseFrame, args: list[Arg]) -> bool:
    """A verb-less, be-less clause that names a path and where it goes ("yellow hall
    to blue hall", "down the grassy hall till you hit the yellow hall", "till you get
    to a grey hall" continuing the last sentence): the travel's verb is left unsaid.
    A description needs "is/should be" ("the blue hall is to your left") or names no
    goal, so it stays a verify."""
    if f.be or f.decl or f.pos is not None or f.bare_num is not None:
        return False
    nps = [a for a in args if is_np(a)]
    if not nps or not any(a.prep in UNTIL | {"along"} for a in nps):
        return False
    for a in nps:
        np = a.np
        if a.prep not in (None, "along", "on", "until", "to", "into", "onto", "toward", "past"):
            return False
        if a.prep is None and (
            np.headcat not in ("PATH", "FLOOR", "FLOORN") or np.objs or np.where
        ):
            return False  # "the chair to the left of the hall": a description
    return True


def distance_only(f: ClauseFrame, args: list[Arg]) -> bool:
    """A verb-less, be-less clause that is only a distance ("then one segment.", "2 more
    blocks.", "three spaces."): how far to go on, the travel's verb left unsaid."""
    if f.be or f.decl or f.you or f.pos is not None or f.bare_num is not None or not args:
        return False
    return all(
        a.prep is None and is_np(a) and a.np.headcat == "UNIT" and (a.np.num or 0) > 0 for a in args
    )


def place_ahead(args: list[Arg]) -> Arg | None:
    """The subject of "X is position N" when X names a place further on: counted or
    ordered ("the next intersection", "one section down") or the hall's end."""
    for a in args:
        np = a.np
        if a.prep is not None or np.kind != "np":
            continue
        if np.headcat == "PLACE" and np.head == "end":
            return a
        if (
            np.headcat in ("PLACE", "UNIT")
            and np.head not in ("wall", "place")
            and (np.ord or np.num)
            and (np.ord or 0) >= 0
        ):
            return a
        return None
    return None


def has_goal(args: list[Arg]) -> bool:
    return any(a.prep in UNTIL | {"at"} for a in args)
