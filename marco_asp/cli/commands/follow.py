"""``marco-asp follow``: follow one route instruction on a map and print the plan."""

from __future__ import annotations

import os
import sys
import textwrap

from ...followers.asp import AspFollower
from ...followers.interface import plan_json, pose_json
from ...replay.render import render_svg, role_trace
from ...solving.explain import MARKERS
from ...solving.facts import facts_text, map_facts
from ...solving.rules import cost_text
from ...world.maps import HEADINGS, load_map
from .. import paths
from ..inputs import text_argument
from ..options import add_follower_options, follower_config
from ..outputs import (
    announce_user_modules,
    note,
    result_stream,
    write_json_output,
    write_text_atomic,
)


def _epilog() -> str:
    def para(text: str, indent: str = "  ", hang: str = "  ") -> str:
        return textwrap.fill(text, 88, initial_indent=indent, subsequent_indent=indent + hang)

    lines = [
        "reading the plan:",
        para(
            "plan (optimal, cost penalty 0, distance 4, turns 1): the cost clingo"
            " minimised, by the levels of asp/prefer.lp, most important first:"
            " penalty = points for what the plan fails to honour or had to infer"
            " (unmet conditions, implicit actions, relaxed or skipped steps) plus the"
            " readings' costs; distance = segments travelled by explicit travel and"
            " find steps that went as told (a relaxed travel's are charged in its"
            " penalty instead); turns = phases that change heading.  Each move of the"
            " plan says how many segments it walks: 'travel: P -> Q, 2 segments'."
        ),
        "  marks on a plan line:",
    ]
    for mark, text in MARKERS.items():
        lines.append(
            textwrap.fill(text, 88, initial_indent=f"    {mark:17s} ", subsequent_indent=" " * 22)
        )
    lines += [
        "",
        "output:",
        para(
            "the plan on stdout, notes and warnings on stderr; with --json - only the"
            " JSON goes to stdout, with --facts only the facts (the plan then goes to"
            " stderr)."
        ),
    ]
    return "\n".join(lines)


EPILOG = _epilog()


def add_arguments(parser) -> None:
    parser.add_argument("text", metavar="TEXT", help="the route instruction ('-' reads stdin)")
    parser.add_argument(
        "--map",
        required=True,
        metavar="MAP",
        help="map file (.yaml or SAIL .xml) or a shipped map's name (demo)",
    )
    parser.add_argument(
        "--start", required=True, metavar="POS", help="named position (4) or place (3,5)"
    )
    parser.add_argument(
        "--heading",
        type=int,
        choices=HEADINGS,  # the one heading table
        help="start heading; unknown when left out: the follower looks"
        " around and starts facing the way that fits the text best",
    )
    parser.add_argument(
        "--facts",
        action="store_true",
        help="print the facts passed to clingo (on stdout; the plan goes to stderr)",
    )
    parser.add_argument(
        "--json", metavar="PATH", help="write the run as JSON to PATH ('-' for stdout)"
    )
    parser.add_argument("--render", metavar="OUT.svg", help="draw the walk on the map")
    # one text, followed once: no result cache
    add_follower_options(parser, cache=False)


def io_paths(args):
    """What the guard compares (marco_asp/io/guard.py): the outputs and every input."""
    return paths.outputs(args, "json", "render"), paths.map_input(args.map) + paths.rule_inputs(
        args
    )


def run(args) -> int:
    config = follower_config(args, cache=False)
    text = text_argument(args.text)
    m = load_map(args.map)
    place = m.resolve_place(args.start)
    follower = AspFollower(config)
    planner = follower.planner(m)  # the rule files are read (a broken one said) first
    follower.start_solver(planner)  # it analyses the rules while the text is parsed
    # stdout carries one thing: the JSON (--json -) or the picture (--render -), else the
    # facts (--facts), else the plan
    facts_out = result_stream(json=args.json, render=args.render)
    out = sys.stderr if args.facts else facts_out

    def say(line: str = "") -> None:
        print(line, file=out)

    record = {
        "run": config.provenance("asp"),
        "map": m.name,
        "map_file": os.path.abspath(m.source) if m.source else None,
        "text": text,
        "start": {"place": list(place), "heading": args.heading},
    }

    def finish(rc: int, **fields) -> int:
        record.update(fields)
        record["exit_status"] = rc
        if args.json:
            write_json_output(args.json, record)
        return rc

    parsed = follower.parse(text)
    for warning in parsed.warnings:
        note(f"note: {warning}")
    if args.facts:
        print("% facts passed to clingo: the instruction facts (docs/facts.md) ...", file=facts_out)
        print(parsed.facts_text().rstrip(), file=facts_out)
        print(
            "% ... the start pose, start(P,H), an external set per start heading, and the map",
            file=facts_out,
        )
        print(
            "% facts, from which world.lp, perception.lp and routes.lp are grounded once per map",
            file=facts_out,
        )
        print(facts_text(map_facts(m)).rstrip(), file=facts_out)
    if not any(r.steps for sm in parsed.sentences for r in sm.readings):
        note(
            "marco-asp: nothing to follow: "
            + (
                "the text is empty"
                if not text.strip()
                else "no sentence of the text gives a step to carry out"
            )
        )
        return finish(1, plan=None, outcome=None)
    # the follower interface: plan (the best start heading where it is unknown), replay
    outcome = follower.follow_from(m, parsed, place, args.heading)
    start, plan = outcome.start, outcome.plan
    # said once the modules have been read and grounded: a broken one is the only line
    announce_user_modules(planner.files, args.rules)
    record["start"]["chosen_heading"] = start.heading
    if args.heading is None:
        note(
            f"note: start heading unknown: starting at {start}, the heading that fits the text best"
        )
    if not plan.ok:
        note(f"marco-asp: no plan: {plan.reason}")
        return finish(1, plan=plan_json(plan), outcome=None)
    plan_record = plan_json(plan, outcome.cost_by_level)
    if not plan.steps:
        note("marco-asp: nothing to follow: the plan has no steps (is steps.lp left out?)")
        return finish(1, plan=plan_record, outcome=None)
    say(f"plan ({plan.status}, cost {cost_text(plan.cost, planner.files)}):")
    for line in outcome.details["plan"]:
        say(line)
    say(
        "actions: "
        + " ".join(
            a["action"] + (f"[{a['implicit']}]" if a["implicit"] else "") for a in outcome.actions
        )
    )
    where = m.position_of(outcome.final.place)
    say(f"final pose: {outcome.final}" + (f" (position {where})" if where else ""))
    say("goal declared" if outcome.declared else "goal not declared")
    if outcome.error:
        note(f"marco-asp: error while carrying out the plan: {outcome.error}")
    if args.render:
        poses = [tuple(a["from"]) for a in outcome.actions] + [tuple(pose_json(outcome.final))]
        write_text_atomic(
            args.render, render_svg(m, [role_trace(poses, "follower")], title=text[:80])
        )
        note(f"wrote {args.render}")
    return finish(
        0 if not outcome.error else 1,
        plan=plan_record,
        outcome={
            "actions": outcome.actions,
            "final": pose_json(outcome.final),
            "position": where,
            "declared": outcome.declared,
            "error": outcome.error,
            "verified": outcome.details.get("verified"),
        },
    )
