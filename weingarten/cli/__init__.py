"""The command line, ``weingarten``: verify, export, relax, scenes, report, design, bench.

The commands are defined in :mod:`~weingarten.cli.main`, whose :func:`main` is the console
script's entry point.
"""

from weingarten.cli.main import main

__all__ = ["main"]
