"""Errors that reach the user as one clear line (no traceback).

Every error raised for bad input is a :class:`MarcoError` whose message names what is
wrong and where (file, line, element or word).  The CLI prints it as
``marco-asp: error: <message>`` and exits with status 2.
"""


class MarcoError(Exception):
    """Bad input or an impossible request, reported to the user in one line."""


class MapError(MarcoError):
    """A map file that cannot be read or is malformed."""


class CorpusError(MarcoError):
    """A corpus file or entry that cannot be read."""


class IllegalMove(MarcoError):
    """A simple action that the simulator refuses (e.g. travel into a wall)."""
