"""marco-asp: route instructions -> logic facts -> answer-set plans -> simulated walks."""

from .package import ASP_DIR, LEXICON_DIR, MAPS_DIR, PACKAGE_DIR, PROJECT_ROOT, __version__

__all__ = ["ASP_DIR", "LEXICON_DIR", "MAPS_DIR", "PACKAGE_DIR", "PROJECT_ROOT", "__version__"]
