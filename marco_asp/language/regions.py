"""Regions in the text: "the brick area", "the room with the towers", "the sofa in the
brick area", "not in the pink area", "the end of the blue region", "in this area".

A region word (lexicon PLACE ``region``: area, room, zone, region, part, section ...)
with a floor, a picture or an object names a region: a stretch of places that share
it, judged as the follower perceives it (``asp/regions.lp``), not one place.  This
module says which noun phrases name one, what they name, and how a region said of a
thing ("the sofa in the brick area") or said after a travel ("in this area") joins the
description it belongs to.
"""

from __future__ import annotations

from dataclasses import replace

from ..solving.facts import Floor, Obj, Pic, Region, RegionEnd, RegionMiddle, What
from .lexicon import Token
from .phrases import Arg, ClauseFrame, NounPhrase, Phrase

#: condition words that put something inside a region, or outside it
IN = {"on", "into"}
OUT = "outside"


def is_region(np: Phrase | None) -> bool:
    """Whether ``np`` is headed by a region word ("the brick area", "this room")."""
    return np is not None and np.kind == "np" and np.headcat == "PLACE" and np.head == "region"


def features(np: NounPhrase) -> list[What]:
    """What the region ``np`` shares: its floors, pictures and objects, said in the
    phrase or attached to it ("the area with the towers", "the part with brick floors")."""
    out: list[What] = []
    for p in [np] + [w for w in np.attached if w.kind == "np" and not w.neg]:
        out += [Floor(f) for f in p.floors]
        out += [Pic(w) for w in p.pics]
        out += [Obj(o) for o in p.objs]
    return list(dict.fromkeys(out))


def region_atoms(np: NounPhrase, where: str, kind=Region) -> list[tuple]:
    """The view atoms of the region ``np``: in it (or, negated, not in it) at ``where``;
    a floor said not to be there ("the fish walled area with no pink floors") is no
    region of it."""
    verb = "unsees" if np.neg else "sees"
    atoms = [(verb, kind(x), where) for x in features(np)]
    for w in np.attached:
        if w.kind == "np" and w.neg and not np.neg:
            atoms += [("unsees", Region(Floor(f)), where) for f in w.floors]
    return atoms


def entering(np: NounPhrase) -> list[tuple]:
    """What entering the region ``np`` adds to being in it (a travel "to the brick area",
    "until you are in the brick room"): the follower came in from outside, so the path
    behind is not the region's floor or pictures (walking on inside it is no entering)."""
    if np.neg or np.where:
        return []
    return [("unsees", x, "back") for x in features(np) if isinstance(x, (Floor, Pic))]


def region_of(np: NounPhrase) -> NounPhrase | None:
    """The region a place phrase is said to be the end, middle or a part of ("the end of
    the blue area", "the middle of the brick room"), if any."""
    for w in np.attached:
        if is_region(w) and features(w):
            return w
    return None


def shape_atoms(np: NounPhrase) -> list[tuple] | None:
    """ "the end of the X area", "the middle of the X room": where the region ends, or
    inside it (asp/regions.lp); None unless ``np`` is such a phrase."""
    if np.headcat != "PLACE" or np.head not in ("end", "middle"):
        return None
    region = region_of(np)
    if region is None:
        return None
    kind = RegionEnd if np.head == "end" else RegionMiddle
    return region_atoms(replace(region, attached=list(region.attached)), "here", kind)


# -- a region said of a thing, or after a travel -----------------------------------------


def negate_in(tokens: list[Token]) -> list[Token]:
    """ "not in the blue area", "not the one in the blue zone": outside the region (the
    condition word ``outside``).  Only a region's "in" is negated this way."""
    out = list(tokens)
    for i, t in enumerate(out):
        if t.cat != "NEG" or t.word != "not":
            continue
        j = i + 1
        if j + 1 < len(out) and out[j].cat == "DET" and out[j + 1].word == "one":
            j += 2  # "not the one in ..."
        if j >= len(out) or out[j].cat != "PREP" or out[j].concept not in IN:
            continue
        k = j + 1
        while k < len(out) and out[k].cat in ("DET", "FLOOR", "PIC", "MOD", "OBJ", "FLOORN"):
            k += 1
        if k < len(out) and out[k].cat == "PLACE" and out[k].concept == "region":
            out[i : j + 1] = [Token(f"not {out[j].word}", "PREP", OUT, "lexicon")]
            return negate_in(out)
    return out


def attach_regions(f: ClauseFrame, context: dict) -> None:
    """Fold a region said of the thing just named into that thing's phrase ("the sofa in
    the brick area", "the easel, not in the pink area": the place looked for is in it,
    or outside it), and give "this area" the region it stands for: the last region
    named, or the floor or pictures of the last hall a travel went along or to.  Kept
    in ``context["region"]`` for later sentences."""
    kept: list[Arg] = []
    for a in f.args:
        np = a.np
        if _this_hall(np) and a.prep in IN and kept and "hall" in context:
            # "the sofa in this hallway", after a travel along or to a hall: the region
            # of that hall's floor or pictures
            np = replace(context["hall"], words=np.words, this=True)
            a.np = np
        if is_region(np) and a.prep in IN | {OUT, None}:
            if not features(np) and np.this and "region" in context:
                np = replace(context["region"], words=np.words, this=True, neg=False)
                a.np = np
            if a.prep == OUT:
                np = replace(np, neg=True)
                a.np = np
            host = kept[-1].np if kept else None
            if (
                a.prep is not None
                and features(np)
                and host is not None
                and host.kind == "np"
                and not is_region(host)
                and (host.objs or host.headcat == "PLACE")
            ):
                host.attached.append(np)  # "the sofa in the brick area"
                continue
        if is_region(np) and features(np):
            context["region"] = replace(np, neg=False, this=False)
        kept.append(a)
    f.args = kept
    for a in f.args:
        if a.np.kind == "np":
            for w in a.np.attached:
                if is_region(w) and features(w):
                    context["region"] = replace(w, neg=False, this=False)


def remember_travelled(f: ClauseFrame, context: dict) -> None:
    """After a travel to or along a hall of some floor or pictures ("go down this hallway
    until you see the fish hallways"), "this area" is the region of them, unless a
    region was named since, and "in this hallway" the region of that hall."""
    if f.verb is None:
        return
    for a in reversed(f.args):
        np = a.np
        hall = np.kind == "np" and np.headcat in ("PATH", "FLOOR", "FLOORN")
        if np.kind == "np" and (
            a.prep in ("until", "to", "into", "onto", "along") or (a.prep is None and hall)
        ):
            if np.objs or is_region(np):
                return
            if np.floors or np.pics:
                context["region"] = context["hall"] = NounPhrase(
                    head="region",
                    headcat="PLACE",
                    floors=list(np.floors),
                    pics=list(np.pics),
                    words=np.words,
                )
                return


def _this_hall(np: Phrase) -> bool:
    """ "this hallway", "this hall" with nothing more said of it."""
    return (
        np.kind == "np"
        and np.headcat == "PATH"
        and np.this
        and not (np.floors or np.pics or np.objs or np.attached)
    )
