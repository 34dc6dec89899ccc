"""`python -m intervade.physics ...` (see `cli.py`)."""

import sys

from .cli import main

sys.exit(main())
