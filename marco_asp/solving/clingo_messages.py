"""clingo's error messages made to name the user's file.

Rule modules reach clingo as text (``Control.add``), so clingo calls every one of them
``<block>`` and an unsafe variable is reported as ``<block>:1:1-15: error: unsafe
variables in:`` with the variable on a second line.  :func:`explain` gives the whole
message, every ``<block>`` replaced by the file it came from (the line numbers are the
file's own: a module is added whole), so an edited rule points at its file and line.
"""

from __future__ import annotations

import clingo

#: the base program clingo's rewriting adds to rule bodies: noise to a reader
_NOISE = ("[#inc_base];", "[#inc_base]", "#inc_base;")


def tidy(message: str, name: str | None) -> str:
    """One clingo message, ``<block>`` replaced by ``name``, its lines kept."""
    lines = []
    for line in message.strip().splitlines():
        for noise in _NOISE:
            line = line.replace(noise, "")
        if name:
            line = line.replace("<block>", name)
        lines.append(line.rstrip())
    return "\n  ".join(lines)


def culprit(parts: list[tuple[str, str]], args: list[str] | None = None) -> str | None:
    """The name of the first part that fails to ground on its own, else None.

    Unsafe variables and similar errors belong to one rule, so grounding each part
    alone (cheap: alone, a module has no facts to instantiate) finds its file."""
    for name, text in parts:
        ctl = clingo.Control(
            ["-Wnone"] + [a for a in (args or []) if a.startswith("--const")],
            logger=lambda code, message: None,
        )
        try:
            ctl.add("base", [], text)
            ctl.ground([("base", [])])
        except RuntimeError:
            return name
    return None


def explain(messages: list[str], name: str | None) -> str:
    """The error messages (all of them, errors first) with ``<block>`` named."""
    errors = [m for m in messages if "error" in m] or messages
    if not errors:
        return "unknown clingo error"
    return "\n  ".join(tidy(m, name) for m in errors)
