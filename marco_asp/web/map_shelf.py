"""The maps the page may show: those shipped with the package and those of ``--maps DIR``.

A map is asked for by a plain name only (``demo``, ``grid``), checked by
:data:`marco_asp.maps.MAP_NAME_RE` through :func:`marco_asp.maps.find_map`, so a name
from a URL can never reach a file outside the two folders (``../x``, ``/etc/x`` and
the like are refused before any file is touched).  ``--maps DIR`` comes first, so a map
there may stand in for a shipped one of the same name.
"""

from __future__ import annotations

from pathlib import Path

from ..errors import MapError, MarcoError
from ..io.limits import trim
from ..package import MAPS_DIR
from ..world.maps import MAP_NAME_RE, Map, find_map_file, load_map

#: suffixes of map files (the formats load_map reads)
MAP_SUFFIXES = (".yaml", ".yml", ".xml")


class MapShelf:
    """Maps by plain name, from ``maps_dir`` (if given) and the shipped maps folder."""

    def __init__(self, maps_dir: str | Path | None = None):

        self.folders: list[Path] = []
        if maps_dir is not None:
            folder = Path(maps_dir)
            if not folder.is_dir():
                raise MarcoError(f"--maps {maps_dir}: not a folder")
            self.folders.append(folder.resolve())
        self.folders.append(Path(MAPS_DIR).resolve())
        # map file (path, mtime, size) -> Map: a map edited on disk is read again
        self._loaded: dict[tuple, Map] = {}

    def names(self) -> list[str]:
        """Every map name the page offers, sorted."""
        found = set()
        for folder in self.folders:
            for path in folder.iterdir():
                if path.suffix.lower() not in MAP_SUFFIXES or not path.is_file():
                    continue
                stem = path.stem.lower()
                name = stem.removeprefix("map-")
                if MAP_NAME_RE.fullmatch(name) and _findable(name, folder):
                    found.add(name)
        return sorted(found)

    def get(self, name: str) -> Map:
        """The map called ``name``; MarcoError naming it when it is no plain name or no
        folder has it."""
        low = str(name).lower()
        if not MAP_NAME_RE.fullmatch(low):
            raise MarcoError(
                f"map {trim(name)} is not a map name (letters, digits, - and _;"
                f" known: {', '.join(self.names())})"
            )
        for folder in self.folders:
            try:
                path = find_map_file(low, folder)
            except MapError:
                continue
            st = path.stat()
            key = (str(path), st.st_mtime_ns, st.st_size)
            if key not in self._loaded:
                self._loaded = {k: v for k, v in self._loaded.items() if k[0] != key[0]}
                self._loaded[key] = load_map(path)
            return self._loaded[key]
        raise MarcoError(f"no map named {trim(name)} (known: {', '.join(self.names())})")


def _findable(name: str, folder: Path) -> bool:
    try:
        find_map_file(name, folder)
    except MapError:
        return False
    return True
