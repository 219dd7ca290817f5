"""``python -m weingarten.cli``: the ``weingarten`` command."""

import sys

from weingarten.cli.main import main

sys.exit(main())
