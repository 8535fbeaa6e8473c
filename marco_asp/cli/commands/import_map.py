"""``marco-asp import-map FILE.xml -o FILE.yaml``: a SAIL corpus map in the project's YAML format."""

from __future__ import annotations

from ...errors import MapError
from ...world.maps import load_xml_map, parse_yaml_map
from .. import paths
from ..outputs import note, write_text_atomic


def add_arguments(parser) -> None:
    parser.add_argument("source", metavar="FILE.xml", help="SAIL map (e.g. map-grid.xml)")
    parser.add_argument(
        "-o",
        "--output",
        metavar="FILE.yaml",
        required=True,
        help="YAML file to write (replaced atomically)",
    )


def io_paths(args):
    """What the guard compares (marco_asp/io/guard.py): the outputs and every input."""
    return paths.outputs(args, "output"), paths.files("map", [args.source])


def run(args) -> int:
    if not str(args.source).lower().endswith(".xml"):
        raise MapError(f"{args.source}: import-map reads SAIL .xml maps")
    m = load_xml_map(args.source)
    text = m.to_yaml()
    # read the text back before writing it: an import that does not round-trip is a bug,
    # and must not replace what the output held before
    back = parse_yaml_map(text, args.output)
    if (back.places, back.positions, back.segments) != (m.places, m.positions, m.segments):
        raise MapError(f"{args.output}: converted map does not read back the same as {args.source}")
    write_text_atomic(args.output, text)
    # the map file is the result: what is said about it is a note
    note(
        f"wrote {args.output}: {m.name}, {len(m.places)} places, {len(m.segments)} segments,"
        f" {len(m.positions)} named positions"
    )
    return 0
