"""The command line, ``weingarten`` (:mod:`~weingarten.cli.main`): verify, export, relax, scenes,
report, design, bench."""

from weingarten.cli.main import main

__all__ = ["main"]
