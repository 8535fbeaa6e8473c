"""marco-asp: route instructions -> logic facts -> answer-set plans -> simulated walks."""

from pathlib import Path

__version__ = "0.1.0"

#: The Python package's own folder.
PACKAGE_DIR = Path(__file__).resolve().parent
#: The folder holding the package: the checkout in a source tree or editable install,
#: site-packages in an installed wheel.
PROJECT_ROOT = PACKAGE_DIR.parent


def _data_dir(name: str) -> Path:
    """Where the shipped data folder ``name`` (asp, lexicon, maps) lives.

    A wheel carries the checkout's top-level ``asp/``, ``lexicon/`` and ``maps/`` as
    ``marco_asp/_data/NAME`` (``[tool.setuptools.package-dir]`` in pyproject.toml); in a
    checkout (or an editable install, which imports from the checkout) they stay the
    top-level folders beside the package, where people edit them.
    """
    installed = PACKAGE_DIR / "_data" / name
    return installed if installed.is_dir() else PROJECT_ROOT / name


ASP_DIR = _data_dir("asp")
LEXICON_DIR = _data_dir("lexicon")
MAPS_DIR = _data_dir("maps")
