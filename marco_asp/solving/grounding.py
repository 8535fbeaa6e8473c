"""Grounding: rule files parsed once, facts as one statement, a program grounded with
the planner's clingo options, and the static world grounded once per map.

Facts cross to clingo as symbols (:mod:`marco_asp.solving.facts`), added through the
program builder; nothing is formatted as text and parsed again on the way.

* Each rule file is parsed once per process (into clingo's AST, by content digest)
  and its statements are handed to every new grounding.
* The static modules (world, perception, routes) are grounded once per map and rule
  content; their atoms become facts for every later solve ("static facts grounded
  once"), those of the predicates the other modules read (a static module's helper
  predicates, and the map facts only the static modules read, are not handed on).
"""

from __future__ import annotations

import hashlib
import re
import sys
from dataclasses import dataclass
from pathlib import Path

import clingo
from clingo import ast

from ..errors import MarcoError
from ..package import ASP_DIR
from .bounded import interruptible
from .clingo_messages import explain
from .pruning import Sig
from .rules import check_syntax, included_files, rule_text

# core-guided optimisation (usc,oll) proves these plans optimal several times faster than
# the default model-guided search (measured on the slowest corpus paragraphs).  clingo's
# warnings stay on (the planner shows each once; its info messages, about atoms no rule
# defines, only for a user's module: _Messages), except "operation undefined": a rule
# that takes the #min of a set the grounder cannot yet know to be non-empty has a ground
# instance with #sup that no model can make true, and clingo says so for each (the
# modules' #min are guarded by an element, but a user's edit need not be).
#
# ``optN`` with ``--project=show``: after the optimum is proven, clingo enumerates every
# optimal model projected on the shown atoms (the plans), so that the planner can take
# the canonical one (:mod:`marco_asp.solving.canonical`); on the development corpus this costs
# nothing measurable (one paragraph run in nine has more than one optimal plan).
CLINGO_ARGS = [
    "--opt-mode=optN",
    "--project=show",
    "--opt-strategy=usc,oll",
    "-Wno-operation-undefined",
    "--models=0",
]

#: options that clingo takes more than once, adding up (``-W``: the warnings switched
#: off): a user's is added to the planner's, not put in its place
_COMPOSING = ("-W", "--warn")
#: a short spelling of one of the planner's options
_ALIASES = {"-n": "--models"}


def _option_name(arg: str) -> str:
    """``--opt-strategy=bb`` -> ``--opt-strategy``; ``-n5`` -> ``--models``; ``-Wnone`` -> ``-W``."""
    if arg.startswith("--"):
        return arg.split("=", 1)[0]
    return _ALIASES.get(arg[:2], arg[:2])


def clingo_options(user=()) -> list[str]:
    """The options of a Control: the planner's (:data:`CLINGO_ARGS`), then the user's
    (``--clingo-arg``).  A user's option replaces the planner's of the same name:
    clingo refuses most options given twice, and what the user asks for wins
    (``--clingo-arg=--opt-strategy=bb`` searches model-guided instead of core-guided)."""
    user = list(user)
    replaced = {_option_name(a) for a in user} - set(_COMPOSING)
    return [a for a in CLINGO_ARGS if _option_name(a) not in replaced] + user


#: clingo's warnings already shown in this process
_SHOWN: set[str] = set()
#: clingo's info messages about the shipped modules, collected here instead of shown
#: (at most MAX_COLLECTED, each once): "atom does not occur in any rule head" and "no
#: atoms over signature" say which predicates a variant leaves undefined
#: (explicit_only, --without), which the modules allow for (defined.lp), not that
#: anything is wrong.  One about a user's file (--rules DIR) is shown: there an atom
#: no rule defines is most often a typo.
_COLLECTED: list[str] = []
MAX_COLLECTED = 200
#: where a clingo message says it is: "FILE:LINE:COL[-...]: LEVEL: ..."
_WHERE = re.compile(r"^(?P<file>.+?):\d+:\d+(?:-[\d:]+)?: (?P<level>info|warning|error):")


def clingo_messages() -> list[str]:
    """The info messages clingo gave in this process about the shipped modules, not shown."""
    return list(_COLLECTED)


def _is_info(code, message: str) -> bool:
    where = _WHERE.match(message)
    return code == clingo.MessageCode.AtomUndefined or bool(where and where["level"] == "info")


def _about_a_users_file(message: str) -> bool:
    """Whether the message names a rule file outside the shipped modules' folder."""
    where = _WHERE.match(message)
    if not where:
        return False
    path = Path(where["file"])
    return path.is_file() and path.resolve().parent != ASP_DIR.resolve()


class _Messages:
    """Collects clingo's messages so that a rule-file error becomes one clear line; a
    warning (not an error) is shown on stderr, once per process, and an info message
    only when it is about a user's file (else it is collected: clingo_messages)."""

    def __init__(self, quiet: bool = False):
        self.lines: list[str] = []
        self.quiet = quiet

    def __call__(self, code, message):
        message = message.strip()
        self.lines.append(message)
        if self.quiet or "error" in message or message in _SHOWN:
            return
        _SHOWN.add(message)
        if _is_info(code, message) and not _about_a_users_file(message):
            if len(_COLLECTED) < MAX_COLLECTED:
                _COLLECTED.append(message)
            return
        print(f"marco-asp: clingo: {message}", file=sys.stderr, flush=True)

    def first_error(self) -> str:
        for line in self.lines:
            if "error" in line:
                return line.splitlines()[0]
        return self.lines[0].splitlines()[0] if self.lines else "unknown clingo error"


# -- rule files, parsed once --------------------------------------------------------------


@dataclass(frozen=True)
class RuleFile:
    """A rule module parsed into clingo's AST: its path, content digest and statements."""

    path: Path
    digest: str
    statements: tuple
    #: the files it ``#include``s (rules.included_files), whose changes it follows too
    includes: tuple[Path, ...] = ()


_PARSED: dict[tuple[str, str], RuleFile] = {}
_BY_STAT: dict[str, tuple[tuple, RuleFile]] = {}


def _stamp(paths) -> tuple:
    """(modification time, size) of each file: a change to any of them is a new parse."""
    out = []
    for p in paths:
        st = Path(p).stat()
        out.append((st.st_mtime_ns, st.st_size))
    return tuple(out)


def rule_file(path) -> RuleFile:
    """The rule file at ``path``, parsed (once per process for each content; the file
    is read again only when its size or modification time changes)."""
    path = Path(path)
    hit = _BY_STAT.get(str(path))
    try:
        if hit is not None and hit[0] == _stamp([path, *hit[1].includes]):
            return hit[1]
        _stamp([path])
    except OSError as exc:
        raise MarcoError(f"{path}: cannot read: {exc.strerror}") from None
    text = rule_text(path)
    includes = tuple(included_files(path))
    h = hashlib.sha256(text.encode("utf-8"))
    for inc in includes:  # an edited #include'd file is a new parse, and a new digest
        h.update(b"\0" + rule_text(inc).encode("utf-8"))
    digest = h.hexdigest()
    try:
        stamp = _stamp([path, *includes])
    except OSError as exc:
        raise MarcoError(f"{path}: cannot read: {exc.strerror}") from None
    key = (str(path), digest)
    if key not in _PARSED:
        msgs = _Messages()
        statements: list = []
        try:
            # parsed from the file (not the text read above) so that clingo's messages
            # name the file and its lines
            ast.parse_files([str(path)], statements.append, logger=msgs, message_limit=20)
        except RuntimeError:
            check_syntax([path])  # the one-line "FILE: line N: ..." of a syntax error
            raise MarcoError(f"{path}: {msgs.first_error()}") from None
        _PARSED[key] = RuleFile(path, digest, tuple(statements), includes)
    _BY_STAT[str(path)] = (stamp, _PARSED[key])
    return _PARSED[key]


def rules_digest(files) -> str:
    """One digest of rule files' names and contents (for caching)."""
    h = hashlib.sha256()
    for rf in files:
        h.update(rf.path.name.encode() + b"\0" + rf.digest.encode() + b"\n")
    return h.hexdigest()


FACTS_AT = ast.Location(ast.Position("<facts>", 1, 1), ast.Position("<facts>", 1, 1))


class Facts:
    """Ground facts ready for a grounding: one statement that states them all (a pool
    of their symbols, which the grounder unpools).  Measured on the Grid map's 2171
    static atoms, a pool is added and grounded in about 3 ms, the same atoms through
    the backend (two Python calls per atom) in about 25 ms, as program text in 75 ms."""

    def __init__(self, symbols):
        self.symbols = tuple(symbols)
        self.statement = (
            None
            if not self.symbols
            else ast.Rule(
                FACTS_AT,
                ast.Literal(
                    FACTS_AT,
                    ast.Sign.NoSign,
                    ast.SymbolicAtom(
                        ast.Pool(
                            FACTS_AT, [ast.SymbolicTerm(FACTS_AT, sym) for sym in self.symbols]
                        )
                    ),
                ),
                [],
            )
        )


def external(sym: clingo.Symbol):
    """The statement ``#external sym. [free]``: left open, so that each solve assumes its
    value (the planner's start poses: setting an external after a solve makes clingo
    update the program, an assumption does not)."""
    return ast.External(
        FACTS_AT,
        ast.SymbolicAtom(ast.SymbolicTerm(FACTS_AT, sym)),
        [],
        ast.SymbolicTerm(FACTS_AT, clingo.Function("free")),
    )


def ground_program(facts, rules, externals=(), clingo_args=(), quiet=False) -> clingo.Control:
    """A Control (with the planner's options and ``clingo_args``) with ``facts``
    (:class:`Facts`), ``externals`` (symbols, left open: :func:`external`) and the ``rules``
    (RuleFiles, as parsed) added in this order, and the base program grounded.
    ``quiet``: clingo's warnings are not shown (a program made from the rule files,
    whose messages would not name them as the user wrote them)."""
    msgs = _Messages(quiet)
    try:
        ctl = clingo.Control(clingo_options(clingo_args), logger=msgs, message_limit=20)
    except RuntimeError as exc:
        raise MarcoError(
            f"--clingo-arg {' '.join(clingo_args)}: clingo refuses it: {exc}"
        ) from None
    with ast.ProgramBuilder(ctl) as builder:
        for part in facts:
            if part.statement is not None:
                builder.add(part.statement)
        for sym in externals:
            builder.add(external(sym))
    for rf in rules:
        try:
            with ast.ProgramBuilder(ctl) as builder:
                for stm in rf.statements:
                    builder.add(stm)
        except RuntimeError:
            raise MarcoError(explain(msgs.lines, None)) from None
    try:
        ctl.ground([("base", [])])
    except RuntimeError:
        raise MarcoError("grounding failed: " + explain(msgs.lines, None)) from None
    return ctl


# -- the map, once -------------------------------------------------------------------------

_STATIC_CACHE: dict[tuple, tuple] = {}


def map_digest(map_symbols) -> str:
    """Content digest of a map as the rules see it (its facts)."""
    h = hashlib.sha256()
    for sym in map_symbols:
        h.update(str(sym).encode() + b"\n")
    return h.hexdigest()


def static_atoms(map_symbols, digest: str, files, map_name: str = "", clingo_args=()) -> tuple:
    """The atoms of the static modules over the map (the map facts included), grounded
    once per map, rule content and clingo options."""
    key = (digest, rules_digest(files), tuple(clingo_args))
    if key not in _STATIC_CACHE:

        def ground_and_solve() -> tuple | None:
            ctl = ground_program([Facts(map_symbols)], files, clingo_args=clingo_args)
            with ctl.solve(yield_=True) as handle:
                for model in handle:
                    return tuple(model.symbols(atoms=True))
            return None

        # in a thread, so that Ctrl-C is honoured while clingo grounds a large map
        atoms = interruptible(ground_and_solve)
        if atoms is None:  # an empty world would give "optimal" empty plans: say so
            raise MarcoError(
                f"the static modules ({', '.join(f.path.name for f in files)}) have no"
                f" answer set on map {map_name}: the world is unsatisfiable"
            )
        _STATIC_CACHE[key] = atoms
    return _STATIC_CACHE[key]


#: (the atoms' identity, the wanted predicates) -> (the atoms, their parts).  By identity:
#: hashing a map's 16,000-19,000 static atoms for each look-up cost more than the rest
#: of the split; the atoms are kept in the entry, so their identity stays theirs
_STATIC_PARTS: dict[tuple, tuple[tuple, dict[Sig, Facts]]] = {}


def static_parts(atoms: tuple, wanted: set[Sig]) -> dict[Sig, Facts]:
    """The static ``atoms`` of the ``wanted`` predicates, one :class:`Facts` per
    predicate (made once per process): a static module's helper predicates
    (routes.lp's walks of every length), and map facts only the static modules read,
    are left out of every grounding, where no rule could read them."""
    key = (id(atoms), frozenset(wanted))
    hit = _STATIC_PARTS.get(key)
    if hit is None or hit[0] is not atoms:
        by_sig: dict[Sig, list] = {}
        names = {name for name, _ in wanted}
        for sym in atoms:
            # the name first: most atoms are helpers of the static modules, and a
            # symbol's arguments are a list made for each asking
            name = sym.name
            if name in names:
                sig = (name, len(sym.arguments))
                if sig in wanted:
                    by_sig.setdefault(sig, []).append(sym)
        hit = _STATIC_PARTS[key] = (
            atoms,
            {sig: Facts(syms) for sig, syms in sorted(by_sig.items())},
        )
    return hit[1]
