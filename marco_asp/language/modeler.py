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

from dataclasses import dataclass, field, replace

from ..solving import facts as F
from ..solving.facts import Between, Floor, Obj, Pic, Thing, What
from .frames import Arg, ClauseFrame, DirPhrase, Phrase, build_frames
from .lexicon import tag
from .text import split_sentences, tokenize

_PRE = {"at", "when", "after"}
_UNTIL = {"until", "to", "into", "onto", "before"}
#: the phrases that say where a place is or what it has ("at the corner", "in the
#: pink area", "where the halls meet", "with an easel", "between the sofa and the lamp")
_LOCATIVE = {None, "at", "on", "when", "with", "between", "near", "to"}
#: noun phrases that "it" / "there" can refer back to
_REFERABLE = {"OBJ", "PATH", "FLOOR", "FLOORN", "PLACE", "PIC", "PICN"}
#: "your back against the T / the dead end / the end of the hall": what that puts behind
_BACK_TO_PLACE = {"tee": (("sees", Thing("wall"), "back"), ("sees", Thing("path"), "left"), ("sees", Thing("path"), "right")),
                  "deadend": (("sees", Thing("wall"), "back"), ("sees", Thing("path"), "front")),
                  "end": (("sees", Thing("wall"), "back"),),
                  "wall": (("sees", Thing("wall"), "back"),)}
_STRUCT_AT_HERE = {"intersection": "intersection", "corner": "corner", "deadend": "deadend",
                   "tee": "tee", "end": "end", "middle": "middle"}
#: the roles in which an object said to one side or behind is looked for there (what
#: ends a travel or a turn, or where a step starts); a description in passing is not
_ASIDE_ROLES = {"until", "pre", "face", "post"}
#: where a hall's length ("the longer end", "a short alley") is judged, by role: the way
#: faced, unless the phrase names a side (asp/shapes.lp)
_SIZE_WHERE = {"back": "back", "until": "side", "pre": "side", "verify": "any", "see": "any"}


@dataclass(frozen=True)
class View:
    """A conjunction of (polarity, what, where) atoms: ("sees", Floor("brick"), "right");
    polarity is "sees" or "unsees", what a :class:`marco_asp.solving.facts.What`, where one of
    :data:`marco_asp.solving.facts.WHERES`."""

    atoms: tuple

    def __post_init__(self):
        for atom in self.atoms:
            if not isinstance(atom[1], What):
                raise TypeError(f"a view's What is a marco_asp.solving.facts.What (Thing, Obj, Floor, ...),"
                                f" not {atom[1]!r}")

    def describe(self) -> str:
        parts = []
        for pol, what, where in self.atoms:
            w = {Obj: lambda: what.o, Floor: lambda: f"floor {what.f}", Pic: lambda: f"picture {what.w}",
                 Thing: lambda: what.thing, Between: lambda: str(what)}[type(what)]()
            parts.append(("not " if pol == "unsees" else "") + f"{w} {'at ' if where in ('here',) else 'on ' if where in ('left', 'right', 'side', 'back') else ''}{where}")
        return "[" + ", ".join(parts) + "]"


@dataclass
class Step:
    kind: str                       # turn | travel | verify | declare | find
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
                nth = f" (the {_ordinal(count)} place where it holds)" \
                    if count is not None and key == counted else ""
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

def _where(np: Phrase, default: str) -> str:
    return {"front": "front", "left": "left", "right": "right", "side": "side", "back": "back"}.get(np.where, default)


def view_of(np: Phrase | None, role: str) -> View | None:
    """The view that noun phrase ``np`` describes in ``role`` (path, until, pre, past,
    toward, away, face, verify, post, back)."""
    if np is None or np.kind != "np":
        return None
    atoms = []
    parts = [np] + [w for w in np.attached if w.kind == "np"]
    if np.headcat in ("PICN", "FLOORN") and np.where:
        # "the pics of towers are to your back": the pictures named in the of-phrase
        # are where the head noun is said to be
        parts = [np] + [replace(w, where=np.where) if w is not np and not w.where else w
                        for w in parts[1:]]
    floors = [f for p in parts for f in p.floors]
    several_floors = len(set(floors)) > 1
    for p in parts:
        head, headcat = p.head, p.headcat
        if p.neg:
            if p is not np and p.floors and role in ("face", "path"):
                # "face the fish hall with no pink floors": not that floor down the hall
                atoms += [("unsees", Floor(fl), "front") for fl in p.floors]
            continue  # "no furniture", "empty": not modelled (a wrong guess misleads)
        if role == "verify" and p.objs and any(q.where in ("left", "right", "back", "side") for q in parts):
            continue  # "the bench ... should be to your left": an object off to the side is not a Where
        aside = p.where in ("left", "right", "back", "side")
        if p.objs and aside and (role not in _ASIDE_ROLES or (p.where == "back" and role in ("face", "post"))):
            # "the hatrack behind you" said in passing is not checked; behind after a
            # turn is the turn's away view (away_view)
            continue
        for o in p.objs:
            # away from an object: it is behind, down the corridor (not where one stands)
            where = {"toward": "ahead", "face": "ahead", "away": "front", "see": "ahead",
                     "far": "front"}.get(role, "here")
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
            atoms.append(("sees", Thing(p.size), _where(p, _SIZE_WHERE.get(role, "front"))))
        if headcat == "PATH" and "deadend" in p.kinds:
            # "a dead end branch to the left": the side hall ends in a dead end
            atoms.append(("sees", Thing("deadend"), _where(p, "front" if role in ("path", "face", "post") else "side")))
        if role == "path" and headcat not in ("PATH", "FLOORN", "FLOOR", "PIC", "PICN"):
            continue  # only a corridor's floor or pictures describe a path to follow
        if role in ("toward", "away", "far") and headcat == "PLACE":
            pass  # "towards the brick intersection": only its floors are seen from afar
        elif role in ("back", "face") and headcat == "PLACE" and head in _STRUCT_AT_HERE:
            pass  # "the wall of the T", "facing the end of the hall": seen behind or far off, not here
        elif headcat == "PLACE" and head in _STRUCT_AT_HERE:
            # "the intersection", or seen down a side corridor: "a dead end to your left";
            # a kind of place said of another ("an intersection with a dead end") is one
            # of its side halls
            side = p.where if p.where in ("left", "right", "back", "side") else \
                "side" if p is not np and np.headcat == "PLACE" and np.head in _STRUCT_AT_HERE \
                and p.head != np.head else "here"
            atoms.append(("sees", Thing(_STRUCT_AT_HERE[head]), side))
        elif headcat == "PLACE" and head == "wall" and role != "back" \
                and any(q.pics or q.headcat == "PICN" for q in parts):
            pass  # "face the walls with the tower pictures": the corridor they line
        elif headcat == "PLACE" and head == "wall":
            default = {"back": "back", "face": "front", "post": "front"}.get(role, "front")
            atoms.append(("sees", Thing("wall"), _where(p, default)))
            for extra in p.also:
                atoms.append(("sees", Thing("wall"), extra))
        floor_default = {"path": "front", "face": "front", "post": "front", "until": "side",
                         "pre": "side", "past": "side", "toward": "ahead", "away": "ahead",
                         "verify": "any", "see": "any", "back": "back", "far": "ahead"}.get(role, "any")
        if several_floors and role in ("until", "pre", "verify", "see", "past"):
            floor_default = "any"
        # a hall looked for is found when the follower faces down it ("look for the
        # blue hall"); a place looked for has its floors on any side ("the corner of the
        # yellow and the grass floors")
        looked_down = role == "find" and np.headcat in ("PATH", "FLOOR", "FLOORN") and not several_floors
        if looked_down:
            floor_default = "front"
        for fl in p.floors:
            atoms.append(("sees", Floor(fl), _where(p, floor_default)))
        # the pictures of a hall faced line it somewhere down the corridor ("face the
        # hall with the towers"); pictures faced themselves ("face the butterflies") or
        # the nearest ("the immediate tower pictures") are in front; a path followed
        # has them on its first segment
        pic_default = "front" if role in ("path", "post") or looked_down \
            or (role == "face" and (p.ord == 1 or np.ord == 1 or np.headcat in ("PIC", "PICN"))) \
            else "any" if role == "find" else "ahead"
        for pic in p.pics:
            atoms.append(("sees", Pic(pic), _where(p, pic_default)))
        if headcat == "PATH" and not p.floors and not p.pics and p is np and role in ("until", "pre", "verify", "see") \
                and (p.ord or p.num or p.where in ("left", "right", "side")):
            atoms.append(("sees", Thing("path"), _where(p, "side")))
    return _view(atoms)


def between_view(np: Phrase) -> View | None:
    """"between the bench and the lamp", "between two intersections": one each way along
    the hall from here (asp/shapes.lp); None unless two objects or kinds of place are
    named."""
    if np.kind != "np":
        return None
    terms = []
    for p in [np] + [w for w in np.attached if w.kind == "np"]:
        if p.objs:
            terms.append(Obj(p.objs[0]))
        elif p.headcat == "PLACE" and p.head in _STRUCT_AT_HERE:
            terms += [Thing(_STRUCT_AT_HERE[p.head])] * (2 if p.num == 2 else 1)
    if len(terms) < 2:
        return None
    return View((("sees", Between(terms[0], terms[1]), "here"),))


def arg_view(a: Arg, role: str) -> View | None:
    """The view of one argument: its phrase in ``role``, or the two things it lies
    between."""
    return between_view(a.np) if a.prep == "between" else view_of(a.np, role)


def _view(atoms) -> View | None:
    """The view of ``atoms`` (repeats dropped, order kept), None when there are none."""
    return View(tuple(dict.fromkeys(atoms))) if atoms else None


# -- clauses -> steps ------------------------------------------------------------------

def _count_of(np: Phrase) -> int | None:
    n = np.ord or np.num
    return n if n and n > 0 else None


def _is_np(a: Arg) -> bool:
    return a.np.kind == "np"


#: which handler models a clause, by its (said or implied) verb.  "find", "locate",
#: "look for" are words of ``search`` in the lexicon: a find step (asp/find_goal.lp)
#: walks to where the place described is.
_VERB_CLASS = {"turn": "turn", "face": "turn", "go": "travel", "follow": "travel",
               "take": "travel", "reach": "travel", "place": "travel", None: "travel",
               "see": "verify", "stop": "declare", "search": "find"}


@dataclass
class _Clause:
    """One clause being modelled: its frame and what the builder prepared from it."""

    frame: ClauseFrame
    verb: str | None
    pre_args: list            # arguments of a verb-less clause before ("at the chair, ...")
    rest: list                # the clause frames after this one in the sentence
    args: list                # the arguments without back-to and pre-conditions
    all_args: list            # ... with the pre-conditions
    pre: View | None          # where the step begins ("at the corner, turn left")
    dirs: list                # DirPhrase
    turn_dirs: list           # the dirs that turn: left, right, around
    steps: list               # steps already made (from "with your back to the wall")


class _Builder:
    """Turns the clause frames of one sentence into readings."""

    def __init__(self, model: SentenceModel, context: dict | None = None):
        self.model = model
        #: "referent": the last object, path or place mentioned (this or an earlier
        #: sentence), what "it" / "there" / "that" stand for
        self.context = context if context is not None else {}
        self.turn_only_first = False   # set when reading 1 only turns, reading 2 travels

    def drop(self, what: str) -> None:
        if what and what not in self.model.dropped:
            self.model.dropped.append(what)

    def build(self, frames: list[ClauseFrame]) -> list[Reading]:
        steps: list[Step] = []
        pending_pre: list[Arg] = []
        alt: list[Step] | None = None
        for i, f in enumerate(frames):
            for d in f.dropped:
                self.drop(d)
            has_action = f.verb is not None or f.dirs or f.decl or f.pos is not None or f.end
            if not has_action and f.args and all(a.prep in _PRE for a in f.args) and not f.be:
                pending_pre.extend(f.args)
                self.remember(f)
                continue
            self.continue_travel(f, same_sentence=i > 0)
            self.resolve_references(f)
            new, variant = self.clause(f, pending_pre, frames[i + 1:])
            self.remember(f)
            self.remember_travel(f)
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
            self.drop(a.np.words)
        readings = [Reading(0, steps)] if steps else []
        if alt and steps and alt != steps:
            readings.append(Reading(1, alt))
        return readings

    def remember_travel(self, f: ClauseFrame) -> None:
        """Keep a travel's verb and the condition word of its goal or path ("walk to the
        sofa": go, to), for a verb-less phrase that continues it."""
        if _VERB_CLASS.get(f.verb) != "travel" or f.verb is None:
            return
        nps = [a for a in f.args if _is_np(a) and a.prep in _UNTIL | {"along", "on", None}]
        if nps:
            self.context["travel"] = (f.verb, nps[-1].prep)

    def continue_travel(self, f: ClauseFrame, same_sentence: bool) -> None:
        """Ellipsis: a verb-less phrase after "then" (or listed after a travel in the same
        sentence) that only names a place, an object or a hall continues the travel
        before: "walk to the sofa, then the lamp" walks on to the lamp; "go down the
        grey hall. then the rose hall." goes down the rose hall.  A phrase that says
        "is", "you", a side or a direction is a description or a turn, not this."""
        last = self.context.get("travel")
        if last is None or f.verb is not None or f.be or f.decl or f.you or f.pos is not None \
                or f.dirs or f.end or f.times or f.bare_num is not None or not f.args:
            return
        if not (f.after_then or same_sentence):
            return
        if not all(a.prep is None and _is_np(a) and not a.np.where and not a.np.neg
                   and a.np.headcat in ("OBJ", "PATH", "FLOOR", "FLOORN", "PLACE") for a in f.args):
            return
        f.verb, f.args[0].prep = last

    def remember(self, f: ClauseFrame) -> None:
        """Keep the clause's last object, path or place as the referent of a later
        "it" / "there" (also from clauses that gave no step: "an alley to your left.")."""
        for a in f.args:
            np = a.np
            if np.kind == "np" and not np.neg and np.headcat in _REFERABLE \
                    and not (np.headcat == "PLACE" and np.head in ("wall", "end", "place")) \
                    and not (np.headcat == "FLOORN" and not np.floors and not np.attached):
                self.context["referent"] = np

    def resolve_references(self, f: ClauseFrame) -> None:
        """Replace a pronoun argument by (a copy of) the referent: "face the chair. move
        to it" travels until the chair; "an alley to your left. take it." turns left and
        travels; "go there" travels to the last place or object mentioned."""
        ref = self.context.get("referent")
        if f.verb is None:
            return  # "until they intersect", "it is on your left": a subject, not a goal
        if ref is None:
            # nothing to refer to: "take it" is as if it were not said
            f.args = [a for a in f.args if not (a.np.kind == "pron" and a.prep is None)]
            return
        for a in f.args:
            if self.names_described_hall(a.np, ref):
                # "this hall" / "that hallway" right after a hall was described ("... to
                # the hall with pink carpet. turn left into this hall"): the hall described
                np = replace(ref, words=a.np.words, attached=list(ref.attached), this=False)
            elif a.np.kind != "pron":
                continue
            elif a.prep not in (None, "to", "into", "onto", "toward", "along", "on"):
                continue  # "until it ends", "where there is ...": the subject of a condition
            else:
                np = replace(ref, words=a.np.words, attached=list(ref.attached))
            if a.prep is None and f.verb == "go":
                a.prep = "to"      # "go there"
            if a.prep is None and np.headcat == "OBJ":
                a.prep = "to"      # "take it" of an object: go to it
            where = np.where
            if where in ("left", "right") and np.headcat in ("PATH", "FLOOR", "FLOORN") \
                    and not any(d.dir in ("left", "right", "around") for d in f.dirs):
                # the path was on one side: taking it is a turn that way first
                f.dirs.append(DirPhrase(dir=where, words=np.words))
                np.where = None
            a.np = np

    @staticmethod
    def where_that_path_opens(args: list[Arg], pre: View | None, turn_dirs: list) -> View | None:
        """"take a left onto the red brick at that intersection": the intersection meant
        is the one where the path turned onto opens on that side."""
        if pre is None or not turn_dirs or turn_dirs[0].dir not in ("left", "right") or not any(
                a.prep in _PRE and _is_np(a) and a.np.this and a.np.headcat == "PLACE"
                and not (a.np.floors or a.np.objs or a.np.attached) for a in args):
            return pre
        floors = [fl for a in args if a.prep in ("onto", "into", "on") and _is_np(a)
                  for p in [a.np] + a.np.attached if p.kind == "np" for fl in p.floors]
        side = turn_dirs[0].dir
        return _view(pre.atoms + tuple(("sees", Floor(fl), side) for fl in floors))

    @staticmethod
    def names_described_hall(np: Phrase, ref: Phrase) -> bool:
        """Whether ``np`` is a bare "this/that hall" and the referent a hall described by
        its floor or pictures (what else would "this" point at)."""
        if np.kind != "np" or not np.this or np.headcat != "PATH" or np.floors or np.pics \
                or np.objs or np.attached or np.size or np.ord or np.num:
            return False
        parts = [ref] + [w for w in ref.attached if w.kind == "np"]
        return ref.kind == "np" and ref.headcat in ("PATH", "FLOOR", "FLOORN") \
            and not ref.objs and any(p.floors or p.pics for p in parts)

    # -- one clause -> steps (and maybe an alternative list for the whole clause) -----
    def clause(self, f: ClauseFrame, pre_args: list[Arg], rest: list[ClauseFrame]):
        """The steps of clause ``f`` and, when it has a second reading, the steps of that
        reading (None otherwise).  What every clause shares is prepared here (the
        back-to turns, the pre-condition, the turning directions); then one handler per
        verb class (turn, travel, verify, declare) models the rest."""
        args = list(pre_args) + f.args
        c = _Clause(frame=f, verb=f.verb, pre_args=pre_args, rest=rest, args=[], all_args=[],
                    pre=None, dirs=list(f.dirs), turn_dirs=[], steps=[])
        # "with your back to the wall", "place your back against the wall"
        for a in args:
            if a.prep == "backto":
                self.back_to(a.np, c.steps)
        args = [a for a in args if a.prep != "backto"]
        c.all_args = list(args)
        c.pre = self.view_from(args, _PRE, "pre")
        c.turn_dirs = [d for d in c.dirs if d.dir in ("left", "right", "around")]
        c.pre = self.where_that_path_opens(args, c.pre, c.turn_dirs)
        c.args = [a for a in args if a.prep not in _PRE]
        if c.verb is None and f.be and any(d.side for d in c.turn_dirs) and f.args:
            return self.verify_sides(c)
        if _VERB_CLASS.get(c.verb) == "find" and not c.turn_dirs:
            return self.find_clause(c)
        goal = self.described_goal(c)
        if goal is not None:
            return goal
        if c.verb is None and (c.turn_dirs and not f.be):
            c.verb = "take"
        if c.verb is None and self.fragment_travel(f, c.args):
            c.verb = "go"   # "grassy hall to blue hall", "down the red hall till you hit ..."
        if f.decl or f.pos is not None or c.verb == "stop":
            return self.declare_clause(c)
        # "there is a bench two segments farther down the hall", "the lamp will be ahead":
        # a clause with "is/will be" and no verb describes a view, even with a distance
        # or "farther" in it; only a turn direction makes it an action ("then left")
        seen = any(_is_np(a) and a.np.headcat != "UNIT" for a in c.args)
        descriptive = c.verb is None and not f.times and not f.end and \
            (not c.dirs or (f.be and not c.turn_dirs and seen))
        if descriptive or (c.verb == "reach" and f.be):
            return self.verify_clause(c)
        verb_class = _VERB_CLASS.get(c.verb)
        if verb_class == "verify":
            return self.verify_clause(c)
        if verb_class == "turn":
            return self.turn_clause(c)
        if verb_class == "travel":
            if c.verb == "take" and c.turn_dirs:
                return self.take_turn_clause(c)   # "take the second left"
            return self.travel_clause(c)
        self.drop(f.words)
        return c.steps, None

    def back_to(self, np: Phrase, steps: list[Step]) -> None:
        """"with your back to the wall / the easel / the T": a turn until that is behind."""
        v = view_of(np, "back")
        if np.kind == "np" and np.objs:
            steps.append(Step("turn", {"away": View(tuple(("sees", Obj(o), "ahead") for o in np.objs))}))
        elif v is not None:
            steps.append(Step("turn", {"until": v}))
        elif np.kind == "np" and np.headcat == "PLACE" and np.head in _BACK_TO_PLACE:
            # "place your back against the T intersection": its wall is behind
            steps.append(Step("turn", {"until": View(_BACK_TO_PLACE[np.head])}))
        else:
            self.drop(np.words)

    # -- verify ----------------------------------------------------------------------
    def verify_sides(self, c: _Clause):
        """"to your left is gray floor", "to your left and right should be blue carpet":
        a description of the side paths here, not a turn."""
        sides = list(dict.fromkeys(d.dir for d in c.turn_dirs if d.dir in ("left", "right")))
        placed = []
        for a in c.args:
            np = a.np
            if np.kind == "np" and np.where is None and a.prep is None:
                placed += [Arg(None, replace(np, where=w)) for w in sides]
            else:
                placed.append(a)
        return self.verify_step(c, self.verify_view(placed, [], c.frame.verb))

    def verify_clause(self, c: _Clause):
        """"you should see a chair", "there is a bench two segments farther", "the lamp
        will be ahead": a description of the view, checked where the follower is.  The
        ways one can go ("at the end of the hall you can only go left or right") are
        those of the place named: the check is made there."""
        if c.pre is not None and any(_is_np(a) and a.np.options for a in c.args):
            v = self.verify_view([a for a in c.args if _is_np(a) and a.np.options], [], c.verb)
            c.steps.append(Step("verify", {"expect": v, "pre": c.pre}))
            return c.steps, None
        return self.verify_step(c, self.verify_view(c.all_args, c.dirs, c.verb))

    def verify_step(self, c: _Clause, v: View | None):
        if v is not None:
            c.steps.append(Step("verify", {"expect": v}))
        else:
            self.drop(c.frame.words)
        return c.steps, None

    # -- declare ---------------------------------------------------------------------
    def declare_clause(self, c: _Clause):
        """"this is position 5", "stop at the chair", "the next intersection is 7": a
        declare-goal, after the travel the clause implies."""
        f, verb, steps, args, pre = c.frame, c.verb, c.steps, c.args, c.pre
        already_there = all(_is_np(a) and a.np.this for a in list(c.pre_args) + f.args if a.prep in _PRE)
        if verb == "stop" and pre is not None and not f.be and not already_there:
            # "stop at the chair": travel until the chair, then declare
            args = args + [Arg("until", a.np) for a in list(c.pre_args) + f.args if a.prep in _PRE]
            pre = None
        travel = self.travel(f, args, c.dirs) if (verb == "stop" and self.has_goal(args)) \
            or (verb in ("go", "follow") and args) else None
        subject = self.place_ahead(args) if verb is None and travel is None else None
        if subject is not None:
            # "the next intersection is position 7", "the end of this hall is 5", "one
            # intersection past the lamp is 7": the place named lies ahead: go there
            np = subject.np
            as_goal = [Arg(None if np.headcat == "UNIT" else "to", np)]
            at_args = [a for a in c.all_args if a.prep == "at"]
            if pre is not None and at_args and len(at_args) == len([a for a in c.all_args if a.prep in _PRE]):
                # "the first intersection at the black": the place is described, not a start
                as_goal += [Arg("to", a.np) for a in at_args]
                pre = None
            travel = self.travel(f, as_goal + [a for a in args if a is not subject and a.prep == "past"], [])
            n = _count_of(np)
            if n and "until" in travel.args and np.headcat != "UNIT":
                travel.args["count"] = n
            steps += self.split_past(travel)
            args = [a for a in args if a is not subject and a.prep != "past"]
        if travel is not None:
            if pre is not None:
                travel.args["pre"] = pre
                pre = None
            steps.append(travel)
        d = Step("declare")
        if f.pos is not None:
            d.args["goal"] = f.pos
        if pre is not None:
            d.args["pre"] = pre
        elif travel is None and args and not f.you:
            v = self.view_from(args, {None, "at", "on", "in", "to", "between"}, "pre")
            if v is not None:
                d.args["pre"] = v
        steps.append(d)
        return steps, None

    # -- find: goals described, not routed (asp/find_goal.lp) ---------------------------
    def find_view(self, args: list[Arg]) -> View | None:
        """What a place looked for looks like: the objects there, the floors and
        pictures of its paths, its kind ("the corner of the yellow and the grass
        floors"); the walls that pictures are on are no place of their own."""
        return self.view_from([a for a in args if _is_np(a)
                               and not (a.np.headcat == "PLACE" and a.np.head == "wall")],
                              _LOCATIVE, "find")

    def find_clause(self, c: _Clause):
        """"find the hall with fish on the walls", "look for the grassy hall": walk to
        where the description holds (or stay where it already does).  A phrase before
        the verb ("at the corner, look for the lamp") says where to start; every phrase
        of the clause itself describes the place looked for."""
        v = self.find_view(c.frame.args)
        if v is None:
            self.drop(c.frame.words)
            return c.steps, None
        s = Step("find", {"until": v})
        pre = self.view_from(c.pre_args, _PRE, "pre")
        if pre is not None:
            s.args["pre"] = pre
        return c.steps + [s], None

    def described_goal(self, c: _Clause):
        """"it is at the corner of the yellow and the grass floors", "it's where the
        grassy hall meets a hall with a lamp", "position 1 has a bench": where the goal
        is, said instead of a route: a described find (searched for when nothing moves
        after it), and the goal declared there.  Only the goal ("it" opening the
        sentence, or a named position with what it has) is the subject: "you are at
        ...", "there is ..." are checks, "the next intersection is 7" a travel.  None
        when the clause is not such a description."""
        f = c.frame
        if c.verb not in (None, "reach") or f.you or c.turn_dirs:
            return None
        tokens = self.model.tokens
        it_first = bool(tokens) and tokens[0].cat == "PRON" and tokens[0].word == "it"
        position = f.decl or f.pos is not None
        if not it_first and not (position and any(a.prep == "with" for a in c.all_args)):
            return None
        if position and self.place_ahead(c.args) is not None:
            return None
        v = self.find_view(c.all_args)
        if v is None:
            return None
        steps = c.steps + [Step("find", {"until": v, "described": True})]
        if position:
            steps.append(Step("declare", {"goal": f.pos} if f.pos is not None else {}))
        return steps, None

    def fragment_goal(self, pending: list[Arg]) -> list[Step]:
        """A sentence that is only a place ("at the intersection of the blue and the
        rose floored halls."): the goal described."""
        v = self.find_view(pending)
        return [Step("find", {"until": v, "described": True})] if v is not None else []

    # -- turn ------------------------------------------------------------------------
    def turn_clause(self, c: _Clause):
        if c.verb == "face" or not c.turn_dirs:
            return self.face_clause(c)
        return self.turn_direction_clause(c)

    def face_clause(self, c: _Clause):
        """"face the blue hall", "turn so that the wall is behind you", "face away from
        the dead end": a turn until a view holds."""
        f, steps, args = c.frame, c.steps, c.args
        target = self.view_from(args, {None, "to", "toward", "so", "facing", "into", "onto", "along", "on"}, "face")
        if c.verb == "turn" and target is None:
            if any(d.dir == "back" for d in c.dirs):
                steps.append(Step("turn", {"direction": "around"}))
            elif c.rest and c.rest[0].verb in ("go", "follow", "take"):
                # "turn and walk to the lamp", "turn and walk down the brick": the two
                # verbs share one goal: turn to face it, then travel (the next clause)
                face = self.shared_goal(c.rest[0])
                if face is not None:
                    steps.append(Step("turn", {"until": face}))
            elif not steps:   # "turn so that your back is to the wall" gave its step
                self.drop(f.words)
            return steps, None
        away = self.away_view(args)
        if target is None and away is not None and any(
                a.prep == "away" and _is_np(a) and a.np.headcat == "PLACE"
                and a.np.head in _BACK_TO_PLACE and not a.np.size for a in args):
            # "face away from the dead end": the way out, the end's wall behind
            target = View((("sees", Thing("path"), "front"), ("sees", Thing("wall"), "back")))
            away = None if not any(isinstance(at[1], (Obj, Floor)) for at in away.atoms) else away
        if target is None and away is None:
            self.drop(f.words)
            return steps, None
        s = Step("turn", {"until": target} if target is not None else {})
        if away is not None:
            s.args["away"] = away
        if c.turn_dirs:
            # "face left to the wall": a turn by direction, the view a check after it
            s.args = {"direction": c.turn_dirs[0].dir} | ({"post": target} if target is not None else {})
        if c.pre is not None:
            s.args["pre"] = c.pre
        steps.append(s)
        return steps, None

    @staticmethod
    def shared_goal(travel: ClauseFrame) -> View | None:
        """What a bare "turn" coordinated with a travel should face: the travel's path
        ("turn and walk down the brick hall"), else its goal ("... to the lamp")."""
        path = [(a, "face") for a in travel.args
                if _is_np(a) and a.prep in ("along", "on", None, "into", "onto")]
        # a goal or a landmark on the way is seen somewhere down the corridor faced
        goal = [(a, "toward") for a in travel.args
                if _is_np(a) and a.prep in ("to", "until", "toward", "past")]
        for a, role in path + goal:
            v = view_of(a.np, role)
            if v is not None:
                return v
        return None

    def turn_direction_clause(self, c: _Clause):
        """"turn left", "at the second intersection turn right", "turn left to face the
        lamp" (a second reading also travels along what it faces: "turn left onto the
        blue hall")."""
        f, steps, args, pre = c.frame, c.steps, c.args, c.pre
        variant = None
        s = Step("turn", {"direction": c.turn_dirs[0].dir})
        if pre is not None:
            s.args["pre"] = pre
            n = self.pre_count(c.pre_args + f.args)
            if n:
                s.args["count"] = n
        post = self.view_from(args, {"to", "toward", "so", "facing", "into", "onto"}, "post")
        if post is not None:
            s.args["post"] = post
        steps.append(s)
        travel_args = [a for a in args if a.prep in ("into", "onto", "along", "down", "on")]
        if post is not None and travel_args:
            path = self.view_from(travel_args, {"into", "onto", "along", "on"}, "path")
            if path is not None:
                variant = [Step("turn", {k: v for k, v in s.args.items() if k != "post"}),
                           Step("travel", {"path": path})]
        for extra in c.turn_dirs[1:]:
            steps.append(Step("turn", {"direction": extra.dir}))
        return steps, variant

    def take_turn_clause(self, c: _Clause):
        """"take the second left", "take a right onto the blue path", "left": travel to
        the N-th side path, turn, and travel on when the clause says how far."""
        f, steps, args, pre = c.frame, c.steps, c.args, c.pre
        variant = None
        d = c.turn_dirs[0]
        n = d.ord or d.num
        if n and n > 0:
            steps.append(Step("travel", {"count": n, "until": View((("sees", Thing("path"), d.dir),))}))
            if pre is not None:
                steps[-1].args["pre"] = pre
                pre = None
        s = Step("turn", {"direction": d.dir})
        if pre is not None:
            s.args["pre"] = pre
        steps.append(s)
        travel = self.travel(f, args, [x for x in c.dirs if x is not d]) if args or f.times or f.end else None
        if travel is not None:
            steps.append(travel)
            turn_only = self.turn_onto(s, travel)
            if turn_only is not None:
                self.turn_only_first = True
                return steps[:-2] + turn_only, steps
        elif not n:
            variant = steps[:-1] + [Step("turn", dict(s.args)), Step("travel", {})]
        return steps, variant

    # -- travel ----------------------------------------------------------------------
    def travel_clause(self, c: _Clause):
        """"go down the blue hall to the lamp", "go left onto the red brick", "take the
        black path towards the brick intersection" (a first reading only faces it)."""
        f, steps, args, pre, turn_dirs = c.frame, c.steps, c.args, c.pre, c.turn_dirs
        if c.verb == "place" and not args and not c.dirs:
            if not steps:
                self.drop(f.words)
            return steps, None
        if c.verb is None and not args and not f.times and not c.dirs and not f.end:
            self.drop(f.words)
            return steps, None
        if turn_dirs:
            # "go left onto the red brick": turn that way, then travel
            s = Step("turn", {"direction": turn_dirs[0].dir})
            if pre is not None:
                s.args["pre"] = pre
                pre = None
            steps.append(s)
        travel = self.travel(f, args, c.dirs)
        if pre is not None:
            travel.args["pre"] = pre
        steps += self.split_past(travel)
        steps.append(travel)
        if turn_dirs and len(steps) >= 2 and steps[-2].kind == "turn":
            turn_only = self.turn_onto(steps[-2], travel)
            if turn_only is not None:
                self.turn_only_first = True
                return steps[:-2] + turn_only, steps
        if not turn_dirs and "toward" in travel.args \
                and not any(k in travel.args for k in ("count", "past", "direction")) \
                and ("until" not in travel.args or travel.toward_goal):
            # "take the black path towards the brick intersection", "go towards the
            # coat rack": often only the orientation, the distance comes next
            atoms = travel.args["path"].atoms if "path" in travel.args else ()
            face = Step("turn", {"until": View(tuple(dict.fromkeys(atoms + travel.args["toward"].atoms)))})
            if pre is not None:
                face.args["pre"] = pre
            self.turn_only_first = True
            return [face], steps
        return steps, None

    @staticmethod
    def turn_onto(turn: Step, travel: Step) -> list[Step] | None:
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
                elif np.headcat == "PLACE" and np.head in _BACK_TO_PLACE:
                    atoms.append(("sees", Thing("wall"), "back"))
            for w in [np] + np.attached:
                if w.kind == "np" and w.where == "back" and not w.neg:
                    atoms.extend(("sees", Obj(o), "ahead") for o in w.objs)
        return _view(atoms)

    @staticmethod
    def fragment_travel(f: ClauseFrame, args: list[Arg]) -> bool:
        """A verb-less, be-less clause that names a path and where it goes ("yellow hall
        to blue hall", "down the grassy hall till you hit the yellow hall", "till you get
        to a grey hall" continuing the last sentence): the travel's verb is left unsaid.
        A description needs "is/should be" ("the blue hall is to your left") or names no
        goal, so it stays a verify."""
        if f.be or f.decl or f.pos is not None or f.bare_num is not None:
            return False
        nps = [a for a in args if _is_np(a)]
        if not nps or not any(a.prep in _UNTIL | {"along"} for a in nps):
            return False
        for a in nps:
            np = a.np
            if a.prep not in (None, "along", "on", "until", "to", "into", "onto", "toward", "past"):
                return False
            if a.prep is None and (np.headcat not in ("PATH", "FLOOR", "FLOORN")
                                   or np.objs or np.where):
                return False   # "the chair to the left of the hall": a description
        return True

    @staticmethod
    def place_ahead(args: list[Arg]) -> Arg | None:
        """The subject of "X is position N" when X names a place further on: counted or
        ordered ("the next intersection", "one section down") or the hall's end."""
        for a in args:
            np = a.np
            if a.prep is not None or np.kind != "np":
                continue
            if np.headcat == "PLACE" and np.head == "end":
                return a
            if np.headcat in ("PLACE", "UNIT") and np.head not in ("wall", "place") \
                    and (np.ord or np.num) and (np.ord or 0) >= 0:
                return a
            return None
        return None

    def has_goal(self, args: list[Arg]) -> bool:
        return any(a.prep in _UNTIL | {"at"} for a in args)

    def pre_count(self, args: list[Arg]) -> int | None:
        for a in args:
            if a.prep in _PRE and _is_np(a):
                n = a.np.ord
                if n and n > 1:
                    return n
        return None

    def view_from(self, args: list[Arg], preps: set, role: str) -> View | None:
        atoms = []
        for a in args:
            if a.prep in preps:
                v = arg_view(a, role)
                if v is not None:
                    atoms.extend(v.atoms)
                elif _is_np(a) and a.np.headcat not in ("PATH", "UNIT"):
                    self.drop(a.np.words)
        return _view(atoms)

    def verify_view(self, args: list[Arg], dirs: list[DirPhrase], verb: str | None) -> View | None:
        atoms = []
        # "two segments farther down the hall", "straight ahead", "at the end of the hall":
        # the thing described is down the corridor, not here
        far = any(_is_np(a) and a.np.headcat == "UNIT" for a in args) \
            or any(d.dir == "forward" for d in dirs) \
            or any(a.prep == "along" and _is_np(a) and a.np.headcat == "PATH" for a in args) \
            or any(_is_np(a) and a.np.where == "front" for a in args)
        at_end = [a for a in args if a.prep in _PRE and _is_np(a) and a.np.head == "end"
                  and a.np.headcat == "PLACE"]
        off = any(a.np.where in ("left", "right", "back", "side") for a in args)
        # "one block away from an easel", "one intersection past the lamp": the object is
        # elsewhere, a check here would mislead
        off = off or any(a.prep in ("past", "after", "before", "away", "from") or
                         (_is_np(a) and a.np.ord)
                         for a in args)
        for a in args:
            if off and _is_np(a) and a.np.objs:
                continue  # "the bench ... should be to your left": an object off to the side is not a Where
            if _is_np(a) and a.np.headcat == "UNIT":
                continue
            if a.prep == "between":
                v = between_view(a.np)
                atoms.extend(v.atoms if v is not None else ())
                continue
            if (far or at_end) and _is_np(a) and not a.np.options:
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
        return _view(atoms)

    def travel(self, f: ClauseFrame, args: list[Arg], dirs: list[DirPhrase]) -> Step:
        s = Step("travel")
        if any(d.dir == "back" for d in dirs):
            s.args["direction"] = "back"
        distance = f.times
        until_atoms, count = [], None
        toward_goal = []   # until atoms that come only from "towards the X intersection"
        # "until you can (either) go left or towards a dead end": the ways one can go
        # where the travel ends
        options = [a.np.dir for a in args if a.prep in ("until", "when") and a.np.kind == "dirp"
                   and a.np.dir in ("left", "right")]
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
                    self.drop(f"{prep} {np.words}")
                continue
            if options and prep == "toward" and np.headcat == "PLACE" and np.head in _STRUCT_AT_HERE:
                until_atoms.append(("sees", Thing(_STRUCT_AT_HERE[np.head]), "front"))
                continue
            if np.headcat == "UNIT" and prep in (None, "for", "along"):
                distance = _count_of(np) or 1
                continue
            if prep is None and np.headcat == "PATH" and (np.num or np.ord) and not np.floors:
                # "move two alleys": the N-th side path
                count = _count_of(np)
                until_atoms.append(("sees", Thing("path"), _where(np, "side")))
                continue
            if prep in _UNTIL and np.headcat == "PLACE" and np.head == "end" and not np.floors \
                    and not np.objs and (np.attached or np.size) \
                    and all(w.kind == "np" and w.headcat in ("PATH", "FLOORN", "FLOOR") for w in np.attached):
                # "to the end of the blue hall": the hall named is the one travelled, to its
                # end; "to the longer end (of the hall)": the travel starts facing that way
                if np.attached:
                    hall = replace(np.attached[0], where=None, attached=list(np.attached[1:]))
                    v = view_of(hall, "path")
                    if v is not None and "path" not in s.args:
                        s.args["path"] = v
                if np.size:
                    toward = s.args.get("toward")
                    s.args["toward"] = _view((toward.atoms if toward else ()) + (("sees", Thing(np.size), "front"),))
                until_atoms.append(("sees", Thing("end"), "here"))
                continue
            if prep in _UNTIL or (prep is None and f.verb == "reach"):
                if np.headcat == "PATH" and not np.floors and not np.pics and not np.attached \
                        and not np.ord and np.where is None:
                    if prep in ("into", "onto"):
                        continue
                    until_atoms.append(("sees", Thing("end"), "here"))  # "to the end of the hall" / "to the hall's end"
                    continue
                role = "path" if prep in ("onto", "into") and np.headcat in ("PATH", "FLOORN", "FLOOR") else "until"
                v = view_of(np, role)
                if v is None:
                    self.drop(np.words)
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
                    s.args["winding"] = True   # "down the winding hall": round its corners
                if np.size and prep != "from":
                    # "go down the longer end of the hall": the travel starts facing that way
                    toward = s.args.get("toward")
                    s.args["toward"] = _view((toward.atoms if toward else ()) + (("sees", Thing(np.size), "front"),))
                if v is not None and prep != "from":
                    s.args["path"] = v
                elif v is None and np.headcat not in ("PATH",) and not np.size:
                    self.drop(np.words)
            elif prep == "past":
                v = view_of(np, "past")
                if v is not None:
                    s.args["past"] = v
            elif prep in ("toward",):
                v = view_of(np, "toward")
                if v is not None:
                    s.args["toward"] = v
                if np.headcat == "PLACE" and np.head in ("intersection", "corner", "tee") \
                        and (np.floors or np.attached) and f.verb in ("take", "follow", "go"):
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
                self.drop(f"{prep} {np.words}")
        if f.end and not until_atoms:
            until_atoms.append(("sees", Thing("end"), "here"))
        if f.whole:
            s.args["winding"] = True   # "follow this for as far as it will go": the hall, round its corners
        view = _view(until_atoms)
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

#: the step arguments that are not views: name -> fact class
_VALUE_ARGS = {"direction": F.Direction, "count": F.Count, "goal": F.Goal}
#: the step arguments that are flags (True): name -> fact class
_FLAG_ARGS = {"winding": F.Winding, "described": F.Described}
_POLARITY = {"sees": F.Sees, "unsees": F.Unsees}


class ParseResult:
    """What the front end makes of a text: the sentence models, the warnings, and the
    instruction facts (``docs/facts.md``) as typed facts of :mod:`marco_asp.solving.facts`.

    Another front end can build one from its own ``SentenceModel``/``Reading``/``Step``/
    ``View`` objects; :meth:`marco_asp.solving.planner.Planner.solve` takes it as it is."""

    def __init__(self, sentences: list[SentenceModel], warnings: list[str]):
        self.sentences = sentences
        self.warnings = warnings
        self._lines: list[list[F.Term]] | None = None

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
                                self._lines += [[_POLARITY[pol](V, what, where)]
                                                for pol, what, where in value.atoms]
                            elif value is True:
                                self._lines.append([_FLAG_ARGS[key](K)])   # winding(K)
                            else:
                                self._lines.append([_VALUE_ARGS[key](K, value)])
        return self._lines

    def facts(self) -> list[F.Term]:
        """The instruction facts, in order."""
        return [fact for line in self.fact_lines() for fact in line]

    def facts_text(self) -> str:
        """The instruction facts as ASP text (for people: ``--facts``, ``parse``)."""
        lines = [" ".join(f"{fact}." for fact in line) for line in self.fact_lines()]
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
