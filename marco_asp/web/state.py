"""The page's whole state, as URL query parameters: a link reproduces a route.

=============  =====================================================================
parameter      meaning
=============  =====================================================================
``map``        map name (shipped, or from ``--maps DIR``); default ``demo``
``start``      named position (``1``) or place (``7,0``), as ``follow --start``
``heading``    ``0``, ``90``, ``180``, ``270``, or ``unknown`` (left out: unknown; the
               heading search of ``follow`` without ``--heading``)
``text``       the route instruction
``variant``    named set of rule modules (``asp/variants.yaml``); default ``full``
``without``    a rule module switched off, by its file stem as ``follow --without``
               (``infer_turn``); repeatable
``mode``       ``joint`` (default) or ``stepwise``
``compare``    ``1``: follow the text with a second setting too, side by side
``b_variant``, ``b_without``, ``b_mode``: that second setting (side B)
=============  =====================================================================

An unknown parameter, a parameter given twice that takes one value, or a value out of
range is a request error naming it (a typo such as ``witout=`` must not be ignored).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from urllib.parse import urlencode

from ..errors import MarcoError
from ..io.limits import MAX_BYTES, trim
from ..world.maps import HEADINGS

MODES = ("joint", "stepwise")
#: parameters taking one value, and their defaults
SINGLE = {
    "map": "demo",
    "start": "",
    "heading": "unknown",
    "text": "",
    "variant": "full",
    "mode": "joint",
    "compare": "",
    "b_variant": "full",
    "b_mode": "joint",
}
#: parameters that may repeat
MULTI = ("without", "b_without")
#: longest start accepted ("12,34" or a position number: far less)
MAX_START = 40
#: longest variant or module name accepted
MAX_NAME = 64


@dataclass(frozen=True)
class Setting:
    """Which rules follow the text: a variant, modules switched off, the mode."""

    variant: str = "full"
    without: tuple[str, ...] = ()
    mode: str = "joint"

    def label(self) -> str:
        """ "full", "full without infer_turn", "explicit_only, stepwise"."""
        text = self.variant + (" without " + ", ".join(self.without) if self.without else "")
        return text + (f", {self.mode}" if self.mode != "joint" else "")


@dataclass
class PageState:
    map: str = "demo"
    start: str = ""
    heading: int | None = None
    text: str = ""
    a: Setting = field(default_factory=Setting)
    compare: bool = False
    b: Setting = field(default_factory=Setting)

    def sides(self) -> list[tuple[str, Setting]]:
        """("A", setting) and, when comparing, ("B", setting)."""
        return [("A", self.a)] + ([("B", self.b)] if self.compare else [])

    def query_pairs(self) -> list[tuple[str, str]]:
        """The state as query parameters, defaults left out (the link of this page)."""
        pairs = [("map", self.map)]
        if self.start:
            pairs.append(("start", self.start))
        pairs.append(("heading", "unknown" if self.heading is None else str(self.heading)))
        if self.text:
            pairs.append(("text", self.text))
        pairs += _setting_pairs("", self.a)
        if self.compare:
            pairs.append(("compare", "1"))
            pairs += _setting_pairs("b_", self.b)
        return pairs

    def query(self) -> str:
        return urlencode(self.query_pairs())


def _setting_pairs(prefix: str, s: Setting) -> list[tuple[str, str]]:
    pairs = []
    if s.variant != "full":
        pairs.append((prefix + "variant", s.variant))
    pairs += [(prefix + "without", m) for m in s.without]
    if s.mode != "joint":
        pairs.append((prefix + "mode", s.mode))
    return pairs


def parse_state(args) -> PageState:
    """The state of a request's query (a MultiDict: ``getlist``); MarcoError naming the
    parameter and what is wrong with it."""
    for key in args:
        if key not in SINGLE and key not in MULTI:
            raise MarcoError(
                f"unknown URL parameter {trim(key)} (known: "
                f"{', '.join(list(SINGLE) + list(MULTI))})"
            )
    values = {}
    for key, default in SINGLE.items():
        given = args.getlist(key)
        if len(given) > 1:
            raise MarcoError(f"URL parameter {key} is given {len(given)} times; it takes one value")
        values[key] = given[0] if given else default
    text = values["text"]
    size = len(text.encode("utf-8", "surrogatepass"))
    if size > MAX_BYTES["text"]:
        raise MarcoError(
            f"text: {size} bytes is longer than the {MAX_BYTES['text']} allowed"
            " for an instruction text"
        )
    start = values["start"].strip()
    if len(start) > MAX_START:
        raise MarcoError(f"start {trim(start)} is neither a named position nor a place 'x,y'")
    return PageState(
        map=values["map"].strip() or "demo",
        start=start,
        heading=_heading(values["heading"]),
        text=text,
        a=_setting(args, values, ""),
        compare=_flag(values["compare"]),
        b=_setting(args, values, "b_"),
    )


def _heading(value: str) -> int | None:
    v = value.strip().lower()
    if v in ("", "unknown"):
        return None
    if v.lstrip("-").isdigit() and len(v) < 5 and int(v) in HEADINGS:
        return int(v)
    raise MarcoError(
        f"heading {trim(value)} is not one of {', '.join(map(str, HEADINGS))} or unknown"
    )


def _flag(value: str) -> bool:
    v = value.strip().lower()
    if v in ("", "0", "off", "no"):
        return False
    if v in ("1", "on", "yes"):
        return True
    raise MarcoError(f"compare {trim(value)}: want 1 or 0")


def _setting(args, values, prefix: str) -> Setting:
    variant = values[prefix + "variant"].strip() or "full"
    mode = values[prefix + "mode"].strip() or "joint"
    if mode not in MODES:
        raise MarcoError(f"{prefix}mode {trim(mode)} is not one of {', '.join(MODES)}")
    without = []
    for name in args.getlist(prefix + "without"):
        name = name.strip()
        if name and name not in without:
            without.append(name)
    for name in [variant, *without]:
        if len(name) > MAX_NAME:
            raise MarcoError(f"{trim(name)} is too long for a variant or module name")
    return Setting(variant=variant, without=tuple(without), mode=mode)
