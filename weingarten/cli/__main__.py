"""``python -m weingarten.cli``: the ``weingarten`` command."""

import sys

from weingarten.cli.main import main

if __name__ == "__main__":
    sys.exit(main())
