"""Maps: places on a grid, path segments between them, objects and named positions.

One in-memory model (:class:`Map`) with two readers: the project's own YAML format
(documented in ``maps/README.md``) and the SAIL corpus XML format.  Both readers
validate and raise :class:`~marco_asp.errors.MapError` with one line naming the file
and the offending element.

Heading convention (SAIL's): degrees, 0 moves to y-1, 90 to x+1, 180 to y+1, 270 to
x-1.  A right turn adds 90, a left turn subtracts 90.
"""

from __future__ import annotations

import difflib
import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from ..errors import MapError, MarcoError
from ..io.limits import MAX_COORDINATE, MAX_PLACES, load_yaml, read_bytes, read_text, trim
from ..package import MAPS_DIR

FLOORS = ("blue", "brick", "concrete", "flower", "grass", "gravel", "wood", "yellow")
PICTURES = ("butterfly", "fish", "tower")
OBJECTS = ("barstool", "chair", "easel", "hatrack", "lamp", "sofa")
# -- the heading table: every other module's headings, moves and turns come from here --
HEADINGS = (0, 90, 180, 270)
#: heading -> (dx, dy) of one travel step
STEP = {0: (0, -1), 90: (1, 0), 180: (0, 1), 270: (-1, 0)}
#: (dx, dy) of one travel step -> its heading
HEADING_OF = {d: h for h, d in STEP.items()}
#: heading -> the grid direction it moves in (for readable output)
DIRECTION_NAMES = {0: "towards y-1", 90: "towards x+1", 180: "towards y+1", 270: "towards x-1"}
#: a turn named in the facts -> degrees clockwise (rotate/3 of the map facts)
ROTATIONS = {"none": 0, "right": 90, "around": 180, "left": 270}
#: a heading change (degrees clockwise) -> the simple turns that make it
TURNS = {0: (), 90: ("right",), 180: ("right", "right"), 270: ("left",)}

Place = tuple[int, int]


@dataclass(frozen=True)
class Segment:
    """A path segment between two grid-adjacent places."""

    a: Place
    b: Place
    floor: str
    picture: str | None = None

    def other(self, place: Place) -> Place:
        return self.b if place == self.a else self.a


@dataclass
class Map:
    name: str
    #: place -> object at the place (None for nothing)
    places: dict[Place, str | None] = field(default_factory=dict)
    #: frozenset({a, b}) -> segment
    segments: dict[frozenset, Segment] = field(default_factory=dict)
    #: named position id -> place
    positions: dict[int, Place] = field(default_factory=dict)
    source: str = ""

    # -- queries -------------------------------------------------------------
    def segment(self, a: Place, b: Place) -> Segment | None:
        return self.segments.get(frozenset((a, b)))

    def neighbour(self, place: Place, heading: int) -> Place | None:
        """The place one travel step away along ``heading``, if a segment leads there."""
        dx, dy = STEP[heading % 360]
        nxt = (place[0] + dx, place[1] + dy)
        return nxt if frozenset((place, nxt)) in self.segments else None

    def segment_towards(self, place: Place, heading: int) -> Segment | None:
        nxt = self.neighbour(place, heading)
        return None if nxt is None else self.segment(place, nxt)

    def object_at(self, place: Place) -> str | None:
        return self.places.get(place)

    def resolve_place(self, spec: str) -> Place:
        """A named position ("4") or a place ("3,5" / "(3, 5)") -> place."""
        text = str(spec).strip().strip("()[]")
        parts = [p for p in text.replace(" ", "").split(",") if p]
        try:
            if len(parts) == 1:
                pid = int(parts[0])
                if pid not in self.positions:
                    raise MapError(
                        f"{self.source or self.name}: no named position {trim(pid)}"
                        f" (known: {', '.join(map(str, sorted(self.positions)))})"
                    )
                return self.positions[pid]
            if len(parts) == 2:
                place = (int(parts[0]), int(parts[1]))
                if place not in self.places:
                    raise MapError(f"{self.source or self.name}: no place at {place[0]},{place[1]}")
                return place
        except ValueError:
            pass
        raise MapError(f"{trim(str(spec))} is neither a named position nor a place 'x,y'")

    def position_of(self, place: Place) -> int | None:
        for pid, p in self.positions.items():
            if p == place:
                return pid
        return None

    # -- writing ---------------------------------------------------------------
    def to_yaml_data(self) -> dict:
        places = []
        pos_by_place = {p: i for i, p in self.positions.items()}
        for (x, y), obj in sorted(self.places.items()):
            entry: dict = {"at": [x, y]}
            if obj:
                entry["object"] = obj
            if (x, y) in pos_by_place:
                entry["position"] = pos_by_place[(x, y)]
            places.append(entry)
        segments = []
        for seg in sorted(self.segments.values(), key=lambda s: (min(s.a, s.b), max(s.a, s.b))):
            a, b = sorted((seg.a, seg.b))
            entry = {"from": list(a), "to": list(b), "floor": seg.floor}
            if seg.picture:
                entry["picture"] = seg.picture
            segments.append(entry)
        return {"name": self.name, "places": places, "segments": segments}

    def to_yaml(self) -> str:
        data = self.to_yaml_data()
        # flow style per entry keeps the file readable: one place / segment a line
        # safe_dump quotes a name that YAML would misread (e.g. one with ': ')
        name = yaml.safe_dump(data["name"], default_style=None).strip().removesuffix("...").strip()
        lines = [
            f"name: {name}",
            "# headings: 0 -> y-1, 90 -> x+1, 180 -> y+1, 270 -> x-1 (see maps/README.md)",
            "places:",
        ]
        lines += [
            "  - " + yaml.safe_dump(p, default_flow_style=True, sort_keys=False).strip()
            for p in data["places"]
        ]
        lines.append("segments:")
        lines += [
            "  - " + yaml.safe_dump(s, default_flow_style=True, sort_keys=False).strip()
            for s in data["segments"]
        ]
        return "\n".join(lines) + "\n"


# -- building and validating -------------------------------------------------------


class _Builder:
    """Collects places and segments, validating each as it comes (where = for errors)."""

    def __init__(self, name: str, source: str):
        self.map = Map(name=name, source=source)
        self.source = source

    def fail(self, where: str, what: str) -> None:
        raise MapError(f"{self.source}: {where}: {what}")

    def add_place(self, where: str, place: Place, obj: str | None, position: int | None) -> None:
        if len(self.map.places) >= MAX_PLACES:
            self.fail(where, f"more than {MAX_PLACES} places (the largest map accepted)")
        if place in self.map.places:
            self.fail(where, f"duplicate place {place[0]},{place[1]}")
        if obj is not None and obj not in OBJECTS:
            self.fail(where, f"unknown object {trim(obj)} (known: {', '.join(OBJECTS)})")
        if position is not None and not 0 <= position < MAX_COORDINATE:
            self.fail(
                where, f"named position {trim(position)} out of range (0 to {MAX_COORDINATE - 1})"
            )
        self.map.places[place] = obj
        if position is not None:
            if position in self.map.positions:
                self.fail(where, f"duplicate named position {position}")
            self.map.positions[position] = place

    def add_segment(self, where: str, a: Place, b: Place, floor: str, picture: str | None) -> None:
        for p in (a, b):
            if p not in self.map.places:
                self.fail(where, f"segment to missing place {p[0]},{p[1]}")
        if abs(a[0] - b[0]) + abs(a[1] - b[1]) != 1:
            self.fail(where, f"segment {a[0]},{a[1]} - {b[0]},{b[1]} is not one grid step")
        if floor not in FLOORS:
            self.fail(where, f"unknown floor {trim(floor)} (known: {', '.join(FLOORS)})")
        if picture is not None and picture not in PICTURES:
            self.fail(where, f"unknown picture {trim(picture)} (known: {', '.join(PICTURES)})")
        key = frozenset((a, b))
        if key in self.map.segments:
            self.fail(where, f"duplicate segment {a[0]},{a[1]} - {b[0]},{b[1]}")
        self.map.segments[key] = Segment(a, b, floor, picture)


_INT_RE = re.compile(r"\s*[-+]?\d{1,12}\s*")


def _coordinate(v) -> int:
    """An integer coordinate: an int, or digits in a string; floats are refused (1.5
    would be truncated silently), as are bools and numbers clingo cannot hold."""
    if isinstance(v, bool):
        raise ValueError
    if isinstance(v, str):
        if not _INT_RE.fullmatch(v):
            raise ValueError
        v = int(v)
    if not isinstance(v, int):
        raise ValueError
    if not -MAX_COORDINATE < v < MAX_COORDINATE:
        raise OverflowError
    return v


def _xy(value, where: str, b: _Builder) -> Place:
    try:
        if isinstance(value, str):
            x, y = (_coordinate(v) for v in value.strip("()[] ").split(","))
        elif isinstance(value, (list, tuple)):
            x, y = (_coordinate(v) for v in value)
        else:
            raise ValueError
        return (x, y)
    except OverflowError:
        b.fail(
            where,
            f"coordinates {trim(value)} out of range (want integers of magnitude"
            f" below {MAX_COORDINATE})",
        )
    except (TypeError, ValueError):
        b.fail(where, f"bad coordinates {trim(value)} (want integers x,y)")
    raise AssertionError("unreachable")


def _map_errors(fn):
    """Errors from the shared readers (limits.py) become MapErrors."""

    def wrapper(*args, **kwargs):
        try:
            return fn(*args, **kwargs)
        except MapError:
            raise
        except MarcoError as exc:
            raise MapError(str(exc)) from None

    wrapper.__name__, wrapper.__doc__ = fn.__name__, fn.__doc__
    return wrapper


#: the keys of a YAML map (maps/README.md): at the top, of a place, of a segment
MAP_KEYS = ("name", "places", "segments")
PLACE_KEYS = ("at", "object", "position")
SEGMENT_KEYS = ("from", "to", "floor", "picture")


def _known_keys(data: dict, known: tuple[str, ...], source: str, where: str) -> None:
    """MapError for a key the format does not have (``objet:`` would be ignored, and
    the lamp silently missing), naming the nearest valid one."""
    for key in data:
        if key not in known:
            near = difflib.get_close_matches(str(key), known, n=1, cutoff=0.5)
            hint = f"; did you mean '{near[0]}'?" if near else f" (known: {', '.join(known)})"
            raise MapError(f"{source}: {where}: unknown key {trim(str(key))}{hint}")


@_map_errors
def load_yaml_map(path: str | Path) -> Map:
    return parse_yaml_map(read_text(path, "map"), path)


@_map_errors
def parse_yaml_map(text: str, path: str | Path) -> Map:
    """A map from the text of a YAML map file (``path`` names it in errors)."""
    path = Path(path)
    source = str(path)
    data = load_yaml(text, source)
    if not isinstance(data, dict):
        raise MapError(f"{source}: not a map (want a mapping with name, places, segments)")
    _known_keys(data, MAP_KEYS, source, "the map")
    name = data.get("name")
    if name is not None and not isinstance(name, (str, int)):
        raise MapError(f"{source}: name: want a plain name, not {trim(name)}")
    b = _Builder(str(name or path.stem)[:200], source)
    places = data.get("places")
    segments = data.get("segments")
    if not isinstance(places, list) or not places:
        b.fail("places", "missing or empty list")
    if not isinstance(segments, list):
        b.fail("segments", "missing list")
    for i, entry in enumerate(places):
        where = f"places[{i}]"
        if not isinstance(entry, dict) or "at" not in entry:
            b.fail(where, "want {at: [x, y], object: ..., position: ...}")
        _known_keys(entry, PLACE_KEYS, source, where)
        pos = entry.get("position")
        if pos is not None and (not isinstance(pos, int) or isinstance(pos, bool)):
            b.fail(where, f"position must be an integer, not {trim(pos)}")
        obj = entry.get("object") or None
        if obj is not None and not isinstance(obj, str):
            b.fail(where, f"object must be a name, not {trim(obj)}")
        b.add_place(where, _xy(entry["at"], where, b), obj, pos)
    for i, entry in enumerate(segments):
        where = f"segments[{i}]"
        if not isinstance(entry, dict) or "from" not in entry or "to" not in entry:
            b.fail(where, "want {from: [x, y], to: [x, y], floor: ..., picture: ...}")
        _known_keys(entry, SEGMENT_KEYS, source, where)
        if "floor" not in entry:
            b.fail(where, "segment without floor")
        picture = entry.get("picture") or None
        if not isinstance(entry["floor"], str) or not (picture is None or isinstance(picture, str)):
            b.fail(where, "floor and picture must be names")
        b.add_segment(
            where, _xy(entry["from"], where, b), _xy(entry["to"], where, b), entry["floor"], picture
        )
    return b.map


@_map_errors
def load_xml_map(path: str | Path) -> Map:
    """Read a SAIL corpus map (``<map><node .../><edge .../></map>``)."""
    path = Path(path)
    source = str(path)
    try:
        root = ET.fromstring(read_bytes(path, "map"))
    except ET.ParseError as exc:
        raise MapError(f"{source}: XML syntax error: {exc}") from None
    except (ValueError, LookupError) as exc:  # an encoding expat cannot read (UTF-7)
        raise MapError(f"{source}: XML in an unsupported encoding: {exc}") from None
    if root.tag != "map":
        raise MapError(f"{source}: root element is <{root.tag}>, want <map>")
    b = _Builder(root.get("name") or path.stem, source)
    for node in root.iter("node"):
        where = f"<node x={node.get('x')!r} y={node.get('y')!r}>"
        place = _xy((node.get("x"), node.get("y")), where, b)
        pid = node.get("id")
        try:
            position = _coordinate(pid) if pid not in (None, "") else None
        except (ValueError, OverflowError):
            b.fail(where, f"bad id {trim(pid)}")
        b.add_place(where, place, node.get("item") or None, position)
    for edge in root.iter("edge"):
        where = f"<edge node1={edge.get('node1')!r} node2={edge.get('node2')!r}>"
        b.add_segment(
            where,
            _xy(edge.get("node1"), where, b),
            _xy(edge.get("node2"), where, b),
            edge.get("floor") or "",
            edge.get("wall") or None,
        )
    if not b.map.places:
        raise MapError(f"{source}: no <node> elements: a map without places")
    return b.map


def load_map(path: str | Path) -> Map:
    """Read a map file by its suffix: .yaml/.yml (project format) or .xml (SAIL).

    A bare name that is no file here ("demo") is one of the maps shipped with the
    package (``maps/``, inside the wheel too), so ``--map demo`` works from any folder.
    """
    path = shipped_map(path) or path
    suffix = Path(path).suffix.lower()
    if not suffix and not Path(path).exists():
        raise MapError(
            f"{path}: no such map file, nor a shipped map"
            f" (shipped: {', '.join(shipped_map_names())})"
        )
    if suffix in (".yaml", ".yml"):
        return load_yaml_map(path)
    if suffix == ".xml":
        return load_xml_map(path)
    raise MapError(f"{path}: unknown map format (want .yaml, .yml or .xml)")


def shipped_map(name: str | Path) -> Path | None:
    """The shipped map file called ``name`` (no folder, no suffix), unless ``name`` is
    an existing file of the working directory; else None."""
    text = str(name)
    if not text or Path(text).exists() or Path(text).suffix or "/" in text or "\\" in text:
        return None
    for cand in (f"{text}.yaml", f"{text.lower()}.yaml"):
        if (MAPS_DIR / cand).is_file():
            return MAPS_DIR / cand
    return None


def shipped_map_names() -> list[str]:
    return sorted(p.stem for p in MAPS_DIR.glob("*.yaml"))


#: what a map name from a corpus file may be: a plain name, never a path
MAP_NAME_RE = re.compile(r"[a-z0-9][a-z0-9_-]{0,63}")


def find_map(name: str, maps_dir: str | Path) -> Map:
    """The map named ``name`` ("grid", "L", "demo") in ``maps_dir``: map-NAME.xml, NAME.yaml ...

    ``name`` comes from corpus files, so it must be a plain name: a path such as
    ``../../x`` or ``/etc/x`` would read maps from outside ``maps_dir``."""
    return load_map(find_map_file(name, maps_dir))


def find_map_file(name: str, maps_dir: str | Path) -> Path:
    """The file of the map named ``name`` in ``maps_dir`` (what :func:`find_map` reads);
    MapError when ``name`` is no plain name or no such file is there."""
    d = Path(maps_dir)
    low = str(name).lower()
    if not MAP_NAME_RE.fullmatch(low):
        raise MapError(f"map name {trim(name)} is not a plain name (letters, digits, - and _)")
    for cand in (f"map-{low}.xml", f"{low}.yaml", f"{low}.yml", f"map-{low}.yaml", f"{low}.xml"):
        if (d / cand).exists():
            return d / cand
    raise MapError(f"{d}: no map named '{name}' (looked for map-{low}.xml, {low}.yaml)")
