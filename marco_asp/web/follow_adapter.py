"""The one module of the web page that calls the follower: a request in, a plain dict out.

Everything the page needs from the planner side goes through :class:`FollowAdapter`:
the variants and modules it may offer, and :meth:`FollowAdapter.follow`, which does what
``marco-asp follow`` does (the same front end, time limit per text, solver
process and replay; with the heading unknown the same search: the four headings tried,
the best plan kept by (not ok, cost), the first heading winning ties) and returns plain
data: plan lines and steps, each implicit action with the module that inferred it,
unmet conditions, relaxed and skipped steps, the instruction facts, the final pose, the
timing and the SVG.  The heading search is the follower's own
(:meth:`~marco_asp.followers.asp.AspFollower.plan_from`, as for ``follow`` and the API).

Followers are kept between requests (their planners keep each map's static grounding),
one per setting, rule files' content and map file, a few at a time.  Every follow runs
in one worker thread that lives as long as the adapter: a solver process is forked by
the thread that first solves and dies with that thread (``PR_SET_PDEATHSIG``,
:mod:`marco_asp.solving.bounded`), so a server's short-lived request threads must not fork it;
and one thread means one follow at a time, as the solver processes expect.
"""

from __future__ import annotations

import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from ..followers.asp import AspFollower, plan_lines
from ..followers.cache import file_digest
from ..followers.config import FollowerConfig
from ..io.limits import check_time_limit
from ..lru import LRU
from ..solving import facts as F
from ..solving.explain import step_words, unmet_words
from ..solving.planner import DEFAULT_TIME_LIMIT
from ..solving.rules import cost_text, load_variants, module_files, shipped_modules, user_modules
from ..world.maps import Map
from ..world.simulator import Pose
from .drawing import route_svg
from .state import Setting

#: followers kept (each holds a solver process per map it has followed on)
FOLLOWERS_KEPT = 6


class FollowAdapter:
    """The follower as the page uses it, for the rules of ``rules_dir`` (None: the
    shipped ones) and a time limit per text, as ``follow --time-limit``."""

    def __init__(self, rules_dir: str | Path | None = None, time_limit: float = DEFAULT_TIME_LIMIT):
        check_time_limit(time_limit)
        self.rules_dir = str(rules_dir) if rules_dir is not None else None
        self.time_limit = float(time_limit)
        self._followers: LRU[tuple, AspFollower] = LRU(FOLLOWERS_KEPT)
        self._worker = ThreadPoolExecutor(max_workers=1, thread_name_prefix="marco-asp-follow")

    # -- what the page offers --------------------------------------------------------
    def variants(self) -> dict[str, list[str]]:
        """Variant name -> its modules (``asp/variants.yaml`` and the rules folder's)."""
        return load_variants(self.rules_dir)

    def modules(self) -> list[str]:
        """Every module a setting may switch off: the shipped ones and the rules folder's."""
        names = set(shipped_modules())
        if self.rules_dir is not None:
            names.update(p.stem for p in Path(self.rules_dir).glob("*.lp"))
        return sorted(names)

    def check(self, setting: Setting) -> list[Path]:
        """The rule files of ``setting``; MarcoError for an unknown variant or module."""
        return module_files(setting.variant, setting.without, self.rules_dir)

    # -- following ---------------------------------------------------------------------
    def follow(
        self,
        m: Map,
        place: tuple[int, int],
        heading: int | None,
        text: str,
        setting: Setting,
        title: str = "",
    ) -> dict:
        """Follow ``text`` on ``m`` from ``place`` (``heading`` None: unknown) with
        ``setting``; a plain dict (see :func:`_result`).  Bad input and rule errors raise
        MarcoError; no plan, or nothing to follow, is a result (``route`` False)."""
        return self._worker.submit(self._follow, m, place, heading, text, setting, title).result()

    def _follow(self, m: Map, place, heading, text: str, setting: Setting, title: str) -> dict:
        t0 = time.perf_counter()
        follower = self._follower(m, setting)
        planner = follower.planner(m)
        tp = time.perf_counter()
        parsed = follower.parse(text)
        parse_ms = (time.perf_counter() - tp) * 1000
        facts = F.as_facts(parsed)
        result = _result(m, place, heading, text, setting, parsed)
        result["timing"]["parse_ms"] = round(parse_ms, 2)
        result["modules"] = [Path(f).stem for f in planner.files]
        result["rules_folder"] = [
            f"{Path(f).name} ({what})" for f, what in user_modules(planner.files, self.rules_dir)
        ]
        if not any(r.steps for sm in parsed.sentences for r in sm.readings):
            result["message"] = "nothing to follow: " + (
                "the text is empty"
                if not text.strip()
                else "no sentence of the text gives a step to carry out"
            )
            return _finish(m, result, t0, title)
        tried: list = []
        start, plan = follower.plan_from(planner, facts, place, heading, tried)
        result["headings"] = [
            {
                "heading": pose.heading,
                "status": p.status,
                "cost": cost_text(p.cost, planner.files) if p.ok else p.reason,
                "ground_ms": round(p.ground_ms, 2),
                "solve_ms": round(p.solve_ms, 2),
            }
            for pose, p in tried
        ]
        result["chosen_heading"] = start.heading
        result["timing"]["ground_ms"] = round(sum(h["ground_ms"] for h in result["headings"]), 2)
        result["timing"]["solve_ms"] = round(sum(h["solve_ms"] for h in result["headings"]), 2)
        if not plan.ok:
            result["message"] = f"no plan: {plan.reason}"
            return _finish(m, result, t0, title)
        sentences = {s.index: s.text for s in parsed.sentences}
        result["plan"] = {
            "status": plan.status,
            "cost": list(plan.cost),
            "cost_text": cost_text(plan.cost, planner.files),
            "optimal_plans": plan.optimal_plans,
            "ties_complete": plan.ties_complete,
            "lines": plan_lines(plan, sentences, m),
            "steps": [_step(st) for st in plan.steps],
        }
        if not plan.steps:
            result["message"] = "nothing to follow: the plan has no steps (is steps.lp off?)"
            return _finish(m, result, t0, title)
        outcome = follower.carry_out(planner, parsed, plan, start)
        final = outcome.final
        result.update(
            route=True,
            actions=outcome.actions,
            final=[final.place[0], final.place[1], final.heading],
            position=m.position_of(final.place),
            declared=outcome.declared,
            execution_error=outcome.error,
            verified=outcome.details.get("verified"),
        )
        result["timing"]["replay_ms"] = outcome.details.get("replay_ms", 0.0)
        return _finish(m, result, t0, title)

    def _follower(self, m: Map, setting: Setting) -> AspFollower:
        """The follower for ``setting`` on ``m``, built again when a rule file or the
        map file changed on disk (so an edited module shows on the next request)."""
        files = self.check(setting)
        source = m.source or m.name
        map_stamp = (source, file_digest(source)) if Path(source).is_file() else (source,)
        key = (setting, tuple((str(f), file_digest(f)) for f in files), map_stamp)
        follower = self._followers.get(key)
        if follower is None:
            follower = AspFollower(
                FollowerConfig(
                    variant=setting.variant,
                    without=tuple(setting.without),
                    rules=self.rules_dir,
                    mode=setting.mode,
                    time_limit=self.time_limit,
                    cache=False,
                )
            )
            self._followers.put(key, follower)
        return follower


def _result(m: Map, place, heading, text: str, setting: Setting, parsed) -> dict:
    """The result's fields before planning (no route yet)."""
    facts = (
        parsed.facts_text() if hasattr(parsed, "facts_text") else F.facts_text(F.as_facts(parsed))
    )
    return {
        "map": m.name,
        "text": text,
        "start": list(place),
        "heading": heading,
        "chosen_heading": heading,
        "setting": setting.label(),
        "route": False,
        "message": None,
        "warnings": list(parsed.warnings),
        "facts": facts.rstrip(),
        "headings": [],
        "plan": None,
        "actions": [],
        "final": None,
        "position": None,
        "declared": False,
        "execution_error": None,
        "verified": None,
        "notes": [],
        "timing": {"parse_ms": 0.0, "ground_ms": 0.0, "solve_ms": 0.0, "replay_ms": 0.0},
        "modules": [],
        "rules_folder": [],
    }


def _step(st) -> dict:
    """One step of the plan as plain data, with its notes in words."""

    def pose(p: Pose) -> list[int]:
        return [p.place[0], p.place[1], p.heading]

    return {
        "step": st.term,
        "where": step_words(st.term),
        "sentence": st.sentence,
        "kind": st.kind,
        "direction": st.direction,
        "begin": pose(st.begin),
        "after_implicit": pose(st.mid),
        "end": pose(st.end),
        "inferred": st.inferred,
        "skipped": st.skipped,
        "relaxed": st.relaxed,
        "unmet": list(st.unmet),
        "unmet_words": [unmet_words(f"{st.term}:{c}") for c in st.unmet],
    }


def _finish(m: Map, result: dict, t0: float, title: str) -> dict:
    """The notes in words and the picture; the total time."""
    result["notes"] = _notes(result)
    result["svg"] = route_svg(m, result, title=title)
    result["timing"]["total_ms"] = round((time.perf_counter() - t0) * 1000, 2)
    return result


def _notes(result: dict) -> list[dict]:
    """What the plan marks, one entry each: ``kind`` (implicit, unmet, relaxed, skipped),
    ``what`` (its tag: the module that inferred an implicit action, the unmet condition),
    ``place`` and ``text`` (a sentence saying it); an implicit action's ``step`` too."""
    notes = []
    for st in (result["plan"] or {}).get("steps", []):
        if st["inferred"]:
            notes.append(
                {
                    "kind": "implicit",
                    "what": st["inferred"],
                    "step": st["step"],
                    "place": st["begin"][:2],
                    "text": f"{st['where']}: {st['inferred']} inferred"
                    f" {tuple(st['begin'])} -> {tuple(st['after_implicit'])}",
                }
            )
        for cond, words in zip(st["unmet"], st["unmet_words"], strict=True):
            notes.append(
                {
                    "kind": "unmet",
                    "what": f"unmet: {cond}",
                    "place": st["end"][:2],
                    "text": f"{words} did not hold",
                }
            )
        if st["relaxed"]:
            notes.append(
                {
                    "kind": "relaxed",
                    "what": "relaxed",
                    "place": st["end"][:2],
                    "text": f"{st['where']}: the {st['kind']} could not be met as said"
                    f" and stopped at {tuple(st['end'])}",
                }
            )
        if st["skipped"]:
            notes.append(
                {
                    "kind": "skipped",
                    "what": "skipped",
                    "place": st["begin"][:2],
                    "text": f"{st['where']}: the {st['kind']} could not be carried out"
                    " and was left out",
                }
            )
    return notes
