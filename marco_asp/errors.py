"""Errors that reach the user as one clear line (no traceback).

Every error raised for bad input is a :class:`MarcoError` whose message names what is
wrong and where (file, line, element or word).  The CLI prints it as
``marco-asp: error: <message>`` and exits with status 2.
"""


class MarcoError(Exception):
    """Bad input or an impossible request, reported to the user in one line."""


def one_line(message: str) -> str:
    """``message`` as the one line the CLI prints: a line break or other control
    character that a quoted input brought in is shown escaped (``\\n``), so the error
    stays one line whatever the input."""
    return "".join(ch if ch.isprintable() else ascii(ch)[1:-1] for ch in message.strip())


def exception_line(exc: BaseException) -> str:
    """An exception that escaped a run as one line: its type and the first line of its
    message (``ValueError: bad value``), as a run's record and the solver process report
    it."""
    text = str(exc).strip().splitlines()
    return f"{type(exc).__name__}: {text[0] if text else ''}".rstrip(": ")


class MapError(MarcoError):
    """A map file that cannot be read or is malformed."""


class CorpusError(MarcoError):
    """A corpus file or entry that cannot be read."""


class IllegalMove(MarcoError):
    """A simple action that the simulator refuses (e.g. travel into a wall)."""
