"""marco-asp: route instructions -> logic facts -> answer-set plans -> simulated walks."""

from pathlib import Path

__version__ = "0.1.0"

#: The project checkout (package parent): asp/, lexicon/, maps/ live here.
PROJECT_ROOT = Path(__file__).resolve().parent.parent
ASP_DIR = PROJECT_ROOT / "asp"
LEXICON_DIR = PROJECT_ROOT / "lexicon"
MAPS_DIR = PROJECT_ROOT / "maps"
