"""``python -m marco_asp``: the same command line as ``marco-asp``."""

import sys

from .cli import main

sys.exit(main())
