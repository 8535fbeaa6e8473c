"""Evaluation items compared across ways of running: what must be identical."""

from __future__ import annotations

import json


def comparable(items):
    """Items without the timings (ms per run, the planner's *_ms), which differ between
    any two runs, and the size of the batch a plan came from (local groups and cluster
    batches differ); everything else must be identical."""
    out = []
    for it in items:
        runs = [
            {
                k: (
                    {dk: dv for dk, dv in v.items() if not dk.endswith("_ms") and dk != "batch"}
                    if k == "details"
                    else v
                )
                for k, v in r.items()
                if k != "ms"
            }
            for r in it["runs"]
        ]
        out.append({**it, "runs": runs})
    return json.loads(json.dumps(out))


def tied_runs(items) -> int:
    """Runs whose plan was chosen among several equally good ones."""
    return sum(r["details"].get("optimal_plans", 0) > 1 for it in items for r in it["runs"])


def plan_key(plan):
    """What two plans of one text must share to be the same plan: all but the timings
    (ground_ms, solve_ms) and the bookkeeping of the solve (its reason, the tie counts)."""
    return (plan.status, plan.final, plan.chosen, plan.declared, plan.cost, plan.steps)
