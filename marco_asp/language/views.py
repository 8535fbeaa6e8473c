"""Noun phrases -> view descriptions: what is seen where, by the role a phrase plays.

Each noun phrase becomes a *view description* (what is seen where), its ``Where``
chosen by the role the phrase plays: the object of "down/along/take" is the path in
``front``; the goal of "until/to" is a side path (``side``) or a place ``here``; the
object of "face" is ``front`` (floors) or ``ahead`` (objects); a verify expects floors
at ``any`` direction unless the text names one.  Nothing more is put in a view than
the text says.
"""

from __future__ import annotations

from dataclasses import replace

from ..solving.facts import Between, Floor, Obj, Pic, Thing
from .generic import is_generic
from .instructions import View
from .phrases import Arg, DirPhrase, Phrase
from .regions import entering, features, is_region, region_atoms, shape_atoms

PRE = {"at", "when", "after"}
UNTIL = {"until", "to", "into", "onto", "before"}
#: where a region is, by the role its phrase plays: one is in it (a goal, a check, a
#: place looked for), faces into it, or sees it ahead; a path followed has its floor
_REGION_WHERE = {"face": "front", "post": "front", "toward": "ahead", "far": "ahead"}
#: the phrases that say where a place is or what it has ("at the corner", "in the
#: pink area", "where the halls meet", "with an easel", "between the sofa and the lamp")
LOCATIVE = {None, "at", "on", "when", "with", "between", "near", "to"}
#: "your back against the T / the dead end / the end of the hall": what that puts behind
BACK_TO_PLACE = {
    "tee": (
        ("sees", Thing("wall"), "back"),
        ("sees", Thing("path"), "left"),
        ("sees", Thing("path"), "right"),
    ),
    "deadend": (("sees", Thing("wall"), "back"), ("sees", Thing("path"), "front")),
    "end": (("sees", Thing("wall"), "back"),),
    "wall": (("sees", Thing("wall"), "back"),),
}
STRUCT_AT_HERE = {
    "intersection": "intersection",
    "corner": "corner",
    "deadend": "deadend",
    "tee": "tee",
    "end": "end",
    "middle": "middle",
}
#: the roles in which an object said to one side or behind is looked for there (what
#: ends a travel or a turn, or where a step starts); a description in passing is not
_ASIDE_ROLES = {"until", "pre", "face", "post"}
#: where a hall's length ("the longer end", "a short alley") is judged, by role: the way
#: faced, unless the phrase names a side (asp/shapes.lp)
_SIZE_WHERE = {"back": "back", "until": "side", "pre": "side", "verify": "any", "see": "any"}


#: the roles in which a hall is the one faced or taken (down the corridor in front)
_FACED = {"face", "path", "post", "toward"}


def _nothing_where(np: Phrase, role: str) -> str:
    """Where no object is seen, for "no furniture" said of ``np``: down a hall faced or
    taken, down a side hall looked for, at a place itself ("an empty intersection")."""
    if np.headcat != "PATH":
        return "here"
    if np.where in ("left", "right", "side", "back", "front"):
        return np.where
    return "front" if role in _FACED else "side"


def where_of(np: Phrase, default: str) -> str:
    return {"front": "front", "left": "left", "right": "right", "side": "side", "back": "back"}.get(
        np.where, default
    )


def view_of(np: Phrase | None, role: str) -> View | None:
    """The view that noun phrase ``np`` describes in ``role`` (path, until, pre, past,
    toward, away, face, verify, post, back)."""
    if np is None or np.kind != "np":
        return None
    if is_region(np) and features(np) and role not in ("path", "away", "back"):
        # "the brick area", "the room with the towers": a region, not one place
        atoms = region_atoms(np, where_of(np, _REGION_WHERE.get(role, "here")))
        return make_view(atoms + (entering(np) if role == "until" else []))
    atoms = []
    shape = shape_atoms(np) if role not in ("path", "away", "back") else None
    if shape is not None:
        # "the end of the blue area", "the middle of the brick room"
        atoms += shape
        np = replace(np, attached=[w for w in np.attached if not is_region(w)])
    parts = [np] + [w for w in np.attached if w.kind == "np"]
    if np.headcat in ("PICN", "FLOORN") and np.where:
        # "the pics of towers are to your back": the pictures named in the of-phrase
        # are where the head noun is said to be
        parts = [np] + [
            replace(w, where=np.where) if w is not np and not w.where else w for w in parts[1:]
        ]
    floors = [f for p in parts for f in p.floors]
    several_floors = len(set(floors)) > 1
    for p in parts:
        head, headcat = p.head, p.headcat
        if p is np and shape is not None:
            continue  # its end or middle, said of the region above
        if p is not np and is_region(p) and features(p):
            # "the sofa in the brick area", "the easel, not in the pink area"
            if role not in ("path", "away", "back"):
                atoms += region_atoms(p, "here")
            continue
        if p.neg and p is not np and is_generic(p):
            # "the hall with no furniture": no object down that hall (or at that place)
            where = _nothing_where(np, role)
            atoms.append(("unsees", Obj("thing"), where))
            if np.headcat == "PATH":
                atoms.append(("sees", Thing("path"), where))  # and a hall that way
            continue
        if p.neg:
            if p is not np and p.floors and role in ("face", "path"):
                # "face the fish hall with no pink floors": not that floor down the hall
                atoms += [("unsees", Floor(fl), "front") for fl in p.floors]
            continue  # "no furniture", "empty": not modelled (a wrong guess misleads)
        if (
            role == "verify"
            and p.objs
            and any(q.where in ("left", "right", "back", "side") for q in parts)
        ):
            continue  # "the bench ... should be to your left": an object off to the side is not a Where
        aside = p.where in ("left", "right", "back", "side")
        if (
            p.objs
            and aside
            and (role not in _ASIDE_ROLES or (p.where == "back" and role in ("face", "post")))
        ):
            # "the hatrack behind you" said in passing is not checked; behind after a
            # turn is the turn's away view (away_view)
            continue
        for o in p.objs:
            # away from an object: it is behind, down the corridor (not where one stands)
            where = {
                "toward": "ahead",
                "face": "ahead",
                "away": "front",
                "see": "ahead",
                "far": "front",
            }.get(role, "here")
            if p.where == "front":
                where = "ahead"  # "the chair is in front of you": somewhere down the corridor
            elif aside:
                # "until the easel is on your right", "turn so that the lamp is behind
                # you": seen down the corridor that way
                where = p.where
            atoms.append(("sees", Obj(o), where))
        if p.objs:
            continue
        if p.size and role != "path":
            # "face the longer end of the hall", "a short alley to your right"; a travel
            # takes the way it goes as a start condition (see travel())
            atoms.append(("sees", Thing(p.size), where_of(p, _SIZE_WHERE.get(role, "front"))))
        if headcat == "PATH" and "deadend" in p.kinds:
            # "a dead end branch to the left": the side hall ends in a dead end
            atoms.append(
                (
                    "sees",
                    Thing("deadend"),
                    where_of(p, "front" if role in ("path", "face", "post") else "side"),
                )
            )
        if role == "path" and headcat not in ("PATH", "FLOORN", "FLOOR", "PIC", "PICN"):
            if not is_region(p):
                continue  # only a corridor's floor or pictures describe a path to follow
            # "follow the pink floored area": the path has the region's floor
        if role in ("toward", "away", "far") and headcat == "PLACE":
            pass  # "towards the brick intersection": only its floors are seen from afar
        elif role in ("back", "face") and headcat == "PLACE" and head in STRUCT_AT_HERE:
            pass  # "the wall of the T", "facing the end of the hall": seen behind or far off, not here
        elif headcat == "PLACE" and head in STRUCT_AT_HERE:
            # "the intersection", or seen down a side corridor: "a dead end to your left";
            # a kind of place said of another ("an intersection with a dead end") is one
            # of its side halls
            side = (
                p.where
                if p.where in ("left", "right", "back", "side")
                else "side"
                if p is not np
                and np.headcat == "PLACE"
                and np.head in STRUCT_AT_HERE
                and p.head != np.head
                else "here"
            )
            atoms.append(("sees", Thing(STRUCT_AT_HERE[head]), side))
        elif (
            headcat == "PLACE"
            and head == "wall"
            and role != "back"
            and any(q.pics or q.headcat == "PICN" for q in parts)
        ):
            pass  # "face the walls with the tower pictures": the corridor they line
        elif headcat == "PLACE" and head == "wall":
            default = {"back": "back", "face": "front", "post": "front"}.get(role, "front")
            atoms.append(("sees", Thing("wall"), where_of(p, default)))
            for extra in p.also:
                atoms.append(("sees", Thing("wall"), extra))
        floor_default = {
            "path": "front",
            "face": "front",
            "post": "front",
            "until": "side",
            "pre": "side",
            "past": "side",
            "toward": "ahead",
            "away": "ahead",
            "verify": "any",
            "see": "any",
            "back": "back",
            "far": "ahead",
        }.get(role, "any")
        if several_floors and role in ("until", "pre", "verify", "see", "past"):
            floor_default = "any"
        # a hall looked for is found when the follower faces down it ("look for the
        # blue hall"); a place looked for has its floors on any side ("the corner of the
        # yellow and the grass floors")
        looked_down = (
            role == "find" and np.headcat in ("PATH", "FLOOR", "FLOORN") and not several_floors
        )
        if looked_down:
            floor_default = "front"
        for fl in p.floors:
            atoms.append(("sees", Floor(fl), where_of(p, floor_default)))
        # the pictures of a hall faced line it somewhere down the corridor ("face the
        # hall with the towers"); pictures faced themselves ("face the butterflies") or
        # the nearest ("the immediate tower pictures") are in front; a path followed
        # has them on its first segment
        pic_default = (
            "front"
            if role in ("path", "post")
            or looked_down
            or (role == "face" and (p.ord == 1 or np.ord == 1 or np.headcat in ("PIC", "PICN")))
            else "any"
            if role == "find"
            else "ahead"
        )
        for pic in p.pics:
            atoms.append(("sees", Pic(pic), where_of(p, pic_default)))
        if (
            headcat == "PATH"
            and not p.floors
            and not p.pics
            and p is np
            and role in ("until", "pre", "verify", "see")
            and (p.ord or p.num or p.where in ("left", "right", "side"))
        ):
            atoms.append(("sees", Thing("path"), where_of(p, "side")))
    return make_view(atoms)


def between_view(np: Phrase) -> View | None:
    """ "between the bench and the lamp", "between two intersections": one each way along
    the hall from here (asp/shapes.lp); None unless two objects or kinds of place are
    named."""
    if np.kind != "np":
        return None
    terms = []
    for p in [np] + [w for w in np.attached if w.kind == "np"]:
        if p.objs:
            # "between the two objects": one thing each way
            terms += [Obj(p.objs[0])] * (2 if p.num == 2 and len(p.objs) == 1 else 1)
        elif p.headcat == "PLACE" and p.head in STRUCT_AT_HERE:
            terms += [Thing(STRUCT_AT_HERE[p.head])] * (2 if p.num == 2 else 1)
    if len(terms) < 2:
        return None
    return View((("sees", Between(terms[0], terms[1]), "here"),))


def arg_view(a: Arg, role: str) -> View | None:
    """The view of one argument: its phrase in ``role``, or the two things it lies
    between."""
    return between_view(a.np) if a.prep == "between" else view_of(a.np, role)


def make_view(atoms) -> View | None:
    """The view of ``atoms`` (repeats dropped, order kept), None when there are none."""
    return View(tuple(dict.fromkeys(atoms))) if atoms else None


# -- clauses -> steps ------------------------------------------------------------------


def count_of(np: Phrase) -> int | None:
    n = np.ord or np.num
    return n if n and n > 0 else None


def is_np(a: Arg) -> bool:
    return a.np.kind == "np"


def away_view(args: list[Arg]) -> View | None:
    """What should be behind after a turn: "away from the easel", and objects said
    to be at your back inside a description ("the hall with the end containing the
    easel at your back")."""
    atoms = []
    for a in args:
        np = a.np
        if np.kind != "np":
            continue
        if a.prep == "away":
            v = view_of(np, "away")
            if v is not None:
                atoms.extend(v.atoms)
            elif np.headcat == "PLACE" and np.head in BACK_TO_PLACE:
                atoms.append(("sees", Thing("wall"), "back"))
        for w in [np] + np.attached:
            if w.kind == "np" and w.where == "back" and not w.neg:
                atoms.extend(("sees", Obj(o), "ahead") for o in w.objs)
    return make_view(atoms)


def verify_view(args: list[Arg], dirs: list[DirPhrase], verb: str | None) -> View | None:
    atoms = []
    # "two segments farther down the hall", "straight ahead", "at the end of the hall":
    # the thing described is down the corridor, not here
    far = (
        any(is_np(a) and a.np.headcat == "UNIT" for a in args)
        or any(d.dir == "forward" for d in dirs)
        or any(a.prep == "along" and is_np(a) and a.np.headcat == "PATH" for a in args)
        or any(is_np(a) and a.np.where == "front" for a in args)
    )
    at_end = [
        a
        for a in args
        if a.prep in PRE and is_np(a) and a.np.head == "end" and a.np.headcat == "PLACE"
    ]
    off = any(a.np.where in ("left", "right", "back", "side") for a in args)
    # "one block away from an easel", "one intersection past the lamp": the object is
    # elsewhere, a check here would mislead
    off = off or any(
        a.prep in ("past", "after", "before", "away", "from") or (is_np(a) and a.np.ord)
        for a in args
    )
    for a in args:
        if off and is_np(a) and a.np.objs:
            continue  # "the bench ... should be to your left": an object off to the side is not a Where
        if is_np(a) and a.np.headcat == "UNIT":
            continue
        if a.prep == "between":
            v = between_view(a.np)
            atoms.extend(v.atoms if v is not None else ())
            continue
        if (far or at_end) and is_np(a) and not a.np.options:
            if any(a is e for e in at_end):
                continue  # "at the end of the hall there is a chair": seen ahead, from afar
            v = view_of(a.np, "far" if far else "toward")
            if v is not None:
                atoms.extend(v.atoms)
            continue
        # "you should see an easel": seen down the corridor; "there is an easel here": here
        role = "face" if a.prep == "facing" else "see" if verb == "see" else "verify"
        v = view_of(a.np, role)
        if v is not None:
            atoms.extend(v.atoms)
    return make_view(atoms)
