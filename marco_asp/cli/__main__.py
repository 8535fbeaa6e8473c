"""``python -m marco_asp.cli``: the same command line as ``marco-asp``."""

import sys

from .app import main

sys.exit(main())
