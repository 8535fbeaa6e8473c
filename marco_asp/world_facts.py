"""Map facts for the rules (schema: docs/facts.md)."""

from __future__ import annotations

from .maps import HEADINGS, Map, Place

ROTATIONS = {"none": 0, "right": 90, "around": 180, "left": 270}


def place_term(p: Place) -> str:
    return f"p({p[0]},{p[1]})"


def map_facts(m: Map) -> str:
    lines = [f"heading({h})." for h in HEADINGS]
    lines += [f"rotate({h},{d},{(h + r) % 360})." for h in HEADINGS for d, r in ROTATIONS.items()]
    for p, obj in sorted(m.places.items()):
        lines.append(f"place({place_term(p)}).")
        if obj:
            lines.append(f"object({place_term(p)},{obj}).")
    for p in sorted(m.places):
        for h in HEADINGS:
            q = m.neighbour(p, h)
            if q is None:
                continue
            seg = m.segment(p, q)
            lines.append(f"link({place_term(p)},{h},{place_term(q)}).")
            lines.append(f"floor({place_term(p)},{place_term(q)},{seg.floor}).")
            if seg.picture:
                lines.append(f"picture({place_term(p)},{place_term(q)},{seg.picture}).")
    return "\n".join(lines) + "\n"
