"""Corpus loaders: SAIL XML files (paragraphs, single sentences) and Oracle traces.

Both formats become :class:`Instruction` records; ``../shared/corpus/README.md``
describes the formats and the scoring protocol.  Every malformed entry raises
:class:`~marco_asp.errors.CorpusError` with one line ``FILE: entry ID: what is wrong``.

The gold path (:attr:`Instruction.path`) is kept for scoring and for the ``gold``
follower only; no other follower may read it.
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

from ..errors import CorpusError, MarcoError
from ..io.limits import MAX_COORDINATE, read_bytes, read_text, trim
from .maps import HEADINGS, MAP_NAME_RE, Map, find_map

Place = tuple[int, int]
GoldPose = tuple[int, int, int]

#: director, map, start and end position from a SAIL / Oracle name such as
#: "Cleaned-WLH_Grid0_4_7_Dirs_1.txt" or "WLH_L0_5_4_Dirs_1"
_NAME_RE = re.compile(
    r"^(?:Cleaned-)?(?P<director>[A-Za-z]+)_(?P<map>[A-Za-z]+)\d*"
    r"_(?P<start>\d+)_(?P<end>\d+)_"
)
_TUPLE_RE = re.compile(r"\(\s*(-?\d{1,12})\s*,\s*(-?\d{1,12})\s*(?:,\s*(-?\d{1,12})\s*)?\)")


@dataclass
class Instruction:
    id: str
    kind: str  # "single" | "paragraph"
    map: str  # lower-case map name
    director: str
    text: str
    start: Place
    start_heading: int | None
    #: paragraph: the INTENDED destination; single: the last gold pose's place
    end: Place
    #: single: heading of the last gold pose (None if unknown); paragraph: None
    end_heading: int | None
    path: list[GoldPose]
    source: str
    filename: str = ""
    rating: float | None = None
    human_success: float | None = None
    start_position: int | None = None
    end_position: int | None = None
    sentences: list[str] = field(default_factory=list)
    #: Oracle: per sentence, the trace's actions with [I] marking implicit ones
    implicit: list[list[str]] = field(default_factory=list)


def _norm(text: str | None) -> str:
    return " ".join((text or "").split())


def parse_name(name: str) -> tuple[str, int | None, int | None]:
    """(director, start position, end position) from a SAIL filename / Oracle name."""
    m = _NAME_RE.match(name or "")
    if not m:
        return "", None, None
    return m["director"].upper(), int(m["start"]), int(m["end"])


class _Entry:
    """Error helper bound to one corpus entry (file + id) so messages name both."""

    def __init__(self, source: str, entry_id: str):
        self.source = source
        self.id = entry_id

    def fail(self, what: str) -> None:
        entry = self.id if len(self.id) <= 60 else self.id[:60] + "..."
        raise CorpusError(f"{self.source}: entry {entry}: {what}")

    def map_name(self, name: str) -> str:
        # a map name is joined to --maps: a path here would read files outside it
        if not MAP_NAME_RE.fullmatch(name):
            self.fail(f"map {trim(name)} is not a plain map name (letters, digits, - and _)")
        return name

    def coordinate(self, v: int, what: str) -> int:
        if not -MAX_COORDINATE < v < MAX_COORDINATE:
            self.fail(f"{what}: coordinate {trim(v)} out of range")
        return v

    def place(self, value: str | None, attr: str) -> Place:
        m = _TUPLE_RE.fullmatch((value or "").strip())
        if not m or m.group(3) is not None:
            self.fail(f"bad {attr} {trim(value)} (want '(x, y)')")
        return (self.coordinate(int(m.group(1)), attr), self.coordinate(int(m.group(2)), attr))

    def poses(self, text: str | None, what: str = "path") -> list[GoldPose]:
        body = (text or "").strip()
        if not (body.startswith("[") and body.endswith("]")):
            self.fail(f"bad {what} (want '[(x, y, heading), ...]')")
        inner = body[1:-1].strip()
        poses: list[GoldPose] = []
        pos = 0
        # walk the list tuple by tuple so that junk between tuples is caught too
        for m in _TUPLE_RE.finditer(inner):
            gap = inner[pos : m.start()].strip()
            if gap not in ("", ","):
                self.fail(f"bad {what}: unexpected {gap[:20]!r}")
            if m.group(3) is None:
                self.fail(f"bad {what}: pose {m.group(0)} has no heading")
            poses.append(
                self.pose(int(m.group(1)), int(m.group(2)), int(m.group(3)), len(poses), what)
            )
            pos = m.end()
        if inner[pos:].strip() not in ("", ","):
            self.fail(f"bad {what}: unexpected {inner[pos:].strip()[:20]!r}")
        if not poses:
            self.fail(f"empty {what}")
        return poses

    def pose(self, x: int, y: int, h: int, index: int, what: str) -> GoldPose:
        x, y = self.coordinate(x, what), self.coordinate(y, what)
        # -1 (unknown heading) is legal only where the follower has not looked yet
        if h not in HEADINGS and not (h == -1 and index == 0):
            self.fail(
                f"{what} pose {index} ({x}, {y}, {h}): heading must be one of "
                f"{', '.join(map(str, HEADINGS))}" + (" or -1" if index == 0 else "")
            )
        return (x, y, h)


# -- SAIL ----------------------------------------------------------------------------


def _sail_kind(path: Path, examples: list[ET.Element]) -> str:
    stem = path.name.lower()
    if stem.startswith("singlesentence"):
        return "single"
    if stem.startswith("paragraph"):
        return "paragraph"
    # otherwise decide by the ids: single sentences are "PARAGRAPH-SENTENCE"
    ids = [e.get("id") or "" for e in examples]
    return "single" if ids and all("-" in i for i in ids) else "paragraph"


def load_sail(path: str | Path) -> list[Instruction]:
    path = Path(path)
    source = str(path)
    root = _parse_xml(path)
    if root.tag != "examples":
        raise CorpusError(f"{source}: root element is <{root.tag}>, want <examples>")
    examples = root.findall("example")
    kind = _sail_kind(path, examples)
    out: list[Instruction] = []
    seen: set[str] = set()
    for n, ex in enumerate(examples, 1):
        entry_id = ex.get("id")
        e = _Entry(source, entry_id or f"#{n}")
        if not entry_id:
            e.fail("missing id")
        if entry_id in seen:
            e.fail("duplicate id")
        seen.add(entry_id)
        map_name = (ex.get("map") or "").strip().lower()
        if not map_name:
            e.fail("missing map")
        e.map_name(map_name)
        ins = ex.find("instruction")
        if ins is None or not _norm(ins.text):
            e.fail("missing or empty <instruction>")
        path_el = ex.find("path")
        if path_el is None:
            e.fail("missing <path>")
        poses = e.poses(path_el.text)
        filename = ins.get("filename") or ""
        director, spos, epos = parse_name(filename)
        first, last = poses[0], poses[-1]
        if kind == "paragraph":
            for attr in ("start", "end"):
                if ex.get(attr) is None:
                    e.fail(f"missing {attr}")
            start = e.place(ex.get("start"), "start")
            end = e.place(ex.get("end"), "end")
            if start != first[:2]:
                e.fail(f"start {start} is not the path's first place {first[:2]}")
            end_heading = None
        else:
            start, end = first[:2], last[:2]
            end_heading = None if last[2] == -1 else last[2]
        text = _norm(ins.text)
        out.append(
            Instruction(
                id=entry_id,
                kind=kind,
                map=map_name,
                director=director,
                text=text,
                start=start,
                start_heading=None if first[2] == -1 else first[2],
                end=end,
                end_heading=end_heading,
                path=poses,
                source=source,
                filename=filename,
                start_position=spos,
                end_position=epos,
                sentences=[text],
            )
        )
    return out


def _parse_xml(path: Path) -> ET.Element:
    try:
        return ET.fromstring(read_bytes(path, "corpus"))
    except CorpusError:
        raise
    except MarcoError as exc:
        raise CorpusError(str(exc)) from None
    except ET.ParseError as exc:
        raise CorpusError(f"{path}: not well-formed XML: {exc}") from None
    except (ValueError, LookupError) as exc:  # an encoding expat cannot read (UTF-7)
        raise CorpusError(f"{path}: XML in an unsupported encoding: {exc}") from None


# -- Oracle --------------------------------------------------------------------------

_ORACLE_ACTIONS = ("FORWARD", "LEFT", "RIGHT")
_STEP_RE = re.compile(r"^(?P<act>[A-Z]+)(?P<imp>\[I\])?\((?P<pose>[^)]*)\)$")


def _mean(e: _Entry, fields: dict[str, str], key: str) -> float | None:
    value = fields.get(key)
    if value is None:
        return None
    m = re.fullmatch(r"\(\s*([-\d.eE]+)\s*,\s*[-\d.eE]+\s*\)", value)
    if not m:
        e.fail(f"bad {key} {trim(value)} (want '(mean,sd)')")
    return float(m.group(1))


def _oracle_trace(e: _Entry, line: str, sentence: int) -> tuple[list[str], list[GoldPose]]:
    """Actions (with [I]) and the poses they start from, plus the final pose."""
    parts = [p.strip() for p in line.split(";") if p.strip()]
    if not parts:
        e.fail(f"sentence {sentence}: empty trace")
    actions: list[str] = []
    poses: list[GoldPose] = []
    what = f"sentence {sentence} trace"
    for part in parts[:-1]:
        m = _STEP_RE.match(part)
        if not m or m["act"] not in _ORACLE_ACTIONS:
            e.fail(f"{what}: bad step {trim(part)} (want ACTION(x,y,heading))")
        poses.extend(e.poses(f"[({m['pose']})]", what))
        actions.append(m["act"] + (m["imp"] or ""))
    poses.extend(e.poses(f"[{parts[-1]}]", what))
    return actions, poses


def load_oracle(path: str | Path, maps_dir: str | Path | None = None) -> list[Instruction]:
    path = Path(path)
    source = str(path)
    try:
        raw = read_text(path, "corpus")
    except MarcoError as exc:
        raise CorpusError(str(exc)) from None
    if maps_dir is None:
        # the corpus keeps its maps in sail/maps beside oracle/
        maps_dir = path.resolve().parent.parent / "sail" / "maps"
    maps: dict[str, Map] = {}
    out: list[Instruction] = []
    blocks = [b for b in re.split(r"\n\s*\n", raw) if b.strip()]
    if not blocks:
        raise CorpusError(f"{source}: no paragraphs (not an Oracle .ccgsettrc file?)")
    for n, block in enumerate(blocks, 1):
        lines = [ln.rstrip("\r") for ln in block.strip("\n").split("\n")]
        name = lines[0].strip()
        e = _Entry(source, name or f"#{n}")
        if len(lines) < 2 or "=" not in lines[1]:
            e.fail("missing the tab-separated field line after the name")
        fields = {}
        for item in lines[1].split("\t"):
            if "=" in item:
                k, v = item.split("=", 1)
                fields[k.strip()] = v.strip()
        body = lines[2:]
        if not body or len(body) % 3:
            e.fail(f"{len(body)} lines after the fields, want sentence/form/trace triples")
        map_name = fields.get("map", "").lower()
        if not map_name:
            e.fail("missing map=")
        e.map_name(map_name)
        try:
            spos, epos = int(fields["y"]), int(fields["x"])
        except KeyError as exc:
            e.fail(f"missing {exc.args[0]}= (named position)")
        except ValueError:
            e.fail(f"bad position y={trim(fields.get('y'))} x={trim(fields.get('x'))}")
        if map_name not in maps:
            try:
                maps[map_name] = find_map(map_name, maps_dir)
            except MarcoError as exc:
                e.fail(f"map '{map_name}': {exc}")
        m = maps[map_name]
        if epos not in m.positions:
            e.fail(f"map {map_name} has no named position x={epos}")
        sentences, implicit, poses = [], [], []
        for s in range(len(body) // 3):
            text = _norm(body[3 * s])
            if not text:
                e.fail(f"sentence {s + 1}: empty text")
            acts, trace = _oracle_trace(e, body[3 * s + 2], s + 1)
            # consecutive traces share their boundary pose: keep it once.  A few
            # annotated traces jump between sentences (a glitch of the data); both
            # poses are kept, so replaying the gold path reports the jump honestly.
            poses.extend(trace[1:] if poses and trace[0] == poses[-1] else trace)
            sentences.append(text)
            implicit.append(acts)
        director, _, _ = parse_name(name)
        out.append(
            Instruction(
                id=name,
                kind="paragraph",
                map=map_name,
                director=director,
                text=" ".join(sentences),
                start=poses[0][:2],
                start_heading=None if poses[0][2] == -1 else poses[0][2],
                end=m.positions[epos],
                end_heading=None,
                path=poses,
                source=source,
                filename=name,
                rating=_mean(e, fields, "directionRating"),
                human_success=_mean(e, fields, "targetFound"),
                start_position=spos,
                end_position=epos,
                sentences=sentences,
                implicit=implicit,
            )
        )
    return out


def load_corpus(path: str | Path, maps_dir: str | Path | None = None) -> list[Instruction]:
    """Read a corpus file by its suffix: .xml (SAIL) or .ccgsettrc (Oracle)."""
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix == ".xml":
        return load_sail(path)
    if suffix == ".ccgsettrc":
        return load_oracle(path, maps_dir)
    raise CorpusError(f"{path}: unknown corpus format (want .xml or .ccgsettrc)")
