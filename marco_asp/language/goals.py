"""The clauses that say where the goal is: declare-goal ("this is position 5", "stop at
the chair"), find ("find the sofa") and the goal described ("position 2 is at the
corner of the blue and the wood halls", "it is at the lamp", "your goal is the easel",
"the chair is position 2", "the intersection with the lamp." alone).

One meaning for a described goal, whatever its phrasing: a described find of what the
words say (asp/find_goal.lp: searched for where no route leads there, stayed at where
the route's end meets it) and the goal declared there.  Whether a clause describes
the goal is decided by its subject (frames._subject): the goal itself ("position N",
"your goal", a bare number, "it") or a description named as the position ("the chair
is position 2"); "this is position 5" and "at X is position 3" put the goal where the
route leads instead, and a place further on ("the next intersection is 6") is a travel.
"""

from __future__ import annotations

from ..solving.facts import Floor
from .clause_base import Clause, ClauseBase
from .instructions import Step, View
from .phrases import Arg, NounPhrase
from .regions import OUT
from .travel import has_goal, place_ahead, split_past
from .views import LOCATIVE, PRE, count_of, is_np, make_view

#: subjects that are the goal itself: "position 3 is ...", "3 is at ...", "it is at ..."
_GOAL_SUBJECTS = ("position", "number", "it")
#: the verbs of a where-clause that says where halls meet ("the intersection where the
#: blue and the wood floors meet")
_MEETING = ("meet", "meets", "intersect", "intersects", "cross", "crosses", "join", "joins")
#: the heads a phrase alone can name as the goal ("the corner with the lamp.")
_ALONE_HEADS = ("PLACE", "OBJ")


class GoalClauses(ClauseBase):
    """The declare, find and described-goal handlers of the reading builder."""

    # -- declare ---------------------------------------------------------------------
    def declare_clause(self, c: Clause):
        """ "this is position 5", "stop at the chair", "the next intersection is 7": a
        declare-goal, after the travel the clause implies."""
        f, verb, steps, args, pre = c.frame, c.verb, c.steps, c.args, c.pre
        already_there = all(
            is_np(a) and a.np.this for a in list(c.pre_args) + f.args if a.prep in PRE
        )
        if verb == "stop" and pre is not None and not f.be and not already_there:
            # "stop at the chair": travel until the chair, then declare
            args = args + [Arg("until", a.np) for a in list(c.pre_args) + f.args if a.prep in PRE]
            pre = None
        travel = (
            self.travel(f, args, c.dirs)
            if (verb == "stop" and has_goal(args)) or (verb in ("go", "follow") and args)
            else None
        )
        subject = place_ahead(args) if verb is None and travel is None else None
        if subject is not None:
            # "the next intersection is position 7", "the end of this hall is 5", "one
            # intersection past the lamp is 7": the place named lies ahead: go there
            np = subject.np
            as_goal = [Arg(None if np.headcat == "UNIT" else "to", np)]
            at_args = [a for a in c.all_args if a.prep == "at"]
            if (
                pre is not None
                and at_args
                and len(at_args) == len([a for a in c.all_args if a.prep in PRE])
            ):
                # "the first intersection at the black": the place is described, not a start
                as_goal += [Arg("to", a.np) for a in at_args]
                pre = None
            travel = self.travel(
                f, as_goal + [a for a in args if a is not subject and a.prep == "past"], []
            )
            n = count_of(np)
            if n and "until" in travel.args and np.headcat != "UNIT":
                travel.args["count"] = n
            steps += split_past(travel)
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
            v = self.view_from(args, {None, "at", "on", "in", "to", "between", OUT}, "pre")
            if v is not None:
                d.args["pre"] = v
        steps.append(d)
        return steps, None

    # -- find: goals described, not routed (asp/find_goal.lp) ---------------------------
    def find_view(self, args: list[Arg]) -> View | None:
        """What a place looked for looks like: the objects there, the floors and
        pictures of its paths, its kind ("the corner of the yellow and the grass
        floors"); the walls that pictures are on are no place of their own.  One hall
        looked for is faced ("look for the blue hall"); two halls named apart ("where
        the blue hall meets the wood hall") are where they meet: each on some side."""
        v = self.view_from(
            [a for a in args if is_np(a) and not (a.np.headcat == "PLACE" and a.np.head == "wall")],
            LOCATIVE | {OUT},
            "find",
        )
        faced = {what for pol, what, where in v.atoms if isinstance(what, Floor)} if v else set()
        if v is None or len(faced) < 2:
            return v
        return make_view(
            (pol, what, "any" if isinstance(what, Floor) and where == "front" else where)
            for pol, what, where in v.atoms
        )

    def find_clause(self, c: Clause):
        """ "find the hall with fish on the walls", "look for the grassy hall": walk to
        where the description holds (or stay where it already does).  A phrase before
        the verb ("at the corner, look for the lamp") says where to start; every phrase
        of the clause itself describes the place looked for."""
        v = self.find_view(c.frame.args)
        if v is None:
            self.drop(c.frame.words)
            return c.steps, None
        s = Step("find", {"until": v})
        pre = self.view_from(c.pre_args, PRE, "pre")
        if pre is not None:
            s.args["pre"] = pre
        return c.steps + [s], None

    def goal_is_subject(self, c: Clause) -> bool:
        """Whether the goal itself is the clause's subject ("it is ...", "your goal is
        ...", "position 2 is ...")."""
        tokens = self.model.tokens
        it_first = bool(tokens) and tokens[0].cat == "PRON" and tokens[0].word == "it"
        return c.frame.subject in _GOAL_SUBJECTS or it_first

    def describes_goal(self, c: Clause) -> bool:
        """Whether the clause says where the goal is, by its subject: the goal itself
        ("position 2 is at the chair", "your goal is the chair", "but 2 is at ...",
        "after that it is at the chair", "position 1 has a bench"), or a description
        named as the position ("the chair is position 2", not "this intersection is
        position 2"), or a place or object alone ("the corner with the lamp.")."""
        f = c.frame
        position = f.decl or f.pos is not None
        if self.goal_is_subject(c):
            return True
        if position and any(a.prep == "with" for a in c.all_args):
            return True
        if f.subject == "np" and position:
            first = c.args[0].np if c.args and is_np(c.args[0]) else None
            return isinstance(first, NounPhrase) and not first.this
        return self.named_alone(c)

    def named_alone(self, c: Clause) -> bool:
        """ "the intersection of the yellow and the grey halls.", "the corner with the
        lamp.", "the corner where the blue and the wood floors meet.": a sentence that
        is only a place or an object, with no verb of its own, "is" or direction, not
        ordered or counted ("first intersection." is a route fragment).  A phrase
        listed after another clause ("you see a sofa and then a hat rack", "walk to the
        sofa, then the lamp") continues that clause instead."""
        f = c.frame
        if len(self.model.frames) != 1 or f.after_then:
            return False
        meeting = f.verb_word in _MEETING and any(a.prep == "when" for a in c.all_args)
        if f.verb is not None and not meeting:
            return False
        if f.be or f.decl or f.you or c.dirs or f.times or f.end or f.bare_num is not None:
            return False
        named = [a for a in c.all_args if not (meeting and a.prep == "when")]
        return bool(named) and all(
            a.prep is None
            and is_np(a)
            and a.np.headcat in _ALONE_HEADS
            and not (a.np.where or a.np.neg or a.np.this or a.np.ord or a.np.num)
            and a.np.head not in ("wall", "place", "end")
            for a in named
        )

    def described_goal(self, c: Clause):
        """ "it is at the corner of the yellow and the grass floors", "position 3 is
        where the blue hall meets the wood hall", "your goal is the chair": where the
        goal is, said instead of a route: a described find (searched for when nothing
        moves after it) and the goal declared there.  "you are at ...", "there is ..."
        are checks, "the next intersection is 7" a travel.  None when the clause is not
        such a description."""
        f = c.frame
        if c.verb not in (None, "reach") or f.you or c.turn_dirs:
            return None
        if not self.describes_goal(c):
            return None
        position = f.decl or f.pos is not None
        if position and place_ahead(c.args) is not None:
            return None
        v = self.find_view(c.all_args)
        if v is None:
            return None
        find = Step("find", {"until": v, "described": True})
        if not position and not self.goal_is_subject(c) and self.named_alone(c):
            find.args["named"] = True  # "the lamp.": the way on, even with more to come
        steps = c.steps + [find]
        if position:
            steps.append(Step("declare", {"goal": f.pos} if f.pos is not None else {}))
        return steps, None

    def fragment_goal(self, pending: list[Arg]) -> list[Step]:
        """A sentence that is only a place ("at the intersection of the blue and the
        rose floored halls."): the goal described."""
        v = self.find_view(pending)
        return [Step("find", {"until": v, "described": True})] if v is not None else []
