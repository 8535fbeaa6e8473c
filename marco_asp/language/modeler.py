"""The instruction modeler: clause frames -> readings of steps (compound action
specifications) -> the instruction facts of ``docs/facts.md``.

Each noun phrase becomes a *view description* (what is seen where), its ``Where``
chosen by the role the phrase plays: the object of "down/along/take" is the path in
``front``; the goal of "until/to" is a side path (``side``) or a place ``here``; the
object of "face" is ``front`` (floors) or ``ahead`` (objects); a verify expects floors
at ``any`` direction unless the text names one.  Nothing more is put in a view than
the text says.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from .frames import build_frames
from .lexicon import tag
from .text import split_sentences, tokenize

MAX_READINGS = 3
#: "go towards the coat rack", "take a right onto the blue path" (no distance): the
#: preferred reading only turns to face it; the costlier one also travels (open-ended).
#: Measured on both corpora.
TOWARD_TURN_ONLY_FIRST = True
_PRE = {"at", "when", "after"}
_UNTIL = {"until", "to", "into", "onto", "before"}
_PATH = {"along", "on"}
#: the phrases that say where a place is or what it has ("at the corner", "in the
#: pink area", "where the halls meet", "with an easel", "between the sofa and the lamp")
_LOCATIVE = {None, "at", "on", "when", "with", "between", "near", "to"}
#: noun phrases that "it" / "there" can refer back to
_REFERABLE = {"OBJ", "PATH", "FLOOR", "FLOORN", "PLACE", "PIC", "PICN"}
#: "your back against the T / the dead end / the end of the hall": what that puts behind
_BACK_TO_PLACE = {"tee": (("sees", "wall", "back"), ("sees", "path", "left"), ("sees", "path", "right")),
                  "deadend": (("sees", "wall", "back"), ("sees", "path", "front")),
                  "end": (("sees", "wall", "back"),),
                  "wall": (("sees", "wall", "back"),)}
_STRUCT_AT_HERE = {"intersection": "intersection", "corner": "corner", "deadend": "deadend",
                   "tee": "tee", "end": "end"}


@dataclass(frozen=True)
class View:
    """A conjunction of (polarity, what, where) atoms: ("sees", "floor(brick)", "right")."""

    atoms: tuple

    def describe(self) -> str:
        parts = []
        for pol, what, where in self.atoms:
            w = what.replace("obj(", "").replace("floor(", "floor ").replace("pic(", "picture ").rstrip(")")
            parts.append(("not " if pol == "unsees" else "") + f"{w} {'at ' if where in ('here',) else 'on ' if where in ('left', 'right', 'side', 'back') else ''}{where}")
        return "[" + ", ".join(parts) + "]"


@dataclass
class Step:
    kind: str                       # turn | travel | verify | declare | find
    args: dict = field(default_factory=dict)

    def describe(self) -> str:
        a = self.args
        words = [self.kind]
        if "direction" in a:
            words.append(a["direction"])
        if "count" in a:
            words.append(f"x{a['count']}")
        for key in ("pre", "path", "toward", "past", "away", "until", "post", "expect"):
            if key in a:
                words.append(f"{key} {a[key].describe()}")
        if "goal" in a:
            words.append(f"goal {a['goal']}")
        if a.get("described"):
            words.append("(described goal)")
        return " ".join(words)


@dataclass
class Reading:
    cost: int
    steps: list


@dataclass
class SentenceModel:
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


# -- views -----------------------------------------------------------------------------

def _where(np: dict, default: str) -> str:
    w = np.get("where")
    return {"front": "front", "left": "left", "right": "right", "side": "side", "back": "back"}.get(w, default)


def view_of(np: dict, role: str) -> View | None:
    """The view that noun phrase ``np`` describes in ``role`` (path, until, pre, past,
    toward, away, face, verify, post, back)."""
    if np is None or np.get("kind") != "np":
        return None
    atoms = []
    parts = [np] + [w for w in np.get("with", []) if w.get("kind") == "np"]
    if np["headcat"] in ("PICN", "FLOORN") and np.get("where"):
        # "the pics of towers are to your back": the pictures named in the of-phrase
        # are where the head noun is said to be
        parts = [np] + [dict(w, where=np["where"]) if w is not np and not w.get("where") else w
                        for w in parts[1:]]
    floors = [f for p in parts for f in p["floors"]]
    several_floors = len(set(floors)) > 1
    for p in parts:
        head, headcat = p["head"], p["headcat"]
        if p.get("neg"):
            continue  # "no furniture", "empty": not modelled (a wrong guess misleads)
        if role == "verify" and p["objs"] and any(q.get("where") in ("left", "right", "back", "side") for q in parts):
            continue  # "the bench ... should be to your left": an object off to the side is not a Where
        if p["objs"] and p.get("where") in ("left", "right", "back", "side"):
            continue  # "the easel is to your right", "the hatrack behind you": no Where says that
        for o in p["objs"]:
            where = {"toward": "ahead", "face": "ahead", "away": "ahead", "see": "ahead",
                     "far": "front"}.get(role, "here")
            if p.get("where") == "front":
                where = "ahead"  # "the chair is in front of you": somewhere down the corridor
            atoms.append(("sees", f"obj({o})", where))
        if p["objs"]:
            continue
        if role == "path" and headcat not in ("PATH", "FLOORN", "FLOOR", "PIC", "PICN"):
            continue  # only a corridor's floor or pictures describe a path to follow
        if role in ("toward", "away", "far") and headcat == "PLACE":
            pass  # "towards the brick intersection": only its floors are seen from afar
        elif role in ("back", "face") and headcat == "PLACE" and head in _STRUCT_AT_HERE:
            pass  # "the wall of the T", "facing the end of the hall": seen behind or far off, not here
        elif headcat == "PLACE" and head in _STRUCT_AT_HERE:
            atoms.append(("sees", _STRUCT_AT_HERE[head], "here"))
        elif headcat == "PLACE" and head == "wall":
            default = {"back": "back", "face": "front", "post": "front"}.get(role, "front")
            atoms.append(("sees", "wall", _where(p, default)))
            for extra in p.get("also", []):
                atoms.append(("sees", "wall", extra))
        floor_default = {"path": "front", "face": "front", "post": "front", "until": "side",
                         "pre": "side", "past": "side", "toward": "ahead", "away": "ahead",
                         "verify": "any", "see": "any", "back": "back", "far": "ahead"}.get(role, "any")
        if several_floors and role in ("until", "pre", "verify", "see", "past"):
            floor_default = "any"
        # a hall looked for is found when the follower faces down it ("look for the
        # blue hall"); a place looked for has its floors on any side ("the corner of the
        # yellow and the grass floors")
        looked_down = role == "find" and np["headcat"] in ("PATH", "FLOOR", "FLOORN") and not several_floors
        if looked_down:
            floor_default = "front"
        for fl in p["floors"]:
            atoms.append(("sees", f"floor({fl})", _where(p, floor_default)))
        for pic in p["pics"]:
            pic_default = "front" if role in ("path", "face", "post") or looked_down \
                else "any" if role == "find" else "ahead"
            atoms.append(("sees", f"pic({pic})", _where(p, pic_default)))
        if headcat == "PATH" and not p["floors"] and not p["pics"] and p is np and role in ("until", "pre", "verify", "see") \
                and (p.get("ord") or p.get("num") or p.get("where") in ("left", "right", "side")):
            atoms.append(("sees", "path", _where(p, "side")))
    if not atoms:
        return None
    seen, out = set(), []
    for a in atoms:
        if a not in seen:
            seen.add(a)
            out.append(a)
    return View(tuple(out))


# -- clauses -> steps ------------------------------------------------------------------

def _count_of(np: dict) -> int | None:
    n = np.get("ord") or np.get("num")
    return n if n and n > 0 else None


class _Builder:
    """Turns the clause frames of one sentence into readings."""

    def __init__(self, model: SentenceModel, context: dict | None = None):
        self.model = model
        #: "referent": the last object, path or place mentioned (this or an earlier
        #: sentence), what "it" / "there" / "that" stand for
        self.context = context if context is not None else {}
        self.turn_only_first = False   # set when reading 1 only turns, reading 2 travels
        self.alternatives: list[tuple[int, list[Step]]] = []  # (insert position, alt steps)

    def drop(self, what: str) -> None:
        if what and what not in self.model.dropped:
            self.model.dropped.append(what)

    def build(self, frames: list[dict]) -> list[Reading]:
        steps: list[Step] = []
        pending_pre: list[dict] = []
        alt: list[Step] | None = None
        for i, f in enumerate(frames):
            for d in f.get("dropped", []):
                self.drop(d)
            has_action = f["verb"] is not None or f["dirs"] or f["decl"] or f["pos"] is not None or f["end"]
            if not has_action and f["args"] and all(a["prep"] in _PRE for a in f["args"]) and not f["be"]:
                pending_pre.extend(f["args"])
                self.remember(f)
                continue
            self.resolve_references(f)
            new, variant = self.clause(f, pending_pre, frames[i + 1:] if i + 1 < len(frames) else [])
            self.remember(f)
            pending_pre = []
            if variant is not None and alt is None:
                alt = steps + variant
                self.model.turn_only_first = self.turn_only_first
            elif alt is not None:
                alt = alt + new
            self.turn_only_first = False
            steps += new
        if pending_pre and not steps:
            steps = self.fragment_goal(pending_pre)
            pending_pre = [] if steps else pending_pre
        for a in pending_pre:
            self.drop(a["np"].get("words", ""))
        readings = [Reading(0, steps)] if steps else []
        if alt and steps and alt != steps:
            readings.append(Reading(1, alt))
        return readings[:MAX_READINGS]

    def remember(self, f: dict) -> None:
        """Keep the clause's last object, path or place as the referent of a later
        "it" / "there" (also from clauses that gave no step: "an alley to your left.")."""
        for a in f["args"]:
            np = a["np"]
            if np.get("kind") == "np" and not np.get("neg") and np["headcat"] in _REFERABLE \
                    and not (np["headcat"] == "PLACE" and np["head"] in ("wall", "end", "place")):
                self.context["referent"] = np

    def resolve_references(self, f: dict) -> None:
        """Replace a pronoun argument by (a copy of) the referent: "face the chair. move
        to it" travels until the chair; "an alley to your left. take it." turns left and
        travels; "go there" travels to the last place or object mentioned."""
        ref = self.context.get("referent")
        if f["verb"] is None:
            return  # "until they intersect", "it is on your left": a subject, not a goal
        if ref is None:
            # nothing to refer to: "take it" is as if it were not said
            f["args"] = [a for a in f["args"] if not (a["np"].get("kind") == "pron" and a["prep"] is None)]
            return
        for a in f["args"]:
            if a["np"].get("kind") != "pron" or ref is None:
                continue
            if a["prep"] not in (None, "to", "into", "onto", "toward", "along", "on"):
                continue  # "until it ends", "where there is ...": the subject of a condition
            np = dict(ref, words=a["np"]["words"])
            np["with"] = list(ref.get("with", []))
            if a["prep"] is None and f["verb"] == "go":
                a["prep"] = "to"      # "go there"
            if a["prep"] is None and np["headcat"] == "OBJ":
                a["prep"] = "to"      # "take it" of an object: go to it
            where = np.get("where")
            if where in ("left", "right") and np["headcat"] in ("PATH", "FLOOR", "FLOORN") \
                    and not any(d["dir"] in ("left", "right", "around") for d in f["dirs"]):
                # the path was on one side: taking it is a turn that way first
                f["dirs"].append({"kind": "dirp", "dir": where, "ord": None, "num": None, "words": np["words"]})
                np["where"] = None
            a["np"] = np

    # one clause -> steps (and maybe an alternative list for the whole clause)
    def clause(self, f: dict, pre_args: list[dict], rest: list[dict]):
        verb = f["verb"]
        args = list(pre_args) + f["args"]
        steps: list[Step] = []
        variant = None
        # "with your back to the wall", "place your back against the wall"
        back = [a for a in args if a["prep"] == "backto"]
        args = [a for a in args if a["prep"] != "backto"]
        for a in back:
            v = view_of(a["np"], "back")
            np = a["np"]
            if np.get("kind") == "np" and np["objs"]:
                steps.append(Step("turn", {"away": View(tuple(("sees", f"obj({o})", "ahead") for o in np["objs"]))}))
            elif v is not None:
                steps.append(Step("turn", {"until": v}))
            elif np.get("kind") == "np" and np["headcat"] == "PLACE" and np["head"] in _BACK_TO_PLACE:
                # "place your back against the T intersection": its wall is behind
                steps.append(Step("turn", {"until": View(_BACK_TO_PLACE[np["head"]])}))
            else:
                self.drop(np.get("words", ""))
        all_args = list(args)
        pre = self.view_from(args, _PRE, "pre")
        args = [a for a in args if a["prep"] not in _PRE]
        dirs = [d for d in f["dirs"]]
        turn_dirs = [d for d in dirs if d["dir"] in ("left", "right", "around")]
        if verb is None and f["be"] and any(d.get("side") for d in turn_dirs) and f["args"]:
            # "to your left is gray floor", "to your left and right should be blue carpet":
            # a description of the side paths here, not a turn
            sides = list(dict.fromkeys(d["dir"] for d in turn_dirs if d["dir"] in ("left", "right")))
            placed = []
            for a in args:
                np = a["np"]
                if np.get("kind") == "np" and np.get("where") is None and a["prep"] is None:
                    placed += [{"prep": None, "np": dict(np, where=w)} for w in sides]
                else:
                    placed.append(a)
            v = self.verify_view(placed, dict(f, dirs=[]))
            if v is not None:
                steps.append(Step("verify", {"expect": v}))
            else:
                self.drop(f["words"])
            return steps, None
        if verb == "search" and not turn_dirs:
            # "at the corner, look for the lamp": the phrase before the verb is where to
            # start; every phrase of the clause itself describes the place looked for
            return self.find_command(f, f["args"], self.view_from(pre_args, _PRE, "pre")), None
        goal = self.described_goal(f, all_args)
        if goal is not None:
            return steps + goal, None
        if verb is None and (turn_dirs and not f["be"]):
            verb = "take"
        if verb is None and self.fragment_travel(f, args):
            verb = "go"   # "grassy hall to blue hall", "down the red hall till you hit ..."
        if f["decl"] or f["pos"] is not None or verb == "stop":
            if verb == "stop" and pre is not None and not f["be"]:
                # "stop at the chair": travel until the chair, then declare
                args = args + [{"prep": "until", "np": a["np"]} for a in list(pre_args) + f["args"] if a["prep"] in _PRE]
                pre = None
            travel = self.travel(f, args, dirs) if (verb == "stop" and self.has_goal(args)) or (verb in ("go", "follow") and args) else None
            subject = self.place_ahead(args) if verb is None and travel is None else None
            if subject is not None:
                # "the next intersection is position 7", "the end of this hall is 5", "one
                # intersection past the lamp is 7": the place named lies ahead: go there
                np = subject["np"]
                as_goal = [{"prep": None if np["headcat"] == "UNIT" else "to", "np": np}]
                at_args = [a for a in all_args if a["prep"] == "at"]
                if pre is not None and at_args and len(at_args) == len([a for a in all_args if a["prep"] in _PRE]):
                    # "the first intersection at the black": the place is described, not a start
                    as_goal += [{"prep": "to", "np": a["np"]} for a in at_args]
                    pre = None
                travel = self.travel(f, as_goal + [a for a in args if a is not subject and a["prep"] == "past"], [])
                n = _count_of(np)
                if n and "until" in travel.args and np["headcat"] != "UNIT":
                    travel.args["count"] = n
                for extra in self.split_past(travel):
                    steps.append(extra)
                args = [a for a in args if a is not subject and a["prep"] != "past"]
            if travel is not None:
                if pre is not None:
                    travel.args["pre"] = pre
                    pre = None
                steps.append(travel)
            d = Step("declare")
            if f["pos"] is not None:
                d.args["goal"] = f["pos"]
            if pre is not None:
                d.args["pre"] = pre
            elif travel is None and args and not f["you"]:
                v = self.view_from(args, {None, "at", "on", "in", "to"}, "pre")
                if v is not None:
                    d.args["pre"] = v
            steps.append(d)
            return steps, None
        # "there is a bench two segments farther down the hall", "the lamp will be ahead":
        # a clause with "is/will be" and no verb describes a view, even with a distance
        # or "farther" in it; only a turn direction makes it an action ("then left")
        seen = any(a["np"].get("kind") == "np" and a["np"]["headcat"] != "UNIT" for a in args)
        descriptive = verb is None and not f["times"] and not f["end"] and \
            (not dirs or (f["be"] and not turn_dirs and seen))
        if verb in ("see",) or descriptive or (verb == "reach" and f["be"]):
            v = self.verify_view(all_args, f)
            if v is not None:
                steps.append(Step("verify", {"expect": v}))
            else:
                self.drop(f["words"])
            return steps, None
        if verb == "face" or (verb == "turn" and not turn_dirs):
            target = self.view_from(args, {None, "to", "toward", "so", "facing", "into", "onto", "along", "on"}, "face")
            if verb == "turn" and target is None:
                if any(d["dir"] == "back" for d in dirs):
                    steps.append(Step("turn", {"direction": "around"}))
                elif rest and rest[0]["verb"] in ("go", "follow", "take"):
                    pass  # "turn and walk down the brick": the travel's path settles the turn
                elif not steps:   # "turn so that your back is to the wall" gave its step
                    self.drop(f["words"])
                return steps, None
            away = self.away_view(args)
            if target is None and away is not None and any(
                    a["prep"] == "away" and a["np"].get("kind") == "np" and a["np"]["headcat"] == "PLACE"
                    and a["np"]["head"] in _BACK_TO_PLACE for a in args):
                # "face away from the dead end": the way out, the end's wall behind
                target = View((("sees", "path", "front"), ("sees", "wall", "back")))
                away = None if not any(at[1].startswith(("obj(", "floor(")) for at in away.atoms) else away
            if target is None and away is None:
                self.drop(f["words"])
                return steps, None
            s = Step("turn", {"until": target} if target is not None else {})
            if away is not None:
                s.args["away"] = away
            if turn_dirs:
                s.args = {"direction": turn_dirs[0]["dir"], "post": target}
            if pre is not None:
                s.args["pre"] = pre
            steps.append(s)
            return steps, None
        if verb == "turn":
            d = turn_dirs[0]
            s = Step("turn", {"direction": d["dir"]})
            if pre is not None:
                s.args["pre"] = pre
                n = self.pre_count(pre_args + f["args"])
                if n:
                    s.args["count"] = n
            post = self.view_from(args, {"to", "toward", "so", "facing", "into", "onto"}, "post")
            if post is not None:
                s.args["post"] = post
            steps.append(s)
            travel_args = [a for a in args if a["prep"] in ("into", "onto", "along", "down", "on")]
            if post is not None and travel_args:
                path = self.view_from(travel_args, {"into", "onto", "along", "on"}, "path")
                if path is not None:
                    variant = [Step("turn", {k: v for k, v in s.args.items() if k != "post"}),
                               Step("travel", {"path": path})]
            for extra in turn_dirs[1:]:
                steps.append(Step("turn", {"direction": extra["dir"]}))
            return steps, variant
        if verb == "take" and turn_dirs:
            d = turn_dirs[0]
            n = d.get("ord") or d.get("num")
            if n and n > 0:
                steps.append(Step("travel", {"count": n, "until": View((("sees", "path", d["dir"]),))}))
                if pre is not None:
                    steps[-1].args["pre"] = pre
                    pre = None
            s = Step("turn", {"direction": d["dir"]})
            if pre is not None:
                s.args["pre"] = pre
            steps.append(s)
            travel = self.travel(f, args, [x for x in dirs if x is not d]) if args or f["times"] or f["end"] else None
            if travel is not None:
                steps.append(travel)
                turn_only = self.turn_onto(s, travel, args)
                if turn_only is not None:
                    self.turn_only_first = TOWARD_TURN_ONLY_FIRST
                    return (steps[:-2] + turn_only, steps) if TOWARD_TURN_ONLY_FIRST else (steps, steps[:-2] + turn_only)
            elif not n:
                variant = steps[:-1] + [Step("turn", dict(s.args)), Step("travel", {})]
            return steps, variant
        if verb == "place" and not args and not dirs:
            if not steps:
                self.drop(f["words"])
            return steps, None
        if verb in ("go", "follow", "take", "reach", "place") or verb is None:
            if verb is None and not args and not f["times"] and not dirs and not f["end"]:
                self.drop(f["words"])
                return steps, None
            if turn_dirs:
                # "go left onto the red brick": turn that way, then travel
                s = Step("turn", {"direction": turn_dirs[0]["dir"]})
                if pre is not None:
                    s.args["pre"] = pre
                    pre = None
                steps.append(s)
            travel = self.travel(f, args, dirs)
            if pre is not None:
                travel.args["pre"] = pre
            steps += self.split_past(travel)
            steps.append(travel)
            if turn_dirs and len(steps) >= 2 and steps[-2].kind == "turn":
                turn_only = self.turn_onto(steps[-2], travel, args)
                if turn_only is not None:
                    self.turn_only_first = TOWARD_TURN_ONLY_FIRST
                    return (steps[:-2] + turn_only, steps) if TOWARD_TURN_ONLY_FIRST else (steps, steps[:-2] + turn_only)
            if not turn_dirs and "toward" in travel.args \
                    and not any(k in travel.args for k in ("count", "past", "direction")) \
                    and ("until" not in travel.args or getattr(travel, "toward_goal", False)):
                # "take the black path towards the brick intersection", "go towards the
                # coat rack": often only the orientation, the distance comes next
                atoms = travel.args["path"].atoms if "path" in travel.args else ()
                face = Step("turn", {"until": View(tuple(dict.fromkeys(atoms + travel.args["toward"].atoms)))})
                if pre is not None:
                    face.args["pre"] = pre
                if TOWARD_TURN_ONLY_FIRST:
                    self.turn_only_first = True
                    return [face], steps
                return steps, [face]
            return steps, None
        self.drop(f["words"])
        return steps, None

    # -- goals described, not routed (asp/find_goal.lp) ---------------------------
    def find_view(self, args: list[dict]) -> View | None:
        """What a place looked for looks like: the objects there, the floors and
        pictures of its paths, its kind ("the corner of the yellow and the grass
        floors"); a direction or a count belongs to a route, not to a place."""
        return self.view_from([a for a in args if a["np"].get("kind") == "np"
                               and not (a["np"]["headcat"] == "PLACE" and a["np"]["head"] == "wall")],
                              _LOCATIVE, "find")   # "fish on the walls": the walls are no place

    def find_command(self, f: dict, args: list[dict], pre: View | None) -> list[Step]:
        """"find the hall with fish on the walls", "look for the grassy hall": walk to
        where the description holds (or stay where it already does)."""
        v = self.find_view(args)
        if v is None:
            self.drop(f["words"])
            return []
        s = Step("find", {"until": v})
        if pre is not None:
            s.args["pre"] = pre
        return [s]

    def described_goal(self, f: dict, args: list[dict]) -> list[Step] | None:
        """"it is at the corner of the yellow and the grass floors", "it's where the
        grassy hall meets a hall with a lamp", "position 1 has a bench": where the goal
        is, said instead of a route: a described find (searched for when nothing
        moves after it), and the goal declared there.  Only the goal ("it" opening
        the sentence, or a named position) is the subject; "you are at ..." is a check."""
        if f["verb"] not in (None, "reach") or f["you"] or any(d["dir"] in ("left", "right", "around") for d in f["dirs"]):
            return None
        tokens = self.model.tokens
        # "it" itself ("there is a bench ..." describes a view, not the goal)
        it_first = bool(tokens) and tokens[0].cat == "PRON" and tokens[0].word == "it"
        position = f["decl"] or f["pos"] is not None
        if not it_first and not (position and any(a["prep"] == "with" for a in args)):
            return None
        if position and self.place_ahead(args) is not None:
            return None   # "the next intersection is 7": a place ahead, a travel
        v = self.find_view(args)
        if v is None:
            return None
        steps = [Step("find", {"until": v, "described": True})]
        if position:
            d = Step("declare")
            if f["pos"] is not None:
                d.args["goal"] = f["pos"]
            steps.append(d)
        return steps

    def fragment_goal(self, pending: list[dict]) -> list[Step]:
        """A sentence that is only a place ("at the intersection of the blue and the
        rose floored halls."): the goal described."""
        v = self.find_view(pending)
        return [Step("find", {"until": v, "described": True})] if v is not None else []

    @staticmethod
    def turn_onto(turn: Step, travel: Step, args: list[dict]) -> list[Step] | None:
        """"take a right onto the blue path", "go left onto the red brick" with no end
        given: the reading that only turns (so that the path is in front), the distance
        coming in the next sentence; None when the travel has an end of its own.  (Also
        for "take a left down the red hall": measured, excluding "down" loses more
        single sentences than it wins.)"""
        if any(k in travel.args for k in ("until", "count", "past", "toward", "direction")) \
                or "path" not in travel.args:
            return None
        return [Step("turn", dict(turn.args) | {"post": travel.args["path"]})]

    @staticmethod
    def split_past(travel: Step) -> list[Step]:
        """"walk one alley past the chair": the count starts at the landmark, so first a
        travel to it (returned), then ``travel`` (changed in place) counts on from there."""
        # only a count of places ("one alley", "two intersections"): "two segments,
        # passing the bench" is a distance with the bench on the way
        if "past" not in travel.args or "count" not in travel.args or "until" not in travel.args:
            return []
        first = Step("travel", {k: v for k, v in travel.args.items() if k in ("path", "pre", "direction")})
        first.args["until"] = travel.args.pop("past")
        travel.args.pop("pre", None)
        travel.args.pop("direction", None)
        return [first]

    @staticmethod
    def away_view(args: list[dict]) -> View | None:
        """What should be behind after a turn: "away from the easel", and objects said
        to be at your back inside a description ("the hall with the end containing the
        easel at your back")."""
        atoms = []
        for a in args:
            np = a["np"]
            if np.get("kind") != "np":
                continue
            if a["prep"] == "away":
                v = view_of(np, "away")
                if v is not None:
                    atoms.extend(v.atoms)
                elif np["headcat"] == "PLACE" and np["head"] in _BACK_TO_PLACE:
                    atoms.append(("sees", "wall", "back"))
            for w in [np] + np.get("with", []):
                if w.get("kind") == "np" and w.get("where") == "back" and not w.get("neg"):
                    atoms.extend(("sees", f"obj({o})", "ahead") for o in w["objs"])
        return View(tuple(dict.fromkeys(atoms))) if atoms else None

    @staticmethod
    def fragment_travel(f: dict, args: list[dict]) -> bool:
        """A verb-less, be-less clause that names a path and where it goes ("yellow hall
        to blue hall", "down the grassy hall till you hit the yellow hall", "till you get
        to a grey hall" continuing the last sentence): the travel's verb is left unsaid.
        A description needs "is/should be" ("the blue hall is to your left") or names no
        goal, so it stays a verify."""
        if f["be"] or f["decl"] or f["pos"] is not None or f.get("bare_num") is not None:
            return False
        nps = [a for a in args if a["np"].get("kind") == "np"]
        if not nps or not any(a["prep"] in _UNTIL | {"along"} for a in nps):
            return False
        for a in nps:
            np = a["np"]
            if a["prep"] not in (None, "along", "on", "until", "to", "into", "onto", "toward", "past"):
                return False
            if a["prep"] is None and (np["headcat"] not in ("PATH", "FLOOR", "FLOORN")
                                      or np["objs"] or np.get("where")):
                return False   # "the chair to the left of the hall": a description
        return True

    @staticmethod
    def place_ahead(args: list[dict]) -> dict | None:
        """The subject of "X is position N" when X names a place further on: counted or
        ordered ("the next intersection", "one section down") or the hall's end."""
        for a in args:
            np = a["np"]
            if a["prep"] is not None or np.get("kind") != "np":
                continue
            if np["headcat"] == "PLACE" and np["head"] == "end":
                return a
            if np["headcat"] in ("PLACE", "UNIT") and np["head"] not in ("wall", "place") \
                    and (np.get("ord") or np.get("num")) and (np.get("ord") or 0) >= 0:
                return a
            return None
        return None

    def has_goal(self, args: list[dict]) -> bool:
        return any(a["prep"] in _UNTIL | {"at"} for a in args)

    def pre_count(self, args: list[dict]) -> int | None:
        for a in args:
            if a["prep"] in _PRE and a["np"].get("kind") == "np":
                n = a["np"].get("ord")
                if n and n > 1:
                    return n
        return None

    def view_from(self, args: list[dict], preps: set, role: str) -> View | None:
        atoms = []
        for a in args:
            if a["prep"] in preps:
                v = view_of(a["np"], role)
                if v is not None:
                    atoms.extend(v.atoms)
                elif a["np"].get("kind") == "np":
                    self.drop(a["np"]["words"]) if a["np"]["headcat"] not in ("PATH", "UNIT") else None
        return View(tuple(dict.fromkeys(atoms))) if atoms else None

    def verify_view(self, args: list[dict], f: dict) -> View | None:
        atoms = []
        def is_np(a):
            return a["np"].get("kind") == "np"
        # "two segments farther down the hall", "straight ahead", "at the end of the hall":
        # the thing described is down the corridor, not here
        far = any(is_np(a) and a["np"]["headcat"] == "UNIT" for a in args) \
            or any(d["dir"] == "forward" for d in f["dirs"]) \
            or any(a["prep"] == "along" and is_np(a) and a["np"]["headcat"] == "PATH" for a in args) \
            or any(is_np(a) and a["np"].get("where") == "front" for a in args)
        at_end = [a for a in args if a["prep"] in _PRE and is_np(a) and a["np"]["head"] == "end"
                  and a["np"]["headcat"] == "PLACE"]
        off = any(a["np"].get("where") in ("left", "right", "back", "side") for a in args)
        # "one block away from an easel", "one intersection past the lamp": the object is
        # elsewhere, a check here would mislead
        off = off or any(a["prep"] in ("past", "after", "before", "away", "from") or
                         (is_np(a) and a["np"].get("ord"))
                         for a in args)
        for a in args:
            if off and is_np(a) and a["np"]["objs"]:
                continue  # "the bench ... should be to your left": an object off to the side is not a Where
            if is_np(a) and a["np"]["headcat"] == "UNIT":
                continue
            if (far or at_end) and is_np(a):
                if a in at_end:
                    continue  # "at the end of the hall there is a chair": seen ahead, from afar
                v = view_of(a["np"], "far" if far else "toward")
                if v is not None:
                    atoms.extend(v.atoms)
                continue
            # "you should see an easel": seen down the corridor; "there is an easel here": here
            role = "face" if a["prep"] == "facing" else "see" if f["verb"] == "see" else "verify"
            v = view_of(a["np"], role)
            if v is not None:
                atoms.extend(v.atoms)
        return View(tuple(dict.fromkeys(atoms))) if atoms else None

    def travel(self, f: dict, args: list[dict], dirs: list[dict]) -> Step:
        s = Step("travel")
        if any(d["dir"] == "back" for d in dirs):
            s.args["direction"] = "back"
        distance = f["times"]
        until_atoms, count = [], None
        toward_goal = []   # until atoms that come only from "towards the X intersection"
        for a in args:
            np, prep = a["np"], a["prep"]
            if np.get("kind") != "np":
                continue
            if np["headcat"] == "UNIT" and prep in (None, "for", "along"):
                distance = _count_of(np) or 1
                continue
            if prep is None and np["headcat"] == "PATH" and (np.get("num") or np.get("ord")) and not np["floors"]:
                # "move two alleys": the N-th side path
                count = _count_of(np)
                until_atoms.append(("sees", "path", _where(np, "side")))
                continue
            if prep in _UNTIL and np["headcat"] == "PLACE" and np["head"] == "end" and not np["floors"] \
                    and not np["objs"] and np.get("with") \
                    and all(w.get("kind") == "np" and w["headcat"] in ("PATH", "FLOORN", "FLOOR") for w in np["with"]):
                # "to the end of the blue hall": the hall named is the one travelled, to its end
                hall = dict(np["with"][0], where=None)
                hall["with"] = list(np["with"][1:])
                v = view_of(hall, "path")
                if v is not None and "path" not in s.args:
                    s.args["path"] = v
                until_atoms.append(("sees", "end", "here"))
                continue
            if prep in _UNTIL or (prep is None and f["verb"] == "reach"):
                if np["headcat"] == "PATH" and not np["floors"] and not np["pics"] and not np.get("with") \
                        and not np.get("ord") and np.get("where") is None:
                    if prep in ("into", "onto"):
                        continue
                    until_atoms.append(("sees", "end", "here"))  # "to the end of the hall" / "to the hall's end"
                    continue
                role = "path" if prep in ("onto", "into") and np["headcat"] in ("PATH", "FLOORN", "FLOOR") else "until"
                v = view_of(np, role)
                if v is None:
                    self.drop(np["words"])
                    continue
                if role == "path":
                    s.args["path"] = v
                    continue
                until_atoms.extend(v.atoms)
                n = np.get("ord")
                if n and n > 0:
                    count = n
            elif prep in ("along", "on", None, "from"):
                v = view_of(np, "path")
                if v is not None and prep != "from":
                    s.args["path"] = v
                elif v is None and np["headcat"] not in ("PATH",):
                    self.drop(np["words"])
            elif prep == "past":
                v = view_of(np, "past")
                if v is not None:
                    s.args["past"] = v
            elif prep in ("toward",):
                v = view_of(np, "toward")
                if v is not None:
                    s.args["toward"] = v
                if np["headcat"] == "PLACE" and np["head"] in ("intersection", "corner", "tee") \
                        and (np["floors"] or np.get("with")) and f["verb"] in ("take", "follow", "go"):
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
                self.drop(f"{prep} {np['words']}")
        if f["end"] and not until_atoms:
            until_atoms.append(("sees", "end", "here"))
        if any(a["prep"] is not None and a["np"].get("kind") == "pron" and a["prep"] in _UNTIL for a in args) and not until_atoms:
            pass  # "move to it": the referent is not resolved; the planner decides the distance
        view = View(tuple(dict.fromkeys(until_atoms))) if until_atoms else None
        #: the travel's end is only the place it goes towards: a turn-only reading remains
        s.toward_goal = bool(toward_goal) and len(toward_goal) == len(until_atoms)
        if distance and not count:
            s.args["count"] = distance
            if view is not None:
                s.args["post"] = view   # "one segment to the intersection": a distance, then a check
        elif view is not None:
            s.args["until"] = view
            if count:
                s.args["count"] = count
        return s


# -- the whole text ----------------------------------------------------------------------

class ParseResult:
    def __init__(self, sentences: list[SentenceModel], warnings: list[str]):
        self.sentences = sentences
        self.warnings = warnings

    def facts(self) -> str:
        lines = []
        for sm in self.sentences:
            S = sm.index
            lines.append(f"sentence({S}).")
            for r, reading in enumerate(sm.readings, 1):
                lines.append(f"reading({S},{r},{reading.cost}).")
                j = 0
                for i, step in enumerate(reading.steps, 1):
                    K = f"s({S},{r},{i})"
                    lines.append(f"step({K},{step.kind}).")
                    for key, value in step.args.items():
                        if isinstance(value, View):
                            j += 1
                            V = f"v({S},{r},{j})"
                            lines.append(f"{key}({K},{V}). view({V}).")
                            for pol, what, where in value.atoms:
                                lines.append(f"{pol}({V},{what},{where}).")
                        elif value is True:
                            lines.append(f"{key}({K}).")       # a flag: described(K)
                        else:
                            lines.append(f"{key}({K},{value}).")
        return "\n".join(lines) + ("\n" if lines else "")


def _prefer_travel_unless_next_travels(sm: SentenceModel, nxt: SentenceModel) -> None:
    """"take the black path towards the brick intersection. this will be position 3": an
    open-ended turn-or-travel sentence travels when the next sentence does not (the
    look-ahead for a travel's termination); followed by a travel ("... follow it to the
    end") or by nothing, turning only stays preferred."""
    if not getattr(sm, "turn_only_first", False) or len(sm.readings) < 2:
        return
    first = nxt.readings[0].steps[0] if nxt.readings and nxt.readings[0].steps else None
    if first is None or first.kind != "travel":
        sm.readings[0].cost, sm.readings[1].cost = sm.readings[1].cost, sm.readings[0].cost
        sm.readings.reverse()


def model_sentence(index: int, text: str, context: dict | None = None) -> SentenceModel:
    """Model one sentence; ``context`` carries what earlier sentences mentioned (the
    referents of "it", "there") and is updated."""
    sm = SentenceModel(index, text)
    try:
        sm.tokens = tag(tokenize(text))
        sm.unknown = [t.word for t in sm.tokens if t.cat == "UNK"]
        sm.frames = build_frames(sm.tokens)
        sm.readings = _Builder(sm, context).build(sm.frames)
        if not sm.readings:
            sm.error = "no action could be modelled"
    except Exception as exc:  # a front-end bug must not stop the other sentences
        sm.readings = []
        sm.error = f"internal error: {type(exc).__name__}: {exc}"
    return sm


def parse_text(text) -> ParseResult:
    try:
        pieces = split_sentences(text if isinstance(text, str) else str(text))
    except Exception as exc:
        return ParseResult([], [f"text could not be split: {type(exc).__name__}"])
    sentences, warnings = [], []
    context: dict = {}
    for n, piece in enumerate(pieces, 1):
        sm = model_sentence(n, piece, context)
        if sentences:
            _prefer_travel_unless_next_travels(sentences[-1], sm)
        sentences.append(sm)
        if sm.error:
            warnings.append(f"sentence {n} skipped ({sm.error}): {piece[:80]!r}")
        for d in sm.dropped:
            warnings.append(f"sentence {n}: dropped unmodelled constituent {d!r}")
        for u in sm.unknown:
            warnings.append(f"sentence {n}: unknown word {u!r}")
    return ParseResult(sentences, warnings)
