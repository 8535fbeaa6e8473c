"""A helper shared by the language tests: the steps the front end makes of a text."""

from marco_asp.language import parse_text


def steps_of(text, reading=0):
    """[(kind, {arg: value-or-atoms})] of each sentence's reading ``reading``; a view's
    atoms are written (polarity, what as ASP text, where): ("sees", "floor(blue)", "front")."""
    out = []
    for sm in parse_text(text).sentences:
        if len(sm.readings) <= reading:
            out.append(None)
            continue
        out.append(
            [
                (s.kind, {k: (_atoms(v) if hasattr(v, "atoms") else v) for k, v in s.args.items()})
                for s in sm.readings[reading].steps
            ]
        )
    return out


def _atoms(view):
    return tuple((pol, str(what), where) for pol, what, where in view.atoms)


def follow(planner, text, start):
    """The plan ``planner`` makes for ``text`` (front end and rules) from pose ``start``."""
    return planner.solve(parse_text(text), start)
