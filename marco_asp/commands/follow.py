"""``marco-asp follow``: follow one route instruction on a map and print the plan."""

from __future__ import annotations

HELP = "follow a route instruction on a map: print the plan, the final pose and the goal"


def add_arguments(parser) -> None:
    parser.add_argument("text", metavar="TEXT", help="the route instruction")
    parser.add_argument("--map", required=True, metavar="MAP", help="map file (.yaml or SAIL .xml)")
    parser.add_argument("--start", required=True, metavar="POS",
                        help="named position (4) or place (3,5)")
    parser.add_argument("--heading", type=int, choices=(0, 90, 180, 270),
                        help="start heading; unknown when left out: the follower looks"
                             " around and starts facing the way that fits the text best")
    parser.add_argument("--variant", default="full", metavar="NAME",
                        help="named set of rule modules (asp/variants.yaml)")
    parser.add_argument("--without", action="append", default=[], metavar="MODULE",
                        help="leave a rule module out (repeatable)")
    parser.add_argument("--rules", metavar="DIR", help="folder of edited rule modules")
    parser.add_argument("--mode", choices=("joint", "stepwise"), default="joint")
    parser.add_argument("--time-limit", type=float, default=10.0, dest="time_limit",
                        metavar="SECONDS", help="time limit per solve (default 10)")
    parser.add_argument("--facts", action="store_true", help="print the facts passed to clingo")
    from .evaluate import add_front_end_arguments

    add_front_end_arguments(parser)
    parser.add_argument("--render", metavar="OUT.svg", help="draw the walk on the map")


def run(args) -> int:
    from ..followers.asp import AspFollower, plan_lines
    from ..maps import load_map
    from ..simulator import Pose

    from ..atomic import check_output
    from ..limits import check_time_limit

    check_time_limit(args.time_limit)
    check_output(args.render, "--render", inputs=[args.map])
    m = load_map(args.map)
    place = m.resolve_place(args.start)
    follower = AspFollower(variant=args.variant, without=args.without, rules=args.rules,
                           mode=args.mode, time_limit=args.time_limit, cache=False,
                           front_end=args.front_end, crf_model=args.crf_model)
    planner = follower.planner(m)
    parsed = follower.parse(args.text)
    for warning in parsed.warnings:
        print(f"note: {warning}")
    if args.facts:
        from ..facts import facts_text, map_facts

        print("% facts passed to clingo: the instruction facts (docs/facts.md) ...")
        print(parsed.facts_text().rstrip())
        print("% ... the start pose, start(P,H), an external set per start heading, and the map")
        print("% facts, from which world.lp and perception.lp are grounded once per map")
        print(facts_text(map_facts(m)).rstrip())
    headings = [args.heading] if args.heading is not None else [0, 90, 180, 270]
    best = None
    for h in headings:
        start = Pose(place, h)
        plan = planner.solve(parsed, start, args.mode)
        rank = (not plan.ok, plan.cost)
        if best is None or rank < best[0]:
            best = (rank, start, plan)
    _, start, plan = best
    if args.heading is None:
        print(f"start heading unknown: starting at {start}, the heading that fits the text best")
    if not plan.ok:
        print(f"no plan: {plan.reason}")
        return 1
    print(f"plan ({plan.status}, cost {plan.cost}):")
    sentences = {s.index: s.text for s in parsed.sentences}
    for line in plan_lines(plan, sentences):
        print(line)
    outcome = follower.carry_out(planner, parsed, plan, start)
    print("actions: " + " ".join(
        a["action"] + (f"[{a['implicit']}]" if a["implicit"] else "") for a in outcome.actions))
    where = m.position_of(outcome.final.place)
    print(f"final pose: {outcome.final}" + (f" (position {where})" if where else ""))
    print("goal declared" if outcome.declared else "goal not declared")
    if outcome.error:
        print(f"error: {outcome.error}")
    if args.render:
        from ..render import Trace, render_svg
        from ._output import write_text_atomic

        poses = [tuple(a["from"]) for a in outcome.actions] + \
            [(outcome.final.place[0], outcome.final.place[1], outcome.final.heading)]
        write_text_atomic(args.render, render_svg(m, [Trace(poses=poses, label="follower")],
                                                  title=args.text[:80]))
        print(f"wrote {args.render}")
    return 0 if not outcome.error else 1
