"""``python -m hyperplan``: the ``hyperplan`` command."""

import sys

from .cli import main

sys.exit(main())
