"""Helpers for the ASP rule tests: ground modules over a map directly with clingo,
and write instruction facts (docs/facts.md) tersely.

``atoms`` runs the named modules (files under ``marco_asp.ASP_DIR``) over the map
facts plus any extra facts and returns the single model's atoms as strings, so a
test can ask whether ``ahead(p(0,0),90,2,p(2,0))`` is derived.  The world,
perception and views modules are stratified, so there is exactly one model.
"""

from __future__ import annotations

import clingo

from marco_asp import ASP_DIR
from marco_asp.solving.facts import facts_text, map_facts

#: Module tests read objects strictly (a chair is only a chair); asp/fuzzy.lp, which lets
#: one seat stand for another, has its own test (tests/test_asp_fuzzy.py).
STRICT = ("fuzzy",)

#: a rule module only a time limit can end: pigeon-hole, 12 pigeons in 11 holes, has no
#: answer set, and no CDCL solver proves it in less than minutes
PIGEONS = "1 { nest(P,H) : H = 1..11 } 1 :- P = 1..12.\n:- nest(P,H), nest(Q,H), P < Q.\n"


def atoms(m, modules=("world", "perception"), extra: str = "") -> set[str]:
    ctl = clingo.Control(["--models=0", "-Wnone"])
    ctl.add("base", [], facts_text(map_facts(m)))
    ctl.add("base", [], extra)
    for name in modules:
        ctl.add("base", [], (ASP_DIR / f"{name}.lp").read_text(encoding="utf-8"))
    ctl.ground([("base", [])])
    models = []
    with ctl.solve(yield_=True) as handle:
        for model in handle:
            models.append({str(s) for s in model.symbols(atoms=True)})
    assert len(models) == 1, f"want one model, got {len(models)}"
    return models[0]


def p(place) -> str:
    return f"p({place[0]},{place[1]})"


#: the view a test's conditions describe (``V`` in them)
VIEW = "v(1,1,1)"


def view_holds(m, modules, conds: str, place, heading) -> bool:
    """Whether the view of ``conds`` (written with ``V``) holds at the pose on map ``m``,
    with ``modules`` grounded over it (views.lp among them)."""
    facts = f"view({VIEW}). " + conds.replace("V", VIEW)
    return f"holds({VIEW},{p(place)},{heading})" in atoms(m, modules, facts)


def one_step(kind: str, args: str = "", views: dict | None = None) -> str:
    """Facts of a one-sentence, one-reading, one-step instruction.

    ``args`` are extra facts about ``K`` (written with the literal ``K``), ``views``
    maps a view number J to its conditions, e.g. {1: "sees(V,obj(chair),here)"}
    (``V`` stands for ``v(1,1,J)``).
    """
    k = "s(1,1,1)"
    text = f"sentence(1). reading(1,1,0). step({k},{kind}). " + args.replace("K", k)
    for j, conds in (views or {}).items():
        v = f"v(1,1,{j})"
        text += f" view({v}). " + conds.replace("V", v)
    return text + "\n"
