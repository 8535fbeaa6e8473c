"""nltk, imported without the scientific packages it only tries.

Importing any part of nltk runs nltk's ``__init__``, which imports nearly all of nltk;
a few of its modules try scipy (``fisher_exact``, ``betai``, Gale-Church's normal
distribution) and sklearn on the way, each inside ``try/except ImportError``.  The
front end uses none of them, yet scipy.stats alone took 0.5 s of nltk's 0.7 s import
on this machine, paid by every ``follow`` and by every evaluation worker; numpy,
tried the same way, only for ``nltk.cluster`` and ALINE's alignment, took 0.1 s more.
So nltk is imported once with those packages hidden (``None`` in ``sys.modules`` makes
their import raise ImportError, which nltk catches); afterwards they import as usual,
for whoever wants them.
"""

from __future__ import annotations

import sys

#: packages nltk tries at import and the front end does not need (numpy is imported
#: later, as usual, where the experiments' statistics want it)
OPTIONAL = ("scipy", "sklearn", "numpy")


def import_nltk():
    """The nltk package, imported (once) without :data:`OPTIONAL`."""
    if "nltk" in sys.modules:
        return sys.modules["nltk"]
    hidden = [name for name in OPTIONAL if name not in sys.modules]
    for name in hidden:
        sys.modules[name] = None
    try:
        import nltk
    finally:
        for name in hidden:
            if name in sys.modules and sys.modules[name] is None:
                del sys.modules[name]
    return nltk
