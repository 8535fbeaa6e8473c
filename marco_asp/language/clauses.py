"""The clauses of one sentence -> its readings: a builder that models each clause by
its verb (turn, travel, verify; declare, find and the goal described in :mod:`.goals`),
carries what the sentence prepared ("at the corner, ..."), resolves "it" / "there" and
ellipsis across clauses and sentences, and keeps a second reading where a clause has
one."""

from __future__ import annotations

from dataclasses import replace

from ..solving.facts import Floor, Obj, Thing
from .clause_base import Clause
from .generic import empty_hall_arg, fold_nothing
from .goals import GoalClauses
from .instructions import Reading, Step, View
from .phrases import Arg, ClauseFrame, DirPhrase, Phrase
from .regions import attach_regions, remember_travelled
from .travel import distance_only, fragment_travel, past_beyond, split_past, turn_onto
from .views import (
    BACK_TO_PLACE,
    PRE,
    UNTIL,
    away_view,
    is_np,
    make_view,
    verify_view,
    view_of,
)

#: noun phrases that "it" / "there" can refer back to
_REFERABLE = {"OBJ", "PATH", "FLOOR", "FLOORN", "PLACE", "PIC", "PICN"}

#: which handler models a clause, by its (said or implied) verb.  "find", "locate",
#: "look for" are words of ``search`` in the lexicon: a find step (asp/find_goal.lp)
#: walks to where the place described is.
_VERB_CLASS = {
    "turn": "turn",
    "face": "turn",
    "go": "travel",
    "follow": "travel",
    "take": "travel",
    "reach": "travel",
    "place": "travel",
    None: "travel",
    "see": "verify",
    "stop": "declare",
    "search": "find",
}


class ReadingBuilder(GoalClauses):
    """Turns the clause frames of one sentence into readings."""

    def build(self, frames: list[ClauseFrame]) -> list[Reading]:
        steps: list[Step] = []
        pending_pre: list[Arg] = []
        alt: list[Step] | None = None
        for i, f in enumerate(frames):
            for d in f.dropped:
                self.drop(d)
            attach_regions(f, self.context)
            fold_nothing(f)
            has_action = f.verb is not None or f.dirs or f.decl or f.pos is not None or f.end
            if not has_action and f.args and all(a.prep in PRE for a in f.args) and not f.be:
                pending_pre.extend(f.args)
                self.remember(f)
                continue
            self.continue_travel(f, same_sentence=i > 0)
            self.resolve_references(f)
            new, variant = self.clause(f, pending_pre, frames[i + 1 :])
            self.remember(f)
            self.remember_travel(f)
            remember_travelled(f, self.context)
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
        nps = [a for a in f.args if is_np(a) and a.prep in UNTIL | {"along", "on", None}]
        if nps:
            self.context["travel"] = (f.verb, nps[-1].prep)

    def continue_travel(self, f: ClauseFrame, same_sentence: bool) -> None:
        """Ellipsis: a verb-less phrase after "then" (or listed after a travel in the same
        sentence) that only names a place, an object or a hall continues the travel
        before: "walk to the sofa, then the lamp" walks on to the lamp; "go down the
        grey hall. then the rose hall." goes down the rose hall.  A phrase that says
        "is", "you", a side or a direction is a description or a turn, not this."""
        last = self.context.get("travel")
        if last is None and f.after_then and f.args:
            # "left. then blue.": a hall named after "then" is the way on, down it
            if all(is_np(a) and a.np.headcat in ("PATH", "FLOOR", "FLOORN") for a in f.args):
                last = ("go", "along")
        if (
            last is None
            or f.verb is not None
            or f.be
            or f.decl
            or f.you
            or f.pos is not None
            or f.dirs
            or f.end
            or f.times
            or f.bare_num is not None
            or f.subject is not None
            or not f.args
        ):
            return
        if not (f.after_then or same_sentence):
            return
        if not all(
            a.prep is None
            and is_np(a)
            and not a.np.where
            and not a.np.neg
            and a.np.headcat in ("OBJ", "PATH", "FLOOR", "FLOORN", "PLACE")
            for a in f.args
        ):
            return
        f.verb, f.args[0].prep = last

    def remember(self, f: ClauseFrame) -> None:
        """Keep the clause's last object, path or place as the referent of a later
        "it" / "there" (also from clauses that gave no step: "an alley to your left.")."""
        for a in f.args:
            np = a.np
            if (
                np.kind == "np"
                and not np.neg
                and np.headcat in _REFERABLE
                and not (np.headcat == "PLACE" and np.head in ("wall", "end", "place"))
                and not (np.headcat == "FLOORN" and not np.floors and not np.attached)
            ):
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
                a.prep = "to"  # "go there"
            if a.prep is None and np.headcat == "OBJ":
                a.prep = "to"  # "take it" of an object: go to it
            where = np.where
            if (
                where in ("left", "right")
                and np.headcat in ("PATH", "FLOOR", "FLOORN")
                and not any(d.dir in ("left", "right", "around") for d in f.dirs)
            ):
                # the path was on one side: taking it is a turn that way first
                f.dirs.append(DirPhrase(dir=where, words=np.words))
                np.where = None
            a.np = np

    @staticmethod
    def where_that_path_opens(args: list[Arg], pre: View | None, turn_dirs: list) -> View | None:
        """ "take a left onto the red brick at that intersection": the intersection meant
        is the one where the path turned onto opens on that side."""
        if (
            pre is None
            or not turn_dirs
            or turn_dirs[0].dir not in ("left", "right")
            or not any(
                a.prep in PRE
                and is_np(a)
                and a.np.this
                and a.np.headcat == "PLACE"
                and not (a.np.floors or a.np.objs or a.np.attached)
                for a in args
            )
        ):
            return pre
        floors = [
            fl
            for a in args
            if a.prep in ("onto", "into", "on") and is_np(a)
            for p in [a.np] + a.np.attached
            if p.kind == "np"
            for fl in p.floors
        ]
        side = turn_dirs[0].dir
        return make_view(pre.atoms + tuple(("sees", Floor(fl), side) for fl in floors))

    @staticmethod
    def names_described_hall(np: Phrase, ref: Phrase) -> bool:
        """Whether ``np`` is a bare "this/that hall" and the referent a hall described by
        its floor or pictures (what else would "this" point at)."""
        if (
            np.kind != "np"
            or not np.this
            or np.headcat != "PATH"
            or np.floors
            or np.pics
            or np.objs
            or np.attached
            or np.size
            or np.ord
            or np.num
        ):
            return False
        parts = [ref] + [w for w in ref.attached if w.kind == "np"]
        return (
            ref.kind == "np"
            and ref.headcat in ("PATH", "FLOOR", "FLOORN")
            and not ref.objs
            and any(p.floors or p.pics for p in parts)
        )

    # -- one clause -> steps (and maybe an alternative list for the whole clause) -----
    def clause(self, f: ClauseFrame, pre_args: list[Arg], rest: list[ClauseFrame]):
        """The steps of clause ``f`` and, when it has a second reading, the steps of that
        reading (None otherwise).  What every clause shares is prepared here (the
        back-to turns, the pre-condition, the turning directions); then one handler per
        verb class (turn, travel, verify, declare) models the rest."""
        args = list(pre_args) + f.args
        c = Clause(
            frame=f,
            verb=f.verb,
            pre_args=pre_args,
            rest=rest,
            args=[],
            all_args=[],
            pre=None,
            dirs=list(f.dirs),
            turn_dirs=[],
            steps=[],
        )
        # "with your back to the wall", "place your back against the wall"
        for a in args:
            if a.prep == "backto":
                self.back_to(a.np, c.steps)
        args = [a for a in args if a.prep != "backto"]
        c.all_args = list(args)
        c.pre = self.view_from(args, PRE, "pre")
        c.turn_dirs = [d for d in c.dirs if d.dir in ("left", "right", "around")]
        c.pre = self.where_that_path_opens(args, c.pre, c.turn_dirs)
        c.args = [a for a in args if a.prep not in PRE]
        if c.verb is None and f.be and any(d.side for d in c.turn_dirs) and f.args:
            return self.verify_sides(c)
        if _VERB_CLASS.get(c.verb) == "find" and not c.turn_dirs:
            return self.find_clause(c)
        empty = empty_hall_arg(c.args) if c.verb in ("turn", "take", "go") else None
        if empty is not None and not c.dirs and c.pre is None:
            return self.turn_into_clause(c, empty)
        goal = self.described_goal(c)
        if goal is not None:
            return goal
        if c.verb is None and (c.turn_dirs and not f.be):
            c.verb = "take"
        if c.verb is None and fragment_travel(f, c.args):
            c.verb = "go"  # "grassy hall to blue hall", "down the red hall till you hit ..."
        if c.verb is None and distance_only(f, c.args):
            c.verb = "go"  # "then one segment.", "2 more blocks.": a distance is a travel
        if f.decl or f.pos is not None or c.verb == "stop":
            return self.declare_clause(c)
        # "there is a bench two segments farther down the hall", "the lamp will be ahead":
        # a clause with "is/will be" and no verb describes a view, even with a distance
        # or "farther" in it; only a turn direction makes it an action ("then left")
        seen = any(is_np(a) and a.np.headcat != "UNIT" for a in c.args)
        descriptive = (
            c.verb is None
            and not f.times
            and not f.end
            and (not c.dirs or (f.be and not c.turn_dirs and seen))
        )
        if descriptive or (c.verb == "reach" and f.be):
            return self.verify_clause(c)
        verb_class = _VERB_CLASS.get(c.verb)
        if verb_class == "verify":
            return self.verify_clause(c)
        if verb_class == "turn":
            return self.turn_clause(c)
        if verb_class == "travel":
            if c.verb == "take" and c.turn_dirs:
                return self.take_turn_clause(c)  # "take the second left"
            return self.travel_clause(c)
        self.drop(f.words)
        return c.steps, None

    def back_to(self, np: Phrase, steps: list[Step]) -> None:
        """ "with your back to the wall / the easel / the T": a turn until that is behind."""
        v = view_of(np, "back")
        if np.kind == "np" and np.objs:
            steps.append(
                Step("turn", {"away": View(tuple(("sees", Obj(o), "ahead") for o in np.objs))})
            )
        elif v is not None:
            steps.append(Step("turn", {"until": v}))
        elif np.kind == "np" and np.headcat == "PLACE" and np.head in BACK_TO_PLACE:
            # "place your back against the T intersection": its wall is behind
            steps.append(Step("turn", {"until": View(BACK_TO_PLACE[np.head])}))
        else:
            self.drop(np.words)

    def turn_into_clause(self, c: Clause, hall: Arg):
        """ "turn into the side hall with no furniture", "take the empty side hall": at
        the place where such a hall opens to one side, turn to face down it (how far to
        go down it, the text says next)."""
        c.steps.append(
            Step("turn", {"pre": view_of(hall.np, "until"), "until": view_of(hall.np, "face")})
        )
        return c.steps, None

    # -- verify ----------------------------------------------------------------------
    def verify_sides(self, c: Clause):
        """ "to your left is gray floor", "to your left and right should be blue carpet":
        a description of the side paths here, not a turn."""
        sides = list(dict.fromkeys(d.dir for d in c.turn_dirs if d.dir in ("left", "right")))
        placed = []
        for a in c.args:
            np = a.np
            if np.kind == "np" and np.where is None and a.prep is None:
                placed += [Arg(None, replace(np, where=w)) for w in sides]
            else:
                placed.append(a)
        return self.verify_step(c, verify_view(placed, [], c.frame.verb))

    def verify_clause(self, c: Clause):
        """ "you should see a chair", "there is a bench two segments farther", "the lamp
        will be ahead": a description of the view, checked where the follower is.  The
        ways one can go ("at the end of the hall you can only go left or right") are
        those of the place named: the check is made there."""
        if c.pre is not None and any(is_np(a) and a.np.options for a in c.args):
            v = verify_view([a for a in c.args if is_np(a) and a.np.options], [], c.verb)
            c.steps.append(Step("verify", {"expect": v, "pre": c.pre}))
            return c.steps, None
        return self.verify_step(c, verify_view(c.all_args, c.dirs, c.verb))

    def verify_step(self, c: Clause, v: View | None):
        if v is not None:
            c.steps.append(Step("verify", {"expect": v}))
        else:
            self.drop(c.frame.words)
        return c.steps, None

    # -- turn ------------------------------------------------------------------------
    def turn_clause(self, c: Clause):
        if c.verb == "face" or not c.turn_dirs:
            return self.face_clause(c)
        return self.turn_direction_clause(c)

    def face_clause(self, c: Clause):
        """ "face the blue hall", "turn so that the wall is behind you", "face away from
        the dead end": a turn until a view holds."""
        f, steps, args = c.frame, c.steps, c.args
        target = self.view_from(
            args, {None, "to", "toward", "so", "facing", "into", "onto", "along", "on"}, "face"
        )
        if c.verb == "turn" and target is None:
            if any(d.dir == "back" for d in c.dirs):
                steps.append(Step("turn", {"direction": "around"}))
            elif c.rest and c.rest[0].verb in ("go", "follow", "take"):
                # "turn and walk to the lamp", "turn and walk down the brick": the two
                # verbs share one goal: turn to face it, then travel (the next clause)
                face = self.shared_goal(c.rest[0])
                if face is not None:
                    steps.append(Step("turn", {"until": face}))
            elif not steps:  # "turn so that your back is to the wall" gave its step
                self.drop(f.words)
            return steps, None
        away = away_view(args)
        if (
            target is None
            and away is not None
            and any(
                a.prep == "away"
                and is_np(a)
                and a.np.headcat == "PLACE"
                and a.np.head in BACK_TO_PLACE
                and not a.np.size
                for a in args
            )
        ):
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
            s.args = {"direction": c.turn_dirs[0].dir} | (
                {"post": target} if target is not None else {}
            )
        if c.pre is not None:
            s.args["pre"] = c.pre
        steps.append(s)
        return steps, None

    @staticmethod
    def shared_goal(travel: ClauseFrame) -> View | None:
        """What a bare "turn" coordinated with a travel should face: the travel's path
        ("turn and walk down the brick hall"), else its goal ("... to the lamp")."""
        path = [
            (a, "face")
            for a in travel.args
            if is_np(a) and a.prep in ("along", "on", None, "into", "onto")
        ]
        # a goal or a landmark on the way is seen somewhere down the corridor faced
        goal = [
            (a, "toward")
            for a in travel.args
            if is_np(a) and a.prep in ("to", "until", "toward", "past")
        ]
        for a, role in path + goal:
            v = view_of(a.np, role)
            if v is not None:
                return v
        return None

    def count_the_place(self, turn: Step, c: Clause) -> None:
        """ "at the second intersection": a turn with a precondition is made at the N-th
        place ahead where it holds (infer_travel.lp), N the place's ordinal."""
        n = self.pre_count(c.pre_args + c.frame.args)
        if n:
            turn.args["count"] = n

    def turn_direction_clause(self, c: Clause):
        """ "turn left", "at the second intersection turn right", "turn left to face the
        lamp" (a second reading also travels along what it faces: "turn left onto the
        blue hall")."""
        steps, args, pre = c.steps, c.args, c.pre
        variant = None
        s = Step("turn", {"direction": c.turn_dirs[0].dir})
        if pre is not None:
            s.args["pre"] = pre
            self.count_the_place(s, c)
        post = self.view_from(args, {"to", "toward", "so", "facing", "into", "onto"}, "post")
        if post is not None:
            s.args["post"] = post
        steps.append(s)
        travel_args = [a for a in args if a.prep in ("into", "onto", "along", "down", "on")]
        if post is not None and travel_args:
            path = self.view_from(travel_args, {"into", "onto", "along", "on"}, "path")
            if path is not None:
                variant = [
                    Step("turn", {k: v for k, v in s.args.items() if k != "post"}),
                    Step("travel", {"path": path}),
                ]
        for extra in c.turn_dirs[1:]:
            steps.append(Step("turn", {"direction": extra.dir}))
        return steps, variant

    def take_turn_clause(self, c: Clause):
        """ "take the second left", "take a right onto the blue path", "left": travel to
        the N-th side path, turn, and travel on when the clause says how far."""
        f, steps, args, pre = c.frame, c.steps, c.args, c.pre
        variant = None
        d = c.turn_dirs[0]
        n = d.ord or d.num
        if n and n > 0:
            steps.append(
                Step("travel", {"count": n, "until": View((("sees", Thing("path"), d.dir),))})
            )
            if pre is not None:
                steps[-1].args["pre"] = pre
                pre = None
        s = Step("turn", {"direction": d.dir})
        if pre is not None:
            s.args["pre"] = pre
            self.count_the_place(s, c)  # "make a left at the second intersection"
        steps.append(s)
        travel = (
            self.travel(f, args, [x for x in c.dirs if x is not d])
            if args or f.times or f.end
            else None
        )
        if travel is not None:
            steps.append(travel)
            turn_only = turn_onto(s, travel)
            if turn_only is not None:
                self.turn_only_first = True
                return steps[:-2] + turn_only, steps
        elif not n:
            variant = steps[:-1] + [Step("turn", dict(s.args)), Step("travel", {})]
        return steps, variant

    # -- travel ----------------------------------------------------------------------
    def travel_clause(self, c: Clause):
        """ "go down the blue hall to the lamp", "go left onto the red brick", "take the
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
                self.count_the_place(s, c)  # "go left at the 2nd corner"
            steps.append(s)
        travel = self.travel(f, args, c.dirs)
        if pre is not None:
            travel.args["pre"] = pre
        steps += split_past(travel)
        steps.append(travel)
        steps += past_beyond(f, travel)
        if turn_dirs and len(steps) >= 2 and steps[-2].kind == "turn":
            turn_only = turn_onto(steps[-2], travel)
            if turn_only is not None:
                self.turn_only_first = True
                return steps[:-2] + turn_only, steps
        if (
            not turn_dirs
            and "toward" in travel.args
            and not any(k in travel.args for k in ("count", "past", "direction"))
            and ("until" not in travel.args or travel.toward_goal)
        ):
            # "take the black path towards the brick intersection", "go towards the
            # coat rack": often only the orientation, the distance comes next
            atoms = travel.args["path"].atoms if "path" in travel.args else ()
            face = Step(
                "turn", {"until": View(tuple(dict.fromkeys(atoms + travel.args["toward"].atoms)))}
            )
            if pre is not None:
                face.args["pre"] = pre
            self.turn_only_first = True
            return [face], steps
        return steps, None
