"""`python -m mwturtle ...`: the command line (`mwturtle run FILE.logo`, `--version`)."""

from __future__ import annotations

import sys

from .cli import main

if __name__ == "__main__":
    sys.exit(main())
