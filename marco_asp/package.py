"""The package itself: its version, and where its data folders are.

A module of its own (not ``marco_asp/__init__.py``) so that every stage can import these
without importing the package's public API, which the ``__init__`` re-exports.
"""

from pathlib import Path

__version__ = "0.1.0"

#: The Python package's own folder.
PACKAGE_DIR = Path(__file__).resolve().parent
#: The folder holding the package: the checkout in a source tree or editable install,
#: site-packages in an installed wheel.
PROJECT_ROOT = PACKAGE_DIR.parent


def data_dir(name: str) -> Path:
    """Where the shipped data folder ``name`` (asp, lexicon, maps) lives.

    A wheel carries the checkout's top-level ``asp/``, ``lexicon/`` and ``maps/`` as
    ``marco_asp/_data/NAME`` (``package_dir`` in setup.py); in a checkout (or an
    editable install, which imports from the checkout) they stay the top-level folders
    beside the package, where people edit them.
    """
    installed = PACKAGE_DIR / "_data" / name
    return installed if installed.is_dir() else PROJECT_ROOT / name


ASP_DIR = data_dir("asp")
LEXICON_DIR = data_dir("lexicon")
MAPS_DIR = data_dir("maps")
